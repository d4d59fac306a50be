#include "metrics/soil_state.h"

#include <cmath>
#include <string>

namespace tillage::metrics {

BondBreakageByRegion::BondBreakageByRegion(double region_length) : region_length_(region_length) {
  if (!(region_length > 0))
    throw dem::ConfigError("bond breakage: region_length = " + std::to_string(region_length) + " must be > 0 m");
}

std::vector<RegionBreakage> BondBreakageByRegion::update(const std::vector<GrainBonds>& cloud) {
  std::map<long, long> ends_lost;  // region index -> bond ends lost
  for (const GrainBonds& g : cloud) {
    const float initial = initial_bonds_.emplace(g.id, g.bonds).first->second;
    if (g.bonds < initial) ends_lost[std::lround(std::floor(g.x / region_length_))] += std::lround(initial - g.bonds);
  }
  std::vector<RegionBreakage> out;
  for (const auto& [region, ends] : ends_lost)
    out.push_back({region * region_length_, ends / 2});  // a bond has two ends
  return out;
}

std::vector<dem::Vec3> cell_tops(const HeightGrid& g) {
  std::vector<dem::Vec3> tops;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      if (std::isfinite(g.at(i, j)))
        tops.emplace_back(g.x0 + (i + 0.5) * g.cell, g.y0 + (j + 0.5) * g.cell, g.at(i, j));
  return tops;
}

}  // namespace tillage::metrics
