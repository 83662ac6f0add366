#include "planner/ur_ik.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planner/kinematics.h"

namespace graspsim::planner {
namespace {

constexpr double kStructureTolerance = 1e-9;  // for reading the DH form off the model
constexpr double kClampTolerance = 1e-9;      // cosines this far beyond +-1 are rounding
constexpr double kWristSingular = 1e-10;      // |sin q5| below this: q6 is free
constexpr double kPoseTolerance = 1e-6;       // m, and rad about (Frobenius norm of dR)
constexpr double kDuplicate = 1e-9;           // rad, max joint difference of equal solutions

// Standard DH transform Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dhTransform(double theta, double d, double a, double alpha) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  X.linear() << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0, sa, ca;
  X.translation() << a * ct, a * st, d;
  return X;
}

std::string notUrType(const std::string& what) {
  std::string message = "UR IK: the robot model is not a UR-type chain: ";
  message += what;
  return message;
}

// acos of a cosine that may be a rounding error beyond +-1; NaN if truly beyond.
double safeAcos(double c) {
  if (std::abs(c) > 1 + kClampTolerance) return NAN;
  return std::acos(std::clamp(c, -1.0, 1.0));
}

// The 2*pi-equivalent of angle nearest to reference, moved into [lower, upper] if one fits;
// NaN if none does.
double wrapNear(double angle, double reference, double lower, double upper) {
  double wrapped = angle + 2 * std::numbers::pi * std::round((reference - angle) / (2 * std::numbers::pi));
  if (wrapped > upper) wrapped -= 2 * std::numbers::pi;
  if (wrapped < lower) wrapped += 2 * std::numbers::pi;
  return wrapped >= lower && wrapped <= upper ? wrapped : NAN;
}

bool reproduces(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
  return (X_a.translation() - X_b.translation()).norm() < kPoseTolerance &&
         (X_a.linear() - X_b.linear()).norm() < kPoseTolerance;
}

// A joint's axis at q = 0 in the base frame: a point on it and its unit direction.
struct AxisLine {
  Eigen::Vector3d point, direction;
};

bool parallel(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return u.cross(v).norm() < kStructureTolerance;
}

bool perpendicular(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::abs(u.dot(v)) < kStructureTolerance;
}

// The point where two non-parallel lines meet (the middle of their common normal), or NaN if
// they pass each other at more than the tolerance.
Eigen::Vector3d intersection(const AxisLine& a, const AxisLine& b) {
  const Eigen::Vector3d w = a.point - b.point;
  const double uv = a.direction.dot(b.direction);
  const double denominator = 1 - uv * uv;  // directions are unit vectors
  const double s = (uv * b.direction.dot(w) - a.direction.dot(w)) / denominator;
  const double t = (b.direction.dot(w) - uv * a.direction.dot(w)) / denominator;
  const Eigen::Vector3d p = a.point + s * a.direction, q = b.point + t * b.direction;
  if ((p - q).norm() > kStructureTolerance) return Eigen::Vector3d::Constant(NAN);
  return 0.5 * (p + q);
}

// The signed angle from x_a to x_b about z (both perpendicular to z).
double angleAbout(const Eigen::Vector3d& z, const Eigen::Vector3d& x_a, const Eigen::Vector3d& x_b) {
  return std::atan2(x_a.cross(x_b).dot(z), x_a.dot(x_b));
}

Eigen::Isometry3d frame(const Eigen::Vector3d& origin, const Eigen::Vector3d& x, const Eigen::Vector3d& z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, z.cross(x), z;
  X.translation() = origin;
  return X;
}

constexpr std::array<double, UrIk::kUrDof> kAlpha = {std::numbers::pi / 2,  0, 0, std::numbers::pi / 2,
                                                     -std::numbers::pi / 2, 0};

std::string jointWhat(const RobotModel& model, int i, const std::string& what) {
  std::string out = "joint '";
  out += model.joints[i].name;
  out += "' ";
  out += what;
  return out;
}

}  // namespace

// The DH frames are built from the axes' lines at q = 0, so any frame convention of the model
// (URDF-style axes about y, rotated link frames, flipped axes) gives the same geometry: frame
// i-1's z is axis i, frame i sits on axis i+1 at the foot of the common normal with axis i, and
// the choices DH leaves free (along parallel axes, the sense of x) are made so that d2 = d3 = 0,
// the alphas are UR's and the angle offsets are as small as possible. q_i = sign_i * (theta_i -
// offset_i) then maps DH angles to the model's.
UrIk::UrIk(const RobotModel& model) : model_(model) {
  if (model.dof() != kUrDof) {
    throw UrIkError(notUrType("it has " + std::to_string(model.dof()) + " joints, not six"));
  }
  std::array<AxisLine, kUrDof> axis;
  Eigen::Isometry3d X_BJ = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kUrDof; ++i) {
    X_BJ = X_BJ * model.joints[i].X_PJ;
    axis[i] = {X_BJ.translation(), (X_BJ.linear() * model.joints[i].axis_J).normalized()};
  }
  const Eigen::Isometry3d X_BF = X_BJ * model.X_JF;

  // The z axes of DH frames 0..5; the parallel axes 3 and 4 take axis 2's sense.
  std::array<Eigen::Vector3d, kUrDof> z;
  for (int i = 0; i < kUrDof; ++i) {
    sign_[i] = 1;
    if ((i == 2 || i == 3) && axis[i].direction.dot(axis[1].direction) < 0) sign_[i] = -1;
    z[i] = sign_[i] * axis[i].direction;
  }
  const auto require = [&](bool ok, int i, const std::string& what) {
    if (!ok) throw UrIkError(notUrType(jointWhat(model, i, what)));
  };
  require(perpendicular(z[0], z[1]), 1, "is not perpendicular to the first joint");
  require(parallel(z[1], z[2]), 2, "is not parallel to the second joint");
  require(parallel(z[1], z[3]), 3, "is not parallel to the second joint");
  require(perpendicular(z[3], z[4]), 4, "is not perpendicular to the fourth joint");
  require(perpendicular(z[4], z[5]), 5, "is not perpendicular to the fifth joint");
  const Eigen::Vector3d p01 = intersection(axis[0], axis[1]);
  require(!p01.hasNaN(), 1, "does not meet the first joint's axis");
  const Eigen::Vector3d p34 = intersection(axis[3], axis[4]);
  require(!p34.hasNaN(), 4, "does not meet the fourth joint's axis");
  const Eigen::Vector3d p45 = intersection(axis[4], axis[5]);
  require(!p45.hasNaN(), 5, "does not meet the fifth joint's axis");

  // Origins and x axes of DH frames 1..6 (frame 0 is frame 1 moved down axis 1 to joint 1).
  std::array<Eigen::Vector3d, kUrDof + 1> o, x;
  x[1] = z[0].cross(z[1]).normalized();
  o[1] = p01;
  // Frames 2 and 3: the common normal from the previous origin to the next parallel axis, its
  // sense the one nearer the previous x (UR's negative a2, a3 for the bundled arm).
  double a[kUrDof + 1] = {};
  for (int i = 2; i <= 3; ++i) {
    const Eigen::Vector3d w = axis[i].point - o[i - 1];
    const Eigen::Vector3d n = w - w.dot(z[i - 1]) * z[i - 1];
    a[i] = n.norm();
    require(a[i] > kStructureTolerance, i, "is on the same line as the joint before it");
    x[i] = n / a[i];
    if (x[i].dot(x[i - 1]) < 0) {
      x[i] = -x[i];
      a[i] = -a[i];
    }
    o[i] = o[i - 1] + n;
  }
  o[4] = p34;
  x[4] = z[3].cross(z[4]).normalized();
  o[5] = p45;
  x[5] = -z[4].cross(z[5]).normalized();
  dh_.d1 = (o[1] - axis[0].point).dot(z[0]);
  dh_.a2 = a[2];
  dh_.a3 = a[3];
  dh_.d4 = (o[4] - o[3]).dot(z[3]);
  dh_.d5 = (o[5] - o[4]).dot(z[4]);
  dh_.d6 = (X_BF.translation() - o[5]).dot(z[5]);
  x[6] = x[5];
  o[6] = o[5] + dh_.d6 * z[5];
  x[0] = x[1];
  o[0] = axis[0].point;
  for (int i = 0; i < kUrDof; ++i) offset_[i] = angleAbout(z[i], x[i], x[i + 1]);
  if (std::abs(dh_.d4) < kStructureTolerance) {
    throw UrIkError(notUrType("the parallel joints' offset d4 must be nonzero"));
  }
  X_W0_ = model.X_WB * frame(o[0], x[0], z[0]);
  X_F6_ = X_BF.inverse() * frame(o[6], x[6], z[5]);
  X_TF_ = model.X_FT.inverse();

  // The DH form must reproduce the model: a check of the derivation, and of what the tests
  // above cannot see (an axis that meets the right lines at the wrong place does not exist,
  // but a fixed offset after a joint that is not along a DH axis does).
  for (const double scale : {0.0, 0.7, -1.3}) {
    ArmVector q(kUrDof);
    for (int i = 0; i < kUrDof; ++i) q[i] = scale * (0.4 + 0.3 * i);
    if (!reproduces(dhFlange(q), flangePose(model_, q))) {
      throw UrIkError(notUrType("its links are not in the UR arrangement (the DH form does not reproduce it)"));
    }
  }
}

double UrIk::theta(int i, double q) const { return sign_[i] * q + offset_[i]; }
double UrIk::jointAngle(int i, double theta) const { return sign_[i] * (theta - offset_[i]); }

Eigen::Isometry3d UrIk::dhFlange(const ArmVector& q) const {
  const double d[kUrDof] = {dh_.d1, 0, 0, dh_.d4, dh_.d5, dh_.d6};
  const double a[kUrDof] = {0, dh_.a2, dh_.a3, 0, 0, 0};
  Eigen::Isometry3d X = X_W0_;
  for (int i = 0; i < kUrDof; ++i) X = X * dhTransform(theta(i, q[i]), d[i], a[i], kAlpha[i]);
  return X * X_F6_.inverse();
}

IkSolutions UrIk::solveTcp(const Eigen::Isometry3d& X_WT, const ArmVector& seed) const {
  return solveFlange(X_WT * X_TF_, seed);
}

IkSolutions UrIk::solveFlange(const Eigen::Isometry3d& X_WF, const ArmVector& seed) const {
  if (seed.size() != kUrDof) {
    throw std::invalid_argument("UrIk: a seed of " + std::to_string(seed.size()) + " joints for a six-joint arm");
  }
  IkSolutions out;
  const Eigen::Isometry3d X_06 = X_W0_.inverse() * X_WF * X_F6_;
  const Eigen::Vector3d x = X_06.linear().col(0), y = X_06.linear().col(1);
  const Eigen::Vector3d z = X_06.linear().col(2);
  // q1: the wrist point p05 lies at distance d4 from the arm plane (whose normal is z1).
  const Eigen::Vector3d p05 = X_06.translation() - dh_.d6 * z;
  const double r = std::hypot(p05.x(), p05.y());
  const double shoulder = safeAcos(dh_.d4 / r);  // 0 where the shoulder is singular
  if (std::isnan(shoulder)) return out;
  ArmVector q(kUrDof);  // DH angles theta until addSolution
  for (const double shoulder_sign : {1.0, -1.0}) {
    q[0] = std::atan2(p05.y(), p05.x()) + std::numbers::pi / 2 + shoulder_sign * shoulder;
    const Eigen::Vector3d z1(std::sin(q[0]), -std::cos(q[0]), 0);
    // q5: the tool axis makes the angle q5 with z1.
    const double wrist = safeAcos(z.dot(z1));
    if (std::isnan(wrist)) continue;
    for (const double wrist_sign : {1.0, -1.0}) {
      q[4] = wrist_sign * wrist;
      const double s5 = std::sin(q[4]);
      // q6: z1 in the tool frame is (s5 c6, -s5 s6, c5).
      q[5] = std::abs(s5) < kWristSingular
                 ? theta(5, seed[5])
                 : std::atan2(-y.dot(z1) * wrist_sign, x.dot(z1) * wrist_sign);
      solveArm(X_06, q, X_WF, seed, out);
    }
  }
  std::sort(out.q.begin(), out.q.begin() + out.count,
            [&seed](const ArmVector& a, const ArmVector& b) {
              return (a - seed).squaredNorm() < (b - seed).squaredNorm();
            });
  return out;
}

// q2, q3, q4 for given q1, q5, q6: a planar 2R arm to DH frame 4's origin in DH frame 1, then
// the sum angle q2 + q3 + q4 from frame 4's orientation. Elbow up and down.
void UrIk::solveArm(const Eigen::Isometry3d& X_06, ArmVector q, const Eigen::Isometry3d& X_WF,
                    const ArmVector& seed, IkSolutions& out) const {
  const Eigen::Isometry3d X_14 =
      dhTransform(q[0], dh_.d1, 0, std::numbers::pi / 2).inverse() * X_06 *
      (dhTransform(q[4], dh_.d5, 0, -std::numbers::pi / 2) * dhTransform(q[5], dh_.d6, 0, 0)).inverse();
  const Eigen::Vector3d p14 = X_14.translation();
  const double elbow = safeAcos((p14.head<2>().squaredNorm() - dh_.a2 * dh_.a2 - dh_.a3 * dh_.a3) /
                                (2 * dh_.a2 * dh_.a3));
  if (std::isnan(elbow)) return;
  const double q234 = std::atan2(X_14.linear()(1, 0), X_14.linear()(0, 0));
  for (const double elbow_sign : {1.0, -1.0}) {
    q[2] = elbow_sign * elbow;
    q[1] = std::atan2(p14.y(), p14.x()) -
           std::atan2(dh_.a3 * std::sin(q[2]), dh_.a2 + dh_.a3 * std::cos(q[2]));
    q[3] = q234 - q[1] - q[2];
    addSolution(q, X_WF, seed, out);
  }
}

void UrIk::addSolution(const ArmVector& theta, const Eigen::Isometry3d& X_WF, const ArmVector& seed,
                       IkSolutions& out) const {
  ArmVector q(kUrDof);
  for (int i = 0; i < kUrDof; ++i) {
    q[i] = wrapNear(jointAngle(i, theta[i]), seed[i], model_.lower_limits[i], model_.upper_limits[i]);
    if (std::isnan(q[i])) return;
  }
  for (int k = 0; k < out.count; ++k) {
    if ((out.q[k] - q).cwiseAbs().maxCoeff() < kDuplicate) return;
  }
  if (!reproduces(flangePose(model_, q), X_WF)) return;
  out.q[out.count++] = q;
}

}  // namespace graspsim::planner
