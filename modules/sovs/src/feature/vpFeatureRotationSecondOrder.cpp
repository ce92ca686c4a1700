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

// The rows of [0 Lw] that select keeps, into L: in place when it keeps all three, else through selectRows().
template <typename SelectRows>
void writeAngular(const Eigen::Matrix3d &Lw, bool all, vpBasicFeatureSecondOrder::InteractionBlock L,
                  SelectRows selectRows)
{
  if (all && L.rows() == 3) {
    L.topLeftCorner<3, 3>().setZero();
    L.topRightCorner<3, 3>() = Lw;
  } else
    selectRows(withZeroLinear(Lw), L);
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
  const bool all = keepsAll(select);
  const auto rows = [this, select](const Matrix36 &full, InteractionBlock out) { selectRows(full, select, out); };
  writeAngular(Lw, all, L, rows);
  writeAngular(Lw_dot, all, L_dot, rows);
}

void vpFeatureRotationSecondOrder::computeInteractionWithDesiredMotion(const Twist &v, const Twist &v_cd,
                                                                       unsigned int select, InteractionBlock L,
                                                                       InteractionBlock L_dot, InteractionBlock L_cd,
                                                                       InteractionBlock L_cd_dot) const
{
  Eigen::Matrix3d Lw, Lw_dot, Lw_cd, Lw_cd_dot;
  computeAngular(v.tail<3>(), v_cd.tail<3>(), Lw, Lw_dot, Lw_cd, Lw_cd_dot);
  const bool all = keepsAll(select);
  const auto rows = [this, select](const Matrix36 &full, InteractionBlock out) { selectRows(full, select, out); };
  writeAngular(Lw, all, L, rows);
  writeAngular(Lw_dot, all, L_dot, rows);
  writeAngular(Lw_cd, all, L_cd, rows);
  writeAngular(Lw_cd_dot, all, L_cd_dot, rows);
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
