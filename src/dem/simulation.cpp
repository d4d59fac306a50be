#include "dem/simulation.h"

#include <algorithm>
#include <cmath>

namespace tillage::dem {

Simulation::Simulation(MaterialTable materials, SimulationConfig cfg)
    : materials_(std::move(materials)), cfg_(std::move(cfg)) {
  cfg_.model.validate();
  if (cfg_.periodic_y.enabled) require_positive("periodic_y width", cfg_.periodic_y.width);
  if (!cfg_.gravity.allFinite()) throw ConfigError("gravity must be finite");
  require_range("neighbor_skin", cfg_.neighbor_skin, 0.0, 1.0);
  guard_ = std::make_unique<StabilityGuard>(cfg_.guard);
  integration_part_ = costs_.part("integration");
  neighbors_part_ = costs_.part("neighbor_list");
  pairs_part_ = costs_.part("pair_force");
  walls_part_ = costs_.part("wall_force");
  reduction_part_ = costs_.part("force_reduction");
  guard_part_ = costs_.part("stability_guard");
}

BondEngine& Simulation::enable_bonds(const BondParameters& params) {
  if (!bonds_) {
    auto e = std::make_unique<BondEngine>(params);
    e->set_periodic(cfg_.periodic_y);
    bonds_ = e.get();
    add_engine(std::move(e));
  }
  return *bonds_;
}

ToolSet& Simulation::enable_tools(const std::string& broad_phase) {
  if (!tools_) {
    tools_ = std::make_unique<ToolSet>(broad_phase);
    add_engine(make_tool_force_engine(cfg_.model, materials_, *tools_, cfg_.periodic_y));
  }
  return *tools_;
}

size_t Simulation::form_bonds(const Vec3& zone_lo, const Vec3& zone_hi) {
  if (!bonds_) throw ConfigError("form_bonds: bonds are not enabled in this scene");
  return bonds_->form(particles_, zone_lo, zone_hi);
}

void Simulation::remove_particles(const std::vector<char>& remove) {
  if (remove.size() != particles_.size()) throw ConfigError("remove_particles: one flag per particle needed");
  if ((bonds_ && !bonds_->bonds().empty()) || tools_ || clumps_.size() > 0)
    throw ConfigError("remove_particles: only a bed of free spheres without bonds or tools can lose particles");
  std::vector<uint32_t> order;
  for (size_t i = 0; i < remove.size(); ++i)
    if (!remove[i]) order.push_back(static_cast<uint32_t>(i));
  const size_t kept = order.size();
  for (size_t i = 0; i < remove.size(); ++i)
    if (remove[i]) order.push_back(static_cast<uint32_t>(i));
  particles_.permute(order);
  particles_.truncate(kept);
  for (size_t i = 0; i < kept; ++i) particles_.id[i] = static_cast<uint32_t>(i);
  // Every history belongs to the old indices: the list, the pair and wall engines start afresh.
  list_.reset();
  pair_engine_.reset();
  wall_engine_.reset();
  initialize();
}

void Simulation::add_engine(std::unique_ptr<ForceEngine> e) {
  e->on_resize(particles_.size());
  engine_parts_.push_back(costs_.part(e->name()));
  engines_.push_back(std::move(e));
}

void Simulation::initialize() {
  if (particles_.size() == 0) throw ConfigError("simulation has no particles");
  ts_report_ = check_time_step(cfg_.dt, particles_, materials_, cfg_.time_step,
                               bonds_ ? bonds_->max_stiffness(particles_) : 0.0);
  dt_ = ts_report_.dt;
  double r_min = particles_.radius[0], r_max = 0.0;
  for (double r : particles_.radius) {
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  if (!list_) {
    const double skin = cfg_.neighbor_skin > 0.0 ? cfg_.neighbor_skin : 0.3 * r_min;
    list_ = std::make_unique<NeighborList>(skin, cfg_.model.history_swap_sign(), cfg_.periodic_y);
    pair_engine_ = make_pair_force_engine(cfg_.model, materials_, *list_);
  }
  list_->set_interaction_range(interaction_range(cfg_.model, materials_, r_max));
  if (walls_.size() > 0 && !wall_engine_) wall_engine_ = make_wall_force_engine(cfg_.model, materials_, walls_);
  handle_resize();
  initialized_ = true;
}

void Simulation::handle_resize() {
  const size_t n = particles_.size();
  buffers_.resize(omp_threads(), n);
  if (wall_engine_) wall_engine_->on_resize(n);
  for (auto& e : engines_) e->on_resize(n);
  list_->build(particles_, nullptr);
  notify_rebuild();
  n_known_ = n;
}

void Simulation::notify_rebuild() {
  if (wall_engine_) wall_engine_->on_neighbor_rebuild(particles_, list_->skin());
  for (auto& e : engines_) e->on_neighbor_rebuild(particles_, list_->skin());
}

void Simulation::update_neighbors() {
  if (!list_->needs_rebuild(particles_)) return;
  ++rebuilds_since_sort_;
  if (cfg_.sort_every > 0 && rebuilds_since_sort_ >= cfg_.sort_every) {
    rebuilds_since_sort_ = 0;
    const std::vector<uint32_t> order = list_->spatial_order(particles_);
    std::vector<uint32_t> new_of_old(order.size());
    for (size_t k = 0; k < order.size(); ++k) new_of_old[order[k]] = static_cast<uint32_t>(k);
    particles_.permute(order);
    for (uint32_t& m : clumps_.members) m = new_of_old[m];
    if (wall_engine_) wall_engine_->on_permute(order, new_of_old);
    for (auto& e : engines_) e->on_permute(order, new_of_old);
    list_->build(particles_, &order);
  } else {
    list_->build(particles_, nullptr);
  }
  notify_rebuild();
}

void Simulation::half_kick_free_spheres(bool then_drift) {
  Particles& p = particles_;
  const long n = static_cast<long>(p.size());
  const double h = 0.5 * dt_;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    if (p.clump[i] >= 0) continue;
    p.v[i] += h * p.inv_mass[i] * p.force[i];
    p.omega[i] += h * p.inv_inertia[i] * p.torque[i];
    if (then_drift) p.x[i] += dt_ * p.v[i];
  }
}

void Simulation::first_half_kick_drift() {
  half_kick_free_spheres(true);
  Particles& p = particles_;
  const long n = static_cast<long>(p.size());
  Clumps& c = clumps_;
  const long nc = static_cast<long>(c.size());
  const PeriodicY per = cfg_.periodic_y;
  if (per.enabled) {
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
      if (p.clump[i] < 0) p.x[i].y() = per.inside(p.x[i].y());
  }
#pragma omp parallel for schedule(static)
  for (long k = 0; k < nc; ++k) {
    c.x[k] += dt_ * c.v[k];
    if (per.enabled) c.x[k].y() = per.inside(c.x[k].y());
    // Rotate by the mid-step angular velocity (exact exponential map for that velocity).
    const double w = c.omega[k].norm();
    if (w > 0.0) c.q[k] = (Quat(Eigen::AngleAxisd(w * dt_, c.omega[k] / w)) * c.q[k]).normalized();
    const Mat3 rot = c.q[k].toRotationMatrix();
    const Vec3 w_body = (rot.transpose() * c.angular_momentum[k]).cwiseQuotient(c.inertia[k]);
    c.omega[k] = rot * w_body;
  }
  sync_clump_members();
}

void Simulation::sync_clump_members() {
  Particles& p = particles_;
  Clumps& c = clumps_;
  const long nc = static_cast<long>(c.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < nc; ++k) {
    const Mat3 rot = c.q[k].toRotationMatrix();
    for (uint32_t m = c.member_start[k]; m < c.member_start[k + 1]; ++m) {
      const uint32_t i = c.members[m];
      const Vec3 r = rot * c.member_offset[m];
      p.x[i] = c.x[k] + r;
      p.v[i] = c.v[k] + c.omega[k].cross(r);
      p.omega[i] = c.omega[k];
    }
  }
}

void Simulation::second_half_kick() {
  half_kick_free_spheres(false);
  Particles& p = particles_;
  Clumps& c = clumps_;
  const long nc = static_cast<long>(c.size());
  // Clumps are integrated as leapfrog: one full kick per step with the force at the new positions
  // takes v, L from t - dt/2 to t + dt/2 (the same half-step velocities free spheres see in their
  // force evaluation). Gravity acts at the centre of mass.
#pragma omp parallel for schedule(static)
  for (long k = 0; k < nc; ++k) {
    Vec3 f = c.mass[k] * cfg_.gravity, t = Vec3::Zero();
    for (uint32_t m = c.member_start[k]; m < c.member_start[k + 1]; ++m) {
      const uint32_t i = c.members[m];
      f += p.force[i];
      t += (p.x[i] - c.x[k]).cross(p.force[i]) + p.torque[i];
    }
    c.v[k] += dt_ * f / c.mass[k];
    c.angular_momentum[k] += dt_ * t;
    const Mat3 rot = c.q[k].toRotationMatrix();
    c.omega[k] = rot * (rot.transpose() * c.angular_momentum[k]).cwiseQuotient(c.inertia[k]);
  }
}

void Simulation::step() {
  if (!initialized_) initialize();
  if (particles_.size() != n_known_) initialize();
  // The force buffers are one a thread: after a change of the thread count since initialize()
  // (omp_set_num_threads by the caller) every thread needs its own before an engine writes.
  if (buffers_.threads() != omp_threads()) buffers_.resize(omp_threads(), particles_.size());
  {
    const auto t = costs_.time(integration_part_);
    first_half_kick_drift();
  }
  {
    const auto t = costs_.time(neighbors_part_);
    update_neighbors();
  }
  compute_forces();
  {
    const auto t = costs_.time(integration_part_);
    second_half_kick();
  }
  time_ += dt_;
  ++step_;
  if (step_ % cfg_.guard.check_interval == 0) check_guard();
}

void Simulation::compute_forces() {
  Particles& p = particles_;
  {
    const auto t = costs_.time(integration_part_);
    const long n = static_cast<long>(p.size());
    const bool ext = !p.external_force.empty();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      p.force[i] = (p.clump[i] >= 0 ? 0.0 : p.mass[i]) * cfg_.gravity;
      if (ext) p.force[i] += p.external_force[i];
      p.torque[i].setZero();
    }
  }
  buffers_.begin_step(p);
  StepContext ctx{p, buffers_, dt_, time_, step_};
  {
    const auto t = costs_.time(pairs_part_);
    pair_engine_->compute(ctx);
  }
  if (wall_engine_) {
    const auto t = costs_.time(walls_part_);
    wall_engine_->compute(ctx);
  }
  for (size_t k = 0; k < engines_.size(); ++k) {
    const auto t = costs_.time(engine_parts_[k]);
    engines_[k]->compute(ctx);
  }
  const auto t = costs_.time(reduction_part_);
  buffers_.reduce_into(p);
}

void Simulation::check_guard() {
  const auto t = costs_.time(guard_part_);
  ForceEngine::OverlapRecord worst = pair_engine_->take_max_overlap();
  if (wall_engine_) {
    const ForceEngine::OverlapRecord w = wall_engine_->take_max_overlap();
    if (w.fraction > worst.fraction) worst = w;
  }
  for (auto& e : engines_) {  // tools and any added engine that records overlaps
    const ForceEngine::OverlapRecord w = e->take_max_overlap();
    if (w.fraction > worst.fraction) worst = w;
  }
  max_overlap_seen_ = std::max(max_overlap_seen_, worst.fraction);
  guard_->check(particles_, clumps_, worst, time_, step_, dt_);
}

void Simulation::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

void Simulation::run_until(double t_end, const std::function<bool()>& stop, int every) {
  while (time_ < t_end - 0.5 * dt_) {
    step();
    if (stop && step_ % every == 0 && stop()) return;
  }
}

std::vector<std::string> Simulation::active_engines() const {
  std::vector<std::string> out{"integrator/velocity_verlet", "neighbor_list/cell_verlet"};
  if (pair_engine_) out.push_back("pair_force[" + cfg_.model.describe() + "]");
  if (wall_engine_) out.push_back("wall_force");
  if (clumps_.size() > 0) out.push_back("clumps");
  for (const auto& e : engines_) out.push_back(e->name());
  return out;
}

size_t Simulation::bytes() const {
  size_t b = particles_.bytes() + buffers_.bytes() + (list_ ? list_->bytes() : 0);
  if (wall_engine_) b += wall_engine_->bytes();
  for (const auto& e : engines_) b += e->bytes();
  return b;
}

}  // namespace tillage::dem
