#include "runner/perception_score.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "runner/world_model.h"

namespace graspsim::runner {
namespace {

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180.0 / std::numbers::pi;
}

double footprintRadiusOf(const scenario::ObjectInstance& o) {
  return o.shape == scenario::ShapeKind::kCylinder ? o.radius : 0.5 * std::min(o.size.x(), o.size.y());
}

// A box's errors: the detected axis nearest to the true x (by the yaw, modulo 90 degrees)
// decides which detected extent is compared with which true one.
void boxErrors(const perception::Box& found, const scenario::ObjectInstance& truth, GroundTruthError& e) {
  const Eigen::Matrix3d R_true = truth.X_WO.linear();
  const Eigen::Matrix3d R_found = found.axes.cast<double>();
  int match_x = 0;
  double best = -1;
  for (int a = 0; a < 2; ++a) {
    const double c = std::abs(R_found.col(a).dot(R_true.col(0)));
    if (c > best) best = c, match_x = a;
  }
  const Eigen::Vector3d size(found.size[match_x], found.size[1 - match_x], found.size.z());
  e.size_err_m = (size - truth.size).cwiseAbs().maxCoeff();
  e.axis_err_deg = std::max(angleDeg(R_found.col(match_x), R_true.col(0)), angleDeg(R_found.col(2), R_true.col(2)));
}

GroundTruthError errorOf(const scenario::ObjectInstance& object, const std::vector<perception::Detection>& detections) {
  GroundTruthError e;
  e.object = object.name;
  e.shape = object.shape;
  const scenario::ObjectInstance truth = primitiveOf(object);
  e.compared_as = truth.shape;
  const Eigen::Vector3d true_center = truth.X_WO.translation();
  const bool horizontal = object.shape == scenario::ShapeKind::kMesh;
  double nearest = INFINITY;
  for (size_t d = 0; d < detections.size(); ++d) {
    Eigen::Vector3d offset = detections[d].center().cast<double>() - true_center;
    if (horizontal) offset.z() = 0;
    const double distance = offset.norm();
    if (distance < nearest) {
      nearest = distance;
      e.detection = int(d);
    }
  }
  // A nearest detection whose centre is outside the true body belongs to something else.
  e.detected = nearest < footprintRadiusOf(truth);
  if (!e.detected) {
    e.detection = -1;
    return e;
  }
  const perception::Detection& found = detections[size_t(e.detection)];
  e.center_err_m = nearest;
  e.shape_ok = (found.shape == perception::Shape::kCylinder) == (truth.shape == scenario::ShapeKind::kCylinder);

  if (!e.shape_ok) return e;
  if (found.shape == perception::Shape::kCylinder) {
    e.radius_err_m = found.cylinder.radius - truth.radius;
    e.axis_err_deg = angleDeg(found.cylinder.axis.cast<double>(), truth.X_WO.linear().col(2));
  } else {
    boxErrors(found.box, truth, e);
  }
  return e;
}

}  // namespace

std::vector<GroundTruthError> groundTruthErrors(const scenario::SceneInstance& instance,
                                                const std::vector<perception::Detection>& detections) {
  std::vector<GroundTruthError> errors;
  for (const scenario::ObjectInstance& object : instance.objects) errors.push_back(errorOf(object, detections));
  return errors;
}

nlohmann::json gtErrorJson(const GroundTruthError& e) {
  nlohmann::json j = {{"object", e.object}, {"shape", scenario::shapeName(e.shape)}, {"detected", e.detected}};
  if (e.shape != e.compared_as) j["compared_as"] = scenario::shapeName(e.compared_as);
  if (!e.detected) return j;
  j["detection"] = e.detection;
  j["shape_ok"] = e.shape_ok;
  j["center_err_m"] = e.center_err_m;
  if (!e.shape_ok) return j;
  if (e.compared_as == scenario::ShapeKind::kCylinder) {
    j["radius_err_m"] = e.radius_err_m;
  } else {
    j["size_err_m"] = e.size_err_m;
  }
  j["axis_err_deg"] = e.axis_err_deg;
  return j;
}

}  // namespace graspsim::runner
