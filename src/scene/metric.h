// One named number of a run's results (metrics.json, the metrics topic).
#pragma once

#include <string>

namespace tillage::scene {

struct Metric {
  std::string key;
  double value;
};

}  // namespace tillage::scene
