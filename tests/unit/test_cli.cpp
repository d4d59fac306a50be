// The command lines as a user meets them: --help on every tool and subcommand, one error style for
// a bad or missing option, the documented exit codes, and docs/cli.md in step with the tools.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {

const std::string kBin = TILLAGE_BIN_DIR;
const std::string kSrc = TILLAGE_SOURCE_DIR;

struct Result {
  int code = -1;
  std::string out, err;
};

Result run(const std::string& args) {
  const std::string err_file = "/tmp/tillage_test_cli_" + std::to_string(::getpid()) + ".err";
  Result r;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen((args + " 2>" + err_file).c_str(), "r"), pclose);
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p.get())) r.out.append(buf, n);
  const int status = pclose(p.release());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::unique_ptr<FILE, int (*)(FILE*)> e(std::fopen(err_file.c_str(), "r"), std::fclose);
  while (e && !std::feof(e.get())) {
    const size_t n = fread(buf, 1, sizeof buf, e.get());
    r.err.append(buf, n);
  }
  std::remove(err_file.c_str());
  return r;
}

std::string bin(const std::string& tool) { return kBin + "/" + tool; }

// Every tool, and every subcommand as "tool sub".
const std::vector<std::string> kCommands{"tillage_run",          "tillage_doe",        "tillage_doe design",
                                         "tillage_doe fit",      "tillage_doe optimize", "tillage_doe run",
                                         "tillage_doe calibrate-repose", "tillage_bench", "tillage_implement_gen",
                                         "tillage_stability"};

TEST(Cli, HelpOnEveryToolAndSubcommandExitsZeroWithTheExitCodes) {
  for (const std::string& c : kCommands) {
    const Result r = run(kBin + "/" + c + " --help");
    EXPECT_EQ(r.code, 0) << c << "\n" << r.err;
    EXPECT_NE(r.out.find("Usage: " + c), std::string::npos) << c << "\n" << r.out;
    EXPECT_NE(r.out.find("Exit codes: 0 done;"), std::string::npos) << c;
    EXPECT_TRUE(r.err.empty()) << c << ": " << r.err;
  }
}

// The one style: "<command>: <what is wrong>" and where the options are, on stderr, exit 2.
void expect_usage_error(const std::string& command, const std::string& args, const std::string& what) {
  const Result r = run(kBin + "/" + command + " " + args);
  EXPECT_EQ(r.code, 2) << command << " " << args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind(command + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run '" + command + " --help' for the options"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Cli, ABadOrMissingOptionIsAUsageErrorInOneStyle) {
  const std::string scenario = kSrc + "/tests/ros/fixtures/tiny_bed.yaml";
  expect_usage_error("tillage_run", "", "scenario is required");
  expect_usage_error("tillage_run", scenario + " --bogus", "--bogus");
  expect_usage_error("tillage_run", scenario + " --threads -1", "--threads");
  expect_usage_error("tillage_run", scenario + " --threads two", "--threads");
  expect_usage_error("tillage_run", scenario + " --profile", "--profile");
  expect_usage_error("tillage_doe", "", "A subcommand is required");
  expect_usage_error("tillage_doe", "anneal", "anneal");
  expect_usage_error("tillage_doe fit", "--data runs.csv --response y", "--factors is required");
  expect_usage_error("tillage_doe fit", "--data a --factors b --response y --model cubic", "{linear,interaction,quadratic}");
  expect_usage_error("tillage_doe design", "--factors f.yaml --type bogus --out d.csv", "--type");
  expect_usage_error("tillage_doe optimize", "--data a --factors b --goal y:maxx", "the goal must be max, min or target=V");
  expect_usage_error("tillage_doe optimize", "--data a --factors b --goal y:target=high", "'high' is not a number");
  expect_usage_error("tillage_doe run", "--scenario s --factors f --design d --response r --out o --jobs 0", "--jobs");
  expect_usage_error("tillage_bench", "--scene bogus", "--scene");
  expect_usage_error("tillage_bench", "--scene trimming", "--scenario FILE goes with --scene trimming or bed_preparation");
  expect_usage_error("tillage_bench", "--scene bed_preparation", "--scenario FILE goes with --scene trimming or bed_preparation");
  expect_usage_error("tillage_implement_gen", "", "params is required");
  expect_usage_error("tillage_stability", "--bogus", "--bogus");
}

TEST(Cli, ARefusedInputFileExitsThreeNamingTheKey) {
  const std::string out = "/tmp/tillage_test_cli_out_" + std::to_string(::getpid());
  Result r = run(bin("tillage_run") + " " + kSrc + "/tests/unit/fixtures/scenarios/bad_unknown_key.yaml --bed-cache '' --out " + out);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.rfind("tillage_run: configuration error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("pto_rmp"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/metrics.json"));
  const std::string fix = kSrc + "/tests/unit/fixtures/doe/";
  r = run(bin("tillage_doe") + " fit --data " + fix + "seed001_runs.csv --factors " + fix + "seed001_factors.yaml --response yield");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("column 'yield'"), std::string::npos) << r.err;
  r = run(bin("tillage_implement_gen") + " " + kSrc + "/tests/unit/fixtures/scenarios/bad_unknown_key.yaml --out " + out);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.rfind("tillage_implement_gen: configuration error: ", 0), 0u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, AStabilityStopExitsFour) {
  const std::string out = "/tmp/tillage_test_cli_unstable_" + std::to_string(::getpid());
  const Result r = run(bin("tillage_run") + " " + kSrc + "/tests/unit/fixtures/scenarios/unstable_overlap.yaml --quiet --threads 1 --out " + out);
  EXPECT_EQ(r.code, 4) << r.err;
  EXPECT_EQ(r.err.rfind("tillage_run: run stopped: stability guard: overlap", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("guard.max_overlap_fraction"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/metrics.json"));
}

// --print-resolved is what the Python tools read instead of merging YAML themselves.
TEST(Cli, PrintResolvedShowsTheProfileAndTheOverridesByTheLoadersRule) {
  const std::string scenario = kSrc + "/config/scenarios/in_situ_plough.yaml";
  Result r = run(bin("tillage_run") + " " + scenario + " --profile quick --set machine.speed_kmh=4.5 --set "
                 "'time_step={rayleigh_fraction: 0.1}' --print-resolved");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("speed_kmh: 4.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rayleigh_fraction: 0.1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max_impact_speed:"), std::string::npos) << "a map merges into the map it lands on\n" << r.out;
  EXPECT_EQ(r.out.find("profiles:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("implement: " + kSrc + "/urdf/in_situ_plough.urdf"), std::string::npos) << r.out;
  // A misspelt key is created by the override and then refused by the strict loader, named.
  r = run(bin("tillage_run") + " " + scenario + " --set machine.sped_kmh=4.5 --print-resolved");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("sped_kmh"), std::string::npos) << r.err;
  r = run(bin("tillage_run") + " " + scenario + " --set interactions.9.restitution=0.3 --print-resolved");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("'interactions' has"), std::string::npos) << r.err;
  r = run(bin("tillage_implement_gen") + " " + kSrc + "/config/implements/in_situ_plough.yaml --set plough.bogus=1 --print-resolved");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
}

TEST(Cli, TheCommandLinePageIsTheToolsOwnHelp) {
  const Result r = run("/usr/bin/python3 " + kSrc + "/tools/cli_docs.py --check --bin " + kBin);
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
