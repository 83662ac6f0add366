# libFuzzer targets (the `fuzz` preset, clang): the PCD and PLY readers, the scenario parser,
# the recording reader and the robot-file lint, each on arbitrary bytes, under ASan and UBSan. tools/fuzz runs them on seeds from
# tests/corpus and the bundled files.
foreach(target pcd_fuzz ply_fuzz scenario_fuzz recording_fuzz lint_fuzz)
  add_executable(${target} ${target}.cc)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${GRASPSIM_WARNINGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(pcd_fuzz PRIVATE graspsim_perception)
target_link_libraries(ply_fuzz PRIVATE graspsim_perception)
target_link_libraries(scenario_fuzz PRIVATE graspsim_scenario)
target_link_libraries(recording_fuzz PRIVATE graspsim_recording)
target_link_libraries(lint_fuzz PRIVATE graspsim_robot_files)
