// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpSimulatorMujocoArm.cpp
  \brief Simulated torque- or velocity-controlled arm stepped by MuJoCo.
*/
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <visp3/core/vpException.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpPoseVector.h>
#include <visp3/core/vpQuaternionVector.h>
#include <visp3/core/vpRxyzVector.h>

#include <visp3/sovs/vpEigenViSP.h>

#include "vpMujocoErrorHandler.h"

namespace
{
using sovs::toVisp;

// MuJoCo resets a simulation whose state holds a value it calls bad (mju_isBad: not finite or beyond mjMAXVAL); the
// plant checks the same bound first and throws instead.
const double bad_value = 1e10;
bool isBad(double x)
{
  return !std::isfinite(x) || std::abs(x) > bad_value;
}

// Physics steps in a sampling time T > 0 of physics step dt: a whole number, to a relative 1e-9 (what the rounding of
// T = k dt leaves), from 1 to vpSimulatorMujocoArm::max_sampling_steps.
unsigned long long samplingSteps(const char *where, double T, double dt, unsigned long long max_steps)
{
  const double ratio = T / dt;
  if (!(ratio <= static_cast<double>(max_steps)))
    throw vpException(vpException::badValue,
                      "%s: the sampling time T = %g s is %g physics steps of dt = %g s, more than the %llu that one "
                      "setVelocity() may advance",
                      where, T, ratio, dt, max_steps);
  const double steps = std::round(ratio);
  if (steps < 1.0 || std::abs(ratio - steps) > 1e-9 * steps)
    throw vpException(
        vpException::badValue,
        "%s: the sampling time T = %g s is not a whole multiple of the physics step dt = %g s (%.9g steps)", where, T,
        dt, ratio);
  return static_cast<unsigned long long>(steps);
}
} // namespace

vpSimulatorMujocoArm::vpSimulatorMujocoArm(const std::string &mjcf_file, const std::string &camera_site,
                                           const std::string &effector_site)
    : vpRobotSimulator(), model(mjcf_file, camera_site), m(nullptr), d(nullptr), n(model.nq()), qpos_adr(), dof_adr(),
      mode(TORQUE_CONTROL), friction_mode(FRICTION_EXPLICIT), kv(100.0), lambda_cam(1e-3), status()
{
  sovs_mujoco::installHandlers();
  char error[1024] = "";
  m = sovs_mujoco::loadXML(mjcf_file, error, sizeof(error));
  if (m == nullptr) {
    throw vpException(vpException::ioError, "vpSimulatorMujocoArm: cannot load MJCF file \"%s\": %s", mjcf_file.c_str(),
                      error);
  }
  // The plant enforces the joint ranges itself, exactly (see enforceMotionLimits()).
  m->opt.disableflags |= mjDSBL_LIMIT;
  d = mj_makeData(m);
  const Eigen::Index ne = static_cast<Eigen::Index>(n);
  for (unsigned int i = 0; i < n; ++i) {
    qpos_adr.push_back(m->jnt_qposadr[i]);
    dof_adr.push_back(m->jnt_dofadr[i]);
  }
  q = Eigen::VectorXd::Zero(ne);
  dq = Eigen::VectorXd::Zero(ne);
  tau_cmd = Eigen::VectorXd::Zero(ne);
  tau_applied = Eigen::VectorXd::Zero(ne);
  tau_stop = Eigen::VectorXd::Zero(ne);
  dq_des = Eigen::VectorXd::Zero(ne);
  dq_ref = Eigen::VectorXd::Zero(ne);
  v_cam_des.setZero();
  Fv = model.getViscousFriction();
  Fc = model.getCoulombFriction();
  tau_max = model.getTorqueLimits();
  dq_max = model.getVelocityLimits();
  q_min = model.getJointLowerLimits();
  q_max = model.getJointUpperLimits();
  if (n > static_cast<unsigned int>(max_joints)) {
    const unsigned int joints = n;
    mj_deleteData(d);
    mj_deleteModel(m);
    throw vpException(vpException::dimensionError,
                      "vpSimulatorMujocoArm: the arm has %u joints, at most %u are supported", joints, max_joints);
  }
  v_next = v_new = v_lo = v_hi = qacc = q_before = ddq_loop = tau_loop = lambda_stop = unit_force =
      Eigen::VectorXd::Zero(ne);
  force_nv = response_nv = Eigen::VectorXd::Zero(m->nv);
  M_full = A_damped = W = SmallMatrix::Zero(ne, ne);
  M_rowmajor.setZero(m->nv, m->nv);
  bound.assign(n, 0);
  active.assign(n, 0);
  W_known.assign(n, false);
  resetLimitStatus();
  applyFrictionMode();
  mj_forward(m, d);

  // vpRobot: no Cartesian saturation unless asked for, no sampling-time stepping unless asked for, the joint ranges.
  delta_t_ = 0.0;
  nDof = static_cast<int>(n);
  maxTranslationVelocity = std::numeric_limits<double>::infinity();
  maxRotationVelocity = std::numeric_limits<double>::infinity();
  verbose_ = false;
  if (!effector_site.empty()) {
    const int e = mj_name2id(m, mjOBJ_SITE, effector_site.c_str());
    const int c = model.getCameraSiteId();
    if (e < 0 || m->site_bodyid[e] != m->site_bodyid[c]) {
      const std::string what = e < 0 ? "does not exist" : "is not on the camera's body";
      mj_deleteData(d);
      mj_deleteModel(m);
      throw vpException(vpException::badValue, "vpSimulatorMujocoArm: the effector site \"%s\" %s",
                        effector_site.c_str(), what.c_str());
    }
    auto sitePose = [&](int id) {
      const double *p = m->site_pos + 3 * id, *qt = m->site_quat + 4 * id;
      return vpHomogeneousMatrix(vpTranslationVector(p[0], p[1], p[2]),
                                 vpRotationMatrix(vpQuaternionVector(qt[1], qt[2], qt[3], qt[0])));
    };
    eMc = sitePose(e).inverse() * sitePose(c);
  }
  cVe_.buildFrom(eMc.inverse());
  eVc_.buildFrom(eMc);
  q_last_displacement = getJointPositions();
  fMc_last_displacement = get_fMc();
}

vpSimulatorMujocoArm::~vpSimulatorMujocoArm()
{
  mj_deleteData(d);
  mj_deleteModel(m);
}

void vpSimulatorMujocoArm::checkVector(const char *where, const char *name, const vpColVector &x,
                                       unsigned int size) const
{
  if (x.size() != size) {
    throw vpException(vpException::dimensionError, "vpSimulatorMujocoArm::%s: %s has size %u, expected %u", where, name,
                      x.size(), size);
  }
  for (unsigned int i = 0; i < size; ++i) {
    if (!std::isfinite(x[i])) {
      throw vpException(vpException::badValue, "vpSimulatorMujocoArm::%s: %s[%u] = %g is not finite", where, name, i,
                        x[i]);
    }
  }
}

void vpSimulatorMujocoArm::applyFrictionMode()
{
  // In explicit mode MuJoCo's own damping and frictionloss are switched off so that friction is counted once.
  const bool native = friction_mode == FRICTION_MUJOCO;
  for (unsigned int i = 0; i < n; ++i) {
    m->dof_damping[dof_adr[i]] = native ? Fv(i) : 0.0;
    m->dof_frictionloss[dof_adr[i]] = native ? Fc(i) : 0.0;
  }
  // The passive forces and the frictionloss constraints of the current state change with them.
  mj_step1(m, d);
}

void vpSimulatorMujocoArm::readState()
{
  for (unsigned int i = 0; i < n; ++i) {
    q(i) = d->qpos[qpos_adr[i]];
    dq(i) = d->qvel[dof_adr[i]];
  }
}

void vpSimulatorMujocoArm::setTimeStep(double dt)
{
  if (!std::isfinite(dt) || dt <= 0.0) {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::setTimeStep: dt = %g s must be finite and > 0", dt);
  }
  if (kv * dt >= 1.0) {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setTimeStep: dt = %g s with the velocity-loop gain kv = %g 1/s gives "
                      "kv dt = %g >= 1, the discrete loop would oscillate",
                      dt, kv, kv * dt);
  }
  const unsigned long long steps =
      delta_t_ > 0.0 ? samplingSteps("vpSimulatorMujocoArm::setTimeStep", delta_t_, dt, max_sampling_steps) : 0;
  m->opt.timestep = dt;
  sampling_steps = steps;
  // The constraints' impedance depends on the time step.
  mj_step1(m, d);
}

void vpSimulatorMujocoArm::setState(const vpColVector &q_, const vpColVector &dq_)
{
  checkVector("setState", "q", q_, n);
  checkVector("setState", "dq", dq_, n);
  for (unsigned int i = 0; i < n; ++i) {
    if (q_[i] < q_min(i) || q_[i] > q_max(i)) {
      throw vpException(vpException::badValue,
                        "vpSimulatorMujocoArm::setState: q[%u] = %g rad is outside the range [%g, %g] of joint %u", i,
                        q_[i], q_min(i), q_max(i), i + 1);
    }
  }
  mj_resetData(m, d);
  for (unsigned int i = 0; i < n; ++i) {
    d->qpos[qpos_adr[i]] = q_[i];
    d->qvel[dof_adr[i]] = dq_[i];
  }
  mj_forward(m, d);
  readState();
  mode = TORQUE_CONTROL;
  tau_cmd.setZero();
  tau_applied.setZero();
  tau_stop.setZero();
}

void vpSimulatorMujocoArm::setJointPositions(const vpColVector &q_)
{
  setState(q_, vpColVector(n, 0.0));
}

void vpSimulatorMujocoArm::setJointVelocities(const vpColVector &dq_)
{
  checkVector("setJointVelocities", "dq", dq_, n);
  for (unsigned int i = 0; i < n; ++i) {
    d->qvel[dof_adr[i]] = dq_[i];
  }
  mj_forward(m, d);
  readState();
}

vpColVector vpSimulatorMujocoArm::getJointPositions() const
{
  return toVisp(q);
}

vpColVector vpSimulatorMujocoArm::getJointVelocities() const
{
  return toVisp(dq);
}

vpColVector vpSimulatorMujocoArm::getJointAccelerations() const
{
  vpColVector out(n);
  for (unsigned int i = 0; i < n; ++i) {
    out[i] = d->qacc[dof_adr[i]];
  }
  return out;
}

vpColVector vpSimulatorMujocoArm::getAppliedTorques() const
{
  return toVisp(tau_applied);
}

vpColVector vpSimulatorMujocoArm::getLimitTorques() const
{
  return toVisp(tau_stop);
}

vpHomogeneousMatrix vpSimulatorMujocoArm::get_fMc() const
{
  const int c = model.getCameraSiteId();
  const mjtNum *xpos = d->site_xpos + 3 * c, *xmat = d->site_xmat + 9 * c;
  vpHomogeneousMatrix fMc;
  for (unsigned int r = 0; r < 3; ++r) {
    for (unsigned int k = 0; k < 3; ++k) {
      fMc[r][k] = xmat[3 * r + k];
    }
    fMc[r][3] = xpos[r];
  }
  return fMc;
}

vpColVector vpSimulatorMujocoArm::getCameraVelocity()
{
  vpArmModel::Matrix6X cJc(6, n);
  model.computeCameraPose(q, &cJc);
  vpColVector v(6);
  Eigen::Map<vpArmModel::Vector6>(v.data) = cJc * dq;
  return v;
}

void vpSimulatorMujocoArm::setTorque(const vpColVector &tau)
{
  checkVector("setTorque", "tau", tau, n);
  tau_cmd = Eigen::Map<const Eigen::VectorXd>(tau.data, n);
  mode = TORQUE_CONTROL;
  if (getRobotState() != vpRobot::STATE_FORCE_TORQUE_CONTROL) {
    vpRobot::setRobotState(vpRobot::STATE_FORCE_TORQUE_CONTROL);
  }
}

void vpSimulatorMujocoArm::setVelocity(const vpRobot::vpControlFrameType frame, const vpColVector &vel)
{
  if (frame == vpRobot::JOINT_STATE) {
    checkVector("setVelocity", "joint velocity", vel, n);
    dq_des = Eigen::Map<const Eigen::VectorXd>(vel.data, n);
    mode = JOINT_VELOCITY_CONTROL;
  } else if (frame == vpRobot::CAMERA_FRAME || frame == vpRobot::END_EFFECTOR_FRAME ||
             frame == vpRobot::REFERENCE_FRAME) {
    checkVector("setVelocity", "twist", vel, 6);
    vpColVector v_c = vel;
    if (frame == vpRobot::END_EFFECTOR_FRAME) {
      v_c = cVe_ * vel;
    } else if (frame == vpRobot::REFERENCE_FRAME) {
      // The camera twist expressed in the base frame, about the camera origin: rotate it into the camera frame.
      const vpRotationMatrix cRf = get_fMc().getRotationMatrix().inverse();
      v_c = vpVelocityTwistMatrix(vpTranslationVector(), cRf) * vel;
    }
    vpColVector v_max(6);
    for (unsigned int i = 0; i < 3; ++i) {
      v_max[i] = getMaxTranslationVelocity();
      v_max[i + 3] = getMaxRotationVelocity();
    }
    if (std::isfinite(getMaxTranslationVelocity()) || std::isfinite(getMaxRotationVelocity())) {
      v_c = vpRobot::saturateVelocities(v_c, v_max, verbose_);
    }
    v_cam_des = Eigen::Map<const vpArmModel::Vector6>(v_c.data);
    mode = CAMERA_VELOCITY_CONTROL;
  } else {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setVelocity: frame %d not supported, use vpRobot::JOINT_STATE (%d), "
                      "CAMERA_FRAME (%d), END_EFFECTOR_FRAME (%d) or REFERENCE_FRAME (%d)",
                      static_cast<int>(frame), static_cast<int>(vpRobot::JOINT_STATE),
                      static_cast<int>(vpRobot::CAMERA_FRAME), static_cast<int>(vpRobot::END_EFFECTOR_FRAME),
                      static_cast<int>(vpRobot::REFERENCE_FRAME));
  }
  if (getRobotState() != vpRobot::STATE_VELOCITY_CONTROL) {
    vpRobot::setRobotState(vpRobot::STATE_VELOCITY_CONTROL);
  }
  setRobotFrame(frame);
  if (sampling_steps > 0) {
    step(static_cast<unsigned int>(sampling_steps));
  }
}

void vpSimulatorMujocoArm::getVelocity(const vpRobot::vpControlFrameType frame, vpColVector &vel)
{
  if (frame == vpRobot::JOINT_STATE) {
    vel = getJointVelocities();
    return;
  }
  const vpColVector v_c = getCameraVelocity();
  if (frame == vpRobot::CAMERA_FRAME) {
    vel = v_c;
  } else if (frame == vpRobot::END_EFFECTOR_FRAME) {
    vel = eVc_ * v_c;
  } else if (frame == vpRobot::REFERENCE_FRAME) {
    vel = vpVelocityTwistMatrix(vpTranslationVector(), get_fMc().getRotationMatrix()) * v_c;
  } else {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::getVelocity: frame %d not supported",
                      static_cast<int>(frame));
  }
}

vpColVector vpSimulatorMujocoArm::getVelocity(const vpRobot::vpControlFrameType frame)
{
  vpColVector vel;
  getVelocity(frame, vel);
  return vel;
}

vpColVector vpSimulatorMujocoArm::vectorFromPose(const vpHomogeneousMatrix &M) const
{
  const vpRxyzVector r(M.getRotationMatrix());
  vpColVector p(6);
  for (unsigned int i = 0; i < 3; ++i) {
    p[i] = M[i][3];
    p[i + 3] = r[i];
  }
  return p;
}

vpHomogeneousMatrix vpSimulatorMujocoArm::poseFromVector(const vpColVector &p) const
{
  checkVector("setPosition", "pose", p, 6);
  return vpHomogeneousMatrix(vpTranslationVector(p[0], p[1], p[2]), vpRotationMatrix(vpRxyzVector(p[3], p[4], p[5])));
}

void vpSimulatorMujocoArm::getPosition(const vpRobot::vpControlFrameType frame, vpColVector &position)
{
  if (frame == vpRobot::JOINT_STATE) {
    position = getJointPositions();
  } else if (frame == vpRobot::CAMERA_FRAME || frame == vpRobot::REFERENCE_FRAME) {
    position = vectorFromPose(get_fMc());
  } else if (frame == vpRobot::END_EFFECTOR_FRAME) {
    position = vectorFromPose(get_fMc() * eMc.inverse());
  } else {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::getPosition: frame %d not supported",
                      static_cast<int>(frame));
  }
}

void vpSimulatorMujocoArm::setPosition(const vpRobot::vpControlFrameType frame, const vpColVector &position)
{
  if (frame == vpRobot::JOINT_STATE) {
    setJointPositions(position);
  } else if (frame == vpRobot::CAMERA_FRAME || frame == vpRobot::REFERENCE_FRAME) {
    setCameraPose(poseFromVector(position), getJointPositions());
  } else if (frame == vpRobot::END_EFFECTOR_FRAME) {
    setCameraPose(poseFromVector(position) * eMc, getJointPositions());
  } else {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::setPosition: frame %d not supported",
                      static_cast<int>(frame));
  }
}

void vpSimulatorMujocoArm::getDisplacement(const vpRobot::vpControlFrameType frame, vpColVector &displacement)
{
  const vpColVector q_now = getJointPositions();
  const vpHomogeneousMatrix fMc_now = get_fMc();
  if (frame == vpRobot::JOINT_STATE) {
    displacement = q_now - q_last_displacement;
  } else if (frame == vpRobot::CAMERA_FRAME) {
    displacement = vpColVector(vpPoseVector(fMc_last_displacement.inverse() * fMc_now));
  } else if (frame == vpRobot::END_EFFECTOR_FRAME) {
    displacement = vpColVector(vpPoseVector(eMc * fMc_last_displacement.inverse() * fMc_now * eMc.inverse()));
  } else {
    throw vpException(vpException::badValue, "vpSimulatorMujocoArm::getDisplacement: frame %d not supported",
                      static_cast<int>(frame));
  }
  q_last_displacement = q_now;
  fMc_last_displacement = fMc_now;
}

void vpSimulatorMujocoArm::get_eJe(vpMatrix &eJe_out)
{
  vpArmModel::Matrix6X cJc(6, n);
  model.computeCameraPose(q, &cJc);
  vpMatrix cJc_v(6, n);
  for (unsigned int r = 0; r < 6; ++r) {
    for (unsigned int c = 0; c < n; ++c) {
      cJc_v[r][c] = cJc(r, c);
    }
  }
  eJe_out = eVc_ * cJc_v;
}

void vpSimulatorMujocoArm::get_fJe(vpMatrix &fJe_out)
{
  vpMatrix eJe_v;
  get_eJe(eJe_v);
  const vpRotationMatrix fRe = (get_fMc() * eMc.inverse()).getRotationMatrix();
  fJe_out = vpVelocityTwistMatrix(vpTranslationVector(), fRe) * eJe_v;
}

void vpSimulatorMujocoArm::get_cVe(vpVelocityTwistMatrix &cVe_out) const
{
  cVe_out = cVe_;
}

void vpSimulatorMujocoArm::setSamplingTime(const double &T)
{
  const char *where = "vpSimulatorMujocoArm::setSamplingTime";
  if (!std::isfinite(T) || T < 0.0) {
    throw vpException(vpException::badValue, "%s: T = %g s must be finite and >= 0", where, T);
  }
  const unsigned long long steps = T > 0.0 ? samplingSteps(where, T, m->opt.timestep, max_sampling_steps) : 0;
  delta_t_ = T;
  sampling_steps = steps;
}

vpRobot::vpRobotStateType vpSimulatorMujocoArm::setRobotState(const vpRobot::vpRobotStateType state)
{
  const vpRobot::vpRobotStateType now = getRobotState();
  switch (state) {
  case vpRobot::STATE_STOP:
  case vpRobot::STATE_POSITION_CONTROL:
    // Both hold the arm where it is: the velocity loop with a zero joint velocity command.
    dq_des.setZero();
    mode = JOINT_VELOCITY_CONTROL;
    break;
  case vpRobot::STATE_VELOCITY_CONTROL:
    if (now != vpRobot::STATE_VELOCITY_CONTROL) {
      // Entered from another state, the velocity loop holds the arm until the first setVelocity().
      dq_des.setZero();
      mode = JOINT_VELOCITY_CONTROL;
    }
    break;
  case vpRobot::STATE_FORCE_TORQUE_CONTROL:
    if (now != vpRobot::STATE_FORCE_TORQUE_CONTROL) {
      throw vpException(vpException::badValue,
                        "vpSimulatorMujocoArm::setRobotState: STATE_FORCE_TORQUE_CONTROL (%d) is entered by "
                        "setTorque(), which gives the torque",
                        static_cast<int>(state));
    }
    break;
  default:
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setRobotState: state %d is not supported, use STATE_STOP (%d), "
                      "STATE_POSITION_CONTROL (%d), STATE_VELOCITY_CONTROL (%d), or setTorque()",
                      static_cast<int>(state), static_cast<int>(vpRobot::STATE_STOP),
                      static_cast<int>(vpRobot::STATE_POSITION_CONTROL),
                      static_cast<int>(vpRobot::STATE_VELOCITY_CONTROL));
  }
  return vpRobot::setRobotState(state);
}

void vpSimulatorMujocoArm::computeVelocityLoopTorque()
{
  model.update(q, dq);
  if (mode == JOINT_VELOCITY_CONTROL) {
    dq_ref = dq_des;
  } else {
    const vpArmModel::Matrix6X &cJc = model.get_cJc();
    Eigen::Matrix<double, 6, 6> A = cJc * cJc.transpose();
    A.diagonal().array() += lambda_cam * lambda_cam;
    dq_ref.noalias() = cJc.transpose() * A.ldlt().solve(v_cam_des);
  }
  // A uniform scale keeps the commanded direction (the camera path) while respecting every speed limit.
  double scale = 1.0;
  for (unsigned int i = 0; i < n; ++i) {
    const double ratio = std::abs(dq_ref(i)) / dq_max(i);
    if (ratio > 1.0) {
      status.max_velocity_excess(i) = std::max(status.max_velocity_excess(i), std::abs(dq_ref(i)) - dq_max(i));
      scale = std::min(scale, 1.0 / ratio);
    }
  }
  if (scale < 1.0) {
    status.velocity_active = true;
    dq_ref *= scale;
  }
  // tau = alpha M kv (dq_ref - dq) + h + friction, with the largest alpha in [0, 1] that keeps every torque within
  // its limit: the saturated drive accelerates every joint towards its command, more slowly.
  ddq_loop.noalias() = kv * (dq_ref - dq);
  tau_loop.noalias() = model.get_M() * ddq_loop;
  tau_cmd = model.get_h() + model.get_friction();
  double alpha = 1.0;
  for (unsigned int i = 0; i < n; ++i) {
    if (tau_loop(i) > 0.0) {
      alpha = std::min(alpha, (tau_max(i) - tau_cmd(i)) / tau_loop(i));
    } else if (tau_loop(i) < 0.0) {
      alpha = std::min(alpha, (-tau_max(i) - tau_cmd(i)) / tau_loop(i));
    }
  }
  alpha = std::max(alpha, 0.0);
  if (alpha < 1.0) {
    status.torque_active = true;
  }
  tau_cmd.noalias() += alpha * tau_loop;
}

void vpSimulatorMujocoArm::checkState(const char *quantity, const mjtNum *x, const std::vector<int> &adr) const
{
  for (unsigned int i = 0; i < n; ++i) {
    if (isBad(x[adr[i]])) {
      std::ostringstream os;
      os << "vpSimulatorMujocoArm::step: unstable simulation at t = " << d->time << " s: joint " << i + 1 << " "
         << quantity << " = " << x[adr[i]] << " (not finite or beyond " << bad_value << ")";
      throw vpException(vpException::fatalError, os.str());
    }
  }
}

void vpSimulatorMujocoArm::factorizeResponse()
{
  // With joint damping (FRICTION_MUJOCO) MuJoCo integrates the damping implicitly, so the end-of-step velocity
  // responds through (M + dt D); otherwise through M, whose factor mj_step1 has already computed.
  implicit_damping = friction_mode == FRICTION_MUJOCO && Fv.maxCoeff() > 0.0;
  if (implicit_damping) {
    mj_fullM(m, M_rowmajor.data(), d->qM);
    for (unsigned int i = 0; i < n; ++i) {
      for (unsigned int k = 0; k < n; ++k) {
        M_full(i, k) = M_rowmajor(dof_adr[i], dof_adr[k]);
      }
    }
    A_damped = M_full;
    A_damped.diagonal() += m->opt.timestep * Fv;
    A_ldlt.compute(A_damped);
  }
  W_known.assign(n, false);
}

void vpSimulatorMujocoArm::predictVelocity()
{
  // Semi-implicit Euler ends the step with v+ = v + dt qacc, or v + dt (M + dt D)^-1 M qacc with implicit damping.
  const double dt = m->opt.timestep;
  for (unsigned int i = 0; i < n; ++i) {
    qacc(i) = d->qacc[dof_adr[i]];
  }
  if (implicit_damping) {
    v_next = dq + dt * A_ldlt.solve(M_full * qacc);
  } else {
    v_next = dq + dt * qacc;
  }
}

void vpSimulatorMujocoArm::responseColumn(unsigned int j)
{
  // W(:, j) = dt A^-1 e_j: the change of the end-of-step velocities per unit generalized force on joint j.
  if (W_known[j]) {
    return;
  }
  const double dt = m->opt.timestep;
  if (implicit_damping) {
    unit_force.setZero();
    unit_force(j) = 1.0;
    W.col(j) = dt * A_ldlt.solve(unit_force);
  } else {
    mju_zero(force_nv.data(), m->nv);
    force_nv(dof_adr[j]) = 1.0;
    mj_solveM(m, d, response_nv.data(), force_nv.data(), 1);
    for (unsigned int i = 0; i < n; ++i) {
      W(i, j) = dt * response_nv(dof_adr[i]);
    }
  }
  W_known[j] = true;
}

void vpSimulatorMujocoArm::enforceMotionLimits()
{
  const double dt = m->opt.timestep;
  for (unsigned int i = 0; i < n; ++i) {
    v_hi(i) = std::min(dq_max(i), (q_max(i) - q(i)) / dt);
    v_lo(i) = std::max(-dq_max(i), (q_min(i) - q(i)) / dt);
  }
  tau_stop.setZero();
  factorizeResponse();
  // One round is exact when the dynamics are linear in the applied force (FRICTION_EXPLICIT); MuJoCo's frictionloss
  // constraint makes the response only nearly linear, hence up to three rounds in FRICTION_MUJOCO.
  const int rounds = friction_mode == FRICTION_MUJOCO ? 3 : 1;
  for (int round = 0; round < rounds; ++round) {
    predictVelocity();
    bool violated = false;
    for (unsigned int i = 0; i < n; ++i) {
      if (round == 0) {
        status.peak_velocity_ratio(i) = std::max(status.peak_velocity_ratio(i), std::abs(v_next(i)) / dq_max(i));
      }
      violated = violated || v_next(i) > v_hi(i) || v_next(i) < v_lo(i);
    }
    if (!violated) {
      return;
    }
    if (round == 0) {
      for (unsigned int i = 0; i < n; ++i) {
        const double speed_excess = std::abs(v_next(i)) - dq_max(i);
        if (speed_excess > 0.0) {
          status.velocity_active = true;
          status.max_velocity_excess(i) = std::max(status.max_velocity_excess(i), speed_excess);
        }
        const double q_next = q(i) + dt * v_next(i);
        const double range_excess = std::max(q_next - q_max(i), q_min(i) - q_next);
        if (range_excess > 0.0) {
          status.joint_limit_active = true;
          status.max_joint_excess(i) = std::max(status.max_joint_excess(i), range_excess);
        }
      }
    }

    // Active set of the box complementarity problem: the joints in the set end on their bound, each force acts
    // against its excess only (negative on an upper bound, positive on a lower one), the others end inside the box.
    std::fill(bound.begin(), bound.end(), 0);
    lambda_stop.setZero();
    for (unsigned int iteration = 0; iteration < 4 * n; ++iteration) {
      Eigen::Index ns = 0;
      for (unsigned int i = 0; i < n; ++i) {
        if (bound[i] != 0) {
          active[static_cast<size_t>(ns++)] = i;
        }
      }
      lambda_stop.setZero();
      if (ns > 0) {
        Wss.resize(ns, ns);
        rhs_s.resize(ns);
        for (Eigen::Index a = 0; a < ns; ++a) {
          const unsigned int ia = active[static_cast<size_t>(a)];
          responseColumn(ia);
          rhs_s(a) = (bound[ia] > 0 ? v_hi(ia) : v_lo(ia)) - v_next(ia);
        }
        for (Eigen::Index a = 0; a < ns; ++a) {
          for (Eigen::Index b = 0; b < ns; ++b) {
            Wss(a, b) = W(active[static_cast<size_t>(a)], active[static_cast<size_t>(b)]);
          }
        }
        Wss_ldlt.compute(Wss);
        lambda_s = Wss_ldlt.solve(rhs_s);
        for (Eigen::Index a = 0; a < ns; ++a) {
          lambda_stop(active[static_cast<size_t>(a)]) = lambda_s(a);
        }
      }
      v_new = v_next;
      for (Eigen::Index a = 0; a < ns; ++a) {
        const unsigned int ia = active[static_cast<size_t>(a)];
        v_new += W.col(ia) * lambda_stop(ia);
      }
      // A force that pulls towards its bound means the joint is kept inside by the others: release it.
      int release = -1;
      double worst = 0.0;
      for (Eigen::Index a = 0; a < ns; ++a) {
        const unsigned int ia = active[static_cast<size_t>(a)];
        const double wrong = bound[ia] > 0 ? lambda_stop(ia) : -lambda_stop(ia);
        if (wrong > worst) {
          worst = wrong;
          release = static_cast<int>(ia);
        }
      }
      if (release >= 0) {
        bound[static_cast<unsigned int>(release)] = 0;
        continue;
      }
      int add = -1;
      worst = 0.0;
      for (unsigned int i = 0; i < n; ++i) {
        if (bound[i] != 0) {
          continue;
        }
        const double excess = std::max(v_new(i) - v_hi(i), v_lo(i) - v_new(i));
        if (excess > worst) {
          worst = excess;
          add = static_cast<int>(i);
        }
      }
      if (add < 0) {
        break;
      }
      bound[static_cast<unsigned int>(add)] = v_new(add) > v_hi(add) ? 1 : -1;
    }
    for (unsigned int i = 0; i < n; ++i) {
      d->qfrc_applied[dof_adr[i]] += lambda_stop(i);
    }
    tau_stop += lambda_stop;
    mj_fwdAcceleration(m, d);
    mj_fwdConstraint(m, d);
  }
}

void vpSimulatorMujocoArm::step(unsigned int steps)
{
  const double dt = m->opt.timestep;
  for (unsigned int s = 0; s < steps; ++s) {
    status.torque_active = status.velocity_active = status.joint_limit_active = false;
    if (mode != TORQUE_CONTROL) {
      computeVelocityLoopTorque();
    }
    for (unsigned int i = 0; i < n; ++i) {
      const double ratio = std::abs(tau_cmd(i)) / tau_max(i);
      status.peak_torque_ratio(i) = std::max(status.peak_torque_ratio(i), ratio);
      const double excess = std::abs(tau_cmd(i)) - tau_max(i);
      if (excess >= 0.0 && std::isfinite(tau_max(i))) {
        status.torque_active = true;
        status.max_torque_excess(i) = std::max(status.max_torque_excess(i), excess);
      }
      tau_applied(i) = std::clamp(tau_cmd(i), -tau_max(i), tau_max(i));
      double f = 0.0;
      if (friction_mode == FRICTION_EXPLICIT) {
        const double sgn = dq(i) > 0.0 ? 1.0 : (dq(i) < 0.0 ? -1.0 : 0.0);
        f = Fv(i) * dq(i) + Fc(i) * sgn;
      }
      d->qfrc_applied[dof_adr[i]] = tau_applied(i) - f;
    }

    // mj_step split so that the end-of-step velocity is known, and bounded, before the integration; MuJoCo's own
    // checks (which would reset the simulation) never see a bad value because the plant checks first. Its first
    // half, mj_step1 (kinematics, inertia, bias and passive forces), was computed for this state when the state was
    // set or at the end of the previous step.
    sovs_mujoco::takeLastWarning();
    int warnings[mjNWARNING];
    for (int w = 0; w < mjNWARNING; ++w) {
      warnings[w] = d->warning[w].number;
    }
    q_before = q;
    mj_fwdActuation(m, d);
    mj_fwdAcceleration(m, d);
    mj_fwdConstraint(m, d);
    checkState("acceleration (rad/s²)", d->qacc, dof_adr);
    enforceMotionLimits();
    mj_Euler(m, d);
    checkWarnings(warnings);
    checkState("position (rad)", d->qpos, qpos_adr);
    checkState("velocity (rad/s)", d->qvel, dof_adr);
    // The bounds hold to rounding in FRICTION_EXPLICIT; the projection removes what the nearly linear response of
    // MuJoCo's frictionloss constraint leaves, so that theta+ = theta + dt v+ stays within the box in every mode.
    for (unsigned int i = 0; i < n; ++i) {
      double &v = d->qvel[dof_adr[i]];
      const double v_clamped = std::clamp(v, v_lo(i), v_hi(i));
      if (v_clamped != v) {
        v = v_clamped;
        d->qpos[qpos_adr[i]] = q_before(i) + dt * v;
      }
    }
    // The first half of the next step, at the new state: get_fMc() reads its kinematics.
    mj_step1(m, d);
    checkWarnings(warnings);
    status.torque_clamp_steps += status.torque_active ? 1 : 0;
    status.velocity_clamp_steps += status.velocity_active ? 1 : 0;
    status.joint_limit_steps += status.joint_limit_active ? 1 : 0;
    readState();
  }
}

void vpSimulatorMujocoArm::checkWarnings(const int *warnings) const
{
  for (int w = 0; w < mjNWARNING; ++w) {
    if (d->warning[w].number != warnings[w]) {
      const std::string text = sovs_mujoco::takeLastWarning();
      std::ostringstream os;
      os << "vpSimulatorMujocoArm::step: MuJoCo warning " << w << " at t = " << d->time << " s";
      if (!text.empty()) {
        os << ": " << text;
      }
      throw vpException(vpException::fatalError, os.str());
    }
  }
}

void vpSimulatorMujocoArm::setTorqueLimits(const vpColVector &tau_max_)
{
  checkVector("setTorqueLimits", "tau_max", tau_max_, n);
  for (unsigned int i = 0; i < n; ++i) {
    if (tau_max_[i] <= 0.0) {
      throw vpException(vpException::badValue,
                        "vpSimulatorMujocoArm::setTorqueLimits: tau_max[%u] = %g N·m must be > 0", i, tau_max_[i]);
    }
  }
  tau_max = Eigen::Map<const Eigen::VectorXd>(tau_max_.data, n);
}

void vpSimulatorMujocoArm::setVelocityLimits(const vpColVector &dq_max_)
{
  checkVector("setVelocityLimits", "dq_max", dq_max_, n);
  for (unsigned int i = 0; i < n; ++i) {
    if (dq_max_[i] <= 0.0) {
      throw vpException(vpException::badValue,
                        "vpSimulatorMujocoArm::setVelocityLimits: dq_max[%u] = %g rad/s must be > 0", i, dq_max_[i]);
    }
  }
  dq_max = Eigen::Map<const Eigen::VectorXd>(dq_max_.data, n);
}

vpColVector vpSimulatorMujocoArm::getTorqueLimits() const
{
  return toVisp(tau_max);
}

vpColVector vpSimulatorMujocoArm::getVelocityLimits() const
{
  return toVisp(dq_max);
}

void vpSimulatorMujocoArm::setVelocityLoopGain(double kv_)
{
  if (!std::isfinite(kv_) || kv_ <= 0.0 || kv_ * m->opt.timestep >= 1.0) {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setVelocityLoopGain: kv = %g 1/s must be > 0 with kv dt < 1 (dt = %g s)",
                      kv_, m->opt.timestep);
  }
  kv = kv_;
}

void vpSimulatorMujocoArm::setCameraVelocityDamping(double lambda)
{
  if (!std::isfinite(lambda) || lambda < 0.0) {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setCameraVelocityDamping: lambda = %g must be finite and >= 0", lambda);
  }
  lambda_cam = lambda;
}

void vpSimulatorMujocoArm::setFrictionMode(vpFrictionMode friction_mode_)
{
  friction_mode = friction_mode_;
  applyFrictionMode();
}

void vpSimulatorMujocoArm::setFriction(const vpColVector &Fv_, const vpColVector &Fc_)
{
  checkVector("setFriction", "Fv", Fv_, n);
  checkVector("setFriction", "Fc", Fc_, n);
  for (unsigned int i = 0; i < n; ++i) {
    if (Fv_[i] < 0.0 || Fc_[i] < 0.0) {
      throw vpException(vpException::badValue,
                        "vpSimulatorMujocoArm::setFriction: joint %u: Fv = %g N·m·s/rad, Fc = %g N·m must be >= 0", i,
                        Fv_[i], Fc_[i]);
    }
  }
  Fv = Eigen::Map<const Eigen::VectorXd>(Fv_.data, n);
  Fc = Eigen::Map<const Eigen::VectorXd>(Fc_.data, n);
  // The internal velocity loop compensates the plant's real friction, as a tuned robot controller would.
  model.setFriction(Fv, Fc);
  applyFrictionMode();
}

void vpSimulatorMujocoArm::resetLimitStatus()
{
  status = vpLimitStatus();
  status.max_torque_excess = Eigen::VectorXd::Zero(n);
  status.max_velocity_excess = Eigen::VectorXd::Zero(n);
  status.max_joint_excess = Eigen::VectorXd::Zero(n);
  status.peak_torque_ratio = Eigen::VectorXd::Zero(n);
  status.peak_velocity_ratio = Eigen::VectorXd::Zero(n);
}

vpColVector vpSimulatorMujocoArm::setCameraPose(const vpHomogeneousMatrix &fMc, const vpColVector &q_guess,
                                                const vpMujocoArmModel::IkParameters &params)
{
  const vpColVector q_sol = model.inverseKinematics(fMc, q_guess, params);
  setJointPositions(q_sol);
  return q_sol;
}
