// A DEM scene: particles, clumps, walls and the engines a scene lists, advanced by velocity
// Verlet. Engines that a scene does not use are never created.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "dem/bonds.h"
#include "dem/clumps.h"
#include "dem/contact_model_spec.h"
#include "dem/neighbor_list.h"
#include "dem/stability_guard.h"
#include "dem/step_costs.h"
#include "dem/time_step.h"
#include "dem/tool_contact.h"
#include "dem/walls.h"

namespace tillage::dem {

struct SimulationConfig {
  ContactModelSpec model;
  double dt = 0.0;              // s; 0: the time-step policy's default fraction of Rayleigh
  TimeStepPolicy time_step;
  double neighbor_skin = 0.0;   // m; 0: 0.3 x the smallest radius
  int sort_every = 20;          // spatially re-sort particles every this many list rebuilds (0: never)
  Vec3 gravity = Vec3(0, 0, -9.81);
  GuardConfig guard;
  PeriodicY periodic_y;         // lateral periodicity (a strip or one disc unit of a wide machine)
};

class Simulation {
 public:
  Simulation(MaterialTable materials, SimulationConfig cfg);

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  Clumps& clumps() { return clumps_; }
  const Clumps& clumps() const { return clumps_; }
  WallSet& walls() { return walls_; }
  const WallSet& walls() const { return walls_; }
  const MaterialTable& materials() const { return materials_; }
  // Changes one pair's parameters mid-run (e.g. frictionless compaction); engines see it at once.
  void set_pair_parameters(int a, int b, const PairParameters& p) { materials_.set_pair(a, b, p); }
  const SimulationConfig& config() const { return cfg_; }

  // Bonds are an engine of their own, created only when a scene forms bonds.
  BondEngine& enable_bonds(const BondParameters& params);
  BondEngine* bonds() { return bonds_; }
  const BondEngine* bonds() const { return bonds_; }
  // Removes the free spheres flagged in `remove` (one flag per particle) while a bed is prepared:
  // before any bond, tool or clump, since those refer to particle indices. The survivors keep their
  // order and are numbered afresh (id = index); contact histories start over.
  void remove_particles(const std::vector<char>& remove);
  // Bonds the touching pairs of the particles whose centres lie in [zone_lo, zone_hi) (BondEngine::form).
  size_t form_bonds(const Vec3& zone_lo = Vec3::Constant(-1e300), const Vec3& zone_hi = Vec3::Constant(1e300));
  // Tool links (meshes moving through the soil), an engine created only for scenes with tools.
  ToolSet& enable_tools(const std::string& broad_phase = "bullet_bvh");
  ToolSet* tools() { return tools_.get(); }
  const ToolSet* tools() const { return tools_.get(); }
  // Deepest overlap / smaller radius the guard has seen since reset_max_overlap() (checked steps).
  double max_overlap_seen() const { return max_overlap_seen_; }
  void reset_max_overlap() { max_overlap_seen_ = 0.0; }
  // Additional force engines; they run after pairs, walls, bonds and tools.
  void add_engine(std::unique_ptr<ForceEngine> e);

  // Derives/validates the time step (throws ConfigError), builds engines and the neighbour list.
  // Called by the first step() if not called explicitly; call again after adding particles in bulk.
  void initialize();
  void step();
  void run(long steps);
  // Runs until t_end or until `stop` returns true (checked every `every` steps).
  void run_until(double t_end, const std::function<bool()>& stop = nullptr, int every = 100);

  double time() const { return time_; }
  long step_count() const { return step_; }
  int threads() const { return buffers_.threads(); }  // the OpenMP threads the last step ran on
  // The step in use; before initialize() the configured one (0 when it is to be derived).
  double dt() const { return initialized_ ? dt_ : cfg_.dt; }
  const TimeStepReport& time_step_report() const { return ts_report_; }
  double kinetic_energy() const { return particles_.kinetic_energy() + clumps_.kinetic_energy(); }
  const NeighborList& neighbor_list() const { return *list_; }
  std::vector<std::string> active_engines() const;
  size_t bytes() const;
  // Wall-clock seconds of each part of the steps since reset_step_costs() (not in checkpoints).
  const std::vector<std::pair<std::string, double>>& step_costs() const { return costs_.seconds(); }
  void reset_step_costs() { costs_.reset(); }

  // Checkpoints: everything the scene carries from one step to the next - particles (forces
  // included: the next step's first kick uses them), clumps, walls, bonds and their breaks, the
  // neighbour list with its contact histories, every engine's state, the tool joints, the clock
  // and the step the run uses. load_state needs a Simulation built the same way (same scenario:
  // materials, engines, tool links, thread count) and replaces all of that; it refuses
  // (ConfigError naming the checkpoint) state that does not fit.
  void save_state(StateWriter& w) const;
  void load_state(const StateReader& r);

 private:
  void handle_resize();
  void notify_rebuild();
  void update_neighbors();
  void half_kick_free_spheres(bool then_drift);
  void first_half_kick_drift();
  void second_half_kick();
  void sync_clump_members();
  void compute_forces();
  void check_guard();

  MaterialTable materials_;
  SimulationConfig cfg_;
  Particles particles_;
  Clumps clumps_;
  WallSet walls_;
  std::unique_ptr<NeighborList> list_;
  std::unique_ptr<ForceEngine> pair_engine_, wall_engine_;
  std::vector<std::unique_ptr<ForceEngine>> engines_;  // bonds, tools
  BondEngine* bonds_ = nullptr;
  std::unique_ptr<ToolSet> tools_;
  double max_overlap_seen_ = 0.0;
  ForceBuffers buffers_;
  std::unique_ptr<StabilityGuard> guard_;
  TimeStepReport ts_report_;
  double dt_ = 0.0, time_ = 0.0;
  long step_ = 0;
  size_t n_known_ = 0;
  long rebuilds_since_sort_ = 0;
  bool initialized_ = false;
  StepCosts costs_;
  // Parts of costs_: fixed ones, then one per force engine (after pairs and walls, in engines_
  // order, registered by add_engine).
  size_t integration_part_ = 0, neighbors_part_ = 0, pairs_part_ = 0, walls_part_ = 0, reduction_part_ = 0, guard_part_ = 0;
  std::vector<size_t> engine_parts_;
};

// A checkpoint's particles alone (to size what is built around them before load_state).
Particles load_particles(const StateReader& r);

}  // namespace tillage::dem
