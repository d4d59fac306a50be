#include "doe/launch.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "dem/types.h"

namespace tillage::doe {

using dem::ConfigError;

Launcher parse_launcher(const std::string& name) {
  if (name == "local") return Launcher::local;
  if (name == "mpi") return Launcher::mpi;
  if (name == "slurm") return Launcher::slurm;
  throw ConfigError("--launcher = '" + name + "' is not known; allowed: local, mpi, slurm");
}

namespace {

// A whole number in [lo, hi] read from variable `name`.
int whole_number(const char* name, const char* text, long lo, long hi) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || v < lo || v > hi)
    throw ConfigError(std::string("environment variable ") + name + " = '" + text + "' is not a whole number in [" +
                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

struct RankVariables {
  const char* rank;
  const char* size;
  const char* job;       // may be null: no job token
  const char* job_step;  // appended as job.step when set
};

constexpr RankVariables kLaunchers[] = {
    {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE", "PMIX_NAMESPACE", nullptr},
    {"PMI_RANK", "PMI_SIZE", nullptr, nullptr},
    {"SLURM_PROCID", "SLURM_NTASKS", "SLURM_JOB_ID", "SLURM_STEP_ID"},
};

}  // namespace

std::optional<Rank> rank_from_environment(const Environment& get) {
  for (const RankVariables& v : kLaunchers) {
    const char* rank = get(v.rank);
    const char* size = get(v.size);
    if (!rank && !size) continue;
    if (!rank || !size)
      throw ConfigError(std::string("environment: ") + (rank ? v.size : v.rank) + " is not set but " +
                        (rank ? v.rank : v.size) + " is");
    Rank r;
    r.size = whole_number(v.size, size, 1, 1000000);
    r.rank = whole_number(v.rank, rank, 0, r.size - 1);
    if (v.job && get(v.job)) {
      r.job = get(v.job);
      if (v.job_step && get(v.job_step)) r.job += std::string(".") + get(v.job_step);
    }
    return r;
  }
  return std::nullopt;
}

std::vector<size_t> share_of(size_t points, const Rank& r) {
  std::vector<size_t> mine;
  for (size_t i = static_cast<size_t>(r.rank); i < points; i += static_cast<size_t>(r.size)) mine.push_back(i);
  return mine;
}

std::string index_ranges(const std::vector<size_t>& one_based) {
  std::ostringstream s;
  for (size_t k = 0; k < one_based.size();) {
    size_t end = k;
    while (end + 1 < one_based.size() && one_based[end + 1] == one_based[end] + 1) ++end;
    if (k > 0) s << ',';
    s << one_based[k];
    if (end > k) s << '-' << one_based[end];
    k = end + 1;
  }
  return s.str();
}

std::string shell_quote(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string sbatch_script(const SlurmJob& job) {
  if (job.points.empty()) throw ConfigError("slurm: no point left to run");
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by tillage_doe run --launcher slurm: one design point per array task.\n"
    << "# Submit with sbatch; when the array has ended: tillage_doe collect --out " << shell_quote(job.out) << "\n"
    << "#SBATCH --job-name=tillage_doe\n"
    << "#SBATCH --array=" << index_ranges(job.points) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << job.threads << "\n"
    << "#SBATCH --output=" << job.out << "/point_%a/slurm.log\n";
  for (const std::string& e : job.extra) s << "#SBATCH " << e << "\n";
  s << "set -eu\n"
    << "point=" << shell_quote(job.out) << "/point_${SLURM_ARRAY_TASK_ID}\n"
    << "# A point that has finished is not run again: a resubmitted array resumes.\n"
    << "if [ -f \"$point/metrics.json\" ]; then exit 0; fi\n"
    << "exec " << shell_quote(job.runner) << " \"$point/scenario.yaml\" --out \"$point\" --threads " << job.threads
    << " --bed-cache " << shell_quote(job.bed_cache) << " --quiet > \"$point/run.log\" 2>&1\n";
  return s.str();
}

}  // namespace tillage::doe
