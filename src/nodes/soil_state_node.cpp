// soil_state_node: the soil's state from soil_dem_node's particle cloud (soil/particles): the
// surface height map as a PointCloud2 of cell tops (viewable in rviz), the bonds broken since
// the first cloud, per region along the travel direction, and seed 003's markers (soil/markers:
// the weeds' grains and the seedlings' stems with their fates, where the scene has them). The
// height map and the breakage count are metrics' (height_grid, BondBreakageByRegion); the node
// converts messages.
//   ~cell (m, height-map cell)  ~region_length (m, breakage regions along x)
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <array>
#include <vector>

#include "metrics/soil_state.h"
#include "metrics/tillage_metrics.h"

namespace {

class SoilStateNode {
 public:
  SoilStateNode(ros::NodeHandle& nh, double cell, double region) : cell_(cell), region_(region), breakage_(region) {
    height_pub_ = nh.advertise<sensor_msgs::PointCloud2>("soil/height_map", 2);
    breakage_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("soil/bond_breakage", 2);
    markers_pub_ = nh.advertise<sensor_msgs::PointCloud2>("soil/markers", 2);
    sub_ = nh.subscribe("soil/particles", 2, &SoilStateNode::on_cloud, this);
  }

 private:
  void on_cloud(const sensor_msgs::PointCloud2& c) {
    std::vector<tillage::dem::Vec3> x;
    std::vector<double> r;
    std::vector<tillage::metrics::GrainBonds> bonds;
    sensor_msgs::PointCloud2ConstIterator<float> ix(c, "x"), iy(c, "y"), iz(c, "z"), ir(c, "radius"), ib(c, "bonds"),
        id(c, "id");
    for (; ix != ix.end(); ++ix, ++iy, ++iz, ++ir, ++ib, ++id) {
      x.emplace_back(*ix, *iy, *iz);
      r.push_back(*ir);
      bonds.push_back({static_cast<uint32_t>(*id), *ix, *ib});
    }
    publish_height_map(c.header, tillage::metrics::cell_tops(tillage::metrics::height_grid(x, r, cell_)));
    diagnostic_msgs::DiagnosticArray a;
    a.header = c.header;
    diagnostic_msgs::DiagnosticStatus s;
    s.name = "bond_breakage";
    s.message = "bonds broken since the first cloud, per " + std::to_string(region_) + " m of x (key: region start, m)";
    for (const tillage::metrics::RegionBreakage& b : breakage_.update(bonds)) {
      diagnostic_msgs::KeyValue kv;
      kv.key = std::to_string(b.region_start);
      kv.value = std::to_string(b.bonds_broken);
      s.values.push_back(kv);
    }
    a.status.push_back(s);
    breakage_pub_.publish(a);
    publish_markers(c);
  }

  void publish_height_map(const std_msgs::Header& header, const std::vector<tillage::dem::Vec3>& tops) {
    sensor_msgs::PointCloud2 h;
    h.header = header;
    sensor_msgs::PointCloud2Modifier m(h);
    m.setPointCloud2FieldsByString(1, "xyz");
    m.resize(tops.size());
    sensor_msgs::PointCloud2Iterator<float> ox(h, "x"), oy(h, "y"), oz(h, "z");
    for (const tillage::dem::Vec3& t : tops) {
      *ox = static_cast<float>(t.x());
      *oy = static_cast<float>(t.y());
      *oz = static_cast<float>(t.z());
      ++ox, ++oy, ++oz;
    }
    height_pub_.publish(h);
  }

  // The cloud's marked particles (marker > 0) with their fates, as they are now.
  void publish_markers(const sensor_msgs::PointCloud2& c) {
    bool has = false;
    for (const auto& f : c.fields) has = has || f.name == "marker";
    if (!has) return;
    std::vector<std::array<float, 5>> rows;
    sensor_msgs::PointCloud2ConstIterator<float> ix(c, "x"), iy(c, "y"), iz(c, "z"), im(c, "marker"), ifate(c, "fate");
    for (; ix != ix.end(); ++ix, ++iy, ++iz, ++im, ++ifate)
      if (*im > 0.0f) rows.push_back({*ix, *iy, *iz, *im, *ifate});
    if (rows.empty()) return;
    sensor_msgs::PointCloud2 out;
    out.header = c.header;
    sensor_msgs::PointCloud2Modifier mod(out);
    mod.setPointCloud2Fields(5, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32, "z", 1,
                             sensor_msgs::PointField::FLOAT32, "marker", 1, sensor_msgs::PointField::FLOAT32, "fate", 1,
                             sensor_msgs::PointField::FLOAT32);
    mod.resize(rows.size());
    sensor_msgs::PointCloud2Iterator<float> ox(out, "x"), oy(out, "y"), oz(out, "z"), om(out, "marker"), of(out, "fate");
    for (const auto& r : rows) {
      *ox = r[0], *oy = r[1], *oz = r[2], *om = r[3], *of = r[4];
      ++ox, ++oy, ++oz, ++om, ++of;
    }
    markers_pub_.publish(out);
  }
  double cell_, region_;
  tillage::metrics::BondBreakageByRegion breakage_;
  ros::Publisher height_pub_, breakage_pub_, markers_pub_;
  ros::Subscriber sub_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "soil_state_node");
  ros::NodeHandle nh, pnh("~");
  double cell = 0.02, region = 0.1;
  pnh.param("cell", cell, 0.02);
  pnh.param("region_length", region, 0.1);
  if (!(cell > 0) || !(region > 0)) {
    ROS_FATAL("soil_state_node: ~cell (%g) and ~region_length (%g) must be > 0 m", cell, region);
    return 2;
  }
  SoilStateNode node(nh, cell, region);
  ros::spin();
  return 0;
}
