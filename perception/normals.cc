#include "perception/normals.h"

#include <Eigen/Eigenvalues>
#include <limits>

#include "perception/kdtree.h"

namespace graspsim::perception {
namespace {

// Running sums of neighbour offsets from the query point (small numbers: float is accurate).
struct Moments {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  Eigen::Matrix3f outer = Eigen::Matrix3f::Zero();
  int count = 0;
  void add(const Eigen::Vector3f& offset) {
    sum += offset;
    outer.noalias() += offset * offset.transpose();
    ++count;
  }
};

const Eigen::Vector3f kNoNormal = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());

// Direction of least variance, flipped to face the viewpoint; kNoNormal for too few neighbours.
Eigen::Vector3f normalFromMoments(const Moments& m, const Eigen::Vector3f& p, const Eigen::Vector3f& viewpoint,
                                  int min_neighbours) {
  if (m.count < min_neighbours) return kNoNormal;
  const Eigen::Vector3f mean = m.sum / float(m.count);
  const Eigen::Matrix3f covariance = m.outer / float(m.count) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver;
  solver.computeDirect(covariance);
  Eigen::Vector3f normal = solver.eigenvectors().col(0).normalized();
  if (normal.dot(viewpoint - p) < 0) normal = -normal;
  return normal;
}

void organizedNormals(const PointCloud& cloud, const std::vector<int>& indices, const Eigen::Vector3f& viewpoint,
                      const NormalOptions& options, std::vector<Eigen::Vector3f>& normals) {
  std::vector<uint8_t> selected(cloud.size(), 0);
  for (int i : indices) selected[size_t(i)] = 1;
  const float max_sq = options.max_neighbour_distance * options.max_neighbour_distance;
  const int h = options.half_window, step = std::max(1, options.pixel_step);
  for (int i : indices) {
    const int u0 = i % cloud.width, v0 = i / cloud.width;
    const Eigen::Vector3f& p = cloud.points[size_t(i)];
    Moments moments;
    for (int v = std::max(0, v0 - h); v <= std::min(cloud.height - 1, v0 + h); v += step) {
      for (int u = std::max(0, u0 - h); u <= std::min(cloud.width - 1, u0 + h); u += step) {
        const size_t j = size_t(v) * size_t(cloud.width) + size_t(u);
        if (!selected[j]) continue;
        const Eigen::Vector3f offset = cloud.points[j] - p;
        if (offset.squaredNorm() <= max_sq) moments.add(offset);
      }
    }
    normals[size_t(i)] = normalFromMoments(moments, p, viewpoint, options.min_neighbours);
  }
}

void unorganizedNormals(const PointCloud& cloud, const std::vector<int>& indices, const Eigen::Vector3f& viewpoint,
                        const NormalOptions& options, std::vector<Eigen::Vector3f>& normals) {
  if (indices.empty()) return;
  const KdTree tree(cloud, indices);
  const size_t k = std::min(size_t(std::max(1, options.k)), indices.size());
  std::vector<uint32_t> neighbours(k);
  std::vector<float> sq_distances(k);
  for (int i : indices) {
    const Eigen::Vector3f& p = cloud.points[size_t(i)];
    const size_t found = tree.nearest(p, k, neighbours.data(), sq_distances.data());
    Moments moments;
    for (size_t j = 0; j < found; ++j) moments.add(cloud.points[neighbours[j]] - p);
    normals[size_t(i)] = normalFromMoments(moments, p, viewpoint, options.min_neighbours);
  }
}

}  // namespace

std::vector<Eigen::Vector3f> estimateNormals(const PointCloud& cloud, const std::vector<int>& indices,
                                             const Eigen::Vector3f& viewpoint, const NormalOptions& options) {
  std::vector<Eigen::Vector3f> normals(cloud.size(), kNoNormal);
  if (cloud.organized()) organizedNormals(cloud, indices, viewpoint, options, normals);
  else unorganizedNormals(cloud, indices, viewpoint, options, normals);
  return normals;
}

}  // namespace graspsim::perception
