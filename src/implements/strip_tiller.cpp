// Strip rotary tiller with shallow subsoilers (seed 002): four subsoiler shanks at the strip
// pitch in front, then the PTO-driven rotor tilling four strips with untilled gaps between.
// Each strip has `columns` blade planes holder_spacing = strip_width / columns apart, Z blades per
// plane at 360/Z deg, bent alternately left and right so a strip is tilled edge to edge. A blade is
// an L blade: a side part bounded by the Archimedean spiral rho = r0 + r1 (theta - theta0) (seed 002
// eq 24) and a bent part folded at the bend angle at its tip.
#include <cmath>

#include "implements/description.h"
#include "config/yaml_reader.h"

namespace tillage::implements {

namespace {
// Point at radius rho and angle alpha about the y axis (alpha grows with forward rotation).
Vec3 polar(double rho, double alpha, double y) { return Vec3(rho * std::cos(alpha), y, -rho * std::sin(alpha)); }
}  // namespace

// Phase (rad) of blade column c of strip s: see the arrangement names in the YAML.
double blade_column_phase(const std::string& arrangement, int strip, int strips, int column, int columns, int z) {
  const double step = 2 * dem::kPi / (z * columns);  // equal angular spacing of all entries in a strip
  const bool left_half = 2 * strip + 1 > strips;     // strips are numbered from -y to +y
  if (arrangement == "one_way_helix") return (strip * columns + column) * step;
  const int c = left_half ? column : columns - 1 - column;  // mirror the right half: the machine is symmetric
  if (arrangement == "single_helix") return c * step;
  // double helix: out from the strip's middle column, alternately to either side.
  const int middle = columns / 2, off = c - middle;
  const int rank = off == 0 ? 0 : (off > 0 ? 2 * off - 1 : -2 * off);
  return rank * z * step;
}

Description generate_strip_tiller(config::YamlReader& r) {
  const HitchPoints hitch = read_hitch_points(r);
  const double density = r.number("steel_density", 7850.0, 7000.0, 8100.0);
  config::YamlReader p = r.child("strip_tiller");
  const double radius = p.number("rotor_radius", 0.25, 0.2, 0.3);
  const int strips = p.integer("strips", 4, 1, 8);
  const double strip_width = p.number("strip_width", 0.3, 0.15, 0.45);
  const double gap_width = p.number("gap_width", 0.3, 0.15, 0.45);
  const int columns = p.integer("columns_per_strip", 3, 1, 5);
  const int z = p.integer("blades_per_plane", 2, 1, 4);
  const double r0 = p.number("spiral_r0", 0.171, 0.1, 0.22);
  const double theta0 = deg(p.number("spiral_theta0_deg", 23.5, 0.0, 90.0));
  const double r1 = p.number("spiral_rate", 0.025, 0.01, 0.1);  // m/rad
  const double bend = deg(p.number("bend_angle_deg", 103.0, 90.0, 130.0));
  const double bend_height = p.number("bend_height", 0.04, 0.02, 0.08);
  const double side_width = p.number("side_width", 0.04, 0.02, 0.08);
  const double blade_t = p.number("blade_thickness", 0.006, 0.003, 0.012);
  const std::string arrangement = p.choice("arrangement", "double_helix", {"single_helix", "double_helix", "one_way_helix"});
  const double subsoil_depth = p.number("subsoiler_depth", 0.22, 0.20, 0.28);
  const double tillage_depth = p.number("tillage_depth", 0.15, 0.12, 0.16);
  const double shaft_od = p.number("shaft_outer_diameter", 0.08, 0.05, 0.12);
  const double shaft_wall = p.number("shaft_wall", 0.01, 0.004, 0.03);
  const double shaft_len = p.number("shaft_length", 2.345, 1.0, 3.0);
  const int samples = p.integer("mesh_samples", 16, 4, 128);
  p.finish();
  const double pitch = strip_width + gap_width, spacing = strip_width / columns;
  const double side_end = radius - bend_height;
  if (!(side_end > r0)) throw dem::ConfigError(p.path() + ": rotor_radius - bend_height must exceed spiral_r0");
  if (!(r0 - side_width > 0.5 * shaft_od)) throw dem::ConfigError(p.path() + ": the blade root must clear the shaft");
  if (strips * pitch - gap_width > shaft_len) throw dem::ConfigError(p.path() + ": the strips are wider than the shaft");

  DescriptionBuilder b("strip_tiller", density);
  b.comment("Strip rotary tiller with shallow subsoilers (seed 002: Sun et al., 2022).");
  b.comment(std::to_string(strips) + " strips of " + format_number(strip_width) + " m with " + format_number(gap_width) +
            " m gaps, " + std::to_string(columns) + " columns x " + std::to_string(z) + " blades per strip, " +
            arrangement + ", rotor radius " + format_number(radius) + " m");
  b.hitch_head(hitch);
  const double frame_z = subsoil_depth + 0.45;  // above the shank tips, which sit 0.5 m below the pins
  b.add_link("implement_frame", {{"frame", box_at(Vec3(1.2, strips * pitch, 0.08), pose_xyz_rpy(Vec3(-0.55, 0, 0), Vec3::Zero()))}});
  b.fixed("implement_hitch", "implement_frame", Vec3(0, 0, frame_z - 0.5));
  for (int s = 0; s < strips; ++s) {
    const std::string name = "subsoiler_" + std::to_string(s + 1);
    b.add_link(name, {{name, subsoiler_shank(frame_z, 0.02, 0.12, deg(23))}});
    b.fixed("implement_frame", name, Vec3(0.0, (s - 0.5 * (strips - 1)) * pitch, -frame_z));
  }

  // Blades and their holders in the rotor frame (axis y).
  const double span = (side_end - r0) / r1;  // angle covered by the side part's spiral
  const double reach = 0.5 * spacing;        // lateral reach of a bent part: strips tilled edge to edge
  const double bent_len = reach / std::sin(bend);
  const double tip_r = std::sqrt(radius * radius - std::pow(bent_len * std::cos(bend), 2));
  TriangleMesh blades, holders;
  for (int s = 0; s < strips; ++s)
    for (int c = 0; c < columns; ++c)
      for (int k = 0; k < z; ++k) {
        const double y = (s - 0.5 * (strips - 1)) * pitch + (c - 0.5 * (columns - 1)) * spacing;
        const double phi = blade_column_phase(arrangement, s, strips, c, columns, z) + 2 * dem::kPi * k / z;
        const double side = (k + c) % 2 ? -1.0 : 1.0;  // bend direction along y
        std::vector<Vec3> outer, inner;
        for (int i = 0; i <= samples; ++i) {
          const double theta = theta0 + span * i / samples, rho = r0 + r1 * (theta - theta0);
          const double alpha = phi - 0.05 - span * (samples - i) / samples;
          outer.push_back(polar(rho, alpha, y));
          inner.push_back(polar(rho - side_width, alpha, y));
        }
        // The bend line at the blade's leading end, radial at phi from the inner edge to the tip.
        outer.push_back(polar(tip_r, phi, y));
        inner.push_back(polar(side_end - side_width, phi, y));
        TriangleMesh blade = thick_band(inner, outer, Vec3(0, -side * blade_t, 0));
        const Vec3 a = inner.back(), bb = outer.back(), ahead = polar(1.0, phi + 0.5 * dem::kPi, 0);
        // Folded toward +-y so that the angle between side part and bent part is the bend angle.
        const Vec3 v = -std::cos(bend) * ahead + std::sin(bend) * side * Vec3::UnitY();
        Vec3 normal = (bb - a).normalized().cross(v).normalized();
        if (normal.y() * side > 0) normal = -normal;  // plate thickness inward: the strip's edge stays at the tip
        blade.append(thick_band({a, bb}, {Vec3(a + bent_len * v), Vec3(bb + bent_len * v)}, blade_t * normal));
        blade.finalize();
        blades.append(blade);
        const double root = phi - 0.05 - span;
        holders.append(box_at(Vec3(0.03, 0.02, r0 - side_width - 0.5 * shaft_od + 0.02),
                              pose_xyz_rpy(polar(0.5 * (r0 - side_width + 0.5 * shaft_od), root, y - side * 0.5 * blade_t - side * 0.01),
                                           Vec3(0, root + 0.5 * dem::kPi, 0))));
      }
  blades.finalize();
  holders.finalize();
  const MassProperties shaft_mass = tube_mass(0.5 * shaft_od, 0.5 * shaft_od - shaft_wall, shaft_len, density);
  b.add_link("rotor", {{"rotor_shaft", cylinder_at(0.5 * shaft_od, shaft_len, 48, Eigen::Isometry3d::Identity()), 0.0, shaft_mass},
                       {"rotor_holders", holders},
                       {"rotor_blades", blades}});
  b.add_joint(make_joint("rotor_joint", "continuous", "implement_frame", "rotor",
                         Vec3(-0.7, 0, (subsoil_depth - tillage_depth + radius) - frame_z)));
  b.add_frame("depth_reference");
  b.fixed("implement_frame", "depth_reference", Vec3(0.0, 0.0, -frame_z));
  return b.finish();
}

}  // namespace tillage::implements
