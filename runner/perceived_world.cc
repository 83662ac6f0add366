#include "runner/perceived_world.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "common/seeds.h"
#include "perception/clustering.h"
#include "perception/filters.h"
#include "perception/grasp.h"
#include "perception/normals.h"
#include "scenario/colour.h"
#include "scenario/object_mesh.h"
#include "sim/scene.h"
#include "sim/self_filter.h"

namespace graspsim::runner {
namespace {

using perception::GraspCandidate;

constexpr std::size_t kMaxGrasps = 24;             // best perception candidates handed to the planner

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180.0 / std::numbers::pi;
}

// The true object as the detection it should have been (no inliers).
perception::Detection asDetection(const scenario::ObjectInstance& truth) {
  if (truth.shape == scenario::ShapeKind::kCylinder) {
    perception::Cylinder c;
    c.center = truth.X_WO.translation().cast<float>();
    c.axis = truth.X_WO.linear().col(2).cast<float>();
    c.radius = static_cast<float>(truth.radius);
    c.height = static_cast<float>(truth.height);
    c.confidence = 1.0f;
    c.coverage = 1.0f;
    return perception::Detection::of(std::move(c), "truth");
  }
  perception::Box b;
  b.center = truth.X_WO.translation().cast<float>();
  b.axes = truth.X_WO.linear().cast<float>();
  b.size = truth.size.cast<float>();
  b.confidence = 1.0f;
  return perception::Detection::of(std::move(b), "truth");
}

double footprintRadiusOf(const scenario::ObjectInstance& o) {
  return o.shape == scenario::ShapeKind::kCylinder ? o.radius : 0.5 * std::min(o.size.x(), o.size.y());
}

}  // namespace

scenario::ObjectInstance primitiveOf(const scenario::ObjectInstance& o) {
  if (o.shape != scenario::ShapeKind::kMesh) return o;
  const scenario::ObjectMesh& mesh = *o.mesh;
  scenario::ObjectInstance p = o;
  p.mesh = nullptr;
  Eigen::Vector3d centre = mesh.bounds.center() * o.scale;
  if (mesh.round) {
    p.shape = scenario::ShapeKind::kCylinder;
    p.radius = mesh.body_radius * o.scale;
    centre.head<2>().setZero();  // about the mesh's z axis
  } else {
    p.shape = scenario::ShapeKind::kBox;
  }
  p.X_WO = o.X_WO * Eigen::Translation3d(centre);
  return p;
}

namespace {

// A box's errors: the detected axis nearest to the true x (by the yaw, modulo 90 degrees)
// decides which detected extent is compared with which true one.
void boxErrors(const perception::Box& found, const scenario::ObjectInstance& truth, GroundTruthError& e) {
  const Eigen::Matrix3d R_true = truth.X_WO.linear();
  const Eigen::Matrix3d R_found = found.axes.cast<double>();
  int match_x = 0;
  double best = -1;
  for (int a = 0; a < 2; ++a) {
    const double c = std::abs(R_found.col(a).dot(R_true.col(0)));
    if (c > best) best = c, match_x = a;
  }
  const Eigen::Vector3d size(found.size[match_x], found.size[1 - match_x], found.size.z());
  e.size_err_m = (size - truth.size).cwiseAbs().maxCoeff();
  e.axis_err_deg = std::max(angleDeg(R_found.col(match_x), R_true.col(0)), angleDeg(R_found.col(2), R_true.col(2)));
}

GroundTruthError errorOf(const scenario::ObjectInstance& object, const std::vector<perception::Detection>& detections) {
  GroundTruthError e;
  e.object = object.name;
  e.shape = object.shape;
  const scenario::ObjectInstance truth = primitiveOf(object);
  e.compared_as = truth.shape;
  const Eigen::Vector3d true_center = truth.X_WO.translation();
  const bool horizontal = object.shape == scenario::ShapeKind::kMesh;
  double nearest = INFINITY;
  for (size_t d = 0; d < detections.size(); ++d) {
    Eigen::Vector3d offset = detections[d].center().cast<double>() - true_center;
    if (horizontal) offset.z() = 0;
    const double distance = offset.norm();
    if (distance < nearest) {
      nearest = distance;
      e.detection = int(d);
    }
  }
  // A nearest detection whose centre is outside the true body belongs to something else.
  e.detected = nearest < footprintRadiusOf(truth);
  if (!e.detected) {
    e.detection = -1;
    return e;
  }
  const perception::Detection& found = detections[size_t(e.detection)];
  e.center_err_m = nearest;
  e.shape_ok = (found.shape == perception::Shape::kCylinder) == (truth.shape == scenario::ShapeKind::kCylinder);

  if (!e.shape_ok) return e;
  if (found.shape == perception::Shape::kCylinder) {
    e.radius_err_m = found.cylinder.radius - truth.radius;
    e.axis_err_deg = angleDeg(found.cylinder.axis.cast<double>(), truth.X_WO.linear().col(2));
  } else {
    boxErrors(found.box, truth, e);
  }
  return e;
}

nlohmann::json vec(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json detectionJson(const perception::Detection& d) {
  nlohmann::json j = {{"shape", perception::toString(d.shape)}, {"model", d.model},
                      {"center", vec(d.center())},              {"inliers", d.inliers().size()},
                      {"explained", d.explained},               {"confidence", d.confidence()}};
  if (d.shape == perception::Shape::kCylinder) {
    j["axis"] = vec(d.cylinder.axis);
    j["radius"] = d.cylinder.radius;
    j["height"] = d.cylinder.height;
  } else {
    j["axes"] = {vec(d.box.axes.col(0)), vec(d.box.axes.col(1)), vec(d.box.axes.col(2))};
    j["size"] = vec(d.box.size);
    j["faces_seen"] = {{"sides", d.box.side_faces}, {"top", d.box.top_face}};
  }
  return j;
}

nlohmann::json graspJson(const GraspCandidate& g) {
  return {{"kind", g.kind == GraspCandidate::Kind::kSide ? "side" : "top"},
          {"position", vec(g.position)},
          {"quaternion", g.quaternionWxyz()},
          {"approach", vec(g.approach())},
          {"width", g.width},
          {"score", g.score},
          {"object", g.object}};
}

nlohmann::json timingsJson(const perception::PipelineTimings& t, std::optional<double> render_ms) {
  nlohmann::json j = {{"crop", t.crop},       {"normals", t.normals}, {"plane", t.plane}, {"clusters", t.clusters},
                      {"objects", t.objects}, {"grasps", t.grasps},   {"total", t.total}};
  if (render_ms) j["render"] = *render_ms;  // not part of total
  return j;
}


}  // namespace

int matchTarget(const perception::PointCloud& cloud, const std::vector<perception::Detection>& detections,
                const std::array<float, 4>& rgba, double& distance) {
  const Eigen::Vector3d want(rgba[0], rgba[1], rgba[2]);
  int best = -1;
  distance = INFINITY;
  if (cloud.colors.size() != cloud.points.size()) return -1;  // a depth-only cloud
  for (std::size_t c = 0; c < detections.size(); ++c) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i : detections[c].inliers()) {
      const auto& rgb = cloud.colors[static_cast<std::size_t>(i)];
      sum += Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
    }
    const double d = scenario::colourDistance(sum, want);
    if (d < distance) {
      distance = d;
      best = static_cast<int>(c);
    }
  }
  return distance <= scenario::kMaxSameColourDistance ? best : -1;
}

namespace {

// The box from the table up around some cloud points, aligned with their principal axes in the
// table plane: a yawed box's world-aligned bound would reach up to 41% further out and block
// grasps next to it.
scenario::ObjectInstance boxAround(const perception::PointCloud& cloud, const std::vector<int>& points, double table_height,
                              std::string name) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int i : points) mean += cloud.points[static_cast<std::size_t>(i)].head<2>().cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int i : points) {
    const Eigen::Vector2d d = cloud.points[static_cast<std::size_t>(i)].head<2>().cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R.topLeftCorner<2, 2>() = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvectors();
  if (R.determinant() < 0) R.col(1) = -R.col(1);
  Eigen::AlignedBox3d box;  // in the box frame
  for (int i : points) box.extend(R.transpose() * cloud.points[static_cast<std::size_t>(i)].cast<double>());
  box.min().z() = table_height;
  scenario::ObjectInstance o;
  o.name = std::move(name);
  o.shape = scenario::ShapeKind::kBox;
  o.size = box.sizes().cwiseMax(0.01);
  o.height = o.size.z();
  o.X_WO.linear() = R;
  o.X_WO.translation() = R * box.center();
  return o;
}

// Points of a detection's cluster that its model does not explain: a neighbour that touched
// it in the image and was clustered with it (`beside`), or the object's own upper part, which
// stands on the model's top within its footprint (a bottle's shoulder and neck above the body
// the cylinder fits): the latter raise the model's top (`top_above`, m above the model's top)
// rather than become an obstacle wrapping the object.
struct Unexplained {
  std::vector<int> beside;
  float top_above = 0;
};

Unexplained unexplained(const perception::PointCloud& cloud, const std::vector<int>& cluster,
                        const perception::Detection& d) {
  constexpr float kSurfaceBand = 0.015f;  // m beyond the surface
  constexpr float kFootprintMargin = 0.005f;
  const Eigen::Vector3f up = d.up();
  const Eigen::Vector3f top = d.center() + 0.5f * d.height() * up;
  Unexplained out;
  for (int i : cluster) {
    const Eigen::Vector3f& p = cloud.points[static_cast<std::size_t>(i)];
    if (d.signedDistance(p) <= kSurfaceBand) continue;
    const float above = (p - top).dot(up);
    // Within the footprint: the distance to the model of the point moved down onto the top.
    if (above > 0 && d.signedDistance(p - above * up) <= kFootprintMargin) {
      out.top_above = std::max(out.top_above, above);
    } else {
      out.beside.push_back(i);
    }
  }
  return out;
}

}  // namespace

std::vector<scenario::ObjectInstance> perceivedObjects(const perception::PointCloud& cloud,
                                                  const perception::PerceptionResult& p, double table_height) {
  constexpr int kMinObstaclePoints = 50;
  std::vector<scenario::ObjectInstance> objects;
  std::vector<Unexplained> rest;
  for (std::size_t d = 0; d < p.detections.size(); ++d) {
    const perception::Detection& found = p.detections[d];
    rest.push_back(unexplained(cloud, p.clusters[static_cast<std::size_t>(found.cluster)], found));
    scenario::ObjectInstance o;
    o.name = std::string(perception::toString(found.shape)) + "_" + std::to_string(d);
    if (found.shape == perception::Shape::kCylinder) {
      const perception::Cylinder& cyl = found.cylinder;
      o.shape = scenario::ShapeKind::kCylinder;
      o.radius = cyl.radius;
      o.height = cyl.height;
      o.X_WO.translation() = cyl.center.cast<double>();
      o.X_WO.linear() =
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), cyl.axis.cast<double>()).toRotationMatrix();
    } else {
      o.shape = scenario::ShapeKind::kBox;
      o.size = found.box.size.cast<double>();
      o.height = o.size.z();
      o.X_WO.translation() = found.box.center.cast<double>();
      o.X_WO.linear() = found.box.axes.cast<double>();
    }
    // Its upper part raises the top; the bottom stays.
    const double raise = rest.back().top_above;
    o.height += raise;
    o.size.z() += raise;
    o.X_WO.translation() += 0.5 * raise * found.up().cast<double>();
    objects.push_back(o);
  }
  std::vector<uint8_t> explained(p.clusters.size(), 0);
  for (std::size_t d = 0; d < p.detections.size(); ++d) {
    const perception::Detection& found = p.detections[d];
    explained[static_cast<std::size_t>(found.cluster)] = 1;
    // Each group of them apart: one box around points on both sides would cover the detection.
    perception::ClusterOptions groups;
    groups.min_size = kMinObstaclePoints;
    const std::vector<std::vector<int>> beside = perception::euclideanClusters(cloud, rest[d].beside, groups);
    for (std::size_t k = 0; k < beside.size(); ++k) {
      objects.push_back(
          boxAround(cloud, beside[k], table_height, "beside_" + objects[d].name + "_" + std::to_string(k)));
    }
  }
  for (std::size_t k = 0; k < p.clusters.size(); ++k) {
    if (!explained[k]) objects.push_back(boxAround(cloud, p.clusters[k], table_height, "cluster_" + std::to_string(k)));
  }
  return objects;
}

std::vector<planner::stages::GraspOption> graspsFor(const perception::PerceptionResult& seen, int detection) {
  std::vector<planner::stages::GraspOption> out;
  for (const perception::GraspCandidate& g : seen.grasps.candidates) {
    if (g.object != detection || out.size() >= kMaxGrasps) continue;
    planner::stages::GraspOption o;
    o.X_W_TCP.translation() = g.position.cast<double>();
    o.X_W_TCP.linear() = g.orientation.cast<double>().toRotationMatrix();
    o.score = g.score;
    o.width = g.object_width;
    out.push_back(o);
  }
  return out;
}

WorldModel perceivedWorld(const Look& look, const std::array<float, 4>& target_rgba, double table_height,
                          double& colour_distance) {
  WorldModel m;
  m.objects = perceivedObjects(look.cloud, look.seen, table_height);
  m.target = matchTarget(look.cloud, look.seen.detections, target_rgba, colour_distance);
  if (m.target >= 0) m.grasps = graspsFor(look.seen, m.target);
  return m;
}

WorldModel trueWorld(const sim::World& world, const sim::RgbdFrame& frame, const scenario::TableSpec& table, int target) {
  constexpr float kSurfaceBand = 0.01f;  // m: the target's own points, which the fingers may touch
  const scenario::SceneInstance& instance = world.scene().instance();
  WorldModel m;
  for (std::size_t i = 0; i < instance.objects.size(); ++i) {
    scenario::ObjectInstance o = instance.objects[i];
    o.X_WO = world.objectPose(static_cast<int>(i));
    m.objects.push_back(primitiveOf(o));  // the planner's obstacles are primitives
  }
  m.target = target;
  const scenario::ObjectInstance& truth = m.objects[static_cast<std::size_t>(target)];
  perception::Detection d = asDetection(truth);
  perception::PointCloud cloud = cloudOf(frame);
  sim::removeRobotPoints(frame, cloud.points);
  std::vector<int>& inliers = d.shape == perception::Shape::kCylinder ? d.cylinder.inliers : d.box.inliers;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite()) continue;
    if (d.signedDistance(p) <= kSurfaceBand) inliers.push_back(static_cast<int>(i));
  }
  const perception::PipelineOptions options = worldFrameOptions(table, frame.X_WC);
  perception::PerceptionResult seen;
  perception::addGrasps(cloud, d, 0, d.inliers(), options.viewpoint, options.grasps, seen.grasps);
  perception::sortCandidates(seen.grasps);
  seen.detections.push_back(std::move(d));
  m.grasps = graspsFor(seen, 0);
  return m;
}

nlohmann::json gtErrorJson(const GroundTruthError& e) {
  nlohmann::json j = {{"object", e.object}, {"shape", scenario::shapeName(e.shape)}, {"detected", e.detected}};
  if (e.shape != e.compared_as) j["compared_as"] = scenario::shapeName(e.compared_as);
  if (!e.detected) return j;
  j["detection"] = e.detection;
  j["shape_ok"] = e.shape_ok;
  j["center_err_m"] = e.center_err_m;
  if (!e.shape_ok) return j;
  if (e.compared_as == scenario::ShapeKind::kCylinder) {
    j["radius_err_m"] = e.radius_err_m;
  } else {
    j["size_err_m"] = e.size_err_m;
  }
  j["axis_err_deg"] = e.axis_err_deg;
  return j;
}

perception::PointCloud cloudOf(const sim::RgbdFrame& f) {
  return perception::cloudFromDepth(f.depth.data(), f.rgb.data(), f.intrinsics, f.X_WC);
}

perception::PipelineOptions worldFrameOptions(const scenario::TableSpec& table, const Eigen::Isometry3d& X_WC) {
  perception::PipelineOptions options;
  options.viewpoint = X_WC.translation().cast<float>();
  const Eigen::Vector2d half_size(0.5 * table.size[0], 0.5 * table.size[1]);
  const Eigen::Vector2d lo = Eigen::Vector2d(table.center_xy[0], table.center_xy[1]) - half_size;
  const Eigen::Vector2d hi = Eigen::Vector2d(table.center_xy[0], table.center_xy[1]) + half_size;
  options.crop = Eigen::AlignedBox3f(Eigen::Vector3f(float(lo.x()), float(lo.y()), float(table.height - 0.05)),
                                     Eigen::Vector3f(float(hi.x()), float(hi.y()), float(table.height + 0.5)));
  return options;
}

PerceiveRun perceiveCloud(perception::PointCloud cloud, const std::string& input, uint64_t seed) {
  PerceiveRun run;
  run.input = input;
  run.seed = seed;
  run.cloud = std::move(cloud);
  std::mt19937_64 rng(common::deriveSeed(seed, common::SeedStream::kPerception, 0));
  run.result = perception::runPipeline(run.cloud, run.options, rng);
  return run;
}

Look look(const sim::RgbdFrame& frame, const scenario::TableSpec& table, uint64_t seed,
          int look_index) {
  Look l;
  l.cloud = cloudOf(frame);
  l.robot_points_removed = sim::removeRobotPoints(frame, l.cloud.points);
  l.options = worldFrameOptions(table, frame.X_WC);
  std::mt19937_64 rng(common::deriveSeed(seed, common::SeedStream::kPerception, static_cast<uint64_t>(look_index)));
  l.seen = perception::runPipeline(l.cloud, l.options, rng);
  return l;
}

Look look(const std::vector<sim::RgbdFrame>& frames, const scenario::TableSpec& table, uint64_t seed, int look_index) {
  if (frames.size() == 1) return look(frames.front(), table, seed, look_index);
  Look l;
  l.cameras = static_cast<int>(frames.size());
  l.options = worldFrameOptions(table, frames.front().X_WC);
  std::vector<Eigen::Vector3f> normals;
  for (const sim::RgbdFrame& frame : frames) {
    perception::PointCloud c = cloudOf(frame);
    l.robot_points_removed += sim::removeRobotPoints(frame, c.points);
    const std::vector<Eigen::Vector3f> n = perception::estimateNormals(
        c, perception::cropBox(c, l.options.crop), frame.X_WC.translation().cast<float>(), l.options.normals);
    l.cloud.points.insert(l.cloud.points.end(), c.points.begin(), c.points.end());
    l.cloud.colors.insert(l.cloud.colors.end(), c.colors.begin(), c.colors.end());
    normals.insert(normals.end(), n.begin(), n.end());
  }
  l.cloud.width = static_cast<int>(l.cloud.points.size());
  l.cloud.height = 1;
  if (l.cloud.colors.size() != l.cloud.points.size()) l.cloud.colors.clear();
  std::mt19937_64 rng(common::deriveSeed(seed, common::SeedStream::kPerception, static_cast<uint64_t>(look_index)));
  l.seen = perception::runPipeline(l.cloud, normals, l.options, rng);
  return l;
}

std::vector<sim::RgbdFrame> lookFrames(sim::Renderer& renderer, const sim::World& world, const scenario::Scenario& scenario,
                                       sim::RgbdFrame first, uint64_t seed, int capture, bool noise) {
  std::vector<sim::RgbdFrame> frames;
  frames.push_back(std::move(first));
  if (!scenario.perception.fuse_cameras) return frames;
  const uint64_t capture_seed = common::deriveSeed(seed, common::SeedStream::kCameraNoise, static_cast<uint64_t>(capture));
  for (std::size_t c = 1; c < scenario.cameras.size(); ++c) {
    std::mt19937_64 rng(common::deriveSeed(capture_seed, common::SeedStream::kCameraNoise, c));
    frames.push_back(renderer.capture(world, static_cast<int>(c), noise ? &rng : nullptr));
  }
  return frames;
}

PerceiveRun perceiveScenario(const scenario::Scenario& scenario, uint64_t seed) {
  if (scenario.cameras.empty()) {
    throw std::invalid_argument(scenario.file + ": error: perceive needs a camera; the scenario has none");
  }
  PerceiveRun run;
  run.input = scenario.file;
  run.seed = seed;
  const scenario::SceneInstance instance = scenario::sample(scenario, seed);
  const auto scene = sim::Scene::compile(instance);
  const sim::World world(scene);
  const auto start = std::chrono::steady_clock::now();
  sim::Renderer renderer(scene);
  std::mt19937_64 noise_rng(common::deriveSeed(seed, common::SeedStream::kCameraNoise, 0));
  run.frame = renderer.capture(world, 0, &noise_rng);
  const std::vector<sim::RgbdFrame> frames = lookFrames(renderer, world, scenario, *run.frame, seed, 0, true);
  run.render_ms = msSince(start);
  Look first = look(frames, scenario.table, seed, 0);
  run.cloud = std::move(first.cloud);
  run.options = first.options;
  run.result = std::move(first.seen);
  run.gt_errors = groundTruthErrors(instance, run.result.detections);
  return run;
}

std::vector<GroundTruthError> groundTruthErrors(const scenario::SceneInstance& instance,
                                                const std::vector<perception::Detection>& detections) {
  std::vector<GroundTruthError> errors;
  for (const scenario::ObjectInstance& object : instance.objects) errors.push_back(errorOf(object, detections));
  return errors;
}

nlohmann::json toJson(const PerceiveRun& run) {
  nlohmann::json j;
  j["input"] = run.input;
  j["seed"] = run.seed;
  j["frame"] = run.frame ? "world" : "camera";
  j["detections"] = nlohmann::json::array();
  for (const perception::Detection& d : run.result.detections) j["detections"].push_back(detectionJson(d));
  j["grasps"] = nlohmann::json::array();
  for (const GraspCandidate& g : run.result.grasps.candidates) j["grasps"].push_back(graspJson(g));
  j["notes"] = run.result.notes;
  j["timings_ms"] = timingsJson(run.result.timings, run.render_ms);
  if (run.frame) {
    j["gt_errors"] = nlohmann::json::array();
    for (const GroundTruthError& e : run.gt_errors) j["gt_errors"].push_back(gtErrorJson(e));
  }
  return j;
}

}  // namespace graspsim::runner
