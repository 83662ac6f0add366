// SceneInstance: one concrete draw of a Scenario for a given seed.
//
//   SceneInstance inst = sample(s, seed);   // throws SampleError
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace graspsim::scenario {

struct ObjectInstance {
  std::string name;   // the spec's name, or name_1 .. name_n for the copies of a counted one
  int spec = -1;      // index of its ObjectSpec in scenario.objects
  ShapeKind shape = ShapeKind::kCylinder;
  double radius = 0.0;                                     // cylinder, m
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // box full extents x, y, z; mesh bounds, m
  double height = 0.0;                                     // z extent, m
  std::shared_ptr<const ObjectMesh> mesh;                  // mesh
  double scale = 1.0;                                      // mesh: file units to m
  double mass = 0.0;
  double friction = 1.0;  // sliding, of its contacts with the pads and the table (sim::Scene)
  // The body frame: a cylinder's and a box's at the geometric centre, a mesh's at the file's
  // origin (scaled), so that its lowest vertex rests on the table.
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::array<float, 4> rgba{};
  // Welded to the world (no free joint). A planner's static obstacles are fixed: MuJoCo never
  // tests two bodies welded to the world against each other, so object-table pairs cost nothing.
  bool fixed = false;
};

struct CameraInstance {
  std::string name;
  int width = 640, height = 480;
  double fovy_deg = 58.0;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // optical frame (z forward, y down)
  double near = 0.05, far = 5.0;
  bool shadows = false;
  CameraNoise noise;
};

struct SceneInstance {
  const Scenario* scenario = nullptr;  // what it was drawn from (outlives the instance)
  uint64_t seed = 0;
  double table_thickness = 0.05;  // m, below the top; a planner makes it solid to the floor
  double table_top_padding = 0.0; // m the top is raised by (a planner's margin above it)
  bool floor = true;              // a planner whose table reaches the floor needs no floor
  std::vector<ObjectInstance> objects;
  std::vector<CameraInstance> cameras;
  int targetIndex() const;  // index of task.target in objects
};

class SampleError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Deterministic: the same scenario and seed give the same instance. Objects are placed by
// bounded rejection sampling so that their footprints do not overlap and lie on the table;
// throws SampleError naming the object when that fails.
//
// The engine is std::mt19937_64 seeded with deriveSeed(seed, SeedStream::kSceneSample, 0)
// (sim/seeds.h). Draw order: each object in file order: first, for an object with a count
// [lo, hi], the number of copies n (std::uniform_int_distribution<int>(lo, hi); nothing when
// lo == hi); then for each of its n copies (the one object when it has no count): radius and
// height (cylinder), size x, y, z (box) or scale (mesh), mass (or a mesh's density), friction,
// then y, x (in this order) per
// placement try, then yaw; then each camera in file order: position x, y, z, then look_at x,
// y, z. A normal is truncated to its validated support (mean +- 3 sigma) by redrawing; fixed
// values draw nothing.
SceneInstance sample(const Scenario& scenario, uint64_t seed);

// Orientation of a camera's optical frame (x right, y down, z forward) at `eye` looking at
// `target` (which must differ from eye), with world up (+z) as image up; looking straight
// down or up, world +x is image up.
Eigen::Matrix3d lookAtRotation(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

}  // namespace graspsim::scenario
