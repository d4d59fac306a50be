// The soil's state as a ROS run shows it while it runs (soil_state_node): the bonds broken since
// the first particle cloud, per region along the travel, and the height map's cell tops. Plain
// C++, so both are tested without a master.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "dem/types.h"
#include "metrics/tillage_metrics.h"

namespace tillage::metrics {

struct GrainBonds {
  uint32_t id;
  double x;     // m, along the travel
  float bonds;  // bonds the grain holds now (the cloud's field)
};

struct RegionBreakage {
  double region_start;  // m of x
  long bonds_broken;
};

// Each grain's bond count the first time it is seen is its start; a grain that holds fewer bonds
// later lost the difference, counted in the region where it is now.
class BondBreakageByRegion {
 public:
  // `region_length` in m; ConfigError unless it is > 0.
  explicit BondBreakageByRegion(double region_length);
  // The bonds broken since each grain's first cloud, per region holding a loss, by increasing x.
  std::vector<RegionBreakage> update(const std::vector<GrainBonds>& cloud);

 private:
  double region_length_;
  std::map<uint32_t, float> initial_bonds_;
};

// The centres of the grid's cells that hold soil, at the soil's top: (x, y, height), row by row in y.
std::vector<dem::Vec3> cell_tops(const HeightGrid& g);

}  // namespace tillage::metrics
