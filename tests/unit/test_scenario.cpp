// Scenario loading: the shipped scenario parses, profiles merge, and bad input is refused with a
// message that names the key and the allowed range.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene/runner.h"

namespace tillage::scene {
namespace {

const std::string kRoot = TILLAGE_SOURCE_DIR;

const char* kMinimal = R"(
scenario: t
materials:
  - {name: soil, density: 2650, shear_modulus: 1.0e6, poisson: 0.3}
  - {name: steel, density: 7850, shear_modulus: 7.9e10, poisson: 0.3}
interactions:
  - {pair: [soil, soil], restitution: 0.3, friction: 0.6}
  - {pair: [soil, steel], restitution: 0.3, friction: 0.5}
bin: {length: 0.1, width: 0.1, depth: 0.1}
particles: {count: 10, radius_mean: 0.005}
)";

std::string expect_config_error(const std::string& yaml, const std::string& profile = "") {
  try {
    parse_scenario(yaml, profile);
  } catch (const dem::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << yaml;
  return "";
}

std::string expect_config_error_from(const std::string& yaml, const std::string& source) {
  try {
    parse_scenario(yaml, "", source);
  } catch (const dem::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for " << source;
  return "";
}

// Tiles need side walls, spheres, and blocks of ten grain diameters (20 x 5 mm = 0.1 m: this
// 0.1 m bin allows one).
TEST(Scenario, BedTilesAreRefusedWithoutSideWallsForClumpsOrUnderTenGrainsWithTheAllowedValue) {
  const std::string base = std::string(kMinimal) + "bed: {tiles: 2}\n";
  std::string periodic = base;
  periodic.replace(periodic.find("depth: 0.1}"), 11, "depth: 0.1, periodic_y: true}");
  const std::string across = expect_config_error(periodic);
  EXPECT_NE(across.find("bed.tiles = 2"), std::string::npos) << across;
  EXPECT_NE(across.find("periodic_y"), std::string::npos) << across;
  std::string clumps = base;
  clumps.replace(clumps.find("radius_mean: 0.005}"), 19,
                 "radius_mean: 0.005, shapes: [{shape: sphere, share: 0.5}, {shape: cube, share: 0.5}]}");
  const std::string shapes = expect_config_error(clumps);
  EXPECT_NE(shapes.find("bed.tiles = 2 tiles spheres only"), std::string::npos) << shapes;
  const std::string short_blocks = expect_config_error(base);
  EXPECT_NE(short_blocks.find("bed.tiles = 2 makes blocks"), std::string::npos) << short_blocks;
  EXPECT_NE(short_blocks.find("allowed: 1 to 1"), std::string::npos) << short_blocks;
}

TEST(Scenario, ShippedScenarioAndProfilesParse) {
  const Scenario base = load_scenario(kRoot + "/config/scenarios/settled_bed.yaml");
  EXPECT_EQ(base.particles.count, 10000);
  EXPECT_DOUBLE_EQ(base.sim.dt, 1e-4);
  const Scenario quick = load_scenario(kRoot + "/config/scenarios/settled_bed.yaml", "quick");
  EXPECT_EQ(quick.particles.count, 2000);
  EXPECT_DOUBLE_EQ(quick.bin.length, 0.15);
  EXPECT_DOUBLE_EQ(quick.particles.radius_mean, 0.005);  // untouched keys keep the base value
}

// A repose rig scaled with its grains: 5 mm grains in a rig written for 1 mm are 5 times larger in
// every length, sqrt(5) slower in every free-fall time and speed, and 5^4 in the rest energy.
TEST(Scenario, ReposeRigScalesWithItsGrains) {
  const std::string rig = std::string(kMinimal) + "kind: repose\n" +
                          "funnel: {top_diameter: 0.12, outlet_diameter: 0.018, height: 0.133, outlet_height: 0.15, flow_time: 10}\n"
                          "run: {settle_time: 0.5, rest_kinetic_energy: 1.0e-9}\n"
                          "time_step: {max_impact_speed: 2.0}\n";
  const Scenario plain = parse_scenario(rig, "");
  EXPECT_DOUBLE_EQ(plain.funnel.scale, 1.0);
  const Scenario s = parse_scenario(rig + "rig_scaling: {reference_radius: 0.001}\n", "");
  const double k = 5.0;
  EXPECT_DOUBLE_EQ(s.funnel.scale, k);
  EXPECT_NEAR(s.funnel.top_diameter, 0.12 * k, 1e-12);
  EXPECT_NEAR(s.funnel.outlet_diameter, 0.018 * k, 1e-12);
  EXPECT_NEAR(s.funnel.height, 0.133 * k, 1e-12);
  EXPECT_NEAR(s.funnel.outlet_height, 0.15 * k, 1e-12);
  EXPECT_NEAR(s.bin.length, 0.1 * k, 1e-12);
  EXPECT_NEAR(s.bin.depth, 0.1 * k, 1e-12);
  EXPECT_NEAR(s.funnel.flow_time, 10 * std::sqrt(k), 1e-12);
  EXPECT_NEAR(s.run.settle_time, 0.5 * std::sqrt(k), 1e-12);
  EXPECT_NEAR(s.sim.time_step.max_impact_speed, 2.0 * std::sqrt(k), 1e-12);
  EXPECT_NEAR(s.run.rest_kinetic_energy / 1e-9, std::pow(k, 4), 1e-9);
  const std::string msg = expect_config_error(std::string(kMinimal) + "rig_scaling: {reference_radius: 0.001}\n");
  EXPECT_NE(msg.find("rig_scaling"), std::string::npos) << msg;
}

TEST(Scenario, UnknownKeyIsNamedWithTheAllowedKeys) {
  const std::string msg = expect_config_error(std::string(kMinimal) + "colour: red\n");
  EXPECT_NE(msg.find("colour"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed keys"), std::string::npos) << msg;
  const std::string nested = expect_config_error(std::string(kMinimal) + "run: {setle_time: 1}\n");
  EXPECT_NE(nested.find("setle_time"), std::string::npos) << nested;
}

TEST(Scenario, OutOfRangeAndNaNAreRefusedWithTheRange) {
  std::string y = kMinimal;
  const std::string neg = expect_config_error(
      y.replace(y.find("radius_mean: 0.005"), 18, "radius_mean: -0.005"));
  EXPECT_NE(neg.find("radius_mean"), std::string::npos) << neg;
  EXPECT_NE(neg.find("allowed [1e-05, 1]"), std::string::npos) << neg;
  y = kMinimal;
  const std::string nan = expect_config_error(y.replace(y.find("restitution: 0.3"), 16, "restitution: .nan"));
  EXPECT_NE(nan.find("restitution"), std::string::npos) << nan;
  y = kMinimal;
  const std::string poisson = expect_config_error(y.replace(y.find("poisson: 0.3"), 12, "poisson: 0.7"));
  EXPECT_NE(poisson.find("poisson"), std::string::npos) << poisson;
  EXPECT_NE(poisson.find("0.499"), std::string::npos) << poisson;
}

TEST(Scenario, MalformedYamlAndUnknownNamesAreRefused) {
  EXPECT_NE(expect_config_error("scenario: [unclosed\n").find("malformed YAML"), std::string::npos);
  std::string y = kMinimal;
  const std::string mat = expect_config_error(y.replace(y.find("[soil, steel]"), 13, "[soil, brass]"));
  EXPECT_NE(mat.find("brass"), std::string::npos) << mat;
  y = std::string(kMinimal) + "contact_model: {rolling: sticky}\n";
  const std::string model = expect_config_error(y);
  EXPECT_NE(model.find("constant_torque"), std::string::npos) << model;  // lists the allowed names
  EXPECT_NE(expect_config_error(kMinimal, "fast").find("profile 'fast'"), std::string::npos);
}

TEST(Scenario, ASurfaceEnergyCalibratedOnOtherGrainsIsScaledByTheRadius) {
  // 0.2 J/m2 calibrated on grains of 1.2 mm; this scene's grains are 5 mm, a profile's 11 mm:
  // 0.2 x 5 / 1.2 and 0.2 x 11 / 1.2. A pair with no surface energy has nothing to scale.
  std::string y = std::string(kMinimal) + "profiles: {coarse: {particles: {radius_mean: 0.011}}}\n";
  y.replace(y.find("friction: 0.6}"), 14, "friction: 0.6, surface_energy: 0.2, surface_energy_radius: 0.0012}");
  const Scenario base = parse_scenario(y);
  EXPECT_NEAR(base.interactions[0].params.get("surface_energy"), 0.2 * 0.005 / 0.0012, 1e-12);
  EXPECT_DOUBLE_EQ(base.interactions[0].surface_energy_given, 0.2);
  EXPECT_EQ(base.interactions[1].params.get("surface_energy"), 0.0);
  EXPECT_NEAR(parse_scenario(y, "coarse").interactions[0].params.get("surface_energy"), 0.2 * 0.011 / 0.0012, 1e-12);
  std::string none = kMinimal;
  none.replace(none.find("friction: 0.6}"), 14, "friction: 0.6, surface_energy_radius: 0.0012}");
  EXPECT_NE(expect_config_error(none).find("surface_energy_radius"), std::string::npos);
  std::string negative = y;
  negative.replace(negative.find("surface_energy_radius: 0.0012"), 29, "surface_energy_radius: -0.0012");
  const std::string msg = expect_config_error(negative);
  EXPECT_NE(msg.find("surface_energy_radius"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed [0, 1]"), std::string::npos) << msg;
}

TEST(Scenario, FlatnessWidthDefaultsToTheProfileAndMustLieInsideIt) {
  const std::string surface = "metrics: {surface: {x: [0.02, 0.08], y: [-0.04, 0.04]";
  const Scenario whole = parse_scenario(std::string(kMinimal) + surface + "}}\n");
  EXPECT_DOUBLE_EQ(whole.metrics.surface->flat_y_lo, -0.04);
  EXPECT_DOUBLE_EQ(whole.metrics.surface->flat_y_hi, 0.04);
  const Scenario strip = parse_scenario(std::string(kMinimal) + surface + ", flatness_y: [-0.02, 0.02]}}\n");
  EXPECT_DOUBLE_EQ(strip.metrics.surface->flat_y_lo, -0.02);
  EXPECT_DOUBLE_EQ(strip.metrics.surface->flat_y_hi, 0.02);
  const std::string out = expect_config_error(std::string(kMinimal) + surface + ", flatness_y: [-0.05, 0.02]}}\n");
  EXPECT_NE(out.find("flatness_y"), std::string::npos) << out;
  EXPECT_NE(out.find("inside y"), std::string::npos) << out;
  EXPECT_DOUBLE_EQ(whole.metrics.surface->wall_depth, 0.0);  // the strip's walls: off unless asked for
  const std::string deep = expect_config_error(std::string(kMinimal) + surface + ", wall_depth: 1.5}}\n");
  EXPECT_NE(deep.find("wall_depth"), std::string::npos) << deep;
}

// A ridged bed measures the machine's working depth from the furrow bottom unless it says the
// crests' top; any other reference is refused with the allowed ones.
TEST(Scenario, RidgesSayWhereTheWorkingDepthIsMeasuredFrom) {
  const std::string ridges = "bed: {ridges: {spacing: 0.9, height: 0.15, crest_width: 0.2, furrow_width: 0.2";
  const Scenario furrow = parse_scenario(std::string(kMinimal) + ridges + "}}\n");
  ASSERT_TRUE(furrow.bed.ridges);
  EXPECT_FALSE(furrow.bed.ridge_depth_from_crest);
  EXPECT_TRUE(parse_scenario(std::string(kMinimal) + ridges + ", depth_from: crest}}\n").bed.ridge_depth_from_crest);
  const std::string bad = expect_config_error(std::string(kMinimal) + ridges + ", depth_from: top}}\n");
  EXPECT_NE(bad.find("depth_from"), std::string::npos) << bad;
  EXPECT_NE(bad.find("crest"), std::string::npos) << bad;
}

TEST(Scenario, APeriodicBinSaysHowItsToolsMeetThePeriod) {
  const std::string path = kRoot + "/config/scenarios/disc_cultivator.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string disc = text.str();
  EXPECT_EQ(parse_scenario(disc, "", path).machine->periodic_tools, dem::PeriodicTools::repeat);
  const std::string key = "  periodic_tools: repeat";
  ASSERT_NE(disc.find(key), std::string::npos);
  std::string y = disc;
  y.replace(y.find(key), key.size(), "");
  const std::string missing = expect_config_error_from(y, path);
  EXPECT_NE(missing.find("machine.periodic_tools"), std::string::npos) << missing;
  EXPECT_NE(missing.find("repeat"), std::string::npos) << missing;
  EXPECT_NE(missing.find("section"), std::string::npos) << missing;
  y = disc;
  y.replace(y.find(key), key.size(), "  periodic_tools: section");
  EXPECT_EQ(parse_scenario(y, "", path).machine->periodic_tools, dem::PeriodicTools::section);
  y = disc;
  y.replace(y.find(key), key.size(), "  periodic_tools: wrap");
  const std::string unknown = expect_config_error_from(y, path);
  EXPECT_NE(unknown.find("periodic_tools = 'wrap' is not allowed"), std::string::npos) << unknown;
  y = disc;
  y.replace(y.find("periodic_y: true"), 16, "periodic_y: false");
  const std::string stray = expect_config_error_from(y, path);
  EXPECT_NE(stray.find("only with bin.periodic_y: true"), std::string::npos) << stray;
}

TEST(Scenario, FailedRunWritesNoCompleteLookingOutput) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tillage_scenario_test_out";
  std::filesystem::remove_all(dir);
  std::string y = kMinimal;
  y += "time_step: {dt: 0.01}\n";  // far above the Rayleigh limit: refused in prepare()
  ScenarioRunner runner(parse_scenario(y));
  EXPECT_THROW(runner.prepare(), dem::ConfigError);
  EXPECT_FALSE(std::filesystem::exists(dir / "metrics.json"));
}

}  // namespace
}  // namespace tillage::scene
