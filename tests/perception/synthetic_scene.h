// Ray-cast RGB-D view of an upright cylinder or box standing on a finite table, with depth noise and
// outliers, for perception tests. World frame: table top z = 0, z up.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "perception/cloud.h"

namespace graspsim::perception::testing {

struct SceneSpec {
  bool box = false;                               // a box of box_size (x, y) instead of the cylinder
  bool sphere = false;                            // a ball of `radius` resting on the table instead
  double radius = 0.04, height = 0.12;           // m; height is the box's too
  Eigen::Vector2d box_size = Eigen::Vector2d(0.06, 0.09);  // m, along its yawed x and y
  double yaw = 0.0;                               // rad, of the box about z
  Eigen::Vector3d base = Eigen::Vector3d::Zero();  // centre of the object's bottom face
  Eigen::Vector3d camera = Eigen::Vector3d(0.05, -0.55, 0.45);
  Eigen::Vector3d look_at = Eigen::Vector3d(0, 0, 0.06);
  double depth_noise = 0.001;     // m, Gaussian sigma along the ray
  double outlier_fraction = 0.0;  // of valid pixels, replaced by a uniform depth in [0.3, 1.4] m
  uint64_t seed = 1;
};

struct Scene {
  PointCloud cloud;  // world frame, organized 640 x 480
  Eigen::Isometry3d X_WC;
  common::PinholeIntrinsics K{640, 480, 525.0, 525.0, 319.5, 239.5};
};

inline Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();        // optical forward
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // right
  const Eigen::Vector3d y = z.cross(x);                          // down
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, y, z;
  X.translation() = eye;
  return X;
}

// Entry parameter of the ray o + t d into the box (slabs in its frame), nullopt on a miss.
inline std::optional<double> castBox(const SceneSpec& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d half(s.box_size.x() / 2, s.box_size.y() / 2, s.height / 2);
  const Eigen::Vector3d centre = s.base + Eigen::Vector3d(0, 0, s.height / 2);
  const Eigen::Vector3d ol = R.transpose() * (o - centre), dl = R.transpose() * d;
  double t_in = -INFINITY, t_out = INFINITY;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dl[a]) < 1e-12) {
      if (std::abs(ol[a]) > half[a]) return std::nullopt;
      continue;
    }
    const double t1 = (-half[a] - ol[a]) / dl[a], t2 = (half[a] - ol[a]) / dl[a];
    t_in = std::max(t_in, std::min(t1, t2));
    t_out = std::min(t_out, std::max(t1, t2));
  }
  if (t_in > t_out || t_out < 0) return std::nullopt;
  return t_in;
}

// Smallest ray parameter t > 0 hitting the table (|x| <= 0.5, -0.4 <= y <= 0.6), the object (the
// cylinder's side or its top disk, or the box); the ray is o + t d with d's optical z = 1, so t
// is the depth.
inline std::optional<double> castRay(const SceneSpec& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  std::optional<double> best;
  auto offer = [&](double t) {
    if (t > 0 && (!best || t < *best)) best = t;
  };
  if (d.z() < 0) {
    const double t = -o.z() / d.z();
    const Eigen::Vector3d p = o + t * d;
    if (std::abs(p.x()) <= 0.5 && p.y() >= -0.4 && p.y() <= 0.6) offer(t);
  }
  if (s.box) {
    if (const std::optional<double> t = castBox(s, o, d)) offer(*t);
    return best;
  }
  if (s.sphere) {
    const Eigen::Vector3d oc = o - (s.base + Eigen::Vector3d(0, 0, s.radius));
    const double a = d.squaredNorm(), b = 2 * oc.dot(d), c = oc.squaredNorm() - s.radius * s.radius;
    if (const double disc = b * b - 4 * a * c; disc >= 0) offer((-b - std::sqrt(disc)) / (2 * a));
    return best;
  }
  const Eigen::Vector2d oc = (o - s.base).head<2>(), dxy = d.head<2>();
  const double a = dxy.squaredNorm(), b = 2 * oc.dot(dxy), c = oc.squaredNorm() - s.radius * s.radius;
  if (const double disc = b * b - 4 * a * c; disc >= 0 && a > 0) {
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    const double z = o.z() + t * d.z() - s.base.z();
    if (z >= 0 && z <= s.height) offer(t);
  }
  if (d.z() != 0) {
    const double t = (s.base.z() + s.height - o.z()) / d.z();
    if (((o + t * d) - s.base).head<2>().norm() <= s.radius) offer(t);
  }
  return best;
}

inline Scene renderScene(const SceneSpec& spec) {
  Scene scene;
  scene.X_WC = lookAt(spec.camera, spec.look_at);
  const common::PinholeIntrinsics& K = scene.K;
  std::mt19937_64 rng(spec.seed);
  std::normal_distribution<double> noise(0.0, spec.depth_noise);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<float> depth(size_t(K.width * K.height), 0.0f);
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d d = scene.X_WC.linear() * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1);
      const std::optional<double> t = castRay(spec, spec.camera, d);
      if (!t) continue;
      const bool outlier = unit(rng) < spec.outlier_fraction;
      depth[size_t(v * K.width + u)] = float(outlier ? 0.3 + 1.1 * unit(rng) : *t + noise(rng));
    }
  }
  scene.cloud = cloudFromDepth(depth.data(), nullptr, K, scene.X_WC);
  return scene;
}

}  // namespace graspsim::perception::testing
