# graspsim_batch: `graspsim batch`, many episodes over worker processes with crash and timeout
# isolation, the resumable episodes log, Ctrl-C and SIGTERM. Its workers are `graspsim worker`
# processes that it speaks to in job lines (job_line.h), so it needs nothing of the runner but
# its result.json; what the records say is results/.
add_library(graspsim_batch batch.cc job_line.cc)
target_include_directories(graspsim_batch PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_batch PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_batch PUBLIC graspsim_results graspsim_suite nlohmann_json::nlohmann_json)
