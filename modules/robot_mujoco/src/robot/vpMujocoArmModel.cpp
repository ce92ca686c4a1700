// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpMujocoArmModel.cpp
  \brief vpArmModel of a serial arm read from an MJCF file.
*/
#include <visp3/robot_mujoco/vpMujocoArmModel.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <type_traits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <visp3/core/vpException.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpThetaUVector.h>

#include "vpArmChain.h"
#include "vpMujocoErrorHandler.h"

// The header stores MuJoCo's numbers in double matrices (mjtNum without the MuJoCo headers).
static_assert(std::is_same<mjtNum, double>::value, "sovs needs MuJoCo built with double precision");

namespace
{
const double inf = std::numeric_limits<double>::infinity();

template <typename Derived> void checkFinite(const char *where, const char *name, const Eigen::MatrixBase<Derived> &x)
{
  if (x.allFinite()) {
    return;
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x(i))) {
      std::ostringstream os;
      os << where << ": " << name << "[" << i << "] = " << x(i) << " is not finite";
      throw vpException(vpException::badValue, os.str());
    }
  }
}

void checkSize(const char *where, const char *name, Eigen::Index size, unsigned int expected)
{
  if (size != static_cast<Eigen::Index>(expected)) {
    std::ostringstream os;
    os << where << ": " << name << " has size " << size << ", the arm has " << expected << " joints";
    throw vpException(vpException::dimensionError, os.str());
  }
}

double wrapToPi(double x)
{
  return std::atan2(std::sin(x), std::cos(x));
}

// The com-based spatial acceleration of every body (mjData::cacc) at qacc = 0: the world's is -g, as MuJoCo seeds
// it, and each body adds cdof_dot qvel to its parent's. This is the forward pass of mj_rnePostConstraint without the
// interaction and contact forces that it also computes and the drift does not need.
void velocityProductAccelerations(const mjModel *m, mjData *d)
{
  mju_zero(d->cacc, 6);
  if (!(m->opt.disableflags & mjDSBL_GRAVITY)) {
    mju_scl3(d->cacc + 3, m->opt.gravity, -1);
  }
  mjtNum cacc[6];
  for (int b = 1; b < m->nbody; ++b) {
    const int adr = m->body_dofadr[b], ndof = m->body_dofnum[b];
    if (ndof == 1) {
      mju_scl(cacc, d->cdof_dot + 6 * adr, d->qvel[adr], 6);
    } else if (ndof == 0) {
      mju_zero(cacc, 6);
    } else {
      mju_mulMatTVec(cacc, d->cdof_dot + 6 * adr, d->qvel + adr, ndof, 6);
    }
    mju_add(d->cacc + 6 * b, cacc, d->cacc + 6 * m->body_parentid[b], 6);
  }
}

// Smallest singular value of a 6 x n Jacobian, from the eigenvalues of J J^T (fixed size).
// The id of the element \e name of the type \e type in the model of \e file; vpException::badValue naming \e where,
// the element (\e what) and the XML that would add it (\e open, the name, \e close) if there is none.
int elementId(const mjModel *m, mjtObj type, const std::string &name, const std::string &file, const char *where,
              const char *what, const char *open, const char *close)
{
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0)
    throw vpException(vpException::badValue, "%s: no %s \"%s\" in \"%s\": add %s%s%s to the file", where, what,
                      name.c_str(), file.c_str(), open, name.c_str(), close);
  return id;
}

double smallestSingularValue(const vpArmModel::Matrix6X &J)
{
  const Eigen::Matrix<double, 6, 6> A = J * J.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(A, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
}
} // namespace

vpMujocoArmModel::vpMujocoArmModel(const std::string &mjcf_file, const std::string &camera_site)
    : m(), d(), d_fk(), file(mjcf_file), n(0), site_id(-1)
{
  sovs_mujoco::installHandlers();
  m = sovs_mujoco::loadModel("vpMujocoArmModel", mjcf_file);
  site_id = mj_name2id(m.get(), mjOBJ_SITE, camera_site.c_str());
  if (site_id < 0) {
    throw vpException(vpException::badValue,
                      "vpMujocoArmModel: no site \"%s\" in \"%s\": name the site of the camera optical frame",
                      camera_site.c_str(), mjcf_file.c_str());
  }
  // One DoF per joint keeps q, dq and the columns of the Jacobian in the same order as the joints.
  joint_ids = sovs_mujoco::armJoints("vpMujocoArmModel", m.get(), site_id, mjcf_file);
  sovs_mujoco::checkActuators("vpMujocoArmModel", m.get(), joint_ids, mjcf_file);
  n = static_cast<unsigned int>(joint_ids.size());
  d = sovs_mujoco::makeData("vpMujocoArmModel", m.get());
  d_fk = sovs_mujoco::makeData("vpMujocoArmModel", m.get());

  const Eigen::Index ne = static_cast<Eigen::Index>(n);
  qpos_adr.resize(n);
  dof_adr.resize(n);
  q_min = Eigen::VectorXd::Constant(ne, -inf);
  q_max = Eigen::VectorXd::Constant(ne, inf);
  dq_max = Eigen::VectorXd::Constant(ne, inf);
  tau_max = Eigen::VectorXd::Constant(ne, inf);
  damping0.resize(ne);
  frictionloss0.resize(ne);
  for (unsigned int i = 0; i < n; ++i) {
    const int j = joint_ids[i];
    qpos_adr[i] = m->jnt_qposadr[j];
    dof_adr[i] = m->jnt_dofadr[j];
    if (m->jnt_limited[j]) {
      q_min(i) = m->jnt_range[2 * j];
      q_max(i) = m->jnt_range[2 * j + 1];
    }
    damping0(i) = m->dof_damping[dof_adr[i]];
    frictionloss0(i) = m->dof_frictionloss[dof_adr[i]];
  }
  const int vel_id = mj_name2id(m.get(), mjOBJ_NUMERIC, "sovs_velocity_limit");
  if (vel_id >= 0) {
    if (m->numeric_size[vel_id] != static_cast<int>(n)) {
      const int size = m->numeric_size[vel_id];
      throw vpException(vpException::dimensionError,
                        "vpMujocoArmModel: numeric sovs_velocity_limit of \"%s\" has %d values, the arm has %u joints",
                        mjcf_file.c_str(), size, n);
    }
    for (unsigned int i = 0; i < n; ++i) {
      dq_max(i) = m->numeric_data[m->numeric_adr[vel_id] + static_cast<int>(i)];
    }
  }
  tau_max = sovs_mujoco::torqueLimits(m.get(), joint_ids);
  body_mass0.assign(m->body_mass, m->body_mass + m->nbody);
  body_inertia0.assign(m->body_inertia, m->body_inertia + 3 * m->nbody);
  Fv = damping0;
  Fc = frictionloss0;

  resizeResults(n);
  M_rowmajor.setZero(m->nv, m->nv);
  jacp.setZero(3, m->nv);
  jacr.setZero(3, m->nv);
  update(Eigen::VectorXd::Zero(ne), Eigen::VectorXd::Zero(ne));
}

vpColVector vpMujocoArmModel::getKeyframe(const std::string &name) const
{
  const int k = elementId(m.get(), mjOBJ_KEY, name, file, "vpMujocoArmModel::getKeyframe", "keyframe",
                          "<keyframe><key name=\"", "\" qpos=\"...\"/></keyframe>");
  vpColVector q(n);
  for (unsigned int i = 0; i < n; ++i) {
    q[i] = m->key_qpos[k * m->nq + qpos_adr[i]];
  }
  return q;
}

vpColVector vpMujocoArmModel::getNumeric(const std::string &name) const
{
  const int id = elementId(m.get(), mjOBJ_NUMERIC, name, file, "vpMujocoArmModel::getNumeric", "custom numeric",
                           "<custom><numeric name=\"", "\" data=\"...\"/></custom>");
  vpColVector x(static_cast<unsigned int>(m->numeric_size[id]));
  for (unsigned int i = 0; i < x.size(); ++i) {
    x[i] = m->numeric_data[m->numeric_adr[id] + static_cast<int>(i)];
  }
  return x;
}

vpMujocoArmModel::~vpMujocoArmModel() = default;

std::string vpMujocoArmModel::getJointName(unsigned int i) const
{
  if (i >= n) {
    throw vpException(vpException::badValue, "vpMujocoArmModel::getJointName: joint index %u >= %u", i, n);
  }
  return sovs_mujoco::jointName(m.get(), joint_ids[i]);
}

void vpMujocoArmModel::checkState(const char *where, const ConstVectorRef &q, const ConstVectorRef &dq) const
{
  checkSize(where, "q", q.size(), n);
  checkSize(where, "dq", dq.size(), n);
  checkFinite(where, "q", q);
  checkFinite(where, "dq", dq);
}

void vpMujocoArmModel::update(const ConstVectorRef &q, const ConstVectorRef &dq)
{
  checkState("vpMujocoArmModel::update", q, dq);
  for (unsigned int i = 0; i < n; ++i) {
    d->qpos[qpos_adr[i]] = q(i);
    d->qvel[dof_adr[i]] = dq(i);
  }

  mj_kinematics(m.get(), d.get());
  mj_comPos(m.get(), d.get());
  mj_crb(m.get(), d.get());
  mj_comVel(m.get(), d.get());
  mj_rne(m.get(), d.get(), 0, d->qfrc_bias);
  velocityProductAccelerations(m.get(), d.get());

  mj_fullM(m.get(), M_rowmajor.data(), d->qM);
  mj_jacSite(m.get(), d.get(), jacp.data(), jacr.data(), site_id);
  mjtNum acc[6];
  mj_objectAcceleration(m.get(), d.get(), mjOBJ_SITE, site_id, acc, 1);

  const mjtNum *xpos = d->site_xpos + 3 * site_id;
  const mjtNum *xmat = d->site_xmat + 9 * site_id;
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> fRc(xmat);
  for (unsigned int r = 0; r < 3; ++r) {
    for (unsigned int c = 0; c < 3; ++c) {
      fMc[r][c] = fRc(r, c);
    }
    fMc[r][3] = xpos[r];
  }

  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> gravity(m->opt.gravity);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> acc_rot(acc), acc_lin(acc + 3);
  c_a_drift.head<3>().noalias() = fRc.transpose() * gravity;
  c_a_drift.head<3>() += acc_lin;
  c_a_drift.tail<3>() = acc_rot;

  for (unsigned int i = 0; i < n; ++i) {
    const int vi = dof_adr[i];
    cJc.block<3, 1>(0, i).noalias() = fRc.transpose() * jacp.col(vi);
    cJc.block<3, 1>(3, i).noalias() = fRc.transpose() * jacr.col(vi);
    h(i) = d->qfrc_bias[vi];
    for (unsigned int k = 0; k < n; ++k) {
      M(i, k) = M_rowmajor(vi, dof_adr[k]);
    }
    const double s = dq(i) > 0.0 ? 1.0 : (dq(i) < 0.0 ? -1.0 : 0.0);
    friction(i) = Fv(i) * dq(i) + Fc(i) * s;
  }
}

void vpMujocoArmModel::update(const vpColVector &q, const vpColVector &dq)
{
  checkSize("vpMujocoArmModel::update", "q", q.size(), n);
  checkSize("vpMujocoArmModel::update", "dq", dq.size(), n);
  update(Eigen::Map<const Eigen::VectorXd>(q.data, n), Eigen::Map<const Eigen::VectorXd>(dq.data, n));
}

void vpMujocoArmModel::evaluateKinematics(mjData *data, const ConstVectorRef &q, vpHomogeneousMatrix &pose, Matrix6X &J)
{
  for (unsigned int i = 0; i < n; ++i) {
    data->qpos[qpos_adr[i]] = q(i);
  }
  mj_kinematics(m.get(), data);
  mj_comPos(m.get(), data);
  const mjtNum *xpos = data->site_xpos + 3 * site_id;
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> fRc(data->site_xmat + 9 * site_id);
  for (unsigned int r = 0; r < 3; ++r) {
    for (unsigned int c = 0; c < 3; ++c) {
      pose[r][c] = fRc(r, c);
    }
    pose[r][3] = xpos[r];
  }
  mj_jacSite(m.get(), data, jacp.data(), jacr.data(), site_id);
  for (unsigned int i = 0; i < n; ++i) {
    J.block<3, 1>(0, i).noalias() = fRc.transpose() * jacp.col(dof_adr[i]);
    J.block<3, 1>(3, i).noalias() = fRc.transpose() * jacr.col(dof_adr[i]);
  }
}

vpHomogeneousMatrix vpMujocoArmModel::computeCameraPose(const ConstVectorRef &q, Matrix6X *cJc_out)
{
  checkSize("vpMujocoArmModel::computeCameraPose", "q", q.size(), n);
  checkFinite("vpMujocoArmModel::computeCameraPose", "q", q);
  vpHomogeneousMatrix pose;
  Matrix6X J(6, n);
  evaluateKinematics(d_fk.get(), q, pose, J);
  if (cJc_out) {
    *cJc_out = J;
  }
  return pose;
}

vpColVector vpMujocoArmModel::inverseKinematics(const vpHomogeneousMatrix &fMc_des, const vpColVector &q_guess,
                                                const IkParameters &params)
{
  const std::vector<vpColVector> solutions = inverseKinematicsSolutions(fMc_des, q_guess, params);
  size_t best = 0;
  double sigma_best = -1.0;
  Matrix6X J(6, static_cast<Eigen::Index>(n));
  for (size_t k = 0; k < solutions.size(); ++k) {
    computeCameraPose(Eigen::Map<const Eigen::VectorXd>(solutions[k].data, n), &J);
    const double sigma = smallestSingularValue(J);
    if (sigma > sigma_best) {
      sigma_best = sigma;
      best = k;
    }
  }
  return solutions[best];
}

std::vector<vpColVector> vpMujocoArmModel::inverseKinematicsSolutions(const vpHomogeneousMatrix &fMc_des,
                                                                      const vpColVector &q_guess,
                                                                      const IkParameters &params)
{
  const char *where = "vpMujocoArmModel::inverseKinematics";
  checkSize(where, "q_guess", q_guess.size(), n);
  const Eigen::Map<const Eigen::VectorXd> q_guess_e(q_guess.data, n);
  checkFinite(where, "q_guess", q_guess_e);
  for (unsigned int r = 0; r < 3; ++r) {
    for (unsigned int c = 0; c < 4; ++c) {
      if (!std::isfinite(fMc_des[r][c])) {
        throw vpException(vpException::badValue, "%s: fMc_des[%u][%u] = %g is not finite", where, r, c, fMc_des[r][c]);
      }
    }
  }

  std::mt19937 rng(params.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Index ne = static_cast<Eigen::Index>(n);
  Eigen::VectorXd q(ne), dq(ne);
  Matrix6X J(6, ne);
  vpHomogeneousMatrix pose;
  double best_t = inf, best_r = inf;
  std::vector<vpColVector> solutions;
  const size_t wanted = std::max(1u, params.candidates);

  for (unsigned int start = 0; start <= params.restarts && solutions.size() < wanted; ++start) {
    if (start == 0) {
      q = q_guess_e.cwiseMax(q_min).cwiseMin(q_max);
    } else {
      for (unsigned int i = 0; i < n; ++i) {
        const bool limited = std::isfinite(q_min(i)) && std::isfinite(q_max(i));
        q(i) = limited ? q_min(i) + unit(rng) * (q_max(i) - q_min(i)) : -M_PI + unit(rng) * 2.0 * M_PI;
      }
    }
    for (unsigned int it = 0; it <= params.max_iterations; ++it) {
      evaluateKinematics(d_fk.get(), q, pose, J);
      const vpHomogeneousMatrix cMcd = pose.inverse() * fMc_des;
      const vpColVector e_v = vpExponentialMap::inverse(cMcd);
      const double err_t = cMcd.getTranslationVector().frobeniusNorm();
      const double err_r = vpThetaUVector(cMcd.getRotationMatrix()).getTheta();
      if (err_t + err_r < best_t + best_r) {
        best_t = err_t;
        best_r = err_r;
      }
      if (err_t < params.tolerance_translation && err_r < params.tolerance_rotation) {
        vpColVector q_out(n);
        for (unsigned int i = 0; i < n; ++i) {
          const int j = joint_ids[i];
          const bool unlimited_hinge = m->jnt_type[j] == mjJNT_HINGE && !m->jnt_limited[j];
          q_out[i] = unlimited_hinge ? wrapToPi(q(i)) : q(i);
        }
        bool known = false;
        for (const vpColVector &other : solutions) {
          const Eigen::Map<const Eigen::VectorXd> a(other.data, ne), b(q_out.data, ne);
          known = known || (a - b).cwiseAbs().maxCoeff() < 1e-3;
        }
        if (!known) {
          solutions.push_back(q_out);
        }
        break;
      }
      if (it == params.max_iterations) {
        break;
      }
      const Eigen::Map<const Vector6> e(e_v.data);
      Eigen::Matrix<double, 6, 6> A = J * J.transpose();
      A.diagonal().array() += params.damping * params.damping * e.squaredNorm();
      dq.noalias() = J.transpose() * A.ldlt().solve(e);
      const double step = dq.cwiseAbs().maxCoeff();
      if (step > params.max_step) {
        dq *= params.max_step / step;
      }
      q = (q + dq).cwiseMax(q_min).cwiseMin(q_max);
    }
  }
  if (solutions.empty()) {
    throw vpException(vpException::fatalError,
                      "%s: pose not reached within %g m / %g rad after %u starts; best residual %g m, %g rad", where,
                      params.tolerance_translation, params.tolerance_rotation, params.restarts + 1, best_t, best_r);
  }
  return solutions;
}

void vpMujocoArmModel::checkBodyScale(const char *where, double scale) const
{
  if (!std::isfinite(scale) || scale <= 0.0) {
    throw vpException(vpException::badValue, "%s: mass scale %g must be finite and > 0", where, scale);
  }
}

void vpMujocoArmModel::setMassScale(double scale)
{
  checkBodyScale("vpMujocoArmModel::setMassScale", scale);
  for (int b = 0; b < m->nbody; ++b) {
    m->body_mass[b] = scale * body_mass0[b];
    for (int k = 0; k < 3; ++k) {
      m->body_inertia[3 * b + k] = scale * body_inertia0[3 * b + k];
    }
  }
}

void vpMujocoArmModel::setBodyMassScale(const std::string &body, double scale)
{
  checkBodyScale("vpMujocoArmModel::setBodyMassScale", scale);
  const int b = mj_name2id(m.get(), mjOBJ_BODY, body.c_str());
  if (b < 0) {
    throw vpException(vpException::badValue, "vpMujocoArmModel::setBodyMassScale: no body \"%s\"", body.c_str());
  }
  m->body_mass[b] = scale * body_mass0[b];
  for (int k = 0; k < 3; ++k) {
    m->body_inertia[3 * b + k] = scale * body_inertia0[3 * b + k];
  }
}

void vpMujocoArmModel::setFriction(const Eigen::VectorXd &Fv_, const Eigen::VectorXd &Fc_)
{
  const char *where = "vpMujocoArmModel::setFriction";
  checkSize(where, "Fv", Fv_.size(), n);
  checkSize(where, "Fc", Fc_.size(), n);
  checkFinite(where, "Fv", Fv_);
  checkFinite(where, "Fc", Fc_);
  for (unsigned int i = 0; i < n; ++i) {
    if (Fv_(i) < 0.0 || Fc_(i) < 0.0) {
      throw vpException(vpException::badValue, "%s: friction of joint %u must be >= 0, got Fv = %g, Fc = %g", where, i,
                        Fv_(i), Fc_(i));
    }
  }
  Fv = Fv_;
  Fc = Fc_;
}

void vpMujocoArmModel::setFrictionScale(double scale)
{
  if (!std::isfinite(scale) || scale < 0.0) {
    throw vpException(vpException::badValue, "vpMujocoArmModel::setFrictionScale: scale %g must be finite and >= 0",
                      scale);
  }
  Fv = scale * damping0;
  Fc = scale * frictionloss0;
}
