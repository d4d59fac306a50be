// The configuration layer's one override rule (src/config/overrides.h), as profiles, --set and the
// design factors all use it, and the scenario loader reading its result.
#include <gtest/gtest.h>

#include <string>

#include "config/overrides.h"
#include "dem/types.h"
#include "scene/scenario.h"

namespace {

using tillage::config::apply_overrides;
using tillage::config::apply_profile;
using tillage::config::merge_yaml;
using tillage::config::Override;
using tillage::config::parse_override;
using tillage::dem::ConfigError;

const std::string kSrc = TILLAGE_SOURCE_DIR;

YAML::Node yaml(const std::string& text) { return YAML::Load(text); }

std::string refusal(const YAML::Node& root, const std::vector<Override>& o) {
  try {
    apply_overrides(root, o, "file.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Overrides, AMapMergesIntoAMapAndAnythingElseReplaces) {
  const YAML::Node base = yaml("{time_step: {max_impact_speed: 3.0}, gravity: [0, 0, -9.81], name: a}");
  const YAML::Node out = merge_yaml(base, yaml("{time_step: {rayleigh_fraction: 0.1}, gravity: [0, 0], name: b}"));
  EXPECT_EQ(out["time_step"]["max_impact_speed"].as<double>(), 3.0);
  EXPECT_EQ(out["time_step"]["rayleigh_fraction"].as<double>(), 0.1);
  EXPECT_EQ(out["gravity"].size(), 2u);  // a list is replaced, not merged entry by entry
  EXPECT_EQ(out["name"].as<std::string>(), "b");
  EXPECT_EQ(base["time_step"]["rayleigh_fraction"].IsDefined(), false);  // the base is not changed
}

TEST(Overrides, ADottedKeyCreatesMapsIndexesListsAndMergesMaps) {
  const YAML::Node base = yaml("{machine: {speed_kmh: 5.75}, interactions: [{restitution: 0.5}, {restitution: 0.6}]}");
  const YAML::Node out = apply_overrides(base,
                                         {parse_override("machine.speed_kmh=4.5"), parse_override("interactions.1.restitution=0.3"),
                                          parse_override("run.threads=2"), parse_override("machine={ramp_time: 0.2}")},
                                         "file.yaml");
  EXPECT_EQ(out["machine"]["speed_kmh"].as<double>(), 4.5);
  EXPECT_EQ(out["machine"]["ramp_time"].as<double>(), 0.2);
  EXPECT_EQ(out["interactions"][0]["restitution"].as<double>(), 0.5);
  EXPECT_EQ(out["interactions"][1]["restitution"].as<double>(), 0.3);
  EXPECT_EQ(out["run"]["threads"].as<int>(), 2);
  // The same tree whether a profile or an override lays the map: one rule.
  const YAML::Node as_profile = merge_yaml(base, yaml("{machine: {ramp_time: 0.2}}"));
  const YAML::Node as_override = apply_overrides(base, {parse_override("machine={ramp_time: 0.2}")}, "file.yaml");
  EXPECT_EQ(YAML::Dump(as_profile), YAML::Dump(as_override));
}

TEST(Overrides, APathThroughAValueOrPastAListIsRefusedNamingIt) {
  const YAML::Node base = yaml("{machine: {speed_kmh: 5.75}, interactions: [{restitution: 0.5}]}");
  EXPECT_NE(refusal(base, {parse_override("machine.speed_kmh.x=1")}).find("'machine.speed_kmh' is a value, not a map"),
            std::string::npos);
  EXPECT_NE(refusal(base, {parse_override("interactions.1.restitution=1")}).find("'interactions' has 1 entries (0 to 0), not 1"),
            std::string::npos);
  EXPECT_NE(refusal(base, {parse_override("interactions.first=1")}).find("index it with a number"), std::string::npos);
  EXPECT_NE(refusal(base, {parse_override("machine..speed_kmh=1")}).find("an empty part"), std::string::npos);
  EXPECT_THROW(parse_override("machine.speed_kmh"), ConfigError);
  EXPECT_THROW(parse_override("=4"), ConfigError);
  EXPECT_THROW(parse_override("a=[1, 2"), ConfigError);
}

TEST(Overrides, AProfileIsLaidOverTheBaseAndAnUnknownOneIsNamed) {
  const YAML::Node root = yaml("{particles: {count: 100, radius: 0.01}, profiles: {quick: {particles: {count: 10}}}}");
  const YAML::Node quick = apply_profile(root, "quick", "s.yaml");
  EXPECT_EQ(quick["particles"]["count"].as<int>(), 10);
  EXPECT_EQ(quick["particles"]["radius"].as<double>(), 0.01);
  EXPECT_FALSE(quick["profiles"].IsDefined());
  EXPECT_EQ(apply_profile(root, "default", "s.yaml")["particles"]["count"].as<int>(), 100);
  try {
    apply_profile(root, "fine", "s.yaml");
    ADD_FAILURE() << "an unknown profile was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("profile 'fine' is not defined; profiles: quick"), std::string::npos) << e.what();
  }
}

// The loader reads a resolved scenario as it reads the file with the same profile and overrides.
TEST(Overrides, TheResolvedScenarioLoadsAsTheFileWithItsProfileAndOverrides) {
  const std::string path = kSrc + "/config/scenarios/in_situ_plough.yaml";
  const std::vector<Override> sets{parse_override("machine.speed_kmh=4.5"), parse_override("particles.seed=7")};
  const tillage::scene::Scenario direct = tillage::scene::load_scenario(path, "quick", sets);
  std::ostringstream text;
  text << tillage::scene::resolve_scenario_yaml(path, "quick", sets);
  const tillage::scene::Scenario resolved = tillage::scene::parse_scenario(text.str(), "", "/elsewhere/resolved.yaml");
  EXPECT_DOUBLE_EQ(direct.machine->speed, 4.5 / 3.6);
  EXPECT_DOUBLE_EQ(resolved.machine->speed, direct.machine->speed);
  EXPECT_EQ(resolved.particles.seed, 7u);
  EXPECT_EQ(resolved.particles.count, direct.particles.count);
  EXPECT_EQ(resolved.machine->implement_file, direct.machine->implement_file);  // absolute, so it moves with the copy
  EXPECT_EQ(resolved.bed.layers.size(), direct.bed.layers.size());
  try {
    tillage::scene::load_scenario(path, "quick", {parse_override("machine.sped_kmh=4.5")});
    ADD_FAILURE() << "a misspelt override was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sped_kmh"), std::string::npos) << e.what();
  }
}

}  // namespace
