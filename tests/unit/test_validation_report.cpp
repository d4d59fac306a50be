// The validation table generator (tools/validate.py report) on stored run outputs: a five-goal
// config whose verdicts are worked out by hand reproduces tests/unit/fixtures/validation/expected.md:
//  - draft 10.5 N against the paper's simulated 10.0 N within 1 N: met, +0.50 N;
//  - ridge 120 mm against the 50-100 mm band: missed, +20.00 mm above;
//  - a run that never ran: "not run", missed;
//  - effect of X from the table rows (-1: 1, 2; +1: 3, 5): paper (3 + 5) / 2 - (1 + 2) / 2 = +2.5;
//    ours 4.0 - 7.0 = -3.0: signs differ, missed;
//  - best level by max: ours a 1.0, b 2.0 -> b; paper means a (1 + 2) / 2 = 1.5, b 4.0 -> b: met.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ValidationReport, ReproducesTheHandCheckedTable) {
  const std::string src = TILLAGE_SOURCE_DIR, f = src + "/tests/unit/fixtures/validation";
  const std::string doc = "/tmp/tillage_validation_report_test.md";
  std::remove(doc.c_str());
  const std::string cmd = "/usr/bin/python3 " + src + "/tools/validate.py report --config " + f + "/validation.yaml --tables " + f +
                          "/paper_tables.yaml --runs " + f + "/runs --doc " + doc + " --figures ''";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string got = slurp(doc), want = slurp(f + "/expected.md");
  EXPECT_EQ(got, want);
  EXPECT_NE(got.find("2 of 5 goals met."), std::string::npos);
  EXPECT_NE(got.find("| +0.50 N |"), std::string::npos);
  EXPECT_NE(got.find("+20.00 mm above"), std::string::npos);
  EXPECT_NE(got.find("-3.00 (-) | +2.5 (+)"), std::string::npos);
}

TEST(ValidationReport, AMissingConfigFailsWithoutWritingThePage) {
  const std::string src = TILLAGE_SOURCE_DIR;
  const std::string doc = "/tmp/tillage_validation_report_missing.md";
  std::remove(doc.c_str());
  const std::string cmd = "/usr/bin/python3 " + src + "/tools/validate.py report --config /nonexistent.yaml --doc " + doc +
                          " --figures '' 2> /dev/null";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_FALSE(std::ifstream(doc).good());
}

}  // namespace
