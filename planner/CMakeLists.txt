# graspsim_planner: kinematics, IK, collision checking, OMPL, Cartesian paths, task stages.
add_library(graspsim_planner
  dls_ik.cc
)
target_include_directories(graspsim_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_planner PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_planner PUBLIC graspsim_sim graspsim_perception)
