// metrics_node: the run's loads online - running means of the draft, vertical and lateral force
// over the last ~window seconds and since the start, published on metrics/online at every draft
// message - and, when soil_dem_node's final metrics arrive, metrics_ros.json (the final metrics
// plus the online means) and online_timeseries.csv in ~out. The core's metrics.json is written by
// soil_dem_node itself, identical to a headless tillage_run.
//   ~out (dir)  ~window (s)
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>

#include <deque>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>

namespace {

class MetricsNode {
 public:
  MetricsNode(ros::NodeHandle& nh, std::string out, double window) : out_(std::move(out)), window_(window) {
    pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("metrics/online", 10);
    draft_ = nh.subscribe("implement/draft", 100, &MetricsNode::on_draft, this);
    final_ = nh.subscribe("soil_dem/metrics", 1, &MetricsNode::on_final, this);
  }
  bool done() const { return done_; }

 private:
  struct Row {
    double t, draft, vertical, lateral;
  };
  void on_draft(const geometry_msgs::WrenchStamped& w) {
    rows_.push_back({w.header.stamp.toSec(), -w.wrench.force.x, w.wrench.force.z, w.wrench.force.y});
    sum_ += rows_.back().draft;
    recent_.push_back(rows_.back());
    while (!recent_.empty() && recent_.front().t < rows_.back().t - window_) recent_.pop_front();
    double m = 0.0;
    for (const auto& r : recent_) m += r.draft;
    diagnostic_msgs::DiagnosticArray a;
    a.header.stamp = w.header.stamp;
    diagnostic_msgs::DiagnosticStatus s;
    s.name = "online_loads";
    const auto kv = [&s](const std::string& k, double v) {
      diagnostic_msgs::KeyValue x;
      x.key = k;
      x.value = std::to_string(v);
      s.values.push_back(x);
    };
    kv("draft_force_N", rows_.back().draft);
    kv("draft_force_N_window_mean", m / recent_.size());
    kv("draft_force_N_running_mean", sum_ / rows_.size());
    kv("vertical_force_N", rows_.back().vertical);
    kv("lateral_force_N", rows_.back().lateral);
    a.status.push_back(s);
    pub_.publish(a);
  }
  void on_final(const diagnostic_msgs::DiagnosticArray& a) {
    nlohmann::ordered_json j;
    for (const auto& s : a.status)
      for (const auto& kv : s.values) j["final"][kv.key] = kv.value;
    if (!rows_.empty()) j["online"]["draft_force_N_running_mean"] = sum_ / rows_.size();
    j["online"]["samples"] = rows_.size();
    std::filesystem::create_directories(out_);
    std::ofstream csv(std::filesystem::path(out_) / "online_timeseries.csv.partial");
    csv << std::setprecision(10) << "time_s,draft_N,vertical_N,lateral_N\n";
    for (const auto& r : rows_) csv << r.t << "," << r.draft << "," << r.vertical << "," << r.lateral << "\n";
    csv.close();
    std::filesystem::rename(std::filesystem::path(out_) / "online_timeseries.csv.partial", std::filesystem::path(out_) / "online_timeseries.csv");
    {  // under a temporary name until complete, like every other output
      std::ofstream json(std::filesystem::path(out_) / "metrics_ros.json.partial");
      json << j.dump(2) << "\n";
    }
    std::filesystem::rename(std::filesystem::path(out_) / "metrics_ros.json.partial", std::filesystem::path(out_) / "metrics_ros.json");
    done_ = true;
  }
  std::string out_;
  double window_, sum_ = 0.0;
  bool done_ = false;
  std::vector<Row> rows_;
  std::deque<Row> recent_;
  ros::Publisher pub_;
  ros::Subscriber draft_, final_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "metrics_node");
  ros::NodeHandle nh, pnh("~");
  std::string out;
  double window = 0.1;
  pnh.param<std::string>("out", out, "results/ros_run");
  pnh.param("window", window, 0.1);
  if (!(window > 0)) {
    ROS_FATAL("metrics_node: ~window = %g must be > 0 s", window);
    return 2;
  }
  MetricsNode node(nh, out, window);
  ros::spin();
  return 0;
}
