// Parallel-jaw grasp candidates on detected cylinders.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "perception/cloud.h"
#include "perception/cylinder.h"

namespace graspsim::perception {

struct GripperSpec {
  float max_stroke = 0.085f, min_stroke = 0.0f;  // m, opening between the finger pads
  float clearance = 0.006f;  // m added to the diameter for the approach (a 77.5 mm mug still fits)
  // Objects within the stroke but closer to it than `clearance` are approached fully open as
  // long as this much is left; wider ones are rejected. (pick_cylinder's cans reach 80 mm: with
  // 6 mm required, 2 of 100 seeds had no grasp, the oracle picked them fully open.)
  float min_clearance = 0.003f;
  float finger_length = 0.045f;    // m, along the approach, from the palm to the tip
  float finger_tip_beyond_tcp = 0.01f;  // m the tips reach past the TCP along the approach
  float finger_width = 0.02f;      // m, along the TCP x axis
  float finger_thickness = 0.01f;  // m, along the closing direction
};

struct GraspOptions {
  GripperSpec gripper;
  int side_yaw_samples = 16;       // side grasps evenly spaced around the axis
  int top_yaw_samples = 4;         // closing directions of top grasps (over a half turn)
  float tcp_below_top = 0.05f;     // m, side-grasp TCP below the top, clamped inside the body
  float top_grasp_depth = 0.02f;   // m the TCP goes below the top in a top grasp
  float min_table_clearance = 0.005f;  // m between finger tips and the bottom of the body
  float clearance_for_full_score = 0.02f;  // m free space around the fingers that scores 1
};

// TCP frame: z = approach (from the gripper toward the object), y = finger closing direction,
// x = y cross z. Pose in the cloud's frame.
struct GraspCandidate {
  enum class Kind { kSide, kTop };
  Kind kind = Kind::kSide;
  int cylinder = -1;    // index into the cylinders passed in
  int yaw_index = 0;    // sample index around the axis (stable across frames)
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  float width = 0;      // m, opening before closing (2 r + clearance)
  float clearance = 0;  // m, free space between the finger boxes and non-target points (capped)
  float score = 0;      // [0, 1] from detection confidence, clearance and approach
  Eigen::Vector3f approach() const { return orientation * Eigen::Vector3f::UnitZ(); }
  Eigen::Vector3f closing() const { return orientation * Eigen::Vector3f::UnitY(); }
  std::array<float, 4> quaternionWxyz() const {
    return {orientation.w(), orientation.x(), orientation.y(), orientation.z()};
  }
};

// Box in the TCP frame: centre and half extents.
struct FingerBox {
  Eigen::Vector3f center, half_extent;
};

// The two finger boxes of a candidate opened to its width, in the TCP frame.
std::array<FingerBox, 2> fingerBoxes(const GraspCandidate& grasp, const GripperSpec& gripper);

struct GraspPlan {
  std::vector<GraspCandidate> candidates;  // best first
  std::vector<std::string> rejections;     // why a cylinder or candidate was dropped
};

// Candidates for cylinder `index`: side grasps around the axis and top grasps where the height
// allows. `target` are the cloud indices of the object's own points (they may touch the
// fingers); every other finite cloud point, the table included, must stay out of the finger
// boxes. `viewpoint` prefers approaches from the sensor's side (better-observed surface).
void addCylinderGrasps(const PointCloud& cloud, const Cylinder& cylinder, int index, const std::vector<int>& target,
                       const Eigen::Vector3f& viewpoint, const GraspOptions& options, GraspPlan& plan);

// Sorts candidates by score, best first (stable: equal scores keep generation order).
void sortCandidates(GraspPlan& plan);

// Temporal smoothing across frames: a candidate matching one of the previous frame (same
// cylinder slot, kind and yaw sample, TCP within max_jump) becomes 0.7 current + 0.3 previous
// (position, score, orientation by slerp).
class GraspTemporalFilter {
 public:
  explicit GraspTemporalFilter(float max_jump = 0.03f) : max_jump_(max_jump) {}
  std::vector<GraspCandidate> update(const std::vector<GraspCandidate>& current);

 private:
  float max_jump_;
  std::vector<GraspCandidate> previous_;
};

}  // namespace graspsim::perception
