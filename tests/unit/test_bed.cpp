// Prepared beds: layers by depth, bonds, the versioned bed file (bit-for-bit round trip,
// refusal of corrupted, truncated, foreign files) and the preparation cache.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "dem/bed_file.h"
#include "scene/bed_preparation.h"
#include "scene/scene_builder.h"

namespace tillage::scene {
namespace {

namespace fs = std::filesystem;

const char* kBed = R"(
scenario: layered_bed
materials:
  - {name: soil, density: 2650, shear_modulus: 1.0e6, poisson: 0.3}
  - {name: pan, density: 2650, shear_modulus: 5.0e6, poisson: 0.3}
  - {name: steel, density: 7850, shear_modulus: 7.9e10, poisson: 0.3}
interactions:
  - {pair: [soil, soil], restitution: 0.3, friction: 0.6}
  - {pair: [pan, pan], restitution: 0.3, friction: 0.7}
  - {pair: [soil, pan], restitution: 0.3, friction: 0.65}
  - {pair: [soil, steel], restitution: 0.3, friction: 0.5}
  - {pair: [pan, steel], restitution: 0.3, friction: 0.5}
time_step: {dt: 5.0e-5, max_impact_speed: 2.0}
bin: {length: 0.1, width: 0.06, depth: 0.2}
particles: {count: 800, radius_mean: 0.003, radius_std: 0.0003, seed: 11}
bed:
  layers:
    - {name: topsoil, material: soil, depth: [0.0, 0.02]}
    - {name: plough_pan, material: pan, depth: [0.02, 0.2]}
  bonds: {normal_stiffness: 4.0e6, shear_stiffness: 5.5e6, critical_normal_stress: 4.0e5,
          critical_shear_stress: 9.0e5, formation_ratio: 1.05}
run: {settle_time: 1.0, rest_kinetic_energy: 1.0e-8}
)";

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(static_cast<const void*>(a.data()), static_cast<const void*>(b.data()),
                                             a.size() * sizeof(T)) == 0;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class BedTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tillage_bed_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(BedTest, LayersByDepthBondsAndCacheReuse) {
  const Scenario s = parse_scenario(kBed);
  auto a = build_empty_simulation(s);
  const BedReport first = prepare_bed(*a, s, dir_.string());
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(first.settled);
  EXPECT_GT(first.bonds, 800u);  // a settled bed has several touching neighbours per particle
  ASSERT_TRUE(fs::exists(first.cache_file));
  // Every particle's tag and material follow its depth below the surface.
  const dem::Particles& p = a->particles();
  const int soil = a->materials().index_of("soil"), pan = a->materials().index_of("pan");
  int tagged[3] = {0, 0, 0};
  for (size_t i = 0; i < p.size(); ++i) {
    const double depth = first.surface_height - p.x0[i].z();
    const int expect = depth < 0.0 ? 0 : (depth < 0.02 ? 1 : 2);
    EXPECT_EQ(p.layer[i], expect) << "depth " << depth;
    if (expect == 1) {
      EXPECT_EQ(p.material[i], soil);
    } else if (expect == 2) {
      EXPECT_EQ(p.material[i], pan);
    }
    ++tagged[p.layer[i]];
  }
  EXPECT_GT(tagged[1], 100);
  EXPECT_GT(tagged[2], 100);
  // Same parameters: the cached bed comes back bit for bit instead of being settled again.
  auto b = build_empty_simulation(s);
  const BedReport second = prepare_bed(*b, s, dir_.string());
  EXPECT_TRUE(second.from_cache);
  EXPECT_TRUE(same_bits(a->particles().x, b->particles().x));
  EXPECT_TRUE(same_bits(a->particles().layer, b->particles().layer));
  EXPECT_TRUE(same_bits(a->particles().x0, b->particles().x0));
  EXPECT_TRUE(same_bits(a->particles().id, b->particles().id));
  EXPECT_EQ(a->bonds()->bonds().size(), b->bonds()->bonds().size());
  // Another parameter, another key.
  Scenario other = s;
  other.particles.seed = 12;
  EXPECT_NE(bed_cache_key(other), bed_cache_key(s));
}

// A ridged bed's density is its mass over the volume under the ridge profile, whether the bed was
// just prepared or comes from the cache (the fresh one read the flat bed before the ridges were cut).
TEST_F(BedTest, ARidgedBedReportsOneBulkDensityFreshOrFromTheCache) {
  const Scenario s = parse_scenario(kBed, "", "<kBed>",
                                    {config::parse_override("bin={width: 0.32}"), config::parse_override("particles.count=2500"), config::parse_override("run.settle_time=0.3"),
                                     config::parse_override("bed.bonds=null"),
                                     config::parse_override("bed.ridges={spacing: 0.3, height: 0.01, crest_width: 0.1, "
                                                            "furrow_width: 0.1}")});
  auto a = build_empty_simulation(s);
  const BedReport fresh = prepare_bed(*a, s, dir_.string());
  auto b = build_empty_simulation(s);
  const BedReport cached = prepare_bed(*b, s, dir_.string());
  ASSERT_FALSE(fresh.from_cache);
  ASSERT_TRUE(cached.from_cache);
  EXPECT_EQ(cached.surface_height, fresh.surface_height);
  EXPECT_DOUBLE_EQ(cached.bulk_density, fresh.bulk_density);
  // And the flat bed's, as before: mass over the bin's area times the surface height.
  auto c = build_empty_simulation(parse_scenario(kBed));
  const BedReport flat = prepare_bed(*c, parse_scenario(kBed), "");
  double mass = 0.0;
  for (double m : c->particles().mass) mass += m;
  EXPECT_DOUBLE_EQ(flat.bulk_density, mass / (0.1 * 0.06 * flat.surface_height));
}

TEST_F(BedTest, FileRoundTripsBitForBitAndBadFilesAreRefused) {
  Scenario s = parse_scenario(kBed);
  s.bed.bonds = false;
  s.particles.count = 300;
  auto a = build_empty_simulation(s);
  prepare_bed(*a, s, "");
  const fs::path f1 = dir_ / "a.tsbed", f2 = dir_ / "b.tsbed";
  dem::save_bed(*a, f1.string());
  auto b = build_empty_simulation(s);
  dem::load_bed(*b, f1.string());
  dem::save_bed(*b, f2.string());
  EXPECT_TRUE(slurp(f1) == slurp(f2));  // load + save reproduces every byte
  EXPECT_TRUE(same_bits(a->particles().x0, b->particles().x0));
  EXPECT_TRUE(same_bits(a->particles().layer, b->particles().layer));

  auto expect_refused = [&](const fs::path& f, const std::string& why) {
    auto c = build_empty_simulation(s);
    try {
      dem::load_bed(*c, f.string());
      ADD_FAILURE() << "accepted " << f;
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  std::string bytes = slurp(f1);
  bytes[bytes.size() / 2] ^= 0x40;
  std::ofstream(dir_ / "corrupt.tsbed", std::ios::binary) << bytes;
  expect_refused(dir_ / "corrupt.tsbed", "checksum");
  std::ofstream(dir_ / "short.tsbed", std::ios::binary) << slurp(f1).substr(0, 200);
  expect_refused(dir_ / "short.tsbed", "truncated");
  std::string v9 = slurp(f1);
  v9[8] = 9;  // format version 9
  std::ofstream(dir_ / "v9.tsbed", std::ios::binary) << v9;
  expect_refused(dir_ / "v9.tsbed", "format version 9");
  // Same file, scene with another friction: the materials hash differs.
  Scenario changed = s;
  changed.interactions[0].params.set("friction", 0.61);
  auto c = build_empty_simulation(changed);
  EXPECT_THROW(dem::load_bed(*c, f1.string()), dem::ConfigError);
}

// One list of the particle arrays (Particles::for_each_field): every array of the struct is in it,
// and reserve, permute, add_sphere and the bed file carry each one. Each array is filled with
// values that differ from particle to particle and from array to array.
dem::Particles distinct_particles(size_t n) {
  dem::Particles p;
  for (size_t i = 0; i < n; ++i) p.add_sphere(dem::Vec3(0.01 * i, 0, 0), 0.001 * (1 + i), 2650, 0);
  p.external_force.assign(n, dem::Vec3::Zero());
  int field = 0;
  p.for_each_field([&](const dem::ParticleField&, auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    ++field;
    for (size_t i = 0; i < n; ++i) {
      if constexpr (std::is_arithmetic_v<T>) a[i] = static_cast<T>(field * 17 + i + 1);
      else a[i] = T(field, 0.5 * i, -1.0 - i);
    }
  });
  return p;
}

template <class T>
bool same_entry(const std::vector<T>& a, size_t i, const std::vector<T>& b, size_t j) {
  return std::memcmp(static_cast<const void*>(&a[i]), static_cast<const void*>(&b[j]), sizeof(T)) == 0;
}

TEST(ParticleFields, TheListHoldsEveryArrayOfTheStruct) {
  int listed = 0;
  dem::Particles p;
  p.for_each_field([&](const dem::ParticleField&, auto&) { ++listed; });
  // Every member of Particles is a std::vector; one missing from the list is counted here.
  EXPECT_EQ(sizeof(dem::Particles), listed * sizeof(std::vector<double>));
  EXPECT_EQ(listed, 15);
  // Only the forces are rebuilt by every step (not in a bed); an applied force is the scene's.
  std::vector<std::string> step_only, optional;
  p.for_each_field([&](const dem::ParticleField& f, auto&) {
    if (!f.in_bed) step_only.push_back(f.name);
    if (f.optional) optional.push_back(f.name);
  });
  EXPECT_EQ(step_only, (std::vector<std::string>{"force", "torque"}));
  EXPECT_EQ(optional, (std::vector<std::string>{"external_force"}));
}

TEST(ParticleFields, ReservePermuteAndAddSphereCarryEveryArray) {
  const size_t n = 7;
  dem::Particles p = distinct_particles(n);
  const dem::Particles before = p;
  p.reserve(64);
  p.for_each_field([&](const dem::ParticleField& f, const auto& a) { EXPECT_GE(a.capacity(), 64u) << f.name; });
  const std::vector<uint32_t> order{3, 0, 6, 1, 5, 2, 4};
  p.permute(order);
  std::vector<std::string> moved;
  p.for_each_field([&](const dem::ParticleField& f, const auto& a) {
    bool ok = a.size() == n;
    before.for_each_field([&](const dem::ParticleField& g, const auto& b) {
      if constexpr (std::is_same_v<decltype(a), decltype(b)>)
        if (std::string(f.name) == g.name)
          for (size_t k = 0; k < n; ++k) ok = ok && same_entry(a, k, b, order[k]);
    });
    if (ok) moved.push_back(f.name);
  });
  EXPECT_EQ(moved.size(), 15u);
  p.add_sphere(dem::Vec3(1, 1, 1), 0.002, 2650, 0);
  EXPECT_EQ(p.inconsistent_field(), "");
  EXPECT_TRUE(p.external_force.back() == dem::Vec3::Zero());
  EXPECT_TRUE(p.force.back() == dem::Vec3::Zero());
  // An optional array not in use stays empty.
  dem::Particles q;
  q.add_sphere(dem::Vec3::Zero(), 0.001, 2650, 0);
  EXPECT_TRUE(q.external_force.empty());
  EXPECT_EQ(q.bytes(), dem::Particles::bytes_per_sphere() * q.x.capacity());
}

TEST_F(BedTest, TheBedFileKeepsEveryBedArrayAndZeroesTheStepOnes) {
  Scenario s = parse_scenario(kBed);
  s.bed.bonds = false;
  auto a = build_empty_simulation(s);
  a->particles() = distinct_particles(5);
  for (size_t i = 0; i < 5; ++i) a->particles().clump[i] = -1;
  for (size_t i = 0; i < 5; ++i) a->particles().material[i] = 0;
  for (size_t i = 0; i < 5; ++i) a->particles().radius[i] = 0.002;
  for (size_t i = 0; i < 5; ++i) a->particles().x[i] = dem::Vec3(0.01 + 0.01 * i, 0, 0.01);
  const std::string bytes = dem::encode_bed(*a);
  auto b = build_empty_simulation(s);
  dem::decode_bed(*b, bytes, "test");
  int checked = 0;
  a->particles().for_each_field([&](const dem::ParticleField& f, const auto& x) {
    b->particles().for_each_field([&](const dem::ParticleField& g, const auto& y) {
      if constexpr (std::is_same_v<decltype(x), decltype(y)>) {
        if (std::string(f.name) != g.name) return;
        ++checked;
        ASSERT_EQ(x.size(), y.size()) << f.name;
        for (size_t i = 0; i < x.size(); ++i) {
          if (f.in_bed) EXPECT_TRUE(same_entry(x, i, y, i)) << f.name << "[" << i << "]";
          else EXPECT_TRUE(y[i] == dem::zero_value<typename std::decay_t<decltype(y)>::value_type>()) << f.name;
        }
      }
    });
  });
  EXPECT_EQ(checked, 15);
}

TEST_F(BedTest, UnreachableCompactionIsRefusedWithTheLimit) {
  Scenario s = parse_scenario(kBed);
  s.bed.bonds = false;
  s.bed.target_bulk_density = 1800.0;  // 0.68 of 2650: above random close packing
  auto a = build_empty_simulation(s);
  try {
    prepare_bed(*a, s, "");
    FAIL() << "accepted an impossible density";
  } catch (const dem::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("target_bulk_density"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1696"), std::string::npos) << e.what();  // 0.64 x 2650
  }
}

// The plate presses the poured bed to its target; and the preparation says what it does as it
// goes: the pour's share of the particles after each batch (batches of layers_per_batch lattice
// layers, all but the last as full), then the compaction's share of its target, then the
// plate holding at the target, and the settling after it.
TEST_F(BedTest, CompactionReachesTheTargetBulkDensity) {
  Scenario s = parse_scenario(kBed);
  s.bed.bonds = false;
  s.bed.layers.clear();
  s.particles.count = 400;
  s.bed.layers_per_batch = 3;
  auto poured = build_empty_simulation(s);
  const double rho0 = prepare_bed(*poured, s, "").bulk_density;
  s.bed.target_bulk_density = 1.04 * rho0;
  s.bed.plate_speed = 0.01;
  auto a = build_empty_simulation(s);
  std::vector<std::pair<std::string, double>> said;
  const BedReport r = prepare_bed(*a, s, "", [&said](const std::string& stage, double done) { said.emplace_back(stage, done); });
  EXPECT_GE(r.plate_bulk_density, s.bed.target_bulk_density);
  EXPECT_GT(r.bulk_density, 1.01 * rho0);  // denser than poured after the plate lifts

  std::vector<double> pour;
  for (const auto& [stage, done] : said)
    if (stage == "pouring") pour.push_back(done);
  ASSERT_GE(pour.size(), 2u);
  for (size_t k = 0; k + 1 < pour.size(); ++k) EXPECT_NEAR(pour[k], (k + 1) * pour.front(), 1e-12) << "batch " << k + 1;
  EXPECT_DOUBLE_EQ(pour.back(), 1.0);
  const auto first_of = [&said](const std::string& stage) {
    for (size_t k = 0; k < said.size(); ++k)
      if (said[k].first == stage) return static_cast<long>(k);
    return -1L;
  };
  const long compacting = first_of("compacting"), holding = first_of("holding the plate"),
             settling = first_of("settling after compaction");
  ASSERT_GT(compacting, static_cast<long>(pour.size()) - 1);
  ASSERT_GT(holding, compacting);
  ASSERT_GT(settling, holding);
  EXPECT_EQ(said[holding - 1].first, "compacting");
  EXPECT_NEAR(said[holding - 1].second, std::min(1.0, r.plate_bulk_density / s.bed.target_bulk_density), 1e-12)
      << "the plate stopped at its target";
}


// A tiled bed is one master block laid end to end: each tile's grains sit where the tile before it
// has its own, one block further along, and the bin's rear and front walls cut the grains within
// a radius of them, 2 r / L of the count on average. The bed slumps into those gaps over some ten
// radii from each end wall as it relaxes (measured: under a tenth of a radius for 86-96 % of the
// grains beyond 12 radii, for 3-45 % within 6), so the second tile is compared off both ends.
TEST_F(BedTest, ATiledBedRepeatsItsBlockAndLosesTheGrainsTheEndWallsCut) {
  std::string text = kBed;
  text.replace(text.find("length: 0.1"), 11, "length: 0.24");
  text.replace(text.find("count: 800"), 10, "count: 1920");
  text.replace(text.find("bed:\n"), 5, "bed:\n  tiles: 2\n");
  Scenario s = parse_scenario(text);
  s.bed.bonds = false;
  auto sim = build_empty_simulation(s);
  const BedReport r = prepare_bed(*sim, s, "");
  EXPECT_TRUE(r.settled);
  const dem::Particles& p = sim->particles();
  const double L = s.bin.length, w = L / 2, r_mean = s.particles.radius_mean;
  const double cut = 2.0 * r_mean / L * s.particles.count;  // 48 expected
  EXPECT_NEAR(static_cast<double>(s.particles.count) - static_cast<double>(p.size()), cut, 4.0 * std::sqrt(cut));
  int interior = 0, repeated = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.x[i].x() < w + 12 * r_mean || p.x[i].x() > L - 12 * r_mean) continue;  // the second tile, off both ends
    ++interior;
    for (size_t j = 0; j < p.size(); ++j)
      if ((p.x[j] - p.x[i] + dem::Vec3(w, 0, 0)).norm() < 0.1 * p.radius[i]) {
        ++repeated;
        break;
      }
  }
  ASSERT_GT(interior, 300);
  EXPECT_GE(repeated, 0.85 * interior) << repeated << " of " << interior;
}

}  // namespace
}  // namespace tillage::scene
