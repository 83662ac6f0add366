# graspsim_planner: kinematics, IK, collision checking, OMPL, Cartesian paths, task stages.
find_package(ompl 1.5 REQUIRED)

add_library(graspsim_planner
  collision_checker.cc
  dls_ik.cc
  motion_planner.cc
  planning_scene.cc
)
target_include_directories(graspsim_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_planner PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_planner PUBLIC graspsim_sim graspsim_perception
  PRIVATE ${OMPL_LIBRARIES})
# OMPL's headers (and Boost's) are third-party: no -Werror on their warnings.
target_include_directories(graspsim_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
