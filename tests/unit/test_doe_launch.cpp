// Which rank a process is in an MPI job, which points are its share, and the Slurm job array's
// script: the parts of `tillage_doe run --launcher mpi|slurm` that need no job to check.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "dem/types.h"
#include "doe/launch.h"

namespace {

using namespace tillage;

doe::Environment env(const std::map<std::string, std::string>& vars) {
  return [vars](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
}

TEST(DoeLaunch, RankComesFromEachLaunchersVariables) {
  EXPECT_FALSE(doe::rank_from_environment(env({})).has_value());
  const auto ompi = doe::rank_from_environment(
      env({{"OMPI_COMM_WORLD_RANK", "2"}, {"OMPI_COMM_WORLD_SIZE", "5"}, {"PMIX_NAMESPACE", "3145729"}}));
  ASSERT_TRUE(ompi);
  EXPECT_EQ(ompi->rank, 2);
  EXPECT_EQ(ompi->size, 5);
  EXPECT_EQ(ompi->job, "3145729");
  const auto hydra = doe::rank_from_environment(env({{"PMI_RANK", "0"}, {"PMI_SIZE", "3"}}));
  ASSERT_TRUE(hydra);
  EXPECT_EQ(hydra->size, 3);
  EXPECT_EQ(hydra->job, "");  // Hydra names no job: --job is needed
  const auto srun = doe::rank_from_environment(
      env({{"SLURM_PROCID", "7"}, {"SLURM_NTASKS", "8"}, {"SLURM_JOB_ID", "991"}, {"SLURM_STEP_ID", "0"}}));
  ASSERT_TRUE(srun);
  EXPECT_EQ(srun->rank, 7);
  EXPECT_EQ(srun->job, "991.0");
  // OpenMPI's variables win over a Slurm allocation's when mpirun runs inside one.
  const auto both = doe::rank_from_environment(env({{"OMPI_COMM_WORLD_RANK", "1"}, {"OMPI_COMM_WORLD_SIZE", "2"},
                                                    {"SLURM_PROCID", "0"}, {"SLURM_NTASKS", "1"}}));
  ASSERT_TRUE(both);
  EXPECT_EQ(both->rank, 1);
}

TEST(DoeLaunch, ARankThatIsNotOneOfItsSizeIsRefusedByName) {
  for (const auto& vars : std::vector<std::map<std::string, std::string>>{
           {{"OMPI_COMM_WORLD_RANK", "2"}, {"OMPI_COMM_WORLD_SIZE", "2"}},
           {{"OMPI_COMM_WORLD_RANK", "-1"}, {"OMPI_COMM_WORLD_SIZE", "2"}},
           {{"OMPI_COMM_WORLD_RANK", "1x"}, {"OMPI_COMM_WORLD_SIZE", "2"}},
           {{"OMPI_COMM_WORLD_RANK", "0"}, {"OMPI_COMM_WORLD_SIZE", "0"}},
           {{"OMPI_COMM_WORLD_RANK", "0"}}}) {
    try {
      doe::rank_from_environment(env(vars));
      ADD_FAILURE() << "accepted " << vars.begin()->second;
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("OMPI_COMM_WORLD_"), std::string::npos) << e.what();
    }
  }
}

TEST(DoeLaunch, SharesCoverEveryPointOnceWhateverTheRankCount) {
  // 17 points (a Box-Behnken with 5 centre points) over 1..20 ranks: the shares are disjoint, their
  // union is every point, and no two shares differ in size by more than one.
  for (int size = 1; size <= 20; ++size) {
    std::multiset<size_t> seen;
    size_t smallest = 17, largest = 0;
    for (int r = 0; r < size; ++r) {
      const auto share = doe::share_of(17, doe::Rank{r, size, "j"});
      seen.insert(share.begin(), share.end());
      smallest = std::min(smallest, share.size());
      largest = std::max(largest, share.size());
    }
    EXPECT_EQ(seen.size(), 17u);
    for (size_t i = 0; i < 17; ++i) EXPECT_EQ(seen.count(i), 1u) << "point " << i << " with " << size << " ranks";
    EXPECT_LE(largest - smallest, 1u);
  }
  EXPECT_EQ(doe::share_of(5, doe::Rank{1, 2, "j"}), (std::vector<size_t>{1, 3}));
}

TEST(DoeLaunch, ArrayIndicesAreSlurmRanges) {
  EXPECT_EQ(doe::index_ranges({1, 2, 3, 5, 7, 8, 9, 12}), "1-3,5,7-9,12");
  EXPECT_EQ(doe::index_ranges({4}), "4");
  EXPECT_EQ(doe::index_ranges({}), "");
}

TEST(DoeLaunch, TheSbatchScriptRunsOnePointPerTaskAndSkipsFinishedOnes) {
  doe::SlurmJob job;
  job.runner = "/opt/t s/tillage_run";
  job.out = "/scratch/study's";
  job.bed_cache = "";
  job.points = {1, 2, 4};
  job.threads = 2;
  job.extra = {"--time=02:00:00"};
  const std::string s = doe::sbatch_script(job);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("#SBATCH --array=1-2,4\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --cpus-per-task=2\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --time=02:00:00\n"), std::string::npos) << s;
  EXPECT_NE(s.find("point='/scratch/study'\\''s'/point_${SLURM_ARRAY_TASK_ID}\n"), std::string::npos) << s;
  EXPECT_NE(s.find("if [ -f \"$point/metrics.json\" ]; then exit 0; fi"), std::string::npos) << s;
  EXPECT_NE(s.find("exec '/opt/t s/tillage_run' \"$point/scenario.yaml\" --out \"$point\" --threads 2 --bed-cache ''"),
            std::string::npos)
      << s;
  job.points.clear();
  EXPECT_THROW(doe::sbatch_script(job), dem::ConfigError);
  EXPECT_EQ(doe::shell_quote("it's"), "'it'\\''s'");
  EXPECT_THROW(doe::parse_launcher("pbs"), dem::ConfigError);
}

}  // namespace
