// runner/judge on its own: each verdict read off a real simulated world in a state set up here
// (grasp_scene.h), against displacements known by construction. The pads are closed on a can
// welded to the world, so that a held state stays put; a free can is moved by its joint to
// where a verdict's threshold is.
#include "runner/judge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>

#include "grasp_scene.h"
#include "sim/checks.h"

namespace graspsim::runner {
namespace {

using testing::canAt;
using testing::graspScenario;
using testing::kCanRadius;

class JudgeTest : public ::testing::Test {
 protected:
  // The scene with the can `offset` (world) from the TCP's axis, welded to the world or free.
  void build(const Eigen::Vector2d& offset, bool fixed) {
    scenario::ObjectInstance can = canAt(sc_, offset);
    can.fixed = fixed;
    scene_ = sim::Scene::compile(sim::testing::instanceOf(sc_, {can}));
    world_ = std::make_unique<sim::World>(scene_);
    world_->forward();
  }

  // Closes the gripper with the scenario's force for `seconds`, the arm held at home.
  void close(double seconds = 0.6) {
    sim::Controller controller(*scene_);
    controller.hold(world_->armQ());
    controller.setGripper(sim::GripperMode::kClose, sc_.gripper.grip_force);
    const long steps = std::lround(seconds / scene_->model()->opt.timestep);
    for (long k = 0; k < steps; ++k) sim::controlStep(*world_, controller);
    world_->forward();
  }

  // Moves the free can to X_WO (its free joint: position, then the quaternion w, x, y, z).
  void placeCan(const Eigen::Isometry3d& X_WO) {
    mjData* d = world_->data();
    const int q = scene_->ids().object_qpos[0];
    const Eigen::Quaterniond r(X_WO.linear());
    for (int i = 0; i < 3; ++i) d->qpos[q + i] = X_WO.translation()[i];
    d->qpos[q + 3] = r.w();
    d->qpos[q + 4] = r.x();
    d->qpos[q + 5] = r.y();
    d->qpos[q + 6] = r.z();
    world_->forward();
  }

  // The direction, in the world, from the TCP to the left pad.
  Eigen::Vector2d towardLeftPad() const {
    const int g = scene_->ids().pad_left_geom;
    const Eigen::Vector3d pad(world_->data()->geom_xpos + 3 * g);
    return (pad - world_->tcpPose().translation()).head<2>().normalized();
  }

  scenario::Scenario sc_ = graspScenario();
  std::shared_ptr<const sim::Scene> scene_;
  std::unique_ptr<sim::World> world_;
};

TEST_F(JudgeTest, PadsClosedOnTheTargetAreAGrasp) {
  build({0, 0}, true);
  close();
  ASSERT_TRUE(sim::padContacts(*world_, 0).both());
  EXPECT_EQ(judgeClosed(*world_, 0), std::nullopt);
  EXPECT_EQ(judgeHeld(*world_, 0, 0.0, sc_.success.max_slip), std::nullopt);
  EXPECT_NEAR(world_->gripperWidth(), 2 * kCanRadius, 2e-3);
}

TEST_F(JudgeTest, ClosingOnNothingIsPadsMissedNamingNeitherPad) {
  build({0.12, 0}, true);
  close();
  const std::optional<FailureCause> f = judgeClosed(*world_, 0);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kPadsMissed);
  EXPECT_EQ(f->stage, "") << "the caller names the stage";
  EXPECT_NE(f->message.find("after closing, neither pad touches 'can' (width "), std::string::npos) << f->message;
}

// A welded can off-centre toward one pad: that pad stops on it (the fingers move together) and
// the other stays short. The message names the pad that does not touch, on each side.
TEST_F(JudgeTest, OnlyOnePadOnTheTargetNamesThePadThatMisses) {
  for (const double side : {1.0, -1.0}) {
    SCOPED_TRACE(side);
    build({0, 0}, true);
    const Eigen::Vector2d left = towardLeftPad();
    build(side * 0.012 * left, true);  // 12 mm toward the left pad (side 1) or the right one
    close();
    const sim::PadContacts pads = sim::padContacts(*world_, 0);
    ASSERT_NE(pads.left, pads.right) << "one pad only";
    ASSERT_EQ(pads.left, side > 0);
    const std::optional<FailureCause> f = judgeClosed(*world_, 0);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->reason, FailureReason::kPadsMissed);
    const std::string missing = side > 0 ? "the right pad does not touch 'can'" : "the left pad does not touch 'can'";
    EXPECT_NE(f->message.find(missing), std::string::npos) << f->message;
    // Held so, the can is not between both pads: dropped, whatever the slip.
    const std::optional<FailureCause> held = judgeHeld(*world_, 0, 0.0, sc_.success.max_slip);
    ASSERT_TRUE(held);
    EXPECT_EQ(held->reason, FailureReason::kDropped);
    EXPECT_EQ(held->message, "'can' is no longer between both pads");
  }
}

// Both pads on something 1.5 mm thin: the fingers have closed (below 2 mm), which is no grasp;
// 3 mm is.
TEST_F(JudgeTest, FingersClosedOnAThinPlateAreNoGraspBelowTwoMillimetres) {
  for (const double thickness : {0.0015, 0.003}) {
    SCOPED_TRACE(thickness);
    build({0, 0}, true);
    const Eigen::Vector2d left = towardLeftPad();
    scenario::ObjectInstance plate = canAt(sc_);
    plate.name = "plate";
    plate.shape = scenario::ShapeKind::kBox;
    plate.fixed = true;
    plate.size = Eigen::Vector3d(0.03, thickness, testing::kCanHeight);  // thin across the closing direction
    plate.height = plate.size.z();
    plate.X_WO.linear() =
        Eigen::AngleAxisd(std::atan2(left.y(), left.x()) - std::numbers::pi / 2, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    scene_ = sim::Scene::compile(sim::testing::instanceOf(sc_, {plate}));
    world_ = std::make_unique<sim::World>(scene_);
    world_->forward();
    close();
    ASSERT_TRUE(sim::padContacts(*world_, 0).both()) << "width " << world_->gripperWidth();
    const std::optional<FailureCause> f = judgeClosed(*world_, 0);
    if (world_->gripperWidth() < 0.002) {
      ASSERT_TRUE(f) << "width " << world_->gripperWidth();
      EXPECT_NE(f->message.find("the fingers closed completely on 'plate'"), std::string::npos) << f->message;
    } else {
      EXPECT_EQ(f, std::nullopt) << f->message;
    }
    EXPECT_EQ(world_->gripperWidth() < 0.002, thickness < 0.002) << "width " << world_->gripperWidth();
  }
}

TEST_F(JudgeTest, SlipBeyondTheLimitWhileHeldIsSlipped) {
  build({0, 0}, true);
  close();
  EXPECT_EQ(judgeHeld(*world_, 0, 0.005, 0.005), std::nullopt) << "at the limit is within it";
  const std::optional<FailureCause> f = judgeHeld(*world_, 0, 0.0061, 0.005);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kSlipped);
  EXPECT_EQ(f->message, "'can' moved 6.1 mm in the gripper (limit 5.0 mm)");
}

// The lift is the target's height now less its height at the grasp: a grasp height 120 mm below
// the can gives a lift of 120 mm, which passes 100 mm and fails 130 mm.
TEST_F(JudgeTest, ThePickMeasuresTheLiftAgainstTheGraspHeight) {
  build({0, 0}, true);
  close();
  const double z = world_->objectPose(0).translation().z();
  scenario::SuccessSpec success;
  success.min_lift = 0.10;
  success.max_slip = 0.005;
  std::map<std::string, double> metrics;
  EXPECT_EQ(judgePick(*world_, 0, success, 0.002, z - 0.12, metrics), std::nullopt);
  EXPECT_NEAR(metrics.at("lift_height_m"), 0.12, 1e-12);
  EXPECT_EQ(metrics.at("max_slip_m"), 0.002);
  success.min_lift = 0.13;
  const std::optional<FailureCause> low = judgePick(*world_, 0, success, 0.002, z - 0.12, metrics);
  ASSERT_TRUE(low);
  EXPECT_EQ(low->reason, FailureReason::kNotLifted) << "held within the slip limit: short, not slipped";
  EXPECT_EQ(low->layer(), FailureLayer::kPhysics);
  EXPECT_EQ(low->message, "'can' held (slip 2.0 mm) but lifted 120.0 mm (at least 130.0 mm required)");
  // Lowered since the grasp: a negative lift, not its size.
  metrics.clear();
  ASSERT_TRUE(judgePick(*world_, 0, success, 0.0, z + 0.05, metrics));
  EXPECT_NEAR(metrics.at("lift_height_m"), -0.05, 1e-12);
  // Slip is judged before the lift, with the success spec's limit, and the metrics still written.
  success.min_lift = 0.10;
  metrics.clear();
  const std::optional<FailureCause> slipped = judgePick(*world_, 0, success, 0.008, z - 0.12, metrics);
  ASSERT_TRUE(slipped);
  EXPECT_EQ(slipped->reason, FailureReason::kSlipped);
  EXPECT_NE(slipped->message.find("moved 8.0 mm in the gripper"), std::string::npos) << slipped->message;
  EXPECT_EQ(metrics.at("max_slip_m"), 0.008);
}

TEST_F(JudgeTest, APickWithTheTargetOutOfThePadsIsDropped) {
  build({0.12, 0}, true);
  close();
  std::map<std::string, double> metrics;
  const double z = world_->objectPose(0).translation().z();
  const std::optional<FailureCause> f = judgePick(*world_, 0, sc_.success, 0.0, z - 0.5, metrics);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kDropped) << "lifted high, but not in the gripper";
}

// The place error is the distance of the base centre from the place pose in the table plane
// (height does not count), the tilt the angle of the can's axis from vertical (yaw does not).
TEST_F(JudgeTest, ThePlaceMeasuresTheErrorInTheTablePlaneAndTheTilt) {
  build({0.0, 0}, false);
  const Eigen::Isometry3d X_WO = world_->objectPose(0);
  Eigen::Isometry3d place = X_WO;
  place.translation() += Eigen::Vector3d(0.03, -0.04, 0.05);  // 50 mm away in the plane, 50 mm up
  std::map<std::string, double> metrics;
  EXPECT_EQ(judgePlace(*world_, 0, place, 0.06, 10, metrics), std::nullopt);
  EXPECT_NEAR(metrics.at("place_error_m"), 0.05, 1e-9);
  EXPECT_NEAR(metrics.at("place_tilt_deg"), 0.0, 1e-6);
  const std::optional<FailureCause> far = judgePlace(*world_, 0, place, 0.04, 10, metrics);
  ASSERT_TRUE(far);
  EXPECT_EQ(far->reason, FailureReason::kNotPlaced);
  EXPECT_EQ(far->message, "'can' is 50.0 mm from the place pose (tolerance 40.0 mm)");

  // Turned 90 degrees about its axis: no tilt. Tipped 20 degrees about world x: 20 degrees.
  Eigen::Isometry3d turned = X_WO;
  turned.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  placeCan(turned);
  EXPECT_EQ(judgePlace(*world_, 0, X_WO, 0.01, 1, metrics), std::nullopt);
  EXPECT_NEAR(metrics.at("place_tilt_deg"), 0.0, 1e-6);
  Eigen::Isometry3d tipped = X_WO;
  tipped.linear() = Eigen::AngleAxisd(20 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  placeCan(tipped);
  EXPECT_EQ(judgePlace(*world_, 0, X_WO, 0.01, 25, metrics), std::nullopt);
  EXPECT_NEAR(metrics.at("place_tilt_deg"), 20.0, 1e-6);
  const std::optional<FailureCause> tilted = judgePlace(*world_, 0, X_WO, 0.01, 15, metrics);
  ASSERT_TRUE(tilted);
  EXPECT_EQ(tilted->reason, FailureReason::kNotPlaced);
  EXPECT_EQ(tilted->message, "'can' is tilted 20.0 deg (limit 15.0)");
}

TEST_F(JudgeTest, ATargetStillTouchingAPadIsNotPlacedWhereverItIs) {
  build({0, 0}, true);
  close();
  std::map<std::string, double> metrics;
  const std::optional<FailureCause> f = judgePlace(*world_, 0, world_->objectPose(0), 0.02, 10, metrics);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kNotPlaced);
  EXPECT_EQ(f->message, "'can' still touches a pad after release");
  EXPECT_NEAR(metrics.at("place_error_m"), 0.0, 1e-12);  // measured all the same
}

}  // namespace
}  // namespace graspsim::runner
