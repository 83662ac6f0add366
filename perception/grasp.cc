#include "perception/grasp.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

std::string describeStrokeRejection(int index, float width, float max_stroke) {
  char text[160];
  std::snprintf(text, sizeof(text),
                "cylinder %d: width %.1f mm (2 r + minimum clearance) exceeds the gripper stroke %.1f mm", index,
                1000 * width, 1000 * max_stroke);
  return text;
}

}  // namespace

std::array<FingerBox, 2> fingerBoxes(const GraspCandidate& grasp, const GripperSpec& gripper) {
  const Eigen::Vector3f half(gripper.finger_width / 2, gripper.finger_thickness / 2, gripper.finger_length / 2);
  const float z = gripper.finger_tip_beyond_tcp - gripper.finger_length / 2;
  const float y = grasp.width / 2 + gripper.finger_thickness / 2;
  return {FingerBox{Eigen::Vector3f(0, y, z), half}, FingerBox{Eigen::Vector3f(0, -y, z), half}};
}

void addCylinderGrasps(const PointCloud& cloud, const Cylinder& cylinder, int index, const std::vector<int>& target,
                       const Eigen::Vector3f& viewpoint, const GraspOptions& options, GraspPlan& plan) {
  const GripperSpec& gripper = options.gripper;
  const float tightest = 2 * cylinder.radius + gripper.min_clearance;
  const float width = std::min(2 * cylinder.radius + gripper.clearance, gripper.max_stroke);
  if (tightest > gripper.max_stroke || width < gripper.min_stroke) {
    plan.rejections.push_back(describeStrokeRejection(index, tightest, gripper.max_stroke));
    return;
  }
  const Eigen::Vector3f& axis = cylinder.axis;
  const Eigen::Vector3f top = cylinder.center + 0.5f * cylinder.height * axis;
  // Every finger box lies within this distance of the centre (TCPs are on the axis, inside the
  // extent), so farther points need no check.
  const float reach = 0.5f * cylinder.height + width / 2 + gripper.finger_thickness + gripper.finger_length +
                      gripper.finger_width + options.clearance_for_full_score;
  const std::vector<Eigen::Vector3f> obstacles = obstaclesNear(cloud, target, cylinder.center, reach);
  const auto [u, v] = radialBasis(axis);
  Eigen::Vector3f to_viewer = viewpoint - cylinder.center;
  to_viewer = (to_viewer - to_viewer.dot(axis) * axis).normalized();

  auto finish = [&](GraspCandidate g, float approach_score) {
    g.cylinder = index;
    g.width = width;
    g.clearance = fingerClearance(g, gripper, obstacles, options.clearance_for_full_score);
    if (g.clearance <= 0) return;  // a finger box holds a foreign point (table, other object)
    g.score = 0.5f * cylinder.confidence + 0.3f * g.clearance / options.clearance_for_full_score + 0.2f * approach_score;
    plan.candidates.push_back(g);
  };

  // Side: TCP on the axis, tcp_below_top under the top, but the finger tips (which reach below
  // the TCP by finger_width / 2 across the body) stay above the bottom.
  const float lowest = gripper.finger_width / 2 + options.min_table_clearance;
  const float below_top = std::clamp(options.tcp_below_top, 0.0f, std::max(0.0f, cylinder.height - lowest));
  for (int k = 0; k < options.side_yaw_samples; ++k) {
    const float yaw = 2 * float(M_PI) * float(k) / float(options.side_yaw_samples);
    const Eigen::Vector3f radial = std::cos(yaw) * u + std::sin(yaw) * v;  // from the axis toward the gripper
    GraspCandidate g;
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
    const float yaw = float(M_PI) * float(k) / float(options.top_yaw_samples);
    GraspCandidate g;
    g.kind = GraspCandidate::Kind::kTop;
    g.yaw_index = k;
    g.position = top - options.top_grasp_depth * axis;
    g.orientation = tcpOrientation(-axis, std::cos(yaw) * u + std::sin(yaw) * v);
    finish(g, 0.6f);  // top grasps hold less surface of a cylinder than side grasps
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
      if (p.cylinder != g.cylinder || p.kind != g.kind || p.yaw_index != g.yaw_index) continue;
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
