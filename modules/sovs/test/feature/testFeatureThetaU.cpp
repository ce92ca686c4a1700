// SPDX-License-Identifier: GPL-3.0-or-later
// vpFeatureThetaUSecondOrder against ViSP's vpFeatureThetaU (the same s and L by an independent implementation), its
// accuracy next to a half turn, and the regularity of L over the whole range of rotations.
#include <cstdio>

#include <gtest/gtest.h>

#include <visp3/sovs/vpFeatureThetaUSecondOrder.h>
#include <visp3/visual_features/vpFeatureThetaU.h>

#include "../sovsTestSupport.h"

using namespace sovs_test;

namespace
{
// Angles in [0, 179.9] deg, the ends included.
std::vector<double> sampleAngles(Random &rng)
{
  std::vector<double> angles = {
      0., 1e-9, 1e-4, 0.0999, 0.1, 0.1001, vpMath::rad(90.), vpMath::rad(179.), vpMath::rad(179.9)};
  for (int k = 0; k < 200; ++k)
    angles.push_back(rng.uniform(0., vpMath::rad(179.9)));
  return angles;
}
} // namespace

// ViSP computes theta u from the skew part of R and L from sinc; both are exact formulas, evaluated differently, and
// agree to rounding (5e-15 measured). 1e-12 leaves room for ViSP's axis, whose error grows like eps / sin(theta) near
// pi (6e-14 at 179.9 deg); a wrong sign or coefficient in L is of the order of theta, far above it.
TEST(FeatureThetaU, SameValueAndInteractionAsViSP)
{
  Random rng(21);
  double worst_s = 0., worst_L = 0.;
  for (double angle : sampleAngles(rng)) {
    const vpHomogeneousMatrix cdMc = makePose(rotationAbout(rng.unitVector(), angle), rng.vector(1.));
    for (bool cdRc : {true, false}) {
      const vpHomogeneousMatrix M = cdRc ? cdMc : cdMc.inverse();
      vpFeatureThetaUSecondOrder tu(cdRc ? vpFeatureThetaUSecondOrder::cdRc : vpFeatureThetaUSecondOrder::cRcd);
      vpFeatureThetaU visp(cdRc ? vpFeatureThetaU::cdRc : vpFeatureThetaU::cRcd);
      tu.buildFrom(M);
      visp.buildFrom(M);
      EXPECT_NEAR(tu.getTheta(), angle, 1e-12);
      const double ds = (toEigenX(tu.get_s()) - toEigenX(visp.get_s())).cwiseAbs().maxCoeff();
      const double dL = (toEigen(tu.interaction()) - toEigen(visp.interaction())).cwiseAbs().maxCoeff();
      EXPECT_LT(ds, 1e-12) << "angle " << angle;
      EXPECT_LT(dL, 1e-12) << "angle " << angle;
      worst_s = std::max(worst_s, ds);
      worst_L = std::max(worst_L, dL);
    }
  }
  std::printf("theta-u against vpFeatureThetaU: max |s - s_visp| = %.2e, max |L - L_visp| = %.2e\n", worst_s, worst_L);
}

// Next to a half turn the rotation is rebuilt from s to rounding: s comes through the quaternion, not the skew part.
TEST(FeatureThetaU, AccurateNextToAHalfTurn)
{
  Random rng(22);
  double worst = 0.;
  for (int k = 0; k < 200; ++k) {
    const double angle = M_PI - rng.uniform(0., 1e-6);
    const Eigen::Matrix3d R = rotationAbout(rng.unitVector(), angle);
    vpFeatureThetaUSecondOrder tu;
    tu.buildFrom(makePose(R, Eigen::Vector3d::Zero()));
    const vpRotationMatrix R_back(vpThetaUVector(tu.get_TUx(), tu.get_TUy(), tu.get_TUz()));
    Eigen::Matrix3d Rb;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        Rb(i, j) = R_back[i][j];
    worst = std::max(worst, (Rb - R).cwiseAbs().maxCoeff());
    EXPECT_LE(tu.getTheta(), M_PI);
  }
  EXPECT_LT(worst, 1e-14);
  std::printf("within 1e-6 rad of pi: max |R(s) - R| = %.2e\n", worst);
}

// det L_w = 1 / sinc^2(theta / 2) and the singular values are 1 and (theta/2) / sin(theta/2) (twice): regular on
// [0, pi], condition number pi / 2 at the half turn, where the quaternion's B_1 is singular.
TEST(FeatureThetaU, RegularUpToTheHalfTurn)
{
  for (double deg : {0., 30., 90., 150., 170., 179., 179.9, 180.}) {
    const double theta = vpMath::rad(deg);
    vpFeatureThetaUSecondOrder tu;
    tu.buildFrom(vpThetaUVector(theta * 0.48, theta * -0.6, theta * 0.64));
    const Eigen::Matrix3d Lw = toEigen(tu.interaction()).rightCols<3>();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Lw);
    const double across = theta > 0. ? 0.5 * theta / std::sin(0.5 * theta) : 1.;
    EXPECT_NEAR(Lw.determinant(), across * across, 1e-12) << deg << " deg";
    EXPECT_NEAR(svd.singularValues()[0], across, 1e-12) << deg << " deg";
    EXPECT_NEAR(svd.singularValues()[2], 1., 1e-12) << deg << " deg";
  }
}

// A rotation vector beyond pi is the same rotation as one within: it is turned to theta <= pi.
TEST(FeatureThetaU, RotationVectorBeyondPiIsWrapped)
{
  vpFeatureThetaUSecondOrder tu;
  const double theta = vpMath::rad(300.);
  tu.buildFrom(vpThetaUVector(0., 0., theta));
  EXPECT_NEAR(tu.getTheta(), vpMath::rad(60.), 1e-12);
  EXPECT_NEAR(tu.get_TUz(), -vpMath::rad(60.), 1e-12);
  vpQuaternionVector q(0., 0., -std::sin(vpMath::rad(10.)), -std::cos(vpMath::rad(10.))); // w < 0
  tu.buildFrom(q);
  EXPECT_NEAR(tu.get_TUz(), vpMath::rad(20.), 1e-12);
}
