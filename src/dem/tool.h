// Rigid tool links moving through the soil: a triangle mesh in the link frame, carried by a
// prescribed trajectory (the implement frame from the hitch), optionally rotating about an axle
// through the link origin - driven at a set speed (PTO rotors) or passive, turned by the soil
// torque against its inertia and a bearing friction torque (ridging discs).
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dem/mesh.h"

namespace tillage::dem {

class StateWriter;
class StateReader;

struct Pose {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  Vec3 linear_velocity = Vec3::Zero();   // of the frame origin, world
  Vec3 angular_velocity = Vec3::Zero();  // world
};

// Where the carrier frame is at time t (pose and twist).
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual Pose at(double t) const = 0;
};

// Straight travel: start pose, constant velocity after a linear start ramp of ramp_time.
class LinearTrajectory final : public Trajectory {
 public:
  LinearTrajectory(const Eigen::Isometry3d& start, const Vec3& velocity, double ramp_time = 0.0);
  Pose at(double t) const override;

 private:
  Eigen::Isometry3d start_;
  Vec3 velocity_;
  double ramp_;
};

// Timestamped poses (from the hitch kinematics, TF or a bag), linearly interpolated, twist by
// finite differences of the samples; beyond either end the end segment's twist continues.
class SampledTrajectory final : public Trajectory {
 public:
  void add(double t, const Eigen::Isometry3d& pose);  // times strictly increasing
  // The samples later than t are dropped (a machine that stops before the poses it was sent).
  void drop_after(double t);
  // The time of the first sample later than t; the last sample's when none is.
  double first_time_after(double t) const;
  Pose at(double t) const override;
  bool empty() const { return times_.empty(); }
  // Checkpoints: every sample (the poses are kept bit for bit, as 4 x 4 matrices).
  void save_state(StateWriter& w, const std::string& prefix) const;
  void load_state(const StateReader& r, const std::string& prefix);

 private:
  std::vector<double> times_;
  std::vector<Eigen::Isometry3d> poses_;
};

enum class JointKind { fixed, driven, passive };

// How the tool links meet a bin periodic across (PeriodicY). repeat: the links are one repeat of
// a machine built of repeats (one disc unit), and act in every period, through every image of a
// sphere. section: the links are the whole machine, wider than the bin, which holds one section of
// it; only the tool's part inside the section acts, through whichever image of a sphere it touches.
enum class PeriodicTools { repeat, section };

struct ToolLinkSpec {
  std::string name;
  TriangleMesh mesh;                   // in the link frame
  int material = 0;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // link frame in the carrier frame at angle 0
  JointKind joint = JointKind::fixed;
  Vec3 axis = Vec3::UnitY();           // rotation axis in the link frame, through its origin
  double speed = 0.0;                  // driven: rad/s
  double inertia = 0.0;                // passive: kg m^2 about the axis
  double bearing_friction = 0.0;       // passive: N m, Coulomb
  double average_window = 0.1;         // s, for the reported time averages
};

struct LinkLoads {
  Vec3 force = Vec3::Zero();    // soil on the link, world axes
  Vec3 torque = Vec3::Zero();   // about the link origin, world axes
  double shaft_torque = 0.0;    // torque component on the axle (soil on the link)
  double shaft_power = 0.0;     // power the drive delivers: -shaft_torque * angular speed
  int contacts = 0;
};

class ToolLink {
 public:
  ToolLink(ToolLinkSpec spec, std::shared_ptr<const Trajectory> carrier);
  const ToolLinkSpec& spec() const { return spec_; }
  const std::string& name() const { return spec_.name; }
  // The mesh's bounding box in the link frame (the mesh is rigid: worked out once).
  const Vec3& mesh_lower() const { return mesh_lower_; }
  const Vec3& mesh_upper() const { return mesh_upper_; }
  // Link frame and twist at time t for the current joint angle and rate.
  Pose pose(double t) const;
  double angle() const { return angle_; }
  double angular_speed() const { return rate_; }
  // A driven joint's speed from now on (rad/s); the machine stopping sets 0.
  void set_drive_speed(double speed);
  // Advances the joint by dt with the soil torque on the axle of the last step.
  void advance_joint(double dt, double soil_axle_torque);
  void set_loads(const LinkLoads& l, double t);
  const LinkLoads& loads() const { return loads_; }
  LinkLoads average_loads() const;  // over the last average_window seconds
  // Checkpoints: the joint (angle, rate) and the loads with their averaging window.
  void save_state(StateWriter& w, const std::string& prefix) const;
  void load_state(const StateReader& r, const std::string& prefix);

 private:
  ToolLinkSpec spec_;
  std::shared_ptr<const Trajectory> carrier_;
  Vec3 mesh_lower_, mesh_upper_;
  double angle_ = 0.0, rate_ = 0.0;
  LinkLoads loads_;
  std::deque<std::pair<double, LinkLoads>> history_;
};

}  // namespace tillage::dem
