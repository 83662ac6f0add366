// Closed-form inverse kinematics of the Universal Robots arms (UR3/5/10/16, e-Series and CB3)
// from their DH parameters: all (up to 8) joint solutions for a flange or TCP pose. The
// geometry follows K. P. Hawkins, "Analytic Inverse Kinematics for the Universal Robots UR-5/
// UR-10 Arms" (2013): joint 1 from the wrist position, joint 5 from the tool axis, joint 6 from
// the rest of the orientation, joints 2-4 as a planar 2R arm plus a sum angle.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <stdexcept>

#include "planner/robot_model.h"

namespace graspsim::planner {

class UrIkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Standard DH with alpha = (pi/2, 0, 0, pi/2, -pi/2, 0) and a1 = a4 = a5 = a6 = d2 = d3 = 0. m.
struct UrDhParameters {
  double d1 = 0, a2 = 0, a3 = 0, d4 = 0, d5 = 0, d6 = 0;
};

// Solutions nearest to the seed first (Euclidean distance in joint space).
struct IkSolutions {
  static constexpr int kMax = 8;
  std::array<ArmVector, kMax> q;
  int count = 0;
};

class UrIk {
 public:
  static constexpr int kUrDof = 6;

  // Reads the DH parameters off the geometry of the joint axes at q = 0, whatever the model's
  // frames (UR's DH frames, URDF-style frames with axes about y, flipped axes); throws UrIkError
  // naming the joint where the chain is not UR-type: axis 2 meeting axis 1 at a right angle,
  // axes 2-4 parallel, axis 5 meeting axis 4 and axis 6 meeting axis 5 at right angles, a2, a3
  // and d4 nonzero. The base, the flange and the TCP may be anywhere.
  explicit UrIk(const RobotModel& model);

  const UrDhParameters& dh() const { return dh_; }

  // Each solution has every joint at its 2*pi-equivalent nearest to the seed's, within the
  // limits; solutions with a joint that fits no equivalent within the limits are dropped, and
  // so is any that does not reproduce the pose to 1e-6 (m, and rad about) (near singularities).
  // Where the wrist is singular (q5 = 0 or pi) q6 is free and takes the seed's value.
  IkSolutions solveFlange(const Eigen::Isometry3d& X_WF, const ArmVector& seed) const;
  IkSolutions solveTcp(const Eigen::Isometry3d& X_WT, const ArmVector& seed) const;

 private:
  void solveArm(const Eigen::Isometry3d& X_06, ArmVector q, const Eigen::Isometry3d& X_WF,
                const ArmVector& seed, IkSolutions& out) const;
  void addSolution(const ArmVector& theta, const Eigen::Isometry3d& X_WF, const ArmVector& seed,
                   IkSolutions& out) const;
  double theta(int i, double q) const;       // DH angle of joint i at the model's angle q
  double jointAngle(int i, double theta) const;  // and back
  Eigen::Isometry3d dhFlange(const ArmVector& q) const;  // X_WF through the DH form

  RobotModel model_;
  UrDhParameters dh_;
  std::array<double, kUrDof> sign_{};    // +-1: the model's axis against the DH z
  std::array<double, kUrDof> offset_{};  // DH theta at the model's q = 0, rad
  Eigen::Isometry3d X_W0_;  // DH frame 0 (on axis 1 at joint 1's origin) in the world
  Eigen::Isometry3d X_F6_;  // DH frame 6 (on axis 6, at the flange's foot) in the flange
  Eigen::Isometry3d X_TF_;  // flange in the TCP
};

}  // namespace graspsim::planner
