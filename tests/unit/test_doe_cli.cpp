// The fixed command-line interface of tillage_doe, run as a user runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <yaml-cpp/yaml.h>
#include <cmath>
#include <tuple>

namespace {

const std::string kDoe = TILLAGE_DOE_BIN;
const std::string kFix = std::string(TILLAGE_SOURCE_DIR) + "/tests/unit/fixtures/doe/";

int run(const std::string& cmd, std::string* out) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  out->clear();
  while (size_t n = fread(buf, 1, sizeof buf, p)) out->append(buf, n);
  const int status = pclose(p);
  return WEXITSTATUS(status);
}

TEST(DoeCli, FitJsonHasTheDocumentedKeysAndSeed001Values) {
  std::string out;
  ASSERT_EQ(run(kDoe + " fit --data " + kFix + "seed001_runs.csv --factors " + kFix +
                    "seed001_factors.yaml --response crushing_rate_pct --model quadratic --json",
                &out),
            0)
      << out;
  const auto j = nlohmann::json::parse(out);
  // Eq 25 of seed 001 in coded units, keyed by the factor names of the YAML in its order.
  EXPECT_NEAR(j["coefficients"]["intercept"].get<double>(), 97.39, 0.005);
  EXPECT_NEAR(j["coefficients"]["tilt"].get<double>(), 3.31, 0.005);
  EXPECT_NEAR(j["coefficients"]["tilt*edge"].get<double>(), -2.42, 0.005);
  EXPECT_NEAR(j["coefficients"]["speed^2"].get<double>(), -6.16, 0.005);
  for (const char* row : {"model", "residual", "lack_of_fit", "pure_error", "tilt", "edge*speed"})
    for (const char* k : {"ss", "df", "ms", "f", "p"}) EXPECT_TRUE(j["anova"][row].contains(k)) << row << "." << k;
  EXPECT_NEAR(j["anova"]["model"]["ss"].get<double>(), 639.15, 0.005);
  EXPECT_NEAR(j["anova"]["lack_of_fit"]["p"].get<double>(), 0.4303, 0.00005);
  EXPECT_NEAR(j["r2"].get<double>(), 0.9965, 0.00005);
  for (const char* k : {"r2_adj", "r2_pred", "cv_pct"}) EXPECT_TRUE(j.contains(k)) << k;
  // Linear and interaction models have only their own terms.
  ASSERT_EQ(run(kDoe + " fit --data " + kFix + "seed001_runs.csv --factors " + kFix +
                    "seed001_factors.yaml --response crushing_rate_pct --model linear --json",
                &out),
            0);
  const auto lin = nlohmann::json::parse(out);
  EXPECT_EQ(lin["coefficients"].size(), 4u);
  EXPECT_NEAR(lin["coefficients"]["tilt"].get<double>(), 3.31, 0.005);  // orthogonal design: same main effect
}

TEST(DoeCli, BadInputNamesTheProblemAndFails) {
  std::string out;
  // A response the runs do not have: the data refused (exit 3, docs/cli.md).
  EXPECT_EQ(run(kDoe + " fit --data " + kFix + "seed001_runs.csv --factors " + kFix +
                    "seed001_factors.yaml --response yield --json",
                &out),
            3);
  EXPECT_NE(out.find("column 'yield'"), std::string::npos) << out;
  // A model the tool does not know: the command line refused (exit 2).
  EXPECT_EQ(run(kDoe + " fit --data " + kFix + "seed001_runs.csv --factors " + kFix +
                    "seed001_factors.yaml --response crushing_rate_pct --model cubic",
                &out),
            2);
  EXPECT_NE(out.find("{linear,interaction,quadratic}"), std::string::npos) << out;
}

TEST(DoeCli, DesignThenRunIsResumable) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "tillage_doe_cli_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string out;
  ASSERT_EQ(run(kDoe + " design --factors " + kFix + "bed_factors.yaml --type full --out " + (dir / "d.csv").string(), &out),
            0)
      << out;
  const std::string cmd = kDoe + " run --scenario " + std::string(TILLAGE_SOURCE_DIR) +
                          "/tests/ros/fixtures/tiny_bed.yaml --factors " + kFix + "bed_factors.yaml --design " +
                          (dir / "d.csv").string() + " --response packing_fraction,particles --out " +
                          (dir / "runs").string() + " --jobs 2";
  ASSERT_EQ(run(cmd, &out), 0) << out;
  EXPECT_NE(out.find("4 points, 4 to run"), std::string::npos) << out;
  // Every point ran the fixture's 600 particles with the factor values written into its scenario.
  std::ifstream csv(dir / "runs" / "results.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, "run,friction,restitution,packing_fraction,particles");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_NE(line.find(",600"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 4);
  ASSERT_EQ(run(cmd, &out), 0) << out;
  EXPECT_NE(out.find("4 points, 0 to run"), std::string::npos) << out;
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// The same design run three ways - a local pool, two MPI ranks started by mpirun, a Slurm job
// array (its script run task by task as sbatch would, then `collect`) - gives the same table,
// byte for byte: each point is the same deterministic single-threaded run wherever it runs.
TEST(DoeCli, LocalMpiAndSlurmLaunchersGiveTheSameTable) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "tillage_doe_cli_launchers";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string out;
  ASSERT_EQ(run(kDoe + " design --factors " + kFix + "bed_factors.yaml --type full --out " + (dir / "d.csv").string(), &out),
            0)
      << out;
  const std::string args = " --scenario " + std::string(TILLAGE_SOURCE_DIR) + "/tests/ros/fixtures/tiny_bed.yaml --factors " +
                           kFix + "bed_factors.yaml --design " + (dir / "d.csv").string() +
                           " --response packing_fraction,particles --bed-cache ''";
  ASSERT_EQ(run(kDoe + " run" + args + " --jobs 2 --out " + (dir / "local").string(), &out), 0) << out;

  // OpenMPI refuses root unless told; CI runs as root.
  const std::string mpirun = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 --oversubscribe ";
  ASSERT_EQ(run(mpirun + kDoe + " run" + args + " --launcher mpi --out " + (dir / "mpi").string(), &out), 0) << out;
  EXPECT_NE(out.find("rank 1/2: 2 of 4 points, 2 to run"), std::string::npos) << out;
  EXPECT_NE(out.find("rank 0/2: 2 of 4 points, 2 to run"), std::string::npos) << out;
  EXPECT_NE(out.find("4 of 4 points finished"), std::string::npos) << out;
  EXPECT_TRUE(fs::is_empty(dir / "mpi" / ".ranks")) << "the ranks' markers were left behind";

  ASSERT_EQ(run(kDoe + " run" + args + " --launcher slurm --sbatch-option=--time=00:10:00 --out " + (dir / "slurm").string(),
                &out),
            0)
      << out;
  const fs::path script = dir / "slurm" / "tillage_doe.sbatch";
  ASSERT_TRUE(fs::exists(script)) << out;
  EXPECT_NE(file_text(script).find("#SBATCH --array=1-4\n"), std::string::npos);
  // Before the array has run, collect names what is missing and fails.
  EXPECT_EQ(run(kDoe + " collect --out " + (dir / "slurm").string(), &out), 1) << out;
  EXPECT_NE(out.find("not finished: points 1-4"), std::string::npos) << out;
  for (int task = 1; task <= 4; ++task)
    ASSERT_EQ(run("SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " + script.string(), &out), 0) << out;
  ASSERT_EQ(run(kDoe + " collect --out " + (dir / "slurm").string(), &out), 0) << out;

  const std::string local = file_text(dir / "local" / "results.csv");
  EXPECT_EQ(std::count(local.begin(), local.end(), '\n'), 5) << local;
  EXPECT_EQ(file_text(dir / "mpi" / "results.csv"), local);
  EXPECT_EQ(file_text(dir / "slurm" / "results.csv"), local);

  // Resuming: a second mpirun finds every point finished and runs none.
  ASSERT_EQ(run(mpirun + kDoe + " run" + args + " --launcher mpi --out " + (dir / "mpi").string(), &out), 0) << out;
  EXPECT_NE(out.find("rank 1/2: 2 of 4 points, 0 to run"), std::string::npos) << out;
  // Started outside mpirun, the mpi launcher says how to start it.
  EXPECT_EQ(run("env -u OMPI_COMM_WORLD_RANK -u PMI_RANK -u SLURM_PROCID " + kDoe + " run" + args +
                    " --launcher mpi --out " + (dir / "mpi2").string(),
                &out),
            3)
      << out;
  EXPECT_NE(out.find("mpirun -np N"), std::string::npos) << out;
  fs::remove_all(dir);
}

}  // namespace

namespace {

// Seed 000's calibration workflow on a CI-sized rig: a 25-run Box-Behnken over the four contact
// parameters, a quadratic fit, the setting solved for the target, the re-simulation there and the
// calibrated soil YAML. The re-simulated angle must fall within three residual standard
// deviations of the model's prediction (the heap of ~400 spheres is noisy).
TEST(DoeCli, CalibrateReposeRunsSeed000sWorkflowEndToEnd) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("tillage_cal_" + std::to_string(::getpid()));
  std::string log;
  ASSERT_EQ(run(kDoe + " calibrate-repose --scenario " + kFix + "tiny_repose.yaml --factors " + kFix +
                    "tiny_repose_factors.yaml --target 25 --center 1 --jobs 2 --bed-cache '' --out " + out.string(),
                &log),
            0)
      << log;
  std::ifstream design(out / "design" / "results.csv");
  int rows = -1;  // header
  for (std::string line; std::getline(design, line);) ++rows;
  EXPECT_EQ(rows, 25);  // 4 factors: 24 edge midpoints + 1 centre point
  const auto fit = nlohmann::json::parse(std::ifstream(out / "fit.json"));
  const YAML::Node cal = YAML::LoadFile((out / "calibrated_soil.yaml").string());
  EXPECT_NEAR(cal["predicted_angle_deg"].as<double>(), 25.0, 1e-3);
  EXPECT_LT(std::fabs(cal["achieved_angle_deg"].as<double>() - cal["predicted_angle_deg"].as<double>()),
            3.0 * fit["std_dev"].get<double>())
      << log;
  // The calibrated interaction carries the solved factors, inside their ranges.
  const YAML::Node soil = cal["interactions"][0];
  const std::vector<std::tuple<std::string, std::string, double, double>> f{{"surface_energy", "surface_energy", 0.0, 0.01},
                                                                            {"restitution", "restitution", 0.2, 0.5},
                                                                            {"rolling_friction", "rolling_friction", 0.1, 0.5},
                                                                            {"static_friction", "friction", 0.4, 0.9}};
  for (const auto& [factor, key, lo, hi] : f) {
    const double v = cal["factors"][factor].as<double>();
    EXPECT_GE(v, lo - 1e-12);
    EXPECT_LE(v, hi + 1e-12);
    EXPECT_DOUBLE_EQ(soil[key].as<double>(), v) << key;
  }
  // Not a repose scene: refused before anything runs.
  EXPECT_NE(run(kDoe + " calibrate-repose --scenario " + kFix + "../../../ros/fixtures/tiny_bed.yaml --factors " + kFix +
                    "tiny_repose_factors.yaml --target 25 --out " + out.string() + "_bad",
                &log),
            0);
  EXPECT_NE(log.find("not a repose scene"), std::string::npos) << log;
  std::filesystem::remove_all(out);
}

}  // namespace
