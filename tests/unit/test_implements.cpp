// The generated implement and tractor descriptions: committed files equal a fresh generation,
// every URDF passes the checker, and the geometry measured back from the meshes is the geometry
// asked for in the parameters.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <unistd.h>

#include "implements/description.h"
#include "machine/urdf_check.h"
#include "config/yaml_reader.h"

namespace tillage::implements {
namespace {

namespace fs = std::filesystem;
const std::string kRoot = TILLAGE_SOURCE_DIR;
constexpr double kDeg = 180.0 / dem::kPi;

std::string read_all(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> parameter_files() {
  return {kRoot + "/config/machine/tractor.yaml", kRoot + "/config/implements/in_situ_plough.yaml",
          kRoot + "/config/implements/subsoiler_roller.yaml", kRoot + "/config/implements/single_tooth.yaml",
          kRoot + "/config/implements/strip_tiller.yaml",
          kRoot + "/config/implements/disc_cultivator.yaml"};
}

TEST(Implements, CommittedDescriptionsEqualAFreshGeneration) {
  const fs::path tmp = fs::temp_directory_path() / ("tillage_gen_" + std::to_string(::getpid()));
  for (const auto& yaml : parameter_files()) {
    const Description d = generate_description(yaml);
    write_description(d, tmp.string());
    const std::string urdf = d.robot.name + ".urdf";
    EXPECT_EQ(read_all(tmp / urdf), read_all(fs::path(kRoot) / "urdf" / urdf))
        << "urdf/" << urdf << " differs from what " << yaml << " generates: run `make descriptions`";
    for (const auto& m : d.meshes)
      EXPECT_EQ(read_all(tmp / m.file), read_all(fs::path(kRoot) / "urdf" / m.file)) << "urdf/" << m.file << " differs";
  }
  // Nothing committed that the generator no longer writes.
  for (const auto& e : fs::recursive_directory_iterator(fs::path(kRoot) / "urdf")) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    EXPECT_TRUE(fs::exists(tmp / fs::relative(e.path(), fs::path(kRoot) / "urdf"))) << e.path() << " is stale";
  }
  fs::remove_all(tmp);
}

TEST(Implements, EveryUrdfHasOneRootAndTheExpectedMovingJoints) {
  const std::map<std::string, std::map<std::string, std::string>> moving{
      {"in_situ_plough", {}},
      {"subsoiler_roller", {{"crushing_roller_joint", "continuous"}, {"press_roller_joint", "continuous"}}},
      {"single_tooth", {{"tooth_rotor_joint", "continuous"}}},
      {"strip_tiller", {{"rotor_joint", "continuous"}}},
      {"disc_cultivator", {}},
      {"tractor",
       {{"rockshaft_joint", "revolute"}, {"lift_rod_left_joint", "continuous"}, {"lift_rod_right_joint", "continuous"},
        {"lower_link_left_joint", "continuous"}, {"lower_link_right_joint", "continuous"}, {"top_link_joint", "continuous"},
        {"pto_joint", "continuous"}, {"rear_wheel_left_joint", "continuous"}, {"rear_wheel_right_joint", "continuous"},
        {"front_wheel_left_joint", "continuous"}, {"front_wheel_right_joint", "continuous"}}}};
  for (const auto& [name, expected_in] : moving) {
    auto expected = expected_in;
    if (name == "disc_cultivator")
      for (int u = 1; u <= 5; ++u)
        for (const std::string& j : {"disc_" + std::to_string(u) + "_left_joint", "disc_" + std::to_string(u) + "_right_joint",
                                    "depth_wheel_" + std::to_string(u) + "_joint"})
          expected[j] = "continuous";
    const auto s = machine::check_urdf(kRoot + "/urdf/" + name + ".urdf", name != "tractor");
    EXPECT_EQ(s.root, name == "tractor" ? "base_link" : "implement_hitch");
    std::map<std::string, std::string> got;
    for (const auto& [j, t] : s.joint_types)
      if (t != "fixed") got[j] = t;
    EXPECT_EQ(got, expected) << name;
    EXPECT_GT(s.total_mass, 10.0) << name;
  }
}

TEST(Implements, BrokenDescriptionsAreRefusedSayingWhy) {
  const std::string dir = kRoot + "/tests/unit/fixtures/urdf/";
  const std::map<std::string, std::string> why{{"fail_malformed.urdf", "malformed"},
                                               {"fail_two_roots.urdf", "one root"},
                                               {"fail_no_hitch_pins.urdf", "implement_lower_pin_left"},
                                               {"fail_zero_axis.urdf", "axis"},
                                               {"fail_negative_mass.urdf", "mass"},
                                               {"fail_inertia_not_positive.urdf", "positive definite"}};
  for (const auto& [file, reason] : why) {
    try {
      machine::check_urdf(dir + file, true);
      ADD_FAILURE() << file << " accepted";
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << file << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  }
}

dem::TriangleMesh committed_mesh(const std::string& robot, const std::string& part) {
  return dem::load_stl(kRoot + "/urdf/meshes/" + robot + "/" + part + ".stl");
}

// The element line's angle to the ground in each mouldboard row (the transverse section at one
// station), walking from the front row: the landside end is the one that is higher at the front
// and, further back, the one nearer the previous row's landside end. 0 .. 180 deg as the line turns
// its landside end up and over.
std::map<long, double> section_angles(const std::map<long, std::vector<Vec3>>& rows) {
  std::map<long, double> out;
  Vec3 landside_before = Vec3::Zero();
  bool first = true;
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
    const auto& row = it->second;
    Vec3 a = row[0], b = row[0];
    for (const auto& p : row)
      for (const auto& q : row)
        if ((p - q).squaredNorm() > (a - b).squaredNorm()) a = p, b = q;
    const bool a_is_landside = first ? a.z() > b.z() : (a - landside_before).norm() < (b - landside_before).norm();
    const Vec3 land = a_is_landside ? a : b, low = a_is_landside ? b : a;
    out[it->first] = std::fabs(std::atan2(land.z() - low.z(), land.y() - low.y())) * kDeg;
    landside_before = land;
    first = false;
  }
  return out;
}

// The plough (seed 000): the share's cutting edge, its cutting angle epsilon in the transverse
// section at its rear end and the load angle of eq 1 in the longitudinal section through the tip;
// the mouldboard's rows (each an element line at one station): the neck untwists epsilon to 0, the
// chest turns the line to 90 deg and the wing to 180 deg over L1 = 90, L2 = 300, L3 = 194 mm
// (L = 584 mm); the guide curve's lift angle over the chest and its opening; the chest's plates.
TEST(Implements, PloughGeometryMeasuredBackFromItsMeshes) {
  const double d = 0.278392, theta0 = 40.522, eps = 23.211;
  const dem::TriangleMesh share = committed_mesh("in_situ_plough", "share");
  std::vector<Vec3> edge, rear;
  for (const auto& v : share.vertices) (std::fabs(v.z()) < 1e-7 ? edge : rear).push_back(v);
  ASSERT_EQ(edge.size(), 2u);  // the cutting edge lies in the furrow bottom
  ASSERT_EQ(rear.size(), 1u);
  const Vec3 e = edge[0] - edge[1];
  EXPECT_NEAR(std::fabs(e.y()), d, 1e-6);
  EXPECT_NEAR(std::atan2(std::fabs(e.y()), std::fabs(e.x())) * kDeg, theta0, 1e-3);
  const Vec3 tip = edge[0].x() > edge[1].x() ? edge[0] : edge[1], heel = edge[0].x() > edge[1].x() ? edge[1] : edge[0];
  const Vec3 transverse = rear[0] - heel, longitudinal = rear[0] - tip;
  EXPECT_NEAR(transverse.x(), 0.0, 1e-9);  // the share ends on a transverse line
  EXPECT_NEAR(std::atan2(transverse.z(), std::fabs(transverse.y())) * kDeg, eps, 1e-3);
  EXPECT_NEAR(longitudinal.y(), 0.0, 1e-9);  // the load angle's section is parallel to the travel
  const double alpha = std::atan(std::tan(eps / kDeg) * std::tan(theta0 / kDeg)) * kDeg;  // eq 1: 20.3 deg
  EXPECT_NEAR(std::atan2(longitudinal.z(), std::fabs(longitudinal.x())) * kDeg, alpha, 1e-3);

  const dem::TriangleMesh board = committed_mesh("in_situ_plough", "mouldboard");
  std::map<long, std::vector<Vec3>> rows;  // keyed by x in 10 um steps
  for (const auto& v : board.vertices) rows[std::lround(v.x() * 1e5)].push_back(v);
  const double x_front = rows.rbegin()->first * 1e-5, x_back = rows.begin()->first * 1e-5;
  EXPECT_NEAR(x_front, heel.x(), 1e-5);  // the board starts on the share's rear line
  EXPECT_NEAR(x_front - x_back, 0.584, 1e-4);
  const std::map<long, double> angle = section_angles(rows);
  const auto angle_at = [&](double station) {
    const auto it = angle.find(std::lround((x_front - station) * 1e5));
    EXPECT_NE(it, angle.end()) << "no mesh row at station " << station;
    return it == angle.end() ? -1.0 : it->second;
  };
  EXPECT_NEAR(angle_at(0.0), eps, 1e-3);     // continues the share
  EXPECT_NEAR(angle_at(0.090), 0.0, 1e-3);   // the neck has untwisted epsilon
  EXPECT_NEAR(angle_at(0.390), 90.0, 1e-3);  // the chest has stood the slice up
  EXPECT_NEAR(angle_at(0.584), 180.0, 1e-3); // the wing has turned it over
  std::vector<double> s, zc, neck_angle;
  double opening = 0.0;
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
    Vec3 c = Vec3::Zero();
    for (const auto& p : it->second) c += p;
    c /= it->second.size();
    opening = std::max(opening, c.y());
    const double station = x_front - it->first * 1e-5;
    if (station < 0.090 + 1e-6) neck_angle.push_back(angle.at(it->first));
    if (station > 0.090 + 1e-6 && station < 0.390 - 1e-6) {  // the chest
      s.push_back(station);
      zc.push_back(c.z());
    }
  }
  for (size_t k = 1; k < neck_angle.size(); ++k)  // the neck only untwists
    EXPECT_LT(neck_angle[k], neck_angle[k - 1] + 1e-9) << k;
  EXPECT_NEAR(opening, 0.180, 1e-4);
  // Least-squares slope of the guide curve's height over the chest.
  const double n = s.size(), ms = std::accumulate(s.begin(), s.end(), 0.0) / n, mz = std::accumulate(zc.begin(), zc.end(), 0.0) / n;
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    sxy += (s[i] - ms) * (zc[i] - mz);
    sxx += (s[i] - ms) * (s[i] - ms);
  }
  EXPECT_NEAR(std::atan(sxy / sxx) * kDeg, 26.0, 0.1);
  const auto span = [](const std::vector<Vec3>& row) {
    double lo = 1e9, hi = -1e9;
    for (const auto& p : row) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
    return hi - lo;
  };
  EXPECT_NEAR(span(rows.rbegin()->second), d, 1e-6);  // the slice keeps its width
  EXPECT_NEAR(span(rows.begin()->second), d, 1e-6);
  // The chest's two plates stand on the furrow bottom over the chest and meet the board's row ends.
  for (const std::string part : {"chest_cutting_plate", "discharge_plate"}) {
    const dem::TriangleMesh plate = committed_mesh("in_situ_plough", part);
    double xmin = 1e9, xmax = -1e9, zmin = 1e9;
    for (const auto& v : plate.vertices) xmin = std::min(xmin, v.x()), xmax = std::max(xmax, v.x()), zmin = std::min(zmin, v.z());
    EXPECT_NEAR(x_front - xmax, 0.090, 1e-5) << part;
    EXPECT_NEAR(x_front - xmin, 0.390, 1e-5) << part;
    EXPECT_NEAR(zmin, 0.0, 1e-9) << part;
    for (const auto& nrm : plate.normals) EXPECT_LT(std::fabs(nrm.z()), 1e-9) << part << " is not vertical";
  }
}

std::vector<std::vector<uint32_t>> component_triangles(const dem::TriangleMesh& m, const std::vector<std::vector<uint32_t>>& sets) {
  std::vector<int> of(m.vertices.size());
  for (size_t k = 0; k < sets.size(); ++k)
    for (auto v : sets[k]) of[v] = static_cast<int>(k);
  std::vector<std::vector<uint32_t>> tris(sets.size());
  for (uint32_t t = 0; t < m.triangles.size(); ++t) tris[of[m.triangles[t][0]]].push_back(t);
  return tris;
}

double radius_about_y(const Vec3& p) { return std::hypot(p.x(), p.z()); }
double angle_about_y(const Vec3& p) { return std::atan2(-p.z(), p.x()); }  // grows with forward rotation

// The crushing roller: 35 teeth with tips on the 500 mm circle, one per 360/35 deg along one
// helix across the width, square section of the edge length, end faces cut at the tilt angle.
struct Tooth {
  double y, angle, tip, width, tilt;
};

// Each tooth of a mesh of square teeth on a shaft along y: where it sits, its tip radius, its width
// along y and the tilt of its end face against the radial direction.
std::vector<Tooth> measure_teeth(const dem::TriangleMesh& teeth) {
  const auto sets = connected_vertex_sets(teeth);
  const auto tris = component_triangles(teeth, sets);
  std::vector<Tooth> all;
  for (size_t k = 0; k < sets.size(); ++k) {
    Tooth t{0, 0, 0, 0, 0};
    Vec3 c = Vec3::Zero();
    double ylo = 1e9, yhi = -1e9;
    for (auto v : sets[k]) {
      const Vec3& p = teeth.vertices[v];
      c += p;
      t.tip = std::max(t.tip, radius_about_y(p));
      ylo = std::min(ylo, p.y());
      yhi = std::max(yhi, p.y());
    }
    c /= sets[k].size();
    t.y = c.y();
    t.angle = angle_about_y(c);
    t.width = yhi - ylo;
    const Vec3 radial = Vec3(c.x(), 0, c.z()).normalized();
    for (auto tri : tris[k])
      if (teeth.normals[tri].dot(radial) > 0.5) t.tilt = std::acos(teeth.normals[tri].dot(radial)) * kDeg;
    all.push_back(t);
  }
  return all;
}

TEST(Implements, CrushingRollerTeethMeasuredBack) {
  std::vector<Tooth> all = measure_teeth(committed_mesh("subsoiler_roller", "crushing_teeth"));
  ASSERT_EQ(all.size(), 35u);
  std::sort(all.begin(), all.end(), [](const Tooth& a, const Tooth& b) { return a.y < b.y; });
  for (size_t k = 0; k < all.size(); ++k) {
    EXPECT_NEAR(all[k].tip, 0.25, 2e-6);
    EXPECT_NEAR(all[k].width, 0.025, 2e-6);
    EXPECT_NEAR(all[k].tilt, 32.0, 0.1);
    if (k > 0) {
      EXPECT_NEAR(all[k].y - all[k - 1].y, 2.0 / 35, 1e-5);
      double step = std::remainder(all[k].angle - all[k - 1].angle, 2 * dem::kPi) * kDeg;
      EXPECT_NEAR(step, 360.0 / 35, 0.01) << "tooth " << k << " is off the single helix";
    }
  }
}

// Seed 001's single tooth: the roller's tooth alone, tip on the 500 mm circle, 25 mm square, end
// face at 32 deg.
TEST(Implements, SingleToothMeasuredBack) {
  const std::vector<Tooth> one = measure_teeth(committed_mesh("single_tooth", "crushing_tooth"));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].tip, 0.25, 2e-6);
  EXPECT_NEAR(one[0].width, 0.025, 2e-6);
  EXPECT_NEAR(one[0].tilt, 32.0, 0.1);
}

// The strip tiller: 24 blades in 4 strips of 300 mm with 300 mm gaps, on a 250 mm radius, with
// the phases of the chosen arrangement (worked out by hand below for 3 columns x Z = 2).
TEST(Implements, StripTillerBladesMeasuredBackForEachArrangement) {
  const std::map<std::string, std::vector<std::vector<double>>> phases{  // per strip (-y to +y), per column
      {"single_helix", {{120, 60, 0}, {120, 60, 0}, {0, 60, 120}, {0, 60, 120}}},
      {"double_helix", {{120, 0, 240}, {120, 0, 240}, {240, 0, 120}, {240, 0, 120}}},
      {"one_way_helix", {{0, 60, 120}, {180, 240, 300}, {0, 60, 120}, {180, 240, 300}}}};
  for (const auto& [arrangement, expected] : phases) {
    YAML::Node root = YAML::LoadFile(kRoot + "/config/implements/strip_tiller.yaml");
    root["strip_tiller"]["arrangement"] = arrangement;
    config::YamlReader r(root, "strip_tiller");
    r.text("kind");
    const Description d = generate_strip_tiller(r);
    const dem::TriangleMesh* blades = nullptr;
    for (const auto& m : d.meshes)
      if (m.file == "meshes/strip_tiller/rotor_blades.stl") blades = &m.mesh;
    ASSERT_NE(blades, nullptr);
    const auto sets = connected_vertex_sets(*blades);
    ASSERT_EQ(sets.size(), 24u) << arrangement;
    struct Blade { double y, angle, lo, hi; };
    std::vector<Blade> all;
    double tip = 0;
    for (const auto& set : sets) {
      Blade b{0, 0, 1e9, -1e9};
      Vec3 c = Vec3::Zero();
      for (auto v : set) {
        const Vec3& p = blades->vertices[v];
        c += p;
        b.lo = std::min(b.lo, p.y());
        b.hi = std::max(b.hi, p.y());
        tip = std::max(tip, radius_about_y(p));
      }
      c /= set.size();
      b.angle = angle_about_y(c);
      b.y = c.y();
      all.push_back(b);
    }
    EXPECT_NEAR(tip, 0.25, 5e-4);  // the tip radius (plate thickness adds up to 0.3 mm at a corner)
    std::sort(all.begin(), all.end(), [](const Blade& a, const Blade& b) { return a.y < b.y; });
    std::vector<double> strip_lo, strip_hi;
    for (int s = 0; s < 4; ++s) {
      double lo = 1e9, hi = -1e9;
      std::vector<double> strip_angles;
      for (int k = 0; k < 6; ++k) {
        lo = std::min(lo, all[6 * s + k].lo);
        hi = std::max(hi, all[6 * s + k].hi);
        strip_angles.push_back(all[6 * s + k].angle);
      }
      strip_lo.push_back(lo);
      strip_hi.push_back(hi);
      EXPECT_NEAR(hi - lo, 0.300, 1e-5) << arrangement << " strip " << s;
      // Phases relative to the strip's first blade of column 0, modulo the pair's 180 deg.
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 2; ++k) {
          const double measured = std::remainder(all[6 * s + 2 * c + k].angle - all[0].angle, dem::kPi) * kDeg;
          const double want = std::remainder((expected[s][c] - expected[0][0]) / kDeg, dem::kPi) * kDeg;
          EXPECT_NEAR(std::remainder((measured - want) / kDeg, dem::kPi) * kDeg, 0.0, 1.0)
              << arrangement << " strip " << s << " column " << c;
        }
      // Whatever the arrangement, a strip's six blades enter the soil 60 deg apart.
      std::sort(strip_angles.begin(), strip_angles.end(),
                [](double a, double b) { return std::fmod(a + 4 * dem::kPi, 2 * dem::kPi) < std::fmod(b + 4 * dem::kPi, 2 * dem::kPi); });
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(std::fabs(std::remainder(strip_angles[(k + 1) % 6] - strip_angles[k], 2 * dem::kPi)) * kDeg, 60.0, 1.0)
            << arrangement;
    }
    for (int s = 0; s + 1 < 4; ++s) EXPECT_NEAR(strip_lo[s + 1] - strip_hi[s], 0.300, 1e-5) << "gap " << s;
  }
}

// The cultivator's discs: diameter and concavity from the disc mesh, adjusting and dip angles
// and the working depth from the URDF's joint poses.
TEST(Implements, DiscGeometryMeasuredBack) {
  const dem::TriangleMesh disc = committed_mesh("disc_cultivator", "disc_1_left");
  EXPECT_NEAR(disc.upper().x() - disc.lower().x(), 0.46, 1e-6);
  EXPECT_NEAR(disc.upper().z() - disc.lower().z(), 0.46, 1e-6);
  EXPECT_NEAR(disc.upper().y() - disc.lower().y() - 0.004, 0.04, 1e-6);
  const Description d = generate_description(kRoot + "/config/implements/disc_cultivator.yaml");
  int discs = 0;
  for (const auto& j : d.robot.joints) {
    if (j.name.rfind("disc_", 0) != 0) continue;
    ++discs;
    const Eigen::Isometry3d pose = pose_xyz_rpy(j.xyz, j.rpy);
    const Vec3 axis = pose.linear() * Vec3::UnitY();
    EXPECT_NEAR(std::atan2(std::fabs(axis.x()), std::fabs(axis.y())) * kDeg, 52.0, 0.1) << j.name;
    EXPECT_NEAR(std::asin(axis.z()) * kDeg, 30.0, 0.1) << j.name;  // (180 - 120) / 2
    dem::TriangleMesh placed = disc;
    placed.transform(pose);
    EXPECT_NEAR(placed.lower().z(), -0.5, 1e-6) << j.name;  // the depth reference, 130 mm below the surface
  }
  EXPECT_EQ(discs, 10);
}

// The unit's three S-tines: the furrow tine on the unit's centre line, the ridge-side tines at
// side_tine_offset either side, each point its own depth below the soil surface the working depth is
// measured from (0.13 m above the disc's lowest point: hitch frame z -0.5 + 0.13).
TEST(Implements, DiscCultivatorTinePointsStandWhereTheirKeysPutThem) {
  YAML::Node root = YAML::LoadFile(kRoot + "/config/implements/disc_cultivator.yaml");
  root["disc_cultivator"]["tine_depth"] = 0.23;
  root["disc_cultivator"]["side_tine_offset"] = 0.2;
  root["disc_cultivator"]["side_tine_depth"] = 0.05;
  const fs::path tmp = fs::temp_directory_path() / ("tillage_tines_" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream f(tmp);
    f << root;
  }
  const Description d = generate_description(tmp.string());
  fs::remove(tmp);
  const dem::TriangleMesh* unit = nullptr;
  for (const auto& m : d.meshes)
    if (m.file == "meshes/disc_cultivator/unit_3.stl") unit = &m.mesh;
  ASSERT_NE(unit, nullptr);
  const double surface = -0.5 + 0.13;
  for (const auto& [y, depth] : std::vector<std::pair<double, double>>{{0.0, 0.23}, {0.2, 0.05}, {-0.2, 0.05}}) {
    double lowest = 1e9;
    int near = 0;
    for (const Vec3& v : unit->vertices)  // the tines stand ahead of the mouldboards (x > -0.5 m)
      if (v.x() > -0.5 && std::fabs(v.y() - y) <= 0.015 + 1e-9) {
        lowest = std::min(lowest, v.z());
        ++near;
      }
    EXPECT_GT(near, 0) << "no tine at y = " << y;
    EXPECT_NEAR(lowest, surface - depth, 1e-9) << "tine at y = " << y;
  }
}

TEST(Implements, ParametersOutOfThePapersRangesAreRefusedNamingKeyAndRange) {
  struct Case { std::string file, section, key; YAML::Node value; std::string must_say; };
  const std::vector<Case> cases{
      {"in_situ_plough", "plough", "width", YAML::Node(0.35), "[0.228, 0.312]"},
      {"in_situ_plough", "plough", "cutting_angle_deg", YAML::Node(".nan"), "cutting_angle_deg"},
      {"in_situ_plough", "plough", "wing_length", YAML::Node(0.29), "[0.5256, 0.6424]"},
      {"in_situ_plough", "plough", "share_angel_deg", YAML::Node(40), "share_angel_deg"},
      {"subsoiler_roller", "subsoiler_roller", "tooth_tilt_deg", YAML::Node(40), "[27, 37]"},
      {"subsoiler_roller", "subsoiler_roller", "roller_diameter", YAML::Node(-0.5), "roller_diameter"},
      {"strip_tiller", "strip_tiller", "arrangement", YAML::Node("triple_helix"), "double_helix"},
      {"strip_tiller", "strip_tiller", "rotor_radius", YAML::Node(-0.25), "[0.2, 0.3]"},
      {"disc_cultivator", "disc_cultivator", "adjusting_angle_deg", YAML::Node(70), "[20, 60]"},
      {"disc_cultivator", "disc_cultivator", "ridge_spacing", YAML::Node(1.2), "[0.7, 0.9]"},
      {"disc_cultivator", "disc_cultivator", "side_tine_depth", YAML::Node(0.01), "[0.03, 0.3]"},
      {"disc_cultivator", "disc_cultivator", "side_tine_offset", YAML::Node(0.45), "below half the ridge_spacing (0.45 m)"}};
  for (const auto& c : cases) {
    YAML::Node root = YAML::LoadFile(kRoot + "/config/implements/" + c.file + ".yaml");
    root[c.section][c.key] = c.value;
    const fs::path tmp = fs::temp_directory_path() / ("tillage_bad_" + std::to_string(::getpid()) + ".yaml");
    {
      std::ofstream f(tmp);
      f << root;
    }
    try {
      generate_description(tmp.string());
      ADD_FAILURE() << c.key << " = " << c.value << " accepted";
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(c.must_say), std::string::npos) << e.what();
    }
    fs::remove(tmp);
  }
}

// Mass properties: a plate and a tube against their closed forms, and a link's URDF inertial.
TEST(Implements, MassPropertiesMatchClosedForms) {
  const dem::TriangleMesh plate = dem::make_rectangle(0.4, 0.2, 4, 2);
  const MassProperties p = shell_mass(plate, 0.01, 7850.0);
  const double m = 7850.0 * 0.01 * 0.08;
  EXPECT_NEAR(p.mass, m, 1e-12);
  EXPECT_NEAR(p.inertia(0, 0), m * 0.2 * 0.2 / 12, 1e-12);  // thin plate about x: m b^2 / 12
  EXPECT_NEAR(p.inertia(1, 1), m * 0.4 * 0.4 / 12, 1e-12);
  EXPECT_NEAR(p.inertia(2, 2), m * (0.04 + 0.16) / 12, 1e-12);
  const MassProperties box = solid_mass(dem::make_box(Vec3(0.3, 0.2, 0.1)), 1000.0);
  EXPECT_NEAR(box.mass, 6.0, 1e-12);
  EXPECT_NEAR(box.inertia(2, 2), 6.0 * (0.09 + 0.04) / 12, 1e-12);
  const MassProperties tube = tube_mass(0.04, 0.03, 2.0, 7850.0);
  EXPECT_NEAR(tube.mass, 7850.0 * dem::kPi * (0.0016 - 0.0009) * 2.0, 1e-9);
  EXPECT_NEAR(tube.inertia(1, 1), 0.5 * tube.mass * 0.0025, 1e-12);
  MassProperties two = box;
  MassProperties moved = box;
  moved.centre = Vec3(1, 0, 0);
  two += moved;  // parallel axis: each 0.5 m from the joint centre
  EXPECT_NEAR(two.inertia(2, 2), 2 * (box.inertia(2, 2) + 6.0 * 0.25), 1e-12);
}

}  // namespace
}  // namespace tillage::implements
