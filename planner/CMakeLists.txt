# graspsim_planner: kinematics, IK, collision checking, OMPL, Cartesian paths, task stages.
find_package(ompl 1.5 REQUIRED)

# graspsim_task: the stage machine's core (stages, containers, Task, introspection). It knows no
# robot, so it depends on nothing of ours and is tested with mock stages; graspsim_planner's
# robot stages build on it.
add_library(graspsim_task
  task/containers.cc
  task/report.cc
  task/stage.cc
  task/task.cc
)
target_include_directories(graspsim_task PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_task PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_task PUBLIC nlohmann_json::nlohmann_json)

add_library(graspsim_planner
  cartesian_path.cc
  collision_checker.cc
  arm_ik.cc
  dls_ik.cc
  kinematics.cc
  motion_planner.cc
  planning_scene.cc
  robot_model.cc
  stages/robot_stages.cc
  time_parameterization.cc
  ur_ik.cc
  valid_ik.cc
)
target_include_directories(graspsim_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_planner PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_planner
  PUBLIC graspsim_task graspsim_sim graspsim_perception
  PRIVATE PkgConfig::URDFDOM ${OMPL_LIBRARIES})
# OMPL's headers (and Boost's) are third-party: no -Werror on their warnings.
target_include_directories(graspsim_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
