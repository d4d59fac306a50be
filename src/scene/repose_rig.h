// The angle-of-repose rig of seed 000: a funnel (top diameter, outlet diameter, height) whose
// outlet stands above the base plate, closed by a gate while it is filled; the gate opens, soil
// flows out until the heap stops growing, and the heap's slope is measured at several azimuths.
#pragma once

#include <optional>
#include <vector>

#include "metrics/repose.h"
#include "scene/metric.h"
#include "scene/scenario.h"

namespace tillage::scene {

class ReposeRig {
 public:
  // Adds the funnel (a static tool), the gate (a wall) and the particles filling the funnel.
  ReposeRig(const Scenario& s, dem::Simulation& sim);
  // After every DEM step; returns true once the heap has come to rest after the gate opened.
  bool after_step();
  double end_time() const;
  std::vector<Metric> metrics() const;
  // The heap's slopes as metrics() reports them (read_heap).
  std::optional<metrics::ReposeMeasurement> measure() const;
  dem::Vec3 axis() const { return axis_; }
  // Checkpoints: when the gate opened and whether the heap has rested.
  void save_state(dem::StateWriter& w) const;
  void load_state(const dem::StateReader& r);

 private:
  const Scenario& s_;
  dem::Simulation& sim_;
  dem::Vec3 axis_;
  int gate_ = -1;
  double opened_at_ = -1.0;
  bool rested_ = false;
  size_t filled_ = 0;
  dem::Particles heap_grains() const;  // the grains below the outlet, with their velocities
};

// The least share of the filling whose heap is read: an outlet that arches holds most of the soil
// in the funnel and lets a trickle build a small steep cone under it (1-3 % of the filling in the
// arched runs of docs/validation.md, one of which read 53 deg from 3 %).
constexpr double kMinDischargedShare = 0.5;

// The heap's slopes, or nothing when fewer than 50 grains, or less than kMinDischargedShare of the
// `filled` grains, make it (or no slope fits them).
std::optional<metrics::ReposeMeasurement> read_heap(const dem::Particles& heap, size_t filled, const dem::Vec3& axis,
                                                    double gravity, int azimuths);

// Funnel wall: an open frustum about +z, outlet radius at z = 0 and top radius at z = height,
// `segments` facets round and cut into `rings` bands up its height. The bands change no facet
// (each stays one plane); they keep every triangle's box small, so a grain inside the funnel
// meets no triangle's box but those of the wall beside it.
dem::TriangleMesh make_funnel(double outlet_radius, double top_radius, double height, int segments, int rings);

// Bands enough that no triangle is taller than a facet is wide at the top.
int funnel_rings(double top_radius, double height, int segments);

}  // namespace tillage::scene
