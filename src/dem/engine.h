// A simulation step is a list of engines run in order (Yade style): forces, then integration.
// Each engine owns only the state it needs, so a scene that does not list it pays nothing.
#pragma once

#include <string>
#include <vector>

#include "dem/force_buffers.h"
#include "dem/particles.h"

namespace tillage::dem {

class StateWriter;
class StateReader;

struct StepContext {
  Particles& particles;
  ForceBuffers& buffers;  // thread 0: the particles' own arrays; the others' reduced into them after the engines
  double dt;
  double time;
  long step;
};

class ForceEngine {
 public:
  virtual ~ForceEngine() = default;
  virtual std::string name() const = 0;
  virtual void compute(StepContext& ctx) = 0;
  // Particles were reordered: new index k is old index order[k]. Per-particle state must follow.
  virtual void on_permute(const std::vector<uint32_t>& /*order*/, const std::vector<uint32_t>& /*new_of_old*/) {}
  // Particles were appended (count grows); removal mid-run is not supported.
  virtual void on_resize(size_t /*n*/) {}
  // The neighbour list was rebuilt: until the next rebuild no sphere moves more than skin / 2.
  virtual void on_neighbor_rebuild(const Particles& /*p*/, double /*skin*/) {}
  virtual size_t bytes() const { return 0; }
  // Largest overlap / smaller radius seen by this engine since the last call (0 if it has no
  // contacts), and the particle index where it occurred; the stability guard reads it.
  struct OverlapRecord {
    double fraction = 0.0;
    size_t particle = 0;
  };
  virtual OverlapRecord take_max_overlap() { return {}; }
  // Checkpoints: what the engine carries from one step to the next (contact histories, records
  // since the last guard check), under entry names starting with `prefix`; scratch that every
  // step rebuilds is left out. load_state runs after Simulation::initialize() and replaces it;
  // it refuses (ConfigError) state that does not fit the scene's particles.
  virtual void save_state(StateWriter& w, const std::string& prefix) const = 0;
  virtual void load_state(const StateReader& r, const std::string& prefix, size_t particles) = 0;
};

}  // namespace tillage::dem
