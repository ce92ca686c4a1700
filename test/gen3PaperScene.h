// Shared by the torque-level Gen3 tests (testGen3SecondOrderPD, testGen3Soak): the paper's Table I scene and the
// plant settings of the study.
#ifndef gen3PaperScene_h
#define gen3PaperScene_h

#include <string>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpRzyxVector.h>

namespace gen3_paper
{
const std::string arm_file = std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml";
const char *const camera_site = "camera_color_optical";

// The paper's pose convention: (x, y, z) in m, R = Rz(tz) Ry(ty) Rx(tx), angles in degrees, in the base frame.
inline vpHomogeneousMatrix paperPose(double x, double y, double z, double tx, double ty, double tz)
{
  return vpHomogeneousMatrix(vpTranslationVector(x, y, z),
                             vpRotationMatrix(vpRzyxVector(vpMath::rad(tz), vpMath::rad(ty), vpMath::rad(tx))));
}

// Table I: the object, the camera start and the desired camera pose.
inline vpHomogeneousMatrix bMo()
{
  return paperPose(0., 0., 2.5, 180., 0., 0.);
}
inline vpHomogeneousMatrix bMc0()
{
  return paperPose(-0.406, 0.206, 0.700, -15., 0., -50.);
}
inline vpHomogeneousMatrix bMcd()
{
  return paperPose(0.106, 0.006, 1.000, 0., 15., 20.);
}

// Gen3 User Guide hard limits, 150 deg/s (joints 1-4) and 250 deg/s (joints 5-7): the URDF's nominal 80 / 70 deg/s
// would clip the Table I motion at the paper's gains (500-700 clamped steps, 14-25 % off the closed form), and the
// tests would measure the clamp, not the law.
inline vpColVector hardSpeedLimits()
{
  vpColVector dq_max(7);
  for (unsigned int i = 0; i < 7; ++i)
    dq_max[i] = vpMath::rad(i < 4 ? 150. : 250.);
  return dq_max;
}

// Near the Table I postures, so that the inverse kinematics lands on the branch of the study.
inline vpColVector ikGuess()
{
  const double q[7] = {0., 0.26, 3.14, -2.27, 0., 0.96, 1.57};
  vpColVector g(7);
  for (unsigned int i = 0; i < 7; ++i)
    g[i] = q[i];
  return g;
}
} // namespace gen3_paper

#endif
