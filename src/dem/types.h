// Basic types shared by the DEM core. SI units everywhere, REP 103 axes (x forward, y left, z up).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace tillage::dem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

constexpr double kPi = 3.14159265358979323846;

// Thrown for any input the core refuses; the message names the offending key and its allowed range.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by the stability guard: the message says what blew up, where, when and which parameter to change.
class StabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks a scalar parameter against [lo, hi]; NaN fails. Used by every loader and constructor.
void require_range(const std::string& key, double value, double lo, double hi);
void require_positive(const std::string& key, double value);

}  // namespace tillage::dem
