# graspsim_record: recordings of episodes (record/recording: the zstd block format), the
# recorder that writes them as an episode runs (an EpisodeObserver), the bit-exact verify that
# runs the episode again, and the replay's pictures (video, keyframes, motion plot, CSV).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(graspsim_record recording.cc recorder.cc replay.cc verify.cc)
target_include_directories(graspsim_record PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_record PRIVATE ${GRASPSIM_WARNINGS})
target_compile_definitions(graspsim_record PRIVATE GRASPSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(graspsim_record
  PUBLIC graspsim_runner nlohmann_json::nlohmann_json opencv_core
  PRIVATE fmt::fmt PkgConfig::ZSTD opencv_imgproc opencv_imgcodecs opencv_videoio)
