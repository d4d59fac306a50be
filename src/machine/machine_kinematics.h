// Tractor + hitch + implement as functions of simulated time: the `machine:` section of a
// scenario, and the kinematics tractor_hitch_node publishes (poses and joint states). ROS-free.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "dem/tool.h"
#include "machine/implement_pose.h"
#include "machine/tractor.h"
#include "machine/tractor_config.h"

namespace tillage::config {
class YamlReader;
}

namespace tillage::machine {

struct DriveSpec {
  std::string joint;        // an implement joint turned by the PTO
  double gear_ratio = 1.0;  // rotor speed = PTO speed / gear_ratio
};

struct MachineSpec {
  std::string tractor_file;    // resolved path of the tractor YAML
  std::string implement_file;  // resolved path of the implement URDF
  double speed = 0.0;          // m/s (the YAML gives speed_kmh)
  double ramp_time = 0.0;      // s
  dem::Vec3 start = dem::Vec3::Zero();  // base_link at t = 0 in map (on the ground, z = surface height)
  bool start_given = false;             // else the runner starts the implement just behind the bin
  DepthControl depth;          // working_depth is the depth reference's depth below the surface
  double pto_rpm = 0.0;        // 0: PTO off
  std::vector<DriveSpec> drives;
  std::string tool_material = "steel";  // material of every tool link
  double bearing_friction = 0.5;        // N m, Coulomb torque of each passive bearing
  std::string broad_phase = "bullet_bvh";  // tool-triangle candidates: bullet_bvh or grid
  // URDF links that become DEM tools (empty: every link with collision geometry). A bin periodic
  // across holds one repeat of a machine built of repeats; list that repeat's links.
  std::vector<std::string> tool_links;
  // With bin.periodic_y, required: repeat (tool_links are one repeat, acting in every period)
  // or section (the links are the whole machine, wider than the bin; dem::PeriodicTools).
  std::optional<dem::PeriodicTools> periodic_tools;
};

// Reads the scenario's `machine:` section; relative file names are taken from `base_dir`.
MachineSpec read_machine_spec(config::YamlReader& r, const std::string& base_dir);

// The same file names made absolute in a `machine:` section's YAML (a copy saved elsewhere).
void make_machine_files_absolute(YAML::Node machine, const std::string& base_dir);

// Unless the start was given in full (auto_start_x: false), moves start.x so that the implement's
// foremost collision point is 10 mm behind map x = 0 (the bin's rear wall) at t = 0. The soil and
// the tractor nodes both call this, so they agree on where the machine is.
MachineSpec resolve_start(MachineSpec spec);
// package://tillage_sim/ of an implement URDF: the folder above the URDF's own.
std::string package_root_of(const std::string& urdf_path);

struct JointSample {
  std::vector<std::string> names;
  std::vector<double> positions, velocities;
};

struct MachineState {
  double time = 0.0;
  Eigen::Isometry3d base_in_map = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d implement_in_base = Eigen::Isometry3d::Identity();  // implement_hitch in base_link
  HitchState hitch;
  double distance = 0.0, velocity = 0.0;
  double depth = 0.0;  // of the depth reference below the surface
  JointSample tractor_joints, implement_joints;
};

class MachineKinematics {
 public:
  // depth_reference: the implement's depth reference in its implement_hitch frame.
  MachineKinematics(MachineSpec spec, TractorGeometry tractor, const dem::Vec3& depth_reference);
  // Loads the tractor YAML and reads the depth reference from the implement URDF.
  static MachineKinematics load(const MachineSpec& spec);

  // Advances the depth controller to time t with the draft measured since the last call (N);
  // position and float modes ignore the draft. Times must not decrease.
  void advance(double t, double measured_draft = 0.0);
  MachineState state() const { return state_at(time_); }
  // The state at time t with the rockshaft where the controller last left it.
  MachineState state_at(double t) const;
  const dem::Vec3& depth_reference() const { return reference_; }
  double rockshaft() const { return rockshaft_; }
  double time() const { return time_; }
  // Draft control: the measured draft as the controller sees it (after its low-pass) and the
  // lowest rockshaft angle it may set (max_depth).
  double filtered_draft() const { return filtered_draft_; }
  double lowest_rockshaft() const { return lowest_rockshaft_; }
  // Checkpoints: the controller's time and where it left the rockshaft (the hitch follows).
  void save_state(dem::StateWriter& w, const std::string& prefix) const;
  void load_state(const dem::StateReader& r, const std::string& prefix);
  const MachineSpec& spec() const { return spec_; }

 private:
  Eigen::Isometry3d base_in_map(double t) const;
  void set_rockshaft(double q);
  MachineSpec spec_;
  TractorGeometry tractor_;
  dem::Vec3 reference_;
  TractorMotion motion_;
  double rockshaft_ = 0.0;
  double lowest_rockshaft_ = 0.0;
  double filtered_draft_ = 0.0;
  HitchState hitch_;                                              // solved at rockshaft_
  Eigen::Isometry3d implement_in_base_ = Eigen::Isometry3d::Identity();
  double time_ = 0.0;
};

// The implement_hitch pose at a control tick as TF carries it: the tractor base in map and the
// hitch in the base, each after the trip through a geometry_msgs/Transform. The soil DEM is
// carried on these samples whether they come from TF (soil_dem_node) or from the pass's own
// kinematics (tillage_run), so both paths step the same tool along the same poses.
struct HitchPose {
  Eigen::Isometry3d base_in_map = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d implement_in_base = Eigen::Isometry3d::Identity();
};
// A transform as the receiver of a geometry_msgs/Transform rebuilds it (translation + unit
// quaternion, bit for bit what tf2_eigen's conversions give).
Eigen::Isometry3d as_transmitted(const Eigen::Isometry3d& t);
HitchPose hitch_pose_of(const MachineState& s);

// Control ticks in whole nanoseconds, with ros::Time's arithmetic (a Duration built from seconds,
// added k times, read back with toSec), so the core and the nodes name the same instants.
int64_t period_nanoseconds(double period_s);
double tick_seconds(int64_t tick, int64_t period_ns);

}  // namespace tillage::machine
