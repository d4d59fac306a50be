// In-situ inversion plough body (seed 000). Our construction from the paper's design parameters
// (the paper gives no CAD; docs/implements.md says which equation or sentence each surface follows):
//  - share: the three-face wedge of eq 1. Its cutting edge spans the width d in the furrow bottom at
//    the share installation angle theta0 to the travel direction; it ends on the transverse line
//    through the edge's rear end, which rises across the width at the cutting angle epsilon (the
//    angle in the transverse section), so the edge from the tip rises at the load angle alpha,
//    tan alpha = tan epsilon tan theta0.
//  - mouldboard: element lines in transverse sections behind the share, over neck L1, chest L2 and
//    wing L3 (the paper's body length L = L1 + L2 + L3). The line's angle to the ground goes
//    epsilon -> 0 over the neck, 0 -> 90 deg over the chest and 90 -> 180 deg over the wing (smooth
//    steps). Its middle follows the guide curve: level over the neck, rising at the lift angle gamma
//    over the chest (eq 3) and level over the wing, while it swings sideways in top view to the
//    opening l at mid-length and back, so the slice lands in its own furrow.
//  - chest cutting plate and soil-discharge plate: the vertical plates under the element line's
//    two ends over the chest, down to the furrow bottom: the first cuts the land the rising end
//    swings into, the second closes the gap under the lower end so the slice turns on the board.
#include <algorithm>
#include <cmath>
#include <vector>

#include "implements/description.h"
#include "config/yaml_reader.h"

namespace tillage::implements {

namespace {
double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// The mouldboard as a function of the station s behind the share's rear line (0 .. L) and the
// position u (0 .. 1) along the element line from its lower (-y) to its landside (+y) end.
struct PloughSurface {
  double d, eps, gamma, opening, l1, l2, l3, x_rear;
  double length() const { return l1 + l2 + l3; }
  // The element line's angle to the ground in the transverse section.
  double turn(double s) const {
    if (s <= l1) return eps * (1 - smoothstep(s / l1));
    if (s <= l1 + l2) return 0.5 * dem::kPi * smoothstep((s - l1) / l2);
    return 0.5 * dem::kPi * (1 + smoothstep((s - l1 - l2) / l3));
  }
  // Half the element line's length: on the neck it keeps the share's horizontal span d, after it d / 2.
  double half_length(double s) const { return s < l1 ? 0.5 * d / std::cos(turn(s)) : 0.5 * d; }
  Vec3 guide(double s) const {
    const double rise = std::tan(gamma) * std::clamp(s - l1, 0.0, l2);
    return Vec3(x_rear - s, opening * std::sin(dem::kPi * s / length()), 0.5 * d * std::tan(eps) + rise);
  }
  Vec3 point(double s, double u) const {
    return guide(s) + Eigen::AngleAxisd(turn(s), Vec3::UnitX()) * Vec3(0, (2 * u - 1) * half_length(s), 0);
  }
  // About `n` stations, uniform within each stage, with the stage ends and mid-length among them.
  std::vector<double> stations(int n) const {
    std::vector<double> ends{0.0, l1, 0.5 * length(), l1 + l2, length()};
    std::sort(ends.begin(), ends.end());
    std::vector<double> out{0.0};
    for (size_t k = 1; k < ends.size(); ++k) {
      const double span = ends[k] - ends[k - 1];
      if (span <= 0.0) continue;
      const int pieces = std::max(1, static_cast<int>(std::lround(n * span / length())));
      for (int j = 1; j <= pieces; ++j) out.push_back(ends[k - 1] + span * j / pieces);
    }
    return out;
  }
};
}  // namespace

Description generate_in_situ_plough(config::YamlReader& r) {
  const HitchPoints hitch = read_hitch_points(r);
  const double density = r.number("steel_density", 7850.0, 7000.0, 8100.0);
  config::YamlReader p = r.child("plough");
  // Ranges: the paper's screening (table 4) and optimisation (tables 7-8) ranges together.
  const double d = p.number("width", 0.228, 0.312);
  const double theta0 = deg(p.number("share_angle_deg", 35.0, 45.0));
  const double eps = deg(p.number("cutting_angle_deg", 23.0, 30.0));
  const double gamma = deg(p.number("lift_angle_deg", 19.52, 29.06));
  const double opening = p.number("opening", 0.140, 0.190);
  const double l1 = p.number("neck_length", 0.03, 0.2);
  const double l2 = p.number("chest_length", 0.15, 0.45);
  const double l3 = p.number("wing_length", 0.1, 0.3);
  const double plate = p.number("plate_thickness", 0.008, 0.003, 0.02);
  const int stations = p.integer("mesh_stations", 48, 8, 400);
  const int columns = p.integer("mesh_columns", 12, 2, 100);
  p.finish();
  const double length = l1 + l2 + l3;
  if (length < 0.5256 - 1e-9 || length > 0.6424 + 1e-9)
    throw dem::ConfigError(p.path() + ": neck_length + chest_length + wing_length = " + format_number(length) +
                           " m is outside the allowed range [0.5256, 0.6424] m (seed 000 table 4)");

  DescriptionBuilder b("in_situ_plough", density);
  b.comment("In-situ inversion plough (seed 000: Liu et al., 2024).");
  b.comment("width " + format_number(d) + " m, share angle " + format_number(theta0 * 180 / dem::kPi) +
            " deg, cutting angle " + format_number(eps * 180 / dem::kPi) + " deg, lift angle " +
            format_number(gamma * 180 / dem::kPi) + " deg, opening " + format_number(opening) + " m, L1/L2/L3 " +
            format_number(l1) + "/" + format_number(l2) + "/" + format_number(l3) + " m");
  b.comment("load angle atan(tan(epsilon) tan(theta0)) (seed 000 eq 1) = " +
            format_number(std::atan(std::tan(eps) * std::tan(theta0)) * 180 / dem::kPi) + " deg");
  b.hitch_head(hitch);

  // Body frame: origin at the share tip on the furrow bottom; the furrow centre line is y = 0.
  const double x_rear = -d / std::tan(theta0);
  const Vec3 tip(0, 0.5 * d, 0), edge_end(x_rear, -0.5 * d, 0);
  const Vec3 rear_top(x_rear, 0.5 * d, d * std::tan(eps));
  TriangleMesh share;
  share.vertices = {tip, edge_end, rear_top};
  share.triangles = {{0, 1, 2}};
  share.finalize();

  const PloughSurface surface{d, eps, gamma, opening, l1, l2, l3, x_rear};
  const std::vector<double> s_at = surface.stations(stations);
  const auto station = [&](double v) { return s_at[static_cast<size_t>(std::lround(v * (s_at.size() - 1)))]; };
  TriangleMesh mouldboard =
      grid_surface([&](double u, double v) { return surface.point(station(v), u); }, columns, s_at.size() - 1);
  // The chest's side plates: vertical, from the element line's end (u = 1 landside, u = 0 lower) down to
  // the furrow bottom, over the chest's stations.
  std::vector<double> chest;
  for (double s : s_at)
    if (s >= l1 - 1e-12 && s <= l1 + l2 + 1e-12) chest.push_back(s);
  const auto side_plate = [&](double u_end) {
    return grid_surface(
        [&](double w, double v) {
          const Vec3 top = surface.point(chest[static_cast<size_t>(std::lround(v * (chest.size() - 1)))], u_end);
          return Vec3(top.x(), top.y(), w * top.z());
        },
        4, chest.size() - 1);
  };
  TriangleMesh cutting_plate = side_plate(1.0), discharge_plate = side_plate(0.0);
  // Standard: the shank rises from the share's rear right corner, just inside the cut strip, so it
  // rubs the slice's edge (which the guide curve then carries away to +y) instead of cutting
  // undisturbed soil beside the furrow.
  TriangleMesh shank = box_at(Vec3(0.06, 0.025, 0.6), pose_xyz_rpy(Vec3(x_rear, -0.5 * d + 0.0145, 0.3), Vec3::Zero()));

  b.add_link("implement_frame",
             {{"beam", box_at(Vec3(1.2, 0.1, 0.1), pose_xyz_rpy(Vec3(-0.6, 0, 0.1), Vec3::Zero()))}});
  b.fixed("implement_hitch", "implement_frame", Vec3::Zero());
  b.add_link("plough_body", {{"share", share, plate},
                             {"mouldboard", mouldboard, plate},
                             {"chest_cutting_plate", cutting_plate, plate},
                             {"discharge_plate", discharge_plate, plate},
                             {"shank", shank}});
  // The shank top meets the beam; the share tip leads the beam's end by the body length.
  b.fixed("implement_frame", "plough_body", Vec3(-0.3, 0, -0.55));
  b.add_frame("depth_reference");
  b.fixed("plough_body", "depth_reference", Vec3::Zero());
  return b.finish();
}

}  // namespace tillage::implements
