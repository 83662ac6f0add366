# graspsim_cli: the `graspsim` program's subcommands, one file each (<name>_command.cc: its
# options and its run) over the public API's episode files (api/), the episode core (runner/),
# batches (suite/, results/, batch/), recordings (record/) and robot files (robot_files/);
# errors.h turns bad input into exit code 2; program.cc parses the command line and dispatches.
add_library(graspsim_cli
  batch_command.cc
  compare_command.cc
  lint_command.cc
  merge_command.cc
  perceive_command.cc
  plan_command.cc
  program.cc
  replay_command.cc
  run_command.cc
  worker_command.cc
)
target_include_directories(graspsim_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_cli PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_cli
  PUBLIC graspsim_api graspsim_runner graspsim_batch graspsim_record graspsim_robot_files CLI11::CLI11
  PRIVATE fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)

# libgraspsim.so: everything, one copy, which the program, outside programs and plugins share
# (a plugin's registrations must reach the program's registry). The public API and the program
# are linked whole; the rest as they need it. 0.x: the soname carries the minor version, which
# may break the API.
add_library(graspsim_library SHARED library.cc)
set_target_properties(graspsim_library PROPERTIES
  OUTPUT_NAME graspsim
  EXPORT_NAME graspsim
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_options(graspsim_library PRIVATE ${GRASPSIM_WARNINGS})
target_compile_definitions(graspsim_library PRIVATE GRASPSIM_VERSION="${PROJECT_VERSION}")
target_include_directories(graspsim_library PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${GRASPSIM_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:include>)
add_dependencies(graspsim_library graspsim_api graspsim_cli)
target_link_options(graspsim_library PRIVATE
  "LINKER:--whole-archive" "$<TARGET_FILE:graspsim_api>" "$<TARGET_FILE:graspsim_cli>" "LINKER:--no-whole-archive")
# Every symbol resolved at link time, not when a program loads it; not under clang's sanitizers,
# whose runtime only the executables link.
if(NOT GRASPSIM_BUILD_FUZZ AND NOT (CMAKE_CXX_COMPILER_ID STREQUAL "Clang" AND (GRASPSIM_SANITIZE OR GRASPSIM_TSAN)))
  target_link_options(graspsim_library PRIVATE "LINKER:--no-undefined")
endif()
target_link_libraries(graspsim_library PRIVATE $<BUILD_INTERFACE:graspsim_cli>)
# The public headers speak Eigen (poses, points): users get it with the target.
target_link_libraries(graspsim_library PUBLIC Eigen3::Eigen)

add_executable(graspsim main.cc)
target_compile_options(graspsim PRIVATE ${GRASPSIM_WARNINGS})
target_include_directories(graspsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim PRIVATE graspsim_library)
set_target_properties(graspsim PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")

# cmake --install build --prefix P: P/bin/graspsim, P/lib/libgraspsim.so, P/include/graspsim/,
# P/lib/cmake/graspsim/ (find_package(graspsim): the target graspsim::graspsim), and the
# bundled models, scenarios and suites in P/share/graspsim/.
include(CMakePackageConfigHelpers)
install(TARGETS graspsim RUNTIME DESTINATION bin)
install(TARGETS graspsim_library EXPORT graspsimTargets LIBRARY DESTINATION lib)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/graspsim ${GRASPSIM_GENERATED_INCLUDE}/graspsim DESTINATION include)
install(EXPORT graspsimTargets NAMESPACE graspsim:: DESTINATION lib/cmake/graspsim)
configure_package_config_file(graspsimConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfig.cmake
  INSTALL_DESTINATION lib/cmake/graspsim)
# 0.x: only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/graspsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfigVersion.cmake
  DESTINATION lib/cmake/graspsim)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/suites
  DESTINATION share/graspsim)
