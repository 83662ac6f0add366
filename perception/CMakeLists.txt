# graspsim_perception: point clouds, filters, RANSAC shapes (planes, cylinders, boxes), grasp candidates. Eigen, OpenCV and
# nanoflann only, no MuJoCo: it must run on a real sensor's cloud.
find_package(nanoflann REQUIRED)

add_library(graspsim_perception
  box.cc
  cloud.cc
  cloud_io_error.cc
  clustering.cc
  cylinder.cc
  filters.cc
  grasp.cc
  normals.cc
  outline.cc
  lzf.cc
  pcd_io.cc
  pipeline.cc
  plane.cc
  ply_io.cc
  public_types.cc
)
target_include_directories(graspsim_perception PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_compile_options(graspsim_perception PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_perception
  PUBLIC graspsim_common Eigen3::Eigen
  PRIVATE nanoflann::nanoflann)
