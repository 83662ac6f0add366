# graspsim_record: recordings of episodes (record/recording: the zstd block format), the
# recorder that writes them as an episode runs (an EpisodeObserver), the bit-exact verify that
# runs the episode again, and the replay's pictures (video, keyframes, motion plot, CSV).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

# The file format alone (zstd, JSON), for the fuzz target and any reader of recordings.
add_library(graspsim_recording recording.cc)
target_include_directories(graspsim_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_recording PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_recording PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::ZSTD)

add_library(graspsim_record recorder.cc replay.cc verify.cc)
target_include_directories(graspsim_record PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_record PRIVATE ${GRASPSIM_WARNINGS})
target_compile_definitions(graspsim_record PRIVATE GRASPSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(graspsim_record
  PUBLIC graspsim_recording graspsim_runner opencv_core
  PRIVATE fmt::fmt opencv_imgproc opencv_imgcodecs opencv_videoio)
