#include "sim/self_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspsim::sim {

namespace {

// Distance from p (in the geom's frame) to the geom's surface, negative inside; MuJoCo sizes.
double distanceToGeom(int type, const mjtNum* size, const Eigen::Vector3d& p) {
  switch (type) {
    case mjGEOM_SPHERE: return p.norm() - size[0];
    case mjGEOM_CAPSULE: {
      const double z = std::clamp(p.z(), -size[1], size[1]);
      return (p - Eigen::Vector3d(0, 0, z)).norm() - size[0];
    }
    case mjGEOM_CYLINDER: {
      const double radial = std::hypot(p.x(), p.y()) - size[0], axial = std::abs(p.z()) - size[1];
      return std::max(radial, axial) > 0 ? std::hypot(std::max(radial, 0.0), std::max(axial, 0.0))
                                         : std::max(radial, axial);
    }
    case mjGEOM_BOX: {
      const Eigen::Vector3d q = p.cwiseAbs() - Eigen::Vector3d(size[0], size[1], size[2]);
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    default: return p.norm();  // other shapes (meshes): their bounding sphere, checked by the caller
  }
}

}  // namespace

int removeRobotPoints(const World& world, std::vector<Eigen::Vector3f>& points_W, double margin) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  std::vector<int> geoms;
  for (int g = 0; g < m->ngeom; ++g) {
    if (world.scene().isRobotBody(m->geom_bodyid[g])) geoms.push_back(g);
  }
  int removed = 0;
  for (Eigen::Vector3f& pf : points_W) {
    if (!std::isfinite(pf.x())) continue;
    const Eigen::Vector3d p = pf.cast<double>();
    for (int g : geoms) {
      const Eigen::Map<const Eigen::Vector3d> c(d->geom_xpos + 3 * g);
      if ((p - c).squaredNorm() > std::pow(m->geom_rbound[g] + margin, 2)) continue;
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
      if (distanceToGeom(m->geom_type[g], m->geom_size + 3 * g, R.transpose() * (p - c)) <= margin) {
        pf.setConstant(std::numeric_limits<float>::quiet_NaN());
        ++removed;
        break;
      }
    }
  }
  return removed;
}

}  // namespace graspsim::sim
