#include "runner/run_episode.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>
#include <thread>

#include "runner/task_builder.h"
#include "scenario/scenario.h"

namespace graspsim::runner {
namespace {

const scenario::Scenario& scenario(const std::string& name) {
  static std::map<std::string, scenario::Scenario> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) it = loaded.emplace(name, scenario::loadScenario("scenarios/" + name + ".yaml")).first;
  return it->second;
}

// Runs seeds 1..n with perception in the loop; returns the number of successes and reports
// every failure.
int successes(const scenario::Scenario& s, int n) {
  int ok = 0;
  for (uint64_t seed = 1; seed <= static_cast<uint64_t>(n); ++seed) {
    const EpisodeResult r = runEpisode(s, seed, {.capture = false});
    if (r.success()) {
      ++ok;
    } else {
      std::printf("%s seed %llu: %s: %s\n", s.name.c_str(), static_cast<unsigned long long>(seed),
                  outcomeName(r.outcome()), r.message().c_str());
    }
  }
  std::printf("%s: %d of %d\n", s.name.c_str(), ok, n);
  return ok;
}

const nlohmann::json* findStage(const nlohmann::json& node, const std::string& name) {
  if (node.value("name", "") == name) return &node;
  for (const nlohmann::json& child : node["children"]) {
    if (const nlohmann::json* found = findStage(child, name)) return found;
  }
  return nullptr;
}

// The arms that stand for users' robots (models/, scenarios/pick_cylinder_*.yaml): the UR5e in URDF-style frames with
// meshes and servos (analytic IK, the segmentation self filter), the same arm as URDF, a 6R arm that is not UR-type and
// a 7R arm as MJCF and as URDF (numeric IK), on the bundled scenario's seeds (bench/RESULTS.md).
TEST(TaskEpisodeTest, FixtureArmsPickTheBundledSeeds) {
  const std::string dir = std::string(GRASPSIM_SOURCE_DIR) + "/scenarios/";
  const scenario::Scenario yframes = scenario::loadScenario(dir + "pick_cylinder_ur5e_yframes.yaml");
  const scenario::Scenario generic = scenario::loadScenario(dir + "pick_cylinder_generic6r.yaml");
  const scenario::Scenario urdf = scenario::loadScenario(dir + "pick_cylinder_ur5e_urdf.yaml");
  const scenario::Scenario redundant = scenario::loadScenario(dir + "pick_cylinder_generic7r.yaml");
  const scenario::Scenario redundant_urdf = scenario::loadScenario(dir + "pick_cylinder_generic7r_urdf.yaml");
  EXPECT_GE(successes(yframes, 10), 10);
  EXPECT_GE(successes(urdf, 10), 10);
  EXPECT_GE(successes(generic, 10), 9);
  EXPECT_GE(successes(redundant, 10), 9);
  EXPECT_GE(successes(redundant_urdf, 10), 9);
}

TEST(TaskEpisodeTest, PickWithPerceptionInTheLoop) {
  const scenario::Scenario& s = scenario("pick_cylinder");
  EXPECT_GE(successes(s, 20), 19);
  const EpisodeResult r = runEpisode(s, 3, {.capture = false});
  ASSERT_TRUE(r.success()) << r.message();
  EXPECT_GE(r.metrics.at("lift_height_m"), s.success.min_lift);
  EXPECT_LE(r.metrics.at("max_slip_m"), s.success.max_slip);
  // The grasp was planned from what the camera saw: perception's error is recorded.
  const nlohmann::json& gt = r.perception.at("gt_errors").at(0);
  EXPECT_TRUE(gt.at("detected").get<bool>());
  EXPECT_LT(std::abs(gt.at("radius_err_m").get<double>()), 0.002);
  EXPECT_GT(r.perception.at("robot_points_removed").get<int>(), 0);
  EXPECT_GT(r.perception.at("grasp_scores").at("count").get<int>(), 0);
  // The task tree: every stage of the pick ran and the grasp IK found solutions.
  const nlohmann::json* ik = findStage(r.task, "grasp pose IK");
  ASSERT_NE(ik, nullptr);
  EXPECT_EQ(ik->at("status"), "succeeded");
  EXPECT_GT(ik->at("solutions").get<int>(), 0);
  EXPECT_EQ(r.attempts.size(), 1u);
}

TEST(TaskEpisodeTest, PickAndPlaceWithPerceptionInTheLoop) {
  const scenario::Scenario& s = scenario("pick_place_cylinder");
  EXPECT_GE(successes(s, 20), 18);
  const EpisodeResult r = runEpisode(s, 2, {.capture = false});
  ASSERT_TRUE(r.success()) << r.message();
  EXPECT_LE(r.metrics.at("place_error_m"), s.task.place->tolerance);
  EXPECT_LE(r.metrics.at("place_tilt_deg"), s.task.place->max_tilt_deg);
  const nlohmann::json* release = findStage(r.task, "release");
  ASSERT_NE(release, nullptr);
  EXPECT_EQ(release->at("status"), "succeeded");
}

TEST(TaskEpisodeTest, ClutterWithObstaclesKnownOnlyFromPerception) {
  EXPECT_GE(successes(scenario("clutter"), 20), 17);
}

TEST(TaskEpisodeTest, UnreachableTargetFailsAtTheGraspIkStageWithItsReason) {
  scenario::Scenario s = scenario("pick_cylinder");
  // Table, can and camera moved 2 m away: the camera sees the can, the arm cannot reach it.
  s.table.center_xy = {2.0, 0.0};
  s.objects[0].xy = {common::Distribution::fixed(2.0), common::Distribution::fixed(0.0)};
  s.cameras[0].position[0] = common::Distribution::fixed(2.65);
  (*s.cameras[0].look_at)[0] = common::Distribution::fixed(2.0);
  const EpisodeResult r = runEpisode(s, 1, {.capture = false});
  ASSERT_EQ(r.outcome(), EpisodeOutcome::kIkFailed) << outcomeName(r.outcome()) << ": " << r.message();
  EXPECT_NE(r.message().find("grasp pose IK: no IK solution for grasp 1 of"), std::string::npos) << r.message();
  EXPECT_NE(r.message().find("out of reach"), std::string::npos) << r.message();
  EXPECT_EQ(r.sim_time_s, 0.0);  // nothing was executed
  const nlohmann::json* ik = findStage(r.task, "grasp pose IK");
  ASSERT_NE(ik, nullptr);
  EXPECT_EQ(ik->at("status"), "failed");
  EXPECT_EQ(ik->at("solutions").get<int>(), 0);
  EXPECT_FALSE(ik->at("comments").empty());
  EXPECT_NE(r.task_text.find("grasp pose IK (Generator) failed"), std::string::npos) << r.task_text;
}

TEST(TaskEpisodeTest, TargetThePerceptionCannotFindIsAPerceptionMiss) {
  scenario::Scenario s = scenario("pick_cylinder");
  // The camera looks away from the table.
  (*s.cameras[0].look_at)[1] = common::Distribution::fixed(3.0);
  const EpisodeResult r = runEpisode(s, 1, {.capture = false});
  EXPECT_EQ(r.outcome(), EpisodeOutcome::kPerceptionMiss) << outcomeName(r.outcome()) << ": " << r.message();
  EXPECT_EQ(r.sim_time_s, 0.0);
  // It looked again as often as the scenario allows, then gave up.
  ASSERT_EQ(r.attempts.size(), static_cast<std::size_t>(s.task.retries + 1)) << r.attempts.dump();
  for (const nlohmann::json& a : r.attempts) EXPECT_EQ(a.at("outcome"), "perception_miss");
}

TEST(TaskEpisodeTest, SameSeedSameResult) {
  const scenario::Scenario& s = scenario("clutter");
  const EpisodeResult a = runEpisode(s, 5, {.capture = false});
  const EpisodeResult b = runEpisode(s, 5, {.capture = false});
  ASSERT_FALSE(a.final_qpos.empty());
  EXPECT_EQ(a.final_qpos, b.final_qpos);  // exact
  EXPECT_EQ(toJson(a, false).dump(), toJson(b, false).dump());
}

// Reentrant: two episodes in two threads at once give what they give one after the other.
TEST(TaskEpisodeTest, EpisodesInTwoThreadsMatchTheSameEpisodesInSequence) {
  const scenario::Scenario& s = scenario("clutter");
  const EpisodeResult a = runEpisode(s, 3, {.capture = false});
  const EpisodeResult b = runEpisode(s, 4, {.capture = false});
  EpisodeResult a2, b2;
  std::thread ta([&] { a2 = runEpisode(s, 3, {.capture = false}); });
  std::thread tb([&] { b2 = runEpisode(s, 4, {.capture = false}); });
  ta.join();
  tb.join();
  ASSERT_FALSE(a.final_qpos.empty());
  EXPECT_EQ(a.final_qpos, a2.final_qpos);
  EXPECT_EQ(b.final_qpos, b2.final_qpos);
  EXPECT_NE(a.final_qpos, b.final_qpos);
  EXPECT_EQ(toJson(a, false).dump(), toJson(a2, false).dump());
  EXPECT_EQ(toJson(b, false).dump(), toJson(b2, false).dump());
}

TEST(TaskEpisodeTest, FailedExecutionIsPerceivedPlannedAndTriedAgain) {
  scenario::Scenario s = scenario("pick_cylinder");
  s.gripper.grip_force = 0.5;  // N per finger: too weak even to close the fingers on the can
  const EpisodeResult r = runEpisode(s, 1, {.capture = false});
  ASSERT_FALSE(r.success());
  // Every attempt failed in execution; after each the robot backed off, looked again and
  // planned again: the scenario's two retries.
  ASSERT_EQ(r.attempts.size(), 3u) << r.attempts.dump();
  for (const nlohmann::json& a : r.attempts) {
    EXPECT_EQ(a.at("plan"), "success") << r.attempts.dump();
    EXPECT_EQ(a.at("outcome"), "missed_grasp") << r.attempts.dump();
  }
  s.task.retries = 0;
  const EpisodeResult once = runEpisode(s, 1, {.capture = false});
  EXPECT_EQ(once.attempts.size(), 1u);
  EXPECT_FALSE(once.success());
}

TEST(TaskEpisodeTest, CustomStageTreeFromTheScenario) {
  const scenario::Scenario& s = scenario("custom_pick");
  const EpisodeResult r = runEpisode(s, 1, {.capture = false});
  ASSERT_TRUE(r.success()) << outcomeName(r.outcome()) << ": " << r.message();
  // The tree is the YAML's: its names, in its order.
  std::vector<std::string> names;
  for (const nlohmann::json& child : r.task.at("children")) names.push_back(child.at("name"));
  EXPECT_EQ(names, (std::vector<std::string>{"current", "open gripper", "move to grasp", "grasp"}));
  const nlohmann::json* approach = findStage(r.task, "approach");
  ASSERT_NE(approach, nullptr);
  EXPECT_EQ(approach->at("type"), "PropagatingBackward");
}

// pick_place_cylinder's scene with its task written as a custom tree: the place side is its own
// generator-rooted container, joined to the pick by a Connect that only bridges states holding
// the can the same way.
std::string customPickPlace(const std::string& gripper_width) {
  std::string yaml = R"(
name: custom_pick_place
robot: {model: ../models/ur5e_gripper.xml, base: {position: [0, 0, 0], yaw_deg: 180}, home: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]}
table: {size: [1.1, 1.2], center: [0.35, 0.0]}
objects:
  - {name: can, shape: cylinder, radius: 0.03, height: 0.12, mass: 0.3, position: [0.5, 0.12], color: [0.85, 0.25, 0.2, 1]}
cameras:
  - {name: front, resolution: [640, 480], fovy_deg: 58, position: [1.1, 0.0, 0.65], look_at: [0.45, 0.0, 0.0]}
task:
  type: custom
  target: can
  place: {region: {x: [0.40, 0.55], y: [-0.25, -0.10]}}
  stages:
    - {type: current_state}
    - {type: gripper, name: open, width: open}
    - {type: connect, name: to grasp}
    - type: serial
      name: pick
      children:
        - {type: move_relative, name: approach, direction: [0, 0, 1], frame: tcp, min_distance: 0.1, max_distance: 0.15}
        - {type: compute_ik, name: grasp IK, max_ik_solutions: 2, children: [{type: generate_grasps, max_candidates: 8}]}
        - {type: gripper, name: close, width: WIDTH}
        - {type: modify_planning_scene, name: attach, attach: target}
        - {type: modify_planning_scene, name: lift off, allow: [target, table]}
        - {type: move_relative, name: lift, direction: [0, 0, 1], min_distance: 0.1, max_distance: 0.15}
        - {type: modify_planning_scene, name: carry, forbid: [target, table]}
    - {type: connect, name: transport, max_solutions: 4}
    - type: serial
      name: place
      children:
        - {type: move_relative, name: lower, direction: [0, 0, -1], min_distance: 0.15, max_distance: 0.15}
        - {type: compute_ik, name: place IK, max_ik_solutions: 1, children: [{type: generate_place_pose}]}
        - {type: gripper, name: release, width: open}
        - {type: modify_planning_scene, name: detach, detach: target}
        - {type: move_relative, name: retreat, direction: [0, 0, -1], frame: tcp, min_distance: 0.05, max_distance: 0.1}
)";
  yaml.replace(yaml.find("WIDTH"), 5, gripper_width);
  return yaml;
}

TEST(TaskEpisodeTest, CustomPickAndPlaceTree) {
  const scenario::Scenario s = scenario::parseScenario(customPickPlace("close"), "scenarios/custom_pick_place.yaml");
  const EpisodeResult r = runEpisode(s, 1, {.capture = false});
  ASSERT_TRUE(r.success()) << outcomeName(r.outcome()) << ": " << r.message() << "\n" << r.task_text;
  EXPECT_LE(r.metrics.at("place_error_m"), s.task.place->tolerance);
  const nlohmann::json* place_ik = findStage(r.task, "place IK");
  ASSERT_NE(place_ik, nullptr);
  EXPECT_GT(place_ik->at("solutions").get<int>(), 0);
  const nlohmann::json* lower = findStage(r.task, "lower");
  ASSERT_NE(lower, nullptr);
  EXPECT_EQ(lower->at("type"), "PropagatingBackward");
  const nlohmann::json* transport = findStage(r.task, "transport");
  ASSERT_NE(transport, nullptr);
  EXPECT_GT(transport->at("solutions").get<int>(), 0);
  EXPECT_LE(transport->at("solutions").get<int>(), 4);  // its max_solutions
}

// A stage the robot cannot do (a commanded width of a force-controlled gripper) is refused when
// the file is loaded, by the stage catalogue, naming its line; it never reaches the builder.
TEST(TaskEpisodeTest, CustomStageTheRobotCannotDoIsRejectedAtLoadNamingItsLine) {
  try {
    scenario::parseScenario(customPickPlace("0.05"), "scenarios/custom_pick_place.yaml");
    FAIL() << "expected a ScenarioError";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("scenarios/custom_pick_place.yaml:22:47:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("force-controlled"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspsim::runner
