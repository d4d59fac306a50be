// Where the points of a designed experiment run: on this machine (a pool of processes), across
// the ranks of an MPI job (each rank takes every size-th point, rank 0 gathers the table), or as a
// Slurm job array (one point per array task, then a collect step). The process handling lives in
// tillage_doe; this is the part a test can check without starting a job: which rank this process
// is, which points are its share, and the batch script.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tillage::doe {

enum class Launcher { local, mpi, slurm };
Launcher parse_launcher(const std::string& name);  // ConfigError naming --launcher and the choices

struct Rank {
  int rank = 0;
  int size = 1;
  std::string job;  // the same in every rank of one job, different between jobs ("" if unknown)
};

// This process's rank from the environment its launcher sets: OpenMPI (OMPI_COMM_WORLD_RANK,
// OMPI_COMM_WORLD_SIZE, PMIX_NAMESPACE), MPICH's Hydra (PMI_RANK, PMI_SIZE), Slurm's srun
// (SLURM_PROCID, SLURM_NTASKS, SLURM_JOB_ID.SLURM_STEP_ID). nullopt when none is set; a value
// that is not a rank of its size is a ConfigError naming the variable.
using Environment = std::function<const char*(const char*)>;
std::optional<Rank> rank_from_environment(const Environment& get);

// The points (indices into the design, 0-based) rank r of `size` runs: every size-th, starting at
// r. Decided from the design alone, so ranks that look at finished points at different moments
// still split the work the same way.
std::vector<size_t> share_of(size_t points, const Rank& r);

// 1-based point numbers as Slurm's --array takes them: "1-3,5,7-9".
std::string index_ranges(const std::vector<size_t>& one_based);

struct SlurmJob {
  std::string runner;               // tillage_run, absolute
  std::string out;                  // the design's folder, absolute; point k runs in out/point_k
  std::string bed_cache;            // '' = none
  std::vector<size_t> points;       // 1-based point numbers to run
  int threads = 1;                  // per point
  std::vector<std::string> extra;   // further sbatch options, e.g. --time=02:00:00
};
// The sbatch script of a job array with one point per task; a task whose point already has its
// metrics.json ends at once, so a resubmitted array resumes.
std::string sbatch_script(const SlurmJob& job);

// A word for a POSIX shell: single-quoted, with single quotes escaped.
std::string shell_quote(const std::string& word);

}  // namespace tillage::doe
