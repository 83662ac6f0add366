# graspsim_results: what a batch's records say, and reading them back. summary.json with Wilson
# intervals, JUnit, the HTML report, baselines, `graspsim compare` and `graspsim merge` (shards as
# one batch). It reads records and writes files; it runs nothing.
# Provenance for summary.json: the commit the build was made from, taken at every build.
set(GRASPSIM_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(graspsim_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${GRASPSIM_GENERATED_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${GRASPSIM_GENERATED_DIR}/graspsim_git_commit.h
  COMMENT "graspsim git commit")

add_library(graspsim_results compare.cc merge.cc outputs.cc report.cc stats.cc summary.cc)
add_dependencies(graspsim_results graspsim_git_commit)
target_include_directories(graspsim_results PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${GRASPSIM_GENERATED_DIR})
target_compile_options(graspsim_results PRIVATE ${GRASPSIM_WARNINGS})
target_compile_definitions(graspsim_results PRIVATE GRASPSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(graspsim_results
  PUBLIC graspsim_suite nlohmann_json::nlohmann_json
  PRIVATE graspsim_common mujoco::mujoco)
