// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpCameraVelocityIntegrator.h
  \brief Integrates a camera acceleration into the next velocity command, for velocity-controlled robots.
*/
#ifndef vpCameraVelocityIntegrator_h
#define vpCameraVelocityIntegrator_h

#include <visp3/core/vpColVector.h>

/*!
  \class vpCameraVelocityIntegrator
  \ingroup group_sovs_servo

  \brief The paper's real-robot mode (section IV): the second-order acceleration becomes a camera velocity command,
  to be sent with vpRobot::setVelocity(vpRobot::CAMERA_FRAME, v).

  The twist \f${\bf v} = (v, \omega)\f$ is expressed in the moving camera frame, so its rate is not the classical
  acceleration \f${\bf a}\f$ but \f$\dot{\bf v} = {\bf a} + [v \times \omega;\ 0]\f$. Over one period \f$\delta t\f$
  with \f${\bf a}\f$ held, this ODE is integrated with Heun's method (second order in \f$\delta t\f$); for
  \f$\omega = 0\f$ it is exact.

  \code
  vpServoSecondOrder task;        // features, gains...
  vpCameraVelocityIntegrator integrator;
  vpSimulatorCamera robot;
  while (running) {
    // update the features from the new measurement
    vpColVector a = task.computeControlLaw(integrator.getVelocity());
    robot.setVelocity(vpRobot::CAMERA_FRAME, integrator.integrate(a, dt));
  }
  \endcode
*/
class VISP_EXPORT vpCameraVelocityIntegrator
{
public:
  //! Starts from rest.
  vpCameraVelocityIntegrator();
  //! Starts from the twist \e v0 (6 values, camera frame).
  explicit vpCameraVelocityIntegrator(const vpColVector &v0);

  /*!
    Advances the commanded twist by one period.
    \param a [in] : Classical camera acceleration (6 values, m/s² and rad/s², camera frame).
    \param dt [in] : Period (s), > 0.
    \return The new commanded twist.
    \exception vpException : dimensionError for an \e a that is not 6 long; badValue for a non-finite \e a, a
    \e dt that is not finite and > 0, or an \e a and \e dt whose step would make the twist non-finite (1e300 m/s²,
    say). A refused step leaves the twist unchanged.
  */
  const vpColVector &integrate(const vpColVector &a, double dt);
  //! Sets the commanded twist, e.g. to the measured one; badValue (non-finite) or dimensionError (not 6 long), the
  //! twist unchanged.
  void reset(const vpColVector &v0);
  //! Sets the commanded twist to zero.
  void reset();
  //! Camera twist (m/s, rad/s) after the last integrate().
  const vpColVector &getVelocity() const { return v; }

private:
  vpColVector v;
};

#endif
