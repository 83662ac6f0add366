# graspsim_planner: kinematics, IK, collision checking, OMPL, Cartesian paths, task stages.
add_library(graspsim_planner INTERFACE)
target_include_directories(graspsim_planner INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim_planner INTERFACE graspsim_sim graspsim_perception)
