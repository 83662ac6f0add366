// The built-in extensions, registered under these names in every registry: perception's
// pipeline up to its detections ("ransac": table plane, clusters, RANSAC cylinders and boxes)
// and its grasp candidates on a detection ("builtin": side and top grasps scored by confidence,
// clearance and approach).
#pragma once

#include <memory>

#include <graspsim/perception.h>

namespace graspsim::extensions {

inline constexpr const char* kRansacDetector = "ransac";
inline constexpr const char* kBuiltinGraspGenerator = "builtin";

std::unique_ptr<Detector> makeRansacDetector();
std::unique_ptr<GraspGenerator> makeBuiltinGraspGenerator();

}  // namespace graspsim::extensions
