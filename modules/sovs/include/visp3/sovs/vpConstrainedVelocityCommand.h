// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpConstrainedVelocityCommand.h
  \brief The joint velocity command closest to a camera twist within the arm's speed, range and acceleration limits
  and the camera's view: the constrained joint mapping at velocity level.
*/
#ifndef vpConstrainedVelocityCommand_h
#define vpConstrainedVelocityCommand_h

#include <memory>
#include <vector>

#include <Eigen/Core>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPoint.h>
#include <visp3/sovs/vpArmModel.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>

/*!
  \class vpConstrainedVelocityCommand
  \ingroup group_sovs_robot

  \brief For a robot that takes joint velocity commands (the velocity interface of an industrial arm, or
  vpSimulatorMujocoArm's setVelocity(vpRobot::JOINT_STATE, ...)): the next joint velocity command that realises the
  camera twist a law asks for as closely as the joint limits and the visibility of the target allow.

  \b From \b a \b twist \b to \b an \b acceleration. A velocity interface is commanded once per control period
  \f$\Delta t\f$. At the measured joint positions \f$\theta\f$, with \f$\dot\theta\f$ the previous command (what the
  drive is realising), the command that realises the camera twist \f${\bf v}\f$ (the FO law's output, or the SO law's
  integrated acceleration) is the minimum-norm
  \f[ \dot\theta_{ref}^+ = {^c}{\bf J}_c^+\,{\bf v}, \f]
  with the pseudo-inverse of vpComputedTorque (damped on its smallest singular values only, setDamping()). Going
  from \f$\dot\theta\f$ to it within the period is the constant joint acceleration
  \f[ \ddot\theta_{ref} = (\dot\theta_{ref}^+ - \dot\theta)/\Delta t, \f]
  so that the command is the integral \f$\dot\theta^+ = \dot\theta + \Delta t\,\ddot\theta\f$ of a joint
  acceleration, and the constraints of vpConstrainedJointMapping, written on \f$\ddot\theta\f$ over one step of
  length \f$\Delta t\f$, apply as they are: the mapping returns the \f$\ddot\theta\f$ closest to \f$\ddot\theta_{ref}\f$
  in its metric \f$\tfrac12\|{^c}{\bf J}_c(\ddot\theta - \ddot\theta_{ref})\|^2 + \tfrac\epsilon2\|\ddot\theta -
  \ddot\theta_{ref}\|^2\f$ (the camera motion kept first, a deviation put into the self-motion of a redundant arm
  first), and the command is
  \f[ \dot\theta^+ = \dot\theta + \Delta t\,\ddot\theta. \f]
  When no row is active, \f$\ddot\theta = \ddot\theta_{ref}\f$ and \f$\dot\theta^+ = {^c}{\bf J}_c^+{\bf v}\f$: the
  unconstrained command, without self-motion (what \f$\dot\theta\f$ held of it is brought to zero within the period).

  \b The \b rows, as vpConstrainedJointMapping derives them, read at velocity level:
  - the speed limits \f$|\dot\theta^+_i| \le \dot\theta_{max,i}\f$ on the command itself;
  - the range \f$\theta_{min} \le \theta + \Delta t\,\dot\theta + \tfrac12\Delta t^2\ddot\theta \le \theta_{max}\f$,
    that is \f$\theta + \tfrac12\Delta t(\dot\theta + \dot\theta^+)\f$: the position at the end of the period of a
    drive that ramps from the old command to the new one over it (a drive that reaches the new one at once goes up to
    \f$\tfrac12\Delta t\,|\dot\theta^+ - \dot\theta|\f$ further; narrow the ranges by that much if it matters);
  - the acceleration limits \f$|\dot\theta^+_i - \dot\theta_i| \le \Delta t\,\ddot\theta_{max,i}\f$ and, with them,
    the viability of the range (the joint can still stop before its end with that deceleration), where the arm's
    description has such limits (setAccelerationLimits(); without them the drive is taken to stop a joint within one
    period);
  - the visibility barrier \f$\ddot h + k_1\dot h + k_0 h \ge 0\f$ of every point of the target on each image border
    less a margin (setVisibility(), setObjectPoints(), setObjectPose(): the object's pose in the base frame from the
    last measurement), the points predicted from the joint positions and the model's kinematics. Over the period, the
    barrier bounds the camera acceleration that takes the current twist \f${^c}{\bf J}_c\dot\theta\f$ to the new one
    \f${^c}{\bf J}_c\dot\theta^+\f$.

  The torque rows are left out: a velocity interface runs its own torque loop, and the model of the arm's dynamics
  that a torque row needs is one the caller of a velocity interface does not have (nor can trust); only the
  kinematics (\f${^f}{\bf M}_c\f$, \f${^c}{\bf J}_c\f$ and the drift of vpArmModel) enter the rows. The inertia of the
  model is evaluated by the mapping for its (unused) torque output and may be any positive matrix.

  \b Relaxation, as vpConstrainedJointMapping's: when the visibility rows cannot all hold beside the hard (speed,
  range, acceleration) rows, they share one slack of large linear weight (status relaxed, counted by
  getRelaxedSteps()); when the hard rows conflict among themselves, their least largest violation (status fallback,
  getFallbackSteps()). The command is finite in every case.

  \b Checks. Sizes (vpException::dimensionError) and values (vpException::badValue: not finite, \f$\Delta t \le 0\f$,
  a negative margin, ...) are checked before anything changes, and the message names the method and the value; a call
  that throws leaves the object as it was. A model output that is not finite throws vpException::fatalError.

  \code
  vpConstrainedVelocityCommand command(model, 0.05);      // a 20 Hz velocity interface
  command.setJointLimits(q_min, q_max, dq_max);
  command.setVisibility(cam, 1280, 720, 20.0);            // margin 20 px
  command.setObjectPoints(tag_corners);
  vpColVector dq(model.nq(), 0.0);
  while (running) {
    // ... the law's camera twist v, from the pose cMo of the marker
    command.setObjectPose(fMc * cMo);
    dq = command.compute(robot_joint_positions, dq, v);
    robot.setVelocity(vpRobot::JOINT_STATE, dq);
  }
  \endcode
*/
class VISP_EXPORT vpConstrainedVelocityCommand
{
public:
  //! A read-only joint vector, bound without a copy.
  using ConstVectorRef = vpArmModel::ConstVectorRef;
  //! Outcome of compute(), that of the joint mapping.
  using Status = vpConstrainedJointMapping::Status;

  /*!
    \param model [in] : The arm's model, kept by reference; compute() updates it. Only its kinematics enter the rows.
    \param dt [in] : Control period (s) of the velocity interface, finite and > 0.
    \exception vpException::badValue : \e dt not finite or not > 0. vpException::dimensionError : a model with no
    joint.
  */
  vpConstrainedVelocityCommand(vpArmModel &model, double dt);
  ~vpConstrainedVelocityCommand(); //!< Frees the workspace of the pseudo-inverse.
  vpConstrainedVelocityCommand(const vpConstrainedVelocityCommand &) = delete;
  vpConstrainedVelocityCommand &operator=(const vpConstrainedVelocityCommand &) = delete;

  //! Number of joints.
  unsigned int nq() const { return static_cast<unsigned int>(n); }
  //! Control period (s).
  double getPeriod() const { return dt; }

  /*!
    Damping \f$\lambda\f$ of the pseudo-inverse (default 1e-4, as vpComputedTorque): \f$\lambda^2(1 - s_i^2/\eta^2)\f$
    is added to each squared singular value \f$s_i^2\f$ below \f$\eta^2\f$, \f$\eta = 100\lambda\f$, so that away
    from a singularity the pseudo-inverse is exact; 0 gives the plain pseudo-inverse.
    \exception vpException::badValue : not finite or negative; the damping unchanged.
  */
  void setDamping(double lambda);
  /*!
    \param q_min, q_max [in] : Joint ranges (rad), \e q_min < \e q_max (infinite for a joint without range).
    \param dq_max [in] : Joint speed limits (rad/s), > 0 (+inf for none).
    \exception vpException : as vpConstrainedJointMapping::setJointLimits(); nothing changed.
  */
  void setJointLimits(const ConstVectorRef &q_min, const ConstVectorRef &q_max, const ConstVectorRef &dq_max);
  /*!
    \param ddq_max [in] : Joint acceleration limits (rad/s²), > 0 (+inf for none), size nq().
    \exception vpException : as vpConstrainedJointMapping::setAccelerationLimits(); nothing changed.
  */
  void setAccelerationLimits(const ConstVectorRef &ddq_max);
  /*!
    Enables the visibility rows (see vpConstrainedJointMapping::setVisibility()).
    \param cam [in] : Intrinsics without distortion. \param width, height [in] : Image size (px), > 0.
    \param margin [in] : Margin (px) kept from each border, finite, >= 0 and below half of each size; default 20.
    \param k0 [in] : Barrier stiffness (1/s²), > 0. \param k1 [in] : Barrier damping (1/s), > 0.
    \exception vpException::badValue : a value out of its range, named; nothing changed.
  */
  void setVisibility(const vpCameraParameters &cam, unsigned int width, unsigned int height, double margin = 20.0,
                     double k0 = 100.0, double k1 = 20.0);
  //! Disables the visibility rows.
  void clearVisibility();
  //! \param points [in] : The target's points in the object frame (m), e.g. the marker's four corners.
  void setObjectPoints(const std::vector<vpPoint> &points);
  //! \param fMo [in] : Pose of the object in the base frame, from the last measurement (\f${^f}{\bf M}_c\,{^c}{\bf
  //! M}_o\f$).
  void setObjectPose(const vpHomogeneousMatrix &fMo);
  /*!
    \param epsilon, w_visibility, w_hard [in] : The weights of vpConstrainedJointMapping::setCostWeights().
    \exception vpException::badValue : as there; nothing changed.
  */
  void setCostWeights(double epsilon, double w_visibility, double w_hard);

  /*!
    One control period: updates the model at \f$(\theta, \dot\theta)\f$ and computes the next command.
    \param q [in] : Measured joint positions (rad), size nq().
    \param dq [in] : The previous joint velocity command (rad/s), size nq(); zero at the start.
    \param v [in] : Camera twist \f$(\upsilon, \omega)\f$ (m/s, rad/s) in the camera frame that the law asks for.
    \param dq_next [out] : The next joint velocity command (rad/s), resized to nq().
    \return The status of the step.
    \exception vpException : dimensionError for a size, badValue for an input that is not finite, fatalError for a
    model output that is not finite. A call that throws leaves \e dq_next and what the getters return as they were.
  */
  Status compute(const ConstVectorRef &q, const ConstVectorRef &dq, const vpArmModel::Vector6 &v,
                 Eigen::VectorXd &dq_next);
  /*!
    vpColVector front end of compute(): \e v of 6 values (vpException::dimensionError otherwise).
    \return The next joint velocity command (rad/s).
  */
  vpColVector compute(const vpColVector &q, const vpColVector &dq, const vpColVector &v);

  //! The command of the last compute() (rad/s).
  const Eigen::VectorXd &getJointVelocity() const { return dq_out; }
  //! The unconstrained command \f${^c}{\bf J}_c^+{\bf v}\f$ of the last compute() (rad/s).
  const Eigen::VectorXd &getReferenceVelocity() const { return dq_ref_out; }
  //! The camera twist \f${^c}{\bf J}_c\dot\theta^+\f$ (m/s, rad/s) that the command of the last compute() realises.
  const vpArmModel::Vector6 &getCameraVelocity() const { return v_out; }
  //! Status of the last compute().
  Status getStatus() const { return mapping.getStatus(); }
  //! The joint mapping whose rows act (its counters, its slack, the smallest border distance).
  const vpConstrainedJointMapping &getMapping() const { return mapping; }
  //! compute() calls with a row active since resetCounters().
  unsigned long getConstrainedSteps() const { return mapping.getConstrainedSteps(); }
  //! compute() calls that relaxed the visibility rows since resetCounters().
  unsigned long getRelaxedSteps() const { return mapping.getRelaxedSteps(); }
  //! compute() calls whose hard rows conflicted since resetCounters().
  unsigned long getFallbackSteps() const { return mapping.getFallbackSteps(); }
  //! Smallest distance (px) of a point to the image border since resetCounters(); +inf without visibility rows.
  double getSmallestBorderDistance() const { return mapping.getSmallestBorderDistance(); }
  //! Resets the counters and the smallest border distance.
  void resetCounters() { mapping.resetCounters(); }

private:
  struct PseudoInverse; // the eigen-decomposition of the Gram matrix, in the source file
  void pseudoInverse();

  vpArmModel &model;
  Eigen::Index n;
  double dt, lambda;
  vpConstrainedJointMapping mapping;
  std::unique_ptr<PseudoInverse> pinv;
  Eigen::MatrixXd Jp;
  Eigen::VectorXd dq_ref, ddq_ref, ddq, tau, dq_cmd, dq_out, dq_ref_out;
  vpArmModel::Vector6 v_out;
};

#endif
