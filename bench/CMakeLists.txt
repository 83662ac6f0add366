# Google Benchmark programs: built by default, never run by ctest. See bench/RESULTS.md.

add_executable(perception_bench perception_bench.cc)
target_compile_options(perception_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(perception_bench PRIVATE graspsim_cli benchmark::benchmark)

add_executable(sim_bench sim_bench.cc)
target_compile_options(sim_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(sim_bench PRIVATE graspsim_sim benchmark::benchmark)

# Not a Google Benchmark: a measurement of grasp slip against the pads' contact parameters.
add_executable(pad_contact_study pad_contact_study.cc)
target_compile_options(pad_contact_study PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(pad_contact_study PRIVATE graspsim_runner)

add_executable(extensions_bench extensions_bench.cc)
target_compile_options(extensions_bench PRIVATE ${GRASPSIM_WARNINGS})
target_include_directories(extensions_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/grasp_request.h
target_link_libraries(extensions_bench PRIVATE graspsim_runner benchmark::benchmark)

add_executable(kinematics_bench kinematics_bench.cc)
target_compile_options(kinematics_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(kinematics_bench PRIVATE graspsim_planner benchmark::benchmark)


# PCL side by side (bench/RESULTS.md): only when libpcl-dev is installed by hand; tools/setup and
# CI do not install it.
find_package(PCL 1.13 QUIET COMPONENTS common io features segmentation filters search kdtree sample_consensus)
if(PCL_FOUND)
  add_executable(pcl_reference_bench pcl_reference_bench.cc)
  target_compile_options(pcl_reference_bench PRIVATE ${GRASPSIM_WARNINGS})
  # PCL's headers are third-party code: system includes, outside our warnings.
  target_include_directories(pcl_reference_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(pcl_reference_bench PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(pcl_reference_bench PRIVATE graspsim_perception ${PCL_LIBRARIES})
else()
  message(STATUS "PCL 1.13 not found: pcl_reference_bench is not built")
endif()

add_executable(planning_bench planning_bench.cc)
target_compile_options(planning_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(planning_bench PRIVATE graspsim_planner benchmark::benchmark)

# Not a Google Benchmark: grasp success and episode wall time over many seeds, perception and
# the stage machine against the oracle (bench/RESULTS.md).
add_executable(episode_suite episode_suite.cc)
target_compile_options(episode_suite PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(episode_suite PRIVATE graspsim_runner)

# Not a Google Benchmark: graspsim batch against runEpisode in a loop, and 2 workers against 1.
add_executable(batch_bench batch_bench.cc)
target_compile_options(batch_bench PRIVATE ${GRASPSIM_WARNINGS})
target_compile_definitions(batch_bench PRIVATE GRASPSIM_BINARY="$<TARGET_FILE:graspsim>")
target_link_libraries(batch_bench PRIVATE graspsim_runner)
add_dependencies(batch_bench graspsim)

# Not a Google Benchmark: the cost of recording an episode, the recording's size, verify on every
# recording and the replay's frames per second (bench/RESULTS.md).
add_executable(record_bench record_bench.cc)
target_compile_options(record_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(record_bench PRIVATE graspsim_record)
