cmake_minimum_required(VERSION 3.16)
project(tillage_sim CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# make sanitize: AddressSanitizer and UndefinedBehaviorSanitizer, any undefined behaviour fatal.
set(CMAKE_CXX_FLAGS_SANITIZE "-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined")
set(TILLAGE_WARNINGS -Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp rosgraph_msgs std_msgs geometry_msgs sensor_msgs diagnostic_msgs tf2 tf2_ros tf2_eigen)
find_package(Eigen3 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# ParaView output only (tillage_run --vtk and its test): the XML readers and writers.
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOXMLParser)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

# Debian's rosbash keeps roscd, rosls and rosed in its bash completion file, which bash loads only on a
# tab; the hook sources it with the workspace, so `roscd tillage_sim` works as in any ROS install.
catkin_add_env_hooks(20.rosbash SHELLS bash DIRECTORY ${PROJECT_SOURCE_DIR}/tools/env-hooks)

catkin_package(
  INCLUDE_DIRS src
  LIBRARIES tillage_dem_base tillage_config tillage_dem tillage_machine tillage_implements tillage_doe_core tillage_scene
  CATKIN_DEPENDS roscpp rosgraph_msgs std_msgs geometry_msgs sensor_msgs diagnostic_msgs tf2 tf2_ros tf2_eigen
  DEPENDS EIGEN3
)

# ---------------------------------------------------------------- ROS-free core libraries
# The core knows nothing of roscpp: it links Eigen, Bullet, urdfdom, yaml-cpp and OpenMP only.
# What every layer may use without the DEM's physics: the error classes and range check, atomic
# file writes.
add_library(tillage_dem_base src/dem/types.cpp src/dem/atomic_file.cpp)
target_include_directories(tillage_dem_base PUBLIC ${PROJECT_SOURCE_DIR}/src ${EIGEN3_INCLUDE_DIR})
target_compile_options(tillage_dem_base PRIVATE ${TILLAGE_WARNINGS})

add_library(tillage_dem
  src/dem/material.cpp
  src/dem/particles.cpp
  src/dem/clumps.cpp
  src/dem/neighbor_list.cpp
  src/dem/force_buffers.cpp
  src/dem/contact_registry.cpp
  src/dem/pair_force.cpp
  src/dem/walls.cpp
  src/dem/bonds.cpp
  src/dem/time_step.cpp
  src/dem/stability_guard.cpp
  src/dem/stability_cases.cpp
  src/dem/simulation.cpp
  src/dem/mesh.cpp
  src/dem/tool.cpp
  src/dem/triangle_query.cpp
  src/dem/tool_contact.cpp
  src/dem/binary_io.cpp
  src/dem/state_archive.cpp
  src/dem/simulation_state.cpp
  src/dem/bed_file.cpp
)
# The bond loop's square roots and divisions over a block of bonds in vector registers: their
# values are those of the scalar operations (no reassociation); errno and traps are not needed.
set_source_files_properties(src/dem/bonds.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
target_include_directories(tillage_dem PUBLIC ${PROJECT_SOURCE_DIR}/src ${EIGEN3_INCLUDE_DIR})
target_link_libraries(tillage_dem PUBLIC tillage_dem_base OpenMP::OpenMP_CXX PkgConfig::BULLET)
target_compile_options(tillage_dem PRIVATE ${TILLAGE_WARNINGS})

# The configuration layer under every loader (scenarios, implements, tractor, designs): strict YAML
# access and the one override rule (profiles, --set, design factors).
add_library(tillage_config src/config/yaml_reader.cpp src/config/overrides.cpp)
target_include_directories(tillage_config PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tillage_config PUBLIC tillage_dem_base yaml-cpp)
target_compile_options(tillage_config PRIVATE ${TILLAGE_WARNINGS})

add_library(tillage_machine
  src/machine/urdf_collision.cpp
  src/machine/hitch.cpp
  src/machine/tractor.cpp
  src/machine/tractor_config.cpp
  src/machine/implement_pose.cpp
  src/machine/urdf_check.cpp
  src/machine/machine_kinematics.cpp
  src/machine/lockstep_draft.cpp
)
target_include_directories(tillage_machine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tillage_machine PUBLIC tillage_dem tillage_config PkgConfig::URDFDOM)
target_compile_options(tillage_machine PRIVATE ${TILLAGE_WARNINGS})

# Implement and tractor descriptions (URDF + STL) generated from design parameters.
add_library(tillage_implements
  src/implements/shapes.cpp
  src/implements/urdf_writer.cpp
  src/implements/description.cpp
  src/implements/in_situ_plough.cpp
  src/implements/subsoiler_roller.cpp
  src/implements/single_tooth.cpp
  src/implements/strip_tiller.cpp
  src/implements/disc_cultivator.cpp
  src/implements/tractor_description.cpp
)
target_include_directories(tillage_implements PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tillage_implements PUBLIC tillage_machine tillage_config)
target_compile_options(tillage_implements PRIVATE ${TILLAGE_WARNINGS})

add_library(tillage_doe_core
  src/doe/design.cpp
  src/doe/model.cpp
  src/doe/optimize.cpp
  src/doe/doe_io.cpp
  src/doe/launch.cpp
)
target_include_directories(tillage_doe_core PUBLIC ${PROJECT_SOURCE_DIR}/src ${EIGEN3_INCLUDE_DIR})
target_link_libraries(tillage_doe_core PUBLIC tillage_config nlohmann_json::nlohmann_json)
target_compile_options(tillage_doe_core PRIVATE ${TILLAGE_WARNINGS})

add_library(tillage_scene
  src/scene/scenario.cpp
  src/scene/scene_builder.cpp
  src/scene/runner.cpp
  src/scene/bed_preparation.cpp
  src/scene/tillage_pass.cpp
  src/scene/repose_rig.cpp
  src/scene/run_figures.cpp
  src/scene/memory_estimate.cpp
  src/metrics/bed_metrics.cpp
  src/metrics/repose.cpp
  src/metrics/tillage_metrics.cpp
  src/metrics/strip_walls.cpp
  src/metrics/clods.cpp
  src/metrics/field_rows.cpp
  src/metrics/online_loads.cpp
  src/metrics/soil_state.cpp
)
target_include_directories(tillage_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tillage_scene PUBLIC tillage_dem tillage_machine tillage_config tillage_doe_core nlohmann_json::nlohmann_json)
target_compile_options(tillage_scene PRIVATE ${TILLAGE_WARNINGS})
# The pictures of a run are drawn by tools/plot_run.py with the python3 that has matplotlib.
target_compile_definitions(tillage_scene PRIVATE TILLAGE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot_run.py"
  TILLAGE_PYTHON="${PYTHON_EXECUTABLE}")

# ParaView/VTK output of a run, apart from tillage_scene so that only what writes it links VTK.
add_library(tillage_vtk src/scene/vtk_output.cpp)
target_include_directories(tillage_vtk PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tillage_vtk PUBLIC tillage_scene PRIVATE ${VTK_LIBRARIES})
target_compile_options(tillage_vtk PRIVATE ${TILLAGE_WARNINGS})

# ---------------------------------------------------------------- command-line tools (ROS-free)
# Their shared command-line conventions (CLI11): --help, the one error style, the exit codes.
add_library(tillage_cli src/tools/cli.cpp)
target_include_directories(tillage_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(tillage_cli PUBLIC tillage_dem_base CLI11::CLI11)
target_compile_options(tillage_cli PRIVATE ${TILLAGE_WARNINGS})

add_executable(tillage_run src/tools/tillage_run.cpp)
target_link_libraries(tillage_run tillage_scene tillage_vtk tillage_cli)
target_compile_options(tillage_run PRIVATE ${TILLAGE_WARNINGS})

add_executable(tillage_stability src/tools/tillage_stability.cpp)
target_link_libraries(tillage_stability tillage_dem tillage_cli)
target_compile_options(tillage_stability PRIVATE ${TILLAGE_WARNINGS})

add_executable(tillage_doe src/tools/tillage_doe.cpp)
target_link_libraries(tillage_doe tillage_doe_core tillage_scene tillage_cli)
target_compile_options(tillage_doe PRIVATE ${TILLAGE_WARNINGS})

add_executable(tillage_implement_gen src/tools/tillage_implement_gen.cpp)
target_link_libraries(tillage_implement_gen tillage_implements tillage_cli)
target_compile_options(tillage_implement_gen PRIVATE ${TILLAGE_WARNINGS})

add_executable(tillage_bench src/tools/tillage_bench.cpp)
target_link_libraries(tillage_bench tillage_scene tillage_cli)
target_compile_options(tillage_bench PRIVATE ${TILLAGE_WARNINGS})

# ---------------------------------------------------------------- ROS nodes (only these link roscpp)
# Message conversions at the edge (tf2_eigen style), shared by the nodes.
add_library(tillage_ros_conversions src/nodes/ros_conversions.cpp src/nodes/handshakes.cpp)
target_include_directories(tillage_ros_conversions SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(tillage_ros_conversions PUBLIC tillage_scene ${catkin_LIBRARIES})
target_compile_options(tillage_ros_conversions PRIVATE ${TILLAGE_WARNINGS})

add_executable(soil_dem_node src/nodes/soil_dem_node.cpp)
target_include_directories(soil_dem_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(soil_dem_node tillage_ros_conversions)
target_compile_options(soil_dem_node PRIVATE ${TILLAGE_WARNINGS})

add_executable(tractor_hitch_node src/nodes/tractor_hitch_node.cpp)
target_include_directories(tractor_hitch_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(tractor_hitch_node tillage_ros_conversions)
target_compile_options(tractor_hitch_node PRIVATE ${TILLAGE_WARNINGS})

add_executable(soil_state_node src/nodes/soil_state_node.cpp)
target_include_directories(soil_state_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(soil_state_node tillage_scene ${catkin_LIBRARIES})
target_compile_options(soil_state_node PRIVATE ${TILLAGE_WARNINGS})

add_executable(metrics_node src/nodes/metrics_node.cpp)
target_include_directories(metrics_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(metrics_node tillage_scene ${catkin_LIBRARIES})
target_compile_options(metrics_node PRIVATE ${TILLAGE_WARNINGS})

# ---------------------------------------------------------------- install
install(TARGETS tillage_cli tillage_vtk tillage_ros_conversions tillage_dem_base tillage_config tillage_dem tillage_machine tillage_implements tillage_doe_core tillage_scene
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS tillage_run tillage_bench tillage_stability tillage_doe tillage_implement_gen soil_dem_node tractor_hitch_node
  soil_state_node metrics_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY src/dem src/config src/machine src/implements src/doe src/scene src/metrics DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY launch config urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---------------------------------------------------------------- tests
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  set(UNIT_TESTS
    test_contact_normal
    test_contact_tangential
    test_cohesion_bonds
    test_cohesion_sjkr
    test_friction_rolling
    test_clumps
    test_time_step_guard
    test_settled_bed
    test_determinism
    test_scenario
    test_config
    test_doe
    test_doe_launch
    test_tools
    test_bed
    test_periodic
    test_urdf_collision
    test_repose_metric
    test_hitch
    test_tractor
    test_implements
    test_tractor_hitch
    test_tillage_metrics
    test_tillage_pass
    test_field_metrics
    test_package_form
    test_run_figures
    test_checkpoint
    test_atomic_file
    test_online_metrics
    test_fuzz_loaders
  )
  foreach(t ${UNIT_TESTS})
    catkin_add_gtest(${t} tests/unit/${t}.cpp)
    target_link_libraries(${t} tillage_scene tillage_doe_core tillage_implements ${GTEST_MAIN_LIBRARIES})
    target_compile_options(${t} PRIVATE ${TILLAGE_WARNINGS})
    target_compile_definitions(${t} PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()

  catkin_add_gtest(test_doe_cli tests/unit/test_doe_cli.cpp)
  target_link_libraries(test_doe_cli nlohmann_json::nlohmann_json yaml-cpp ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_doe_cli PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_DOE_BIN="$<TARGET_FILE:tillage_doe>")
  add_dependencies(test_doe_cli tillage_doe tillage_run)

  # The command lines of every tool, run as a user runs them, and docs/cli.md against their --help.
  catkin_add_gtest(test_cli tests/unit/test_cli.cpp)
  target_link_libraries(test_cli ${GTEST_MAIN_LIBRARIES})
  target_compile_options(test_cli PRIVATE ${TILLAGE_WARNINGS})
  target_compile_definitions(test_cli PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_BIN_DIR="$<TARGET_FILE_DIR:tillage_run>")
  add_dependencies(test_cli tillage_run tillage_doe tillage_bench tillage_implement_gen tillage_stability)

  # ParaView output read back with VTK's readers: a hand-built scene and a tillage_run --vtk series.
  catkin_add_gtest(test_vtk_output tests/unit/test_vtk_output.cpp)
  target_link_libraries(test_vtk_output tillage_vtk tillage_scene ${VTK_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  target_compile_options(test_vtk_output PRIVATE ${TILLAGE_WARNINGS})
  target_compile_definitions(test_vtk_output PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_RUN_BIN="$<TARGET_FILE:tillage_run>")
  add_dependencies(test_vtk_output tillage_run)

  # config/rviz/tillage.rviz against what the nodes publish (rviz itself is optional).
  catkin_add_gtest(test_rviz_config tests/unit/test_rviz_config.cpp)
  target_include_directories(test_rviz_config SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_rviz_config tillage_ros_conversions yaml-cpp ${GTEST_MAIN_LIBRARIES})
  target_compile_options(test_rviz_config PRIVATE ${TILLAGE_WARNINGS})
  target_compile_definitions(test_rviz_config PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # The README and the docs pages: the README's length and scenario excerpt, every link.
  catkin_add_gtest(test_docs tests/unit/test_docs.cpp)
  target_link_libraries(test_docs yaml-cpp ${GTEST_MAIN_LIBRARIES})
  target_compile_options(test_docs PRIVATE ${TILLAGE_WARNINGS})
  target_compile_definitions(test_docs PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  catkin_add_gtest(test_accuracy_slice tests/unit/test_accuracy_slice.cpp)
  target_link_libraries(test_accuracy_slice nlohmann_json::nlohmann_json ${GTEST_MAIN_LIBRARIES})
  target_compile_definitions(test_accuracy_slice PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_RUN_BIN="$<TARGET_FILE:tillage_run>")
  add_dependencies(test_accuracy_slice tillage_run)

  catkin_add_gtest(test_memory_estimate tests/unit/test_memory_estimate.cpp)
  target_link_libraries(test_memory_estimate tillage_scene ${GTEST_MAIN_LIBRARIES})
  target_compile_options(test_memory_estimate PRIVATE ${TILLAGE_WARNINGS})
  target_compile_definitions(test_memory_estimate PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_RUN_BIN="$<TARGET_FILE:tillage_run>")
  add_dependencies(test_memory_estimate tillage_run)

  catkin_add_gtest(test_checkpoint_cli tests/unit/test_checkpoint_cli.cpp)
  target_link_libraries(test_checkpoint_cli nlohmann_json::nlohmann_json ${GTEST_MAIN_LIBRARIES})
  target_include_directories(test_checkpoint_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(test_checkpoint_cli PRIVATE ${TILLAGE_WARNINGS})
  target_compile_definitions(test_checkpoint_cli PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_RUN_BIN="$<TARGET_FILE:tillage_run>")
  add_dependencies(test_checkpoint_cli tillage_run)

  catkin_add_gtest(test_reports tests/unit/test_reports.cpp)
  target_link_libraries(test_reports ${GTEST_MAIN_LIBRARIES})
  # The tools' Python resolves cases through this build's loaders (make sanitize's has its own).
  target_compile_definitions(test_reports PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_BIN_DIR="$<TARGET_FILE_DIR:tillage_run>")
  add_dependencies(test_reports tillage_run tillage_doe tillage_implement_gen)

  add_rostest_gtest(test_soil_dem_node tests/ros/soil_dem_node.test tests/ros/test_soil_dem_node.cpp)
  target_include_directories(test_soil_dem_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_soil_dem_node ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(test_soil_dem_node soil_dem_node)

  add_rostest_gtest(test_tractor_hitch_node tests/ros/tractor_hitch_node.test tests/ros/test_tractor_hitch_node.cpp)
  target_include_directories(test_tractor_hitch_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_tractor_hitch_node ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(test_tractor_hitch_node tractor_hitch_node)

  add_rostest_gtest(test_tillage_lockstep tests/ros/tillage_lockstep.test tests/ros/test_tillage_lockstep.cpp)
  target_include_directories(test_tillage_lockstep SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_include_directories(test_tillage_lockstep PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(test_tillage_lockstep nlohmann_json::nlohmann_json ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(test_tillage_lockstep PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_RUN_BIN="$<TARGET_FILE:tillage_run>")
  add_dependencies(test_tillage_lockstep soil_dem_node tractor_hitch_node soil_state_node metrics_node tillage_run)

  add_rostest_gtest(test_dead_machine tests/ros/dead_machine.test tests/ros/test_dead_machine.cpp)
  target_include_directories(test_dead_machine SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_dead_machine ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(test_dead_machine PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_dead_machine soil_dem_node tractor_hitch_node soil_state_node metrics_node)

  add_rostest_gtest(test_draft_control tests/ros/draft_control.test tests/ros/test_draft_control.cpp)
  target_include_directories(test_draft_control SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_draft_control ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(test_draft_control PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_RUN_BIN="$<TARGET_FILE:tillage_run>")
  add_dependencies(test_draft_control soil_dem_node tractor_hitch_node soil_state_node metrics_node tillage_run)

  add_rostest_gtest(test_bad_scenario tests/ros/bad_scenario.test tests/ros/test_bad_scenario.cpp)
  target_include_directories(test_bad_scenario SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_bad_scenario ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(test_bad_scenario PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_bad_scenario soil_dem_node tractor_hitch_node soil_state_node metrics_node)

  # A scenario launched as ROS users launch one: by package and file name.
  add_rostest_gtest(test_package_launch tests/ros/package_launch.test tests/ros/test_package_launch.cpp)
  target_include_directories(test_package_launch SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_package_launch tillage_scene ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(test_package_launch PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_package_launch soil_dem_node tractor_hitch_node soil_state_node metrics_node)

  # Every scenario through the node set at its ci profile: one test program, one small .test
  # (and its expectations YAML) per scenario, all including tests/ros/scenario_run.launch.
  add_rostest_gtest(test_scenario_run tests/ros/scenarios/in_situ_plough.test tests/ros/test_scenario_run.cpp)
  target_include_directories(test_scenario_run SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_include_directories(test_scenario_run PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(test_scenario_run nlohmann_json::nlohmann_json ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(test_scenario_run PRIVATE TILLAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TILLAGE_RUN_BIN="$<TARGET_FILE:tillage_run>")
  add_dependencies(test_scenario_run soil_dem_node tractor_hitch_node soil_state_node metrics_node tillage_run)
  foreach(s subsoiler_roller single_tooth_crushing strip_tiller strip_rotor disc_cultivator angle_of_repose)
    add_rostest(tests/ros/scenarios/${s}.test DEPENDENCIES test_scenario_run)
  endforeach()

  # The gtest programs that need no master: what make sanitize builds and runs.
  add_custom_target(unit_tests)
  add_dependencies(unit_tests ${UNIT_TESTS} test_doe_cli test_accuracy_slice test_reports test_memory_estimate test_checkpoint_cli)
endif()
