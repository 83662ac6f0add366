// An allowed interval of numeric values, as the scenario schema states it: Range{0, kInf,
// true} is "> 0". Shared by the YAML diagnostics layer and the stage catalogue.
#pragma once

#include <limits>
#include <string>

namespace graspsim::common {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Range {
  double min = -kInf;
  double max = kInf;
  bool min_open = false;
  bool max_open = false;

  bool contains(double v) const {
    const bool above = min_open ? v > min : v >= min;
    const bool below = max_open ? v < max : v <= max;
    return above && below;
  }
  std::string str() const;  // "> 0", "in (0, 100]"
};

inline constexpr Range kAnyValue{};
inline constexpr Range kPositive{0.0, kInf, true, false};
inline constexpr Range kNonNegative{0.0, kInf, false, false};
inline constexpr Range kUnit{0.0, 1.0, false, false};
inline constexpr Range kFraction{0.0, 1.0, false, true};
inline constexpr Range kForce{0.0, 100.0, true, false};  // the gripper model's limit
inline constexpr Range kFieldOfView{0.0, 180.0, true, true};
// Image sides: OSMesa's offscreen buffer fails beyond a few thousand pixels (16384 did), and a
// 4K sensor is 3840 wide.
inline constexpr Range kPixels{1.0, 4096.0, false, false};

// Physical bounds, so that nothing that passes validation fails in MuJoCo (a mass below
// mjMINVAL) or sends the planner into a search it cannot finish (a table 1e9 m up). They are
// the scale of a table-top grasp, with room.
inline constexpr Range kObjectRadius{0.001, 1.0, false, false};  // m
inline constexpr Range kObjectLength{0.002, 2.0, false, false};  // m: a height or a box side
inline constexpr Range kObjectMass{0.001, 100.0, false, false};  // kg
inline constexpr Range kFriction{0.0, 10.0, true, false};        // sliding coefficient
inline constexpr Range kTableSide{0.05, 10.0, false, false};     // m
inline constexpr Range kWorldCoordinate{-10.0, 10.0, false, false};  // m: positions in the cell
inline constexpr Range kAngleDeg{-720.0, 720.0, false, false};       // yaw angles
inline constexpr Range kFrameOffset{-2.0, 2.0, false, false};        // m: a frame in a robot body
// Joint PD gains: N m/rad and N m s/rad. Far above any arm's tuning: the bound only keeps the
// products finite (the controller clamps the torques to the actuators' limits).
inline constexpr Range kJointStiffness{0.0, 1e6, true, false};
inline constexpr Range kJointDamping{0.0, 1e5, false, false};

}  // namespace graspsim::common
