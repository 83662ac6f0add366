// runner/executor on its own, in real physics: segments written here by hand (no perception, no
// planner) over a can that stands between the open fingers at home (grasp_scene.h). Each segment
// reports its own failure, in its own stage, and the executor records the stages in the order
// they ran with the metrics it measured.
#include "runner/executor.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "grasp_scene.h"
#include "mujoco_warnings.h"
#include "sim/checks.h"

namespace graspsim::runner {
namespace {

using testing::canAt;
using testing::graspScenario;
using testing::homeShifted;
using testing::kCanRadius;
using testing::liftAngle;

// What an observer is shown, in order: "began grasp", "planned lift", "ended lift ok", and the
// control steps' numbers.
class RecordingObserver : public EpisodeObserver {
 public:
  void started(const sim::World&) override { events.push_back("started"); }
  void stageBegan(const std::string& stage, double) override { events.push_back("began " + stage); }
  void stageEnded(const ExecutedStage& s) override { events.push_back("ended " + s.name + (s.ok ? " ok" : " failed")); }
  void planned(const std::string& stage, const sim::JointTrajectory& traj, double t) override {
    events.push_back("planned " + stage);
    planned_duration = traj.duration();
    planned_at = t;
  }
  void stepped(const sim::World&, long step) override { steps.push_back(step); }
  void finished(const EpisodeResult&) override { events.push_back("finished"); }

  std::vector<std::string> events;
  std::vector<long> steps;
  double planned_duration = -1, planned_at = -1;
};

class ExecutorTest : public ::testing::Test {
 protected:
  // The scene with the can `offset` from the TCP's axis, and an executor on it.
  void build(const Eigen::Vector2d& offset = {0, 0}, Executor::Clock::time_point wall_start = Executor::Clock::now()) {
    scene_ = sim::Scene::compile(sim::testing::instanceOf(sc_, {canAt(sc_, offset)}));
    world_ = std::make_unique<sim::World>(scene_);
    controller_ = std::make_unique<sim::Controller>(*scene_);
    controller_->hold(world_->armQ());
    exec_ = std::make_unique<Executor>(*world_, *controller_, sc_, 0, wall_start, &observer_);
  }

  // Home to home with the TCP moved by `angle` (liftAngle: up), as a min-jerk move.
  sim::JointTrajectory move(double angle) const { return sim::minJerkMove(world_->armQ(), homeShifted(sc_, angle)); }

  double canZ() const { return world_->objectPose(0).translation().z(); }

  scenario::Scenario sc_ = graspScenario();
  std::shared_ptr<const sim::Scene> scene_;
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<sim::Controller> controller_;
  RecordingObserver observer_;
  std::unique_ptr<Executor> exec_;
};

TEST_F(ExecutorTest, APickRunsItsSegmentsInOrderAndMeasuresTheGraspLiftAndHold) {
  build();
  ASSERT_FALSE(exec_->close("grasp")) << exec_->stages().back().comment;
  EXPECT_TRUE(exec_->holding());
  const double grasp_z = canZ();
  const sim::JointTrajectory lift = move(liftAngle(0.4));
  const double lift_start = exec_->now();
  ASSERT_FALSE(exec_->follow(lift, "lift", 0.2)) << exec_->stages().back().comment;
  // The trajectory and the settle time, to the control step.
  EXPECT_NEAR(exec_->now(), lift_start + lift.duration() + 0.2, 1.5e-3);
  ASSERT_FALSE(exec_->holdAndJudge(0.5, "hold")) << exec_->stages().back().comment;

  const std::vector<ExecutedStage>& stages = exec_->stages();
  ASSERT_EQ(stages.size(), 3u);
  const std::vector<std::string> names = {"grasp", "lift", "hold"};
  for (size_t i = 0; i < stages.size(); ++i) {
    EXPECT_EQ(stages[i].name, names[i]);
    EXPECT_TRUE(stages[i].ok) << stages[i].name;
    EXPECT_EQ(stages[i].comment, "");
    EXPECT_LT(stages[i].start_s, stages[i].end_s) << stages[i].name;
    if (i > 0) {
      EXPECT_EQ(stages[i].start_s, stages[i - 1].end_s) << stages[i].name;  // back to back
    }
  }
  EXPECT_NEAR(stages[2].end_s - stages[2].start_s, 0.5, 1.5e-3);

  const std::map<std::string, double> m = exec_->takeMetrics();
  EXPECT_TRUE(exec_->takeMetrics().empty()) << "taken, the metrics are the next attempt's";
  // The fingers stopped on the can: its diameter, within the pads' compliance.
  EXPECT_NEAR(m.at("grip_width_m"), 2 * kCanRadius, 2e-3);
  // The lift is the can's rise since the grasp, measured on the can.
  const double rise = canZ() - grasp_z;
  EXPECT_GT(rise, sc_.success.min_lift);
  EXPECT_NEAR(m.at("lift_height_m"), rise, 1e-12);
  EXPECT_LE(m.at("max_slip_m"), sc_.success.max_slip);
  EXPECT_LE(m.at("hold_slip_m"), m.at("max_slip_m") + 1e-12) << "the hold's slip is part of the grasp's";

  // The observer saw each stage begin and end, in order, the lift's trajectory when it began, and
  // every control step once, numbered from 1.
  const std::vector<std::string> events = {"began grasp",   "ended grasp ok", "began lift",   "planned lift",
                                           "ended lift ok", "began hold",     "ended hold ok"};
  EXPECT_EQ(observer_.events, events);
  EXPECT_EQ(observer_.planned_duration, lift.duration());
  EXPECT_EQ(observer_.planned_at, lift_start);
  const long steps = std::lround(exec_->now() / scene_->model()->opt.timestep);
  ASSERT_EQ(static_cast<long>(observer_.steps.size()), steps);
  for (size_t i = 0; i < observer_.steps.size(); ++i) ASSERT_EQ(observer_.steps[i], static_cast<long>(i) + 1);

  // The episode's result takes the stages, the simulated time and the final state.
  EpisodeResult result;
  result.stages.push_back({"plan", true, 0, 0, ""});  // what the episode recorded before
  finishEpisode(*exec_, *world_, Executor::Clock::now(), result);
  ASSERT_EQ(result.stages.size(), 4u);
  EXPECT_EQ(result.stages[0].name, "plan");
  EXPECT_EQ(result.stages[3].name, "hold");
  EXPECT_EQ(result.sim_time_s, exec_->now());
  ASSERT_EQ(static_cast<int>(result.final_qpos.size()), scene_->model()->nq);
  EXPECT_EQ(result.final_qpos, std::vector<double>(world_->data()->qpos, world_->data()->qpos + scene_->model()->nq));
  EXPECT_TRUE(result.timings_ms.count("control"));
  EXPECT_TRUE(result.timings_ms.count("total"));
}

TEST_F(ExecutorTest, ClosingWhereTheCanIsNotIsAMissedGraspOfTheCloseStage) {
  build(Eigen::Vector2d(0.12, 0.0));  // 12 cm off: clear of both fingers
  const SegmentResult f = exec_->close("grasp");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kPadsMissed);
  EXPECT_EQ(f->outcome(), EpisodeOutcome::kMissedGrasp);
  EXPECT_EQ(f->stage, "grasp");
  EXPECT_NE(f->message.find("neither pad touches 'can'"), std::string::npos) << f->message;
  EXPECT_FALSE(exec_->holding());
  ASSERT_EQ(exec_->stages().size(), 1u);
  EXPECT_FALSE(exec_->stages()[0].ok);
  EXPECT_EQ(exec_->stages()[0].comment, f->message);
  EXPECT_EQ(observer_.events.back(), "ended grasp failed");
}

// Lowering the open gripper onto the table: the fingertips touch it, which no plan allows. The
// segment stops at that step, as a collision of its own stage; the stage before stays a success.
TEST_F(ExecutorTest, AnUnplannedContactEndsTheSegmentAsACollision) {
  build(Eigen::Vector2d(0.12, 0.0));
  ASSERT_FALSE(exec_->follow(move(liftAngle(0.05)), "up", 0.0));
  const sim::JointTrajectory down = move(liftAngle(-0.15));
  const double start = exec_->now();
  const SegmentResult f = exec_->follow(down, "descend");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kUnplannedContact);
  EXPECT_EQ(f->layer(), FailureLayer::kControl);
  EXPECT_EQ(f->stage, "descend");
  EXPECT_NE(f->message.find("unplanned contact"), std::string::npos) << f->message;
  EXPECT_NE(f->message.find("'table'"), std::string::npos) << f->message;
  EXPECT_LT(exec_->now(), start + down.duration()) << "stopped at the contact, not at the end";
  ASSERT_EQ(exec_->stages().size(), 2u);
  EXPECT_TRUE(exec_->stages()[0].ok);
  EXPECT_FALSE(exec_->stages()[1].ok);
  EXPECT_EQ(exec_->stages()[1].end_s, exec_->now());
  EXPECT_FALSE(sim::unexpectedRobotContact(*world_, 0).empty());
}

TEST_F(ExecutorTest, TheSimulatedTimeBudgetEndsTheRunningSegment) {
  sc_.budgets.sim_time_s = 0.25;
  build();
  const SegmentResult f = exec_->follow(move(liftAngle(0.3)), "lift");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kSimTimeBudget);
  EXPECT_EQ(f->outcome(), EpisodeOutcome::kTimeout);
  EXPECT_EQ(f->stage, "lift");
  EXPECT_EQ(f->message, "simulated time budget of 0.25 s exceeded");
  EXPECT_NEAR(exec_->now(), 0.25, 1.5e-3);  // the first step past the budget
}

// The wall clock started an hour ago: the budget is spent before the first check, which comes
// within the first 100 control steps. (No timing is measured: the start is in the past.)
TEST_F(ExecutorTest, TheWallClockBudgetEndsTheRunningSegment) {
  build({0, 0}, Executor::Clock::now() - std::chrono::hours(1));
  const SegmentResult f = exec_->follow(move(liftAngle(0.3)), "lift");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kWallTimeBudget);
  EXPECT_EQ(f->layer(), FailureLayer::kBudget);
  EXPECT_EQ(f->stage, "lift");
  EXPECT_NE(f->message.find("wall-clock budget of 120 s exceeded"), std::string::npos) << f->message;
  EXPECT_LE(exec_->now(), 0.1 + 1e-9);
}

TEST_F(ExecutorTest, ANanForceInAStepIsDivergedNamingThatStep) {
  build();
  exec_->injectNanAtStep(37);
  const graspsim::testing::ExpectMujocoWarnings warnings;  // MuJoCo warns of the NaN qacc
  const SegmentResult f = exec_->follow(move(liftAngle(0.1)), "lift");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kDiverged);
  EXPECT_EQ(f->stage, "lift");
  EXPECT_EQ(f->message.rfind("simulation diverged in control step 37: ", 0), 0u) << f->message;
  EXPECT_EQ(warnings.count(), 1);
  EXPECT_FALSE(exec_->stages().back().ok);
}

// After the NaN, MuJoCo resets the state, time included: the executor's clock stops at the step
// that diverged, so the failed stage does not end before it began (at t = 0.001 s) and the
// episode's simulated time is when it diverged.
TEST_F(ExecutorTest, ADivergedStageEndsAfterItBegan) {
  build();
  ASSERT_FALSE(exec_->follow(move(liftAngle(0.1)), "first"));
  const double before = exec_->now();
  exec_->injectNanAtStep(std::lround(before / scene_->model()->opt.timestep) + 10);
  const graspsim::testing::ExpectMujocoWarnings warnings;
  ASSERT_TRUE(exec_->follow(move(liftAngle(0.2)), "second"));
  const ExecutedStage& failed = exec_->stages().back();
  const double dt = scene_->model()->opt.timestep;
  EXPECT_GE(failed.end_s, failed.start_s);
  EXPECT_NEAR(failed.end_s, before + 10 * dt, 1e-9);
  EpisodeResult result;
  finishEpisode(*exec_, *world_, Executor::Clock::now(), result);
  EXPECT_NEAR(result.sim_time_s, before + 10 * dt, 1e-9);
}

// The fingers open while the arm lifts (a gripper that lets go): at the end of the segment the
// can is not between the pads, and the segment reports the drop.
TEST_F(ExecutorTest, ATargetThatLeftThePadsWhileHeldIsDroppedAtTheEndOfTheSegment) {
  build();
  ASSERT_FALSE(exec_->close("grasp"));
  const double grasp_z = canZ();
  controller_->setGripper(sim::GripperMode::kOpen, sc_.gripper.open_force);
  const SegmentResult f = exec_->follow(move(liftAngle(0.15)), "lift");
  ASSERT_TRUE(f);
  EXPECT_EQ(f->reason, FailureReason::kDropped);
  EXPECT_EQ(f->stage, "lift");
  EXPECT_EQ(f->message, "'can' is no longer between both pads");
  EXPECT_LT(canZ(), grasp_z + 0.01) << "the can did not go up with the gripper";
}

// A can too heavy for a weak grip slides down the pads during the lift: slipped (or, if it slid
// out of them, dropped), never a success.
TEST_F(ExecutorTest, ATargetSlidingInTheGripIsSlippedOrDropped) {
  sc_.gripper.grip_force = 6;
  scene_ = sim::Scene::compile(sim::testing::instanceOf(sc_, {canAt(sc_, {0, 0}, 2.0)}));
  world_ = std::make_unique<sim::World>(scene_);
  controller_ = std::make_unique<sim::Controller>(*scene_);
  controller_->hold(world_->armQ());
  exec_ = std::make_unique<Executor>(*world_, *controller_, sc_, 0, Executor::Clock::now());
  ASSERT_FALSE(exec_->close("grasp")) << exec_->stages().back().comment;
  const SegmentResult f = exec_->follow(move(liftAngle(0.15)), "lift");
  ASSERT_TRUE(f) << "a 2 kg can held by 2 x 6 N";
  EXPECT_TRUE(f->reason == FailureReason::kSlipped || f->reason == FailureReason::kDropped) << reasonName(f->reason);
  EXPECT_EQ(f->stage, "lift");
}

// Opening lets go: the target is no longer held, the fingers are apart, and a later segment
// does not judge the grasp.
TEST_F(ExecutorTest, OpeningReleasesTheTarget) {
  build();
  ASSERT_FALSE(exec_->close("grasp"));
  const double closed = world_->gripperWidth();
  ASSERT_FALSE(exec_->open("release"));
  EXPECT_FALSE(exec_->holding());
  EXPECT_GT(world_->gripperWidth(), closed + 0.01);
  EXPECT_FALSE(sim::padContacts(*world_, 0).left || sim::padContacts(*world_, 0).right);
  EXPECT_FALSE(exec_->follow(move(liftAngle(0.1)), "retreat")) << exec_->stages().back().comment;
  ASSERT_EQ(exec_->stages().size(), 3u);
  EXPECT_EQ(exec_->stages()[1].name, "release");
}

}  // namespace
}  // namespace graspsim::runner
