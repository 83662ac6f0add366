# An outside project that uses an installed graspsim: a program that runs seeds of a scenario,
# and a plugin with a grasp generator of its own.
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-embed
#   build-embed/run_seeds pick_cylinder 1-5
#   build-embed/run_seeds my_scenario.yaml 1-5 --plugin build-embed/libreach_first.so
cmake_minimum_required(VERSION 3.25)
project(graspsim_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(graspsim 0.1 REQUIRED)

add_executable(run_seeds run_seeds.cc)
target_link_libraries(run_seeds PRIVATE graspsim::graspsim)

# A plugin is a module the program loads: it links libgraspsim, whose one registry it shares.
add_library(reach_first MODULE reach_first.cc)
target_link_libraries(reach_first PRIVATE graspsim::graspsim)
