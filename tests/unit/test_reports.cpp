// The report generators on stored run outputs.
// tools/validate.py report: a five-goal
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

// tools/accuracy.py report on a toy ladder (radius 4, 2, 1.5 at half dt, 1 mm; values 140, 110,
// 97, 100; wall 10, 80, 300, 640 s): errors 40 %, 10 %, 3 % against the 1 mm reference; the order
// over the default-dt levels is log(0.4 / 0.1) / log(4 / 2) = 2; the cheapest level within 5 % is
// the 1.5 mm one (300 s). Their standard errors 4, 2, 1.5 and 1 N give 2-sigma bands of 8.2, 4.5
// and 3.6 %: r15's 3 % is within the noise. A second, noisy ladder (120 +-10 against 100 +-8) misses
// by 20 % inside its 25.6 % band, and its reference's own band (16 %) is wider than 5 %.
TEST(AccuracyReport, ErrorsOrderAndCheapestLevelOfAToyLadder) {
  const std::string src = TILLAGE_SOURCE_DIR, f = src + "/tests/unit/fixtures/accuracy";
  const std::string doc = "/tmp/tillage_accuracy_report_test.md", csv = "/tmp/tillage_accuracy_report_test.csv";
  std::remove(doc.c_str());
  const std::string cmd = "/usr/bin/python3 " + src + "/tools/accuracy.py report --config " + f + "/accuracy.yaml --runs " + f +
                          "/runs --doc " + doc + " --csv " + csv + " --figures '' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string got = slurp(doc);
  EXPECT_NE(got.find("| r4 | 4.00 | 100 | 0.0004 | 10 | 140 ±4 (40 %, 2σ 8.2 %) |"), std::string::npos) << got;
  EXPECT_NE(got.find("| r2 | 2.00 | 800 | 0.0002 | 80 | 110 ±2 (10 %, 2σ 4.5 %) |"), std::string::npos) << got;
  EXPECT_NE(got.find("| r15 | 1.50 | 800 | 0.0001 | 300 | 97 ±1.5 (3 %, 2σ 3.6 % : noise) |"), std::string::npos) << got;
  EXPECT_NE(got.find("`draft_force_N_mean` 2."), std::string::npos) << got;
  EXPECT_NE(got.find("within 5 % of `r1`: `r15` (300 s"), std::string::npos) << got;
  EXPECT_NE(got.find("| n2 | 2.00 | 100 | 0.0001 | 10 | 120 ±10 (20 %, 2σ 26 % : noise) |"), std::string::npos) << got;
  EXPECT_NE(got.find("every miss is within the noise is `n2`"), std::string::npos) << got;
  EXPECT_NE(got.find("`draft_force_N_mean` (±16 %): these runs cannot decide"), std::string::npos) << got;
  EXPECT_EQ(got.find("cannot decide"), got.rfind("cannot decide")) << "the toy ladder's reference (2 %) is not too noisy";
  EXPECT_NE(slurp(csv).find("toy,r2,0.002,800,0.0002,80.0,draft_force_N_mean,110.0,0.1,2.0,0.04472135"),
            std::string::npos) << slurp(csv);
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
