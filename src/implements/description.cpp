#include "implements/description.h"

#include <filesystem>
#include <fstream>

#include "config/overrides.h"
#include "config/yaml_reader.h"

namespace tillage::implements {

using dem::ConfigError;
namespace fs = std::filesystem;

double deg(double d) { return d * dem::kPi / 180.0; }

DescriptionBuilder::DescriptionBuilder(std::string robot, double density) : density_(density) {
  d_.robot.name = std::move(robot);
}

void DescriptionBuilder::add_link(const std::string& link, std::vector<Part> parts) {
  UrdfLink l;
  l.name = link;
  MassProperties total;
  for (auto& p : parts) {
    const std::string file = "meshes/" + d_.robot.name + "/" + p.name + ".stl";
    try {
      total += p.mass ? *p.mass
                      : p.sheet_thickness > 0 ? shell_mass(p.mesh, p.sheet_thickness, density_) : solid_mass(p.mesh, density_);
    } catch (const ConfigError& e) {
      throw ConfigError(d_.robot.name + " link " + link + " part " + p.name + ": " + e.what());
    }
    l.meshes.push_back("package://tillage_sim/urdf/" + file);
    d_.meshes.push_back({file, std::move(p.mesh)});
  }
  if (!parts.empty()) l.inertial = total;
  d_.robot.links.push_back(std::move(l));
}

void DescriptionBuilder::add_frame(const std::string& link) { d_.robot.links.push_back(UrdfLink{link, {}, {}}); }

void DescriptionBuilder::fixed(const std::string& parent, const std::string& child, const Vec3& xyz, const Vec3& rpy) {
  d_.robot.joints.push_back(make_joint(child + "_joint", "fixed", parent, child, xyz, rpy));
}

void DescriptionBuilder::hitch_head(const HitchPoints& h) {
  // The mast: a plate from the lower pins' cross shaft up to the top pin.
  std::vector<Part> mast;
  mast.push_back({"mast", box_at(Vec3(0.04, 0.16, h.mast_height), pose_xyz_rpy(Vec3(0, 0, 0.5 * h.mast_height), Vec3::Zero()))});
  mast.push_back({"cross_shaft", cylinder_at(0.014, h.lower_pin_spread, 24, Eigen::Isometry3d::Identity())});
  // KDL (robot_state_publisher) cannot give a root link an inertia: the root is a bare frame.
  add_frame("implement_hitch");
  add_link("implement_mast", std::move(mast));
  fixed("implement_hitch", "implement_mast", Vec3::Zero());
  for (const char* f : {"implement_lower_pin_left", "implement_lower_pin_right", "implement_top_pin"}) add_frame(f);
  fixed("implement_hitch", "implement_lower_pin_left", Vec3(0, 0.5 * h.lower_pin_spread, 0));
  fixed("implement_hitch", "implement_lower_pin_right", Vec3(0, -0.5 * h.lower_pin_spread, 0));
  fixed("implement_hitch", "implement_top_pin", Vec3(0, 0, h.mast_height));
}

MassProperties tube_mass(double ro, double ri, double len, double density) {
  MassProperties p;
  p.mass = density * dem::kPi * (ro * ro - ri * ri) * len;
  const double axial = 0.5 * p.mass * (ro * ro + ri * ri);
  const double across = p.mass * (3 * (ro * ro + ri * ri) + len * len) / 12;
  p.inertia = Eigen::Vector3d(across, axial, across).asDiagonal();
  return p;
}

HitchPoints read_hitch_points(config::YamlReader& r) {
  HitchPoints h;
  if (!r.has("hitch")) {
    r.raw("hitch");
    return h;
  }
  config::YamlReader c = r.child("hitch");
  // ISO 730: category 1 683 mm / 460 mm, category 2 825 / 610, category 3 965 / 685.
  h.lower_pin_spread = c.number("lower_pin_spread", h.lower_pin_spread, 0.6, 1.2);
  h.mast_height = c.number("mast_height", h.mast_height, 0.4, 0.8);
  c.finish();
  return h;
}

YAML::Node resolve_parameters(const std::string& path, const std::vector<config::Override>& overrides) {
  const YAML::Node root = config::load_yaml_file(path);
  if (!root.IsMap()) throw ConfigError(path + ": expected a map of parameters");
  return config::apply_overrides(root, overrides, path);
}

Description generate_description(const std::string& path, const std::vector<config::Override>& overrides) {
  config::YamlReader r(resolve_parameters(path, overrides), path);
  const std::string kind =
      r.choice("kind", "", {"in_situ_plough", "subsoiler_roller", "single_tooth", "strip_tiller", "disc_cultivator", "tractor"});
  Description d;
  if (kind == "in_situ_plough") d = generate_in_situ_plough(r);
  else if (kind == "subsoiler_roller") d = generate_subsoiler_roller(r);
  else if (kind == "single_tooth") d = generate_single_tooth(r);
  else if (kind == "strip_tiller") d = generate_strip_tiller(r);
  else if (kind == "disc_cultivator") d = generate_disc_cultivator(r);
  else d = generate_tractor(r);
  r.finish();
  return d;
}

void write_description(const Description& d, const std::string& urdf_dir) {
  std::vector<std::pair<fs::path, fs::path>> renames;
  const auto stage = [&](const fs::path& final_path) {
    fs::create_directories(final_path.parent_path());
    const fs::path tmp = final_path.string() + ".tmp";
    renames.emplace_back(tmp, final_path);
    return tmp;
  };
  for (const auto& m : d.meshes)
    dem::save_stl_binary(m.mesh, stage(fs::path(urdf_dir) / m.file).string(), "tillage_sim " + m.file);
  {
    const fs::path tmp = stage(fs::path(urdf_dir) / (d.robot.name + ".urdf"));
    std::ofstream f(tmp, std::ios::trunc);
    f << d.robot.to_xml();
    if (!f) throw ConfigError("cannot write '" + tmp.string() + "'");
  }
  for (const auto& [tmp, final_path] : renames) fs::rename(tmp, final_path);
}

}  // namespace tillage::implements
