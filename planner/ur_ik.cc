#include "planner/ur_ik.h"

#include <algorithm>
#include <cmath>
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

// Reads a and d off a joint's fixed transform Tz(d) Tx(a) Rx(alpha), after checking its form.
void readDhLink(const RevoluteJoint& joint, double alpha, bool a_is_zero, bool d_is_zero, double& a,
                double& d) {
  const Eigen::Vector3d p = joint.X_PJ.translation();
  const bool form = (joint.axis_J - Eigen::Vector3d::UnitZ()).norm() < kStructureTolerance &&
                    joint.X_PJ.linear().isApprox(
                        Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                        kStructureTolerance) &&
                    std::abs(p.y()) < kStructureTolerance &&
                    !(a_is_zero && std::abs(p.x()) > kStructureTolerance) &&
                    !(d_is_zero && std::abs(p.z()) > kStructureTolerance);
  if (!form) {
    std::string what = "joint '";
    what += joint.name;
    what += "' is not at Tz(d) Tx(a) Rx(";
    what += std::to_string(alpha);
    what += ") about local +z from the previous one";
    if (a_is_zero) what += " with a = 0";
    if (d_is_zero) what += " with d = 0";
    throw UrIkError(notUrType(what));
  }
  a = p.x();
  d = p.z();
}

// acos of a cosine that may be a rounding error beyond +-1; NaN if truly beyond.
double safeAcos(double c) {
  if (std::abs(c) > 1 + kClampTolerance) return NAN;
  return std::acos(std::clamp(c, -1.0, 1.0));
}

// The 2*pi-equivalent of angle nearest to reference, moved into [lower, upper] if one fits;
// NaN if none does.
double wrapNear(double angle, double reference, double lower, double upper) {
  double wrapped = angle + 2 * M_PI * std::round((reference - angle) / (2 * M_PI));
  if (wrapped > upper) wrapped -= 2 * M_PI;
  if (wrapped < lower) wrapped += 2 * M_PI;
  return wrapped >= lower && wrapped <= upper ? wrapped : NAN;
}

bool reproduces(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
  return (X_a.translation() - X_b.translation()).norm() < kPoseTolerance &&
         (X_a.linear() - X_b.linear()).norm() < kPoseTolerance;
}

}  // namespace

UrIk::UrIk(const RobotModel& model) : model_(model) {
  const RevoluteJoint& first = model.joints[0];
  if ((first.axis_J - Eigen::Vector3d::UnitZ()).norm() > kStructureTolerance) {
    std::string what = "joint '";
    what += first.name;
    what += "' does not turn about local +z";
    throw UrIkError(notUrType(what));
  }
  X_W0_ = model.X_WB * first.X_PJ;
  double unused = 0;
  readDhLink(model.joints[1], M_PI / 2, true, false, unused, dh_.d1);
  readDhLink(model.joints[2], 0, false, true, dh_.a2, unused);
  readDhLink(model.joints[3], 0, false, true, dh_.a3, unused);
  readDhLink(model.joints[4], M_PI / 2, true, false, unused, dh_.d4);
  readDhLink(model.joints[5], -M_PI / 2, true, false, unused, dh_.d5);
  const Eigen::Vector3d p_JF = model.X_JF.translation();
  if (p_JF.head<2>().norm() > kStructureTolerance) {
    throw UrIkError(notUrType("the flange is not on the last joint's axis"));
  }
  dh_.d6 = p_JF.z();
  if (std::abs(dh_.a2) < kStructureTolerance || std::abs(dh_.a3) < kStructureTolerance ||
      std::abs(dh_.d4) < kStructureTolerance) {
    throw UrIkError(notUrType("a2, a3 and d4 must be nonzero"));
  }
  X_F6_ = model.X_JF.inverse() * Eigen::Translation3d(0, 0, dh_.d6);
  X_TF_ = model.X_FT.inverse();
}

IkSolutions UrIk::solveTcp(const Eigen::Isometry3d& X_WT, const ArmVector& seed) const {
  return solveFlange(X_WT * X_TF_, seed);
}

IkSolutions UrIk::solveFlange(const Eigen::Isometry3d& X_WF, const ArmVector& seed) const {
  IkSolutions out;
  const Eigen::Isometry3d X_06 = X_W0_.inverse() * X_WF * X_F6_;
  const Eigen::Vector3d x = X_06.linear().col(0), y = X_06.linear().col(1);
  const Eigen::Vector3d z = X_06.linear().col(2);
  // q1: the wrist point p05 lies at distance d4 from the arm plane (whose normal is z1).
  const Eigen::Vector3d p05 = X_06.translation() - dh_.d6 * z;
  const double r = std::hypot(p05.x(), p05.y());
  const double shoulder = safeAcos(dh_.d4 / r);  // 0 where the shoulder is singular
  if (std::isnan(shoulder)) return out;
  ArmVector q;
  for (const double shoulder_sign : {1.0, -1.0}) {
    q[0] = std::atan2(p05.y(), p05.x()) + M_PI / 2 + shoulder_sign * shoulder;
    const Eigen::Vector3d z1(std::sin(q[0]), -std::cos(q[0]), 0);
    // q5: the tool axis makes the angle q5 with z1.
    const double wrist = safeAcos(z.dot(z1));
    if (std::isnan(wrist)) continue;
    for (const double wrist_sign : {1.0, -1.0}) {
      q[4] = wrist_sign * wrist;
      const double s5 = std::sin(q[4]);
      // q6: z1 in the tool frame is (s5 c6, -s5 s6, c5).
      q[5] = std::abs(s5) < kWristSingular
                 ? seed[5]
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
      dhTransform(q[0], dh_.d1, 0, M_PI / 2).inverse() * X_06 *
      (dhTransform(q[4], dh_.d5, 0, -M_PI / 2) * dhTransform(q[5], dh_.d6, 0, 0)).inverse();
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

void UrIk::addSolution(const ArmVector& q_raw, const Eigen::Isometry3d& X_WF, const ArmVector& seed,
                       IkSolutions& out) const {
  ArmVector q;
  for (int i = 0; i < kArmDof; ++i) {
    q[i] = wrapNear(q_raw[i], seed[i], model_.lower_limits[i], model_.upper_limits[i]);
    if (std::isnan(q[i])) return;
  }
  for (int k = 0; k < out.count; ++k) {
    if ((out.q[k] - q).cwiseAbs().maxCoeff() < kDuplicate) return;
  }
  if (!reproduces(flangePose(model_, q), X_WF)) return;
  out.q[out.count++] = q;
}

}  // namespace graspsim::planner
