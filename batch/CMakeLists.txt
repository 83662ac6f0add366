# graspsim_batch: `graspsim batch`, many episodes in child processes: inputs (scenarios and
# suites, seed sets), the scheduler with crash and timeout isolation, the resumable episodes
# log and the summary with Wilson intervals. Its workers are `graspsim worker` processes, so it needs
# nothing of the runner but its result.json.
find_package(OpenSSL REQUIRED)

# Provenance for summary.json: the version, and the commit the build was configured at.
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE GRASPSIM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GRASPSIM_GIT_COMMIT)
  set(GRASPSIM_GIT_COMMIT "unknown")
endif()

add_library(graspsim_batch batch.cc inputs.cc seed_set.cc stats.cc)
target_include_directories(graspsim_batch PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_batch PRIVATE ${GRASPSIM_WARNINGS})
target_compile_definitions(graspsim_batch PRIVATE GRASPSIM_VERSION="${PROJECT_VERSION}"
                           GRASPSIM_GIT_COMMIT="${GRASPSIM_GIT_COMMIT}")
target_link_libraries(graspsim_batch
  PUBLIC graspsim_sim
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp OpenSSL::Crypto mujoco::mujoco)
