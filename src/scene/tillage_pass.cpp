#include "scene/tillage_pass.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <unordered_map>

#include "dem/state_archive.h"
#include "machine/urdf_collision.h"
#include "metrics/clods.h"
#include "metrics/strip_walls.h"
#include "metrics/tillage_metrics.h"
#include "scene/runner.h"

namespace tillage::scene {

using dem::ConfigError;
using dem::Vec3;

namespace {
// Batches for the errors of the time-averaged loads: five spans of the steady window, each about
// 0.1 s in the papers' scenes - longer than a blade pass or a soil wedge's build-up and failure.
constexpr int kLoadBatches = 5;
}  // namespace

Eigen::Isometry3d TillagePass::world_from_map() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec3(0, 0, ground_);
  return t;
}

TillagePass::TillagePass(const Scenario& s, dem::Simulation& sim, double surface, std::optional<machine::HitchPose> external_first)
    : scenario_(s),
      sim_(sim),
      surface_(surface),
      t0_(sim.time()),
      ground_(surface + (s.bed.ridges && s.bed.ridge_depth_from_crest ? s.bed.ridges->height : 0.0)),
      next_tick_(sim.time()) {
  external_ = external_first.has_value();
  period_ns_ = machine::period_nanoseconds(s.run.control_period);
  const machine::MachineSpec spec = machine::resolve_start(*s.machine);
  const std::vector<machine::LinkCollision> links = select_tool_links(
      spec, machine::load_urdf_collisions(spec.implement_file, "tillage_sim", machine::package_root_of(spec.implement_file)));
  machine_ = std::make_shared<machine::MachineKinematics>(machine::MachineKinematics::load(spec));
  carrier_ = std::make_shared<dem::SampledTrajectory>();
  const machine::HitchPose first = external_ ? *external_first : machine::hitch_pose_of(machine_->state());
  carrier_->add(t0_, world_from_map() * first.base_in_map * first.implement_in_base);
  double r_max = 0.0;
  for (double r : sim.particles().radius) r_max = std::max(r_max, r);
  add_tools(spec, links, r_max);
  record_before_pass();
  front_limit_ = s.bin.length - std::max(2.0 * r_max, s.run.stop_before_wall);
  samples_.push_back(sample());
  sim.reset_max_overlap();
}

std::vector<machine::LinkCollision> TillagePass::select_tool_links(const machine::MachineSpec& spec,
                                                                   std::vector<machine::LinkCollision> links) {
  if (spec.tool_links.empty()) return links;
  std::vector<machine::LinkCollision> chosen;
  for (const auto& name : spec.tool_links) {
    auto it = std::find_if(links.begin(), links.end(), [&](const machine::LinkCollision& l) { return l.link == name; });
    if (it == links.end()) throw ConfigError("machine.tool_links: '" + name + "' is not a link with collision geometry in " + spec.implement_file);
    chosen.push_back(*it);
  }
  // The other repeats of a periodic bin move as the simulated one: their moving joints follow
  // the simulated link of the same name but for the repeat number (disc_1_left <- disc_3_left).
  const auto without_digits = [](std::string n) {
    n.erase(std::remove_if(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c); }), n.end());
    return n;
  };
  for (const auto& l : links) {
    if (l.joint == "fixed" || std::find(spec.tool_links.begin(), spec.tool_links.end(), l.link) != spec.tool_links.end()) continue;
    for (size_t c = 0; c < chosen.size(); ++c)
      if (chosen[c].joint != "fixed" && without_digits(chosen[c].link) == without_digits(l.link)) repeat_joints_.push_back({l.joint_name, c});
  }
  return chosen;
}

void TillagePass::add_tools(const machine::MachineSpec& spec, const std::vector<machine::LinkCollision>& links, double r_max) {
  dem::ToolSet& tools = sim_.enable_tools(spec.broad_phase);
  tools.set_query_cell(2.0 * r_max);
  const int material = sim_.materials().index_of(spec.tool_material);
  const double pto = 2 * dem::kPi * spec.pto_rpm / 60.0;
  for (const auto& l : links) {
    dem::ToolLinkSpec t;
    t.name = l.link;
    t.mesh = l.mesh;
    t.material = material;
    t.offset = l.pose_in_root;
    t.axis = l.axis;
    t.average_window = 10 * scenario_.run.control_period;
    if (l.joint != "fixed") {
      t.joint = dem::JointKind::passive;
      for (const auto& d : spec.drives)
        if (d.joint == l.joint_name) {
          t.joint = dem::JointKind::driven;
          t.speed = pto / d.gear_ratio;
        }
      if (t.joint == dem::JointKind::passive) {
        if (!(l.axis_inertia > 0))
          throw ConfigError(spec.implement_file + ": passive joint " + l.joint_name + " needs a link inertia");
        t.inertia = l.axis_inertia;
        t.bearing_friction = spec.bearing_friction;
      }
    }
    tools.add(t, carrier_);
    joint_of_link_.push_back(l.joint_name);
  }
  if (spec.periodic_tools) tools.periodic_tools = *spec.periodic_tools;
  if (spec.periodic_tools != dem::PeriodicTools::section) return;
  try {
    // Soil the tools reach rises at most a ridge's height above the surface; 0.25 m allows for
    // the highest ridge a scene builds.
    dem::check_tools_fold_into_section(tools, sim_.config().periodic_y, t0_, surface_ + 0.25);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string("machine.start (machine.periodic_tools: section): ") + e.what());
  }
}

// The bed as the pass finds it, for the metrics that compare after with before.
void TillagePass::record_before_pass() {
  const Scenario& s = scenario_;
  dem::Simulation& sim = sim_;
  if (s.metrics.soil_fall_rate)
    volume_before_ = metrics::particle_volume_in_box(sim.particles(), region_box(*s.metrics.soil_fall_rate, surface_));
  for (const auto& [name, box] : s.metrics.other_fall_boxes)
    other_volumes_before_.push_back(metrics::particle_volume_in_box(sim.particles(), region_box(box, surface_)));
  // The implement enters through the rear wall. Rotors throw soil backwards, and the wall would pin
  // that soil against their teeth: with run.open_rear_wall it opens as the pass starts (the soil
  // face behind the start may then slump; metric zones keep clear of it).
  if (s.run.open_rear_wall)
    for (size_t w = 0; w < sim.walls().size(); ++w)
      if (sim.walls().wall(w).name == "rear") sim.walls().wall(w).point.x() = -1e3;
  if (sim.bonds()) breaks_before_ = sim.bonds()->breaks().size();
  if (s.markers) place_markers();
  if (!(s.bed.ridges && s.metrics.surface)) return;
  const std::vector<char> soil = soil_mask(metrics::resting_on_bed(sim.particles(), 0.0, 0.01, sim.config().periodic_y));
  const auto& pr = *s.metrics.surface;
  for (int k = 0; k < pr.stations; ++k) {
    const double x = pr.station_x(k);
    const double spacing = pr.sample_spacing();
    crest_before_.push_back(metrics::surface_profile(sim.particles(), x, 2.0 * spacing, pr.y_lo, pr.y_hi, pr.samples, &soil));
  }
}

std::vector<char> TillagePass::soil_mask(const std::vector<char>& on_bed) const {
  std::vector<char> soil = on_bed;
  const dem::Particles& p = sim_.particles();
  for (size_t i = 0; i < p.size(); ++i)
    if (stem_of_.count(p.id[i])) soil[i] = 0;
  return soil;
}

// Seedlings: the stems the bed was prepared with (clumps of the plant material). Weeds: soil grains
// off the crests whose top lies within weed_depth of the surface there, drawn with the scenario's
// seed from those grains in id order, weeds_per_m2 of the plan area off the crests - the same
// grains on every run of the bed.
void TillagePass::place_markers() {
  const MarkerSpec& m = *scenario_.markers;
  const metrics::RidgeProfile& rp = *scenario_.bed.ridges;
  const dem::Particles& p = sim_.particles();
  const dem::Clumps& c = sim_.clumps();
  if (m.seedlings) {
    const int plant = sim_.materials().index_of(m.plant_material);
    for (size_t k = 0; k < c.size(); ++k) {
      const uint32_t first = c.members[c.member_start[k]];
      if (p.material[first] != plant) continue;
      uint32_t root = first;
      double top = -1e300;
      for (uint32_t j = c.member_start[k]; j < c.member_start[k + 1]; ++j) {
        const uint32_t i = c.members[j];
        if (p.x[i].z() < p.x[root].z()) root = i;
        top = std::max(top, p.x[i].z() + p.radius[i]);
        stem_of_[p.id[i]] = markers_.size();
      }
      Marker s;
      s.seedling = true;
      s.id = p.id[root];
      s.start = p.x[root];
      s.ground = surface_ + rp.rise(p.x[root].y());
      s.height = top - s.ground;
      markers_.push_back(s);
    }
    sim_.tools()->record_contacts = true;
  }
  if (m.weeds) {
    const double r_mean = p.mean_radius();
    std::vector<dem::Vec3> tops;
    std::vector<double> radii;
    std::vector<size_t> soil;
    for (size_t i = 0; i < p.size(); ++i)
      if (p.clump[i] < 0) {
        tops.push_back(p.x[i]);
        radii.push_back(p.radius[i]);
        soil.push_back(i);
      }
    const metrics::HeightGrid g = metrics::height_grid(tops, radii, 2.0 * r_mean);
    std::vector<std::pair<uint32_t, size_t>> candidates;  // (id, index)
    for (size_t k = 0; k < soil.size(); ++k) {
      const dem::Vec3& x = tops[k];
      if (x.x() < m.x_lo || x.x() > m.x_hi || rp.from_crest(x.y()) <= 0.5 * rp.crest_width) continue;
      const int gi = std::min(g.nx - 1, static_cast<int>((x.x() - g.x0) / g.cell));
      const int gj = std::min(g.ny - 1, static_cast<int>((x.y() - g.y0) / g.cell));
      if (x.z() + radii[k] >= g.at(gi, gj) - m.weed_depth) candidates.emplace_back(p.id[soil[k]], soil[k]);
    }
    std::sort(candidates.begin(), candidates.end());
    std::mt19937_64 rng(static_cast<uint64_t>(m.weed_seed));
    std::shuffle(candidates.begin(), candidates.end(), rng);
    const double area = (m.x_hi - m.x_lo) * scenario_.bin.width * (1.0 - rp.crest_width / rp.spacing);
    const size_t count = std::min(candidates.size(), static_cast<size_t>(std::lround(m.weeds_per_m2 * area)));
    // A weed's grain starts up to weeds.depth under the surface: burial is the soil the pass adds
    // over it, not the cover it started with.
    const std::vector<char> resting = soil_mask(metrics::resting_on_bed(p, 0.0, 0.01, sim_.config().periodic_y));
    for (size_t k = 0; k < count; ++k) {
      Marker w;
      const size_t i = candidates[k].second;
      w.id = candidates[k].first;
      w.start = p.x[i];
      w.ground = surface_ + rp.rise(w.start.y());
      w.cover = metrics::soil_top_near(p, resting, w.start.x(), w.start.y(), 2.0 * r_mean) - (w.start.z() + p.radius[i]);
      markers_.push_back(w);
    }
  }
}

LoadSample TillagePass::sample() const {
  LoadSample l;
  const dem::ToolSet& tools = *sim_.tools();
  const dem::Pose pose = carrier_->at(sim_.time());
  l.time = sim_.time() - t0_;
  Vec3 f = Vec3::Zero();
  double shafts = 0.0;
  int passive = 0;
  for (size_t i = 0; i < tools.size(); ++i) {
    const dem::LinkLoads& ld = tools.link(i).loads();
    f += ld.force;
    if (tools.link(i).spec().joint == dem::JointKind::driven) {
      shafts += ld.shaft_power;
      l.shaft_torque += ld.shaft_torque;
    }
    if (tools.link(i).spec().joint == dem::JointKind::passive && ld.contacts > 0) {  // links working the soil
      l.passive_speed += std::fabs(tools.link(i).angular_speed());  // mirrored discs turn opposite ways
      ++passive;
    }
  }
  if (passive) l.passive_speed /= passive;
  l.draft = -f.x();
  l.vertical = f.z();
  l.lateral = f.y();
  l.depth = ground_ - (pose.transform * machine_->depth_reference()).z();
  l.power = l.draft * pose.linear_velocity.x() + shafts;
  l.front = front();
  return l;
}

// Foremost x of the tool parts below 100 mm above the prepared surface (frames and masts higher up
// may pass over the front wall).
double TillagePass::front() const {
  const dem::ToolSet& tools = *sim_.tools();
  double x = -1e300;
  for (size_t i = 0; i < tools.size(); ++i) {
    const Eigen::Isometry3d p = tools.link(i).pose(sim_.time()).transform;
    for (const Vec3& v : tools.link(i).spec().mesh.vertices) {
      const Vec3 w = p * v;
      if (w.z() < ground_ + 0.1) x = std::max(x, w.x());  // parts that can meet the soil
    }
  }
  return x;
}

void TillagePass::add_hitch_pose(double machine_t, const machine::HitchPose& p) {
  if (!(machine_t > last_pose_time_))
    throw std::runtime_error("tillage pass: implement pose for machine time " + std::to_string(machine_t) +
                             " s is not after the previous one (" + std::to_string(last_pose_time_) + " s)");
  // Once the machine has stopped for the rest, later poses (the tractor driving on) are not used.
  if (!stopped_machine_) carrier_->add(t0_ + machine_t, world_from_map() * p.base_in_map * p.implement_in_base);
  last_pose_time_ = machine_t;
}

double TillagePass::end_time() const {
  if (scenario_.run.rest_max_time <= 0.0) return pass_end_time();
  return rested_at_ >= 0 ? rested_at_ : pass_end_time() + scenario_.run.rest_max_time;
}

bool TillagePass::resting() const {
  return scenario_.run.rest_max_time > 0.0 && sim_.time() >= pass_end_time() - 0.5 * sim_.dt();
}

// The machine stops where it is: the implement is held at the pose the pass's last step moved
// towards (one more sample of the same pose a control period later, so the carrier's last segment
// has no twist) and the driven rotors stop; passive ones run down on their bearings. With its own
// kinematics that pose is the newest the pass added; a node hands in each tick's pose before the
// DEM steps to it, so it may already have sent the next one, which is then not driven to - else
// the implement would move a tick further through the node set than headless.
void TillagePass::stop_machine() {
  const double held_t = external_ ? carrier_->first_time_after(sim_.time() - 0.5 * sim_.dt()) : t0_ + last_pose_time_;
  carrier_->drop_after(held_t);
  const dem::Pose held = carrier_->at(held_t);
  carrier_->add(held_t + scenario_.run.control_period, held.transform);
  dem::ToolSet& tools = *sim_.tools();
  for (size_t i = 0; i < tools.size(); ++i)
    if (tools.link(i).spec().joint == dem::JointKind::driven) tools.link(i).set_drive_speed(0.0);
  stopped_machine_ = true;
}

void TillagePass::before_step() {
  if (resting()) {
    if (!stopped_machine_) stop_machine();
    return;
  }
  // The same test as ScenarioRunner::advance_to's loop, so a node that adds the pose for tick k
  // and then advances to it steps exactly the steps the pass steps on its own.
  while (!(sim_.time() < t0_ + last_pose_time_ - 0.5 * sim_.dt())) {
    if (external_)
      throw std::runtime_error("tillage pass: no implement pose after machine time " + std::to_string(last_pose_time_) +
                               " s; the DEM does not step ahead of the poses");
    const double t = machine::tick_seconds(next_pose_tick_++, period_ns_);
    // The controller hears the draft of the last tick, as tractor_hitch_node hears implement/draft.
    machine_->advance(t, samples_.back().draft);
    add_hitch_pose(t, machine::hitch_pose_of(machine_->state()));
  }
}

void TillagePass::after_step() {
  if (!stem_of_.empty())
    for (const dem::ToolContactRecord& c : sim_.tools()->last_contacts) {
      const auto it = stem_of_.find(c.particle);
      if (it != stem_of_.end()) markers_[it->second].struck = true;
    }
  if (stopped_machine_) {
    // At rest: every 100 steps, once the shortest rest is over, the soil's mean kinetic energy.
    const double rest = sim_.time() - pass_end_time();
    if (rested_at_ < 0 && sim_.step_count() % 100 == 0 && rest >= scenario_.run.rest_min_time &&
        sim_.kinetic_energy() / static_cast<double>(sim_.particles().size()) < scenario_.run.rest_kinetic_energy)
      rested_at_ = sim_.time();
    return;
  }
  if (sim_.time() < next_tick_ - 0.5 * sim_.dt()) return;
  next_tick_ += scenario_.run.control_period;
  samples_.push_back(sample());
  if (stopped_at_ < 0 && samples_.back().front > front_limit_) stopped_at_ = sim_.time();
}

template <class Archive>
void TillagePass::carry_state(Archive& a) {
  a.value("pass.t0", t0_);
  a.value("pass.next_pose_tick", next_pose_tick_);
  a.value("pass.last_pose_time", last_pose_time_);
  a.value("pass.next_tick", next_tick_);
  a.value("pass.stopped_at", stopped_at_);
  a.value("pass.front_limit", front_limit_);
  // What the metrics compare the tilled bed with, taken when the pass started.
  a.value("pass.volume_before", volume_before_);
  a.value("pass.breaks_before", breaks_before_);
  // The load samples every load metric averages.
  dem::carry_records(a, "pass.samples", samples_);
  // The rest after the pass, and the other fall-rate boxes' soil before it.
  a.value("pass.stopped_machine", stopped_machine_);
  a.value("pass.rested_at", rested_at_);
  a.array("pass.other_volumes_before", other_volumes_before_);
  // The surface profiles over the crest before the pass, one row per station.
  std::vector<double> rows;
  double row_length = crest_before_.empty() ? 0.0 : static_cast<double>(crest_before_.front().size());
  for (const auto& r : crest_before_) rows.insert(rows.end(), r.begin(), r.end());
  a.value("pass.crest_before_row", row_length);
  a.array("pass.crest_before", rows);
  if constexpr (Archive::kLoading) {
    crest_before_.clear();
    const size_t n = static_cast<size_t>(row_length);
    if (n == 0 ? !rows.empty() : rows.size() % n != 0) throw ConfigError(a.what() + ": entry pass.crest_before is not whole rows");
    for (size_t k = 0; n > 0 && k < rows.size(); k += n) crest_before_.emplace_back(rows.begin() + k, rows.begin() + k + n);
  }
  // The markers as they started, and which stem sphere is whose.
  struct MarkerRecord {
    double seedling, id, x, y, z, ground, height, struck, cover;
  };
  std::vector<MarkerRecord> marks;
  for (const Marker& m : markers_)
    marks.push_back({m.seedling ? 1.0 : 0.0, double(m.id), m.start.x(), m.start.y(), m.start.z(), m.ground, m.height, m.struck ? 1.0 : 0.0, m.cover});
  dem::carry_records(a, "pass.markers", marks);
  std::vector<double> stems;
  for (const auto& [id, marker] : stem_of_) stems.insert(stems.end(), {double(id), double(marker)});
  a.array("pass.stem_of", stems);
  if constexpr (Archive::kLoading) {
    markers_.clear();
    for (const MarkerRecord& r : marks)
      markers_.push_back({r.seedling != 0.0, static_cast<uint32_t>(r.id), dem::Vec3(r.x, r.y, r.z), r.ground, r.height, r.struck != 0.0, r.cover});
    if (stems.size() % 2 != 0) throw ConfigError(a.what() + ": entry pass.stem_of is not whole pairs");
    stem_of_.clear();
    for (size_t k = 0; k < stems.size(); k += 2) stem_of_[static_cast<uint32_t>(stems[k])] = static_cast<size_t>(stems[k + 1]);
  }
}

void TillagePass::save_state(dem::StateWriter& w) const {
  if (external_) throw std::logic_error("TillagePass::save_state: a pass on external poses is not checkpointed");
  const_cast<TillagePass*>(this)->carry_state(w);  // the writer only reads
  carrier_->save_state(w, "pass.carrier");
  machine_->save_state(w, "pass.machine");
}

void TillagePass::load_state(const dem::StateReader& r) {
  carry_state(r);
  carrier_->load_state(r, "pass.carrier");
  machine_->load_state(r, "pass.machine");
  if (samples_.empty()) throw ConfigError(r.what() + " is corrupted: the pass has no load sample");
}

std::vector<std::string> TillagePass::modules() const {
  std::vector<std::string> m{"machine:" + std::filesystem::path(scenario_.machine->implement_file).stem().string(),
                             "depth_control:" + std::string(scenario_.machine->depth.mode == machine::DepthMode::draft ? "draft"
                                                            : scenario_.machine->depth.mode == machine::DepthMode::position ? "position"
                                                                                                                            : "float")};
  m.push_back("tools:" + scenario_.machine->broad_phase);
  if (scenario_.metrics.soil_fall_rate) m.push_back("metric:soil_fall_rate");
  if (scenario_.metrics.crushing_zone) m.push_back("metric:crushing_rate");
  if (scenario_.metrics.surface) m.push_back("metric:surface_profiles");
  if (scenario_.metrics.ridge) m.push_back("metric:ridge_height");
  if (scenario_.metrics.inversion) m.push_back("metric:inversion");
  return m;
}

double TillagePass::steady_window_start() const {
  return (1.0 - scenario_.metrics.steady_fraction) * scenario_.run.tillage_time;
}

bool TillagePass::in_load_window(const LoadSample& s) const {
  return s.time >= steady_window_start() - 1e-12 && s.front <= scenario_.bin.length - scenario_.metrics.wall_clearance;
}

// One reader per metric module, in the order metrics.json lists them.
std::vector<Metric> TillagePass::metrics() const {
  std::vector<Metric> m;
  const auto append = [&m](std::vector<Metric> more) { m.insert(m.end(), more.begin(), more.end()); };
  append(load_metrics());
  append(rest_metrics());
  const dem::Particles& p = sim_.particles();
  if (scenario_.metrics.crushing_zone) append(crushing_metrics(p));
  // The surface and the ridge are the tops of the soil resting on the bed: grains still in the
  // air (a rotor throws some high) would stand for them.
  const std::vector<char> on_bed = scenario_.metrics.surface || scenario_.metrics.ridge
                                       ? metrics::resting_on_bed(p, 0.0, 0.01, sim_.config().periodic_y)
                                       : std::vector<char>{};
  if (scenario_.metrics.surface) append(surface_metrics(p, on_bed));
  if (scenario_.metrics.ridge) append(ridge_metrics(p, on_bed));
  if (!crest_before_.empty()) append(hilling_metrics(p, on_bed));
  if (!markers_.empty()) append(marker_metrics());
  if (scenario_.metrics.soil_fall_rate) append(fall_rate_metrics(p));
  if (scenario_.metrics.inversion) append(inversion_metrics(p));
  return m;
}

std::vector<Metric> TillagePass::rest_metrics() const {
  if (!(scenario_.run.rest_max_time > 0.0)) return {};
  return {{"soil_at_rest", rested_at_ >= 0 ? 1.0 : 0.0}, {"rest_time_s", sim_.time() - pass_end_time()}};
}

std::vector<Metric> TillagePass::inversion_metrics(const dem::Particles& p) const {
  int tag = 0;
  for (size_t l = 0; l < scenario_.bed.layers.size(); ++l)
    if (scenario_.bed.layers[l].name == scenario_.metrics.inversion_layer) tag = static_cast<int>(l + 1);
  return {{"inversion_pct", metrics::layer_inversion_pct(p, tag, region_box(*scenario_.metrics.inversion, surface_),
                                                         surface_, scenario_.metrics.inversion_depth)}};
}

TillagePass::SteadyLoads TillagePass::steady_loads() const {
  // Loads: averaged over the last steady_fraction of the pass, when the implement is in the soil,
  // until its front comes within wall_clearance of the front wall: the soil it pushes ahead of it
  // is then held by the wall and the draft rises (docs/metrics.md).
  SteadyLoads l;
  for (const auto& s : samples_) {
    if (!in_load_window(s)) continue;
    l.times.push_back(s.time);
    l.torque.push_back(s.shaft_torque);
    l.spin.push_back(s.passive_speed);
    l.draft.push_back(s.draft);
    l.vertical.push_back(s.vertical);
    l.lateral.push_back(s.lateral);
    l.depth.push_back(s.depth);
    l.power.push_back(s.power);
  }
  if (l.draft.size() < 2 * kLoadBatches)
    throw ConfigError(
        "tillage pass: " + std::to_string(l.draft.size()) + " load samples in the steady window (after " +
        std::to_string(steady_window_start()) + " s of the pass, metrics.steady_fraction = " +
        std::to_string(scenario_.metrics.steady_fraction) + ", front of the implement short of x = " +
        std::to_string(scenario_.bin.length - scenario_.metrics.wall_clearance) +
        " m, metrics.wall_clearance = " + std::to_string(scenario_.metrics.wall_clearance) + " m); at least " +
        std::to_string(2 * kLoadBatches) + " are needed; the pass ran " + std::to_string(pass_end_time() - t0_) +
        " s of run.tillage_time = " + std::to_string(scenario_.run.tillage_time) +
        " s: raise steady_fraction, lower wall_clearance, or set the " + "tillage_time to the pass the bin allows");
  return l;
}

std::vector<Metric> TillagePass::load_metrics() const {
  const SteadyLoads l = steady_loads();
  const double window = l.times.back() - l.times.front();
  // The loads' errors are taken about their trend: the draft may still rise through the window as
  // soil piles up ahead of the tool; that rise, reported as draft_force_N_rise, would otherwise
  // read as noise.
  const auto sem = [&](const std::vector<double>& v) {
    return metrics::batch_means_sem_about_trend(l.times, v, kLoadBatches);
  };
  std::vector<Metric> m{{"draft_force_N_mean", metrics::mean(l.draft)},
                        {"draft_force_N_sem", sem(l.draft)},
                        {"draft_force_N_rise", metrics::trend_slope(l.times, l.draft) * window},
                        {"vertical_force_N_mean", metrics::mean(l.vertical)},
                        {"vertical_force_N_sem", sem(l.vertical)},
                        {"lateral_force_N_mean", metrics::mean(l.lateral)},
                        {"load_window_s", window},
                        {"tillage_depth_mm_mean", 1000.0 * metrics::mean(l.depth)},
                        {"tillage_depth_stability_pct", metrics::stability_pct(l.depth)},
                        {"power_kW_mean", 1e-3 * metrics::mean(l.power)},
                        {"max_overlap_pct", 100.0 * sim_.max_overlap_seen()},
                        {"tool_time_s", sim_.tools()->seconds_in_tools},
                        {"stopped_at_front_wall", stopped_at_ >= 0 ? 1.0 : 0.0}};
  const dem::ToolSet& tools = *sim_.tools();
  bool driven = false, passive = false;
  for (size_t i = 0; i < tools.size(); ++i) {
    driven = driven || tools.link(i).spec().joint == dem::JointKind::driven;
    passive = passive || tools.link(i).spec().joint == dem::JointKind::passive;
  }
  if (driven) {
    m.push_back({"shaft_torque_Nm_mean", -metrics::mean(l.torque)});  // the drive's torque
    m.push_back({"shaft_torque_Nm_sem", sem(l.torque)});
  }
  if (passive) {
    m.push_back({"passive_spin_rad_s_mean", metrics::mean(l.spin)});
    m.push_back({"passive_spin_rad_s_sem", sem(l.spin)});
  }
  return m;
}

std::vector<metrics::IndexPair> TillagePass::bonds_broken_in_pass(const dem::Particles& p) const {
  const std::unordered_map<uint32_t, size_t> index = p.index_by_id();
  const auto& breaks = sim_.bonds()->breaks();
  std::vector<metrics::IndexPair> pairs;
  for (size_t b = breaks_before_; b < breaks.size(); ++b) pairs.push_back({index.at(breaks[b].id_i), index.at(breaks[b].id_j)});
  return pairs;
}

std::vector<char> TillagePass::lost_bond_in_pass(const dem::Particles& p, const std::vector<metrics::IndexPair>& broken) const {
  std::vector<char> lost(p.size(), 0);
  for (const metrics::IndexPair& b : broken) lost[b.first] = lost[b.second] = 1;
  return lost;
}

std::vector<char> TillagePass::lost_bond_in_pass(const dem::Particles& p) const { return lost_bond_in_pass(p, bonds_broken_in_pass(p)); }

std::vector<Metric> TillagePass::crushing_metrics(const dem::Particles& p) const {
  if (!sim_.bonds()) throw ConfigError("metrics.crushing_rate needs bed.bonds");
  const std::vector<metrics::IndexPair> broken_pairs = bonds_broken_in_pass(p);
  const std::vector<char> broken = lost_bond_in_pass(p, broken_pairs);
  std::vector<metrics::IndexPair> intact_pairs;
  for (const dem::Bond& b : sim_.bonds()->bonds()) intact_pairs.push_back({b.i, b.j});
  if (broken_pairs.empty() && intact_pairs.empty()) throw ConfigError("metrics.crushing_rate: the bed holds no bond");
  const metrics::Box zone = region_box(*scenario_.metrics.crushing_zone, surface_);
  // The papers count differently (docs/metrics.md): seed 001 the bonds broken of all formed in its
  // bin, seed 002 (eq 34) the work zone's grains with a broken bond; the full machines here read the
  // share of the work zone's bonds that broke. Each scene reports its count as crushing_rate_pct and
  // the others beside it; the error of each is the scatter of five slabs along the travel.
  double bed_lo = 1e300, bed_hi = -1e300;  // the bonded grains' starting x
  for (const std::vector<metrics::IndexPair>* pairs : std::initializer_list<const std::vector<metrics::IndexPair>*>{&broken_pairs, &intact_pairs})
    for (const auto& b : *pairs) bed_lo = std::min(bed_lo, p.x0[b.first].x()), bed_hi = std::max(bed_hi, p.x0[b.first].x() + 1e-9);
  metrics::Box bin{Vec3(bed_lo, -1e300, -1e300), Vec3(bed_hi, 1e300, 1e300)};
  const auto rate = [&](const std::string& count, const metrics::Box& where) {
    if (count == "grains_in_zone") return metrics::crushing_rate_pct(p, broken, where);
    return metrics::bond_breakage_pct(p, intact_pairs, broken_pairs, where);  // bonds with both grains in `where`
  };
  const auto slab_sem = [&](const std::string& count, const metrics::Box& where) {
    return metrics::slab_standard_error(where, 5, [&](const metrics::Box& slab) { return rate(count, slab); });
  };
  const std::string& count = scenario_.metrics.crushing_count;
  const metrics::Box& counted = count == "bonds_in_bin" ? bin : zone;
  std::vector<Metric> m{{"crushing_rate_pct", rate(count, counted)},
                        {"crushing_rate_pct_sem", slab_sem(count, counted)},
                        {"bonds_broken_in_bin_pct", rate("bonds_in_bin", bin)},
                        {"grains_with_broken_bond_pct", rate("grains_in_zone", zone)},
                        {"zone_bonds_broken_pct", rate("bonds_in_zone", zone)},
                        {"bonds_broken", static_cast<double>(broken_pairs.size())},
                        {"bonds_formed", static_cast<double>(broken_pairs.size() + intact_pairs.size())}};
  if (!scenario_.metrics.clod_sizes.empty()) {
    const metrics::Clods clods = metrics::find_clods(p, intact_pairs, sim_.config().periodic_y);
    std::vector<char> in_zone(p.size(), 0);
    for (size_t i = 0; i < p.size(); ++i)
      in_zone[i] = (p.x0[i].array() >= zone.lo.array()).all() && (p.x0[i].array() < zone.hi.array()).all();
    for (double size : scenario_.metrics.clod_sizes)
      m.push_back({"clod_mass_under_" + std::to_string(std::lround(1000.0 * size)) + "mm_pct",
                   metrics::clod_mass_below_pct(p, clods, in_zone, size)});
  }
  return m;
}

std::vector<std::optional<metrics::StripWalls>> TillagePass::strip_walls(const dem::Particles& p) const {
  std::vector<std::optional<metrics::StripWalls>> out;
  const auto& pr = *scenario_.metrics.surface;
  if (!(pr.wall_depth > 0.0)) return out;
  // Worked grains: moved more than two radii, or lost a bond in the pass.
  const std::vector<char> worked = metrics::worked_grains(p, sim_.bonds() ? lost_bond_in_pass(p) : std::vector<char>{});
  const double r_mean = p.mean_radius();
  const double station_gap = pr.stations == 1 ? pr.x_hi - pr.x_lo : (pr.x_hi - pr.x_lo) / (pr.stations - 1);
  for (int k = 0; k < pr.stations; ++k) {
    const double x = pr.station_x(k);
    // The grains that started in this station's slab at the wall depth, slabs edge to edge.
    const metrics::WallSlice slice{x, std::max(0.5 * station_gap, 2.0 * r_mean), surface_ - pr.wall_depth, 2.0 * r_mean,
                                   pr.y_lo, pr.y_hi, 0.5 * (pr.flat_y_lo + pr.flat_y_hi),
                                   pr.wall_smoothing > 0.0 ? pr.wall_smoothing : r_mean};
    try {
      out.push_back(metrics::find_strip_walls(p, worked, slice));
    } catch (const ConfigError&) {
      out.push_back(std::nullopt);  // no strip at this station (not worked at its centre, or no wall in the profile)
    }
  }
  return out;
}

std::vector<Metric> TillagePass::surface_metrics(const dem::Particles& p, const std::vector<char>& on_bed) const {
  const auto& pr = *scenario_.metrics.surface;
  const double spacing = pr.sample_spacing();
  std::vector<double> flat;
  for (int k = 0; k < pr.stations; ++k) {
    const double x = pr.station_x(k);
    std::vector<double> h = metrics::surface_profile(p, x, 2.0 * spacing, pr.y_lo, pr.y_hi, pr.samples, &on_bed);
    const std::vector<double> core = metrics::samples_within(h, pr.y_lo, spacing, pr.flat_y_lo, pr.flat_y_hi);
    if (core.size() >= 2) flat.push_back(metrics::sample_std(core));
  }
  std::vector<double> widths, lefts, rights;
  int unread = 0;
  for (const auto& w : strip_walls(p)) {
    if (!w) {
      ++unread;
      continue;
    }
    widths.push_back(w->width());
    lefts.push_back(w->left);
    rights.push_back(w->right);
  }
  // Their errors: the scatter between stations over the root of their number.
  std::vector<Metric> m;
  if (!flat.empty()) m.push_back({"surface_flatness_mm", 1000.0 * metrics::mean(flat)});
  if (flat.size() >= 2) m.push_back({"surface_flatness_mm_sem", 1000.0 * metrics::standard_error(flat)});
  if (pr.wall_depth > 0.0) m.push_back({"strip_width_stations_unread", static_cast<double>(unread)});
  if (!widths.empty()) {
    m.push_back({"strip_width_mm", 1000.0 * metrics::mean(widths)});
    m.push_back({"strip_wall_left_mm", 1000.0 * metrics::mean(lefts)});
    m.push_back({"strip_wall_right_mm", 1000.0 * metrics::mean(rights)});
    for (size_t k = 0; k < widths.size(); ++k) m.push_back({"strip_width_mm_station_" + std::to_string(k + 1), 1000.0 * widths[k]});
    if (widths.size() >= 2) {
      m.push_back({"strip_width_mm_sem", 1000.0 * metrics::standard_error(widths)});
      m.push_back({"strip_width_stability_pct", metrics::stability_pct(widths)});  // eqs 38-41
    }
  }
  return m;
}

std::vector<Metric> TillagePass::ridge_metrics(const dem::Particles& p, const std::vector<char>& on_bed) const {
  // Ridge height: how far the soil thrown onto the ridge region stands above the prepared surface.
  const metrics::Box b = region_box(*scenario_.metrics.ridge, surface_);
  const double cell = 0.02;
  std::vector<double> tops;
  for (double x = b.lo.x(); x < b.hi.x(); x += cell) {
    double top = -1e9;
    for (size_t i = 0; i < p.size(); ++i)
      if (on_bed[i] && std::fabs(p.x[i].x() - x - 0.5 * cell) < 0.5 * cell && p.x[i].y() >= b.lo.y() && p.x[i].y() < b.hi.y())
        top = std::max(top, p.x[i].z() + p.radius[i]);
    if (top > -1e8) tops.push_back(top - surface_);
  }
  std::vector<Metric> m;
  if (!tops.empty()) m.push_back({"ridge_height_mm", 1000.0 * metrics::mean(tops)});
  // Neighbouring 20 mm cells share grains: batches along the ridge, not cells, are independent.
  if (tops.size() >= 2 * kLoadBatches) m.push_back({"ridge_height_mm_sem", 1000.0 * metrics::batch_means_sem(tops, kLoadBatches)});
  return m;
}

std::vector<metrics::Fate> TillagePass::marker_fates() const {
  const dem::Particles& p = sim_.particles();
  const std::unordered_map<uint32_t, size_t> index = p.index_by_id();
  const std::vector<char> soil = soil_mask(metrics::resting_on_bed(p, 0.0, 0.01, sim_.config().periodic_y));
  const double r_mean = p.mean_radius();
  const MarkerSpec& m = *scenario_.markers;
  std::vector<metrics::Fate> out;
  for (const Marker& k : markers_) {
    const size_t i = index.at(k.id);
    const dem::Vec3& end = p.x[i];
    const double top = metrics::soil_top_near(p, soil, end.x(), end.y(), 2.0 * r_mean);
    if (k.seedling)
      out.push_back(metrics::seedling_fate(k.struck, k.start, end, k.height, top - k.ground, m.seedling_rules));
    else
      out.push_back(metrics::weed_fate(k.start, end, top - (end.z() + p.radius[i]) - k.cover, m.weed_rules));
  }
  return out;
}

TillagePass::ParticleMarks TillagePass::particle_marks() const {
  const dem::Particles& p = sim_.particles();
  ParticleMarks m;
  if (markers_.empty()) return m;
  m.marker.assign(p.size(), 0);
  m.fate.assign(p.size(), 0);
  const std::unordered_map<uint32_t, size_t> index = p.index_by_id();
  const std::vector<metrics::Fate> fates = marker_fates();
  const dem::Clumps& c = sim_.clumps();
  for (size_t k = 0; k < fates.size(); ++k) {
    const Marker& mk = markers_[k];
    const size_t i = index.at(mk.id);
    const auto mark = [&](size_t j) {
      m.marker[j] = mk.seedling ? 2 : 1;
      m.fate[j] = static_cast<uint8_t>(fates[k]);
    };
    if (mk.seedling && p.clump[i] >= 0) {
      for (uint32_t j = c.member_start[p.clump[i]]; j < c.member_start[p.clump[i] + 1]; ++j) mark(c.members[j]);
    } else {
      mark(i);
    }
  }
  return m;
}

// JB/T 7864 as seed 003 reads it: weeding rate = weeds removed (uprooted or buried) over weeds;
// seedling injury rate = seedlings struck, uprooted or buried over seedlings.
std::vector<Metric> TillagePass::marker_metrics() const {
  const std::vector<metrics::Fate> fates = marker_fates();
  double weeds = 0, seedlings = 0;
  std::map<std::string, double> count;
  for (size_t k = 0; k < markers_.size(); ++k) {
    const std::string kind = markers_[k].seedling ? "seedlings" : "weeds";
    (markers_[k].seedling ? seedlings : weeds) += 1;
    if (fates[k] != metrics::Fate::intact) count[kind + "_" + metrics::fate_name(fates[k])] += 1;
  }
  std::vector<Metric> m;
  if (weeds > 0) {
    const double removed = count["weeds_uprooted"] + count["weeds_buried"];
    m.insert(m.end(), {{"weeding_rate_pct", 100.0 * removed / weeds}, {"weeds", weeds}, {"weeds_removed", removed},
                       {"weeds_uprooted", count["weeds_uprooted"]}, {"weeds_buried", count["weeds_buried"]}});
  }
  if (seedlings > 0) {
    const double injured = count["seedlings_struck"] + count["seedlings_uprooted"] + count["seedlings_buried"];
    m.insert(m.end(), {{"seedling_injury_pct", 100.0 * injured / seedlings}, {"seedlings", seedlings},
                       {"seedlings_injured", injured}, {"seedlings_struck", count["seedlings_struck"]},
                       {"seedlings_uprooted", count["seedlings_uprooted"]}, {"seedlings_buried", count["seedlings_buried"]}});
  }
  return m;
}

// Seed 003 eq 12's hilling height H1 on the ridged bed: the crest's rise at each station, the resting
// surface over the crest after the pass against before it (metrics::crest_rise); the scatter between
// stations gives its error.
std::vector<Metric> TillagePass::hilling_metrics(const dem::Particles& p, const std::vector<char>& on_bed) const {
  const auto& pr = *scenario_.metrics.surface;
  const metrics::RidgeProfile& rp = *scenario_.bed.ridges;
  const double spacing = pr.sample_spacing();
  const std::vector<char> soil = soil_mask(on_bed);
  std::vector<double> rise;
  for (int k = 0; k < pr.stations; ++k) {
    const double x = pr.station_x(k);
    const std::vector<double> after = metrics::surface_profile(p, x, 2.0 * spacing, pr.y_lo, pr.y_hi, pr.samples, &soil);
    rise.push_back(metrics::crest_rise(crest_before_[k], after, pr.y_lo, spacing, rp.crest_y, 0.5 * rp.crest_width));
  }
  std::vector<Metric> m{{"ridge_height_mm", 1000.0 * metrics::mean(rise)}};
  if (rise.size() >= 2) m.push_back({"ridge_height_mm_sem", 1000.0 * metrics::standard_error(rise)});
  return m;
}

std::vector<Metric> TillagePass::fall_rate_metrics(const dem::Particles& p) const {
  std::vector<Metric> m{{"soil_fall_rate_pct",
                         metrics::soil_fall_rate_pct(volume_before_, metrics::particle_volume_in_box(
                                                                         p, region_box(*scenario_.metrics.soil_fall_rate, surface_)))}};
  for (size_t k = 0; k < scenario_.metrics.other_fall_boxes.size(); ++k) {
    const auto& [name, box] = scenario_.metrics.other_fall_boxes[k];
    m.push_back({"soil_fall_rate_" + name + "_pct",
                 metrics::soil_fall_rate_pct(other_volumes_before_[k], metrics::particle_volume_in_box(p, region_box(box, surface_)))});
  }
  return m;
}

}  // namespace tillage::scene
