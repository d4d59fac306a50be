// In-situ inversion plough body (seed 000). Our construction from the paper's design parameters
// (the paper gives no CAD):
//  - share: the plane through the cutting edge, which spans the width d in the furrow bottom at the
//    share installation angle theta0 to the travel direction, rising at the cutting angle epsilon
//    (dihedral to the furrow bottom). It ends in the transverse line through the edge's rear end.
//  - mouldboard: that transverse rear line of the share swept rearward over neck L1, chest L2 and
//    wing L3. Its middle follows the guide curve - rising at the lift angle gamma over neck and
//    chest, and swinging sideways in top view to the opening l at mid-length and back, so the slice
//    lands in its own furrow - while the line turns about the travel axis: 0 on the neck,
//    0 -> 90 deg on the chest, 90 -> 180 deg on the wing (smooth steps).
#include <cmath>

#include "implements/description.h"
#include "scene/yaml_reader.h"

namespace tillage::implements {

namespace {
double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
}  // namespace

Description generate_in_situ_plough(scene::YamlReader& r) {
  const HitchPoints hitch = read_hitch_points(r);
  const double density = r.number("steel_density", 7850.0, 7000.0, 8100.0);
  scene::YamlReader p = r.child("plough");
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
  if (stations % 2) throw dem::ConfigError(p.path() + ".mesh_stations must be even (a station at mid-length)");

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
  const Vec3 rear_top(x_rear, 0.5 * d, d * std::cos(theta0) * std::tan(eps));
  TriangleMesh share;
  share.vertices = {tip, edge_end, rear_top};
  share.triangles = {{0, 1, 2}};
  share.finalize();

  const Vec3 c0 = 0.5 * (edge_end + rear_top), g0 = 0.5 * (rear_top - edge_end);
  const auto turn = [&](double s) {
    if (s <= l1) return 0.0;
    if (s <= l1 + l2) return 0.5 * dem::kPi * smoothstep((s - l1) / l2);
    return 0.5 * dem::kPi * (1 + smoothstep((s - l1 - l2) / l3));
  };
  const auto guide = [&](double s) {
    return Vec3(-s, opening * std::sin(dem::kPi * s / length), std::tan(gamma) * std::min(s, l1 + l2));
  };
  TriangleMesh mouldboard = grid_surface(
      [&](double u, double v) {
        const double s = v * length;
        return Vec3(c0 + guide(s) + Eigen::AngleAxisd(turn(s), Vec3::UnitX()) * ((2 * u - 1) * g0));
      },
      columns, stations);
  // Standard: the shank rises from the share's rear right corner, just inside the cut strip, so it
  // rubs the slice's edge (which the guide curve then carries away to +y) instead of cutting
  // undisturbed soil beside the furrow.
  TriangleMesh shank = box_at(Vec3(0.06, 0.025, 0.6), pose_xyz_rpy(Vec3(x_rear, -0.5 * d + 0.0145, 0.3), Vec3::Zero()));

  b.add_link("implement_frame",
             {{"beam", box_at(Vec3(1.2, 0.1, 0.1), pose_xyz_rpy(Vec3(-0.6, 0, 0.1), Vec3::Zero()))}});
  b.fixed("implement_hitch", "implement_frame", Vec3::Zero());
  b.add_link("plough_body", {{"share", share, plate}, {"mouldboard", mouldboard, plate}, {"shank", shank}});
  // The shank top meets the beam; the share tip leads the beam's end by the body length.
  b.fixed("implement_frame", "plough_body", Vec3(-0.3, 0, -0.55));
  b.add_frame("depth_reference");
  b.fixed("plough_body", "depth_reference", Vec3::Zero());
  return b.finish();
}

}  // namespace tillage::implements
