// The tractor's URDF from config/machine/tractor.yaml: chassis and wheels, the rockshaft with its
// lift arms, the lift rods, lower links and top link of the three-point hitch, and the PTO shaft.
// Each hitch link is drawn pointing rearward at joint angle 0, so the joint angle equals the
// link's angle in the hitch's side plane (x rearward, z up) that solve_hitch reports. The lower
// links are drawn in the planes of the lower pins; their forward convergence (lower_link_pivot_spread)
// is in the numbers, not in the drawing, so the chain's end frames are exactly the hitch points.
#include <cmath>

#include "implements/description.h"
#include "machine/tractor_config.h"
#include "config/yaml_reader.h"

namespace tillage::implements {

namespace {
// A bar of `length` from the frame origin along -x.
TriangleMesh bar(double length, double section) {
  return box_at(Vec3(length, section, section), pose_xyz_rpy(Vec3(-0.5 * length, 0, 0), Vec3::Zero()));
}
}  // namespace

Description generate_tractor(config::YamlReader& r) {
  const double density = r.number("steel_density", 7850.0, 7000.0, 8100.0);
  config::YamlReader tr = r.child("tractor");
  const machine::TractorGeometry t = machine::read_tractor_geometry(tr);
  tr.finish();
  const machine::HitchGeometry& h = t.hitch;
  DescriptionBuilder b("tractor", density);
  b.comment("Tractor, 55-75 kW class, rear three-point hitch ISO 730 category II (lower pin spread " +
            format_number(t.lower_pin_spread) + " m, mast height " + format_number(h.mast_height) + " m).");
  b.comment("Lower-link convergence distance " + format_number(t.convergence_distance()) +
            " m ahead of the lower pins (ISO 730 cat II: 1.8-2.4 m).");

  // Chassis: engine block and cab; its mass is the tractor's, spread as a solid of that shape.
  TriangleMesh chassis = box_at(Vec3(t.wheelbase + 0.6, 0.8, 0.7), pose_xyz_rpy(Vec3(0.5 * t.wheelbase + 0.1, 0, 0.95), Vec3::Zero()));
  chassis.append(box_at(Vec3(1.1, 1.2, 1.3), pose_xyz_rpy(Vec3(0.1, 0, 1.95), Vec3::Zero())));
  chassis.finalize();
  MassProperties chassis_mass = solid_mass(chassis, 1.0);
  const double scale = t.mass / chassis_mass.mass;
  chassis_mass.mass *= scale;
  chassis_mass.inertia *= scale;
  b.add_frame("base_link");  // a bare root frame: KDL cannot give the root link an inertia
  b.add_link("chassis", {{"chassis", chassis, 0.0, chassis_mass}});
  b.fixed("base_link", "chassis", Vec3::Zero());

  const auto wheel = [&](const std::string& name, double x, double y, double radius, double width) {
    const double rubber = 1100.0;  // kg/m^3 of a tyre's solid equivalent: a cylinder of the tyre's size
    TriangleMesh m = cylinder_at(radius, width, 48, Eigen::Isometry3d::Identity());
    b.add_link(name, {{name, m, 0.0, solid_mass(m, rubber)}});
    b.add_joint(make_joint(name + "_joint", "continuous", "base_link", name, Vec3(x, y, radius)));
  };
  wheel("rear_wheel_left", 0, 0.5 * t.track, t.rear_wheel_radius, t.rear_wheel_width);
  wheel("rear_wheel_right", 0, -0.5 * t.track, t.rear_wheel_radius, t.rear_wheel_width);
  wheel("front_wheel_left", t.wheelbase, 0.5 * t.track, t.front_wheel_radius, t.front_wheel_width);
  wheel("front_wheel_right", t.wheelbase, -0.5 * t.track, t.front_wheel_radius, t.front_wheel_width);

  const double y_pin = 0.5 * t.lower_pin_spread;
  TriangleMesh rockshaft = cylinder_at(0.04, 2 * y_pin + 0.1, 24, Eigen::Isometry3d::Identity());
  for (double s : {1.0, -1.0})
    rockshaft.append(box_at(Vec3(h.lift_arm_length, 0.04, 0.06), pose_xyz_rpy(Vec3(-0.5 * h.lift_arm_length, s * y_pin, 0), Vec3::Zero())));
  rockshaft.finalize();
  b.add_link("rockshaft", {{"rockshaft", rockshaft}});
  UrdfJoint rj = make_joint("rockshaft_joint", "revolute", "base_link", "rockshaft", Vec3(-h.rockshaft.x, 0, h.rockshaft.z));
  rj.lower = h.rockshaft_min;
  rj.upper = h.rockshaft_max;
  b.add_joint(rj);

  for (const auto& [side, s] : {std::pair<std::string, double>{"left", 1.0}, {"right", -1.0}}) {
    const std::string rod = "lift_rod_" + side, lower = "lower_link_" + side;
    b.add_link(rod, {{rod, bar(h.lift_rod_length, 0.03)}});
    b.add_joint(make_joint(rod + "_joint", "continuous", "rockshaft", rod, Vec3(-h.lift_arm_length, s * y_pin, 0)));
    b.add_frame(rod + "_end");
    b.fixed(rod, rod + "_end", Vec3(-h.lift_rod_length, 0, 0));
    b.add_link(lower, {{lower, bar(h.lower_link_length, 0.05)}});
    b.add_joint(make_joint(lower + "_joint", "continuous", "base_link", lower, Vec3(-h.lower_link_pivot.x, s * y_pin, h.lower_link_pivot.z)));
    b.add_frame(lower + "_pin");  // the lower hitch point
    b.fixed(lower, lower + "_pin", Vec3(-h.lower_link_length, 0, 0));
  }
  b.add_link("top_link", {{"top_link", bar(h.top_link_length, 0.05)}});
  b.add_joint(make_joint("top_link_joint", "continuous", "base_link", "top_link", Vec3(-h.top_link_pivot.x, 0, h.top_link_pivot.z)));
  b.add_frame("top_link_pin");  // the upper hitch point
  b.fixed("top_link", "top_link_pin", Vec3(-h.top_link_length, 0, 0));

  b.add_link("pto_shaft", {{"pto_shaft", cylinder_at(0.0175, 0.1, 16, pose_xyz_rpy(Vec3(-0.05, 0, 0), Vec3(0, 0, 0.5 * dem::kPi)))}});
  b.add_joint(make_joint("pto_joint", "continuous", "base_link", "pto_shaft", Vec3(-t.pto_rear, 0, t.pto_height), Vec3::Zero(), Vec3(-1, 0, 0)));
  return b.finish();
}

}  // namespace tillage::implements
