# graspsim_runner: the episode core that ties sim, perception and planner together. The
# perceived world (runner/perceived_world), the task builder (scenario task section -> stage
# tree), the executor with its physical checks, and the episode runners (perception + stage
# machine, and the oracle pick). The CLI (tools/) and the tests call it.
add_library(graspsim_runner episode.cc executor.cc judge.cc perceived_world.cc run_episode.cc task_builder.cc)
target_include_directories(graspsim_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_runner PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_runner
  PUBLIC graspsim_sim graspsim_planner graspsim_perception nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
