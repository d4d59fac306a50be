// Runs a scenario step by step. Both the headless tillage_run and the ROS soil_dem_node drive this
// same object (the node advances it one control tick at a time on /clock), so both produce the
// same metrics for the same scenario and profile.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scene/bed_preparation.h"
#include "scene/metric.h"
#include "scene/repose_rig.h"
#include "scene/scene_builder.h"
#include "scene/tillage_pass.h"

namespace tillage::scene {

struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

class ScenarioRunner {
 public:
  // bed_cache: folder of prepared beds reused across runs ("" = prepare every time).
  explicit ScenarioRunner(Scenario s, std::string bed_cache = "");
  // Tillage passes: the implement_hitch poses come from outside (soil_dem_node: TF from
  // tractor_hitch_node) instead of the pass's own kinematics; set before prepare().
  // `first_pose()` runs once the bed is ready, before the tools are placed, and returns the pose at
  // machine time 0; later poses go in through add_hitch_pose before advancing to their tick.
  void use_external_hitch(std::function<machine::HitchPose()> first_pose) { first_pose_ = std::move(first_pose); }
  void add_hitch_pose(double machine_t, const machine::HitchPose& p) {
    if (!pass_) throw std::logic_error("add_hitch_pose: the scenario has no tillage pass (or prepare() was not called)");
    pass_->add_hitch_pose(machine_t, p);
  }
  ~ScenarioRunner();
  // Builds the scene (throws ConfigError on bad parameters, before any output is written).
  void prepare();
  // Advances the simulation to at least sim time t (or to the end). Returns false once finished.
  bool advance_to(double t);
  bool finished() const { return finished_; }
  double time() const;
  double end_time() const { return pass_ ? pass_->end_time() : rig_ ? rig_->end_time() : scenario_.run.settle_time; }
  double start_time() const { return pass_ ? pass_->start_time() : 0.0; }  // when the machine starts
  const TillagePass* pass() const { return pass_.get(); }
  const ReposeRig* rig() const { return rig_.get(); }
  const BedReport& bed() const { return bed_; }
  const Scenario& scenario() const { return scenario_; }
  dem::Simulation& simulation() { return *sim_; }
  const dem::Simulation& simulation() const { return *sim_; }
  std::vector<Metric> metrics() const;
  std::vector<std::string> active_modules() const;
  const TimeSeries& timeseries() const { return series_; }

  // Checkpoints (docs/reliability.md). The scenario file the Scenario was loaded from: a
  // checkpoint names it and its fingerprint, and resume refuses other inputs.
  void set_source(const std::string& scenario_path) { source_ = scenario_path; }
  // Writes the whole state of the run at this step to `file`, atomically (a reader finds the
  // previous checkpoint or this one, whole). `labels`: the caller's own settings, returned by
  // read_checkpoint_info.
  void save_checkpoint(const std::string& file, const std::map<std::string, std::string>& labels = {}) const;
  // Instead of prepare(): rebuilds the scene from the scenario and continues from the
  // checkpoint. The run then takes the very steps the run that wrote it would have taken, and
  // ends with the same outputs bit for bit (on the same thread count, which the runner uses inside
  // each of its calls and restores after).
  void resume(const std::string& file);
  // Checked before every step of advance_to; when it returns true advance_to returns early
  // (interrupted() tells), so the caller can checkpoint between any two steps.
  void set_interrupt(std::function<bool()> check) { interrupt_ = std::move(check); }
  // Hears the bed preparation's stages as prepare() goes through them (a prepared bed from the
  // cache says nothing).
  void set_prepare_progress(PrepareProgress progress) { prepare_progress_ = std::move(progress); }
  bool interrupted() const { return interrupted_; }

 private:
  template <class Archive>
  void carry_state(Archive& a);
  void restore(const dem::StateReader& r);  // resume()'s state after its checks
  bool draft_controlled() const;
  void record_row();
  Scenario scenario_;
  std::string bed_cache_;
  std::unique_ptr<dem::Simulation> sim_;
  std::unique_ptr<TillagePass> pass_;
  std::unique_ptr<ReposeRig> rig_;
  std::function<machine::HitchPose()> first_pose_;
  BedReport bed_;
  TimeSeries series_;
  double next_output_ = 0.0;
  bool finished_ = false;
  bool rested_ = false;
  int threads_ = 0;  // OpenMP threads inside each call (the scenario's or the checkpoint's; 0: the caller's)
  double wall_seconds_ = 0.0;
  double preparation_seconds_ = 0.0;
  std::string source_;
  std::function<bool()> interrupt_;
  PrepareProgress prepare_progress_;
  bool interrupted_ = false;
};

// What a checkpoint says of the run that wrote it, read without building the scene.
struct CheckpointInfo {
  std::string scenario_path, profile, scenario;
  int threads = 0;
  double time = 0.0, end_time = 0.0;  // simulated s
  std::map<std::string, std::string> labels;
};
CheckpointInfo read_checkpoint_info(const std::string& file);
// Hex fingerprint of the files a scenario run reads: the scenario file and, with a machine, the
// tractor and implement files (a tool link's mesh is checked on its own when resuming).
std::string inputs_fingerprint(const std::string& scenario_path, const Scenario& s);

// Writes metrics.json, timeseries.csv and figure_data.json (scene/run_figures.h) into dir (created
// if missing). Files are written under temporary names and renamed only when complete, so a failed
// run leaves no complete-looking file.
// `metrics` is runner.metrics(), computed once by the caller (it samples the bed, not free).
void write_run_outputs(const std::string& dir, const ScenarioRunner& runner, const std::vector<Metric>& metrics);
// particles.csv: id, position, initial position, radius, layer tag of every sphere (post-processing),
// and in a tillage scene with bonds the number of bonds each lost in the pass (bonds_lost).
void write_particles_csv(const std::string& dir, const ScenarioRunner& runner);

}  // namespace tillage::scene
