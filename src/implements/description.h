// An implement (or tractor) description: the URDF document and the STL meshes it names,
// generated from a parameter YAML (config/implements/*.yaml) and written into urdf/.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config/overrides.h"
#include "implements/urdf_writer.h"

namespace tillage::config {
class YamlReader;
}

namespace tillage::implements {

struct MeshFile {
  std::string file;  // relative to the urdf/ folder: meshes/<robot>/<part>.stl
  TriangleMesh mesh;
};

struct Description {
  UrdfRobot robot;
  std::vector<MeshFile> meshes;
};

// ISO 730 category II three-point hitch points on the implement.
struct HitchPoints {
  double lower_pin_spread = 0.825;  // between the lower hitch points' shoulders (m)
  double mast_height = 0.610;       // lower hitch points to the upper one (m)
};

// Builds links from parts, computing each link's mass and inertia from its meshes.
class DescriptionBuilder {
 public:
  DescriptionBuilder(std::string robot, double steel_density);
  struct Part {
    std::string name;            // file stem
    TriangleMesh mesh;           // link frame
    double sheet_thickness = 0;  // 0: a closed solid; > 0: an open sheet of this plate thickness
    std::optional<MassProperties> mass{};  // overrides the mesh's (a hollow shaft meshed solid)
  };
  void add_link(const std::string& link, std::vector<Part> parts);
  void add_frame(const std::string& link);  // massless frame (hitch points, depth reference)
  void add_joint(UrdfJoint j) { d_.robot.joints.push_back(std::move(j)); }
  void fixed(const std::string& parent, const std::string& child, const Vec3& xyz, const Vec3& rpy = Vec3::Zero());
  // The common implement head: root link implement_hitch with the pins, and the depth reference.
  void hitch_head(const HitchPoints& h);
  void comment(const std::string& line) { d_.robot.comment_lines.push_back(line); }
  Description finish() { return std::move(d_); }

 private:
  Description d_;
  double density_;
};

HitchPoints read_hitch_points(config::YamlReader& r);
// A tube along y centred at the origin (hollow rotor shafts).
MassProperties tube_mass(double outer_radius, double inner_radius, double length, double density);
// A subsoiler shank in its own frame: origin at the point's tip, x forward, rising `height`.
TriangleMesh subsoiler_shank(double height, double thickness, double point_length, double lift);
// Seed 001's straight crushing tooth, square in section, in a holder on a shaft along y.
struct CrushingTooth {
  double tilt, edge, tip_radius, length, in_holder, shaft_radius;  // rad, m
  // The holder and the tooth at angle phi about the shaft (0 ahead, growing as the roller turns
  // forward) and at y along it, appended to the two meshes.
  void append_to(TriangleMesh& holders, TriangleMesh& teeth, double phi, double y) const;
};
// The tooth's keys in a generator's section (tooth_tilt_deg, tooth_edge, tooth_length,
// tooth_in_holder, shaft_diameter and the working circle's diameter under diameter_key).
CrushingTooth read_crushing_tooth(config::YamlReader& p, const std::string& diameter_key);

// Reads the YAML with the overrides set over it (config/overrides.h; its `kind:` key chooses the
// generator) and generates the description. Throws ConfigError naming the key and its allowed
// range for a parameter out of range.
Description generate_description(const std::string& yaml_path, const std::vector<config::Override>& overrides = {});
// The parameters generate_description reads, as one YAML tree (tillage_implement_gen --print-resolved).
YAML::Node resolve_parameters(const std::string& yaml_path, const std::vector<config::Override>& overrides = {});
// Writes <urdf_dir>/<robot>.urdf and its meshes; files are written to temporaries and renamed, so
// a failure leaves no half-written description.
void write_description(const Description& d, const std::string& urdf_dir);

// Generators (each reads its own section; tests call them with edited parameters).
Description generate_in_situ_plough(config::YamlReader& r);
Description generate_subsoiler_roller(config::YamlReader& r);
Description generate_strip_tiller(config::YamlReader& r);
Description generate_disc_cultivator(config::YamlReader& r);
Description generate_single_tooth(config::YamlReader& r);
Description generate_tractor(config::YamlReader& r);

double deg(double degrees);  // to radians

}  // namespace tillage::implements
