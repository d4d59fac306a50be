// Seed 001's single straight crushing tooth (碎土直齿单体, its section 3.1.1): one tooth of the
// crushing roller in its holder on the "simplified crushing shaft", driven about the shaft while the
// implement travels - the part the paper simulated in EDEM for its crushing rate.
#include <cmath>

#include "implements/description.h"
#include "config/yaml_reader.h"

namespace tillage::implements {

Description generate_single_tooth(config::YamlReader& r) {
  const HitchPoints hitch = read_hitch_points(r);
  const double density = r.number("steel_density", 7800.0, 7000.0, 8100.0);
  config::YamlReader p = r.child("single_tooth");
  const CrushingTooth crushing_tooth = read_crushing_tooth(p, "working_diameter");
  const double tilt = crushing_tooth.tilt, edge = crushing_tooth.edge, diameter = 2.0 * crushing_tooth.tip_radius;
  const double tip_r = crushing_tooth.tip_radius, shaft_r = crushing_tooth.shaft_radius;
  const double shaft_len = p.number("shaft_length", 0.1, 0.04, 0.5);
  const int segments = p.integer("mesh_segments", 48, 12, 256);
  p.finish();
  if (!(shaft_len > edge + 0.012)) throw dem::ConfigError(p.path() + ".shaft_length must exceed the holder (tooth_edge + 12 mm)");

  DescriptionBuilder b("single_tooth", density);
  b.comment("Single straight crushing tooth on a short shaft (seed 001: Lu et al., 2023, section 3.1.1).");
  b.comment("tooth tilt " + format_number(tilt * 180 / dem::kPi) + " deg, edge " + format_number(edge) + " m, working diameter " +
            format_number(diameter) + " m");
  b.hitch_head(hitch);
  // The shaft's axis lies 0.3 m behind and 0.35 m below the lower hitch points, tip_r above the
  // depth reference (the lowest point of the tooth's working circle). A beam from the hitch and a
  // strut beside the shaft's end carry it, clear of the circle the tooth sweeps.
  const double x_shaft = -0.3, z_shaft = -0.35;
  const double strut_y = 0.5 * shaft_len + 0.015, strut_top = 0.05, strut_bottom = z_shaft;
  TriangleMesh frame = box_at(Vec3(0.35, 0.1, 0.08), pose_xyz_rpy(Vec3(-0.175, strut_y, 0), Vec3::Zero()));
  frame.append(box_at(Vec3(0.06, 0.03, strut_top - strut_bottom),
                      pose_xyz_rpy(Vec3(x_shaft, strut_y, 0.5 * (strut_top + strut_bottom)), Vec3::Zero())));
  frame.finalize();
  b.add_link("implement_frame", {{"frame", frame}});
  b.fixed("implement_hitch", "implement_frame", Vec3::Zero());
  TriangleMesh shaft = cylinder_at(shaft_r, shaft_len, segments, Eigen::Isometry3d::Identity());
  TriangleMesh holder, tooth;
  crushing_tooth.append_to(holder, tooth, 0.0, 0.0);
  holder.finalize();
  tooth.finalize();
  b.add_link("tooth_rotor", {{"tooth_shaft", shaft}, {"tooth_holder", holder}, {"crushing_tooth", tooth}});
  b.add_joint(make_joint("tooth_rotor_joint", "continuous", "implement_frame", "tooth_rotor", Vec3(x_shaft, 0, z_shaft)));
  b.add_frame("depth_reference");
  b.fixed("implement_hitch", "depth_reference", Vec3(x_shaft, 0, z_shaft - tip_r));
  return b.finish();
}

}  // namespace tillage::implements
