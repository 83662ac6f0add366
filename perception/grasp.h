// Detected objects and parallel-jaw grasp candidates on them.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "perception/box.h"
#include "perception/cloud.h"
#include "perception/cylinder.h"

namespace graspsim::perception {

enum class Shape { kCylinder, kBox };
const char* toString(Shape shape);  // "cylinder", "box"

// One detected object: the model that explains its cluster best.
struct Detection {
  Shape shape = Shape::kCylinder;
  Cylinder cylinder;   // when shape is kCylinder
  Box box;             // when shape is kBox (box.from_principal_axes: the fallback)
  int cluster = -1;    // index into the pipeline's clusters; -1 for a stand-in (the oracle's truth)
  float explained = 0; // fraction of the cluster's points within the surface tolerance
  std::string model;   // how it was found: "side fit", "top disc", "faces", "principal axes", "truth"
  static Detection of(Cylinder c, std::string how) {
    Detection d;
    d.cylinder = std::move(c);
    d.model = std::move(how);
    return d;
  }
  static Detection of(Box b, std::string how) {
    Detection d;
    d.shape = Shape::kBox;
    d.box = std::move(b);
    d.model = std::move(how);
    return d;
  }
  const std::vector<int>& inliers() const { return shape == Shape::kCylinder ? cylinder.inliers : box.inliers; }
  float confidence() const { return shape == Shape::kCylinder ? cylinder.confidence : box.confidence; }
  Eigen::Vector3f center() const { return shape == Shape::kCylinder ? cylinder.center : box.center; }
  Eigen::Vector3f up() const { return shape == Shape::kCylinder ? cylinder.axis : Eigen::Vector3f(box.axes.col(2)); }
  // Signed distance from p to the model's surface, negative inside.
  float signedDistance(const Eigen::Vector3f& p) const {
    return shape == Shape::kCylinder ? perception::signedDistance(cylinder, p) : perception::signedDistance(box, p);
  }
  float height() const { return shape == Shape::kCylinder ? cylinder.height : box.size.z(); }
};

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
  // The palm the fingers stand on (the bundled gripper_palm): its face this far behind the TCP
  // along the approach, this deep, this wide along x and this long along the closing direction.
  float palm_behind_tcp = 0.045f;
  float palm_depth = 0.04f;
  float palm_width = 0.05f;
  float palm_span = 0.13f;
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
  int object = -1;      // index into the detections passed in
  int yaw_index = 0;    // sample index around the axis, or of the box face pair (stable across frames)
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  float width = 0;      // m, opening before closing (object width + clearance)
  float object_width = 0;  // m, the object across the closing direction: the pads' gap once closed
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
// The rest of the gripper near the object, in the TCP frame: the gap between the fingers from
// their tips back to the palm, and the palm. A candidate is dropped when a point of the object's
// cluster more than kForeignBeyondModel outside its model, or the 3 cm below it that the camera
// cannot see, lies in one of these or a finger box or within 5 mm of it: a mug's handle between
// the fingers, a bottle's neck under the palm of a grasp from above.
std::array<FingerBox, 2> palmBoxes(const GraspCandidate& grasp, const GripperSpec& gripper);
inline constexpr float kForeignBeyondModel = 0.008f;  // m

struct GraspPlan {
  std::vector<GraspCandidate> candidates;  // best first
  std::vector<std::string> rejections;     // why an object or candidate was dropped
};

// Candidates for detection `index`. A cylinder: side grasps around the axis and top grasps
// where the height allows. A box: across each pair of opposite side faces that fits the stroke,
// approached horizontally from both other faces and from above. `target` are the cloud indices
// of the object's own points (they may touch the fingers); every other finite cloud point, the
// table included, must stay out of the finger boxes. `viewpoint` prefers approaches from the
// sensor's side (better-observed surface). A candidate's score is 0.5 confidence + 0.3
// clearance + 0.2 approach: the principal-axes fallback (confidence 0) scores at most 0.5.
void addGrasps(const PointCloud& cloud, const Detection& object, int index, const std::vector<int>& target,
               const Eigen::Vector3f& viewpoint, const GraspOptions& options, GraspPlan& plan);

// Sorts candidates by score, best first (stable: equal scores keep generation order).
void sortCandidates(GraspPlan& plan);

// Temporal smoothing across frames: a candidate matching one of the previous frame (same
// object slot, kind and yaw sample, TCP within max_jump) becomes 0.7 current + 0.3 previous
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
