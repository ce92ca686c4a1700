// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <Eigen/Geometry>

#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/core/vpException.h>

#include "vpFeatureCheck.h"

using sovs_detail::skew;

vpFeatureTranslationSecondOrder::vpFeatureTranslationSecondOrder() : vpFeatureTranslationSecondOrder(cdMc) {}

vpFeatureTranslationSecondOrder::vpFeatureTranslationSecondOrder(vpFeatureTranslationRepresentationType r)
    : vpBasicFeatureSecondOrder(),
      translation(sovs_detail::checkedRepresentationType(
          r, sovs_detail::translationTypes, "vpFeatureTranslationSecondOrder::vpFeatureTranslationSecondOrder")),
      R{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}
{
  init();
}

void vpFeatureTranslationSecondOrder::init()
{
  resetComponents(3, 3);
}

void vpFeatureTranslationSecondOrder::setFeatureTranslationType(vpFeatureTranslationRepresentationType r)
{
  translation = sovs_detail::checkedRepresentationType(r, sovs_detail::translationTypes,
                                                       "vpFeatureTranslationSecondOrder::setFeatureTranslationType");
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::buildFrom(double tx, double ty, double tz,
                                                                            const double R_[3][3])
{
  sovs_detail::checkRotation(R_, "vpFeatureTranslationSecondOrder::buildFrom");
  set_t(tx, ty, tz);
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      R[i][j] = R_[i][j];
  return *this;
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::buildFrom(const vpHomogeneousMatrix &M)
{
  // Read the entries in place: getRotationMatrix() and getTranslationVector() would allocate.
  double Rm[3][3];
  sovs_detail::rotationEntries(M, Rm);
  return buildFrom(M[0][3], M[1][3], M[2][3], Rm);
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::buildFrom(const vpHomogeneousMatrix &wMc,
                                                                            const vpHomogeneousMatrix &wMcd,
                                                                            const vpHomogeneousMatrix &wMo,
                                                                            vpFeatureTranslationSecondOrder &t_star)
{
  const char *where = "vpFeatureTranslationSecondOrder::buildFrom";
  if (&t_star == this)
    throw vpException(vpException::badValue, "%s: t_star is the feature itself", where);
  if (t_star.translation != translation)
    throw vpException(vpException::badValue, "%s: t_star is of type %d, not %d", where,
                      static_cast<int>(t_star.translation), static_cast<int>(translation));
  // Built into copies, then assigned: a pose refused leaves both features as they were.
  vpFeatureTranslationSecondOrder t_new(translation), t_star_new(translation);
  if (translation == cMo) {
    t_new.buildFrom(wMc.inverse() * wMo);
    t_star_new.buildFrom(wMcd.inverse() * wMo);
  } else {
    t_new.buildFrom(translation == cdMc ? wMcd.inverse() * wMc : wMc.inverse() * wMcd);
    t_star_new.buildFrom(vpHomogeneousMatrix());
  }
  *this = t_new;
  t_star = t_star_new;
  return *this;
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::buildFrom(const vpTranslationVector &t,
                                                                            const vpRotationMatrix &R_)
{
  double Rm[3][3];
  sovs_detail::rotationEntries(R_, Rm);
  return buildFrom(t[0], t[1], t[2], Rm);
}

vpFeatureTranslationSecondOrder &vpFeatureTranslationSecondOrder::set_t(double tx, double ty, double tz)
{
  sovs_detail::checkFinite(tx, "vpFeatureTranslationSecondOrder::set_t", "tx");
  sovs_detail::checkFinite(ty, "vpFeatureTranslationSecondOrder::set_t", "ty");
  sovs_detail::checkFinite(tz, "vpFeatureTranslationSecondOrder::set_t", "tz");
  s[0] = tx;
  s[1] = ty;
  s[2] = tz;
  setFlags();
  return *this;
}

void vpFeatureTranslationSecondOrder::computeFull(const Twist &v, const Twist &v_cd, Matrix36 &Lf, Matrix36 &Lf_dot,
                                                  Matrix36 &Lf_cd, Matrix36 &Lf_cd_dot) const
{
  checkInitialized("vpFeatureTranslationSecondOrder::computeInteraction");
  const Eigen::Vector3d t(s[0], s[1], s[2]);
  const Eigen::Vector3d w = v.tail<3>(), w_cd = v_cd.tail<3>();
  Eigen::Matrix3d Rm;
  for (unsigned int i = 0; i < 3; ++i)
    for (unsigned int j = 0; j < 3; ++j)
      Rm(i, j) = R[i][j];

  // The translation column of the relative pose's rate (see the class documentation).
  if (translation == cdMc) {
    const Eigen::Vector3d t_dot = Rm * v.head<3>() - v_cd.head<3>() + t.cross(w_cd);
    Lf << Rm, Eigen::Matrix3d::Zero();
    Lf_dot << Rm * skew(w) - skew(w_cd) * Rm, Eigen::Matrix3d::Zero();
    Lf_cd << -Eigen::Matrix3d::Identity(), skew(t);
    Lf_cd_dot << Eigen::Matrix3d::Zero(), skew(t_dot);
  } else {
    // cMo and cMcd: a point fixed in the scene (cMo) or in c* (cMcd) seen from the camera.
    Eigen::Vector3d t_dot = -v.head<3>() + t.cross(w);
    if (translation == cMcd) {
      t_dot += Rm * v_cd.head<3>();
      Lf_cd << Rm, Eigen::Matrix3d::Zero();
      Lf_cd_dot << Rm * skew(w_cd) - skew(w) * Rm, Eigen::Matrix3d::Zero();
    } else {
      Lf_cd.setZero();
      Lf_cd_dot.setZero();
    }
    Lf << -Eigen::Matrix3d::Identity(), skew(t);
    Lf_dot << Eigen::Matrix3d::Zero(), skew(t_dot);
  }
  const char *where = "vpFeatureTranslationSecondOrder::computeInteraction";
  sovs_detail::checkFinite(Lf, where, "L", vpException::fatalError, {s[0], s[1], s[2]});
  sovs_detail::checkFinite(Lf_dot, where, "L_dot", vpException::fatalError, {s[0], s[1], s[2]});
  sovs_detail::checkFinite(Lf_cd_dot, where, "L_cd_dot", vpException::fatalError, {s[0], s[1], s[2]});
}

void vpFeatureTranslationSecondOrder::computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                                                         InteractionBlock L_dot) const
{
  Matrix36 Lf, Lf_dot, Lf_cd, Lf_cd_dot;
  computeFull(v, Twist::Zero(), Lf, Lf_dot, Lf_cd, Lf_cd_dot);
  selectRows(Lf, select, L);
  selectRows(Lf_dot, select, L_dot);
}

void vpFeatureTranslationSecondOrder::computeInteractionWithDesiredMotion(const Twist &v, const Twist &v_cd,
                                                                          unsigned int select, InteractionBlock L,
                                                                          InteractionBlock L_dot, InteractionBlock L_cd,
                                                                          InteractionBlock L_cd_dot) const
{
  Matrix36 Lf, Lf_dot, Lf_cd, Lf_cd_dot;
  computeFull(v, v_cd, Lf, Lf_dot, Lf_cd, Lf_cd_dot);
  selectRows(Lf, select, L);
  selectRows(Lf_dot, select, L_dot);
  selectRows(Lf_cd, select, L_cd);
  selectRows(Lf_cd_dot, select, L_cd_dot);
}

bool vpFeatureTranslationSecondOrder::hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const
{
  const vpFeatureTranslationSecondOrder *t = dynamic_cast<const vpFeatureTranslationSecondOrder *>(&other);
  return t != nullptr && t->translation == translation;
}

void vpFeatureTranslationSecondOrder::print(unsigned int select) const
{
  const char *types[3] = {"cdMc", "cMcd", "cMo"};
  std::cout << "Translation " << types[translation] << ":";
  const char *const names[3] = {"tx", "ty", "tz"};
  printSelected(select, names);
}

// vpServo::addFeature(s) duplicates s to stand for a zero desired feature: return the zero translation.
vpFeatureTranslationSecondOrder *vpFeatureTranslationSecondOrder::duplicate() const
{
  vpFeatureTranslationSecondOrder *t = new vpFeatureTranslationSecondOrder(translation);
  t->set_t(0., 0., 0.);
  return t;
}
