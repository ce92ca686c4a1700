// SPDX-License-Identifier: GPL-3.0-or-later
/*
  vpMujocoArmModel against finite differences of its own forward kinematics, and against MuJoCo's inverse dynamics.
*/
#include <cmath>
#include <random>
#include <vector>
#include <string>

#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>

#include "../../../sovs/test/sovsTestSupport.h"
#include "armsTestSupport.h"

namespace
{
const std::string arm_file = vpArmDescription::gen3().model_file;
const char *camera_site = vpArmDescription::gen3CameraSite();
const int n_states = 60;

struct RandomState {
  Eigen::VectorXd q, dq, ddq;
};

// Limited joints stay 0.1 rad inside their range so that every finite-difference sample is valid.
RandomState drawState(const vpMujocoArmModel &model, std::mt19937 &rng)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Index n = model.nq();
  RandomState s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = model.getJointLowerLimits()(i), hi = model.getJointUpperLimits()(i);
    const double range = std::isfinite(lo) ? 0.5 * (hi - lo) - 0.1 : M_PI;
    const double mid = std::isfinite(lo) ? 0.5 * (hi + lo) : 0.0;
    s.q(i) = mid + range * unit(rng);
    s.dq(i) = 1.5 * unit(rng);
    s.ddq(i) = 3.0 * unit(rng);
  }
  return s;
}

Eigen::Vector3d toEigen(const vpTranslationVector &t)
{
  return Eigen::Vector3d(t[0], t[1], t[2]);
}
Eigen::Vector3d thetaU(const vpRotationMatrix &R)
{
  const vpThetaUVector tu(R);
  return Eigen::Vector3d(tu[0], tu[1], tu[2]);
}
} // namespace

TEST(vpMujocoArmModel, LoadsTheGen3)
{
  vpMujocoArmModel model(arm_file, camera_site);
  ASSERT_EQ(model.nq(), 7u);
  // Published FK check (kinova_gen3.md): colour frame at q = 0.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  model.update(q, q);
  const vpTranslationVector t = model.get_fMc().getTranslationVector();
  EXPECT_NEAR(t[0], 0.0, 1e-5);
  EXPECT_NEAR(t[1], 0.03154, 1e-5);
  EXPECT_NEAR(t[2], 1.18434, 1e-5);
  // Optical axis along the tool axis, which points up at q = 0; x and y opposite to the tool's.
  const vpRotationMatrix R = model.get_fMc().getRotationMatrix();
  EXPECT_NEAR(R[2][2], 1.0, 1e-9);
  EXPECT_NEAR(R[0][0], -1.0, 1e-9);
  EXPECT_NEAR(model.getTorqueLimits()(0), 105.0, 1e-12);
  EXPECT_NEAR(model.getTorqueLimits()(6), 52.0, 1e-12);
  EXPECT_NEAR(model.getVelocityLimits()(4), 1.2218, 1e-12);
  EXPECT_NEAR(model.getJointUpperLimits()(1), 2.24, 1e-12);
  EXPECT_FALSE(std::isfinite(model.getJointUpperLimits()(0)));
}

// The properties of every arm of the data folder, each loaded from its description.
using EveryArm = arms_test::ArmTest;
INSTANTIATE_TEST_SUITE_P(Arms, EveryArm, arms_test::everyArm(), arms_test::armName);

namespace
{
// One row of a Denavit-Hartenberg table: a, d, alpha and the offset added to the joint angle (m, rad).
struct DhRow {
  double a, d, alpha, theta0;
};
// The arms' published tables. Classic DH (Rz(theta) Tz(d) Tx(a) Rx(alpha)): the Gen3's from the Kinova Gen3 User
// Guide (a fixed row first, from the base to frame 0), the UR5e's from Universal Robots. Modified DH (Rx(alpha)
// Tx(a) Rz(theta) Tz(d)): the Panda's from Franka, the flange a fixed row last. moves says which rows turn with a
// joint.
struct DhChain {
  bool modified;
  std::vector<DhRow> rows;
  std::vector<bool> moves;
};
DhChain publishedDh(const std::string &arm)
{
  if (arm == "gen3")
    return {false,
            {{0, 0, M_PI, 0},
             {0, -(0.1564 + 0.1284), M_PI / 2, 0},
             {0, -(0.0054 + 0.0064), M_PI / 2, M_PI},
             {0, -(0.2104 + 0.2104), M_PI / 2, M_PI},
             {0, -(0.0064 + 0.0064), M_PI / 2, M_PI},
             {0, -(0.2084 + 0.1059), M_PI / 2, M_PI},
             {0, 0, M_PI / 2, M_PI},
             {0, -(0.1059 + 0.0615), M_PI, M_PI}},
            {false, true, true, true, true, true, true, true}};
  if (arm == "ur5e")
    return {false,
            {{0, 0.1625, M_PI / 2, 0},
             {-0.425, 0, 0, 0},
             {-0.3922, 0, 0, 0},
             {0, 0.1333, M_PI / 2, 0},
             {0, 0.0997, -M_PI / 2, 0},
             {0, 0.0996, 0, 0}},
            {true, true, true, true, true, true}};
  return {true,
          {{0, 0.333, 0, 0},
           {0, 0, -M_PI / 2, 0},
           {0, 0.316, M_PI / 2, 0},
           {0.0825, 0, M_PI / 2, 0},
           {-0.0825, 0.384, -M_PI / 2, 0},
           {0, 0, M_PI / 2, 0},
           {0.088, 0, M_PI / 2, 0},
           {0, 0.107, 0, 0}},
          {true, true, true, true, true, true, true, false}};
}

vpHomogeneousMatrix rotZ(double t)
{
  return vpHomogeneousMatrix(0, 0, 0, 0, 0, t);
}
vpHomogeneousMatrix rotX(double t)
{
  return vpHomogeneousMatrix(0, 0, 0, t, 0, 0);
}
vpHomogeneousMatrix trans(double x, double y, double z)
{
  return vpHomogeneousMatrix(x, y, z, 0, 0, 0);
}

// The flange pose of the chain at q, built from the table alone.
vpHomogeneousMatrix dhFlange(const DhChain &chain, const Eigen::VectorXd &q)
{
  vpHomogeneousMatrix T;
  Eigen::Index j = 0;
  for (size_t k = 0; k < chain.rows.size(); ++k) {
    const DhRow &r = chain.rows[k];
    const double theta = r.theta0 + (chain.moves[k] ? q(j++) : 0.0);
    T = chain.modified ? T * rotX(r.alpha) * trans(r.a, 0, 0) * rotZ(theta) * trans(0, 0, r.d)
                       : T * rotZ(theta) * trans(0, 0, r.d) * trans(r.a, 0, 0) * rotX(r.alpha);
  }
  return T;
}
} // namespace

// The camera pose of the MJCF chain against the flange of the arm's published DH table, built here from the table
// alone, times the constant flange-to-camera transform X (found at q = 0): a wrong axis, offset, sign or joint order
// in the file fails by centimetres or tens of degrees at random postures. The UR5e's and Panda's files are written
// from the same tables, so they agree to rounding (1e-9), and their X is the documented wrist camera offset,
// (0, -0.06, 0.03) m in the flange frame; the Gen3's file follows Kinova's URDF, whose offsets the User Guide's table
// rounds to 0.1 mm on each of seven rows and whose 0.175 mm lateral wrist offset it leaves out: 1 mm
// in position; the right angles are exact in every table (1e-9 rad).
TEST_P(EveryArm, CameraKinematicsMatchThePublishedDhTable)
{
  vpMujocoArmModel model(arm);
  const DhChain chain = publishedDh(GetParam());
  const bool gen3 = GetParam() == "gen3";
  const double tol_t = gen3 ? 1e-3 : 1e-9, tol_r = 1e-9;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
  const vpHomogeneousMatrix X = dhFlange(chain, zero).inverse() * model.computeCameraPose(zero);
  if (!gen3) {
    EXPECT_NEAR(X.getTranslationVector().frobeniusNorm(), std::hypot(0.06, 0.03), 1e-9);
    EXPECT_NEAR(X[1][3], -0.06, 1e-9);
    EXPECT_NEAR(X[2][3], 0.03, 1e-9);
    EXPECT_LT(vpThetaUVector(X.getRotationMatrix()).getTheta(), 1e-9);
  }
  std::mt19937 rng(11);
  double worst_t = 0.0, worst_r = 0.0;
  for (int k = 0; k < n_states; ++k) {
    const RandomState s = drawState(model, rng);
    const vpHomogeneousMatrix diff = (dhFlange(chain, s.q) * X).inverse() * model.computeCameraPose(s.q);
    const double err_t = diff.getTranslationVector().frobeniusNorm();
    const double err_r = vpThetaUVector(diff.getRotationMatrix()).getTheta();
    worst_t = std::max(worst_t, err_t);
    worst_r = std::max(worst_r, err_r);
    EXPECT_LT(err_t, tol_t) << "state " << k;
    EXPECT_LT(err_r, tol_r) << "state " << k;
  }
  std::cout << GetParam() << " camera vs DH: worst " << worst_t << " m, " << worst_r << " rad over " << n_states
            << " states; flange to camera " << X.getTranslationVector().t() << std::endl;
}

// v = cJc dq against the central difference of log(fMc(q)^-1 fMc(q + dq t)) at t = 0. The truncation error is
// O(t^2) ~ 1e-10 and the rounding error eps/t ~ 1e-11 for t = 1e-5, so 1e-8 leaves a wide margin while a wrong
// column, frame or (v, w) order gives errors of order 1e-1.
TEST_P(EveryArm, JacobianMatchesFiniteDifferences)
{
  vpMujocoArmModel model(arm);
  std::mt19937 rng(42);
  const double t = 1e-5;
  double worst = 0.0;
  for (int k = 0; k < n_states; ++k) {
    const RandomState s = drawState(model, rng);
    model.update(s.q, s.dq);
    const vpHomogeneousMatrix fMc0 = model.get_fMc();
    const vpHomogeneousMatrix cMcp = fMc0.inverse() * model.computeCameraPose(s.q + t * s.dq);
    const vpHomogeneousMatrix cMcm = fMc0.inverse() * model.computeCameraPose(s.q - t * s.dq);
    const vpColVector xi_p = vpExponentialMap::inverse(cMcp), xi_m = vpExponentialMap::inverse(cMcm);
    vpArmModel::Vector6 v_fd;
    for (unsigned int i = 0; i < 6; ++i) {
      v_fd(i) = (xi_p[i] - xi_m[i]) / (2.0 * t);
    }
    const vpArmModel::Vector6 v = model.get_cJc() * s.dq;
    const double err = (v - v_fd).cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-8) << "state " << k << "\nv    = " << v.transpose() << "\nv_fd = " << v_fd.transpose();
  }
  std::cout << GetParam() << " cJc: worst |cJc dq - FD| = " << worst << " over " << n_states << " states" << std::endl;
}

// The classical acceleration of the camera along q(t) = q + dq t + ddq t^2 / 2: linear part R0^T p''(0) from the
// second central difference of the origin, angular part R0^T w'(0) from nested central differences of the
// orientation, w(t) = log(R(t + t_fd) R(t - t_fd)^T) / (2 t_fd). With t_fd = 1e-4 the truncation error is ~1e-8
// and the rounding error eps/t_fd^2 ~ 1e-8, hence 1e-5 (accelerations are of order 1 to 10 m/s², rad/s²). A missing
// gravity correction (9.81), a spatial instead of classical acceleration (|v x w| ~ 0.1 to 1) or a missing
// cJc ddq term would fail by orders of magnitude.
TEST_P(EveryArm, DriftMatchesFiniteDifferences)
{
  vpMujocoArmModel model(arm);
  std::mt19937 rng(7);
  const double t = 1e-4;
  double worst_drift = 0.0, worst_full = 0.0;
  for (int k = 0; k < n_states; ++k) {
    const RandomState s = drawState(model, rng);
    model.update(s.q, s.dq);
    const vpHomogeneousMatrix fMc0 = model.get_fMc();
    const Eigen::Matrix3d fRc0 =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(fMc0.getRotationMatrix().data);
    for (int with_ddq = 0; with_ddq < 2; ++with_ddq) {
      const Eigen::VectorXd ddq = with_ddq ? s.ddq : Eigen::VectorXd::Zero(model.nq());
      auto pose = [&](double tau) { return model.computeCameraPose(s.q + tau * s.dq + 0.5 * tau * tau * ddq); };
      const vpHomogeneousMatrix Mp = pose(t), Mm = pose(-t), Mpp = pose(2 * t), Mmm = pose(-2 * t);
      const Eigen::Vector3d p_dd = (toEigen(Mp.getTranslationVector()) - 2.0 * toEigen(fMc0.getTranslationVector()) +
                                    toEigen(Mm.getTranslationVector())) /
                                   (t * t);
      const Eigen::Vector3d w_p = thetaU(Mpp.getRotationMatrix() * fMc0.getRotationMatrix().t()) / (2.0 * t);
      const Eigen::Vector3d w_m = thetaU(fMc0.getRotationMatrix() * Mmm.getRotationMatrix().t()) / (2.0 * t);
      const Eigen::Vector3d w_d = (w_p - w_m) / (2.0 * t);
      vpArmModel::Vector6 a_fd;
      a_fd.head<3>() = fRc0.transpose() * p_dd;
      a_fd.tail<3>() = fRc0.transpose() * w_d;
      const vpArmModel::Vector6 a = model.get_cJc() * ddq + model.get_c_a_drift();
      const double err = (a - a_fd).cwiseAbs().maxCoeff();
      (with_ddq ? worst_full : worst_drift) = std::max(with_ddq ? worst_full : worst_drift, err);
      EXPECT_LT(err, 1e-5) << "state " << k << (with_ddq ? " with ddq" : " ddq = 0") << "\na    = " << a.transpose()
                           << "\na_fd = " << a_fd.transpose();
    }
  }
  std::cout << GetParam() << " drift: worst |a - FD| = " << worst_drift << " (ddq = 0), " << worst_full
            << " (random ddq) over " << n_states << " states" << std::endl;
}

// M ddq + h against mj_inverse on an independent mjData whose passive and friction terms are switched off, so that
// qfrc_inverse is exactly M ddq + C dq + G. Both sides come from the same recursive algorithms up to rounding:
// 1e-9 N·m on torques of order 1 to 30 N·m.
TEST(vpMujocoArmModel, DynamicsMatchInverseDynamics)
{
  vpMujocoArmModel model(arm_file, camera_site);
  char error[1000];
  const vpMujocoModelPtr m_owner(mj_loadXML(arm_file.c_str(), nullptr, error, sizeof(error)));
  ASSERT_NE(m_owner, nullptr) << error;
  mjModel *m = m_owner.get();
  for (int i = 0; i < m->nv; ++i) {
    m->dof_damping[i] = 0.0;
    m->dof_frictionloss[i] = 0.0;
  }
  const vpMujocoDataPtr d_owner(mj_makeData(m));
  mjData *d = d_owner.get();
  std::mt19937 rng(3);
  double worst = 0.0;
  for (int k = 0; k < n_states; ++k) {
    const RandomState s = drawState(model, rng);
    model.update(s.q, s.dq);
    for (int i = 0; i < m->nv; ++i) {
      d->qpos[i] = s.q(i);
      d->qvel[i] = s.dq(i);
      d->qacc[i] = s.ddq(i);
    }
    mj_inverse(m, d);
    const Eigen::VectorXd tau = model.get_M() * s.ddq + model.get_h();
    const Eigen::VectorXd tau_mj = Eigen::Map<const Eigen::VectorXd>(d->qfrc_inverse, m->nv);
    const double err = (tau - tau_mj).cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-9) << "state " << k;
    EXPECT_LT((model.get_M() - model.get_M().transpose()).cwiseAbs().maxCoeff(), 1e-14);
    // Friction is the file's damping * dq + frictionloss * sign(dq).
    const double f0 = model.getViscousFriction()(0) * s.dq(0) + model.getCoulombFriction()(0) * (s.dq(0) > 0 ? 1 : -1);
    EXPECT_NEAR(model.get_friction()(0), f0, 1e-15);
  }
  std::cout << "M ddq + h: worst |.- mj_inverse| = " << worst << " N·m" << std::endl;
}

// A perturbed controller model: mass and friction scales act on M, h and the friction, and 1 restores the file.
TEST(vpMujocoArmModel, PerturbedModel)
{
  vpMujocoArmModel nominal(arm_file, camera_site), heavy(arm_file, camera_site);
  heavy.setMassScale(1.2);
  heavy.setFrictionScale(2.0);
  std::mt19937 rng(11);
  const RandomState s = drawState(nominal, rng);
  nominal.update(s.q, s.dq);
  heavy.update(s.q, s.dq);
  // Every term of M and h is linear in the masses and inertias when they all scale together.
  EXPECT_LT((heavy.get_M() - 1.2 * nominal.get_M()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((heavy.get_h() - 1.2 * nominal.get_h()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((heavy.get_friction() - 2.0 * nominal.get_friction()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((heavy.get_cJc() - nominal.get_cJc()).cwiseAbs().maxCoeff(), 1e-15);
  heavy.setMassScale(1.0);
  heavy.setBodyMassScale("bracelet_link", 1.5);
  heavy.update(s.q, s.dq);
  EXPECT_GT((heavy.get_h() - nominal.get_h()).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(vpMujocoArmModel, BadInputsThrow)
{
  EXPECT_THROW(vpMujocoArmModel("/nonexistent/arm.xml", camera_site), vpException);
  try {
    vpMujocoArmModel bad(arm_file, "no_such_site");
    FAIL() << "an unknown site must throw";
  } catch (const vpException &e) {
    EXPECT_NE(std::string(e.getMessage()).find("no_such_site"), std::string::npos) << e.getMessage();
    EXPECT_EQ(e.getCode(), vpException::badValue);
  }
  vpMujocoArmModel model(arm_file, camera_site);
  EXPECT_TRUE(
      sovs_test::throwsWith<vpException>([&] { model.update(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(7)); },
                                         vpException::dimensionError, {"size 6"}));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(3) = std::nan("");
  EXPECT_TRUE(sovs_test::throwsWith<vpException>([&] { model.update(q, Eigen::VectorXd::Zero(7)); },
                                                 vpException::badValue, {"q[3] = nan"}));
  EXPECT_THROW(model.setMassScale(-1.0), vpException);
  EXPECT_THROW(model.setBodyMassScale("no_such_body", 1.0), vpException);
  EXPECT_THROW(model.setFriction(Eigen::VectorXd::Zero(7), -Eigen::VectorXd::Ones(7)), vpException);
}
