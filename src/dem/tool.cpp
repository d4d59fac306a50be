#include "dem/tool.h"

#include "dem/state_archive.h"

#include <algorithm>
#include <cmath>

namespace tillage::dem {

LinearTrajectory::LinearTrajectory(const Eigen::Isometry3d& start, const Vec3& velocity, double ramp_time)
    : start_(start), velocity_(velocity), ramp_(ramp_time) {
  if (!velocity.allFinite()) throw ConfigError("trajectory velocity must be finite");
  require_range("trajectory ramp_time", ramp_time, 0.0, 1e6);
}

Pose LinearTrajectory::at(double t) const {
  Pose p;
  double s = 0.0, v = 1.0;
  if (t <= 0.0) {
    s = 0.0;
    v = ramp_ > 0.0 ? 0.0 : 1.0;
  } else if (ramp_ > 0.0 && t < ramp_) {
    s = 0.5 * t * t / ramp_;
    v = t / ramp_;
  } else {
    s = t - 0.5 * ramp_;
    v = 1.0;
  }
  p.transform = start_;
  p.transform.translation() += velocity_ * s;
  p.linear_velocity = velocity_ * v;
  return p;
}

void SampledTrajectory::add(double t, const Eigen::Isometry3d& pose) {
  if (!times_.empty() && !(t > times_.back())) throw ConfigError("trajectory sample times must increase");
  times_.push_back(t);
  poses_.push_back(pose);
}

void SampledTrajectory::drop_after(double t) {
  const size_t keep = static_cast<size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  times_.resize(keep);
  poses_.resize(keep);
}

double SampledTrajectory::first_time_after(double t) const {
  if (times_.empty()) throw ConfigError("sampled trajectory has no samples");
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  return it == times_.end() ? times_.back() : *it;
}

Pose SampledTrajectory::at(double t) const {
  if (times_.empty()) throw ConfigError("sampled trajectory has no samples");
  Pose p;
  if (times_.size() == 1) {
    p.transform = poses_.front();
    return p;
  }
  // Outside the samples the end segments continue at their own twist: a step may end a fraction
  // of dt past the newest sample before the next one arrives, and must not see the tool stop.
  size_t k = static_cast<size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
  k = std::clamp<size_t>(k, 1, times_.size() - 1) - 1;
  const double dt = times_[k + 1] - times_[k], s = (t - times_[k]) / dt;
  const Quat qa(poses_[k].linear()), qb(poses_[k + 1].linear());
  const Eigen::AngleAxisd d(qb * qa.inverse());
  p.linear_velocity = (poses_[k + 1].translation() - poses_[k].translation()) / dt;
  p.angular_velocity = d.axis() * d.angle() / dt;
  if (s >= 0.0 && s <= 1.0) {
    p.transform.linear() = qa.slerp(s, qb).toRotationMatrix();
  } else {
    const double from_end = s < 0.0 ? s * dt : (s - 1.0) * dt;
    p.transform.linear() = (Eigen::AngleAxisd(d.angle() * from_end / dt, d.axis()) * (s < 0.0 ? qa : qb)).toRotationMatrix();
  }
  p.transform.translation() = (1 - s) * poses_[k].translation() + s * poses_[k + 1].translation();
  return p;
}

ToolLink::ToolLink(ToolLinkSpec spec, std::shared_ptr<const Trajectory> carrier)
    : spec_(std::move(spec)), carrier_(std::move(carrier)) {
  if (!carrier_) throw ConfigError("tool link " + spec_.name + ": needs a carrier trajectory");
  if (spec_.mesh.size() == 0) throw ConfigError("tool link " + spec_.name + ": empty mesh");
  if (spec_.mesh.normals.size() != spec_.mesh.size()) spec_.mesh.finalize();
  mesh_lower_ = spec_.mesh.lower();
  mesh_upper_ = spec_.mesh.upper();
  const double n = spec_.axis.norm();
  if (!(n > 0)) throw ConfigError("tool link " + spec_.name + ": joint axis must be non-zero");
  spec_.axis /= n;
  if (spec_.joint == JointKind::passive) {
    require_positive("tool link " + spec_.name + " inertia", spec_.inertia);
    require_range("tool link " + spec_.name + " bearing_friction", spec_.bearing_friction, 0.0, 1e9);
  }
  if (spec_.joint == JointKind::driven) rate_ = spec_.speed;
  require_positive("tool link " + spec_.name + " average_window", spec_.average_window);
}

Pose ToolLink::pose(double t) const {
  const Pose c = carrier_->at(t);
  Pose p;
  Eigen::Isometry3d joint = Eigen::Isometry3d::Identity();
  joint.linear() = Eigen::AngleAxisd(angle_, spec_.axis).toRotationMatrix();
  p.transform = c.transform * spec_.offset * joint;
  const Vec3 origin = p.transform.translation();
  p.linear_velocity = c.linear_velocity + c.angular_velocity.cross(origin - c.transform.translation());
  const Vec3 axis_world = (c.transform.linear() * spec_.offset.linear()) * spec_.axis;
  p.angular_velocity = c.angular_velocity + rate_ * axis_world;
  return p;
}

void ToolLink::set_drive_speed(double speed) {
  if (spec_.joint != JointKind::driven) throw ConfigError("tool link " + spec_.name + ": only a driven joint has a drive speed");
  spec_.speed = speed;
  rate_ = speed;
}

void ToolLink::advance_joint(double dt, double soil_torque) {
  switch (spec_.joint) {
    case JointKind::fixed:
      return;
    case JointKind::driven:
      rate_ = spec_.speed;
      break;
    case JointKind::passive: {
      // Coulomb bearing: sticks while the soil torque is below the friction torque.
      const double f = spec_.bearing_friction;
      if (rate_ == 0.0 && std::fabs(soil_torque) <= f) break;
      const double sign = rate_ != 0.0 ? (rate_ > 0 ? 1.0 : -1.0) : (soil_torque > 0 ? 1.0 : -1.0);
      const double next = rate_ + dt * (soil_torque - f * sign) / spec_.inertia;
      rate_ = (next * sign < 0.0) ? 0.0 : next;  // friction stops, never reverses, the rotation
      break;
    }
  }
  angle_ += rate_ * dt;
}

void ToolLink::set_loads(const LinkLoads& l, double t) {
  loads_ = l;
  history_.emplace_back(t, l);
  while (!history_.empty() && history_.front().first < t - spec_.average_window) history_.pop_front();
}

LinkLoads ToolLink::average_loads() const {
  LinkLoads a;
  if (history_.empty()) return a;
  for (const auto& [t, l] : history_) {
    a.force += l.force;
    a.torque += l.torque;
    a.shaft_torque += l.shaft_torque;
    a.shaft_power += l.shaft_power;
    a.contacts += l.contacts;
  }
  const double n = static_cast<double>(history_.size());
  a.force /= n;
  a.torque /= n;
  a.shaft_torque /= n;
  a.shaft_power /= n;
  a.contacts = static_cast<int>(std::lround(a.contacts / n));
  return a;
}

namespace {
void put_loads(ByteWriter& b, const LinkLoads& l) {
  b.put(l.force);
  b.put(l.torque);
  b.put(l.shaft_torque);
  b.put(l.shaft_power);
  b.put<int32_t>(l.contacts);
}
LinkLoads get_loads(ByteReader& b) {
  LinkLoads l;
  l.force = b.get<Vec3>();
  l.torque = b.get<Vec3>();
  l.shaft_torque = b.get<double>();
  l.shaft_power = b.get<double>();
  l.contacts = b.get<int32_t>();
  return l;
}
constexpr size_t kLoadBytes = 2 * sizeof(Vec3) + 2 * sizeof(double) + sizeof(int32_t);
}  // namespace

void SampledTrajectory::save_state(StateWriter& w, const std::string& prefix) const {
  std::vector<double> m;
  m.reserve(16 * poses_.size());
  for (const auto& p : poses_) m.insert(m.end(), p.matrix().data(), p.matrix().data() + 16);
  w.array(prefix + ".times", times_);
  w.array(prefix + ".poses", m);
}

void SampledTrajectory::load_state(const StateReader& r, const std::string& prefix) {
  std::vector<double> times, m;
  r.array(prefix + ".times", times);
  r.array(prefix + ".poses", m);
  if (m.size() != 16 * times.size()) throw ConfigError(r.what() + " is corrupted: " + prefix + " has " + std::to_string(times.size()) +
                                                       " times and " + std::to_string(m.size() / 16) + " poses");
  for (size_t k = 1; k < times.size(); ++k)
    if (!(times[k] > times[k - 1])) throw ConfigError(r.what() + " is corrupted: " + prefix + " times do not increase");
  times_ = std::move(times);
  poses_.resize(times_.size());
  for (size_t k = 0; k < poses_.size(); ++k) std::copy(m.begin() + 16 * k, m.begin() + 16 * (k + 1), poses_[k].matrix().data());
}

void ToolLink::save_state(StateWriter& w, const std::string& prefix) const {
  w.value(prefix + ".angle", angle_);
  w.value(prefix + ".rate", rate_);
  ByteWriter b;
  put_loads(b, loads_);
  b.put<uint64_t>(history_.size());
  for (const auto& [t, l] : history_) {
    b.put(t);
    put_loads(b, l);
  }
  w.blob(prefix + ".loads", std::move(b));
}

void ToolLink::load_state(const StateReader& r, const std::string& prefix) {
  angle_ = r.get<double>(prefix + ".angle");
  rate_ = r.get<double>(prefix + ".rate");
  ByteReader b = r.blob(prefix + ".loads");
  loads_ = get_loads(b);
  const uint64_t n = b.get<uint64_t>();
  if (n > b.remaining() / (sizeof(double) + kLoadBytes)) throw ConfigError(b.what() + " is corrupted: " + std::to_string(n) + " load samples");
  history_.clear();
  for (uint64_t k = 0; k < n; ++k) {
    const double t = b.get<double>();
    history_.emplace_back(t, get_loads(b));
  }
  r.finished(b);
}

}  // namespace tillage::dem
