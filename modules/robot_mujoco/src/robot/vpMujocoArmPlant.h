// SPDX-License-Identifier: GPL-3.0-or-later
// The physics of vpSimulatorMujocoArm (internal header of robot_mujoco): MuJoCo's model and data of the arm, one
// physics step under a torque command with the torque, speed and range limits and the fault checks.
#ifndef vpMujocoArmPlant_h
#define vpMujocoArmPlant_h

#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpMujocoPtr.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpJointLimitSolver.h>

/*
  The plant proper, as vpSimulatorMujocoArm's class comment describes it (Dynamics, Limits, Faults). It owns MuJoCo's
  model and data of the arm and keeps the state it read from them (q, dq); the limits and friction are given by its
  owner, which checks them. step() assumes that mj_step1 has run at the current state, which every setter ensures.
*/
class vpMujocoArmPlant
{
public:
  typedef vpSimulatorMujocoArm::vpLimitStatus LimitStatus;
  typedef vpSimulatorMujocoArm::vpFrictionMode FrictionMode;

  // Loads the file (the same as model's), disables MuJoCo's own joint limits, takes the limits and friction of model.
  vpMujocoArmPlant(const std::string &mjcf_file, const vpMujocoArmModel &model);

  unsigned int nq() const { return n; }
  const mjModel *mj_model() const { return m.get(); }
  const mjData *mj_data() const { return d.get(); }
  mjModel *mj_model() { return m.get(); }

  double timeStep() const { return m->opt.timestep; }
  void setTimeStep(double dt);
  double time() const { return d->time; }
  // q, dq inside the ranges and finite (checked by the owner); resets the time and the last torques.
  void setState(const Eigen::Ref<const Eigen::VectorXd> &q, const Eigen::Ref<const Eigen::VectorXd> &dq);
  void setVelocities(const Eigen::Ref<const Eigen::VectorXd> &dq);
  const Eigen::VectorXd &q() const { return q_; }
  const Eigen::VectorXd &dq() const { return dq_; }
  Eigen::VectorXd accelerations() const;
  const Eigen::VectorXd &appliedTorques() const { return tau_applied; }
  const Eigen::VectorXd &limitTorques() const { return tau_stop; }
  // Camera site pose from the kinematics of the current state.
  vpHomogeneousMatrix sitePose(int site_id) const;

  void setFrictionMode(FrictionMode mode);
  FrictionMode frictionMode() const { return friction_mode; }
  void setFriction(const Eigen::VectorXd &Fv, const Eigen::VectorXd &Fc);
  const Eigen::VectorXd &viscousFriction() const { return Fv; }
  void setTorqueLimits(const Eigen::VectorXd &tau_max_) { tau_max = tau_max_; }
  void setVelocityLimits(const Eigen::VectorXd &dq_max_) { dq_max = dq_max_; }
  const Eigen::VectorXd &torqueLimits() const { return tau_max; }
  const Eigen::VectorXd &velocityLimits() const { return dq_max; }
  const Eigen::VectorXd &lowerLimits() const { return q_min; }
  const Eigen::VectorXd &upperLimits() const { return q_max; }

  LimitStatus &status() { return status_; }
  const LimitStatus &status() const { return status_; }
  void resetStatus();

  // One physics step under the torque command (clamped to the limits), the speed and range limits enforced inside
  // the step. The caller clears the *_active flags of status() before it (the velocity loop may set them first).
  void step(const Eigen::VectorXd &tau_cmd);

private:
  void applyFrictionMode();
  void readState();
  void factorizeResponse();
  void predictVelocity();
  void responseColumn(unsigned int j, Eigen::Ref<Eigen::VectorXd> column);
  void recordExcess();
  void enforceMotionLimits();
  void checkState(const char *quantity, const mjtNum *x, const std::vector<int> &adr) const;
  void checkWarnings(const int *warnings) const;

  vpMujocoModelPtr m;
  vpMujocoDataPtr d;
  unsigned int n;
  std::vector<int> qpos_adr, dof_adr;
  FrictionMode friction_mode = vpSimulatorMujocoArm::FRICTION_EXPLICIT;
  LimitStatus status_;
  Eigen::VectorXd q_, dq_, tau_applied, tau_stop, Fv, Fc, tau_max, dq_max, q_min, q_max;
  // Scratch of the limit enforcement, allocated once: the predicted end-of-step velocity, its bounds, the forces
  // of the stops, and the velocity response W = dt (M + dt D)^-1 to a generalized force, given column by column.
  Eigen::VectorXd v_next, v_lo, v_hi, qacc, q_before, lambda_stop, unit_force, force_nv, response_nv;
  static const int max_joints = vpJointLimitSolver::max_size;
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_joints, max_joints> SmallMatrix;
  SmallMatrix M_full, A_damped;
  Eigen::LDLT<SmallMatrix> A_ldlt;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M_rowmajor;
  bool implicit_damping = false;
  vpJointLimitSolver solver;
  vpJointLimitSolver::ResponseColumn response;
};

#endif
