# Google Benchmark programs: built by default, never run by ctest. See bench/RESULTS.md.

add_executable(perception_bench perception_bench.cc)
target_compile_options(perception_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(perception_bench PRIVATE graspsim_perception benchmark::benchmark)

add_executable(kinematics_bench kinematics_bench.cc)
target_compile_options(kinematics_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(kinematics_bench PRIVATE graspsim_planner benchmark::benchmark)
