// SPDX-License-Identifier: GPL-3.0-or-later
// SO-IBVS (section III-A-2) on four coplanar points with the three interaction matrix choices G1 (CURRENT),
// G2 (DESIRED) and G3 (MEAN), on a free-flying camera.
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/core/vpPoseVector.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
const double dt = 1e-3;  // control period (s)
const double side = 0.2; // marker side (m)

void project(const vpHomogeneousMatrix &cMo, vpFeaturePointSecondOrder p[4])
{
  const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int i = 0; i < 4; ++i) {
    vpColVector oP(4);
    oP[0] = 0.5 * side * corners[i][0];
    oP[1] = 0.5 * side * corners[i][1];
    oP[2] = 0.;
    oP[3] = 1.;
    const vpColVector cP = cMo * oP;
    p[i].buildFrom(cP[0] / cP[2], cP[1] / cP[2], cP[2]);
  }
}

struct Result {
  double converged_at = -1.; // first time |e| < 1e-4 (normalized image units, about 0.13 px at f = 1297 px)
  double initial_error = 0.;
  double final_error = 0.;
  double pose_error = 0.; // |log(cdMc)| at the end
  bool finite = true;
};

Result run(vpServo::vpServoIteractionMatrixType type, double duration)
{
  // Desired: facing the marker at 0.6 m. Start: 15 cm and about 17 deg away.
  const vpHomogeneousMatrix cdMo(0., 0., 0.6, 0., 0., 0.);
  const vpHomogeneousMatrix cdMc0(0.10, -0.08, -0.07, vpMath::rad(-10.), vpMath::rad(8.), vpMath::rad(12.));
  const vpHomogeneousMatrix wMo; // the marker is the world frame
  FreeFlyingCamera camera(wMo * cdMo.inverse() * cdMc0);

  vpFeaturePointSecondOrder p[4], p_star[4];
  project(cdMo, p_star);
  vpServoSecondOrder task;
  for (int i = 0; i < 4; ++i)
    task.addFeature(p[i], p_star[i]);
  task.setInteractionMatrixType(type);
  task.setGains(paperKp, paperKd);

  Result r;
  const unsigned int steps = static_cast<unsigned int>(duration / dt + 0.5);
  for (unsigned int k = 0; k <= steps; ++k) {
    project(camera.wMc.inverse() * wMo, p);
    const vpColVector a = task.computeControlLaw(toVisp(camera.v));
    r.finite = r.finite && allFinite(a);
    r.final_error = task.getError().frobeniusNorm();
    if (k == 0)
      r.initial_error = r.final_error;
    if (r.converged_at < 0. && r.final_error < 1e-4)
      r.converged_at = k * dt;
    camera.step(toEigen(a), dt, 4);
  }
  const vpHomogeneousMatrix cdMc = cdMo * wMo.inverse() * camera.wMc;
  r.pose_error = vpColVector(vpPoseVector(cdMc)).frobeniusNorm();
  return r;
}

void checkConvergence(const char *name, vpServo::vpServoIteractionMatrixType type)
{
  const Result r = run(type, 8.);
  std::printf("SO-IBVS %s: |e| < 1e-4 after %.3f s; |e(8 s)| = %.2e, pose error %.2e\n", name, r.converged_at,
              r.final_error, r.pose_error);
  EXPECT_TRUE(r.finite);
  EXPECT_GT(r.converged_at, 0.) << name << " never reached |e| < 1e-4";
  EXPECT_LT(r.final_error, 1e-6) << name;
  // Four coplanar points determine the pose: the camera reaches the desired pose, not only the image.
  EXPECT_LT(r.pose_error, 1e-5) << name;
}
} // namespace

// The substeps are 4 per period here (0.25 ms): the image-space PD only needs the pose to 1e-8, which the free-flyer
// integration gives with a wide margin.
TEST(ServoSecondOrderIbvs, CurrentG1Converges)
{
  checkConvergence("G1 (CURRENT)", vpServo::CURRENT);
}
TEST(ServoSecondOrderIbvs, DesiredG2Converges)
{
  checkConvergence("G2 (DESIRED)", vpServo::DESIRED);
}
TEST(ServoSecondOrderIbvs, MeanG3Converges)
{
  checkConvergence("G3 (MEAN)", vpServo::MEAN);
}

TEST(ServoSecondOrderIbvs, CurrentDecaysLikeThePdEnvelope)
{
  // With G1 the 8 errors are not independent (8 x 6 matrix): only L L^+ e is driven by the PD. A reachable error stays
  // on the 6-dimensional image of the poses, tangent to the range of L, so the part the PD does not see is second
  // order in the displacement and the norm decays at the critically damped rate: at 2 s the ideal value is
  // (1 + 6.8) exp(-6.8) = 0.87 % of |e(0)|, checked within 20 %.
  const Result r = run(vpServo::CURRENT, 2.);
  std::printf("SO-IBVS G1: |e(2 s)| / |e(0)| = %.3f %%\n", 100. * r.final_error / r.initial_error);
  const double ideal = (1. + 6.8) * std::exp(-6.8);
  EXPECT_NEAR(r.final_error / r.initial_error, ideal, 0.2 * ideal);
}
