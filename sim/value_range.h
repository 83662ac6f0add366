// An allowed interval of numeric values, as the scenario schema states it: Range{0, kInf,
// true} is "> 0". Shared by the YAML diagnostics layer and the stage catalogue.
#pragma once

#include <limits>
#include <string>

namespace graspsim::sim {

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
inline constexpr Range kPixels{0.0, 65536.0, true, false};  // keeps width/height in an int

}  // namespace graspsim::sim
