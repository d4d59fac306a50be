// Headless runner: the same core as the ROS nodes, without a master (batch and DOE use).
// Options: tillage_run --help (docs/cli.md).
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "scene/run_figures.h"
#include "scene/runner.h"
#include "scene/vtk_output.h"
#include "tools/cli.h"

namespace {

// SIGINT/SIGTERM during the run set a flag the runner checks before every step: the run stops
// between two steps, writes a checkpoint and exits 128 + the signal. During the preparation
// (nothing to checkpoint yet) they end the process at once with a message.
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_running = 0;

void on_signal(int sig) {
  if (!g_running) {
    const char msg[] = "tillage_run: interrupted while preparing the scene: no checkpoint to resume from (prepared beds stay in --bed-cache)\n";
    [[maybe_unused]] const ssize_t w = ::write(2, msg, sizeof msg - 1);
    ::_exit(128 + sig);
  }
  g_signal = sig;
}

const char* kCheckpointFile = "checkpoint.tsckpt";

// The overrides travel in the checkpoint's labels, one per line.
std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<tillage::config::Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<tillage::config::Override> out;
  for (const auto& s : sets) {
    if (s.find('\n') != std::string::npos) throw tillage::dem::ConfigError("--set '" + s + "': one line per override");
    out.push_back(tillage::config::parse_override(s));
  }
  return out;
}

struct CheckpointOptions {
  double every = 0.0;  // wall-clock s between checkpoints; 0: only on a signal
  std::string dir;     // "" : OUT/checkpoint
  std::string resume;  // a checkpoint folder to continue from
};

struct RunOptions {
  std::string path, profile, out = "results/run", bed_cache = "results/bed_cache";
  std::vector<std::string> sets;  // KEY=VALUE overrides (config/overrides.h)
  int threads = 0;
  bool quiet = false, particles = false, vtk = false, no_figures = false, print_resolved = false;
  double vtk_every = 0.05;
  CheckpointOptions ck;
};

// Resuming: the run's scenario, profile, threads and folders come from its checkpoint; an option
// given that differs from the checkpoint's is refused.
std::string adopt_checkpoint(RunOptions& o, const CLI::App& app) {
  const std::string file = (std::filesystem::path(o.ck.resume) / kCheckpointFile).string();
  tillage::scene::CheckpointInfo resumed = tillage::scene::read_checkpoint_info(file);
  const auto refuse = [&](const std::string& what) {
    throw tillage::dem::ConfigError("--resume " + o.ck.resume + ": " + what + " differs from the checkpoint's; leave it out to resume");
  };
  const auto given = [&](const char* name) { return app.get_option(name)->count() > 0; };
  if (!o.path.empty() && std::filesystem::absolute(o.path).lexically_normal() != resumed.scenario_path) refuse("the scenario file");
  if (given("--profile") && o.profile != resumed.profile && !(o.profile.empty() && resumed.profile == "default")) refuse("--profile");
  if (given("--threads") && o.threads != resumed.threads) refuse("--threads");
  if (given("--set") && join_lines(o.sets) != resumed.labels["set"]) refuse("--set");
  o.sets = split_lines(resumed.labels["set"]);
  o.path = resumed.scenario_path;
  o.profile = resumed.profile;
  o.threads = resumed.threads;
  if (!given("--out")) o.out = resumed.labels["out"];
  if (!given("--checkpoint-every") && !resumed.labels["checkpoint_every"].empty()) o.ck.every = std::stod(resumed.labels["checkpoint_every"]);
  if (o.ck.dir.empty()) o.ck.dir = o.ck.resume;
  return file;
}

// Prints the bed preparation as it goes: each stage when it starts, then every 10 s of wall time
// with its share done and the time left at its pace so far, and how long the stage took when the
// next one starts.
tillage::scene::PrepareProgress bed_progress_printer() {
  struct State {
    std::string stage;
    std::chrono::steady_clock::time_point stage_start, last;
  };
  auto st = std::make_shared<State>();
  return [st](const std::string& stage, double done) {
    const auto now = std::chrono::steady_clock::now();
    const bool fresh = stage != st->stage;
    if (fresh && !st->stage.empty())
      std::printf("  bed: %s took %.0f s\n", st->stage.c_str(), std::chrono::duration<double>(now - st->stage_start).count());
    if (fresh) {
      st->stage = stage;
      st->stage_start = now;
    } else if (now - st->last < std::chrono::seconds(10)) {
      return;
    }
    st->last = now;
    const double spent = std::chrono::duration<double>(now - st->stage_start).count();
    if (fresh || !(done > 0.0)) std::printf("  bed: %s, %5.1f %%\n", stage.c_str(), 100.0 * done);
    else std::printf("  bed: %s, %5.1f %%, about %.0f s left\n", stage.c_str(), 100.0 * done, spent * (1.0 - done) / done);
    std::fflush(stdout);
  };
}

// Runs from where the run part starts (after bed preparation for a tillage pass) to the end,
// stopping for 20 progress reports, for checkpoints (every `every` wall-clock s, and on a signal)
// and, with `frames`, a ParaView frame every `frame_every` s of simulated time and at the end.
// Where the run stops changes none of its steps. Returns the exit code of a signalled stop, or 0.
int run_to_end(tillage::scene::ScenarioRunner& runner, const RunOptions& o, const std::string& checkpoint_file,
               tillage::scene::VtkSeries* frames) {
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  double next_checkpoint = o.ck.every;
  runner.set_interrupt([&] { return g_signal != 0 || (o.ck.every > 0.0 && wall() >= next_checkpoint); });
  const std::map<std::string, std::string> labels{
      {"out", o.out}, {"checkpoint_every", std::to_string(o.ck.every)}, {"set", join_lines(o.sets)}};
  const double begin = runner.time(), end = runner.end_time(), chunk = (end - begin) / 20.0;
  const double half_step = 0.5 * runner.simulation().dt();
  const auto frame = [&]() { frames->write_frame(runner.simulation(), runner.time() - runner.start_time(), runner.pass()); };
  double next_report = begin + chunk, next_frame = begin + o.vtk_every;
  if (frames) frame();
  for (bool more = true; more;) {
    more = runner.advance_to(frames ? std::min(next_report, next_frame) : next_report);
    if (runner.interrupted()) {
      runner.save_checkpoint(checkpoint_file, labels);
      if (g_signal) {
        std::cerr << "tillage_run: interrupted by " << (g_signal == SIGINT ? "SIGINT" : "SIGTERM") << " at t = " << runner.time()
                  << " s of " << end << " s; checkpoint written to " << checkpoint_file << "\n"
                  << "tillage_run: resume with: tillage_run --resume " << o.ck.dir << "\n";
        return 128 + g_signal;
      }
      next_checkpoint = wall() + o.ck.every;
      more = true;
      continue;
    }
    if (frames && (runner.time() >= next_frame - half_step || !more)) {
      frame();
      while (next_frame <= runner.time() + half_step) next_frame += o.vtk_every;
    }
    if (!more || runner.time() < next_report - half_step) continue;
    next_report += chunk;
    if (o.quiet) continue;
    const double done = runner.time() - begin, rtf = done / std::max(wall(), 1e-9);
    std::printf("  %5.1f %% of %.3g s simulated, real-time factor %.3g, about %.0f s left\n", 100.0 * done / (end - begin),
                end - begin, rtf, (end - runner.time()) / std::max(rtf, 1e-12));
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  RunOptions o;
  tillage::tools::Cli cli("tillage_run", "Runs one scenario headless (no ROS master) and writes its outputs into --out.");
  CLI::App& app = cli.app();
  app.add_option("scenario", o.path, "scenario YAML (config/scenarios/NAME.yaml); with --resume, the checkpoint's");
  app.add_option("--profile", o.profile, "named profile of the scenario merged over its base (quick, standard, fine, ci, ...)");
  app.add_option("--set", o.sets, "KEY=VALUE: sets a dotted scenario key over the profile (repeatable; machine.speed_kmh=4.5, "
                               "interactions.0.restitution=0.3, time_step={rayleigh_fraction: 0.1})");
  app.add_flag("--print-resolved", o.print_resolved,
               "print the scenario this run would read (profile merged, --set applied, file names absolute) as YAML, and exit");
  app.add_option("--out", o.out, "output folder (metrics.json, timeseries.csv, ...)");
  app.add_option("--threads", o.threads, "OpenMP threads (0: the scenario's run.threads, else all)")->check(CLI::Range(0, 1024));
  app.add_option("--bed-cache", o.bed_cache, "folder of prepared beds reused across runs ('' = prepare every time)");
  app.add_flag("--particles", o.particles, "also write particles.csv (every sphere's position, initial position, radius, layer; bonds lost in the pass)");
  app.add_flag("--vtk", o.vtk, "also write ParaView frames (vtk/*.vtp: particles, tools, bin) and their collection run.pvd");
  CLI::Option* every = app.add_option("--vtk-every", o.vtk_every, "s of simulated time between ParaView frames (implies --vtk)")
                           ->check(CLI::Range(1e-6, 1e3));
  app.add_flag("--no-figures", o.no_figures, "draw no PNGs of the run (loads.png, surface.png, ...: tools/plot_run.py)");
  app.add_option("--checkpoint-every", o.ck.every,
                 "wall-clock s between checkpoints (0: only on SIGINT/SIGTERM, which write one and exit 128 + signal)")
      ->check(CLI::Range(0.0, 1e9));
  app.add_option("--checkpoint-dir", o.ck.dir, "folder of the checkpoint (default OUT/checkpoint)");
  app.add_option("--resume", o.ck.resume, "continue the run whose checkpoint folder this is (its scenario, profile, threads, out)");
  app.add_flag("--quiet", o.quiet, "print nothing but errors");
  if (const auto code = cli.parse(argc, argv)) return *code;
  if (o.path.empty() && o.ck.resume.empty()) return cli.usage_error("scenario is required (a scenario file, or --resume DIR)");
  o.vtk = o.vtk || every->count() > 0;
  return cli.run([&]() {
    const std::string resume_file = o.ck.resume.empty() ? "" : adopt_checkpoint(o, app);
    if (o.ck.dir.empty()) o.ck.dir = (std::filesystem::path(o.out) / "checkpoint").string();
    const std::string checkpoint_file = (std::filesystem::path(o.ck.dir) / kCheckpointFile).string();
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);

    const std::vector<tillage::config::Override> overrides = parse_overrides(o.sets);
    if (o.print_resolved) {
      YAML::Emitter e;
      e << tillage::scene::resolve_scenario_yaml(o.path, o.profile, overrides);
      std::cout << e.c_str() << "\n";
      return 0;
    }
    tillage::scene::Scenario s = tillage::scene::load_scenario(o.path, o.profile, overrides);
    if (o.threads > 0) s.run.threads = o.threads;
    tillage::scene::ScenarioRunner runner(s, o.bed_cache);
    runner.set_source(o.path);
    if (!o.quiet) runner.set_prepare_progress(bed_progress_printer());
    const auto prepare_start = std::chrono::steady_clock::now();
    if (resume_file.empty()) runner.prepare();
    else runner.resume(resume_file);
    if (!o.quiet && resume_file.empty())
      std::printf("tillage_run: bed %s in %.0f s\n", runner.bed().from_cache ? "loaded from the cache" : "prepared",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - prepare_start).count());
    g_running = 1;
    if (!o.quiet)
      std::cout << "tillage_run: " << s.name << " (profile " << s.profile << "), " << runner.simulation().particles().size()
                << " particles, dt " << runner.simulation().dt() << " s"
                << (resume_file.empty() ? "" : ", resumed from " + resume_file + " at t = " + std::to_string(runner.time()) + " s")
                << "\n";
    std::optional<tillage::scene::VtkSeries> frames;
    if (o.vtk) frames.emplace(o.out, s.bin);
    else tillage::scene::VtkSeries::remove(o.out);  // an earlier run's frames are not this run's
    if (const int stopped = run_to_end(runner, o, checkpoint_file, frames ? &*frames : nullptr)) return stopped;
    const auto metrics = runner.metrics();
    if (frames) frames->finish();
    if (o.particles) tillage::scene::write_particles_csv(o.out, runner);
    tillage::scene::write_run_outputs(o.out, runner, metrics);
    std::filesystem::remove(checkpoint_file);  // the run is complete: nothing is left to resume
    if (!o.quiet)
      for (const auto& m : metrics) std::printf("  %-24s %.6g\n", m.key.c_str(), m.value);
    // The run is complete without its pictures: a failure to draw them is reported, not fatal.
    std::string log;
    if (!o.no_figures && tillage::scene::render_run_figures(o.out, &log) != 0)
      std::cerr << "tillage_run: warning: the run's pictures were not drawn:\n" << log;
    if (!o.quiet) std::cout << "tillage_run: outputs in " << o.out << " (metrics.json, timeseries.csv, *.png)\n";
    return 0;
  });
}
