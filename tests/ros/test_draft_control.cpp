// rostest: draft control closed through the soil, in lockstep through the node set
// (tests/ros/draft_control.test: config/scenarios/plough_draft_control.yaml at its ci profile).
// tractor_hitch_node turns the rockshaft from the draft soil_dem_node measures at every tick;
// from the node set's timeseries.csv (draft_N, depth_m, draft_set_point_N):
//   - before the set point steps, the draft averaged over the settling window is within the
//     stated band of the set point;
//   - after it steps up, the body runs deeper (by at least the stated margin, from a window after the
//     step to the end) and the draft follows
//     the new set point within the same band;
//   - the same scenario headless (tillage_run, the controller in the core) gives the same time
//     series: the controller heard the same stamped draft at every tick.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Series {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    std::vector<double> out;
    for (size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name)
        for (const auto& r : rows) out.push_back(r[c]);
    return out;
  }
};

Series read_series(const fs::path& file) {
  Series s;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return s;
  std::stringstream head(line);
  for (std::string c; std::getline(head, c, ',');) s.columns.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> v;
    for (std::string c; std::getline(row, c, ',');) v.push_back(std::stod(c));
    s.rows.push_back(v);
  }
  return s;
}

// Mean of `values` over the rows whose time lies in [from, to).
double mean_over(const std::vector<double>& time, const std::vector<double>& values, double from, double to) {
  double sum = 0.0;
  int n = 0;
  for (size_t k = 0; k < time.size(); ++k)
    if (time[k] >= from && time[k] < to) {
      sum += values[k];
      ++n;
    }
  EXPECT_GT(n, 5) << "too few rows in [" << from << ", " << to << ")";
  return n ? sum / n : NAN;
}

TEST(DraftControl, TheHitchHoldsTheDraftAndGoesDeeperWhenTheSetPointSteps) {
  ros::NodeHandle pnh("~");
  std::string node_out;
  double band = 0.0, deeper = 0.0, window = 0.0;
  ASSERT_TRUE(pnh.getParam("node_out", node_out));
  ASSERT_TRUE(pnh.getParam("band", band));            // relative, of the set point
  ASSERT_TRUE(pnh.getParam("deeper_by", deeper));     // m
  ASSERT_TRUE(pnh.getParam("window", window));        // s
  std::map<std::string, std::string> metrics;
  ros::NodeHandle nh;
  auto m = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/soil_dem/metrics", 1, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& a) {
    for (const auto& s : a->status)
      for (const auto& kv : s.values) metrics[kv.key] = kv.value;
  });
  // The same scenario headless while the node set runs (both on passive OpenMP waits: the test file).
  char dir[] = "/tmp/tillage_sim_draft_headless_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string cmd = std::string(TILLAGE_RUN_BIN) + " " + TILLAGE_SOURCE_DIR +
                          "/config/scenarios/plough_draft_control.yaml --profile ci --quiet --bed-cache '' --threads 2 --out " + dir;
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(500.0);
  while (metrics.empty() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_FALSE(metrics.empty()) << "no final metrics from soil_dem_node";

  const Series node = read_series(fs::path(node_out) / "timeseries.csv");
  const std::vector<double> t = node.column("time_s"), draft = node.column("draft_N"), depth = node.column("depth_m"),
                            set_point = node.column("draft_set_point_N");
  ASSERT_FALSE(set_point.empty()) << "no draft_set_point_N column";
  // The step and the pass as the outputs give them (time_s is the run's clock; the pass starts at
  // its first row with a set point).
  size_t step = 0;
  while (step + 1 < set_point.size() && set_point[step + 1] == set_point[0]) ++step;
  ++step;
  ASSERT_LT(step, set_point.size()) << "the set point never steps";
  const double before = set_point[0], after = set_point[step], t_step = t[step], t_end = t.back();
  ASSERT_GT(after, before);
  const double draft_before = mean_over(t, draft, t_step - window, t_step);
  EXPECT_NEAR(draft_before, before, band * before) << "the draft did not settle within the band before the step";
  const double depth_before = mean_over(t, depth, t_step - window, t_step);
  // The depth once the controller has answered the step (a window after it) to the end: at a fixed
  // depth the draft keeps rising as soil heaps ahead of the body, so the depth that holds the new
  // set point drifts up again towards the end of the bin.
  const double depth_after = mean_over(t, depth, t_step + window, t_end);
  EXPECT_GT(depth_after, depth_before + deeper) << "the body did not go deeper after the set point stepped up";
  const double draft_after = mean_over(t, draft, t_end - window, t_end);
  EXPECT_NEAR(draft_after, after, band * after) << "the draft did not follow the stepped set point within the band";
  EXPECT_GT(draft_after, draft_before) << "the draft did not rise with the set point";
  std::printf("[ draft control ] set point %g N: draft %.0f N over the %g s before the step, depth %.1f mm; "
              "set point %g N: draft %.0f N at the end, depth %.1f mm after the step\n",
              before, draft_before, window, 1000 * depth_before, after, draft_after, 1000 * depth_after);

  // The headless run's series: the same rows (the wall clock is not in it).
  const Series headless = read_series(fs::path(dir) / "timeseries.csv");
  ASSERT_EQ(headless.columns, node.columns);
  ASSERT_EQ(headless.rows.size(), node.rows.size());
  size_t differing = 0;
  for (size_t r = 0; r < node.rows.size(); ++r)
    for (size_t c = 0; c < node.columns.size(); ++c)
      differing += std::fabs(node.rows[r][c] - headless.rows[r][c]) > 1e-9 * std::max(1.0, std::fabs(headless.rows[r][c]));
  EXPECT_EQ(differing, 0u) << "the node set and tillage_run differ";
  if (!::testing::Test::HasFailure()) {
    fs::remove_all(dir);
    fs::remove_all(node_out);
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_draft_control");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
