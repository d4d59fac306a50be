// Tool meshes from an implement URDF's collision elements.
#include <gtest/gtest.h>

#include "dem/types.h"
#include "machine/urdf_collision.h"

namespace tillage::machine {
namespace {

const std::string kRoot = TILLAGE_SOURCE_DIR;
const std::string kDir = kRoot + "/tests/unit/fixtures/urdf/";

TEST(UrdfCollision, BoxAndPackageMeshArePlacedByTheirOrigins) {
  const auto links = load_urdf_collisions(kDir + "two_tools.urdf", "tillage_sim", kRoot);
  ASSERT_EQ(links.size(), 2u);  // the frame has no collision geometry
  for (const auto& l : links) {
    if (l.link == "blade") {
      EXPECT_NEAR(l.mesh.upper().y() - l.mesh.lower().y(), 0.3, 1e-12);
      EXPECT_NEAR(l.mesh.lower().z(), -0.05 - 0.075, 1e-12);
      EXPECT_NEAR(l.mesh.upper().z(), -0.05 + 0.075, 1e-12);
    } else {
      ASSERT_EQ(l.link, "share");
      EXPECT_EQ(l.mesh.triangles.size(), 2u);
      // 0.2 x 0.1 plate, y scaled by 2, pitched 0.5 rad about y: area 0.04 m2, width 0.2 m.
      EXPECT_NEAR(l.mesh.area(), 0.04, 1e-9);
      EXPECT_NEAR(l.mesh.upper().y() - l.mesh.lower().y(), 0.2, 1e-9);
      EXPECT_NEAR(l.mesh.upper().z() - l.mesh.lower().z(), 0.2 * std::sin(0.5), 1e-9);
    }
  }
}

TEST(UrdfCollision, BadFilesAreRefusedNamingTheFile) {
  for (const char* f : {"fail_malformed.urdf", "fail_missing_mesh.urdf", "no_such.urdf"}) {
    try {
      load_urdf_collisions(kDir + f, "tillage_sim", kRoot);
      ADD_FAILURE() << f << " accepted";
    } catch (const dem::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(f == std::string("fail_missing_mesh.urdf") ? "does_not_exist.stl" : f),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace tillage::machine
