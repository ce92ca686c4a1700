#include <cmath>

#include <Eigen/Geometry>

#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/visual_features/vpFeatureException.h>

#include "vpFeatureCheck.h"

using sovs_detail::skew;

vpFeatureTranslationSecondOrder::vpFeatureTranslationSecondOrder()
    : vpBasicFeatureSecondOrder(), translation(cdMc), cdRc{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}
{
  init();
}

vpFeatureTranslationSecondOrder::vpFeatureTranslationSecondOrder(vpFeatureTranslationRepresentationType r)
    : vpBasicFeatureSecondOrder(), translation(r), cdRc{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}
{
  init();
}

void vpFeatureTranslationSecondOrder::init()
{
  dim_s = 3;
  nbParameters = 3;
  s.resize(dim_s, true);
  if (flags == nullptr)
    flags = new bool[nbParameters];
  for (unsigned int i = 0; i < nbParameters; ++i)
    flags[i] = false;
}

void vpFeatureTranslationSecondOrder::setFeatureTranslationType(vpFeatureTranslationRepresentationType r)
{
  translation = r;
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::buildFrom(double tx, double ty, double tz,
                                                                            const double R[3][3])
{
  sovs_detail::checkRotation(R, "vpFeatureTranslationSecondOrder");
  set_t(tx, ty, tz);
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      cdRc[i][j] = R[i][j];
  return *this;
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::buildFrom(const vpHomogeneousMatrix &M)
{
  // Read the entries in place: getRotationMatrix() and getTranslationVector() would allocate.
  double R[3][3];
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      R[i][j] = M[i][j];
  return buildFrom(M[0][3], M[1][3], M[2][3], R);
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::buildFrom(const vpTranslationVector &t,
                                                                            const vpRotationMatrix &R)
{
  double Rm[3][3];
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      Rm[i][j] = R[i][j];
  return buildFrom(t[0], t[1], t[2], Rm);
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::set_t(double tx, double ty, double tz)
{
  sovs_detail::checkFinite(tx, "vpFeatureTranslationSecondOrder", "tx");
  sovs_detail::checkFinite(ty, "vpFeatureTranslationSecondOrder", "ty");
  sovs_detail::checkFinite(tz, "vpFeatureTranslationSecondOrder", "tz");
  s[0] = tx;
  s[1] = ty;
  s[2] = tz;
  for (unsigned int i = 0; i < nbParameters; ++i)
    flags[i] = true;
  return *this;
}

void vpFeatureTranslationSecondOrder::computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                                                         InteractionBlock L_dot) const
{
  checkInitialized("vpFeatureTranslationSecondOrder");
  Eigen::Matrix<double, 3, 6> Lf, Lf_dot;
  const Eigen::Vector3d w = v.tail<3>();
  if (translation == cdMc) {
    Eigen::Matrix3d R;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        R(i, j) = cdRc[i][j];
    Lf << R, Eigen::Matrix3d::Zero();
    Lf_dot << R * skew(w), Eigen::Matrix3d::Zero();
  } else {
    // cMo and cMcd: the translation is a point fixed in the scene seen from the camera, s_dot = -v + [s]x w.
    const Eigen::Vector3d t(s[0], s[1], s[2]);
    const Eigen::Vector3d t_dot = -v.head<3>() + t.cross(w);
    Lf << -Eigen::Matrix3d::Identity(), skew(t);
    Lf_dot << Eigen::Matrix3d::Zero(), skew(t_dot);
  }
  Eigen::Index row = 0;
  for (unsigned int i = 0; i < 3; ++i) {
    if (!(FEATURE_LINE[i] & select))
      continue;
    L.row(row) = Lf.row(i);
    L_dot.row(row) = Lf_dot.row(i);
    ++row;
  }
}

void vpFeatureTranslationSecondOrder::print(unsigned int select) const
{
  const char *types[3] = {"cdMc", "cMcd", "cMo"};
  std::cout << "Translation " << types[translation] << ":";
  const char *names[3] = {"tx", "ty", "tz"};
  for (unsigned int i = 0; i < 3; ++i)
    if (FEATURE_LINE[i] & select)
      std::cout << "  " << names[i] << " = " << s[i];
  std::cout << std::endl;
}

// vpServo::addFeature(s) duplicates s to stand for a zero desired feature: return the zero translation.
vpFeatureTranslationSecondOrder *vpFeatureTranslationSecondOrder::duplicate() const
{
  vpFeatureTranslationSecondOrder *t = new vpFeatureTranslationSecondOrder(translation);
  t->set_t(0., 0., 0.);
  return t;
}

void vpFeatureTranslationSecondOrder::display(const vpCameraParameters &, const vpImage<unsigned char> &,
                                              const vpColor &, unsigned int) const
{
  // A 3D translation has no image-plane drawing, as for vpFeatureTranslation.
}

void vpFeatureTranslationSecondOrder::display(const vpCameraParameters &, const vpImage<vpRGBa> &, const vpColor &,
                                              unsigned int) const
{
}

unsigned int vpFeatureTranslationSecondOrder::selectTx()
{
  return FEATURE_LINE[0];
}
unsigned int vpFeatureTranslationSecondOrder::selectTy()
{
  return FEATURE_LINE[1];
}
unsigned int vpFeatureTranslationSecondOrder::selectTz()
{
  return FEATURE_LINE[2];
}
