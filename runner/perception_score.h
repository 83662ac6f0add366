// Perception scored against the truth: how well each true object was found (an episode's
// result.json and `graspsim perceive` report it; nothing of it reaches the planner).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "perception/pipeline.h"
#include "scenario/sample.h"

namespace graspsim::runner {

// How well one true object was found: errors against the nearest detection.
struct GroundTruthError {
  std::string object;       // the scenario object's name
  scenario::ShapeKind shape = scenario::ShapeKind::kCylinder;  // the true shape
  // What the detection is compared with: the shape itself, or a mesh's primitive (primitiveOf):
  // a cylinder for a round mesh, else its bounding box.
  scenario::ShapeKind compared_as = scenario::ShapeKind::kCylinder;
  // The nearest detected centre lies within the true body's inscribed radius of the true centre
  // (a cylinder's radius, half a box's shorter side).
  bool detected = false;
  int detection = -1;       // index of the matched detection, when detected
  bool shape_ok = false;    // the detection has the true shape
  double radius_err_m = 0;  // cylinders detected as cylinders: detected - true
  // Boxes detected as boxes: the largest |detected - true| extent, axes matched by the yaw.
  double size_err_m = 0;
  // Cylinders: angle between the axes, sign ignored. Boxes: the angle between the nearest
  // axes (yaw error modulo 90 degrees, tilt included).
  double axis_err_deg = 0;
  // Distance between the centres (middle of the height); a mesh's only horizontally (a bottle's
  // body is lower than its bounds).
  double center_err_m = 0;
};

// Each true object of the instance matched to its nearest detection.
std::vector<GroundTruthError> groundTruthErrors(const scenario::SceneInstance& instance,
                                                const std::vector<perception::Detection>& detections);

// One error as JSON: object, shape, detected, and when detected the detection and the errors.
nlohmann::json gtErrorJson(const GroundTruthError& error);

}  // namespace graspsim::runner
