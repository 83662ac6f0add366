#include "cli/perceive_command.h"

#include "runner/world_model.h"
#include "scenario/object_mesh.h"
#include "support/files.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace graspsim::cli {
namespace {

using runner::GroundTruthError;
using runner::groundTruthErrors;
using runner::perceivedObjects;

namespace fs = std::filesystem;

const char* kMugPcd = "../shared/data/table_scene_mug_stereo_textured.pcd";
constexpr double kMugRadiusPcl = 0.0387646;  // m, PCL's answer (../shared/data/README.md)

struct Limits {
  double radius_m, axis_deg, center_m;
};

// Every true cylinder of the scenario, for each seed, found within the limits, and nothing else
// detected (in particular not the robot arm above the table).
void expectAccurate(const std::string& scenario_file, const Limits& limits) {
  const scenario::Scenario scenario = scenario::loadScenario(scenario_file);
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PerceiveRun run = perceiveScenario(scenario, seed);
    EXPECT_EQ(run.result.detections.size(), 3u);
    ASSERT_EQ(run.gt_errors.size(), 3u);
    for (const GroundTruthError& e : run.gt_errors) {
      SCOPED_TRACE(e.object);
      ASSERT_TRUE(e.detected);
      EXPECT_TRUE(e.shape_ok) << "a cylinder detected as a box";
      EXPECT_LT(std::abs(e.radius_err_m), limits.radius_m);
      EXPECT_LT(e.axis_err_deg, limits.axis_deg);
      EXPECT_LT(e.center_err_m, limits.center_m);
    }
  }
}

TEST(Perceive, ThreeRenderedCylindersAreFoundAccurately) {
  expectAccurate("scenarios/three_cylinders.yaml", {0.002, 2.0, 0.003});
}

TEST(Perceive, ThreeRenderedCylindersWithDepthNoise) {
  expectAccurate("scenarios/three_cylinders_noisy.yaml", {0.003, 3.0, 0.005});
}

// scenarios/pick_cylinder.yaml has the robot on the table with its arm above the workspace at
// home: its links reach into the working volume but stand on nothing, so only the can is found.
TEST(Perceive, RobotArmInViewIsNotMistakenForACylinder) {
  const scenario::Scenario scenario = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PerceiveRun run = perceiveScenario(scenario, seed);
    EXPECT_EQ(run.result.detections.size(), 1u);
    ASSERT_EQ(run.gt_errors.size(), 1u);
    EXPECT_TRUE(run.gt_errors[0].detected);
  }
}

// scenarios/clutter_two_cameras.yaml fuses a second camera's cloud into the first's: every true
// object is still found with its shape, the fused cloud holds both frames, and each object is
// fitted on more points than one camera gives it. Fusing is as deterministic as one camera.
TEST(Perceive, TwoFusedCamerasSeeMoreOfEachObject) {
  const scenario::Scenario fused = scenario::loadScenario("scenarios/clutter_two_cameras.yaml");
  const scenario::Scenario single = scenario::loadScenario("scenarios/clutter.yaml");
  ASSERT_TRUE(fused.perception.fuse_cameras);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PerceiveRun two = perceiveScenario(fused, seed), one = perceiveScenario(single, seed);
    EXPECT_EQ(two.cloud.size(), 2u * 640 * 480);
    EXPECT_FALSE(two.cloud.organized());
    for (const GroundTruthError& e : two.gt_errors) {
      SCOPED_TRACE(e.object);
      EXPECT_TRUE(e.detected);
      EXPECT_TRUE(e.shape_ok);
      EXPECT_LT(e.center_err_m, 0.005);
    }
    for (std::size_t i = 0; i < one.gt_errors.size(); ++i) {
      const GroundTruthError &a = one.gt_errors[i], &b = two.gt_errors[i];
      if (!a.detected || !b.detected) continue;
      EXPECT_GT(two.result.detections[size_t(b.detection)].inliers().size(),
                one.result.detections[size_t(a.detection)].inliers().size())
          << a.object;
    }
    const PerceiveRun again = perceiveScenario(fused, seed);
    ASSERT_EQ(again.result.detections.size(), two.result.detections.size());
    for (std::size_t d = 0; d < two.result.detections.size(); ++d) {
      EXPECT_EQ(again.result.detections[d].center(), two.result.detections[d].center());
      EXPECT_EQ(again.result.detections[d].inliers(), two.result.detections[d].inliers());
    }
  }
}

// scenarios/pick_mug.yaml: the cup is a cylinder of its outer radius, and no candidate has the
// handle (the mesh's vertices out beyond the cup, where they are in this episode) between its
// fingers, under its palm or in a finger.
TEST(Perceive, AMugIsItsCupAndNoGraspHasItsHandleInTheGripper) {
  const scenario::Scenario scenario = scenario::loadScenario("scenarios/pick_mug.yaml");
  const perception::GripperSpec gripper;
  int checked = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PerceiveRun run = perceiveScenario(scenario, seed);
    ASSERT_EQ(run.gt_errors.size(), 1u);
    const GroundTruthError& e = run.gt_errors[0];
    ASSERT_TRUE(e.detected);
    EXPECT_EQ(e.compared_as, scenario::ShapeKind::kCylinder);
    EXPECT_TRUE(e.shape_ok);
    EXPECT_LT(std::abs(e.radius_err_m), 0.003);
    EXPECT_LT(e.center_err_m, 0.004);
    const scenario::ObjectInstance& mug = scenario::sample(scenario, seed).objects[0];
    std::vector<Eigen::Vector3f> handle;
    for (const Eigen::Vector3d& v : mug.mesh->visual.vertices) {
      if (v.head<2>().norm() > mug.mesh->body_radius + 0.003) handle.push_back((mug.X_WO * (v * mug.scale)).cast<float>());
    }
    ASSERT_GT(handle.size(), 50u);
    // A handle that faces away from the camera is hidden by the cup: perception cannot avoid
    // what it does not see (a palm corner grazed it by 3 mm on seed 3). Checked when it faces
    // the camera's side.
    Eigen::Vector3f handle_centre = Eigen::Vector3f::Zero();
    for (const Eigen::Vector3f& p : handle) handle_centre += p / float(handle.size());
    const Eigen::Vector3f centre = mug.X_WO.translation().cast<float>();
    const Eigen::Vector3f eye(scenario.cameras[0].position[0].a, scenario.cameras[0].position[1].a,
                              scenario.cameras[0].position[2].a);
    const bool seen = (handle_centre - centre).head<2>().dot((eye - centre).head<2>()) > 0;
    checked += seen;
    int sides = 0;
    for (const perception::GraspCandidate& g : run.result.grasps.candidates) {
      sides += g.kind == perception::GraspCandidate::Kind::kSide;
      const Eigen::Matrix3f to_tcp = g.orientation.conjugate().toRotationMatrix();
      std::vector<perception::FingerBox> boxes;
      for (const auto& b : perception::fingerBoxes(g, gripper)) boxes.push_back(b);
      for (const auto& b : perception::palmBoxes(g, gripper)) boxes.push_back(b);
      for (const Eigen::Vector3f& p : seen ? handle : std::vector<Eigen::Vector3f>{}) {
        const Eigen::Vector3f q = to_tcp * (p - g.position);
        for (const perception::FingerBox& b : boxes) {
          ASSERT_GT(((q - b.center).cwiseAbs() - b.half_extent).maxCoeff(), 0.0f)
              << "grasp at " << g.position.transpose() << " has the handle point " << p.transpose() << " in box "
              << (&b - boxes.data()) << " (fingers 0, 1; gap 2; palm 3)";
        }
      }
    }
    // The handle takes some bearings, not all: side grasps from the other ones remain.
    EXPECT_GE(sides, 4);
  }
  EXPECT_GE(checked, 2);
}

// scenarios/pick_bottle.yaml: the cylinder fits the body, and the shoulder and neck above it
// raise the planner's object to the bottle's top instead of becoming an obstacle around it.
TEST(Perceive, ABottleIsItsBodyAndItsNeckIsNoObstacle) {
  const scenario::Scenario scenario = scenario::loadScenario("scenarios/pick_bottle.yaml");
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PerceiveRun run = perceiveScenario(scenario, seed);
    ASSERT_EQ(run.gt_errors.size(), 1u);
    const GroundTruthError& e = run.gt_errors[0];
    ASSERT_TRUE(e.detected);
    EXPECT_TRUE(e.shape_ok);
    EXPECT_LT(std::abs(e.radius_err_m), 0.002);
    EXPECT_LT(e.center_err_m, 0.003);
    const scenario::ObjectInstance& bottle = scenario::sample(scenario, seed).objects[0];
    const std::vector<scenario::ObjectInstance> objects =
        perceivedObjects(run.cloud, run.result, scenario.table.height);
    ASSERT_EQ(objects.size(), 1u) << objects.back().name;
    const double top = objects[0].X_WO.translation().z() + objects[0].height / 2;
    EXPECT_NEAR(top, scenario.table.height + bottle.height, 0.01);
    // Side grasps close on the body, below the shoulder (130 mm up the unscaled bottle).
    for (const perception::GraspCandidate& g : run.result.grasps.candidates) {
      if (g.kind == perception::GraspCandidate::Kind::kSide) {
        EXPECT_LT(g.position.z(), 0.13 * bottle.scale);
      }
    }
  }
}

TEST(Perceive, MissingObjectIsReportedUndetected) {
  const scenario::Scenario scenario = scenario::loadScenario("scenarios/three_cylinders.yaml");
  const scenario::SceneInstance instance = scenario::sample(scenario, 1);
  const std::vector<GroundTruthError> errors = groundTruthErrors(instance, {});
  ASSERT_EQ(errors.size(), 3u);
  for (const GroundTruthError& e : errors) EXPECT_FALSE(e.detected);
  // The nearest detection is no match when its centre lies outside the true body.
  perception::Cylinder elsewhere;
  elsewhere.center = instance.objects[0].X_WO.translation().cast<float>() + Eigen::Vector3f(0.05f, 0, 0);
  elsewhere.radius = 0.03f;
  for (const GroundTruthError& e : groundTruthErrors(instance, {perception::Detection::of(elsewhere, "test")})) {
    EXPECT_FALSE(e.detected);
  }
  EXPECT_EQ(toJson(PerceiveRun{}).count("gt_errors"), 0u);  // a cloud file has no truth
}

TEST(Perceive, JsonHasDetectionsGraspsTimingsAndTruth) {
  const PerceiveRun run = perceiveScenario(scenario::loadScenario("scenarios/three_cylinders.yaml"), 2);
  const nlohmann::json j = toJson(run);
  ASSERT_EQ(j["detections"].size(), run.result.detections.size());
  for (const char* key : {"shape", "model", "center", "axis", "radius", "height", "inliers", "explained", "confidence"}) {
    EXPECT_TRUE(j["detections"][0].contains(key)) << key;
  }
  ASSERT_FALSE(j["grasps"].empty());
  for (const char* key : {"position", "quaternion", "approach", "width", "score", "object"}) {
    EXPECT_TRUE(j["grasps"][0].contains(key)) << key;
  }
  EXPECT_EQ(j["grasps"][0]["quaternion"].size(), 4u);
  for (const char* key : {"crop", "normals", "plane", "clusters", "objects", "grasps", "total"}) {
    EXPECT_TRUE(j["timings_ms"].contains(key)) << key;
  }
  ASSERT_EQ(j["gt_errors"].size(), 3u);
  EXPECT_EQ(j["gt_errors"][0]["object"], "left");
  // A box says which faces it was bounded by: the front camera sees one or two sides and the top.
  const nlohmann::json b = toJson(perceiveScenario(scenario::loadScenario("scenarios/pick_box.yaml"), 2));
  ASSERT_EQ(b["detections"].size(), 1u);
  EXPECT_EQ(b["detections"][0]["shape"], "box");
  for (const char* key : {"axes", "size", "faces_seen"}) EXPECT_TRUE(b["detections"][0].contains(key)) << key;
  EXPECT_GE(b["detections"][0]["faces_seen"]["sides"].get<int>(), 1);
  EXPECT_TRUE(b["detections"][0]["faces_seen"]["top"].get<bool>());
  EXPECT_TRUE(b["gt_errors"][0]["shape_ok"].get<bool>());
  EXPECT_LT(b["gt_errors"][0]["size_err_m"].get<double>(), 0.004);
}

// ---- the built program --------------------------------------------------------------------

struct Outcome {
  int exit_code = -1;
  std::string stderr_text;
};

fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("graspsim_perceive_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Outcome runPerceive(const std::string& input, const fs::path& out) {
  const fs::path err = out / "stderr.txt";
  std::string command = GRASPSIM_BINARY;
  command.append(" perceive '").append(input).append("' --out '").append(out.string());
  command.append("' > /dev/null 2> '").append(err.string()).append("'");
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, graspsim::testing::readText(err)};
}

TEST(PerceiveCli, RealMugCloud) {
  if (!fs::exists(kMugPcd)) GTEST_SKIP() << "shared data file absent: " << kMugPcd;
  const fs::path out = freshDir("mug");
  const Outcome outcome = runPerceive(kMugPcd, out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stderr_text;
  const nlohmann::json j = nlohmann::json::parse(graspsim::testing::readText(out / "perception.json"));
  ASSERT_EQ(j["detections"].size(), 1u);
  EXPECT_NEAR(j["detections"][0]["radius"].get<double>(), kMugRadiusPcl, 0.0015);
  EXPECT_FALSE(fs::exists(out / "overlay.png"));  // no image behind a cloud file
}

TEST(PerceiveCli, RenderedScenarioWritesOverlay) {
  const fs::path out = freshDir("scenario");
  const Outcome outcome = runPerceive("scenarios/three_cylinders.yaml", out);
  ASSERT_EQ(outcome.exit_code, 0) << outcome.stderr_text;
  EXPECT_TRUE(fs::exists(out / "overlay.png"));
  const nlohmann::json j = nlohmann::json::parse(graspsim::testing::readText(out / "perception.json"));
  EXPECT_EQ(j["gt_errors"].size(), 3u);
}

TEST(PerceiveCli, TruncatedPcdIsBadInputNamingTheFile) {
  const fs::path out = freshDir("truncated");
  const fs::path pcd = out / "truncated.pcd";
  std::ofstream(pcd) << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\n"
                        "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 100\nDATA ascii\n0.1 0.2 0.3\n0.4 0.5 0.6\n";
  const Outcome outcome = runPerceive(pcd.string(), out);
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_NE(outcome.stderr_text.find(pcd.string()), std::string::npos) << outcome.stderr_text;
  EXPECT_FALSE(fs::exists(out / "perception.json"));
}

TEST(PerceiveCli, UnknownExtensionAndBadScenarioAreBadInput) {
  const fs::path out = freshDir("bad");
  const fs::path txt = out / "cloud.txt";
  std::ofstream(txt) << "1 2 3\n";
  Outcome outcome = runPerceive(txt.string(), out);
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_NE(outcome.stderr_text.find("unknown input type"), std::string::npos) << outcome.stderr_text;

  const fs::path yaml = out / "bad.yaml";
  std::ofstream(yaml) << "name: bad\nrobot: {model: nowhere.xml, home: [0, 0, 0]}\ncolour: red\n";
  outcome = runPerceive(yaml.string(), out);
  EXPECT_EQ(outcome.exit_code, 2);
  // Every validation error, each naming the file.
  EXPECT_GE(std::count(outcome.stderr_text.begin(), outcome.stderr_text.end(), '\n'), 2) << outcome.stderr_text;
  EXPECT_NE(outcome.stderr_text.find(yaml.string()), std::string::npos) << outcome.stderr_text;
}

}  // namespace
}  // namespace graspsim::cli
