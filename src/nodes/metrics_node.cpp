// metrics_node: the run's loads online - running means of the draft, vertical and lateral force
// over the last ~window seconds and since the start, published on metrics/online at every draft
// message - and, when soil_dem_node's final metrics arrive, metrics_ros.json (the final metrics
// plus the online means) and online_timeseries.csv in ~out. The core's metrics.json is written by
// soil_dem_node itself, identical to a headless tillage_run. The means and the files are
// metrics::OnlineLoads'; the node converts messages.
//   ~out (dir)  ~window (s)
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>

#include <string>

#include "metrics/online_loads.h"

namespace {

class MetricsNode {
 public:
  MetricsNode(ros::NodeHandle& nh, std::string out, double window) : out_(std::move(out)), loads_(window) {
    pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("metrics/online", 10);
    draft_ = nh.subscribe("implement/draft", 100, &MetricsNode::on_draft, this);
    final_ = nh.subscribe("soil_dem/metrics", 1, &MetricsNode::on_final, this);
  }

 private:
  void on_draft(const geometry_msgs::WrenchStamped& w) {
    // The draft is the pull against the travel (+x): the negative of the implement's x force.
    const tillage::metrics::LoadReading r{w.header.stamp.toSec(), -w.wrench.force.x, w.wrench.force.z,
                                          w.wrench.force.y};
    const tillage::metrics::OnlineMeans means = loads_.add(r);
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
    kv("draft_force_N", r.draft);
    kv("draft_force_N_window_mean", means.draft_window_mean);
    kv("draft_force_N_running_mean", means.draft_running_mean);
    kv("vertical_force_N", r.vertical);
    kv("lateral_force_N", r.lateral);
    a.status.push_back(s);
    pub_.publish(a);
  }
  void on_final(const diagnostic_msgs::DiagnosticArray& a) {
    std::vector<std::pair<std::string, std::string>> final_metrics;
    for (const auto& s : a.status)
      for (const auto& kv : s.values) final_metrics.emplace_back(kv.key, kv.value);
    loads_.write(out_, final_metrics);
  }
  std::string out_;
  tillage::metrics::OnlineLoads loads_;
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
