# Google Benchmark programs: built by default, never run by ctest. See bench/RESULTS.md.

add_executable(perception_bench perception_bench.cc)
target_compile_options(perception_bench PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(perception_bench PRIVATE graspsim_runner benchmark::benchmark)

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
