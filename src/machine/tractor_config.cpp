#include "machine/tractor_config.h"

#include <cmath>

#include "config/yaml_reader.h"

namespace tillage::machine {

using dem::ConfigError;

void TractorGeometry::validate() const {
  hitch.validate();
  if (!(lower_link_pivot_spread < lower_pin_spread))
    throw ConfigError("tractor.lower_link_pivot_spread must be less than lower_pin_spread (the links converge forward)");
}

double TractorGeometry::convergence_distance() const {
  // Lower links of length L run from pivots s_p apart to pins s apart: the lines meet
  // L s / (s - s_p) ahead of the pins (taking the link's top-view length as L).
  return hitch.lower_link_length * lower_pin_spread / (lower_pin_spread - lower_link_pivot_spread);
}

namespace {
Point2 point(config::YamlReader& r, const std::string& key, double lo, double hi) {
  const std::vector<double> v = r.numbers(key);
  if (v.size() != 2) throw ConfigError(r.path() + "." + key + ": expected [x_rearward, z_up] in m");
  for (double c : v)
    if (!(c >= lo && c <= hi)) {
      throw ConfigError(r.path() + "." + key + ": coordinates must lie in [" + std::to_string(lo) + ", " +
                        std::to_string(hi) + "] m");
    }
  return {v[0], v[1]};
}
}  // namespace

TractorGeometry read_tractor_geometry(config::YamlReader& r) {
  TractorGeometry t;
  config::YamlReader h = r.child("hitch");
  t.hitch.lower_link_pivot = point(h, "lower_link_pivot", -1.0, 2.0);
  t.hitch.top_link_pivot = point(h, "top_link_pivot", -1.0, 2.0);
  t.hitch.rockshaft = point(h, "rockshaft", -1.0, 2.0);
  t.hitch.lower_link_length = h.number("lower_link_length", 0.3, 1.5);
  t.hitch.top_link_length = h.number("top_link_length", 0.3, 1.5);
  t.hitch.mast_height = h.number("mast_height", 0.4, 0.8);
  t.hitch.lift_arm_length = h.number("lift_arm_length", 0.1, 0.8);
  t.hitch.lift_rod_length = h.number("lift_rod_length", 0.2, 1.5);
  t.hitch.lift_rod_attach = h.number("lift_rod_attach", 0.05, 1.5);
  t.hitch.rockshaft_min = h.number("rockshaft_min", -3.2, 3.2);
  t.hitch.rockshaft_max = h.number("rockshaft_max", -3.2, 3.2);
  t.lower_pin_spread = h.number("lower_pin_spread", 0.825, 0.5, 1.3);
  t.lower_link_pivot_spread = h.number("lower_link_pivot_spread", 0.48, 0.2, 1.2);
  t.pin_diameter = h.number("pin_diameter", 0.028, 0.015, 0.06);
  h.finish();
  t.wheelbase = r.number("wheelbase", t.wheelbase, 1.5, 3.5);
  t.track = r.number("track", t.track, 1.0, 2.5);
  t.rear_wheel_radius = r.number("rear_wheel_radius", t.rear_wheel_radius, 0.4, 1.0);
  t.front_wheel_radius = r.number("front_wheel_radius", t.front_wheel_radius, 0.3, 0.8);
  t.rear_wheel_width = r.number("rear_wheel_width", t.rear_wheel_width, 0.2, 0.8);
  t.front_wheel_width = r.number("front_wheel_width", t.front_wheel_width, 0.15, 0.6);
  t.pto_height = r.number("pto_height", t.pto_height, 0.4, 0.9);
  t.pto_rear = r.number("pto_rear", t.pto_rear, 0.0, 0.6);
  t.mass = r.number("mass", t.mass, 1000.0, 10000.0);
  t.validate();
  return t;
}

TractorGeometry load_tractor_geometry(const std::string& path) {
  const YAML::Node root = config::load_yaml_file(path);
  config::YamlReader r(root, path);
  r.text("kind");
  config::YamlReader t = r.child("tractor");
  TractorGeometry g = read_tractor_geometry(t);
  t.finish();
  r.finish();
  return g;
}

}  // namespace tillage::machine
