// Disc potato cultivator (seed 003): `units` cultivating units across the rows at the ridge
// spacing. Each unit carries a depth wheel, three S-tines (one in the furrow, one per ridge side),
// and a pair of concave ridging discs on passive bearings, with a small mouldboard inside each.
// Disc orientation (our reading of the paper's angle-adjusting part): the two disc shafts are
// shaft_angle apart in the transverse plane, so each shaft dips (180 - shaft_angle)/2 below the
// horizontal with the concave face outward and upward; the adjusting angle turns each disc's plane
// away from the travel direction in top view, concave face forward.
// The parallelogram (four-bar) unit links are represented as rigid mounts: the whole implement
// floats on the depth wheels.
#include <cmath>
#include <sstream>

#include "implements/description.h"
#include "config/yaml_reader.h"

namespace tillage::implements {

// Rotation taking the disc mesh's axis (+y, concave side) to world direction `a`, x kept forward.
Mat3 disc_rotation(const Vec3& a) {
  const Vec3 y = a.normalized(), x = y.cross(Vec3::UnitZ()).normalized(), z = x.cross(y);
  Mat3 r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

Vec3 disc_axis(double adjusting_angle, double shaft_angle, double side) {
  const double dip = 0.5 * (dem::kPi - shaft_angle);
  return Vec3(std::sin(adjusting_angle) * std::cos(dip), side * std::cos(adjusting_angle) * std::cos(dip), std::sin(dip));
}

Description generate_disc_cultivator(config::YamlReader& r) {
  const HitchPoints hitch = read_hitch_points(r);
  const double density = r.number("steel_density", 7850.0, 7000.0, 8100.0);
  config::YamlReader p = r.child("disc_cultivator");
  const int units = p.integer("units", 5, 1, 7);
  const double spacing = p.number("ridge_spacing", 0.8, 0.7, 0.9);              // seed 003: 700-900 mm
  const double diameter = p.number("disc_diameter", 0.46, 0.3, 0.6);
  const double thickness = p.number("disc_thickness", 0.004, 0.002, 0.01);
  const double concavity = p.number("disc_concavity", 0.04, 0.0, 0.08);
  const double adjusting = deg(p.number("adjusting_angle_deg", 52.0, 20.0, 60.0));  // seed 003: 20-60 deg
  const double shaft_angle = deg(p.number("shaft_angle_deg", 120.0, 90.0, 170.0));
  const double depth = p.number("working_depth", 0.13, 0.06, 0.15);              // seed 003: 60-150 mm
  const double disc_offset = p.number("disc_offset", 0.15, 0.1, 0.4);  // unit centre to disc centre, across
  const double board_gap = p.number("mouldboard_gap", 0.02, 0.005, 0.05);
  const double wheel_d = p.number("depth_wheel_diameter", 0.35, 0.2, 0.6);
  // The tines' points below the soil surface the working depth is measured from: the furrow tine's,
  // and the ridge-side tines' at side_tine_offset across from the unit centre. On a ridged bed
  // whose depth is measured from the crests the furrow floor lies a ridge height below that
  // surface, hence the range.
  const double tine_depth = p.number("tine_depth", 0.08, 0.03, 0.3);
  const double side_tine_offset = p.number("side_tine_offset", 0.35 * spacing, 0.05, 0.45);
  const double side_tine_depth = p.number("side_tine_depth", tine_depth, 0.03, 0.3);
  const int segments = p.integer("mesh_segments", 48, 12, 256);
  p.finish();
  if (!(2 * disc_offset + 0.1 < spacing))
    throw dem::ConfigError(p.path() + ": disc_offset must leave the units apart (2 disc_offset + 0.1 m < ridge_spacing)");
  if (!(side_tine_offset < 0.5 * spacing)) {
    std::ostringstream msg;
    msg << p.path() << ".side_tine_offset = " << side_tine_offset << " must be below half the ridge_spacing ("
        << 0.5 * spacing << " m): a side tine would work in the next unit's row";
    throw dem::ConfigError(msg.str());
  }

  DescriptionBuilder b("disc_cultivator", density);
  b.comment("Disc potato cultivator (seed 003: Yi et al., 2020).");
  b.comment(std::to_string(units) + " units at " + format_number(spacing) + " m, disc " + format_number(diameter) +
            " m x " + format_number(thickness) + " m, concavity " + format_number(concavity) + " m, adjusting angle " +
            format_number(adjusting * 180 / dem::kPi) + " deg, working depth " + format_number(depth) + " m");
  b.hitch_head(hitch);
  const double surface = -0.5 + depth;  // hitch frame z of the soil surface (depth reference 0.5 below the pins)
  b.add_link("implement_frame",
             {{"toolbar", box_at(Vec3(0.1, units * spacing, 0.1), pose_xyz_rpy(Vec3(-0.2, 0, 0.1), Vec3::Zero()))}});
  b.fixed("implement_hitch", "implement_frame", Vec3::Zero());

  const TriangleMesh disc = dem::make_spherical_cap_disc(diameter, concavity, thickness, segments, 6);
  for (int u = 0; u < units; ++u) {
    const std::string id = std::to_string(u + 1);
    const double yu = (u - 0.5 * (units - 1)) * spacing;
    // Unit: beam back from the toolbar, three S-tines, and the two mouldboards.
    TriangleMesh unit = box_at(Vec3(0.9, 0.06, 0.06), pose_xyz_rpy(Vec3(-0.65, 0, 0.05), Vec3::Zero()));
    for (double ty : {0.0, -side_tine_offset, side_tine_offset}) {
      const double point_depth = ty == 0.0 ? tine_depth : side_tine_depth;
      std::vector<Vec3> front, back;
      for (int i = 0; i <= 12; ++i) {  // S curve from the beam down to the tine point
        const double t = i / 12.0, zt = 0.05 + t * (surface - point_depth - 0.05);
        const double xt = -0.35 + 0.08 * std::sin(2 * dem::kPi * t);
        front.emplace_back(xt, ty - 0.015, zt);
        back.emplace_back(xt, ty + 0.015, zt);
      }
      unit.append(thick_band(front, back, Vec3(-0.01, 0, 0)));
    }
    std::vector<std::pair<std::string, Eigen::Isometry3d>> discs;
    for (double side : {1.0, -1.0}) {
      const Mat3 rot = disc_rotation(disc_axis(adjusting, shaft_angle, side));
      TriangleMesh placed = disc;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = rot;
      placed.transform(pose);
      // Rim centre such that the disc's lowest point is at the working depth.
      pose.translation() = Vec3(-0.85, side * disc_offset, surface - depth - placed.lower().z());  // unit frame
      discs.emplace_back(side > 0 ? "disc_" + id + "_left" : "disc_" + id + "_right", pose);
      // Mouldboard: a plate facing the concave side, board_gap inside the rim plane.
      Eigen::Isometry3d board = pose;
      board.translation() += rot * Vec3(0, board_gap, 0.05);
      TriangleMesh plate = box_at(Vec3(0.14, 0.004, 0.1), board);
      unit.append(plate);
    }
    unit.finalize();
    b.add_link("unit_" + id, {{"unit_" + id, unit}});
    b.fixed("implement_frame", "unit_" + id, Vec3(0, yu, 0));
    for (const auto& [name, pose] : discs) {
      b.add_link(name, {{name, disc}});
      b.add_joint(make_joint(name + "_joint", "continuous", "unit_" + id, name, pose.translation(), rpy_of(pose.linear())));
    }
    const std::string wheel = "depth_wheel_" + id;
    b.add_link(wheel, {{wheel, cylinder_at(0.5 * wheel_d, 0.1, segments, Eigen::Isometry3d::Identity())}});
    b.add_joint(make_joint(wheel + "_joint", "continuous", "unit_" + id, wheel, Vec3(0.15, 0, surface + 0.5 * wheel_d)));
  }
  b.add_frame("depth_reference");
  b.fixed("implement_frame", "depth_reference", Vec3(0, 0, surface - depth));
  return b.finish();
}

}  // namespace tillage::implements
