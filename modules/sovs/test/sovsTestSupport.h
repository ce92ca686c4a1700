// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the sovs tests: seeded random poses and twists, the Table I scene, exact rigid motions,
// a free-flying camera that realises a commanded classical acceleration, the arm models of sovsTestArms.h, and the
// paper's SO-PBVS task.
#ifndef sovsTestSupport_h
#define sovsTestSupport_h

#include <cmath>
#include <initializer_list>
#include <random>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTranslationVector.h>
#include <visp3/sovs/vpArmModel.h>
#include <visp3/sovs/vpEigenViSP.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "sovsTestArms.h"

namespace sovs_test
{
typedef Eigen::Matrix<double, 6, 1> Vector6;

using sovs::toVisp;

inline Vector6 toEigen(const vpColVector &x)
{
  Vector6 out;
  for (unsigned int i = 0; i < 6; ++i)
    out[i] = x[i];
  return out;
}

inline Eigen::MatrixXd toEigen(const vpMatrix &M)
{
  Eigen::MatrixXd out(M.getRows(), M.getCols());
  for (unsigned int i = 0; i < M.getRows(); ++i)
    for (unsigned int j = 0; j < M.getCols(); ++j)
      out(i, j) = M[i][j];
  return out;
}

inline Eigen::VectorXd toEigenX(const vpColVector &x)
{
  Eigen::VectorXd out(x.size());
  for (unsigned int i = 0; i < x.size(); ++i)
    out[i] = x[i];
  return out;
}

inline Eigen::Matrix3d rotationOf(const vpHomogeneousMatrix &M)
{
  Eigen::Matrix3d R;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      R(i, j) = M[i][j];
  return R;
}

inline Eigen::Vector3d translationOf(const vpHomogeneousMatrix &M)
{
  return Eigen::Vector3d(M[0][3], M[1][3], M[2][3]);
}

inline vpHomogeneousMatrix makePose(const Eigen::Matrix3d &R, const Eigen::Vector3d &t)
{
  vpHomogeneousMatrix M;
  for (unsigned int i = 0; i < 3; ++i) {
    for (unsigned int j = 0; j < 3; ++j)
      M[i][j] = R(i, j);
    M[i][3] = t[i];
  }
  return M;
}

//! Distance between two poses: the norm of the translation (m) plus the angle (rad) of A^-1 B.
inline double rigidDistance(const vpHomogeneousMatrix &A, const vpHomogeneousMatrix &B)
{
  const vpHomogeneousMatrix D = A.inverse() * B;
  return D.getTranslationVector().frobeniusNorm() + vpColVector(vpThetaUVector(D.getRotationMatrix())).frobeniusNorm();
}

inline Eigen::Matrix3d rotationAbout(const Eigen::Vector3d &axis, double angle)
{
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

//! Seeded generator of poses and twists, so that every failure is reproducible.
class Random
{
public:
  explicit Random(unsigned int seed) : gen(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }

  Eigen::Vector3d vector(double half_range)
  {
    return Eigen::Vector3d(uniform(-half_range, half_range), uniform(-half_range, half_range),
                           uniform(-half_range, half_range));
  }

  Eigen::Vector3d unitVector()
  {
    Eigen::Vector3d u;
    do {
      u = vector(1.);
    } while (u.norm() < 0.1 || u.norm() > 1.);
    return u.normalized();
  }

  //! Rotation by an angle in [0, max_angle] (rad) about a random axis.
  Eigen::Matrix3d rotation(double max_angle) { return rotationAbout(unitVector(), uniform(0., max_angle)); }

  vpHomogeneousMatrix pose(double max_translation, double max_angle)
  {
    return makePose(rotation(max_angle), vector(max_translation));
  }

  Vector6 twist(double max_v, double max_w)
  {
    Vector6 v;
    v << vector(max_v), vector(max_w);
    return v;
  }

private:
  std::mt19937 gen;
};

//! Displacement of a frame moving with the constant body twist v for dt seconds (dt may be negative).
inline vpHomogeneousMatrix expTwist(const Vector6 &v, double dt)
{
  return vpExponentialMap::direct(toVisp(v), dt);
}

//! Twist rate of a body with twist v and classical acceleration a: v_dot = a + [v x w; 0].
inline Vector6 twistRate(const Vector6 &v, const Vector6 &a)
{
  Vector6 r = a;
  r.head<3>() += v.head<3>().cross(v.tail<3>());
  return r;
}

/*!
  A camera floating freely in the world: it realises exactly the classical acceleration it is given.
  step(a, dt) holds a over dt and integrates v_dot = a + [v x w; 0] with RK4 and the pose with the exponential of the
  Simpson mean of the twist over each substep. Both local errors are O(h^5) and O(h^3) with h = dt / substeps; with
  1 ms control steps and 10 substeps the pose error over 5 s is below 1e-8, far under what the tests resolve.
*/
class FreeFlyingCamera
{
public:
  FreeFlyingCamera(const vpHomogeneousMatrix &wMc_, const Vector6 &v_ = Vector6::Zero()) : wMc(wMc_), v(v_) {}

  void step(const Vector6 &a, double dt, unsigned int substeps = 10)
  {
    const double h = dt / substeps;
    for (unsigned int k = 0; k < substeps; ++k) {
      const Vector6 v_mid = rk4(v, a, 0.5 * h);
      const Vector6 v_end = rk4(v, a, h);
      wMc = wMc * expTwist((v + 4. * v_mid + v_end) / 6., h);
      v = v_end;
    }
  }

  static Vector6 rk4(const Vector6 &v0, const Vector6 &a, double h)
  {
    const Vector6 k1 = twistRate(v0, a);
    const Vector6 k2 = twistRate(v0 + 0.5 * h * k1, a);
    const Vector6 k3 = twistRate(v0 + 0.5 * h * k2, a);
    const Vector6 k4 = twistRate(v0 + h * k3, a);
    return v0 + h / 6. * (k1 + 2. * k2 + 2. * k3 + k4);
  }

  vpHomogeneousMatrix wMc;
  Vector6 v;
};

/*!
  An analytic camera motion with non-constant twist, to check the second-order model (16) without integration error:
  the origin follows p(t) = p0 + p1 t + p2 t^2 and the orientation is R(t) = R0 Rot(u1, th(t)) Rot(u2, ph(t)) with
  quadratic angles. Twist and classical acceleration at t are derived in closed form.
*/
struct AnalyticMotion {
  Eigen::Matrix3d R0;
  Eigen::Vector3d p0, p1, p2, u1, u2;
  double th1, th2, ph1, ph2;

  static AnalyticMotion random(Random &rng, const vpHomogeneousMatrix &wMc0)
  {
    AnalyticMotion m;
    m.R0 = rotationOf(wMc0);
    m.p0 = translationOf(wMc0);
    m.p1 = rng.vector(0.3);
    m.p2 = rng.vector(0.3);
    m.u1 = rng.unitVector();
    m.u2 = rng.unitVector();
    m.th1 = rng.uniform(-0.8, 0.8);
    m.th2 = rng.uniform(-0.8, 0.8);
    m.ph1 = rng.uniform(-0.8, 0.8);
    m.ph2 = rng.uniform(-0.8, 0.8);
    return m;
  }

  Eigen::Matrix3d R2(double t) const { return rotationAbout(u2, ph1 * t + ph2 * t * t); }
  Eigen::Matrix3d R(double t) const { return R0 * rotationAbout(u1, th1 * t + th2 * t * t) * R2(t); }

  vpHomogeneousMatrix wMc(double t) const { return makePose(R(t), p0 + p1 * t + p2 * t * t); }

  //! Body twist (v, w) in the camera frame.
  Vector6 twist(double t) const
  {
    const double thd = th1 + 2. * th2 * t, phd = ph1 + 2. * ph2 * t;
    Vector6 v;
    v.head<3>() = R(t).transpose() * (p1 + 2. * p2 * t);
    v.tail<3>() = R2(t).transpose() * u1 * thd + u2 * phd;
    return v;
  }

  //! Classical acceleration: origin acceleration and angular acceleration, in the camera frame.
  Vector6 acceleration(double t) const
  {
    const double thd = th1 + 2. * th2 * t, thdd = 2. * th2, phd = ph1 + 2. * ph2 * t, phdd = 2. * ph2;
    const Eigen::Vector3d r = R2(t).transpose() * u1;
    Vector6 a;
    a.head<3>() = R(t).transpose() * (2. * p2);
    a.tail<3>() = r * thdd - phd * u2.cross(r) * thd + u2 * phdd;
    return a;
  }
};

//! Closed-form solution of e_ddot + 2 l e_dot + l^2 e = 0 (critically damped, l = kd / 2).
inline double criticallyDamped(double e0, double e_dot0, double lambda, double t)
{
  return (e0 + (e_dot0 + lambda * e0) * t) * std::exp(-lambda * t);
}

//! Table I of the paper: initial and desired camera poses and the marker, in the robot base frame.
struct TableIScene {
  vpHomogeneousMatrix bMc0 = vpPaperScene::tableI_bMc0();
  vpHomogeneousMatrix bMcd = vpPaperScene::tableI_bMcd();
  vpHomogeneousMatrix bMo = vpPaperScene::tableI_bMo();
};

//! The paper's SO gains (section III): critically damped, kd^2 = 4 kp.
const double paperKp = 11.56;
const double paperKd = 6.8;

//! The paper's SO-PBVS task on \f${\bf L}_s^1\f$: translation cdMc and quaternion cdRc, \f${\bf s}^* = 0\f$, with the
//! gains \e kp and \e kd.
struct PaperPbvsTask {
  explicit PaperPbvsTask(double kp = paperKp, double kd = paperKd)
      : t(vpFeatureTranslationSecondOrder::cdMc), q(vpFeatureQuaternion::cdRc)
  {
    task.addFeature(t);
    task.addFeature(q);
    task.setGains(kp, kd);
  }
  PaperPbvsTask(const PaperPbvsTask &) = delete;
  PaperPbvsTask &operator=(const PaperPbvsTask &) = delete;
  //! Builds both features from the pose \f${^{c^*}}{\bf M}_c\f$.
  void buildFrom(const vpHomogeneousMatrix &cdMc)
  {
    t.buildFrom(cdMc);
    q.buildFrom(cdMc);
  }

  vpFeatureTranslationSecondOrder t;
  vpFeatureQuaternion q;
  vpServoSecondOrder task; // holds t and q
};

inline bool allFinite(const vpColVector &x)
{
  for (unsigned int i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      return false;
  return true;
}

inline bool contains(const std::string &haystack, const std::string &needle)
{
  return haystack.find(needle) != std::string::npos;
}
/*!
  Succeeds when f() throws exactly the type Exception with the given code, and its message contains every one of
  parts (the offending value, the size, the name of the parameter).
*/
template <typename Exception, typename F>
::testing::AssertionResult throwsWith(F &&f, int code, const std::vector<std::string> &parts)
{
  try {
    f();
  } catch (const Exception &e) {
    if (typeid(e) != typeid(Exception))
      return ::testing::AssertionFailure() << "threw the derived " << typeid(e).name() << ": " << e.what();
    if (e.getCode() != code)
      return ::testing::AssertionFailure() << "code " << e.getCode() << " instead of " << code << ": " << e.what();
    for (const std::string &p : parts)
      if (!contains(e.getStringMessage(), p))
        return ::testing::AssertionFailure() << "the message \"" << e.what() << "\" does not contain \"" << p << "\"";
    return ::testing::AssertionSuccess();
  } catch (const std::exception &e) {
    return ::testing::AssertionFailure() << "threw another type: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

//! throwsWith() with the parts listed in braces.
template <typename Exception, typename F>
::testing::AssertionResult throwsWith(F &&f, int code, std::initializer_list<std::string> parts)
{
  return throwsWith<Exception>(std::forward<F>(f), code, std::vector<std::string>(parts));
}
} // namespace sovs_test

#endif
