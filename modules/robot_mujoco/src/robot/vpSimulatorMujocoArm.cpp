/*!
  \file vpSimulatorMujocoArm.cpp
  \brief Simulated torque- or velocity-controlled arm stepped by MuJoCo.
*/
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>

#include <visp3/core/vpException.h>

namespace
{
vpColVector toVisp(const Eigen::VectorXd &x)
{
  vpColVector out(static_cast<unsigned int>(x.size()));
  Eigen::Map<Eigen::VectorXd>(out.data, x.size()) = x;
  return out;
}
} // namespace

vpSimulatorMujocoArm::vpSimulatorMujocoArm(const std::string &mjcf_file, const std::string &camera_site)
    : model(mjcf_file, camera_site), m(nullptr), d(nullptr), n(model.nq()), qpos_adr(), dof_adr(), mode(TORQUE_CONTROL),
      friction_mode(FRICTION_EXPLICIT), kv(100.0), lambda_cam(1e-3), status()
{
  char error[1024] = "";
  m = mj_loadXML(mjcf_file.c_str(), nullptr, error, sizeof(error));
  if (m == nullptr) {
    throw vpException(vpException::ioError, "vpSimulatorMujocoArm: cannot load MJCF file \"%s\": %s", mjcf_file.c_str(),
                      error);
  }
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
  dq_des = Eigen::VectorXd::Zero(ne);
  dq_ref = Eigen::VectorXd::Zero(ne);
  v_cam_des.setZero();
  Fv = model.getViscousFriction();
  Fc = model.getCoulombFriction();
  tau_max = model.getTorqueLimits();
  dq_max = model.getVelocityLimits();
  q_min = model.getJointLowerLimits();
  q_max = model.getJointUpperLimits();
  resetLimitStatus();
  applyFrictionMode();
  mj_forward(m, d);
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
  m->opt.timestep = dt;
}

void vpSimulatorMujocoArm::setState(const vpColVector &q_, const vpColVector &dq_)
{
  checkVector("setState", "q", q_, n);
  checkVector("setState", "dq", dq_, n);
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

vpHomogeneousMatrix vpSimulatorMujocoArm::get_fMc()
{
  return model.computeCameraPose(q);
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
}

void vpSimulatorMujocoArm::setVelocity(const vpRobot::vpControlFrameType frame, const vpColVector &vel)
{
  if (frame == vpRobot::JOINT_STATE) {
    checkVector("setVelocity", "joint velocity", vel, n);
    dq_des = Eigen::Map<const Eigen::VectorXd>(vel.data, n);
    mode = JOINT_VELOCITY_CONTROL;
  } else if (frame == vpRobot::CAMERA_FRAME) {
    checkVector("setVelocity", "camera velocity", vel, 6);
    v_cam_des = Eigen::Map<const vpArmModel::Vector6>(vel.data);
    mode = CAMERA_VELOCITY_CONTROL;
  } else {
    throw vpException(vpException::badValue,
                      "vpSimulatorMujocoArm::setVelocity: frame %d not supported, use vpRobot::JOINT_STATE (%d) or "
                      "vpRobot::CAMERA_FRAME (%d)",
                      static_cast<int>(frame), static_cast<int>(vpRobot::JOINT_STATE),
                      static_cast<int>(vpRobot::CAMERA_FRAME));
  }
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
  tau_cmd.noalias() = model.get_M() * (kv * (dq_ref - dq));
  tau_cmd += model.get_h();
  tau_cmd += model.get_friction();
}

void vpSimulatorMujocoArm::step(unsigned int steps)
{
  for (unsigned int s = 0; s < steps; ++s) {
    status.torque_active = status.velocity_active = status.joint_limit_active = false;
    if (mode != TORQUE_CONTROL) {
      computeVelocityLoopTorque();
    }
    for (unsigned int i = 0; i < n; ++i) {
      const double excess = std::abs(tau_cmd(i)) - tau_max(i);
      if (excess > 0.0) {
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
    mj_step(m, d);
    for (unsigned int i = 0; i < n; ++i) {
      double &qi = d->qpos[qpos_adr[i]];
      double &dqi = d->qvel[dof_adr[i]];
      const double v_excess = std::abs(dqi) - dq_max(i);
      if (v_excess > 0.0) {
        status.velocity_active = true;
        status.max_velocity_excess(i) = std::max(status.max_velocity_excess(i), v_excess);
        dqi = std::clamp(dqi, -dq_max(i), dq_max(i));
      }
      if (qi < q_min(i) || qi > q_max(i)) {
        status.joint_limit_active = true;
        const double q_excess = qi < q_min(i) ? q_min(i) - qi : qi - q_max(i);
        status.max_joint_excess(i) = std::max(status.max_joint_excess(i), q_excess);
        qi = std::clamp(qi, q_min(i), q_max(i));
        if ((qi <= q_min(i) && dqi < 0.0) || (qi >= q_max(i) && dqi > 0.0)) {
          dqi = 0.0;
        }
      }
    }
    status.torque_clamp_steps += status.torque_active ? 1 : 0;
    status.velocity_clamp_steps += status.velocity_active ? 1 : 0;
    status.joint_limit_steps += status.joint_limit_active ? 1 : 0;
    readState();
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
}

vpColVector vpSimulatorMujocoArm::setCameraPose(const vpHomogeneousMatrix &fMc, const vpColVector &q_guess,
                                                const vpMujocoArmModel::IkParameters &params)
{
  const vpColVector q_sol = model.inverseKinematics(fMc, q_guess, params);
  setJointPositions(q_sol);
  return q_sol;
}
