#include "perception/plane.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

namespace graspsim::perception {
namespace {

struct Hypothesis {
  Eigen::Vector3f normal;
  float d;
};

struct InlierTest {
  float distance_threshold;
  float min_normal_cos;  // |cos| of the largest allowed normal angle
  bool accepts(const Hypothesis& h, const Eigen::Vector3f& p, const Eigen::Vector3f& n) const {
    if (std::abs(h.normal.dot(p) + h.d) > distance_threshold) return false;
    if (min_normal_cos <= 0) return true;
    return std::abs(h.normal.dot(n)) >= min_normal_cos;  // false for NaN normals
  }
};

bool planeThrough(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, Hypothesis& h) {
  const Eigen::Vector3f cross = (b - a).cross(c - a);
  const float norm = cross.norm();
  if (!(norm > 1e-9f)) return false;  // collinear sample
  h.normal = cross / norm;
  h.d = -h.normal.dot(a);
  return true;
}

// Least-squares plane of the inliers: through their centroid, normal of least variance.
Hypothesis refine(const PointCloud& cloud, const std::vector<int>& inliers) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int i : inliers) centroid += cloud.points[size_t(i)].cast<double>();
  centroid /= double(inliers.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i : inliers) {
    const Eigen::Vector3d q = cloud.points[size_t(i)].cast<double>() - centroid;
    scatter.noalias() += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const Eigen::Vector3d normal = solver.eigenvectors().col(0).normalized();
  return {normal.cast<float>(), float(-normal.dot(centroid))};
}

std::vector<int> collectInliers(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                                const std::vector<int>& indices, const Hypothesis& h, const InlierTest& test) {
  std::vector<int> inliers;
  for (int i : indices) {
    if (test.accepts(h, cloud.points[size_t(i)], normals[size_t(i)])) inliers.push_back(i);
  }
  return inliers;
}

}  // namespace

std::optional<Plane> fitPlane(const PointCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                              const std::vector<int>& indices, const Eigen::Vector3f& viewpoint,
                              const PlaneOptions& options, std::mt19937_64& rng) {
  if (indices.size() < 3) return std::nullopt;
  const float angle_rad = options.max_normal_angle_deg * float(std::numbers::pi / 180);
  const InlierTest test{options.distance_threshold, options.max_normal_angle_deg >= 90 ? 0.0f : std::cos(angle_rad)};

  // Contiguous copy of the scoring sample, so that the hypothesis loop streams through memory.
  const size_t sample_size = std::min(indices.size(), size_t(std::max(1, options.score_sample_size)));
  std::vector<Eigen::Vector3f> sample_points(sample_size), sample_normals(sample_size);
  for (size_t s = 0; s < sample_size; ++s) {
    const size_t i = size_t(sample_size == indices.size() ? indices[s] : indices[rng() % indices.size()]);
    sample_points[s] = cloud.points[i];
    sample_normals[s] = normals[i];
  }

  Hypothesis best{};
  size_t best_count = 0;
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    Hypothesis h{};
    const auto pick = [&]() -> const Eigen::Vector3f& { return cloud.points[size_t(indices[rng() % indices.size()])]; };
    const Eigen::Vector3f& a = pick();
    const Eigen::Vector3f& b = pick();
    const Eigen::Vector3f& c = pick();
    if (!planeThrough(a, b, c, h)) continue;
    size_t count = 0;
    for (size_t s = 0; s < sample_size; ++s) count += test.accepts(h, sample_points[s], sample_normals[s]);
    if (count > best_count) {
      best_count = count;
      best = h;
    }
  }
  if (best_count == 0) return std::nullopt;

  std::vector<int> inliers = collectInliers(cloud, normals, indices, best, test);
  for (int round = 0; round < options.refine_rounds && inliers.size() >= 3; ++round) {
    best = refine(cloud, inliers);
    inliers = collectInliers(cloud, normals, indices, best, test);
  }
  if (int(inliers.size()) < options.min_inliers) return std::nullopt;

  Plane plane{best.normal, best.d, std::move(inliers)};
  if (plane.signedDistance(viewpoint) < 0) {
    plane.normal = -plane.normal;
    plane.d = -plane.d;
  }
  return plane;
}

std::vector<int> pointsAbovePlane(const PointCloud& cloud, const std::vector<int>& indices, const Plane& plane,
                                  float min_height, float max_height) {
  std::vector<int> above;
  for (int i : indices) {
    const float h = plane.signedDistance(cloud.points[size_t(i)]);
    if (h > min_height && h <= max_height) above.push_back(i);
  }
  return above;
}

}  // namespace graspsim::perception
