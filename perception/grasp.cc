#include "perception/grasp.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

namespace graspsim::perception {
namespace {

// Unit vectors perpendicular to the axis; fixed per axis so that yaw samples are reproducible.
std::pair<Eigen::Vector3f, Eigen::Vector3f> radialBasis(const Eigen::Vector3f& axis) {
  const Eigen::Vector3f u = axis.unitOrthogonal();
  return {u, axis.cross(u)};
}

Eigen::Quaternionf tcpOrientation(const Eigen::Vector3f& approach, const Eigen::Vector3f& closing) {
  Eigen::Matrix3f R;
  R.col(2) = approach.normalized();
  R.col(1) = (closing - closing.dot(R.col(2)) * R.col(2)).normalized();
  R.col(0) = R.col(1).cross(R.col(2));
  return Eigen::Quaternionf(R).normalized();
}

// Non-target finite points near the object (within `reach` of its centre): the only ones that
// can touch a finger, so each candidate checks a few hundred points, not the whole cloud.
std::vector<Eigen::Vector3f> obstaclesNear(const PointCloud& cloud, const std::vector<int>& target,
                                           const Eigen::Vector3f& center, float reach) {
  std::vector<uint8_t> is_target(cloud.size(), 0);
  for (int i : target) is_target[size_t(i)] = 1;
  std::vector<Eigen::Vector3f> near;
  const float sq_reach = reach * reach;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (!is_target[i] && isFinite(cloud.points[i]) && (cloud.points[i] - center).squaredNorm() <= sq_reach) {
      near.push_back(cloud.points[i]);
    }
  }
  return near;
}

// Smallest distance from any obstacle to either finger box (0 if one is inside), capped at `cap`.
// Obstacles farther from the TCP than the boxes' bounding radius + cap cannot lower the result
// and are skipped before the change of frame.
float fingerClearance(const GraspCandidate& grasp, const GripperSpec& gripper,
                      const std::vector<Eigen::Vector3f>& obstacles, float cap) {
  const std::array<FingerBox, 2> boxes = fingerBoxes(grasp, gripper);
  const float bound = boxes[0].center.norm() + boxes[0].half_extent.norm() + cap;
  const float sq_bound = bound * bound;
  const Eigen::Matrix3f to_tcp = grasp.orientation.conjugate().toRotationMatrix();
  float best = cap;
  for (const Eigen::Vector3f& p : obstacles) {
    const Eigen::Vector3f offset = p - grasp.position;
    if (offset.squaredNorm() > sq_bound) continue;
    const Eigen::Vector3f q = to_tcp * offset;
    for (const FingerBox& box : boxes) {
      const Eigen::Vector3f outside = ((q - box.center).cwiseAbs() - box.half_extent).cwiseMax(0.0f);
      best = std::min(best, outside.norm());
    }
    if (best == 0) break;
  }
  return best;
}

std::string describeStrokeRejection(const std::string& what, float width, float max_stroke) {
  char text[120];
  std::snprintf(text, sizeof(text), ": width %.1f mm (object + minimum clearance) exceeds the gripper stroke %.1f mm",
                1000 * width, 1000 * max_stroke);
  return what + text;
}

// Whether a point lies within `margin` of one of the boxes.
bool anyNear(const GraspCandidate& grasp, const std::array<FingerBox, 2>& boxes, const std::vector<Eigen::Vector3f>& points,
             float margin) {
  const Eigen::Matrix3f to_tcp = grasp.orientation.conjugate().toRotationMatrix();
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3f q = to_tcp * (p - grasp.position);
    for (const FingerBox& box : boxes) {
      if (((q - box.center).cwiseAbs() - box.half_extent).maxCoeff() <= margin) return true;
    }
  }
  return false;
}

// The points near an object that may touch the gripper: for the finger boxes, the foreign ones
// within `finger_reach` of its centre; for the gap and palm boxes, the object's own (`target`,
// its cluster) that lie farther than kForeignBeyondModel outside its model (`distance`, signed):
// a part the model leaves out, like a handle. Each of those stands for the column below it down
// to kHiddenBelow (along -up): the camera sees a handle's top, not what hangs under it.
struct NearPoints {
  std::vector<Eigen::Vector3f> fingers, beyond;
};

constexpr float kHiddenBelow = 0.03f;  // m
constexpr int kColumnSteps = 6;        // points per column below the seen one

template <class Distance>
NearPoints pointsNear(const PointCloud& cloud, const std::vector<int>& target, const Eigen::Vector3f& center,
                      const Eigen::Vector3f& up, float finger_reach, Distance distance) {
  NearPoints out{obstaclesNear(cloud, target, center, finger_reach), {}};
  for (int i : target) {
    const Eigen::Vector3f& p = cloud.points[size_t(i)];
    if (!isFinite(p) || distance(p) <= kForeignBeyondModel) continue;
    for (int k = 0; k <= kColumnSteps; ++k) out.beyond.push_back(p - (kHiddenBelow * float(k) / kColumnSteps) * up);
  }
  return out;
}

constexpr float kPalmMargin = 0.005f;  // m

// Scores and keeps a candidate whose finger boxes hold no foreign point and whose fingers, gap
// and palm hold no part of the object beyond its model.
struct Finisher {
  const GripperSpec& gripper;
  const GraspOptions& options;
  const NearPoints& near;
  float confidence;
  GraspPlan& plan;
  void operator()(GraspCandidate g, float approach_score) const {
    g.clearance = fingerClearance(g, gripper, near.fingers, options.clearance_for_full_score);
    if (g.clearance <= 0) return;  // a finger box holds a foreign point (table, other object)
    if (anyNear(g, palmBoxes(g, gripper), near.beyond, kPalmMargin)) return;
    if (anyNear(g, fingerBoxes(g, gripper), near.beyond, kPalmMargin)) return;
    g.score = 0.5f * confidence + 0.3f * g.clearance / options.clearance_for_full_score + 0.2f * approach_score;
    plan.candidates.push_back(g);
  }
};

// Opening for an object `extent` wide, nullopt when it does not fit the stroke.
std::optional<float> openingFor(float extent, const GripperSpec& gripper) {
  const float tightest = extent + gripper.min_clearance;
  const float width = std::min(extent + gripper.clearance, gripper.max_stroke);
  if (tightest > gripper.max_stroke || width < gripper.min_stroke) return std::nullopt;
  return width;
}

// The reach within which a finger box of a grasp on an object of this half-size can lie.
float reachOf(float half_size, float width, const GripperSpec& gripper, const GraspOptions& options) {
  return half_size + width / 2 + gripper.finger_thickness + gripper.finger_length + gripper.finger_width +
         options.clearance_for_full_score;
}

// Horizontal direction from the object toward the viewer.
Eigen::Vector3f towardViewer(const Eigen::Vector3f& viewpoint, const Eigen::Vector3f& center, const Eigen::Vector3f& up) {
  const Eigen::Vector3f to_viewer = viewpoint - center;
  return (to_viewer - to_viewer.dot(up) * up).normalized();
}

void addCylinderGrasps(const PointCloud& cloud, const Cylinder& cylinder, int index, const std::vector<int>& target,
                       const Eigen::Vector3f& viewpoint, const GraspOptions& options, GraspPlan& plan) {
  const GripperSpec& gripper = options.gripper;
  const std::optional<float> opening = openingFor(2 * cylinder.radius, gripper);
  if (!opening) {
    plan.rejections.push_back(describeStrokeRejection("object " + std::to_string(index) + " (cylinder)",
                                                      2 * cylinder.radius + gripper.min_clearance, gripper.max_stroke));
    return;
  }
  const float width = *opening;
  const Eigen::Vector3f& axis = cylinder.axis;
  const Eigen::Vector3f top = cylinder.center + 0.5f * cylinder.height * axis;
  // Every finger box lies within this distance of the centre (TCPs are on the axis, inside the
  // extent), so farther points need no check.
  const NearPoints near =
      pointsNear(cloud, target, cylinder.center, axis, reachOf(0.5f * cylinder.height, width, gripper, options),
                 [&](const Eigen::Vector3f& p) { return signedDistance(cylinder, p); });
  const auto [u, v] = radialBasis(axis);
  const Eigen::Vector3f to_viewer = towardViewer(viewpoint, cylinder.center, axis);
  const Finisher finish{gripper, options, near, cylinder.confidence, plan};
  GraspCandidate base;
  base.object = index;
  base.width = width;
  base.object_width = 2 * cylinder.radius;

  // Side: TCP on the axis, tcp_below_top under the top, but the finger tips (which reach below
  // the TCP by finger_width / 2 across the body) stay above the bottom.
  const float lowest = gripper.finger_width / 2 + options.min_table_clearance;
  const float below_top = std::clamp(options.tcp_below_top, 0.0f, std::max(0.0f, cylinder.height - lowest));
  for (int k = 0; k < options.side_yaw_samples; ++k) {
    const float yaw = 2 * float(std::numbers::pi) * float(k) / float(options.side_yaw_samples);
    const Eigen::Vector3f radial = std::cos(yaw) * u + std::sin(yaw) * v;  // from the axis toward the gripper
    GraspCandidate g = base;
    g.kind = GraspCandidate::Kind::kSide;
    g.yaw_index = k;
    g.position = top - below_top * axis;
    g.orientation = tcpOrientation(-radial, axis.cross(-radial));
    finish(g, 0.75f + 0.25f * std::clamp(radial.dot(to_viewer), -1.0f, 1.0f));
  }

  // Top: approach along -axis, fingers reaching top_grasp_depth past the rim, which needs that
  // much body above the bottom.
  if (cylinder.height < options.top_grasp_depth + gripper.finger_tip_beyond_tcp + options.min_table_clearance) return;
  for (int k = 0; k < options.top_yaw_samples; ++k) {
    const float yaw = float(std::numbers::pi) * float(k) / float(options.top_yaw_samples);
    GraspCandidate g = base;
    g.kind = GraspCandidate::Kind::kTop;
    g.yaw_index = k;
    g.position = top - options.top_grasp_depth * axis;
    g.orientation = tcpOrientation(-axis, std::cos(yaw) * u + std::sin(yaw) * v);
    finish(g, 0.6f);  // top grasps hold less surface of a cylinder than side grasps
  }
}

void addBoxGrasps(const PointCloud& cloud, const Box& box, int index, const std::vector<int>& target,
                  const Eigen::Vector3f& viewpoint, const GraspOptions& options, GraspPlan& plan) {
  const GripperSpec& gripper = options.gripper;
  const Eigen::Vector3f up = box.axes.col(2);
  const Eigen::Vector3f top = box.center + 0.5f * box.size.z() * up;
  const float max_width = std::min(std::max(box.size.x(), box.size.y()) + gripper.clearance, gripper.max_stroke);
  const NearPoints near =
      pointsNear(cloud, target, box.center, up, reachOf(0.5f * box.size.norm(), max_width, gripper, options),
                 [&](const Eigen::Vector3f& p) { return signedDistance(box, p); });
  const Eigen::Vector3f to_viewer = towardViewer(viewpoint, box.center, up);
  const Finisher finish{gripper, options, near, box.confidence, plan};
  const float lowest = gripper.finger_width / 2 + options.min_table_clearance;
  const float below_top = std::clamp(options.tcp_below_top, 0.0f, std::max(0.0f, box.size.z() - lowest));
  // How far inside the near face the TCP may go: the fingers reach finger_length -
  // finger_tip_beyond_tcp behind it, and the palm must stay outside.
  const float palm_margin = 0.005f;
  const float max_depth = std::max(0.0f, gripper.finger_length - gripper.finger_tip_beyond_tcp - palm_margin);
  const bool top_fits =
      box.size.z() >= options.top_grasp_depth + gripper.finger_tip_beyond_tcp + options.min_table_clearance;
  const char* const kFaces[2] = {"x", "y"};
  for (int a = 0; a < 2; ++a) {  // closing across the faces normal to axis a
    const std::optional<float> opening = openingFor(box.size[a], gripper);
    if (!opening) {
      plan.rejections.push_back(describeStrokeRejection(
          "object " + std::to_string(index) + " (box), across its " + kFaces[a] + " faces",
          box.size[a] + gripper.min_clearance, gripper.max_stroke));
      continue;
    }
    const int b = 1 - a;
    const Eigen::Vector3f closing = box.axes.col(a), across = box.axes.col(b);
    GraspCandidate base;
    base.object = index;
    base.width = *opening;
    base.object_width = box.size[a];
    const float depth = std::min(0.5f * box.size[b], max_depth);
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3f outward = side == 0 ? across : -across;  // from the centre toward the gripper
      GraspCandidate g = base;
      g.kind = GraspCandidate::Kind::kSide;
      g.yaw_index = 2 * a + side;
      g.position = top - below_top * up + (0.5f * box.size[b] - depth) * outward;
      g.orientation = tcpOrientation(-outward, closing);
      finish(g, 0.75f + 0.25f * std::clamp(outward.dot(to_viewer), -1.0f, 1.0f));
    }
    if (!top_fits) continue;
    GraspCandidate g = base;
    g.kind = GraspCandidate::Kind::kTop;
    g.yaw_index = a;
    g.position = top - options.top_grasp_depth * up;
    g.orientation = tcpOrientation(-up, closing);
    finish(g, 0.7f);  // flat faces hold as well from above
  }
}

}  // namespace

std::array<FingerBox, 2> fingerBoxes(const GraspCandidate& grasp, const GripperSpec& gripper) {
  const Eigen::Vector3f half(gripper.finger_width / 2, gripper.finger_thickness / 2, gripper.finger_length / 2);
  const float z = gripper.finger_tip_beyond_tcp - gripper.finger_length / 2;
  const float y = grasp.width / 2 + gripper.finger_thickness / 2;
  return {FingerBox{Eigen::Vector3f(0, y, z), half}, FingerBox{Eigen::Vector3f(0, -y, z), half}};
}

std::array<FingerBox, 2> palmBoxes(const GraspCandidate& grasp, const GripperSpec& gripper) {
  const float tip = gripper.finger_tip_beyond_tcp, palm = gripper.palm_behind_tcp;
  const FingerBox gap{Eigen::Vector3f(0, 0, 0.5f * (tip - palm)),
                      Eigen::Vector3f(gripper.finger_width / 2, grasp.width / 2, 0.5f * (tip + palm))};
  const FingerBox body{Eigen::Vector3f(0, 0, -palm - gripper.palm_depth / 2),
                       Eigen::Vector3f(gripper.palm_width / 2, gripper.palm_span / 2, gripper.palm_depth / 2)};
  return {gap, body};
}

const char* toString(Shape shape) { return shape == Shape::kCylinder ? "cylinder" : "box"; }

void addGrasps(const PointCloud& cloud, const Detection& object, int index, const std::vector<int>& target,
               const Eigen::Vector3f& viewpoint, const GraspOptions& options, GraspPlan& plan) {
  if (object.shape == Shape::kCylinder) {
    addCylinderGrasps(cloud, object.cylinder, index, target, viewpoint, options, plan);
  } else {
    addBoxGrasps(cloud, object.box, index, target, viewpoint, options, plan);
  }
}

void sortCandidates(GraspPlan& plan) {
  std::stable_sort(plan.candidates.begin(), plan.candidates.end(),
                   [](const GraspCandidate& a, const GraspCandidate& b) { return a.score > b.score; });
}

std::vector<GraspCandidate> GraspTemporalFilter::update(const std::vector<GraspCandidate>& current) {
  std::vector<GraspCandidate> filtered = current;
  for (GraspCandidate& g : filtered) {
    for (const GraspCandidate& p : previous_) {
      if (p.object != g.object || p.kind != g.kind || p.yaw_index != g.yaw_index) continue;
      if ((p.position - g.position).norm() > max_jump_) continue;
      g.position = 0.7f * g.position + 0.3f * p.position;
      g.score = 0.7f * g.score + 0.3f * p.score;
      g.orientation = p.orientation.slerp(0.7f, g.orientation);
      break;
    }
  }
  std::stable_sort(filtered.begin(), filtered.end(),
                   [](const GraspCandidate& a, const GraspCandidate& b) { return a.score > b.score; });
  previous_ = filtered;
  return filtered;
}

}  // namespace graspsim::perception
