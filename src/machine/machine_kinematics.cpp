#include "machine/machine_kinematics.h"

#include <cmath>
#include <filesystem>

#include "dem/state_archive.h"
#include "machine/urdf_check.h"
#include "machine/urdf_collision.h"
#include "config/yaml_reader.h"

namespace tillage::machine {

using dem::ConfigError;
using dem::Vec3;

namespace {
const char* const kMachineFiles[] = {"tractor", "implement"};

std::string resolve_file(const std::string& file, const std::string& base_dir) {
  const std::filesystem::path p(file);
  return (p.is_absolute() ? p : std::filesystem::path(base_dir) / p).lexically_normal().string();
}
}  // namespace

void make_machine_files_absolute(YAML::Node machine, const std::string& base_dir) {
  const std::string dir = std::filesystem::absolute(base_dir.empty() ? "." : base_dir).string();
  for (const char* key : kMachineFiles)
    if (machine[key].IsScalar()) machine[key] = resolve_file(machine[key].Scalar(), dir);
}

MachineSpec read_machine_spec(config::YamlReader& r, const std::string& base_dir) {
  MachineSpec m;
  m.tractor_file = resolve_file(r.text(kMachineFiles[0]), base_dir);
  m.implement_file = resolve_file(r.text(kMachineFiles[1]), base_dir);
  m.speed = kmh_to_ms(r.number("speed_kmh", 0.0, 20.0));
  m.ramp_time = r.number("ramp_time", 0.0, 0.0, 10.0);
  const std::vector<double> start = r.has("start") ? r.numbers("start") : (r.raw("start"), std::vector<double>{0, 0, 0});
  if (start.size() != 3) throw ConfigError(r.path() + ".start: expected [x, y, z] of base_link in map (m)");
  m.start = Vec3(start[0], start[1], start[2]);
  m.start_given = r.has("start") && !r.boolean("auto_start_x", true);
  config::YamlReader d = r.child("depth_control");
  m.depth.mode = parse_depth_mode(d.choice("mode", "position", {"position", "draft", "float"}));
  m.depth.working_depth = d.number("working_depth", 0.0, 0.6);
  m.depth.draft_set_point = d.number("draft_set_point", 0.0, 0.0, 1e6);
  m.depth.draft_gain = d.number("draft_gain", 0.0, 0.0, 1.0);
  m.depth.max_rate = d.number("max_rate", 0.5, 1e-6, 5.0);
  m.depth.draft_filter_time = d.number("draft_filter_time", 0.0, 0.0, 10.0);
  m.depth.max_depth = d.number("max_depth", 0.0, 0.0, 0.6);
  if (d.has("set_point_steps")) {
    for (auto& st : d.list("set_point_steps")) {
      const double at = st.number("time", 1e-6, 1e4), draft = st.number("draft", 0.0, 1e6);
      st.finish();
      if (!m.depth.set_point_steps.empty() && !(at > m.depth.set_point_steps.back().first))
        throw ConfigError(d.path() + ".set_point_steps: the steps' times must increase");
      m.depth.set_point_steps.emplace_back(at, draft);
    }
  } else {
    d.raw("set_point_steps");
  }
  d.finish();
  m.pto_rpm = r.number("pto_rpm", 0.0, 0.0, 1200.0);
  if (r.has("drives")) {
    for (auto& dr : r.list("drives")) {
      DriveSpec s;
      s.joint = dr.text("joint");
      s.gear_ratio = dr.number("gear_ratio", 0.1, 20.0);
      dr.finish();
      m.drives.push_back(s);
    }
  } else {
    r.raw("drives");
  }
  m.tool_material = r.text("tool_material", "steel");
  m.bearing_friction = r.number("bearing_friction", 0.5, 0.0, 1e4);
  m.broad_phase = r.choice("broad_phase", "bullet_bvh", {"bullet_bvh", "grid"});
  if (r.has("tool_links")) {
    const YAML::Node n = r.raw("tool_links");
    if (!n.IsSequence() || n.size() == 0) throw ConfigError(r.path() + ".tool_links: expected a list of URDF link names");
    for (const auto& x : n) {
      if (!x.IsScalar()) throw ConfigError(r.path() + ".tool_links: expected a list of URDF link names");
      m.tool_links.push_back(x.Scalar());
    }
  } else {
    r.raw("tool_links");
  }
  if (r.has("periodic_tools"))
    m.periodic_tools = r.choice("periodic_tools", "", {"repeat", "section"}) == "section" ? dem::PeriodicTools::section
                                                                                          : dem::PeriodicTools::repeat;
  if (!m.drives.empty() && !(m.pto_rpm > 0))
    throw ConfigError(r.path() + ": drives need pto_rpm > 0 (allowed (0, 1200] r/min)");
  return m;
}

std::string package_root_of(const std::string& urdf_path) {
  return std::filesystem::path(urdf_path).parent_path().parent_path().string();
}

namespace {
// A file the machine section names that cannot be read is refused under the key that named it.
template <class Read>
auto named_by_key(const char* key, Read read) {
  try {
    return read();
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(key) + ": " + e.what());
  }
}
}  // namespace

MachineSpec resolve_start(MachineSpec spec) {
  if (spec.start_given) return spec;
  const auto links = named_by_key("machine.implement", [&] {
    return load_urdf_collisions(spec.implement_file, "tillage_sim", package_root_of(spec.implement_file));
  });
  const MachineState s0 = MachineKinematics::load(spec).state_at(0.0);
  double front = -1e9;
  for (const auto& l : links)
    for (const Vec3& v : l.mesh.vertices) front = std::max(front, (s0.base_in_map * s0.implement_in_base * l.pose_in_root * v).x());
  spec.start.x() -= front + 0.01;
  spec.start_given = true;
  return spec;
}

MachineKinematics::MachineKinematics(MachineSpec spec, TractorGeometry tractor, const Vec3& reference)
    : spec_(std::move(spec)), tractor_(std::move(tractor)), reference_(reference) {
  tractor_.validate();
  motion_.speed = spec_.speed;
  motion_.ramp_time = spec_.ramp_time;
  motion_.validate();
  spec_.depth.validate();
  // Every mode starts with the implement at its working depth below the ground under the wheels.
  set_rockshaft(rockshaft_for_point_height(tractor_.hitch, reference_, -spec_.depth.working_depth));
  lowest_rockshaft_ = tractor_.hitch.rockshaft_min;
  if (spec_.depth.mode == DepthMode::draft && spec_.depth.max_depth > 0.0) {
    if (spec_.depth.max_depth < spec_.depth.working_depth)
      throw ConfigError("machine.depth_control.max_depth = " + std::to_string(spec_.depth.max_depth) +
                        " m is shallower than its working_depth = " + std::to_string(spec_.depth.working_depth) + " m");
    // Lowering turns the rockshaft down: the angle at max_depth is the least the controller may set.
    lowest_rockshaft_ = rockshaft_for_point_height(tractor_.hitch, reference_, -spec_.depth.max_depth);
  }
}

void MachineKinematics::set_rockshaft(double q) {
  rockshaft_ = q;
  hitch_ = solve_hitch(tractor_.hitch, q);
  implement_in_base_ = implement_pose(hitch_);
}

Eigen::Isometry3d MachineKinematics::base_in_map(double t) const {
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.translation() = spec_.start + Vec3(motion_.distance(t), 0, 0);
  return b;
}

MachineKinematics MachineKinematics::load(const MachineSpec& spec) {
  const Vec3 ref = named_by_key("machine.implement", [&] {
    const Vec3 r = link_pose_at_zero(spec.implement_file, "depth_reference").translation();
    check_urdf(spec.implement_file, true);
    return r;
  });
  TractorGeometry tractor = named_by_key("machine.tractor", [&] { return load_tractor_geometry(spec.tractor_file); });
  return MachineKinematics(spec, std::move(tractor), ref);
}

void MachineKinematics::advance(double t, double draft) {
  if (t < time_) throw ConfigError("MachineKinematics::advance: time went backwards");
  const double dt = t - time_;
  if (spec_.depth.mode == DepthMode::draft) {
    // The controller hears the draft through its low-pass, and works to the set point in force
    // when the draft was measured.
    const DepthControl& c = spec_.depth;
    filtered_draft_ = c.draft_filter_time > 0.0 ? filtered_draft_ + (1.0 - std::exp(-dt / c.draft_filter_time)) * (draft - filtered_draft_)
                                                : draft;
    set_rockshaft(c.update(tractor_.hitch, rockshaft_, filtered_draft_, dt, c.set_point_at(time_), lowest_rockshaft_));
  }
  time_ = t;
}

void MachineKinematics::save_state(dem::StateWriter& w, const std::string& prefix) const {
  w.value(prefix + ".time", time_);
  w.value(prefix + ".rockshaft", rockshaft_);
  w.value(prefix + ".filtered_draft", filtered_draft_);
}

void MachineKinematics::load_state(const dem::StateReader& r, const std::string& prefix) {
  const double t = r.get<double>(prefix + ".time"), q = r.get<double>(prefix + ".rockshaft");
  if (!std::isfinite(t) || !(q >= tractor_.hitch.rockshaft_min && q <= tractor_.hitch.rockshaft_max))
    throw ConfigError(r.what() + ": " + prefix + " rockshaft angle " + std::to_string(q) + " rad is outside the hitch's range");
  set_rockshaft(q);
  time_ = t;
  filtered_draft_ = r.get<double>(prefix + ".filtered_draft");
}

MachineState MachineKinematics::state_at(double t) const {
  MachineState s;
  s.time = t;
  s.distance = motion_.distance(t);
  s.velocity = motion_.velocity(t);
  s.base_in_map = base_in_map(t);
  s.hitch = hitch_;
  s.implement_in_base = implement_in_base_;
  s.depth = -(s.implement_in_base * reference_).z();
  const HitchGeometry& g = tractor_.hitch;
  const auto angle = [](const Point2& from, const Point2& to) { return std::atan2(to.z - from.z, to.x - from.x); };
  const double rod = angle(s.hitch.lift_arm_end, s.hitch.lift_rod_attach) - s.hitch.rockshaft;
  const double top = angle(g.top_link_pivot, s.hitch.top_pin);
  const double pto = 2 * dem::kPi * spec_.pto_rpm / 60.0;
  JointSample& j = s.tractor_joints;
  const auto add = [](JointSample& js, const std::string& n, double p, double v) {
    js.names.push_back(n);
    js.positions.push_back(p);
    js.velocities.push_back(v);
  };
  // The hitch holds still between controller updates; its joint velocities are reported as 0.
  add(j, "rockshaft_joint", s.hitch.rockshaft, 0.0);
  for (const char* side : {"left", "right"}) {
    add(j, std::string("lift_rod_") + side + "_joint", rod, 0.0);
    add(j, std::string("lower_link_") + side + "_joint", s.hitch.lower_link_angle, 0.0);
  }
  add(j, "top_link_joint", top, 0.0);
  add(j, "pto_joint", std::fmod(pto * t, 2 * dem::kPi), pto);
  for (const char* side : {"left", "right"}) {
    add(j, std::string("rear_wheel_") + side + "_joint", std::fmod(s.distance / tractor_.rear_wheel_radius, 2 * dem::kPi),
        s.velocity / tractor_.rear_wheel_radius);
    add(j, std::string("front_wheel_") + side + "_joint", std::fmod(s.distance / tractor_.front_wheel_radius, 2 * dem::kPi),
        s.velocity / tractor_.front_wheel_radius);
  }
  for (const auto& d : spec_.drives) {
    const double w = pto / d.gear_ratio;
    add(s.implement_joints, d.joint, std::fmod(w * t, 2 * dem::kPi), w);
  }
  return s;
}

Eigen::Isometry3d as_transmitted(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  return Eigen::Isometry3d(Eigen::Translation3d(t.translation().x(), t.translation().y(), t.translation().z()) *
                           Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()));
}

HitchPose hitch_pose_of(const MachineState& s) { return {as_transmitted(s.base_in_map), as_transmitted(s.implement_in_base)}; }

int64_t period_nanoseconds(double period_s) {
  if (!(period_s > 0.0) || !(period_s < 1e6)) throw ConfigError("control period must be in (0, 1e6) s, got " + std::to_string(period_s));
  const double whole = std::floor(period_s);
  return static_cast<int64_t>(whole) * 1000000000 + static_cast<int64_t>(std::round((period_s - whole) * 1e9));
}

double tick_seconds(int64_t tick, int64_t period_ns) {
  const int64_t ns = tick * period_ns;
  return static_cast<double>(ns / 1000000000) + 1e-9 * static_cast<double>(ns % 1000000000);
}

}  // namespace tillage::machine
