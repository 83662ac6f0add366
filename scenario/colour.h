// How graspsim tells objects apart by colour, for perception's target matching (runner) and the
// scenario check that the target can be told apart (scenario/scenario): the chromaticity of a colour
// once its white part (the smallest channel) is removed. Shading scales a colour, a highlight
// adds white and a bright light clips a channel (a red lid lit from above renders as
// 255, 140, 122): the plain chromaticity moves by 0.19 there, this signature by 0.07.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace graspsim::scenario {

// Colours whose signatures are farther apart than this are different objects' colours.
inline constexpr double kMaxSameColourDistance = 0.12;

// The signature of a colour (any scale): greys, with less than 10% of colour, are all
// (1/3, 1/3, 1/3); other colours have a zero channel and sum to 1.
inline Eigen::Vector3d colourSignature(double r, double g, double b) {
  const double hi = std::max({r, g, b}), lo = std::min({r, g, b});
  if (!(hi > 0) || hi - lo < 0.1 * hi) return Eigen::Vector3d::Constant(1.0 / 3);
  const Eigen::Vector3d colour(r - lo, g - lo, b - lo);
  return colour / colour.sum();
}

inline double colourDistance(const Eigen::Vector3d& rgb_a, const Eigen::Vector3d& rgb_b) {
  return (colourSignature(rgb_a.x(), rgb_a.y(), rgb_a.z()) - colourSignature(rgb_b.x(), rgb_b.y(), rgb_b.z())).norm();
}

}  // namespace graspsim::scenario
