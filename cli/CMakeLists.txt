# graspsim_cli: the `graspsim` program's subcommands, one file each (<name>_command.cc: its
# options and its run) over the episode core (runner/), batches and results (batch/), recordings
# (record/) and robot files (robot_files/); errors.h turns bad input into exit code 2; overlay.cc
# draws perception's findings on a capture. main.cc parses the command line and dispatches.
add_library(graspsim_cli
  batch_command.cc
  compare_command.cc
  lint_command.cc
  merge_command.cc
  overlay.cc
  perceive_command.cc
  plan_command.cc
  replay_command.cc
  run_command.cc
  worker_command.cc
)
target_include_directories(graspsim_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_cli PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_cli
  PUBLIC graspsim_runner graspsim_batch graspsim_record graspsim_robot_files CLI11::CLI11
  PRIVATE fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)

add_executable(graspsim main.cc)
target_compile_options(graspsim PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim PRIVATE graspsim_cli CLI11::CLI11)
