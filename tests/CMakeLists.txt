include(GoogleTest)

# Our test main: fails a test on any MuJoCo warning it did not announce.
add_library(graspsim_test_main STATIC test_main.cc)
target_compile_options(graspsim_test_main PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_test_main PUBLIC GTest::gtest mujoco::mujoco)
target_include_directories(graspsim_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# Sanitized builds: third-party leaks that are not ours (tests/lsan.supp); programs that tests
# run inherit the setting.
if(GRASPSIM_SANITIZE)
  set(GRASPSIM_TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

# The tests CI also runs under the asan-ubsan preset (tools/sanitize): label `sanitize`, built
# by the target sanitize_tests. They cover what reads files and what runs threads; an ASan
# build of everything takes longer than CI may.
add_custom_target(sanitize_tests)

# graspsim_add_test(NAME src.cc... LIBS lib... [SANITIZE]): one GoogleTest binary, its tests
# discovered by ctest. Tests run from the source root so that scenarios/ and models/ resolve.
function(graspsim_add_test name)
  cmake_parse_arguments(ARG "SANITIZE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${GRASPSIM_WARNINGS})
  target_compile_definitions(${name} PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} graspsim_test_main)
  # An empty value would vanish from the list and shift the property names: add only set ones.
  set(properties TIMEOUT 600)
  if(GRASPSIM_TEST_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${GRASPSIM_TEST_ENVIRONMENT}")
  endif()
  if(ARG_SANITIZE)
    list(APPEND properties LABELS sanitize)
    add_dependencies(sanitize_tests ${name})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# For tests that run the built program: GRASPSIM_BINARY is its path, and it is built first.
function(graspsim_runs_cli name)
  add_dependencies(${name} graspsim)
  target_compile_definitions(${name} PRIVATE GRASPSIM_BINARY="$<TARGET_FILE:graspsim>")
endfunction()

graspsim_add_test(common_yaml_diagnostics_test SOURCES common/yaml_diagnostics_test.cc LIBS graspsim_common SANITIZE)
graspsim_add_test(common_json_reader_test SOURCES common/json_reader_test.cc LIBS graspsim_common SANITIZE)
graspsim_add_test(scenario_colour_test SOURCES scenario/colour_test.cc LIBS graspsim_scenario SANITIZE)
graspsim_add_test(scenario_object_mesh_test SOURCES scenario/object_mesh_test.cc LIBS graspsim_scenario graspsim_sim SANITIZE)
graspsim_add_test(scenario_test SOURCES scenario/scenario_test.cc LIBS graspsim_scenario graspsim_sim SANITIZE)
graspsim_add_test(scenario_stage_catalogue_test SOURCES scenario/stage_catalogue_test.cc
  LIBS graspsim_scenario SANITIZE)
graspsim_add_test(scenario_sample_test SOURCES scenario/sample_test.cc LIBS graspsim_scenario SANITIZE)
graspsim_add_test(sim_scene_test SOURCES sim/scene_test.cc LIBS graspsim_sim SANITIZE)
graspsim_add_test(robot_files_robot_file_test SOURCES robot_files/robot_file_test.cc LIBS graspsim_robot_files graspsim_sim SANITIZE)
graspsim_add_test(robot_files_robot_lint_test SOURCES robot_files/robot_lint_test.cc LIBS graspsim_robot_files SANITIZE)
graspsim_add_test(robot_files_urdf_to_mjcf_test SOURCES robot_files/urdf_to_mjcf_test.cc
  LIBS graspsim_robot_files SANITIZE)
graspsim_add_test(sim_controller_test SOURCES sim/controller_test.cc LIBS graspsim_sim)
graspsim_add_test(sim_camera_test SOURCES sim/camera_test.cc LIBS graspsim_sim graspsim_perception SANITIZE)
graspsim_add_test(perception_cloud_test SOURCES perception/cloud_test.cc LIBS graspsim_perception SANITIZE)
graspsim_add_test(perception_public_types_test SOURCES perception/public_types_test.cc LIBS graspsim_perception SANITIZE)
graspsim_add_test(perception_ply_io_test SOURCES perception/ply_io_test.cc LIBS graspsim_perception SANITIZE)
graspsim_add_test(perception_pcd_io_test SOURCES perception/pcd_io_test.cc LIBS graspsim_perception SANITIZE)
graspsim_add_test(perception_filters_test SOURCES perception/filters_test.cc LIBS graspsim_perception)
graspsim_add_test(perception_cylinder_test SOURCES perception/cylinder_test.cc LIBS graspsim_perception)
graspsim_add_test(perception_grasp_test SOURCES perception/grasp_test.cc LIBS graspsim_perception)
graspsim_add_test(perception_box_test SOURCES perception/box_test.cc LIBS graspsim_perception SANITIZE)
graspsim_add_test(perception_pipeline_test SOURCES perception/pipeline_test.cc LIBS graspsim_perception SANITIZE)
graspsim_add_test(sim_checks_test SOURCES sim/checks_test.cc LIBS graspsim_sim)
graspsim_add_test(sim_trajectory_test SOURCES sim/trajectory_test.cc LIBS graspsim_sim SANITIZE)
graspsim_add_test(runner_episode_test SOURCES runner/episode_test.cc LIBS graspsim_runner)
graspsim_add_test(runner_task_episode_test SOURCES runner/task_episode_test.cc LIBS graspsim_runner)
# Under ASan its episodes take minutes; tools/sanitize runs only its two-thread test.
add_dependencies(sanitize_tests runner_task_episode_test)
graspsim_add_test(runner_friction_test SOURCES runner/friction_test.cc LIBS graspsim_runner)
graspsim_add_test(runner_task_builder_test SOURCES runner/task_builder_test.cc LIBS graspsim_runner)
graspsim_add_test(runner_executor_test SOURCES runner/executor_test.cc LIBS graspsim_runner)
graspsim_add_test(runner_payload_check_test SOURCES runner/payload_check_test.cc LIBS graspsim_runner)
graspsim_add_test(runner_verdict_matrix_test SOURCES runner/verdict_matrix_test.cc LIBS graspsim_runner)
graspsim_runs_cli(runner_verdict_matrix_test)
add_dependencies(runner_verdict_matrix_test graspsim_test_plugin)
target_compile_definitions(runner_verdict_matrix_test PRIVATE GRASPSIM_TEST_PLUGIN="$<TARGET_FILE:graspsim_test_plugin>")
graspsim_add_test(runner_judge_test SOURCES runner/judge_test.cc LIBS graspsim_runner)
graspsim_add_test(runner_world_model_test SOURCES runner/world_model_test.cc LIBS graspsim_runner)
graspsim_add_test(runner_extensions_test SOURCES runner/extensions_test.cc LIBS graspsim_runner)
graspsim_add_test(extensions_registry_test SOURCES extensions/registry_test.cc LIBS graspsim_extensions SANITIZE)
graspsim_add_test(cli_test SOURCES cli/cli_test.cc
  LIBS nlohmann_json::nlohmann_json opencv_core opencv_imgcodecs)
graspsim_runs_cli(cli_test)
graspsim_add_test(sim_mujoco_setup_test SOURCES sim/mujoco_setup_test.cc LIBS graspsim_sim)
graspsim_add_test(planner_robot_model_test SOURCES planner/robot_model_test.cc LIBS graspsim_planner)
graspsim_add_test(planner_kinematics_test SOURCES planner/kinematics_test.cc LIBS graspsim_planner)
graspsim_add_test(planner_ur_ik_test SOURCES planner/ur_ik_test.cc LIBS graspsim_planner)
graspsim_add_test(planner_dls_ik_test SOURCES planner/dls_ik_test.cc LIBS graspsim_planner)
graspsim_add_test(planner_redundant_arm_test SOURCES planner/redundant_arm_test.cc LIBS graspsim_planner)
# Counts allocations by replacing operator new/delete: not with the sanitizers, whose allocator
# owns those (and GCC's -Wmismatched-new-delete rejects the replacement at -O2 -g).
if(NOT GRASPSIM_SANITIZE)
  graspsim_add_test(planner_allocation_test SOURCES planner/allocation_test.cc LIBS graspsim_planner)
endif()
graspsim_add_test(planner_task_test SOURCES planner/task_test.cc LIBS graspsim_task)
graspsim_add_test(planner_collision_checker_test SOURCES planner/collision_checker_test.cc LIBS graspsim_planner SANITIZE)
graspsim_add_test(planner_robot_stages_test SOURCES planner/robot_stages_test.cc LIBS graspsim_planner)
graspsim_add_test(planner_motion_planner_test SOURCES planner/motion_planner_test.cc LIBS graspsim_planner)
graspsim_add_test(planner_cartesian_path_test SOURCES planner/cartesian_path_test.cc LIBS graspsim_planner)
graspsim_add_test(planner_time_parameterization_test SOURCES planner/time_parameterization_test.cc LIBS graspsim_planner)

graspsim_add_test(cli_perceive_test SOURCES cli/perceive_test.cc LIBS graspsim_cli)
graspsim_runs_cli(cli_perceive_test)
graspsim_add_test(planner_valid_ik_test SOURCES planner/valid_ik_test.cc LIBS graspsim_planner)

graspsim_add_test(suite_inputs_test SOURCES suite/inputs_test.cc LIBS graspsim_suite graspsim_results SANITIZE)
graspsim_add_test(results_test SOURCES results/results_test.cc LIBS graspsim_results SANITIZE)
graspsim_add_test(batch_job_line_test SOURCES batch/job_line_test.cc LIBS graspsim_batch SANITIZE)
graspsim_add_test(record_recording_test SOURCES record/recording_test.cc
  LIBS graspsim_record opencv_imgcodecs opencv_videoio SANITIZE)
graspsim_add_test(cli_batch_test SOURCES cli/batch_cli_test.cc LIBS nlohmann_json::nlohmann_json)
graspsim_runs_cli(cli_batch_test)

# A real one-node Slurm cluster runs the shards of a suite (root only; skips otherwise).
add_test(NAME SlurmOneNodeCluster COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:graspsim>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmOneNodeCluster PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# Malformed clouds, scenarios and robot models (tests/corpus, written by make_corpus.py): each
# one's exit code and message, under a memory and a time limit.
# The public API through libgraspsim, as outside code links it.
graspsim_add_test(api_test SOURCES api/api_test.cc LIBS graspsim_library)
add_dependencies(api_test graspsim_test_plugin)
target_compile_definitions(api_test PRIVATE GRASPSIM_TEST_PLUGIN="$<TARGET_FILE:graspsim_test_plugin>")
# The installed package: an outside project (examples/embed) built against a temporary prefix.
add_test(NAME InstalledPackageBuildsAnOutsideProject
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(InstalledPackageBuildsAnOutsideProject PROPERTIES TIMEOUT 600)
add_test(NAME CorpusOfMalformedFiles COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus/run_corpus.sh $<TARGET_FILE:graspsim> 2
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(CorpusOfMalformedFiles PROPERTIES TIMEOUT 900 LABELS sanitize)
add_dependencies(sanitize_tests graspsim)
if(GRASPSIM_SANITIZE)
  set_tests_properties(CorpusOfMalformedFiles PROPERTIES
    ENVIRONMENT "GRASPSIM_SANITIZED=1;${GRASPSIM_TEST_ENVIRONMENT}")
endif()

# Plugins for the plugin tests: one that works (tests/plugins/test_plugin.cc) and five that must
# be refused. Linked to libgraspsim, as a user's plugin is.
add_library(graspsim_test_plugin MODULE plugins/test_plugin.cc)
target_compile_options(graspsim_test_plugin PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_test_plugin PRIVATE graspsim_library)
foreach(bad RANGE 1 5)
  add_library(graspsim_bad_plugin_${bad} MODULE plugins/bad_plugins.cc)
  target_compile_definitions(graspsim_bad_plugin_${bad} PRIVATE BAD_PLUGIN=${bad})
  target_compile_options(graspsim_bad_plugin_${bad} PRIVATE ${GRASPSIM_WARNINGS})
  target_link_libraries(graspsim_bad_plugin_${bad} PRIVATE graspsim_library)
endforeach()
graspsim_add_test(cli_plugin_test SOURCES cli/plugin_cli_test.cc LIBS nlohmann_json::nlohmann_json)
graspsim_runs_cli(cli_plugin_test)
add_dependencies(cli_plugin_test graspsim_test_plugin graspsim_bad_plugin_1 graspsim_bad_plugin_2 graspsim_bad_plugin_3
                 graspsim_bad_plugin_4 graspsim_bad_plugin_5)
target_compile_definitions(cli_plugin_test PRIVATE GRASPSIM_TEST_PLUGIN="$<TARGET_FILE:graspsim_test_plugin>"
                           GRASPSIM_BAD_PLUGIN_DIR="$<TARGET_FILE_DIR:graspsim_bad_plugin_1>")
graspsim_add_test(cli_plugin_stage_test SOURCES cli/plugin_stage_test.cc LIBS nlohmann_json::nlohmann_json)
graspsim_runs_cli(cli_plugin_stage_test)
add_dependencies(cli_plugin_stage_test graspsim_test_plugin)
target_compile_definitions(cli_plugin_stage_test PRIVATE GRASPSIM_TEST_PLUGIN="$<TARGET_FILE:graspsim_test_plugin>")
graspsim_add_test(cli_plugin_observer_test SOURCES cli/plugin_observer_test.cc LIBS nlohmann_json::nlohmann_json)
graspsim_runs_cli(cli_plugin_observer_test)
add_dependencies(cli_plugin_observer_test graspsim_test_plugin)
target_compile_definitions(cli_plugin_observer_test PRIVATE GRASPSIM_TEST_PLUGIN="$<TARGET_FILE:graspsim_test_plugin>")
