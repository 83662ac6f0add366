// The table and objects sections: the table top, and each object's shape, size, mass, friction,
// pose and colour (drawn per episode), an optional count of copies.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "common/source_loc.h"

namespace graspsim::scenario {

using common::Distribution;
using common::SourceLoc;

enum class ShapeKind { kCylinder, kBox, kMesh };
inline constexpr common::EnumNames<ShapeKind, 3> kShapeNames{
    {{ShapeKind::kCylinder, "cylinder"}, {ShapeKind::kBox, "box"}, {ShapeKind::kMesh, "mesh"}}};
static_assert(common::coversInOrder(kShapeNames));
inline const char* shapeName(ShapeKind shape) { return common::nameOf(kShapeNames, shape); }

struct ObjectMesh;  // scenario/object_mesh.h

struct ObjectSpec {
  std::string name;
  ShapeKind shape = ShapeKind::kCylinder;
  Distribution radius;                 // cylinder, m
  // z extent, m: given for a cylinder and a box; a mesh's follows from its file and scale
  Distribution height;
  std::array<Distribution, 2> size_xy; // box x and y extent, m
  // mesh: its geometry (read and checked at load) and a uniform scale from file units to metres
  std::shared_ptr<const ObjectMesh> mesh;
  std::vector<std::string> mesh_files;  // mesh: its file, then its collision parts (absolute)
  Distribution scale = Distribution::fixed(1.0);
  Distribution mass;                   // kg; a mesh's may instead come from `density`
  std::optional<Distribution> density; // mesh, kg/m^3: mass = density x the solid's volume
  Distribution friction;               // sliding friction of its contacts with the pads and the table
  std::array<Distribution, 2> xy;      // position of the base centre on the table top, world m
  Distribution yaw_deg;                // rotation about world z
  std::array<float, 4> rgba{0.8f, 0.2f, 0.2f, 1.0f};
  // `count: [lo, hi]` (1 <= lo <= hi): the number of copies is drawn uniformly in [lo, hi]
  // per episode and the copies are named name_1 .. name_n. Absent: one object named `name`.
  std::optional<std::array<int, 2>> count;
  SourceLoc loc;
};

struct TableSpec {
  std::array<double, 2> size{0.8, 1.2};        // x and y extent, m
  std::array<double, 2> center_xy{0.45, 0.0};  // world, m
  double height = 0.0;                          // z of the table top, m
  SourceLoc loc;
};

}  // namespace graspsim::scenario
