// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpJointVelocityLoop.h
  \brief The computed-torque joint velocity loop of a robot's drive, over any vpArmModel.
*/
#ifndef vpJointVelocityLoop_h
#define vpJointVelocityLoop_h

#include <Eigen/Core>

#include <visp3/core/vpConfig.h>
#include <visp3/sovs/vpArmModel.h>

/*!
  \class vpJointVelocityLoop
  \ingroup group_sovs_robot

  \brief The internal velocity controller of a torque-driven arm: a joint or camera velocity command in, the joint
  torques of a first-order velocity response out, within the speed and torque limits.

  At \f$(\theta, \dot\theta)\f$, with the model's \f${\bf M}, {\bf h}\f$ and friction \f${\bf f}\f$,
  \f[ \tau = \alpha\,{\bf M}\,k_v(\dot\theta_r - \dot\theta) + {\bf h} + {\bf f}, \f]
  so that, on a plant equal to the model, \f$\ddot\theta = \alpha k_v(\dot\theta_r - \dot\theta)\f$: a first-order
  response of time constant \f$1/k_v\f$ (default \f$k_v\f$ = 100 1/s). The reference \f$\dot\theta_r\f$ is
  - the joint command \f$\dot\theta_d\f$ (setJointVelocity()), or
  - for a camera twist \f${\bf v}_c\f$ (setCameraVelocity()), the damped minimum-norm joint velocity
    \f$\dot\theta_d = {^c}{\bf J}_c^T({^c}{\bf J}_c{^c}{\bf J}_c^T + \lambda^2{\bf I}_6)^{-1}{\bf v}_c\f$, which
    commands no self-motion, recomputed at each call since \f${^c}{\bf J}_c\f$ changes with \f$\theta\f$;

  scaled down uniformly, \f$\dot\theta_r = s\,\dot\theta_d\f$ with \f$s = \min(1, \min_i \dot\theta_{max,i} /
  |\dot\theta_{d,i}|)\f$, so that a command beyond the speed limits keeps its direction (the camera path). The scale
  \f$\alpha\f$ is the largest in \f$[0, 1]\f$ that keeps every torque within \f$\pm\tau_{max}\f$: writing
  \f$\tau = \tau_0 + \alpha\,\tau_1\f$, each joint allows \f$\alpha \le (\pm\tau_{max,i} - \tau_{0,i}) /
  \tau_{1,i}\f$ on the side \f$\tau_1\f$ points to. A saturated drive thus still accelerates every joint towards its
  command, more slowly, where clamping each torque alone would let the inertia coupling drive other joints
  backwards. Where gravity and friction alone exceed a limit (\f$\alpha = 0\f$) the torque returned is
  \f$\tau_0\f$, beyond the limit: the plant's own clamp decides.

  computeTorque() updates the model (vpArmModel::update()) at the state it is given and does not allocate.

  \code
  vpJointVelocityLoop loop(model);                 // model: any vpArmModel of the arm
  loop.setVelocityLimits(dq_max);
  loop.setTorqueLimits(tau_max);
  loop.setCameraVelocity(v_c);                     // m/s, rad/s in the camera frame
  loop.computeTorque(q, dq, tau);                  // each period of the drive
  \endcode
*/
class VISP_EXPORT vpJointVelocityLoop
{
public:
  //! What the command is.
  enum vpCommand {
    JOINT_VELOCITY, //!< joint velocities (rad/s), setJointVelocity()
    CAMERA_VELOCITY //!< camera twist (m/s, rad/s) in the camera frame, setCameraVelocity()
  };

  /*!
    A loop with \f$k_v\f$ = 100 1/s, damping 1e-3, no limits (infinite) and a zero joint velocity command.
    \param model [in] : The arm's model, kept by reference: it must outlive the loop.
  */
  explicit vpJointVelocityLoop(vpArmModel &model);

  //! Number of joints.
  unsigned int nq() const { return n; }
  /*!
    Gain \f$k_v\f$ (1/s), finite and > 0.
    \exception vpException::badValue : Not finite or not > 0; the gain unchanged.
  */
  void setGain(double kv);
  //! Gain \f$k_v\f$ (1/s).
  double getGain() const { return kv; }
  /*!
    Damping \f$\lambda\f$ of the camera-velocity pseudo-inverse, finite and >= 0.
    \exception vpException::badValue : Not finite or negative; the damping unchanged.
  */
  void setCameraVelocityDamping(double lambda);
  //! Damping \f$\lambda\f$ of the camera-velocity pseudo-inverse.
  double getCameraVelocityDamping() const { return lambda_cam; }
  /*!
    Speed limits \f$\dot\theta_{max}\f$ (rad/s), size nq(), each > 0 (\f$+\infty\f$ allowed).
    \exception vpException::dimensionError, vpException::badValue : Wrong size, a NaN or a value not > 0, named.
  */
  void setVelocityLimits(const Eigen::Ref<const Eigen::VectorXd> &dq_max);
  //! Speed limits (rad/s).
  const Eigen::VectorXd &getVelocityLimits() const { return dq_max; }
  /*!
    Torque limits \f$\tau_{max}\f$ (N·m), size nq(), each > 0 (\f$+\infty\f$ allowed).
    \exception vpException::dimensionError, vpException::badValue : Wrong size, a NaN or a value not > 0, named.
  */
  void setTorqueLimits(const Eigen::Ref<const Eigen::VectorXd> &tau_max);
  //! Torque limits (N·m).
  const Eigen::VectorXd &getTorqueLimits() const { return tau_max; }

  /*!
    Joint velocity command (rad/s), size nq(), held until the next command.
    \exception vpException::dimensionError, vpException::badValue : Wrong size or a non-finite value.
  */
  void setJointVelocity(const Eigen::Ref<const Eigen::VectorXd> &dq_des);
  /*!
    Camera twist command \f$(\upsilon, \omega)\f$ (m/s, rad/s) in the camera frame, held until the next command.
    \exception vpException::badValue : A non-finite value.
  */
  void setCameraVelocity(const vpArmModel::Vector6 &v_c);
  //! What the command is.
  vpCommand getCommand() const { return command; }

  /*!
    The torques of the loop at \f$(\theta, \dot\theta)\f$; updates the model there.
    \param q [in] : Joint positions (rad), size nq().
    \param dq [in] : Joint velocities (rad/s), size nq().
    \param tau [out] : Joint torques (N·m), size nq().
    \exception vpException::dimensionError : \e tau is not of size nq(); as vpArmModel::update() for \e q, \e dq.
  */
  void computeTorque(const vpArmModel::ConstVectorRef &q, const vpArmModel::ConstVectorRef &dq,
                     Eigen::Ref<Eigen::VectorXd> tau);

  //! The joint velocity \f$\dot\theta_d\f$ the last computeTorque() derived from the command, before the speed scale.
  const Eigen::VectorXd &getDesiredVelocity() const { return dq_des_last; }
  //! The reference \f$\dot\theta_r = s\,\dot\theta_d\f$ of the last computeTorque().
  const Eigen::VectorXd &getReferenceVelocity() const { return dq_ref; }
  //! The speed scale \f$s\f$ of the last computeTorque() (1: no speed limit acted).
  double getVelocityScale() const { return scale; }
  //! The torque scale \f$\alpha\f$ of the last computeTorque() (1: no torque limit acted).
  double getTorqueScale() const { return alpha; }

private:
  void checkLimits(const char *where, const char *name, const Eigen::Ref<const Eigen::VectorXd> &x) const;

  vpArmModel &model;
  unsigned int n;
  vpCommand command = JOINT_VELOCITY;
  double kv = 100.0, lambda_cam = 1e-3, scale = 1.0, alpha = 1.0;
  Eigen::VectorXd dq_max, tau_max, dq_des, dq_des_last, dq_ref, ddq, tau_loop, tau_0;
  vpArmModel::Vector6 v_cam_des;
};

#endif
