# graspsim_cli: the `graspsim` subcommands over the episode core (runner/): `perceive` (perception
# on a cloud file or a rendered scenario, scored against the truth, with its overlay image) and
# `plan` (motion-planning statistics in a scenario's scene), `batch` (batch/), `replay`
# (record/); main.cc parses
# the command line.
add_library(graspsim_cli batch_command.cc overlay.cc perceive.cc plan_command.cc replay_command.cc)
target_include_directories(graspsim_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_cli PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_cli
  PUBLIC graspsim_runner graspsim_batch graspsim_record
  PRIVATE fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(graspsim main.cc)
target_compile_options(graspsim PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim PRIVATE graspsim_cli CLI11::CLI11 fmt::fmt
  opencv_core opencv_imgproc opencv_imgcodecs)
