// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/sovs/vpArmModel.h>
#include <visp3/sovs/vpEigenViSP.h>

void vpArmModel::update(const vpColVector &q, const vpColVector &dq)
{
  update(sovs::asEigen(q), sovs::asEigen(dq));
}

void vpArmModel::get_cJc(vpMatrix &cJc) const
{
  cJc = sovs::toVisp(get_cJc());
}

void vpArmModel::get_c_a_drift(vpColVector &a_drift) const
{
  a_drift = sovs::toVisp(get_c_a_drift());
}

void vpArmModel::get_M(vpMatrix &M) const
{
  M = sovs::toVisp(get_M());
}

void vpArmModel::get_h(vpColVector &h) const
{
  h = sovs::toVisp(get_h());
}

void vpArmModel::get_friction(vpColVector &friction) const
{
  friction = sovs::toVisp(get_friction());
}

void vpStoredArmModel::resizeResults(unsigned int nq)
{
  fMc.eye();
  cJc = Matrix6X::Zero(6, nq);
  c_a_drift.setZero();
  M = Eigen::MatrixXd::Zero(nq, nq);
  h = Eigen::VectorXd::Zero(nq);
  friction = Eigen::VectorXd::Zero(nq);
}
