# graspsim_perception: point clouds, filters, RANSAC, grasp candidates. Eigen and OpenCV only,
# no MuJoCo: it must run on a real sensor's cloud.
add_library(graspsim_perception INTERFACE)
target_include_directories(graspsim_perception INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(graspsim_perception INTERFACE Eigen3::Eigen)
