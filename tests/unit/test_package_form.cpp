// The catkin package as ROS tools see it: catkin_ws/src/tillage_sim is a folder of links to the
// repository's top-level entries, all but the workspace itself. A link back to the root would
// put the workspace inside the package, and roslaunch and rosrun, which walk the package
// following links, would find each file at several depths and refuse it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path kView = TILLAGE_SOURCE_DIR;  // the package as catkin builds it

// What stays out of the package: the workspace, the run outputs, the developer's entry points.
const std::set<std::string> kRootOnly{"catkin_ws", "catkin_ws_sanitize", "results", "Makefile", "compile_commands.json"};

TEST(PackageForm, TheBuildSeesThePackageThroughTheView) {
  EXPECT_EQ(kView.filename(), "tillage_sim");
  EXPECT_EQ(kView.parent_path().filename(), "src");
  EXPECT_FALSE(fs::is_symlink(kView)) << kView << " must be a folder of links, not a link to the root";
}

TEST(PackageForm, EveryTopLevelEntryIsLinkedOrKeptOutOnPurpose) {
  const fs::path root = fs::canonical(kView / "package.xml").parent_path();
  for (const auto& e : fs::directory_iterator(root)) {
    const std::string name = e.path().filename().string();
    if (name[0] == '.' || kRootOnly.count(name)) {
      EXPECT_FALSE(fs::exists(fs::symlink_status(kView / name))) << name << " is kept out of the package";
      continue;
    }
    ASSERT_TRUE(fs::is_symlink(kView / name)) << "catkin_ws/src/tillage_sim/" << name << " is missing: link it "
                                              << "(ln -s ../../../" << name << ") or add it to kRootOnly";
    EXPECT_EQ(fs::canonical(kView / name), fs::canonical(e.path())) << name;
  }
}

TEST(PackageForm, NoPathInsideThePackageLeadsBackToTheWorkspace) {
  const fs::path workspace = fs::canonical(kView.parent_path().parent_path());
  for (auto it = fs::recursive_directory_iterator(kView, fs::directory_options::follow_directory_symlink);
       it != fs::recursive_directory_iterator(); ++it) {
    if (!it->is_directory()) continue;
    const fs::path real = fs::canonical(it->path());
    ASSERT_NE(real, workspace) << it->path() << " leads back into the workspace";
    ASSERT_LT(it.depth(), 16) << it->path() << ": the package walks too deep (a link loop?)";
  }
}

// The layers of src/, lowest first (DEVELOPERS.md: dem <- config <- machine, metrics, doe <- scene
// <- implements, nodes, tools): a file may include its own subsystem and any lower layer, never a
// higher one nor another subsystem of its own layer. Of the top three, the tools (the implement
// generator) stand on the implements.
const std::map<std::string, int> kLayer{{"dem", 0},   {"config", 1},     {"machine", 2}, {"metrics", 2}, {"doe", 2},
                                        {"scene", 3}, {"implements", 4}, {"nodes", 5},   {"tools", 5}};

TEST(PackageForm, IncludesRunDownTheLayers) {
  const std::regex include_line(R"(^\s*#\s*include\s*"([a-z_]+)/)");
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(kView / "src")) {
    if (!e.is_regular_file()) continue;
    const std::string from = fs::relative(e.path(), kView / "src").begin()->string();
    ASSERT_TRUE(kLayer.count(from)) << "src/" << from << " is in no layer: add it to kLayer";
    ++files;
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, include_line) || m[1] == from) continue;
      ASSERT_TRUE(kLayer.count(m[1])) << e.path() << ": " << line;
      EXPECT_LT(kLayer.at(m[1]), kLayer.at(from)) << e.path() << " (" << from << ") includes " << m[1] << ": " << line;
    }
  }
  EXPECT_GT(files, 100);  // the walk reached the sources
}

}  // namespace
