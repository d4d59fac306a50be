// Headless runner: the same core as the ROS nodes, without a master (batch and DOE use).
//   tillage_run <scenario.yaml> [--profile P] [--out DIR] [--threads T] [--bed-cache DIR] [--quiet]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "scene/runner.h"

namespace {
int usage() {
  std::cerr << "usage: tillage_run <scenario.yaml> [--profile quick|standard|fine|...] [--out DIR] "
               "[--threads T] [--bed-cache DIR (default results/bed_cache; '' = none)] [--particles] [--quiet]\n";
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::string path, profile, out = "results/run", bed_cache = "results/bed_cache";
  int threads = 0;
  bool quiet = false, particles = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--profile") profile = value();
      else if (a == "--out") out = value();
      else if (a == "--threads") threads = std::stoi(value());
      else if (a == "--quiet") quiet = true;
      else if (a == "--bed-cache") bed_cache = value();
      else if (a == "--particles") particles = true;
      else if (a == "-h" || a == "--help") return usage();
      else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
      else if (path.empty()) path = a;
      else throw std::invalid_argument("more than one scenario file given");
    } catch (const std::exception& e) {
      std::cerr << "tillage_run: " << e.what() << "\n";
      return usage();
    }
  }
  if (path.empty()) return usage();
  try {
    tillage::scene::Scenario s = tillage::scene::load_scenario(path, profile);
    if (threads > 0) s.run.threads = threads;
    tillage::scene::ScenarioRunner runner(s, bed_cache);
    runner.prepare();
    if (!quiet)
      std::cout << "tillage_run: " << s.name << " (profile " << s.profile << "), "
                << runner.simulation().particles().size() << " particles, dt "
                << runner.simulation().dt() << " s\n";
    const auto start = std::chrono::steady_clock::now();
    // Progress from where the run part starts (after bed preparation for a tillage pass).
    const double begin = runner.time(), end = runner.end_time(), chunk = (end - begin) / 20.0;
    double target = begin;
    while (runner.advance_to(target += chunk)) {
      if (quiet) continue;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double done = runner.time() - begin, rtf = done / std::max(wall, 1e-9);
      std::printf("  %5.1f %% of %.3g s simulated, real-time factor %.3g, about %.0f s left\n", 100.0 * done / (end - begin),
                  end - begin, rtf, (end - runner.time()) / std::max(rtf, 1e-12));
      std::fflush(stdout);
    }
    const auto metrics = runner.metrics();
    if (particles) tillage::scene::write_particles_csv(out, runner.simulation().particles());
    tillage::scene::write_run_outputs(out, runner, metrics);
    if (!quiet) {
      for (const auto& m : metrics) std::printf("  %-24s %.6g\n", m.key.c_str(), m.value);
      std::cout << "tillage_run: outputs in " << out << "/metrics.json and " << out << "/timeseries.csv\n";
    }
    return 0;
  } catch (const tillage::dem::ConfigError& e) {
    std::cerr << "tillage_run: configuration error: " << e.what() << "\n";
    return 3;
  } catch (const tillage::dem::StabilityError& e) {
    std::cerr << "tillage_run: run stopped: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "tillage_run: error: " << e.what() << "\n";
    return 1;
  }
}
