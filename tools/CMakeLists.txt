# graspsim_runner: the episode runner that ties sim, perception and planner together, and the
# perceive command (perception on a cloud file or a rendered scenario, scored against the truth)
# and the plan command (motion-planning statistics in a scenario's scene).
add_library(graspsim_runner episode.cc executor.cc perceive.cc plan_command.cc task_builder.cc task_episode.cc)
target_include_directories(graspsim_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_runner PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_runner
  PUBLIC graspsim_sim graspsim_planner graspsim_perception nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(graspsim main.cc)
target_compile_options(graspsim PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim PRIVATE graspsim_runner CLI11::CLI11 fmt::fmt
  opencv_core opencv_imgproc opencv_imgcodecs)
