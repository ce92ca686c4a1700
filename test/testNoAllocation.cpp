// SPDX-License-Identifier: GPL-3.0-or-later
// The hot paths must not touch the heap: vpServoSecondOrder (feature updates from a pose, then the non-allocating
// control law, with every e-dot estimator and the desired camera motion, and the steps of benchmarkControlStep),
// vpPoseFilter and, with MuJoCo, the 1 kHz torque step (model update, (23)-(24), a plant step). Count every heap
// allocation while they run.
#include "addressSanitizer.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpPoint.h>
#include <visp3/sovs/vpCameraVelocityIntegrator.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPoseFilter.h>
#include <visp3/sovs/vpServoSecondOrder.h>
#ifdef SOVS_HAVE_ROBOT_MUJOCO
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>
#endif

namespace
{
std::atomic<long> allocations{0};
}

#if defined(SOVS_ADDRESS_SANITIZER)
// AddressSanitizer owns malloc: count operator new only.
void *operator new(std::size_t n)
{
  ++allocations;
  if (void *p = std::malloc(n ? n : 1))
    return p;
  throw std::bad_alloc();
}
void *operator new[](std::size_t n)
{
  return operator new(n);
}
void operator delete(void *p) noexcept
{
  std::free(p);
}
void operator delete[](void *p) noexcept
{
  std::free(p);
}
void operator delete(void *p, std::size_t) noexcept
{
  std::free(p);
}
void operator delete[](void *p, std::size_t) noexcept
{
  std::free(p);
}
#else
// Count malloc, calloc and realloc, which operator new, ViSP's arrays and Eigen's dynamic matrices all go through;
// glibc's own entry points do the work.
extern "C" {
void *__libc_malloc(std::size_t n);
void *__libc_calloc(std::size_t count, std::size_t n);
void *__libc_realloc(void *p, std::size_t n);
void *malloc(std::size_t n)
{
  ++allocations;
  return __libc_malloc(n);
}
void *calloc(std::size_t count, std::size_t n)
{
  ++allocations;
  return __libc_calloc(count, n);
}
void *realloc(void *p, std::size_t n)
{
  ++allocations;
  return __libc_realloc(p, n);
}
}
#endif

namespace
{
vpHomogeneousMatrix poseAt(int k)
{
  return vpHomogeneousMatrix(-0.3 + 0.001 * k, 0.3, -0.4, vpMath::rad(-5. + 0.1 * k), 0.1, vpMath::rad(-60.));
}
} // namespace

TEST(NoAllocation, PBVSStep)
{
  const vpHomogeneousMatrix cdMo(-0.486, 0.030, 1.422, M_PI, 0., 0.);
  vpColVector v_star(6, 0.), a_star(6, 0.);
  v_star[0] = 0.05;
  v_star[5] = 0.1;
  a_star[2] = 0.2;
  for (vpFeatureTranslationSecondOrder::vpFeatureTranslationRepresentationType type :
       {vpFeatureTranslationSecondOrder::cdMc, vpFeatureTranslationSecondOrder::cMo})
    for (vpServoSecondOrder::vpErrorDerivativeType edot :
         {vpServoSecondOrder::ERROR_DERIVATIVE_LV, vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT,
          vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION,
          vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER}) {
      vpFeatureTranslationSecondOrder t(type), td(type);
      vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
      td.buildFrom(type == vpFeatureTranslationSecondOrder::cMo ? cdMo : vpHomogeneousMatrix());
      vpServoSecondOrder task;
      task.addFeature(t, td);
      task.addFeature(q);
      task.setGains(11.56, 6.8);
      task.setErrorDerivative(edot, 0.05);
      vpCameraVelocityIntegrator integrator;
      vpColVector a(6);
      // Closed loop at 20 Hz on a kinematic camera, whose pose update (which allocates) is left out of the count.
      vpHomogeneousMatrix cdMc = poseAt(0);
      long counted = 0;
      for (int k = 0; k < 100; ++k) {
        const vpHomogeneousMatrix cMo = cdMc.inverse() * cdMo;
        const long before = allocations.load();
        t.buildFrom(type == vpFeatureTranslationSecondOrder::cMo ? cMo : cdMc);
        q.buildFrom(cdMc);
        if (edot == vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION)
          task.setDesiredCameraMotion(v_star, a_star);
        task.computeControlLaw(integrator.getVelocity(), a);
        integrator.integrate(a, 0.05);
        counted += allocations.load() - before;
        cdMc = cdMc * vpExponentialMap::direct(integrator.getVelocity(), 0.05);
      }
      EXPECT_EQ(counted, 0) << "translation type " << type << ", e-dot estimator " << edot;
      EXPECT_TRUE(std::isfinite(a.frobeniusNorm()));
    }
}

// The steps of benchmarkControlStep: L_s^1 with its zero desired features owned by the task, for each interaction
// matrix, and the L_s^2 observer with vpPoseFilter in front of its translation (correct, build, law, predict).
TEST(NoAllocation, BenchmarkedPBVSSteps)
{
  const vpHomogeneousMatrix cdMo(-0.486, 0.030, 1.422, M_PI, 0., 0.);
  vpColVector v(6, 0.), a(6);
  v[0] = 0.05;
  v[4] = 0.1;
  for (vpServo::vpServoIteractionMatrixType type : {vpServo::CURRENT, vpServo::DESIRED, vpServo::MEAN}) {
    vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
    vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
    vpServoSecondOrder task;
    task.addFeature(t);
    task.addFeature(q);
    task.setGains(11.56, 6.8);
    task.setInteractionMatrixType(type);
    long counted = 0;
    for (int k = 0; k < 100; ++k) {
      const vpHomogeneousMatrix cdMc = poseAt(k);
      const long before = allocations.load();
      t.buildFrom(cdMc);
      q.buildFrom(cdMc);
      task.computeControlLaw(v, a);
      counted += allocations.load() - before;
    }
    EXPECT_EQ(counted, 0) << "L_s^1, interaction matrix type " << type;
  }

  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo), td(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  td.buildFrom(cdMo);
  vpServoSecondOrder task;
  task.addFeature(t, td);
  task.addFeature(q);
  task.setGains(11.56, 6.8);
  task.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER, 0.05);
  vpPoseFilter filter;
  std::vector<vpHomogeneousMatrix> cdMc, cMo;
  for (int k = 0; k < 100; ++k) {
    cdMc.push_back(poseAt(k));
    cMo.push_back(cdMc.back().inverse() * cdMo);
  }
  long counted = 0;
  for (int k = 0; k < 100; ++k) {
    const long before = allocations.load();
    t.buildFrom(filter.correct(cMo[k]));
    q.buildFrom(cdMc[k]);
    task.computeControlLaw(v, a);
    filter.predict(v, a, 0.05);
    counted += allocations.load() - before;
  }
  EXPECT_EQ(counted, 0) << "L_s^2, observer behind vpPoseFilter";
  EXPECT_TRUE(std::isfinite(a.frobeniusNorm()));
}

TEST(NoAllocation, PoseFilterStep)
{
  for (vpPoseFilter::vpObjectMotionModel model :
       {vpPoseFilter::STATIC_OBJECT, vpPoseFilter::CONSTANT_VELOCITY_OBJECT}) {
    vpPoseFilter filter(model);
    vpColVector v(6, 0.), a(6, 0.);
    v[0] = 0.1;
    v[4] = -0.2;
    a[2] = 0.3;
    std::vector<vpHomogeneousMatrix> cMo;
    for (int k = 0; k < 100; ++k)
      cMo.push_back(poseAt(k).inverse());
    const long before = allocations.load();
    double sum = 0.;
    for (int k = 0; k < 100; ++k) {
      sum += filter.correct(cMo[k])[2][3];
      filter.predict(v, a, 0.05);
      if (k == 50)
        filter.reset();
    }
    EXPECT_EQ(allocations.load() - before, 0) << "model " << model;
    EXPECT_TRUE(std::isfinite(sum));
  }
}

TEST(NoAllocation, IBVSStep)
{
  vpFeaturePointSecondOrder p[4], pd[4];
  vpServoSecondOrder task;
  for (int j = 0; j < 4; ++j) {
    pd[j].buildFrom(0.1 * (j % 2) - 0.05, 0.1 * (j / 2) - 0.05, 1.);
    p[j].buildFrom(0.12 * (j % 2) - 0.04, 0.12 * (j / 2) - 0.07, 1.2);
    task.addFeature(p[j], pd[j]);
  }
  task.setGains(11.56, 6.8);
  for (vpServo::vpServoIteractionMatrixType type : {vpServo::CURRENT, vpServo::DESIRED, vpServo::MEAN}) {
    task.setInteractionMatrixType(type);
    vpColVector v(6, 0.01), a(6);
    const long before = allocations.load();
    for (int k = 0; k < 100; ++k) {
      for (int j = 0; j < 4; ++j)
        p[j].buildFrom(0.12 * (j % 2) - 0.04 + 1e-4 * k, 0.12 * (j / 2) - 0.07, 1.2 - 1e-3 * k);
      task.computeControlLaw(v, a);
    }
    EXPECT_EQ(allocations.load() - before, 0) << "interaction matrix type " << type;
  }
}

#ifdef SOVS_HAVE_ROBOT_MUJOCO
// The torque loop of sovs-experiments once sized: the controller's model evaluated at the plant's state, the joint
// mapping (23) and computed torque (24) with the study's null-space terms, then 1 ms of physics. Both entry points of
// vpComputedTorque, in each limits mode: none, the limits-aware scaling, and the QP with every row: torque, speed,
// range, acceleration (its limit low enough that its rows act), torque rate, and the visibility and minimum-depth rows
// of the four corners of a 10 cm square 0.6 m ahead of the start, its left corners on the 20 px margin.
TEST(NoAllocation, TorqueStep)
{
  const std::string arm_file = vpArmDescription::gen3().model_file;
  vpMujocoArmModel model(arm_file, vpArmDescription::gen3CameraSite());
  vpSimulatorMujocoArm plant(arm_file, vpArmDescription::gen3CameraSite());
  const vpColVector home = model.getKeyframe(vpArmDescription::gen3().home_keyframe);
  const char *modes[] = {"plain mapping", "limits-aware mapping", "QP mapping"};
  for (int mode = 0; mode < 3; ++mode) {
    const bool limits_aware = mode == 1;
    vpComputedTorque ct(model);
    vpConstrainedJointMapping qp(model, 1e-3);
    ct.setNullSpaceDamping(10.);
    ct.setManipulabilityGain(1.);
    ct.setJointCentring(model.getJointLowerLimits(), model.getJointUpperLimits(), 1.);
    if (limits_aware)
      ct.setLimits(model.getVelocityLimits(), model.getTorqueLimits(), 1e-3);
    if (mode == 2) {
      qp.setTorqueLimits(model.getTorqueLimits());
      qp.setTorqueRateLimits(Eigen::VectorXd::Constant(7, 1e4));
      qp.setJointLimits(model.getJointLowerLimits(), model.getJointUpperLimits(), model.getVelocityLimits());
      qp.setAccelerationLimits(Eigen::VectorXd::Constant(7, 0.5));
      qp.setVisibility(vpCameraParameters(600.0, 600.0, 320.0, 240.0), 640, 480, 20.0);
      qp.setMinimumDepth(0.1);
      qp.setObjectPoints(
          {vpPoint(-0.05, -0.05, 0.0), vpPoint(0.05, -0.05, 0.0), vpPoint(0.05, 0.05, 0.0), vpPoint(-0.05, 0.05, 0.0)});
      ct.setConstrainedMapping(&qp);
      ct.setLimitsMode(vpComputedTorque::limitsQP);
    }
    plant.setJointPositions(home);
    Eigen::VectorXd q(7), dq(7), tau(7);
    vpArmModel::Vector6 a;
    a << 0.2, -0.1, 0.3, 0.5, -0.4, 0.2; // m/s², rad/s²
    vpColVector tau_v(7);
    ct.compute(Eigen::Map<const Eigen::VectorXd>(home.data, 7), Eigen::VectorXd::Zero(7), a, tau);
    if (mode == 2) {
      // The target ahead of the camera at home; the counters restart without the sizing step, which saw it elsewhere.
      qp.setObjectPose(model.get_fMc() * vpHomogeneousMatrix(-0.25, 0.0, 0.6, 0.0, 0.0, 0.0));
      qp.resetCounters();
    }
    plant.step(); // sizes the per-thread state of the MuJoCo warning handler

    const long before = allocations.load();
    for (int k = 0; k < 1000; ++k) {
      const mjModel *m = plant.getMjModel();
      const mjData *d = plant.getMjData();
      for (int i = 0; i < 7; ++i) {
        q[i] = d->qpos[m->jnt_qposadr[i]];
        dq[i] = d->qvel[m->jnt_dofadr[i]];
      }
      if (k % 2 == 0) {
        ct.compute(q, dq, a, tau);
      } else {
        model.update(q, dq);
        ct.computeFromUpdatedModel(q, dq, a, tau);
      }
      Eigen::Map<Eigen::VectorXd>(tau_v.data, 7) = tau;
      plant.setTorque(tau_v);
      plant.step();
    }
    EXPECT_EQ(allocations.load() - before, 0) << modes[mode];
    if (mode == 2) {
      EXPECT_GT(qp.getConstrainedSteps(), 100u);
      // The visibility rows were built at every step: every corner stayed in the image, the nearest to the border
      // about on the 20 px margin where it started.
      EXPECT_GT(qp.getSmallestBorderDistance(), 15.0);
      EXPECT_LT(qp.getSmallestBorderDistance(), 25.0);
    }
    EXPECT_TRUE(tau.allFinite());
  }
}
#endif
