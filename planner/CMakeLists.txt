# graspsim_planner: kinematics, IK, collision checking, OMPL, Cartesian paths, task stages.
# urdfdom's CMake config in Debian 12 exports no usable targets: use its pkg-config file.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

add_library(graspsim_planner
  dls_ik.cc
  kinematics.cc
  robot_model.cc
  ur_ik.cc
)
target_include_directories(graspsim_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_planner PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_planner
  PUBLIC graspsim_sim graspsim_perception
  PRIVATE PkgConfig::URDFDOM)
