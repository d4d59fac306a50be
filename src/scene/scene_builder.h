// Turns a Scenario into a ready Simulation: materials, bin walls and the generated particle mix.
#pragma once

#include <memory>

#include "scene/scenario.h"

namespace tillage::scene {

std::unique_ptr<dem::Simulation> build_simulation(const Scenario& s);
// Inserts the particle mix on a jittered lattice above the bin floor (deterministic per seed).
void insert_particles(dem::Simulation& sim, const Scenario& s);
// Runs until the mean kinetic energy per particle drops below run.rest_kinetic_energy or
// run.settle_time passes; returns true if the bed came to rest.
bool settle(dem::Simulation& sim, const Scenario& s, const std::function<void(double)>& progress = nullptr);

}  // namespace tillage::scene
