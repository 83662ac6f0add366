#include "planner/kinematics.h"

#include <gtest/gtest.h>

#include <vector>

#include "planner_test_util.h"

namespace graspsim::planner {
namespace {

// MuJoCo as the reference: the arm's sites on a scratch mjData of the scene.
class KinematicsTest : public ::testing::Test {
 protected:
  KinematicsTest()
      : scene_(testing::robotScene()),
        model_(RobotModel::fromMujoco(*scene_)),
        data_(mj_makeData(scene_->model())) {}
  ~KinematicsTest() override { mj_deleteData(data_); }

  void mujocoKinematics(const ArmVector& q) {
    for (int i = 0; i < q.size(); ++i) data_->qpos[scene_->ids().arm_qpos[i]] = q[i];
    mj_kinematics(scene_->model(), data_);
    mj_comPos(scene_->model(), data_);
  }
  Jacobian mujocoTcpJacobian() {
    const mjModel* m = scene_->model();
    std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
    mj_jacSite(m, data_, jacp.data(), jacr.data(), scene_->ids().tcp_site);
    Jacobian J(6, scene_->armDof());
    for (int i = 0; i < scene_->armDof(); ++i) {
      for (int r = 0; r < 3; ++r) {
        J(r, i) = jacp[r * m->nv + scene_->ids().arm_dof[i]];
        J(r + 3, i) = jacr[r * m->nv + scene_->ids().arm_dof[i]];
      }
    }
    return J;
  }

  std::shared_ptr<const sim::Scene> scene_;
  RobotModel model_;
  mjData* data_;
  std::mt19937_64 rng_{11};
};

double poseDifference(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
  return std::max((X_a.translation() - X_b.translation()).cwiseAbs().maxCoeff(),
                  (X_a.linear() - X_b.linear()).cwiseAbs().maxCoeff());
}

TEST_F(KinematicsTest, FlangeAndTcpMatchMujocoSites) {
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    const ArmVector q = testing::randomConfiguration(model_, rng_);
    mujocoKinematics(q);
    const ChainPoses poses = forwardKinematics(model_, q);
    const mjModel* m = scene_->model();
    worst = std::max(worst,
                     poseDifference(poses.X_WT, sim::sitePose(m, data_, scene_->ids().tcp_site)));
    worst = std::max(
        worst, poseDifference(poses.X_WF, sim::sitePose(m, data_, scene_->ids().flange_site)));
    EXPECT_TRUE(poses.X_WT.isApprox(tcpPose(model_, q), 1e-12));
    EXPECT_TRUE(poses.X_WF.isApprox(flangePose(model_, q), 1e-12));
  }
  EXPECT_LT(worst, 1e-9);
  std::printf("FK vs MuJoCo sites over 1000 configurations: worst entry %.3g\n", worst);
}

TEST_F(KinematicsTest, LinkFramesMatchMujocoBodies) {
  const ArmVector q = testing::randomConfiguration(model_, rng_);
  mujocoKinematics(q);
  const ChainPoses poses = forwardKinematics(model_, q);
  const mjModel* m = scene_->model();
  for (int i = 0; i < 6; ++i) {
    const int body = m->jnt_bodyid[m->dof_jntid[scene_->ids().arm_dof[i]]];
    EXPECT_LT(
        (poses.X_WJ[i].translation() - Eigen::Map<Eigen::Vector3d>(data_->xpos + 3 * body)).norm(),
        1e-12);
  }
}

TEST_F(KinematicsTest, JacobianMatchesMujocoAndFiniteDifferences) {
  double worst_mujoco = 0, worst_fd = 0;
  const double h = 1e-6;
  for (int n = 0; n < 1000; ++n) {
    const ArmVector q = testing::randomConfiguration(model_, rng_);
    mujocoKinematics(q);
    const Jacobian J = tcpJacobian(model_, q);
    worst_mujoco = std::max(worst_mujoco, (J - mujocoTcpJacobian()).cwiseAbs().maxCoeff());
    // Central differences: the TCP point's velocity and the rotation vector of the change.
    for (int i = 0; i < 6; ++i) {
      ArmVector dq = ArmVector::Zero(6);
      dq[i] = h;
      const Eigen::Isometry3d X_plus = tcpPose(model_, q + dq), X_minus = tcpPose(model_, q - dq);
      const Eigen::AngleAxisd turn(X_plus.linear() * X_minus.linear().transpose());
      Eigen::Matrix<double, 6, 1> column;
      column << (X_plus.translation() - X_minus.translation()) / (2 * h),
          turn.axis() * turn.angle() / (2 * h);
      worst_fd = std::max(worst_fd, (J.col(i) - column).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst_mujoco, 1e-9);
  EXPECT_LT(worst_fd, 1e-7);
  std::printf(
      "Jacobian over 1000 configurations: worst vs mj_jacSite %.3g, vs central differences %.3g\n",
      worst_mujoco, worst_fd);
}

}  // namespace
}  // namespace graspsim::planner
