#include "perception/public_types.h"

#include <algorithm>

namespace graspsim::perception {

namespace {

constexpr const char* kPrincipalAxes = "principal axes";

double qualityOr(const graspsim::Detection& d, const char* key, double otherwise) {
  const auto it = d.quality.find(key);
  return it == d.quality.end() ? otherwise : it->second;
}

}  // namespace

graspsim::Detection toPublic(const Detection& d) {
  graspsim::Detection out;
  out.cluster = d.cluster;
  out.explained = d.explained;
  out.model = d.model;
  if (d.shape == Shape::kCylinder) {
    const Cylinder& c = d.cylinder;
    out.shape = graspsim::Shape::kCylinder;
    out.center = c.center.cast<double>();
    const Eigen::Vector3d axis = c.axis.cast<double>();
    out.axes.col(2) = axis;
    out.axes.col(0) = axis.unitOrthogonal();
    out.axes.col(1) = axis.cross(out.axes.col(0));
    out.size = Eigen::Vector3d(2.0 * c.radius, 2.0 * c.radius, c.height);
    out.confidence = c.confidence;
    out.inliers = c.inliers;
    out.quality = {{"rms_m", c.rms}, {"coverage", c.coverage}};
  } else {
    const Box& b = d.box;
    out.shape = graspsim::Shape::kBox;
    out.center = b.center.cast<double>();
    out.axes = b.axes.cast<double>();
    out.size = b.size.cast<double>();
    out.confidence = b.confidence;
    out.inliers = b.inliers;
    out.quality = {{"rms_m", b.rms}, {"side_faces", b.side_faces}, {"top_face", b.top_face ? 1.0 : 0.0}};
  }
  return out;
}

Detection fromPublic(const graspsim::Detection& d) {
  Detection out;
  if (d.shape == graspsim::Shape::kCylinder) {
    Cylinder c;
    c.center = d.center.cast<float>();
    c.axis = d.axes.col(2).cast<float>();
    c.radius = static_cast<float>(d.radius());
    c.height = static_cast<float>(d.height());
    c.confidence = static_cast<float>(d.confidence);
    c.inliers = d.inliers;
    c.rms = static_cast<float>(qualityOr(d, "rms_m", 0));
    c.coverage = static_cast<float>(qualityOr(d, "coverage", 0));
    out = Detection::of(std::move(c), d.model);
  } else {
    Box b;
    b.center = d.center.cast<float>();
    b.axes = d.axes.cast<float>();
    b.size = d.size.cast<float>();
    b.confidence = static_cast<float>(d.confidence);
    b.inliers = d.inliers;
    b.rms = static_cast<float>(qualityOr(d, "rms_m", 0));
    b.side_faces = static_cast<int>(qualityOr(d, "side_faces", 0));
    b.top_face = qualityOr(d, "top_face", 0) != 0;
    b.from_principal_axes = d.model == kPrincipalAxes;
    out = Detection::of(std::move(b), d.model);
  }
  out.cluster = d.cluster;
  out.explained = static_cast<float>(d.explained);
  return out;
}

graspsim::GraspCandidate toPublic(const GraspCandidate& g) {
  graspsim::GraspCandidate out;
  out.pose.translation() = g.position.cast<double>();
  out.pose.linear() = g.orientation.cast<double>().toRotationMatrix();
  out.width = g.object_width;
  out.score = g.score;
  return out;
}

GraspCandidate fromPublic(const graspsim::GraspCandidate& g, int object, const GripperSpec& gripper) {
  GraspCandidate out;
  out.object = object;
  out.position = g.pose.translation().cast<float>();
  out.orientation = Eigen::Quaternionf(g.pose.linear().cast<float>()).normalized();
  out.object_width = static_cast<float>(g.width);
  out.width = std::min(out.object_width + gripper.clearance, gripper.max_stroke);
  out.score = static_cast<float>(g.score);
  // What the built-in generator's are: a top grasp comes straight down, a side grasp level.
  constexpr double kTopWithin = 0.7071;  // cos 45 degrees
  out.kind = -g.approach().z() > kTopWithin ? GraspCandidate::Kind::kTop : GraspCandidate::Kind::kSide;
  return out;
}

graspsim::Detections toPublic(const PerceptionResult& result) {
  graspsim::Detections out;
  out.clusters = result.clusters;
  for (const Detection& d : result.detections) out.objects.push_back(toPublic(d));
  out.notes = result.notes;
  return out;
}

PerceptionResult fromPublic(const graspsim::Detections& detections) {
  PerceptionResult out;
  out.clusters = detections.clusters;
  for (const graspsim::Detection& d : detections.objects) out.detections.push_back(fromPublic(d));
  out.notes = detections.notes;
  return out;
}

PipelineOptions worldFrameOptions(const graspsim::TableView& table, const Eigen::Isometry3d& X_WC) {
  PipelineOptions options;
  options.viewpoint = X_WC.translation().cast<float>();
  const Eigen::Vector2d half_size(0.5 * table.size[0], 0.5 * table.size[1]);
  const Eigen::Vector2d lo = table.center - half_size;
  const Eigen::Vector2d hi = table.center + half_size;
  options.crop = Eigen::AlignedBox3f(Eigen::Vector3f(float(lo.x()), float(lo.y()), float(table.height - 0.05)),
                                     Eigen::Vector3f(float(hi.x()), float(hi.y()), float(table.height + 0.5)));
  return options;
}

}  // namespace graspsim::perception
