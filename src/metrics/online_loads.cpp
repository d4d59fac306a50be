#include "metrics/online_loads.h"

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "dem/atomic_file.h"
#include "dem/types.h"

namespace tillage::metrics {

OnlineLoads::OnlineLoads(double window) : window_(window) {
  if (!(window > 0)) throw dem::ConfigError("online loads: window = " + std::to_string(window) + " must be > 0 s");
}

OnlineMeans OnlineLoads::add(const LoadReading& r) {
  readings_.push_back(r);
  draft_sum_ += r.draft;
  recent_.push_back(r);
  while (!recent_.empty() && recent_.front().time < r.time - window_) recent_.pop_front();
  double recent_sum = 0.0;
  for (const LoadReading& x : recent_) recent_sum += x.draft;
  return {recent_sum / recent_.size(), draft_sum_ / readings_.size()};
}

std::string OnlineLoads::timeseries_csv() const {
  std::ostringstream csv;
  csv << std::setprecision(10) << "time_s,draft_N,vertical_N,lateral_N\n";
  for (const LoadReading& r : readings_)
    csv << r.time << "," << r.draft << "," << r.vertical << "," << r.lateral << "\n";
  return csv.str();
}

nlohmann::ordered_json OnlineLoads::summary(
    const std::vector<std::pair<std::string, std::string>>& final_metrics) const {
  nlohmann::ordered_json j;
  for (const auto& [key, value] : final_metrics) j["final"][key] = value;
  if (!readings_.empty()) j["online"]["draft_force_N_running_mean"] = draft_sum_ / readings_.size();
  j["online"]["samples"] = readings_.size();
  return j;
}

void OnlineLoads::write(const std::string& dir,
                        const std::vector<std::pair<std::string, std::string>>& final_metrics) const {
  std::filesystem::create_directories(dir);
  dem::write_file_atomically((std::filesystem::path(dir) / "online_timeseries.csv").string(), timeseries_csv());
  dem::write_file_atomically((std::filesystem::path(dir) / "metrics_ros.json").string(),
                             summary(final_metrics).dump(2) + "\n");
}

}  // namespace tillage::metrics
