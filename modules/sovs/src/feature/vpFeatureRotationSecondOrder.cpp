// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/sovs/vpFeatureRotationSecondOrder.h>

#include "vpFeatureCheck.h"

namespace
{
typedef Eigen::Matrix<double, 3, 6> Matrix36;

// The full 3 x 6 matrix [0 Lw] of an angular block.
Matrix36 withZeroLinear(const Eigen::Matrix3d &Lw)
{
  Matrix36 out;
  out << Eigen::Matrix3d::Zero(), Lw;
  return out;
}

// The unit quaternion of the rotation block of a vpRotationMatrix or a vpHomogeneousMatrix, validated as a rotation.
template <typename Matrix>
void unitQuaternionOf(const Matrix &M, const char *where, double &w, double &x, double &y, double &z)
{
  double R[3][3];
  sovs_detail::rotationEntries(M, R);
  sovs_detail::checkRotation(R, where);
  sovs_detail::unitQuaternionOfRotation(R, w, x, y, z);
}
} // namespace

void vpFeatureRotationSecondOrder::computeInteraction(const Twist &v, unsigned int select, InteractionBlock L,
                                                      InteractionBlock L_dot) const
{
  Eigen::Matrix3d Lw, Lw_dot, Lw_cd, Lw_cd_dot;
  computeAngular(v.tail<3>(), Eigen::Vector3d::Zero(), Lw, Lw_dot, Lw_cd, Lw_cd_dot);
  selectRows(withZeroLinear(Lw), select, L);
  selectRows(withZeroLinear(Lw_dot), select, L_dot);
}

void vpFeatureRotationSecondOrder::computeInteractionWithDesiredMotion(const Twist &v, const Twist &v_cd,
                                                                       unsigned int select, InteractionBlock L,
                                                                       InteractionBlock L_dot, InteractionBlock L_cd,
                                                                       InteractionBlock L_cd_dot) const
{
  Eigen::Matrix3d Lw, Lw_dot, Lw_cd, Lw_cd_dot;
  computeAngular(v.tail<3>(), v_cd.tail<3>(), Lw, Lw_dot, Lw_cd, Lw_cd_dot);
  selectRows(withZeroLinear(Lw), select, L);
  selectRows(withZeroLinear(Lw_dot), select, L_dot);
  selectRows(withZeroLinear(Lw_cd), select, L_cd);
  selectRows(withZeroLinear(Lw_cd_dot), select, L_cd_dot);
}

void vpFeatureRotationSecondOrder::setFromRotation(const vpRotationMatrix &R)
{
  double w, x, y, z;
  unitQuaternionOf(R, build_name, w, x, y, z);
  setFromQuaternion(w, x, y, z);
}

void vpFeatureRotationSecondOrder::setFromRotation(const vpHomogeneousMatrix &M)
{
  double w, x, y, z;
  unitQuaternionOf(M, build_name, w, x, y, z);
  setFromQuaternion(w, x, y, z);
}
