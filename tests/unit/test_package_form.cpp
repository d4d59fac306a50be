// The catkin package as ROS tools see it: catkin_ws/src/tillage_sim is a folder of links to the
// repository's top-level entries, all but the workspace itself. A link back to the root would
// put the workspace inside the package, and roslaunch and rosrun, which walk the package
// following links, would find each file at several depths and refuse it.
#include <gtest/gtest.h>

#include <filesystem>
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

}  // namespace
