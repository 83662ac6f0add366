# graspsim_robot_files: reading a user's robot file into the MJCF the scene includes (MJCF with
# line numbers through tinyxml2, URDF converted through urdfdom) and `graspsim lint`.
# Robot MJCF files are read with their line numbers; tinyxml2's own CMake config.
find_package(tinyxml2 REQUIRED)
# `graspsim lint` reads mesh files to compare collision and visual geometry.
find_package(assimp REQUIRED)

add_library(graspsim_robot_files
  robot_file.cc
  robot_lint.cc
  urdf_lint.cc
  urdf_to_mjcf.cc
)
target_include_directories(graspsim_robot_files PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_robot_files PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_robot_files
  PUBLIC graspsim_scenario mujoco::mujoco
  PRIVATE graspsim_common tinyxml2::tinyxml2 assimp::assimp PkgConfig::URDFDOM)
