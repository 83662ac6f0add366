// What an episode perceives and proposes, and the two extension points over it: a Detector
// (a look's cloud to detected objects) and a GraspGenerator (the target's detection to grasp
// candidates). Every pose and point is in the world frame, metres. docs/api.md has examples.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace graspsim {

// A point cloud. Organized (one camera's image: width x height points, row-major, row 0 on
// top, NaN where the pixel has no return or shows the robot) or not (height 1: clouds fused
// from several cameras, whose first points are the first camera's pixels in image order).
struct PointCloud {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<std::array<uint8_t, 3>> colors;  // empty, or one RGB per point
  bool organized() const { return height > 1; }
  std::size_t size() const { return points.size(); }
};

// A camera of the look: its pinhole intrinsics (pixel (u, v)'s centre is at u = fx x/z + cx,
// v = fy y/z + cy for an optical-frame point) and the pose of its optical frame in the world
// (x right, y down, z forward).
struct CameraView {
  std::string name;
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
};

enum class Shape { kCylinder, kBox };

// One detected object: a shape standing on the table.
struct Detection {
  Shape shape = Shape::kCylinder;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  // Columns x, y, z of the object's frame; z is up: a cylinder's axis, a box's third axis.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  // Full extents along the axes; a cylinder's are its diameter, its diameter and its height.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double confidence = 0;   // [0, 1]
  int cluster = -1;        // its points: an index into Detections::clusters
  std::vector<int> inliers;  // the cloud points on its model's surface (its colour is theirs)
  double explained = 0;    // the fraction of its cluster's points within the surface tolerance
  std::string model;       // how it was found: "side fit", "faces", "my_net", ...
  std::map<std::string, double> quality;  // the detector's own figures ("rms_m", ...), printed by perceive

  double radius() const { return 0.5 * size.x(); }  // a cylinder's
  double height() const { return size.z(); }
};

// What a detector found in a look.
struct Detections {
  // Groups of points (cloud indices) above the table, each an object or objects touching: the
  // planner avoids every cluster no detection explains as the box that bounds it.
  std::vector<std::vector<int>> clusters;
  std::vector<Detection> objects;  // at most one per cluster
  std::vector<std::string> notes;  // how each cluster was explained, or why not
};

// The table the objects stand on: its top's height and its extent in x and y.
struct TableView {
  double height = 0;
  Eigen::Vector2d center = Eigen::Vector2d::Zero(), size = Eigen::Vector2d::Zero();
};

struct DetectionRequest {
  const PointCloud& cloud;                  // the look's cloud, the robot's own points NaN
  const std::vector<Eigen::Vector3f>& normals;  // one per point, toward its camera; NaN where unknown
  const std::vector<CameraView>& cameras;   // the cameras fused into the cloud, in its order
  const TableView& table;
  uint64_t seed;  // for a randomized detector: from the episode's seed and the look's number
};

// Builds detections from a look. One instance per episode (from the registry's factory); it
// may keep state from look to look within the episode.
class Detector {
 public:
  virtual ~Detector() = default;
  virtual Detections detect(const DetectionRequest& request) = 0;
};

// A parallel-jaw grasp: the TCP's pose in the world when the fingers close, its z axis the
// approach (from the gripper toward the object: the planner moves in along it and lifts out),
// its y axis the closing direction between the fingers.
struct GraspCandidate {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double width = 0;  // m, the object across the closing direction: the gap between the pads once closed
  double score = 0;  // [0, 1], higher is better: the planner tries candidates best first
  Eigen::Vector3d approach() const { return pose.linear().col(2); }
  Eigen::Vector3d closing() const { return pose.linear().col(1); }
};

// What the planner knows of an object, to avoid it.
struct SceneObject {
  std::string name;
  Shape shape = Shape::kBox;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre; z up
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // as Detection::size
};

// The gripper the candidates are for (the bundled parallel-jaw one's figures, m).
struct GripperView {
  double max_stroke = 0;   // widest opening between the pads
  double finger_length = 0, finger_width = 0, finger_thickness = 0;
};

struct GraspRequest {
  const Detection& target;       // the object the task picks
  int target_index;              // its index in detections.objects
  const Detections& detections;  // everything the look found
  const PointCloud& cloud;
  const std::vector<CameraView>& cameras;
  const TableView& table;
  const std::vector<SceneObject>& scene;  // what the planner avoids (the target among them)
  const GripperView& gripper;
  Eigen::Isometry3d robot_base;  // the arm's base frame: what a grasp must be within reach of
  uint64_t seed;
};

// Proposes grasp candidates for the target. One instance per episode (from the registry's
// factory). The planner is given the best 24 by score; none is the outcome no_grasp, with the
// generator's notes in its message.
class GraspGenerator {
 public:
  virtual ~GraspGenerator() = default;
  virtual std::vector<GraspCandidate> generate(const GraspRequest& request) = 0;

  // Why candidates were dropped, for a person: read after generate(), cleared before it.
  const std::vector<std::string>& notes() const { return notes_; }
  void clearNotes() { notes_.clear(); }

 protected:
  void note(std::string why) { notes_.push_back(std::move(why)); }

 private:
  std::vector<std::string> notes_;
};

}  // namespace graspsim
