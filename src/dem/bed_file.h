// Prepared beds on disk: a versioned binary file with a header (format version, particle and
// clump counts, a hash of the material table the bed was made with) and a checksum over the
// whole content. A truncated, corrupted or mismatched file is refused with a message saying
// which of those it is.
#pragma once

#include <cstdint>
#include <string>

#include "dem/simulation.h"

namespace tillage::dem {

constexpr uint32_t kBedFormatVersion = 1;

// FNV-1a over every material and pair parameter: a bed made with other materials is refused.
uint64_t material_hash(const MaterialTable& t);

// Writes particles, clumps and bonds (temporary file, then rename). The scene's clock is not
// stored: a loaded bed starts its own run at t = 0.
void save_bed(const Simulation& sim, const std::string& path);
// Replaces the particles, clumps and bonds of `sim` by the file's (its walls and tools stay).
// Throws ConfigError if the file is missing, truncated, corrupted, of another format version,
// or made with other materials.
void load_bed(Simulation& sim, const std::string& path);
// The same in memory; `source` names the bytes in error messages.
std::string encode_bed(const Simulation& sim);
void decode_bed(Simulation& sim, const std::string& bytes, const std::string& source);

}  // namespace tillage::dem
