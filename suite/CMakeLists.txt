# graspsim_suite: what a batch runs. Its arguments (scenario files, or suite files listing
# {scenario, seeds} entries) resolved into one validated list of scenarios with their seeds and
# the hashes of what each episode reads; seed sets; shards.
add_library(graspsim_suite inputs.cc seed_set.cc)
target_include_directories(graspsim_suite PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_suite PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_suite
  PUBLIC graspsim_scenario graspsim_common
  PRIVATE graspsim_robot_files yaml-cpp)
