#include "runner/world_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "perception/clustering.h"
#include "perception/grasp.h"
#include "perception/public_types.h"
#include "scenario/colour.h"
#include "scenario/object_mesh.h"
#include "sim/self_filter.h"

namespace graspsim::runner {
namespace {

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
scenario::ObjectInstance boxAround(const perception::PointCloud& cloud, const std::vector<int>& points,
                                   double table_height, std::string name) {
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

namespace {

SceneObject sceneObject(const scenario::ObjectInstance& o) {
  SceneObject out;
  out.name = o.name;
  out.pose = o.X_WO;
  if (o.shape == scenario::ShapeKind::kCylinder) {
    out.shape = Shape::kCylinder;
    out.size = Eigen::Vector3d(2 * o.radius, 2 * o.radius, o.height);
  } else {
    out.shape = Shape::kBox;
    out.size = o.size;
  }
  return out;
}

GripperView gripperView() {
  const perception::GripperSpec g;
  return GripperView{g.max_stroke, g.finger_length, g.finger_width, g.finger_thickness};
}

}  // namespace

std::vector<planner::stages::GraspOption> graspsFor(EpisodeExtensions& extensions, const GraspQuery& q,
                                                    std::vector<std::string>& notes) {
  std::vector<SceneObject> objects;
  for (const scenario::ObjectInstance& o : q.scene) objects.push_back(sceneObject(o));  // primitives already
  const GripperView gripper = gripperView();
  const GraspRequest request{q.look.found.objects.at(static_cast<std::size_t>(q.detection)),
                             q.detection,
                             q.look.found,
                             q.look.cloud,
                             q.look.cameras,
                             q.look.table,
                             objects,
                             gripper,
                             q.robot_base,
                             q.seed};
  return extensions.grasps(request, notes);
}

perception::GraspCandidate asCandidate(const planner::stages::GraspOption& grasp, int object) {
  GraspCandidate c;
  c.pose = grasp.X_WT;
  c.width = grasp.width;
  c.score = grasp.score;
  return perception::fromPublic(c, object, perception::GripperSpec{});
}

WorldModel perceivedWorld(const Look& look, const std::array<float, 4>& target_rgba, double table_height,
                          double& colour_distance) {
  WorldModel m;
  m.objects = perceivedObjects(look.cloud, look.seen, table_height);
  m.target = matchTarget(look.cloud, look.seen.detections, target_rgba, colour_distance);
  return m;
}

WorldModel trueWorld(const sim::World& world, const sim::RgbdFrame& frame, const scenario::Scenario& sc, int target,
                     Look& truth) {
  constexpr float kSurfaceBand = 0.01f;  // m: the target's own points, which the fingers may touch
  const scenario::SceneInstance& instance = world.scene().instance();
  WorldModel m;
  for (std::size_t i = 0; i < instance.objects.size(); ++i) {
    scenario::ObjectInstance o = instance.objects[i];
    o.X_WO = world.objectPose(static_cast<int>(i));
    m.objects.push_back(primitiveOf(o));  // the planner's obstacles are primitives
  }
  m.target = target;
  perception::Detection d = asDetection(m.objects[static_cast<std::size_t>(target)]);
  truth = Look{};
  truth.table = tableView(sc.table);
  truth.cameras.push_back(cameraView(frame, sc.cameras.front().name));
  truth.cloud = cloudOf(frame);
  truth.robot_points_removed = sim::removeRobotPoints(frame, truth.cloud.points);
  std::vector<int>& inliers = d.shape == perception::Shape::kCylinder ? d.cylinder.inliers : d.box.inliers;
  for (std::size_t i = 0; i < truth.cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = truth.cloud.points[i];
    if (!p.allFinite()) continue;
    if (d.signedDistance(p) <= kSurfaceBand) inliers.push_back(static_cast<int>(i));
  }
  d.cluster = 0;
  truth.seen.clusters.push_back(inliers);
  truth.seen.detections.push_back(std::move(d));
  truth.found = perception::toPublic(truth.seen);
  return m;
}

}  // namespace graspsim::runner
