# graspsim_sim: scenario -> MuJoCo model, world state, 1 kHz controller, OSMesa RGB-D camera.
# Depends on nothing else of ours.
find_package(OpenSSL REQUIRED)
# Robot MJCF files are read with their line numbers (sim/robot_file); tinyxml2's own CMake config.
find_package(tinyxml2 REQUIRED)
# `graspsim lint` reads mesh files to compare collision and visual geometry.
find_package(assimp REQUIRED)

add_library(graspsim_sim
  camera.cc
  checks.cc
  controller.cc
  mujoco_setup.cc
  object_mesh.cc
  robot_file.cc
  robot_lint.cc
  sample.cc
  scenario.cc
  scene.cc
  self_filter.cc
  sha256.cc
  stage_catalogue.cc
  trajectory.cc
  urdf_to_mjcf.cc
  yaml_diagnostics.cc
)
target_include_directories(graspsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_sim PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_sim
  PUBLIC mujoco::mujoco Eigen3::Eigen
  PRIVATE yaml-cpp PkgConfig::OSMESA OpenSSL::Crypto tinyxml2::tinyxml2 assimp::assimp PkgConfig::URDFDOM)
