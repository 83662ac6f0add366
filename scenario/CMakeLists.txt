# graspsim_scenario: the scenario format (YAML -> a validated Scenario, custom stage trees
# against the stage catalogue), its draw for a seed (sample), object meshes and colours. Data,
# not simulation: MuJoCo only compiles a mesh object alone, to measure the convex hull it will
# collide as.
find_package(assimp REQUIRED)

add_library(graspsim_scenario
  object_mesh.cc
  parse_cameras.cc
  parse_objects.cc
  parse_robot.cc
  parse_task.cc
  perception_checks.cc
  sample.cc
  scenario.cc
  stage_catalogue.cc
  stage_parser.cc
  task.cc
)
target_include_directories(graspsim_scenario PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_compile_options(graspsim_scenario PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_scenario PUBLIC graspsim_common Eigen3::Eigen PRIVATE yaml-cpp assimp::assimp mujoco::mujoco)
