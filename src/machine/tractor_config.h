// The tractor's geometry as the YAML (config/machine/tractor.yaml) gives it: the three-point
// hitch in the side plane plus the chassis and wheels. One loader serves the URDF generator and
// tractor_hitch_node, so the drawn tractor and the kinematics cannot disagree.
#pragma once

#include <string>

#include "machine/hitch.h"

namespace tillage::config {
class YamlReader;
}

namespace tillage::machine {

struct TractorGeometry {
  HitchGeometry hitch;               // side plane: x rearward of the rear axle, z above the ground
  double lower_pin_spread = 0.825;   // ISO 730 cat II
  double lower_link_pivot_spread = 0.48;
  double pin_diameter = 0.028;       // ISO 730 cat II lower hitch pin
  double wheelbase = 2.3, track = 1.6;
  double rear_wheel_radius = 0.75, front_wheel_radius = 0.5;
  double rear_wheel_width = 0.4, front_wheel_width = 0.25;
  double pto_height = 0.6, pto_rear = 0.15;  // PTO shaft end: height, and distance behind the rear axle
  double mass = 3200.0;                      // kg
  void validate() const;
  // Where the lower links' lines meet in top view, measured forward from the lower pins (m).
  double convergence_distance() const;
};

TractorGeometry read_tractor_geometry(config::YamlReader& r);
TractorGeometry load_tractor_geometry(const std::string& yaml_path);  // the file's `tractor:` section

}  // namespace tillage::machine
