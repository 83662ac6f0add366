# graspsim_api: the public API (include/graspsim/, namespace graspsim) over the internal folders,
# and an episode's files as every caller writes them (episode_files: result.json, the first
# capture's images, a recording; overlay: the image of what perception found). Linked into
# libgraspsim (cli/CMakeLists.txt) whole.
add_library(graspsim_api episode_files.cc graspsim.cc overlay.cc)
target_include_directories(graspsim_api PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include
                                               ${GRASPSIM_GENERATED_INCLUDE})
target_compile_options(graspsim_api PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_api
  PUBLIC graspsim_runner graspsim_record
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs ${CMAKE_DL_LIBS})
