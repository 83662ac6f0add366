# graspsim_runner: the episode core that ties sim, perception and planner together: the look
# (look.cc: frames -> clouds -> the pipeline), the world model the planner is told (world_model:
# perception's or the truth), perception scored against the truth (perception_score), the task
# builder (scenario task section -> stage tree), the executor with its physical checks and the
# overload watch of the control layer, the judge, the payload check before running, and
# runEpisode (run_episode.cc). The command line (cli/) and the tests call it.
add_library(graspsim_runner episode.cc executor.cc extensions.cc judge.cc look.cc overload.cc payload_check.cc
  perception_score.cc plugin_observers.cc plugin_stages.cc run_episode.cc task_builder.cc world_model.cc)
target_include_directories(graspsim_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_runner PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_runner
  PUBLIC graspsim_sim graspsim_planner graspsim_perception graspsim_extensions nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)
