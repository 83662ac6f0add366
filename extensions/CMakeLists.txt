# graspsim_extensions: the registry of detectors, grasp generators and stage types (include/graspsim/
# registry.h) with the built-in ones over perception's pipeline, and the loading of plugins that
# add their own. libgraspsim holds the one copy that the program and every plugin share.
add_library(graspsim_extensions builtin.cc errors.cc grasp_process.cc plugins.cc registry.cc)
target_include_directories(graspsim_extensions PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include
                                                      ${GRASPSIM_GENERATED_INCLUDE})
target_compile_options(graspsim_extensions PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_extensions PUBLIC graspsim_perception graspsim_scenario PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
