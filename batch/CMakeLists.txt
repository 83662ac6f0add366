# graspsim_batch: `graspsim batch`, many episodes in child processes: inputs (scenarios and
# suites, seed sets), the scheduler with crash and timeout isolation, the resumable episodes
# log, the summary with Wilson intervals, JUnit and the HTML report. Its workers are
# `graspsim worker` processes, so it needs nothing of the runner but its result.json.
# Provenance for summary.json: the commit the build was made from, taken at every build.
set(GRASPSIM_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(graspsim_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${GRASPSIM_GENERATED_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${GRASPSIM_GENERATED_DIR}/graspsim_git_commit.h
  COMMENT "graspsim git commit")

add_library(graspsim_batch batch.cc compare.cc inputs.cc job_line.cc merge.cc report.cc seed_set.cc stats.cc summary.cc)
add_dependencies(graspsim_batch graspsim_git_commit)
target_include_directories(graspsim_batch PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${GRASPSIM_GENERATED_DIR})
target_compile_options(graspsim_batch PRIVATE ${GRASPSIM_WARNINGS})
target_compile_definitions(graspsim_batch PRIVATE GRASPSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(graspsim_batch
  PUBLIC graspsim_scenario graspsim_common nlohmann_json::nlohmann_json
  PRIVATE graspsim_robot_files
  PRIVATE yaml-cpp mujoco::mujoco)
