// The loads as a ROS run sees them while it runs (metrics_node): each draft reading with the mean
// draft over the last `window` seconds and since the start, and at the end the whole series and a
// summary beside the final metrics. Plain C++, so the means are tested without a master.
#pragma once

#include <cstddef>
#include <deque>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace tillage::metrics {

struct LoadReading {
  double time, draft, vertical, lateral;  // s, N (draft positive against the travel)
};

struct OnlineMeans {
  double draft_window_mean;   // the readings of the last `window` s, this one included
  double draft_running_mean;  // every reading so far
};

class OnlineLoads {
 public:
  // `window` in s; ConfigError unless it is > 0.
  explicit OnlineLoads(double window);
  OnlineMeans add(const LoadReading& r);
  const std::vector<LoadReading>& readings() const { return readings_; }
  // time_s,draft_N,vertical_N,lateral_N, one row per reading.
  std::string timeseries_csv() const;
  // {"final": the final metrics as received (key -> text), "online": the running mean (when there
  // was a reading) and the number of readings}.
  nlohmann::ordered_json summary(const std::vector<std::pair<std::string, std::string>>& final_metrics) const;
  // online_timeseries.csv and metrics_ros.json (the summary) in `dir`, each written atomically.
  void write(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& final_metrics) const;

 private:
  double window_, draft_sum_ = 0.0;
  std::vector<LoadReading> readings_;
  std::deque<LoadReading> recent_;
};

}  // namespace tillage::metrics
