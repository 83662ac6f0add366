// The task core with mock stages (tests/support/stage_mockups.h, after MTC's): no robot, no
// MuJoCo.
#include "planner/task/task.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "support/stage_mockups.h"

namespace graspsim::planner::task {
namespace {

using std::chrono::milliseconds;

std::vector<double> costsOf(const std::vector<SolutionSequence>& solutions) {
  std::vector<double> costs;
  for (const SolutionSequence& s : solutions) costs.push_back(s.cost);
  return costs;
}

std::vector<std::string> stagesOf(const SolutionSequence& solution) {
  std::vector<std::string> stages;
  for (const SubTrajectory& step : solution.steps) stages.push_back(step.stage);
  return stages;
}

// Each step starts where the one before it ended.
void expectChained(const SolutionSequence& solution) {
  for (std::size_t i = 1; i < solution.steps.size(); ++i) {
    EXPECT_EQ(label(solution.steps[i].start), label(solution.steps[i - 1].end))
        << "step " << i << " (" << solution.steps[i].stage << ")";
  }
}

TEST(TaskTest, SerialCostsAddInOrder) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>{3, 1, 2});
  task.emplace<MockPropagator>("ik", succeed(10));
  task.emplace<MockPropagator>("approach", succeed(100));

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kSuccess) << result.comment;
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{111, 112, 113}));
  const SolutionSequence& best = result.solutions.front();
  EXPECT_EQ(stagesOf(best), (std::vector<std::string>{"grasp", "ik", "approach"}));
  EXPECT_EQ(label(best.start()), "grasp1");
  EXPECT_EQ(label(best.end()), "grasp1>ik>approach");
  // Each step starts where the one before it ended.
  EXPECT_EQ(label(best.steps[1].start), "grasp1");
  EXPECT_EQ(label(best.steps[2].start), "grasp1>ik");
}

TEST(TaskTest, FailureCommentsAreReportedUnderTheirStage) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>(24, 1.0));
  task.emplace<MockPropagator>("ComputeIK",
                               reject({"grasp3"}, "no IK solution for grasp 3 of 24: out of reach", 1));

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kSuccess);
  EXPECT_EQ(result.solutions.size(), 23u);

  const StageReport report = task.report();
  ASSERT_EQ(report.children.size(), 2u);
  const StageReport& ik = report.children[1];
  EXPECT_EQ(ik.type, "PropagatingForward");
  EXPECT_EQ(ik.solutions, 23u);
  EXPECT_EQ(ik.failures, 1u);
  const std::string comment = "ComputeIK: no IK solution for grasp 3 of 24: out of reach";
  EXPECT_EQ(ik.comments, std::vector<std::string>{comment});
  // Carried up: the root container counts the dead branch too.
  EXPECT_EQ(report.failures, 1u);
  EXPECT_EQ(report.comments, std::vector<std::string>{comment});
  EXPECT_EQ(report.children[0].failures, 0u);

  const std::string text = report.toText();
  EXPECT_NE(text.find("pick (SerialContainer) succeeded: 23 solutions, 1 failures"), std::string::npos)
      << text;
  EXPECT_NE(text.find("  grasp (Generator) succeeded: 24 solutions, 0 failures"), std::string::npos)
      << text;
  // The comment sits on the line right after its stage's line, indented below it.
  const std::size_t ik_line = text.find("  ComputeIK (PropagatingForward) succeeded: 23 solutions, 1 failures");
  ASSERT_NE(ik_line, std::string::npos) << text;
  const std::size_t next_line = text.find('\n', ik_line) + 1;
  EXPECT_EQ(text.compare(next_line, 6 + comment.size(), "    - " + comment), 0) << text;

  const nlohmann::json json = report.toJson();
  EXPECT_EQ(json["name"], "pick");
  EXPECT_EQ(json["children"][1]["name"], "ComputeIK");
  EXPECT_EQ(json["children"][1]["failures"], 1);
  EXPECT_EQ(json["children"][1]["comments"][0], comment);
  EXPECT_EQ(json["children"][1]["min_cost"], 1.0);
}

TEST(TaskTest, BestCandidateUnreachableFallsBackToTheNext) {
  // Candidates ranked by score (cost = 1 - score); the best one is out of reach.
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>{0.1, 0.3, 0.5});
  task.emplace<MockPropagator>("ComputeIK", reject({"grasp0"}, "out of reach", 0));

  for (std::size_t max_solutions : {kUnlimited, std::size_t{1}}) {
    const TaskResult result = task.plan(max_solutions);
    ASSERT_EQ(result.status, TaskStatus::kSuccess);
    EXPECT_EQ(label(result.solutions.front().end()), "grasp1>ComputeIK");
    EXPECT_DOUBLE_EQ(result.solutions.front().cost, 0.3);
  }
}

TEST(TaskTest, AlternativesKeepEverySolutionRankedByCost) {
  Task task("pick");
  task.emplace<MockGenerator>("start", std::vector<double>{0});
  auto& alternatives = task.emplace<Alternatives>("grasp side");
  alternatives.emplace<MockPropagator>("left", succeed(3));
  alternatives.emplace<MockPropagator>("right", succeed(1));
  alternatives.emplace<MockPropagator>("top", reject({"start0"}, "blocked", 0));
  alternatives.emplace<MockPropagator>("front", succeed(2));

  const TaskResult result = task.plan();
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(label(result.solutions[0].end()), "start0>right");
  EXPECT_EQ(label(result.solutions[1].end()), "start0>front");
  EXPECT_EQ(label(result.solutions[2].end()), "start0>left");

  const StageReport report = task.report().children[1];
  EXPECT_EQ(report.solutions, 3u);
  EXPECT_EQ(report.failures, 1u);
  EXPECT_EQ(report.comments, std::vector<std::string>{"top: blocked"});
  EXPECT_EQ(report.min_cost, 1.0);
  EXPECT_EQ(report.max_cost, 3.0);
}

TEST(TaskTest, FallbacksStopAtTheFirstChildThatYieldsASolution) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>{0, 0});
  auto& fallbacks = task.emplace<Fallbacks>("planner");
  auto& precise = fallbacks.emplace<MockPropagator>("precise", reject({"grasp0", "grasp1"}, "no path", 0));
  auto& coarse = fallbacks.emplace<MockPropagator>("coarse", succeed(5));
  auto& last_resort = fallbacks.emplace<MockPropagator>("last resort", succeed(1));

  const TaskResult result = task.plan();
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{5, 5}));
  EXPECT_EQ(precise.calls, 2);
  EXPECT_EQ(coarse.calls, 2);
  EXPECT_EQ(last_resort.calls, 0);

  const StageReport report = task.report().children[1];
  // The fallback's failures were recovered: none are passed on.
  EXPECT_EQ(report.failures, 0u);
  EXPECT_EQ(report.children[0].failures, 2u);
  EXPECT_EQ(report.children[2].status, "not_run");
}

TEST(TaskTest, FallbacksPassFailuresOnWhenNoChildSucceeds) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>{0});
  auto& fallbacks = task.emplace<Fallbacks>("planner");
  fallbacks.emplace<MockPropagator>("precise", reject({"grasp0"}, "no path", 0));
  fallbacks.emplace<MockPropagator>("coarse", reject({"grasp0"}, "collides", 0));

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kFailed);
  EXPECT_NE(result.comment.find("precise: no path"), std::string::npos) << result.comment;
  EXPECT_EQ(task.report().children[1].comments,
            (std::vector<std::string>{"precise: no path", "coarse: collides"}));
}

TEST(TaskTest, MaxSolutionsPerStageAndTask) {
  Task task("pick");
  auto& grasps = task.emplace<MockGenerator>("grasp", std::vector<double>(10, 1.0));
  grasps.setMaxSolutions(4);
  task.emplace<MockPropagator>("ik", succeed(1));

  EXPECT_EQ(task.plan().solutions.size(), 4u);
  EXPECT_EQ(grasps.calls, 4);

  // The task's limit stops the generator as soon as enough complete solutions exist.
  EXPECT_EQ(task.plan(2).solutions.size(), 2u);
  EXPECT_EQ(grasps.calls, 2);
}

TEST(TaskTest, MaxSolutionsOfAPropagator) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>(10, 1.0));
  auto& ik = task.emplace<MockPropagator>("ik", succeed(1));
  ik.setMaxSolutions(3);

  EXPECT_EQ(task.plan().solutions.size(), 3u);
  EXPECT_EQ(ik.calls, 3);
  EXPECT_EQ(task.report().children[1].solutions, 3u);
}

TEST(TaskTest, ConnectingBridgesTheCurrentStateAndGeneratedGrasps) {
  // MTC's pick: CurrentState -> Connect -> [grasp generator -> ComputeIK -> approach].
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0});
  auto& move_to_grasp = task.emplace<MockConnector>("move to grasp", 7);
  auto& grasp = task.emplace<SerialContainer>("grasp");
  auto& grasps = grasp.emplace<MockGenerator>("candidate", std::vector<double>{1, 2, 3});
  grasp.emplace<MockPropagator>("ComputeIK", reject({"candidate0"}, "out of reach", 10));
  grasp.emplace<MockPropagator>("approach", succeed(100));

  const TaskResult result = task.plan();
  ASSERT_EQ(result.status, TaskStatus::kSuccess) << result.comment;
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{119, 120}));
  const SolutionSequence& best = result.solutions.front();
  EXPECT_EQ(stagesOf(best),
            (std::vector<std::string>{"current", "move to grasp", "candidate", "ComputeIK", "approach"}));
  EXPECT_EQ(label(best.steps[1].start), "current0");
  EXPECT_EQ(label(best.steps[1].end), "candidate1");
  // Only the reachable grasps are connected, each once.
  using Call = std::pair<std::string, std::string>;
  EXPECT_EQ(move_to_grasp.calls,
            (std::vector<Call>{{"current0", "candidate1"}, {"current0", "candidate2"}}));
  EXPECT_EQ(grasps.calls, 3);
  EXPECT_EQ(task.report().children[2].comments, std::vector<std::string>{"ComputeIK: out of reach"});
}

TEST(TaskTest, ConnectingReusesTheGoalSideForEveryStart) {
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0, 1});
  task.emplace<MockConnector>("move", 1);
  auto& goals = task.emplace<MockGenerator>("place", std::vector<double>{0, 10});

  const TaskResult result = task.plan();
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{1, 2, 11, 12}));
  EXPECT_EQ(goals.calls, 2);
}

// Connects only states whose labels end in the same digit ("held the same way").
class SameDigitConnector : public MockConnector {
 public:
  using MockConnector::MockConnector;

 protected:
  bool compatible(const InterfaceState& from, const InterfaceState& to) const override {
    return label(from).back() == label(to).back();
  }
};

TEST(TaskTest, IncompatibleStatesAreNotConnectedNorCountedAsFailures) {
  Task task("pick_place");
  task.emplace<MockGenerator>("grasp", std::vector<double>{0, 1, 2});
  auto& transport = task.emplace<SameDigitConnector>("transport", 10);
  task.emplace<MockGenerator>("place", std::vector<double>{0, 100});  // place0, place1: no place2
  const TaskResult result = task.plan();
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{10, 111}));
  // Only the compatible pairs were planned.
  EXPECT_EQ(transport.calls, (std::vector<std::pair<std::string, std::string>>{{"grasp0", "place0"}, {"grasp1", "place1"}}));
  // grasp2 had no compatible goal: one failure says so; the four incompatible pairs are silent.
  const StageReport r = task.report();
  EXPECT_EQ(r.children[1].failures, 1u);
  ASSERT_EQ(r.children[1].comments.size(), 1u);
  EXPECT_NE(r.children[1].comments[0].find("no goal state is compatible"), std::string::npos) << r.children[1].comments[0];
}

TEST(TaskTest, ConnectionsPerStartAreLimitedToTheCheapestReachableGoals) {
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0, 1});
  // place0 is cheapest but unreachable: each start falls through to place1 and stops there.
  auto& move = task.emplace<MockConnector>("move", 1, std::set<std::string>{"place0"});
  move.setMaxSolutionsPerStart(1);
  task.emplace<MockGenerator>("place", std::vector<double>{0, 10, 20});
  const TaskResult result = task.plan();
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{11, 12}));
  EXPECT_EQ(move.calls, (std::vector<std::pair<std::string, std::string>>{
                            {"current0", "place0"}, {"current0", "place1"}, {"current1", "place0"}, {"current1", "place1"}}));
}

TEST(TaskTest, AFailedConnectionIsExplainedAndOthersAreKept) {
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0});
  task.emplace<MockConnector>("move", 1, std::set<std::string>{"grasp0"});
  auto& grasp = task.emplace<SerialContainer>("grasp");
  grasp.emplace<MockGenerator>("grasp", std::vector<double>{0, 5});
  // The goal side may itself fall back: a precise approach first, a coarse one if it fails.
  auto& approach = grasp.emplace<Fallbacks>("approach");
  approach.emplace<MockPropagator>("precise", reject({"grasp1"}, "too close to the table", 1));
  approach.emplace<MockPropagator>("coarse", succeed(2));

  const TaskResult result = task.plan();
  ASSERT_EQ(costsOf(result.solutions), std::vector<double>{1 + 5 + 2});
  EXPECT_EQ(stagesOf(result.solutions[0]),
            (std::vector<std::string>{"current", "move", "grasp", "coarse"}));
  const StageReport report = task.report();
  EXPECT_EQ(report.children[1].comments, std::vector<std::string>{"move: no path to grasp0"});
  EXPECT_EQ(report.children[2].children[1].children[0].comments,
            std::vector<std::string>{"precise: too close to the table"});
  // Recovered by the fallback: not a dead branch of the pipeline.
  EXPECT_EQ(report.failures, 1u);
}

TEST(TaskTest, AlternativeGeneratorRootedPipelinesMergeIntoOneRanking) {
  // Two grasp families, each with its own IK, followed by a common lift.
  Task task("pick");
  auto& families = task.emplace<Alternatives>("grasp families");
  auto& top = families.emplace<SerialContainer>("top");
  top.emplace<MockGenerator>("top", std::vector<double>{4, 1});
  top.emplace<MockPropagator>("top ik", succeed(0));
  auto& side = families.emplace<SerialContainer>("side");
  side.emplace<MockGenerator>("side", std::vector<double>{2});
  side.emplace<MockPropagator>("side ik", succeed(1));
  task.emplace<MockPropagator>("lift", succeed(10));

  const TaskResult result = task.plan();
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{11, 13, 14}));
  EXPECT_EQ(label(result.solutions[0].end()), "top1>top ik>lift");
  EXPECT_EQ(label(result.solutions[1].end()), "side0>side ik>lift");
}

TEST(TaskTest, StageTimeoutStopsCallingTheStage) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>(20, 0.0));
  auto& slow = task.emplace<MockPropagator>("slow", slowFailure(milliseconds(20)));
  slow.setTimeout(milliseconds(50));

  const auto begin = std::chrono::steady_clock::now();
  const TaskResult result = task.plan();
  const auto elapsed = std::chrono::steady_clock::now() - begin;
  EXPECT_EQ(result.status, TaskStatus::kTimedOut) << result.comment;
  // Checked between calls: the call that crosses the budget finishes, no further call starts.
  // Each call takes at least 20 ms, so at most 3 fit (0, 20, 40 ms into the budget).
  EXPECT_LE(slow.calls, 3);
  EXPECT_LT(elapsed, milliseconds(50 + 20 + 100));
  const StageReport report = task.report().children[1];
  EXPECT_EQ(report.status, "timed_out");
  EXPECT_GE(report.time_ms, 50.0);
  EXPECT_EQ(report.failures, static_cast<std::size_t>(slow.calls));
}

TEST(TaskTest, ContainerTimeoutCoversItsChildren) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>(20, 0.0));
  auto& approach = task.emplace<SerialContainer>("approach");
  approach.setTimeout(milliseconds(50));
  auto& first = approach.emplace<MockPropagator>("first", [](const std::string&) {
    std::this_thread::sleep_for(milliseconds(10));
    return SubTrajectory{};
  });
  auto& second = approach.emplace<MockPropagator>("second", slowFailure(milliseconds(10)));

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kTimedOut) << result.comment;
  // Both children's time counts: about 20 ms per grasp, so 3 grasps fit in 50 ms.
  EXPECT_LE(first.calls, 3);
  EXPECT_LE(second.calls, first.calls);
  EXPECT_EQ(task.report().children[1].status, "timed_out");
}

TEST(TaskTest, AStageThatThrowsFailsItsBranchOnly) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>{0, 1});
  task.emplace<MockPropagator>("ik", [](const std::string& input) {
    if (input == "grasp0") throw std::runtime_error("singular Jacobian");
    return SubTrajectory{};
  });

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kSuccess);
  ASSERT_EQ(result.solutions.size(), 1u);
  EXPECT_EQ(label(result.solutions[0].end()), "grasp1>ik");
  EXPECT_EQ(task.report().children[1].comments,
            std::vector<std::string>{"ik: threw: singular Jacobian"});
}

TEST(TaskTest, TaskTimeoutStopsThePlan) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>(1000, 0.0));
  task.emplace<MockPropagator>("slow", slowFailure(milliseconds(10)));
  task.setTimeout(milliseconds(100));

  const auto begin = std::chrono::steady_clock::now();
  const TaskResult result = task.plan();
  const auto elapsed = std::chrono::steady_clock::now() - begin;
  EXPECT_EQ(result.status, TaskStatus::kTimedOut) << result.comment;
  EXPECT_TRUE(result.solutions.empty());
  EXPECT_GE(elapsed, milliseconds(100));
  EXPECT_LT(elapsed, milliseconds(100 + 10 + 100));
}

TEST(TaskTest, SolutionsFoundBeforeTheTimeoutAreKept) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>(1000, 0.0));
  task.emplace<MockPropagator>("slow", [](const std::string&) {
    std::this_thread::sleep_for(milliseconds(10));
    return SubTrajectory{};
  });
  task.setTimeout(milliseconds(50));

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kSuccess);
  EXPECT_FALSE(result.solutions.empty());
  EXPECT_LT(result.solutions.size(), 1000u);
  EXPECT_NE(result.comment.find("timeout"), std::string::npos) << result.comment;
}

TEST(TaskTest, ANaNCostIsAFailure) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>{std::nan(""), 2});

  const TaskResult result = task.plan();
  EXPECT_EQ(costsOf(result.solutions), std::vector<double>{2});
  EXPECT_EQ(task.report().children[0].comments, std::vector<std::string>{"grasp: returned a NaN cost"});
}

TEST(TaskTest, InvalidStructuresAreExplained) {
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0});
  task.emplace<MockGenerator>("grasp", std::vector<double>{0});
  task.emplace<MockConnector>("move", 1);

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kFailed);
  EXPECT_NE(result.comment.find("grasp generates states in the middle"), std::string::npos)
      << result.comment;
  EXPECT_NE(result.comment.find("move is Connecting and needs a stage before and after it"),
            std::string::npos)
      << result.comment;
}

TEST(TaskTest, AlternativesMustAgreeOnTheirStart) {
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0});
  auto& alternatives = task.emplace<Alternatives>("next");
  alternatives.emplace<MockPropagator>("ik", succeed(0));
  alternatives.emplace<MockGenerator>("grasp", std::vector<double>{0});
  alternatives.emplace<MockConnector>("move", 0);
  task.emplace<Fallbacks>("empty");

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kFailed);
  for (const char* error : {"next (Alternatives): grasp generates its start and ik does not",
                            "next (Alternatives): move is Connecting",
                            "empty (Fallbacks): has no children"}) {
    EXPECT_NE(result.comment.find(error), std::string::npos) << result.comment;
  }
}

TEST(TaskTest, BackwardApproachFromGeneratedGraspsIsConnectedToTheCurrentState) {
  // MTC's pick: CurrentState -> Connect -> [approach <- grasps -> lift].
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0});
  auto& move = task.emplace<MockConnector>("move to pre-grasp", 7);
  auto& grasp = task.emplace<SerialContainer>("grasp");
  // The approach depends on the grasp: 10 for candidate0, 20 for candidate1, 30 for candidate2.
  auto& approach = grasp.emplace<MockBackward>("approach", [](const std::string& input) {
    SubTrajectory s;
    s.cost = 10.0 * (1 + (input.back() - '0'));
    return s;
  });
  grasp.emplace<MockGenerator>("candidate", std::vector<double>{3, 1, 2});
  grasp.emplace<MockPropagator>("lift", succeed(100));

  const TaskResult result = task.plan();
  ASSERT_EQ(result.status, TaskStatus::kSuccess) << result.comment;
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{7 + 10 + 3 + 100, 7 + 20 + 1 + 100,
                                                            7 + 30 + 2 + 100}));
  const SolutionSequence& best = result.solutions.front();
  // In execution order: the approach runs before the grasp it was computed from.
  EXPECT_EQ(stagesOf(best), (std::vector<std::string>{"current", "move to pre-grasp", "approach",
                                                      "candidate", "lift"}));
  expectChained(best);
  EXPECT_EQ(label(best.start()), "current0");
  EXPECT_EQ(label(best.steps[2].start), "candidate0<approach");
  EXPECT_EQ(label(best.steps[2].end), "candidate0");
  EXPECT_EQ(label(best.end()), "candidate0>lift");
  // The connector bridges to the pre-grasp states, not to the grasps.
  using Call = std::pair<std::string, std::string>;
  EXPECT_EQ(move.calls, (std::vector<Call>{{"current0", "candidate0<approach"},
                                           {"current0", "candidate1<approach"},
                                           {"current0", "candidate2<approach"}}));
  EXPECT_EQ(approach.calls, 3);

  const StageReport report = task.report().children[2].children[0];
  EXPECT_EQ(report.type, "PropagatingBackward");
  EXPECT_EQ(report.status, "succeeded");
  EXPECT_EQ(report.solutions, 3u);
  EXPECT_EQ(report.min_cost, 10.0);
  EXPECT_EQ(report.max_cost, 30.0);
}

TEST(TaskTest, ABackwardFailureIsReportedAndOtherGraspsStillSucceed) {
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0});
  auto& move = task.emplace<MockConnector>("move", 1);
  auto& grasp = task.emplace<SerialContainer>("grasp");
  grasp.emplace<MockBackward>("approach", reject({"candidate1"}, "the approach hits the shelf", 10));
  grasp.emplace<MockGenerator>("candidate", std::vector<double>{0, 0, 0});

  const TaskResult result = task.plan();
  ASSERT_EQ(result.status, TaskStatus::kSuccess) << result.comment;
  ASSERT_EQ(result.solutions.size(), 2u);
  EXPECT_EQ(label(result.solutions[0].steps[2].end), "candidate0");
  EXPECT_EQ(label(result.solutions[1].steps[2].end), "candidate2");
  // The dead grasp is not connected.
  EXPECT_EQ(move.calls.size(), 2u);

  const std::string comment = "approach: the approach hits the shelf";
  const StageReport report = task.report();
  const StageReport& approach = report.children[2].children[0];
  EXPECT_EQ(approach.solutions, 2u);
  EXPECT_EQ(approach.failures, 1u);
  EXPECT_EQ(approach.comments, std::vector<std::string>{comment});
  // Carried up through the goal side and the root, as forward failures are.
  EXPECT_EQ(report.children[2].comments, std::vector<std::string>{comment});
  EXPECT_EQ(report.comments, std::vector<std::string>{comment});
  EXPECT_EQ(report.children[2].children[1].failures, 0u);

  const std::string text = report.toText();
  EXPECT_NE(text.find("    approach (PropagatingBackward) succeeded: 2 solutions, 1 failures"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("      - " + comment), std::string::npos) << text;
  EXPECT_EQ(report.toJson()["children"][2]["children"][0]["type"], "PropagatingBackward");
}

TEST(TaskTest, ChainedBackwardStagesRunNearestFirstAndExecuteInOrder) {
  // At the task's root: the backward run begins the root container.
  Task task("pick");
  auto& pre_approach = task.emplace<MockBackward>("pre-approach", succeed(1));
  auto& approach = task.emplace<MockBackward>("approach", succeed(10));
  task.emplace<MockGenerator>("grasp", std::vector<double>{100, 200});
  task.emplace<MockPropagator>("lift", succeed(1000));

  const TaskResult result = task.plan();
  ASSERT_EQ(result.status, TaskStatus::kSuccess) << result.comment;
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{1111, 1211}));
  const SolutionSequence& best = result.solutions.front();
  EXPECT_EQ(stagesOf(best), (std::vector<std::string>{"pre-approach", "approach", "grasp", "lift"}));
  expectChained(best);
  // The approach was computed from the grasp, the pre-approach from the approach's start.
  EXPECT_EQ(label(best.start()), "grasp0<approach<pre-approach");
  EXPECT_EQ(label(best.steps[1].start), "grasp0<approach");
  EXPECT_EQ(label(best.end()), "grasp0>lift");
  EXPECT_EQ(approach.calls, 2);
  EXPECT_EQ(pre_approach.calls, 2);
}

TEST(TaskTest, MaxSolutionsOfABackwardStage) {
  Task task("pick");
  // Two approach directions per grasp, the second one costlier.
  auto& approach = task.emplace<MockBackward>("approach", succeed(1), 2);
  approach.setMaxSolutions(3);
  task.emplace<MockGenerator>("grasp", std::vector<double>(10, 1.0));

  const TaskResult result = task.plan();
  ASSERT_EQ(result.solutions.size(), 3u) << result.comment;
  // The second grasp's second direction is not passed on, and no third grasp is tried.
  EXPECT_EQ(approach.calls, 2);
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{2, 2, 3}));
  EXPECT_EQ(label(result.solutions[0].start()), "grasp0<approach");
  EXPECT_EQ(label(result.solutions[1].start()), "grasp1<approach");
  EXPECT_EQ(label(result.solutions[2].start()), "grasp0<approach#1");
  EXPECT_EQ(task.report().children[0].solutions, 3u);
}

TEST(TaskTest, ABackwardStageThatThrowsOrReturnsNaNFailsItsBranchOnly) {
  Task task("pick");
  task.emplace<MockBackward>("approach", [](const std::string& input) {
    if (input == "grasp0") throw std::runtime_error("singular Jacobian");
    SubTrajectory s;
    if (input == "grasp1") s.cost = std::nan("");
    return s;
  });
  task.emplace<MockGenerator>("grasp", std::vector<double>{0, 1, 2});

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kSuccess);
  ASSERT_EQ(result.solutions.size(), 1u);
  EXPECT_EQ(label(result.solutions[0].start()), "grasp2<approach");
  EXPECT_EQ(task.report().children[0].comments,
            (std::vector<std::string>{"approach: threw: singular Jacobian",
                                      "approach: returned a NaN cost"}));
}

TEST(TaskTest, BackwardStageTimeoutStopsCallingIt) {
  Task task("pick");
  auto& slow = task.emplace<MockBackward>("slow", slowFailure(milliseconds(20)));
  slow.setTimeout(milliseconds(50));
  task.emplace<MockGenerator>("grasp", std::vector<double>(20, 0.0));

  const TaskResult result = task.plan();
  EXPECT_EQ(result.status, TaskStatus::kTimedOut) << result.comment;
  EXPECT_LE(slow.calls, 3);
  const StageReport report = task.report().children[0];
  EXPECT_EQ(report.status, "timed_out");
  EXPECT_GE(report.time_ms, 50.0);
  EXPECT_EQ(report.failures, static_cast<std::size_t>(slow.calls));
}

TEST(TaskTest, TheBackwardGoalSideIsEnumeratedOnceForEveryStart) {
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0, 1});
  auto& move = task.emplace<MockConnector>("move", 1);
  auto& approach = task.emplace<MockBackward>("approach", succeed(2));
  auto& goals = task.emplace<MockGenerator>("place", std::vector<double>{0, 10});

  const TaskResult result = task.plan();
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{3, 4, 13, 14}));
  EXPECT_EQ(goals.calls, 2);
  EXPECT_EQ(approach.calls, 2);
  using Call = std::pair<std::string, std::string>;
  EXPECT_EQ(move.calls, (std::vector<Call>{{"current0", "place0<approach"},
                                           {"current0", "place1<approach"},
                                           {"current1", "place0<approach"},
                                           {"current1", "place1<approach"}}));
  for (const SolutionSequence& s : result.solutions) expectChained(s);
}

TEST(TaskTest, BackwardRootedPipelinesAreAlternativesToGenerators) {
  Task task("pick");
  task.emplace<MockGenerator>("current", std::vector<double>{0});
  task.emplace<MockConnector>("move", 1);
  auto& families = task.emplace<Alternatives>("grasp families");
  auto& top = families.emplace<SerialContainer>("top");
  top.emplace<MockBackward>("top approach", succeed(10));
  top.emplace<MockGenerator>("top", std::vector<double>{0});
  families.emplace<MockGenerator>("side", std::vector<double>{5});

  const TaskResult result = task.plan();
  ASSERT_EQ(result.status, TaskStatus::kSuccess) << result.comment;
  EXPECT_EQ(costsOf(result.solutions), (std::vector<double>{6, 11}));
  EXPECT_EQ(stagesOf(result.solutions[1]),
            (std::vector<std::string>{"current", "move", "top approach", "top"}));
  expectChained(result.solutions[1]);
}

TEST(TaskTest, MisplacedBackwardStagesAreExplained) {
  const auto errorsOf = [](Task& task) {
    const TaskResult result = task.plan();
    EXPECT_EQ(result.status, TaskStatus::kFailed);
    return result.comment;
  };
  const auto expectError = [](const std::string& comment, const std::string& error) {
    EXPECT_NE(comment.find(error), std::string::npos) << comment;
  };

  Task after_forward("pick");
  after_forward.emplace<MockGenerator>("current", std::vector<double>{0});
  after_forward.emplace<MockPropagator>("ik", succeed(0));
  auto& approach = after_forward.emplace<MockBackward>("approach", succeed(0));
  after_forward.emplace<MockGenerator>("grasp", std::vector<double>{0});
  const std::string after_forward_errors = errorsOf(after_forward);
  expectError(after_forward_errors,
              "pick (SerialContainer): approach is PropagatingBackward and must come first or "
              "right after a Connecting stage, not after ik");
  // The generator it extends is not blamed as well.
  EXPECT_EQ(after_forward_errors.find("grasp generates states"), std::string::npos)
      << after_forward_errors;
  EXPECT_EQ(approach.calls, 0);

  Task last("pick");
  last.emplace<MockGenerator>("current", std::vector<double>{0});
  last.emplace<MockConnector>("move", 0);
  auto& grasp = last.emplace<SerialContainer>("grasp");
  grasp.emplace<MockGenerator>("grasp", std::vector<double>{0});
  grasp.emplace<MockBackward>("retreat", succeed(0));
  expectError(errorsOf(last),
              "grasp (SerialContainer): retreat is PropagatingBackward and needs a "
              "generator-rooted stage after it; nothing follows it");

  Task before_connector("pick");
  before_connector.emplace<MockBackward>("approach", succeed(0));
  before_connector.emplace<MockConnector>("move", 0);
  before_connector.emplace<MockGenerator>("grasp", std::vector<double>{0});
  expectError(errorsOf(before_connector),
              "approach is PropagatingBackward and needs a generator-rooted stage after it, not "
              "the Connecting stage move");

  Task before_forward("pick");
  before_forward.emplace<MockGenerator>("current", std::vector<double>{0});
  before_forward.emplace<MockConnector>("move", 0);
  auto& pipeline = before_forward.emplace<SerialContainer>("pipeline");
  pipeline.emplace<MockBackward>("approach", succeed(0));
  pipeline.emplace<MockPropagator>("ik", succeed(0));
  const std::string before_forward_errors = errorsOf(before_forward);
  expectError(before_forward_errors,
              "pipeline (SerialContainer): approach is PropagatingBackward and needs a "
              "generator-rooted stage after it; ik needs a start state");
  // The container needs a start like ik: the connector is blamed for the goal side too.
  expectError(before_forward_errors, "pipeline follows a Connecting stage and must generate its own start");

  Task in_alternatives("pick");
  auto& alternatives = in_alternatives.emplace<Alternatives>("approaches");
  alternatives.emplace<MockBackward>("approach", succeed(0));
  alternatives.emplace<MockGenerator>("grasp", std::vector<double>{0});
  expectError(errorsOf(in_alternatives),
              "approaches (Alternatives): approach is PropagatingBackward; put it in a "
              "SerialContainer before the generator-rooted stage it extends");
}

TEST(TaskTest, PlanningAgainStartsFresh) {
  Task task("pick");
  task.emplace<MockGenerator>("grasp", std::vector<double>{1, 2});
  task.emplace<MockPropagator>("ik", reject({"grasp0"}, "out of reach", 1));

  const std::string first = task.report().toText();
  task.plan();
  const nlohmann::json once = task.report().toJson();
  task.plan();
  nlohmann::json twice = task.report().toJson();
  // Timings differ from run to run; counts and comments do not.
  EXPECT_EQ(twice["failures"], once["failures"]);
  EXPECT_EQ(twice["children"][1]["comments"], once["children"][1]["comments"]);
  EXPECT_EQ(twice["children"][0]["solutions"], 2);
  EXPECT_NE(first.find("not_run"), std::string::npos);
}

}  // namespace
}  // namespace graspsim::planner::task
