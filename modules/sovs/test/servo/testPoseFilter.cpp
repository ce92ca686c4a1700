// SPDX-License-Identifier: GPL-3.0-or-later
// vpPoseFilter on a free-flying camera measured at 20 Hz with the paper's pose noise (0.5 cm, 0.5 deg): an exact
// prediction, the filtered error against the measurement's, a proper rotation at every step, the recovery from a lost
// measurement, a moving object with the constant-velocity model, and the refused inputs.
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <visp3/sovs/vpPaperScene.h>
#include <visp3/sovs/vpPoseFilter.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const TableIScene scene;
const double T = 0.05; // measurement period (s)
const double sigma_t = 0.005, sigma_r = vpMath::rad(0.5);

// A smooth commanded acceleration, held over each period.
Vector6 commanded(double t)
{
  Vector6 a;
  a << 0.2 * std::cos(1.3 * t), -0.15 * std::sin(0.9 * t), 0.1 * std::cos(0.7 * t), 0.3 * std::sin(1.1 * t),
      -0.2 * std::cos(0.8 * t), 0.25 * std::sin(0.6 * t);
  return a;
}

// Camera position (m) and orientation (deg) errors of an estimated cMo.
void poseError(const vpHomogeneousMatrix &cMo_est, const vpHomogeneousMatrix &cMo_true, double &et, double &er)
{
  const vpHomogeneousMatrix d = cMo_est.inverse() * cMo_true; // the true camera in the estimated camera frame
  et = (translationOf(cMo_est.inverse()) - translationOf(cMo_true.inverse())).norm();
  er = vpMath::deg(vpThetaUVector(d.getRotationMatrix()).getTheta());
}

double rotationDefect(const vpHomogeneousMatrix &M)
{
  const Eigen::Matrix3d R = rotationOf(M);
  return std::max((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
                  std::fabs(R.determinant() - 1.));
}

struct FilterRun {
  double rms_t = 0., rms_r = 0., rms_meas_t = 0., rms_meas_r = 0.; // over [from, to]
  double worst_defect = 0.;
  unsigned int samples = 0;
};

/*!
  10 s of a free-flying camera under the smooth acceleration, the object fixed or moving with a constant twist
  v_o (in o). Each period: correct with the noisy measurement (or reset() while lost), then predict to the next one
  with the camera's twist and the commanded acceleration. RMS errors over [from, to] s.
*/
FilterRun run(vpPoseFilter &filter, unsigned int seed, double from, double to, double lost_from = -1.,
              double lost_to = -1., const Vector6 &v_o = Vector6::Zero())
{
  std::mt19937 rng(seed);
  Vector6 v0;
  v0 << 0.05, 0., -0.03, 0.1, 0., 0.05;
  FreeFlyingCamera camera(scene.bMc0, v0);
  vpHomogeneousMatrix bMo = scene.bMo;
  FilterRun r;
  double st = 0., sr = 0., smt = 0., smr = 0.;
  for (unsigned int k = 0; k <= 200; ++k) {
    const double t = k * T;
    const vpHomogeneousMatrix cMo_true = camera.wMc.inverse() * bMo;
    const vpHomogeneousMatrix cMo_meas = vpPaperScene::noisyPose(camera.wMc, sigma_t, sigma_r, rng).inverse() * bMo;
    if (t >= lost_from && t < lost_to) {
      filter.reset();
    } else {
      filter.correct(cMo_meas);
      r.worst_defect = std::max(r.worst_defect, rotationDefect(filter.get_cMo()));
      if (t >= from && t <= to) {
        double et, er, emt, emr;
        poseError(filter.get_cMo(), cMo_true, et, er);
        poseError(cMo_meas, cMo_true, emt, emr);
        st += et * et;
        sr += er * er;
        smt += emt * emt;
        smr += emr * emr;
        ++r.samples;
      }
    }
    const Vector6 a = commanded(t);
    filter.predict(toVisp(camera.v), toVisp(a), T);
    if (filter.isInitialized())
      r.worst_defect = std::max(r.worst_defect, rotationDefect(filter.get_cMo()));
    camera.step(a, T, 50);
    bMo = bMo * expTwist(v_o, T);
  }
  r.rms_t = std::sqrt(st / r.samples);
  r.rms_r = std::sqrt(sr / r.samples);
  r.rms_meas_t = std::sqrt(smt / r.samples);
  r.rms_meas_r = std::sqrt(smr / r.samples);
  return r;
}
} // namespace

TEST(PoseFilter, PredictionFollowsTheCameraExactly)
{
  // Without noise and with the acceleration held, the prediction exp(T v + T^2/2 v_dot) errs by O(T^3) per period:
  // about 1e-6 m over 10 s of this motion. With a constant body twist (a = -[v x w; 0]) it is exact.
  vpPoseFilter filter;
  Vector6 v;
  v << 0.1, -0.05, 0.08, 0.3, -0.2, 0.25;
  Vector6 a = Vector6::Zero();
  a.head<3>() = -v.head<3>().cross(v.tail<3>());
  FreeFlyingCamera camera(scene.bMc0, v);
  filter.correct(camera.wMc.inverse() * scene.bMo);
  for (unsigned int k = 0; k < 200; ++k) {
    filter.predict(toVisp(camera.v), toVisp(a), T);
    camera.step(a, T, 50);
  }
  double et, er;
  poseError(filter.get_cMo(), camera.wMc.inverse() * scene.bMo, et, er);
  std::printf("constant twist, 10 s of prediction only: %.1e m, %.1e deg\n", et, er);
  EXPECT_LT(et, 1e-10);
  EXPECT_LT(er, 1e-8);
}

TEST(PoseFilter, HalvesTheMeasurementNoise)
{
  double worst_ratio_t = 0., worst_ratio_r = 0.;
  for (unsigned int seed = 1; seed <= 5; ++seed) {
    vpPoseFilter filter;
    const FilterRun r = run(filter, seed, 0., 10.);
    std::printf("seed %u: filtered %.2f mm / %.3f deg RMS, measured %.2f mm / %.3f deg; rotation defect %.1e\n", seed,
                1e3 * r.rms_t, r.rms_r, 1e3 * r.rms_meas_t, r.rms_meas_r, r.worst_defect);
    EXPECT_LT(r.rms_t, 0.5 * r.rms_meas_t) << "seed " << seed;
    EXPECT_LT(r.rms_r, 0.5 * r.rms_meas_r) << "seed " << seed;
    EXPECT_LT(r.worst_defect, 1e-12) << "seed " << seed;
    worst_ratio_t = std::max(worst_ratio_t, r.rms_t / r.rms_meas_t);
    worst_ratio_r = std::max(worst_ratio_r, r.rms_r / r.rms_meas_r);
  }
  std::printf("worst filtered / measured RMS: position %.2f, orientation %.2f\n", worst_ratio_t, worst_ratio_r);
}

TEST(PoseFilter, SteadyStateGainOfTheDefaults)
{
  // k = rho / (1 + rho), rho = (lambda + sqrt(lambda^2 + 4 lambda)) / 2, lambda = q^2 T / sigma^2 = 5e-4 for the
  // defaults (q = sigma / 10 per sqrt(s)) at 20 Hz: k = 0.0221. The variance recursion converges geometrically, by
  // (1 - k)^2 per period: after 2000 periods to rounding.
  const double lambda = 0.01 * T, rho = 0.5 * (lambda + std::sqrt(lambda * lambda + 4. * lambda));
  vpPoseFilter filter;
  const vpHomogeneousMatrix cMo(0., 0., 1., 0., 0., 0.);
  for (unsigned int k = 0; k < 2000; ++k) {
    filter.correct(cMo);
    filter.predict(vpColVector(6, 0.), vpColVector(6, 0.), T);
  }
  filter.correct(cMo);
  std::printf("steady-state gains: position %.6f, orientation %.6f (formula %.6f)\n", filter.getTranslationGain(),
              filter.getRotationGain(), rho / (1. + rho));
  EXPECT_NEAR(filter.getTranslationGain(), rho / (1. + rho), 1e-12);
  EXPECT_NEAR(filter.getRotationGain(), rho / (1. + rho), 1e-12);
}

TEST(PoseFilter, RecoversFromALostMeasurement)
{
  // 1 s without measurement from t = 4 s: the filter is reset, restarts from the first measurement after the gap
  // (gain 1) and is back under half the measurement's RMS error over the last 4 s.
  vpPoseFilter filter;
  const FilterRun r = run(filter, 3, 6., 10., 4., 5.);
  std::printf("after a 1 s loss: filtered %.2f mm / %.3f deg RMS over [6, 10] s, measured %.2f mm / %.3f deg\n",
              1e3 * r.rms_t, r.rms_r, 1e3 * r.rms_meas_t, r.rms_meas_r);
  EXPECT_LT(r.rms_t, 0.5 * r.rms_meas_t);
  EXPECT_LT(r.rms_r, 0.5 * r.rms_meas_r);
  EXPECT_LT(r.worst_defect, 1e-12);

  vpPoseFilter f;
  f.correct(vpHomogeneousMatrix(0.1, 0., 1., 0., 0., 0.));
  f.reset();
  EXPECT_FALSE(f.isInitialized());
  f.predict(vpColVector(6, 0.1), vpColVector(6, 0.), T); // nothing to propagate
  const vpHomogeneousMatrix M(0.2, -0.1, 0.9, 0.1, 0.2, 0.3);
  EXPECT_LT((toEigen(vpMatrix(f.correct(M))) - toEigen(vpMatrix(M))).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(f.getTranslationGain(), 1.);
}

TEST(PoseFilter, MovingObject)
{
  // The object drifts at 5 cm/s and turns at 2.8 deg/s while the camera moves on its own. The static model lags
  // behind it; the constant-velocity model learns the drift. Its model is a constant rate of the camera pose in the
  // object frame, which the camera's own motion changes here through the lever arm of the object's rotation
  // (w_o x p_dot, up to 1.5 cm/s^2): the position is only brought back to half the measurement's error (seed means).
  Vector6 v_o;
  v_o << 0.05, -0.02, 0.01, 0., vpMath::rad(2.), vpMath::rad(-2.);
  double ratio_t = 0., ratio_r = 0., static_t = 0., cv_t = 0., twist_t = 0., twist_r = 0.;
  const unsigned int seeds = 5;
  for (unsigned int seed = 1; seed <= seeds; ++seed) {
    vpPoseFilter stat, cv(vpPoseFilter::CONSTANT_VELOCITY_OBJECT);
    const FilterRun rs = run(stat, seed, 5., 10., -1., -1., v_o);
    const FilterRun rc = run(cv, seed, 5., 10., -1., -1., v_o);
    const Eigen::VectorXd v_est = toEigenX(cv.getObjectVelocity());
    EXPECT_LT(rc.worst_defect, 1e-12);
    ratio_t += rc.rms_t / rc.rms_meas_t / seeds;
    ratio_r += rc.rms_r / rc.rms_meas_r / seeds;
    static_t += rs.rms_t / seeds;
    cv_t += rc.rms_t / seeds;
    twist_t += (v_est.head<3>() - v_o.head<3>()).norm() / seeds;
    twist_r += (v_est.tail<3>() - v_o.tail<3>()).norm() / seeds;
  }
  std::printf("moving object, RMS over [5, 10] s (mean of %u seeds): static model %.2f mm, constant velocity %.2f mm "
              "(%.2f of the measurement's), orientation %.2f of the measurement's; object twist error %.3f m/s, "
              "%.4f rad/s\n",
              seeds, 1e3 * static_t, 1e3 * cv_t, ratio_t, ratio_r, twist_t, twist_r);
  EXPECT_LT(ratio_t, 0.55);
  EXPECT_LT(ratio_r, 0.5);
  EXPECT_GT(static_t, 5. * cv_t);
  EXPECT_LT(twist_t, 0.03);
  EXPECT_LT(twist_r, vpMath::rad(0.5));
}

TEST(PoseFilter, RefusedInputs)
{
  const double NaN = std::numeric_limits<double>::quiet_NaN();
  vpPoseFilter f;
  const vpColVector six(6, 0.);
  EXPECT_TRUE(throwsWith<vpException>([&] { f.get_cMo(); }, vpException::notInitialized,
                                      {"vpPoseFilter::get_cMo", "correct()"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { f.predict(vpColVector(5, 0.), six, T); }, vpException::dimensionError,
                                      {"vpPoseFilter::predict", "v", "got 5"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { f.predict(six, vpColVector(7, 0.), T); }, vpException::dimensionError, {"got 7"}));
  vpColVector bad(6, 0.);
  bad[3] = NaN;
  EXPECT_TRUE(throwsWith<vpException>([&] { f.predict(bad, six, T); }, vpException::badValue, {"v[3]", "nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { f.predict(six, six, 0.); }, vpException::badValue, {"dt = 0"}));
  vpHomogeneousMatrix M;
  M[0][0] = 1.1;
  EXPECT_TRUE(throwsWith<vpException>([&] { f.correct(M); }, vpException::badValue,
                                      {"vpPoseFilter::correct", "not a rotation"}));
  M[0][0] = 1.;
  M[2][3] = NaN;
  EXPECT_TRUE(throwsWith<vpException>([&] { f.correct(M); }, vpException::badValue, {"tz", "nan"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { f.setMeasurementNoise(0., 0.01); }, vpException::badValue,
                                      {"vpPoseFilter::setMeasurementNoise", "sigma_t = 0"}));
  EXPECT_TRUE(throwsWith<vpException>([&] { f.setProcessNoise(0.01, -1.); }, vpException::badValue, {"q_r = -1"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { f.setObjectAccelerationNoise(NaN, 1.); }, vpException::badValue, {"s_t = nan"}));
  EXPECT_TRUE(
      throwsWith<vpException>([&] { f.setObjectMotionModel(static_cast<vpPoseFilter::vpObjectMotionModel>(2)); },
                              vpException::badValue, {"vpPoseFilter::setObjectMotionModel", "model 2"}));

  // A finite but absurd period makes the state overflow: refused rather than returned.
  f.correct(vpHomogeneousMatrix(0., 0., 1., 0., 0., 0.));
  vpColVector v(6, 0.);
  v[0] = 1.;
  EXPECT_TRUE(throwsWith<vpException>([&] { f.predict(v, six, 1e300); }, vpException::fatalError,
                                      {"vpPoseFilter::predict", "not finite"}));
}

namespace
{
bool samePose(const vpHomogeneousMatrix &A, const vpHomogeneousMatrix &B)
{
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      if (A[i][j] != B[i][j])
        return false;
  return true;
}

// A measurement that is a proper rotation with finite entries, whose camera position -R^T t overflows.
vpHomogeneousMatrix overflowingMeasurement()
{
  vpHomogeneousMatrix M(vpTranslationVector(1.5e308, 1.5e308, 0.), vpRotationMatrix(0., 0., vpMath::rad(45.)));
  return M;
}
} // namespace

// A call that throws leaves the filter as it was: after the refused call, it reports the same state as an untouched
// twin, and the calls that follow give exactly the twin's poses. Before, the refused step was half applied: the filter
// reported itself initialised, with the pose from before the failure.
TEST(PoseFilter, RefusedStepsLeaveTheFilterUnchanged)
{
  const vpColVector six(6, 0.);
  vpColVector v(6, 0.);
  v[0] = 0.1;
  v[5] = 0.2;
  const vpHomogeneousMatrix cMo_1(0.01, -0.02, 1., 0.1, 0., 0.2), cMo_2(0.02, -0.01, 0.98, 0.12, 0.01, 0.19);

  // From a reset: the first measurement overflows; the filter stays uninitialised.
  {
    vpPoseFilter f;
    EXPECT_TRUE(throwsWith<vpException>([&] { f.correct(overflowingMeasurement()); }, vpException::fatalError,
                                        {"vpPoseFilter::correct", "not finite", "unchanged"}));
    EXPECT_FALSE(f.isInitialized());
    EXPECT_TRUE(throwsWith<vpException>([&] { f.get_cMo(); }, vpException::notInitialized, {"vpPoseFilter::get_cMo"}));
    EXPECT_EQ(f.getTranslationGain(), 0.);
  }

  for (vpPoseFilter::vpObjectMotionModel model :
       {vpPoseFilter::STATIC_OBJECT, vpPoseFilter::CONSTANT_VELOCITY_OBJECT}) {
    for (int failing = 0; failing < 3; ++failing) {
      vpPoseFilter f(model), twin(model);
      for (vpPoseFilter *g : {&f, &twin}) {
        g->correct(cMo_1);
        g->predict(v, six, T);
        g->correct(cMo_2);
      }
      if (failing == 0)
        EXPECT_TRUE(throwsWith<vpException>([&] { f.predict(v, six, 1e300); }, vpException::fatalError,
                                            {"vpPoseFilter::predict", "not finite"}));
      else if (failing == 1)
        EXPECT_TRUE(throwsWith<vpException>([&] { f.correct(overflowingMeasurement()); }, vpException::fatalError,
                                            {"vpPoseFilter::correct", "not finite"}));
      else {
        vpColVector huge(6, 1e300);
        EXPECT_TRUE(throwsWith<vpException>([&] { f.predict(huge, huge, T); }, vpException::fatalError,
                                            {"vpPoseFilter::predict", "not finite"}));
      }
      EXPECT_TRUE(f.isInitialized());
      EXPECT_TRUE(samePose(f.get_cMo(), twin.get_cMo())) << "model " << model << ", failing call " << failing;
      EXPECT_EQ(f.getTranslationGain(), twin.getTranslationGain());
      EXPECT_EQ(f.getRotationGain(), twin.getRotationGain());
      EXPECT_EQ((f.getObjectVelocity() - twin.getObjectVelocity()).frobeniusNorm(), 0.);
      for (vpPoseFilter *g : {&f, &twin}) {
        g->predict(v, six, T);
        g->correct(cMo_1);
        g->predict(v, six, T);
      }
      EXPECT_TRUE(samePose(f.get_cMo(), twin.get_cMo())) << "model " << model << ", failing call " << failing;
      EXPECT_EQ(f.getTranslationGain(), twin.getTranslationGain());
      EXPECT_EQ((f.getObjectVelocity() - twin.getObjectVelocity()).frobeniusNorm(), 0.);
    }
  }
}
