#include "scenario/colour.h"

#include <gtest/gtest.h>

namespace graspsim::scenario {
namespace {

const Eigen::Vector3d kRed(0.85, 0.25, 0.20);  // scenarios/pick_cylinder.yaml's can

// What rendering does to a colour: shading scales it, a highlight adds white, a bright light
// clips a channel. The bundled can's lid, lit from straight above, renders as 255, 140, 122.
TEST(ColourTest, ShadingHighlightsAndClippingKeepAColour) {
  EXPECT_LT(colourDistance(kRed, 0.4 * kRed), 1e-12);
  EXPECT_LT(colourDistance(kRed, 0.6 * kRed + Eigen::Vector3d::Constant(0.3)), 1e-12);
  const Eigen::Vector3d lid = Eigen::Vector3d(255, 140, 122) / 255;
  EXPECT_LT(colourDistance(kRed, lid), kMaxSameColourDistance);
  // The plain chromaticity would have missed it.
  EXPECT_GT((lid / lid.sum() - kRed / kRed.sum()).norm(), kMaxSameColourDistance);
}

TEST(ColourTest, TheBundledColoursAreApart) {
  const Eigen::Vector3d blue(0.20, 0.45, 0.80), green(0.30, 0.70, 0.30), orange(0.90, 0.60, 0.15);
  for (const Eigen::Vector3d& other : {blue, green, orange}) {
    EXPECT_GT(colourDistance(kRed, other), kMaxSameColourDistance) << other.transpose();
  }
  EXPECT_GT(colourDistance(blue, green), kMaxSameColourDistance);
}

TEST(ColourTest, GreysAreOneColourApartFromColours) {
  EXPECT_LT(colourDistance(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(0.9, 0.92, 0.88)), 1e-12);
  EXPECT_GT(colourDistance(Eigen::Vector3d(0.5, 0.5, 0.5), kRed), kMaxSameColourDistance);
  EXPECT_LT(colourDistance(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 0.5, 0.5)), 1e-12) << "black is a grey";
}

}  // namespace
}  // namespace graspsim::scenario
