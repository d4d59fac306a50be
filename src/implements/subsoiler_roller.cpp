// Subsoiler + crushing roller + press roller (seed 001): two symmetric subsoiler shanks in
// front, the PTO-driven crushing roller with square-section straight teeth in holders along a
// single helix, and the toothed press roller behind, which rides on the surface and sets depth.
#include <cmath>

#include "implements/description.h"
#include "config/yaml_reader.h"

namespace tillage::implements {

// A subsoiler shank in its own frame (origin at the point's tip, x forward): a vertical blade
// and a chisel point rising at `lift` (rad) from the tip.
TriangleMesh subsoiler_shank(double height, double thickness, double point_length, double lift) {
  TriangleMesh m = box_at(Vec3(0.08, thickness, height), pose_xyz_rpy(Vec3(-point_length, 0, 0.5 * height + 0.02), Vec3::Zero()));
  const double w = 0.5 * std::max(thickness, 0.05), rise = point_length * std::tan(lift);
  m.append(hexahedron({Vec3(0, -0.002, 0), Vec3(-point_length, -w, rise), Vec3(-point_length, w, rise), Vec3(0, 0.002, 0)},
                      {Vec3(0, -0.002, 0.012), Vec3(-point_length, -w, rise + 0.03), Vec3(-point_length, w, rise + 0.03),
                       Vec3(0, 0.002, 0.012)}));
  m.finalize();
  return m;
}

void CrushingTooth::append_to(TriangleMesh& holders, TriangleMesh& teeth, double phi, double y) const {
  // Tooth axes: radial rr, axial ay, and tt, the way the tooth moves when the roller turns
  // forward (+y), so +tt is the leading side.
  const Vec3 rr(std::cos(phi), 0, -std::sin(phi)), ay(0, 1, 0), tt = ay.cross(rr);
  const Vec3 c(0, y, 0);
  const auto corner = [&](double radius, double t, double a) { return Vec3(c + radius * rr + t * tt + a * ay); };
  const double h = 0.5 * edge, hh = 0.5 * (edge + 0.012);
  const double holder_outer = tip_radius - length + in_holder;
  holders.append(hexahedron({corner(shaft_radius - 0.005, -hh, -hh), corner(shaft_radius - 0.005, hh, -hh),
                             corner(shaft_radius - 0.005, hh, hh), corner(shaft_radius - 0.005, -hh, hh)},
                            {corner(holder_outer, -hh, -hh), corner(holder_outer, hh, -hh), corner(holder_outer, hh, hh),
                             corner(holder_outer, -hh, hh)}));
  // The end face is cut at the tilt angle: the leading edge's corners (tangentially h off the
  // tooth axis) lie on the working circle, the trailing side is edge * tan(tilt) shorter.
  const double lead = std::sqrt(tip_radius * tip_radius - h * h), r0 = lead - length, trail = lead - edge * std::tan(tilt);
  teeth.append(hexahedron({corner(r0, -h, -h), corner(r0, h, -h), corner(r0, h, h), corner(r0, -h, h)},
                          {corner(trail, -h, -h), corner(lead, h, -h), corner(lead, h, h), corner(trail, -h, h)}));
}

CrushingTooth read_crushing_tooth(config::YamlReader& p, const std::string& diameter_key) {
  CrushingTooth t;
  t.tilt = deg(p.number("tooth_tilt_deg", 27.0, 37.0));  // seed 001 tables 4-5
  t.edge = p.number("tooth_edge", 0.020, 0.030);
  t.tip_radius = 0.5 * p.number(diameter_key, 0.5, 0.4, 0.6);
  t.length = p.number("tooth_length", 0.188, 0.1, 0.25);
  t.in_holder = p.number("tooth_in_holder", 0.058, 0.02, 0.1);
  t.shaft_radius = 0.5 * p.number("shaft_diameter", 0.089, 0.05, 0.15);
  if (!(t.tip_radius - t.length > t.shaft_radius))
    throw dem::ConfigError(p.path() + ": tooth_length must be shorter than " + diameter_key + " / 2 - shaft_diameter / 2 (" +
                           format_number(t.tip_radius - t.shaft_radius) + " m)");
  return t;
}

Description generate_subsoiler_roller(config::YamlReader& r) {
  const HitchPoints hitch = read_hitch_points(r);
  const double density = r.number("steel_density", 7800.0, 7000.0, 8100.0);
  config::YamlReader p = r.child("subsoiler_roller");
  const CrushingTooth tooth = read_crushing_tooth(p, "roller_diameter");
  const double tilt = tooth.tilt, edge = tooth.edge, diameter = 2.0 * tooth.tip_radius;
  const double tip_r = tooth.tip_radius, shaft_r = tooth.shaft_radius;
  const int teeth = p.integer("teeth", 35, 12, 80);
  const double width = p.number("roller_width", 2.0, 1.0, 2.4);
  const double shaft_len = p.number("shaft_length", 2.075, 1.0, 2.5);
  const double shank_spacing = p.number("subsoiler_spacing", 1.0, 0.5, 1.6);
  const double subsoil_depth = p.number("subsoiler_depth", 0.22, 0.20, 0.25);  // the plough pan
  const double roller_depth = p.number("roller_depth", 0.12, 0.08, 0.14);
  const double press_d = p.number("press_roller_diameter", 0.3, 0.2, 0.45);
  const int press_teeth = p.integer("press_roller_teeth", 12, 0, 40);
  const int segments = p.integer("mesh_segments", 48, 12, 256);
  p.finish();
  if (!(shaft_len >= width)) throw dem::ConfigError(p.path() + ".shaft_length must be at least roller_width");

  DescriptionBuilder b("subsoiler_roller", density);
  b.comment("Subsoiler + crushing roller + press roller (seed 001: Lu et al., 2023).");
  b.comment("tooth tilt " + format_number(tilt * 180 / dem::kPi) + " deg, edge " + format_number(edge) + " m, " +
            std::to_string(teeth) + " teeth on one helix over " + format_number(width) + " m, roller diameter " +
            format_number(diameter) + " m");
  b.hitch_head(hitch);

  // Heights from the subsoiler tips (the depth reference), which sit 0.5 m below the lower hitch
  // pins: the surface lies subsoil_depth above the tips, the roller bottom roller_depth below the
  // surface, and the press roller rests on it (5 mm sinkage).
  const double surface = subsoil_depth;
  const double frame_z = surface + 0.45, x_roller = -0.9, x_press = -1.6;
  b.add_link("implement_frame", {{"frame", box_at(Vec3(1.9, 2.2, 0.08), pose_xyz_rpy(Vec3(-0.85, 0, 0), Vec3::Zero()))}});
  b.fixed("implement_hitch", "implement_frame", Vec3(0, 0, frame_z - 0.5));

  for (int side = 0; side < 2; ++side) {
    const std::string name = side ? "subsoiler_right" : "subsoiler_left";
    b.add_link(name, {{name, subsoiler_shank(frame_z, 0.025, 0.18, deg(23))}});
    b.fixed("implement_frame", name, Vec3(-0.1, (side ? -0.5 : 0.5) * shank_spacing, -frame_z));
  }

  // Crushing roller in its own frame: axis y through the origin. Tooth k sits at y_k across the
  // width and at angle phi_k = k 360/teeth about the axis: one helix turn over the width.
  TriangleMesh shaft = cylinder_at(shaft_r, shaft_len, segments, Eigen::Isometry3d::Identity());
  TriangleMesh holders, tooth_set;
  for (int k = 0; k < teeth; ++k)
    tooth.append_to(holders, tooth_set, 2 * dem::kPi * k / teeth, -0.5 * width + (k + 0.5) * width / teeth);
  holders.finalize();
  tooth_set.finalize();
  b.add_link("crushing_roller", {{"crushing_shaft", shaft}, {"crushing_holders", holders}, {"crushing_teeth", tooth_set}});
  b.add_joint(make_joint("crushing_roller_joint", "continuous", "implement_frame", "crushing_roller",
                         Vec3(x_roller, 0, (surface - roller_depth + tip_r) - frame_z)));

  TriangleMesh press = cylinder_at(0.5 * press_d - 0.02, width, segments, Eigen::Isometry3d::Identity());
  for (int k = 0; k < press_teeth; ++k) {
    const double phi = 2 * dem::kPi * k / press_teeth;
    press.append(box_at(Vec3(0.03, width, 0.03),
                        pose_xyz_rpy(Vec3((0.5 * press_d - 0.02) * std::cos(phi), 0, (0.5 * press_d - 0.02) * std::sin(phi)), Vec3(0, -phi, 0))));
  }
  press.finalize();
  b.add_link("press_roller", {{"press_roller", press}});
  b.add_joint(make_joint("press_roller_joint", "continuous", "implement_frame", "press_roller",
                         Vec3(x_press, 0, (surface + 0.5 * press_d - 0.005) - frame_z)));

  b.add_frame("depth_reference");
  b.fixed("subsoiler_left", "depth_reference", Vec3(0, -0.5 * shank_spacing, 0));
  return b.finish();
}

}  // namespace tillage::implements
