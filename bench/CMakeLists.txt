# Google Benchmark programs: built by default, never run by ctest. See bench/RESULTS.md.

add_executable(perception_bench perception_bench.cc)
target_compile_options(perception_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(perception_bench PRIVATE graspsim_perception benchmark::benchmark)

add_executable(sim_bench sim_bench.cc)
target_compile_options(sim_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(sim_bench PRIVATE graspsim_sim benchmark::benchmark)

# Not a Google Benchmark: a measurement of grasp slip against the pads' contact parameters.
add_executable(pad_contact_study pad_contact_study.cc)
target_compile_options(pad_contact_study PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(pad_contact_study PRIVATE graspsim_runner)

add_executable(kinematics_bench kinematics_bench.cc)
target_compile_options(kinematics_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(kinematics_bench PRIVATE graspsim_planner benchmark::benchmark)
