# graspsim_sim: a scene instance -> MuJoCo model (the robot file included), world state, 1 kHz
# controller, trajectories, physical checks, OSMesa RGB-D camera and its self filter.
add_library(graspsim_sim
  camera.cc
  checks.cc
  controller.cc
  mujoco_setup.cc
  scene.cc
  self_filter.cc
  trajectory.cc
)
target_include_directories(graspsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_sim PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_sim
  PUBLIC graspsim_scenario graspsim_common mujoco::mujoco Eigen3::Eigen
  PRIVATE graspsim_robot_files PkgConfig::OSMESA)
