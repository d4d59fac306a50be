// The tillage part of a run: the implement's URDF links become DEM tool links carried by the
// hitch kinematics, the depth controller is fed the draft at every control tick, the loads are
// sampled, and the papers' metrics are taken from the prepared and the tilled bed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "machine/machine_kinematics.h"
#include "machine/urdf_collision.h"
#include "metrics/bed_metrics.h"
#include "metrics/field_rows.h"
#include "metrics/strip_walls.h"
#include "metrics/tillage_metrics.h"
#include "scene/metric.h"
#include "scene/scenario.h"

namespace tillage::scene {

struct LoadSample {
  double time = 0;  // s since the pass started
  double draft = 0, vertical = 0, lateral = 0;  // N: soil on the implement, -x, +z, +y
  double depth = 0;                             // m, depth reference below the surface
  double power = 0;                             // W: drawbar (draft x speed) + shafts
  double shaft_torque = 0;                      // N m, soil on the driven shafts (sum)
  double passive_speed = 0;                     // rad/s, mean |spin| of passive joints in contact
  double front = 0;                             // m, bin x of the foremost soil-working point
};

class TillagePass {
 public:
  // `sim` holds the prepared bed; surface: its height in the bin frame (m). The tools ride on
  // implement_hitch poses sampled at the control ticks (whole nanoseconds of machine time) and
  // interpolated between them. With `external_first` (the pose at machine time 0), every later
  // sample must come through add_hitch_pose (soil_dem_node: TF from tractor_hitch_node, which
  // also runs the depth controller); otherwise the pass samples its own machine kinematics.
  TillagePass(const Scenario& s, dem::Simulation& sim, double surface,
              std::optional<machine::HitchPose> external_first = std::nullopt);
  // The DEM world frame of the map frame (z = 0 on the prepared surface).
  Eigen::Isometry3d world_from_map() const;
  double start_time() const { return t0_; }
  // The pass ends after run.tillage_time, or earlier once the implement's foremost point comes
  // within run.stop_before_wall (at least two particle radii) of the front wall (it must not pin
  // soil against it). The loads are averaged over the samples after the steady_fraction start
  // whose front is at least metrics.wall_clearance short of the front wall.
  double end_time() const;
  // With run.rest_after_pass the machine stops where the pass ends and the run goes on until the
  // soil is at rest (or the longest rest is over); the soil metrics are read then.
  double pass_end_time() const { return stopped_at_ >= 0 ? stopped_at_ : t0_ + scenario_.run.tillage_time; }
  bool resting() const;
  bool finished() const { return rested_at_ >= 0; }
  // The pose at the next control tick (machine time, s), from outside.
  void add_hitch_pose(double machine_t, const machine::HitchPose& p);
  // Called before every DEM step: the step needs the pose of the first tick ahead of it; with its
  // own kinematics the pass ticks the depth controller and samples it, with external poses a
  // missing one is an error (the DEM never steps on a pose that has not arrived).
  void before_step();
  // Called after every DEM step: samples the loads on control ticks.
  void after_step();
  const std::vector<LoadSample>& samples() const { return samples_; }
  // Whether the loads of a sample count in the averages (the steady window of end_time's comment).
  bool in_load_window(const LoadSample& s) const;
  std::vector<Metric> metrics() const;
  const machine::MachineKinematics& machine() const { return *machine_; }
  std::vector<std::string> modules() const;
  // URDF joint of each tool link (index as in the ToolSet; "" for fixed links).
  const std::vector<std::string>& joint_of_link() const { return joint_of_link_; }
  // Moving joints of the machine's other repeats (machine.tool_links picks one in a periodic bin)
  // and the simulated tool link each one copies.
  struct RepeatJoint {
    std::string joint;
    size_t link;
  };
  const std::vector<RepeatJoint>& repeat_joints() const { return repeat_joints_; }
  // Seed 003's markers (scenario markers:): each weed and seedling, where it started and how it ended.
  struct Marker {
    bool seedling = false;
    uint32_t id = 0;          // the weed's grain, or the seedling stem's lowest sphere (its root)
    dem::Vec3 start;          // that grain's position before the pass
    double ground = 0.0;      // the profile's height at it before the pass (m)
    double height = 0.0;      // seedling: how far the stem stands above that ground (m)
    bool struck = false;      // seedling: a tool touched the stem during the pass
    double cover = 0.0;       // weed: the resting soil over its grain's top before the pass (m)
  };
  const std::vector<Marker>& markers() const { return markers_; }
  // Every marker's fate at the pass's end (the soil at rest), in the order of markers().
  std::vector<metrics::Fate> marker_fates() const;
  // Per particle: marker 0 (none), 1 (a weed's grain) or 2 (a seedling stem's sphere), and that
  // marker's fate now (metrics::Fate as a number); both empty when the scene has no markers.
  struct ParticleMarks {
    std::vector<uint8_t> marker, fate;
  };
  ParticleMarks particle_marks() const;
  // The strip's walls at each surface station as strip_width_mm reads them (nullopt: not read
  // there); empty when the scene reads no walls (metrics.surface.wall_depth).
  std::vector<std::optional<metrics::StripWalls>> strip_walls(const dem::Particles& p) const;
  // Checkpoints: the pass's clock and ticks, the pose samples the tools ride on, the controller,
  // and every accumulator the metrics read (listed once, in carry_state, for both directions).
  void save_state(dem::StateWriter& w) const;
  void load_state(const dem::StateReader& r);
  // The bonds the pass broke (particle indices now; the scene must have bonds).
  std::vector<metrics::IndexPair> bonds_broken_in_pass(const dem::Particles& p) const;

 private:
  template <class Archive>
  void carry_state(Archive& a);
  LoadSample sample() const;
  void stop_machine();
  // The load samples of the steady window, one series per load; ConfigError if too few.
  struct SteadyLoads {
    std::vector<double> times, draft, vertical, lateral, depth, power, torque, spin;
  };
  double steady_window_start() const;  // s of the run
  SteadyLoads steady_loads() const;
  std::vector<Metric> load_metrics() const;
  std::vector<Metric> rest_metrics() const;
  std::vector<Metric> inversion_metrics(const dem::Particles& p) const;
  std::vector<Metric> crushing_metrics(const dem::Particles& p) const;
  // Which particles lost a bond in the pass.
  std::vector<char> lost_bond_in_pass(const dem::Particles& p, const std::vector<metrics::IndexPair>& broken) const;
  std::vector<char> lost_bond_in_pass(const dem::Particles& p) const;
  std::vector<Metric> surface_metrics(const dem::Particles& p, const std::vector<char>& on_bed) const;
  std::vector<Metric> ridge_metrics(const dem::Particles& p, const std::vector<char>& on_bed) const;
  std::vector<Metric> fall_rate_metrics(const dem::Particles& p) const;
  std::vector<Metric> marker_metrics() const;
  std::vector<Metric> hilling_metrics(const dem::Particles& p, const std::vector<char>& on_bed) const;
  // Parts of the constructor: the URDF links that become tools (and the repeats that follow
  // them), the tools themselves, and the bed's state before the pass.
  std::vector<machine::LinkCollision> select_tool_links(const machine::MachineSpec& spec,
                                                        std::vector<machine::LinkCollision> links);
  void add_tools(const machine::MachineSpec& spec, const std::vector<machine::LinkCollision>& links, double r_max);
  void record_before_pass();
  void place_markers();
  std::vector<char> soil_mask(const std::vector<char>& on_bed) const;  // resting soil: no stems
  const Scenario& scenario_;
  dem::Simulation& sim_;
  double surface_, t0_;
  double ground_;  // the machine's ground: where its working depth is measured from (map z = 0)
  std::shared_ptr<machine::MachineKinematics> machine_;
  std::shared_ptr<dem::SampledTrajectory> carrier_;
  bool external_ = false;
  int64_t period_ns_ = 0;
  int64_t next_pose_tick_ = 1;
  double last_pose_time_ = 0.0;  // machine time of the newest pose sample
  std::vector<std::string> joint_of_link_;
  std::vector<RepeatJoint> repeat_joints_;
  std::vector<LoadSample> samples_;
  double next_tick_;
  double volume_before_ = 0.0;
  std::vector<Marker> markers_;
  std::unordered_map<uint32_t, size_t> stem_of_;  // stem sphere id -> its marker
  std::vector<std::vector<double>> crest_before_;  // surface profiles at the stations, before the pass
  std::vector<double> other_volumes_before_;
  bool stopped_machine_ = false;
  double rested_at_ = -1.0;
  size_t breaks_before_ = 0;
  double stopped_at_ = -1.0;
  double front_limit_ = 0.0;
  double front() const;
};


}  // namespace tillage::scene
