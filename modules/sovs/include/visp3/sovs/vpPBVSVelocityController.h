// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpPBVSVelocityController.h
  \brief PBVS for a velocity-controlled robot, first or second order, from a measured pose that may be missing.
*/
#ifndef vpPBVSVelocityController_h
#define vpPBVSVelocityController_h

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/sovs/vpCameraVelocityIntegrator.h>
#include <visp3/sovs/vpConstrainedVelocityCommand.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPoseFilter.h>
#include <visp3/sovs/vpServoSecondOrder.h>
#include <visp3/vs/vpServo.h>

/*!
  \class vpPBVSVelocityController
  \ingroup group_sovs_servo

  \brief The paper's section IV: PBVS of a robot that takes camera velocity commands, from the pose
  \f${^c}{\bf M}_o\f$ of a marker measured in each image.

  - FIRST_ORDER: ViSP's vpServo with the quaternion features, \f${\bf v} = -k_p \widehat{\bf L}_s^+ {\bf e}\f$ (25).
  - SECOND_ORDER: vpServoSecondOrder's acceleration (20), integrated into the velocity command by
    vpCameraVelocityIntegrator (the twist-rate term included).

  The features are those of \f${\bf L}_s^1\f$ (translation \f${^{c^*}}{\bf t}_c\f$, TRANSLATION_CDMC) or
  \f${\bf L}_s^2\f$ (translation \f${^{c}}{\bf t}_o\f$, TRANSLATION_CMO), with the quaternion of
  \f${^{c^*}}{\bf R}_c\f$; both follow from the measured \f${^c}{\bf M}_o\f$ and the desired \f${^{c^*}}{\bf M}_o\f$.

  \b Lost \b measurement. When an image gives no pose (the marker is hidden, or a pose was rejected as a jump),
  updateWithoutMeasurement() brings the command to rest smoothly: \f${\bf v} \leftarrow {\bf v}\,
  e^{-\delta t/\tau}\f$, continuous in time. When the pose comes back the law resumes from the current command;
  the finite-difference or observer estimate of \f$\dot{\bf e}\f$ restarts, so the gap never appears as a
  derivative spike.

  \b Pose \b filter. setPoseFilter(true) puts a vpPoseFilter in front of either law: each measured pose is corrected
  by the filter's prediction from the camera's own motion (the measured twist and the commanded acceleration for SO,
  the velocity command for FO, which the robot is assumed to realise), and a lost measurement resets it.

  \b Joint \b velocity \b output. For a robot that takes joint velocity commands, setConstrainedCommand() hands the
  twist of each update to a vpConstrainedVelocityCommand, and computeJointVelocity() returns the joint velocity
  command that realises it within the arm's speed, range and acceleration limits and keeps the marker in view (its
  pose in the robot's base frame given to the command at each measurement). With no row of the command active this
  is \f${^c}{\bf J}_c^+{\bf v}\f$. When a row is active, the camera moves with the twist
  \f${^c}{\bf J}_c\dot\theta^+\f$ of the constrained command instead of \f${\bf v}\f$; the SO law then integrates its
  next acceleration from that twist (its integrator is reset to it), so that its command does not run away from what the
  robot does. The camera-velocity outputs of update() are those of a controller without this output until a row acts
  or a twist other than getVelocity() is sent (computeJointVelocity(q, v_sent)).

  \code
  vpPBVSVelocityController servo(vpPBVSVelocityController::SECOND_ORDER, vpPBVSVelocityController::TRANSLATION_CDMC,
                                 cdMo);
  servo.setGains(4.5, 0.5);
  while (running) {
    grabber.acquire(I);
    if (estimator.track(I) == vpTagPoseEstimator::TAG_DETECTED)
      v = servo.update(estimator.get_cMo(), v_measured, dt);
    else
      v = servo.updateWithoutMeasurement(dt);
    robot.setVelocity(vpRobot::CAMERA_FRAME, v);
  }
  \endcode
*/
class VISP_EXPORT vpPBVSVelocityController
{
public:
  // The fixed underlying types make any int a valid value, so that the constructor can refuse an unknown one.
  //! The law: FIRST_ORDER, ViSP's vpServo (25); SECOND_ORDER, vpServoSecondOrder (20) integrated.
  typedef enum : int { FIRST_ORDER, SECOND_ORDER } vpLawType;
  //! The translation feature, with the quaternion of \f${^{c^*}}{\bf R}_c\f$.
  typedef enum : int {
    TRANSLATION_CDMC, //!< \f${^{c^*}}{\bf t}_c\f$: the paper's \f${\bf L}_s^1\f$
    TRANSLATION_CMO   //!< \f${^{c}}{\bf t}_o\f$: the paper's \f${\bf L}_s^2\f$
  } vpTranslationType;

  /*!
    \param law [in] : First or second order.
    \param translation [in] : Which translation feature.
    \param cdMo [in] : Desired pose of the marker in the camera frame.
  */
  vpPBVSVelocityController(vpLawType law, vpTranslationType translation, const vpHomogeneousMatrix &cdMo);
  vpPBVSVelocityController(const vpPBVSVelocityController &) = delete;
  vpPBVSVelocityController &operator=(const vpPBVSVelocityController &) = delete;

  /*!
    Required before the first update() of the SECOND_ORDER law, which otherwise throws vpException::notInitialized;
    the FIRST_ORDER law keeps vpServo's default gain until it is called.
    \param kp [in] : Proportional gain (1/s for FO, 1/s² for SO).
    \param kd [in] : Derivative gain (1/s, SO only).
  */
  void setGains(double kp, double kd = 0.);
  //! Estimator of \f$\dot{\bf e}\f$ of the SO law (see vpServoSecondOrder::setErrorDerivative()).
  void setErrorDerivative(vpServoSecondOrder::vpErrorDerivativeType type, double dt = 0.);
  //! Time constant \f$\tau > 0\f$ (s) of the decay to rest while the measurement is missing (default 0.2 s).
  void setStopTimeConstant(double tau);
  //! Desired pose \f${^{c^*}}{\bf M}_o\f$ of the marker in the camera frame.
  void setDesiredPose(const vpHomogeneousMatrix &cdMo);
  //! Filters the measured pose with vpPoseFilter (off by default); the filter restarts.
  void setPoseFilter(bool enable);
  //! The pose filter, to set its noise model.
  vpPoseFilter &getPoseFilter() { return filter; }

  /*!
    One control period with a measurement.
    \param cMo [in] : Measured pose of the marker in the camera frame.
    \param v_measured [in] : Measured camera twist (6 values, camera frame), for the SO law.
    \param dt [in] : Control period (s).
    \return The camera velocity command.
    \exception vpException : badValue for a \e dt that is not finite and > 0, a pose that is not a rotation or not
    finite, a non-finite \e v_measured; dimensionError for a \e v_measured that is not 6 long; notInitialized for the
    SO law before setGains(); fatalError for a result that is not finite. After a failed call the command,
    getError(), getAcceleration() and isBraking() are those of the last successful call, and the pose filter and the
    e-dot estimator of the SO law restart, as after a lost measurement (the documented reset state).
  */
  const vpColVector &update(const vpHomogeneousMatrix &cMo, const vpColVector &v_measured, double dt);
  //! One control period without a measurement: the command decays towards zero.
  const vpColVector &updateWithoutMeasurement(double dt);

  /*!
    Enables the joint velocity output (see the class description), or disables it with a null pointer.
    \param command [in] : Kept by pointer: it must outlive its use here. Its previous joint command starts at zero.
  */
  void setConstrainedCommand(vpConstrainedVelocityCommand *command);
  /*!
    The joint velocity command (rad/s) of the last update's twist at the measured joint positions \e q_joint: the
    constrained command's compute() from the previous joint command (zero at first, or setJointVelocity()). Call it
    once per control period, after update() or updateWithoutMeasurement().
    \param q_joint [in] : Measured joint positions (rad), of the command's arm.
    \return The joint velocity command to send (rad/s).
    \exception vpException::notInitialized : no setConstrainedCommand(). Otherwise the exceptions of
    vpConstrainedVelocityCommand::compute() (a \e q_joint of the wrong size or not finite), with this method's name
    first; the controller is then unchanged.
  */
  const vpColVector &computeJointVelocity(const vpColVector &q_joint);
  /*!
    computeJointVelocity() for a twist \e v_sent other than getVelocity(), e.g. getVelocity() saturated as a robot
    saturates its commands (vpRobot::saturateVelocities()). When \e v_sent differs from getVelocity() or a row acts,
    the SO law integrates on from the twist that the joint command realises.
    \param q_joint [in] : Measured joint positions (rad). \param v_sent [in] : The camera twist to realise (6 values).
    \exception vpException : as computeJointVelocity(); dimensionError for a \e v_sent that is not 6 long.
  */
  const vpColVector &computeJointVelocity(const vpColVector &q_joint, const vpColVector &v_sent);
  /*!
    Sets the previous joint command (rad/s) from which the next computeJointVelocity() starts, e.g. the robot's
    measured joint velocities when the servo starts on a moving arm.
    \exception vpException::notInitialized : no setConstrainedCommand(). vpException::dimensionError,
    vpException::badValue : a size other than the arm's, a value not finite; nothing changed.
  */
  void setJointVelocity(const vpColVector &dq);
  //! The joint velocity command (rad/s) of the last computeJointVelocity(), or of setJointVelocity().
  const vpColVector &getJointVelocity() const { return dq_joint; }
  //! The constrained command of setConstrainedCommand(), null if none.
  const vpConstrainedVelocityCommand *getConstrainedCommand() const { return constrained; }

  //! Camera velocity command (m/s, rad/s) of the last update.
  const vpColVector &getVelocity() const { return v; }
  //! Error of the last update with a measurement (6 values).
  const vpColVector &getError() const { return e; }
  //! Commanded acceleration of the last SO update (zero for FO).
  const vpColVector &getAcceleration() const { return a; }
  //! True while the last update had no measurement.
  bool isBraking() const { return braking; }
  //! The law of the constructor.
  vpLawType getLawType() const { return law; }

private:
  void buildFeatures(const vpHomogeneousMatrix &cMo);

  vpLawType law;
  vpTranslationType translation;
  vpHomogeneousMatrix cdMo;
  vpFeatureTranslationSecondOrder t, t_star;
  vpFeatureQuaternion q, q_star;
  vpServo fo;
  vpServoSecondOrder so;
  vpCameraVelocityIntegrator integrator;
  vpPoseFilter filter;
  double tau_stop;
  bool gainsSet, braking, filtered;
  vpColVector v, e, a;
  vpConstrainedVelocityCommand *constrained;
  vpColVector dq_joint;
};

#endif
