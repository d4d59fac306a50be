#include "dem/types.h"

#include <cmath>
#include <sstream>

namespace tillage::dem {

void require_range(const std::string& key, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream msg;
    msg << key << " = " << value << " is out of range; allowed [" << lo << ", " << hi << "]";
    throw ConfigError(msg.str());
  }
}

void require_positive(const std::string& key, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream msg;
    msg << key << " = " << value << " must be a finite number > 0";
    throw ConfigError(msg.str());
  }
}

}  // namespace tillage::dem
