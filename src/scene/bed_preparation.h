// Bed preparation: pluviation in batches, settling, layer tags and layer materials by depth,
// optional compaction by a plate to a target bulk density, optional bond formation; the result
// is cached as a bed file keyed by every parameter it depends on.
#pragma once

#include <memory>
#include <string>

#include "scene/scenario.h"
#include "scene/scene_builder.h"

namespace tillage::scene {

struct BedReport {
  bool from_cache = false;
  std::string cache_file;
  bool settled = false;
  double surface_height = 0.0;   // m, after preparation
  double bulk_density = 0.0;     // kg/m3, particle mass / (bin area x surface height)
  double plate_bulk_density = 0.0;  // kg/m3 under the compaction plate when it stopped (0: none)
  size_t bonds = 0;
};

// Raised whenever the preparation's procedure changes what bed it makes (2: batches land before
// the next, the compaction plate holds before it withdraws), so no bed of an older procedure is reused.
inline constexpr int kBedPreparationRevision = 2;
// Key of everything the prepared bed depends on (materials, interactions, model, time step,
// bin, particle mix, bed spec); hex string.
std::string bed_cache_key(const Scenario& s);
// Prepares the bed in `sim` (which must have its walls but no particles). With s.bed.cache and a
// non-empty cache_dir, loads <cache_dir>/bed_<key>.tsbed when present, and writes it otherwise.
// `progress` hears each stage as it goes (scene_builder.h).
BedReport prepare_bed(dem::Simulation& sim, const Scenario& s, const std::string& cache_dir,
                      const PrepareProgress& progress = nullptr);

// The scene (walls, tools to come) with its prepared bed in exactly the state a bed file holds -
// clock at 0, no contact histories, no compaction plate - whether the bed came from the cache or
// was prepared just now, so a first run on a new bed gives the numbers every later run on it gives.
struct SceneWithBed {
  std::unique_ptr<dem::Simulation> sim;
  BedReport report;
};
SceneWithBed scene_with_bed(const Scenario& s, const std::string& cache_dir, const PrepareProgress& progress = nullptr);

}  // namespace tillage::scene
