/*!
  \file vpServoFirstOrderAcceleration.h
  \brief The paper's first-order baselines FO (27) and FOFF (28): ViSP's velocity law turned into an acceleration.
*/
#ifndef vpServoFirstOrderAcceleration_h
#define vpServoFirstOrderAcceleration_h

#include <visp3/core/vpColVector.h>
#include <visp3/vs/vpServo.h>

/*!
  \class vpServoFirstOrderAcceleration
  \ingroup group_sovs_servo

  \brief Acceleration from a first-order vpServo, so that velocity-level laws can drive a torque-controlled arm.

  The velocity \f${\bf v}\f$ comes from ViSP's own vpServo: (25) through vpServo::computeControlLaw(), or (26),
  \f${\bf v} = \widehat{\bf L}_s^+(\dot{\bf s}^* - \lambda {\bf e} + \lambda e^{-\mu t}{\bf e}(0))\f$, through
  vpServo::computeControlLaw(double t) (ViSP puts the gain on the \f${\bf e}(0)\f$ term, which (26) as printed leaves
  out; with it \f${\bf v}(0) = 0\f$). It is tracked by a first-order filter of bandwidth \f$\gamma\f$:
  - FO (27): \f$\dot{\bf v}_{des} = \gamma({\bf v} - {\bf v}_c)\f$;
  - FOFF (28): \f$\dot{\bf v}_{des} = {\bf a}_{ff} + \gamma({\bf v} - {\bf v}_c)\f$, with
    \f${\bf a}_{ff} = ({\bf v}_k - {\bf v}_{k-1})/\delta t\f$ the numerical derivative of the velocity law (zero at
    the first call).

  \f$\dot{\bf v}_{des}\f$ is a rate of the camera twist. The value returned is the classical camera acceleration of
  (16)-(24), \f${\bf a} = \dot{\bf v}_{des} - [v_c \times \omega_c;\ 0]\f$, so that the twist of a robot that
  realises \f${\bf a}\f$ exactly follows the filter above.

  \code
  vpServo task; // set up as usual: features, lambda = kp, mu
  vpServoFirstOrderAcceleration fo(task, 8.0);   // gamma = 8 1/s
  fo.setFeedForward(true, 0.05);                 // FOFF, servo period 50 ms
  vpColVector a = fo.computeControlLaw(v_c, t);  // (26) then (28)
  \endcode
*/
class VISP_EXPORT vpServoFirstOrderAcceleration
{
public:
  /*!
    \param task [in] : ViSP task that gives the velocity; kept by reference.
    \param gamma [in] : Gain \f$\gamma > 0\f$ of (27) (1/s). The paper uses 8.
  */
  explicit vpServoFirstOrderAcceleration(vpServo &task, double gamma = 8.0);

  void setGamma(double gamma);
  /*!
    \param enable [in] : true for FOFF (28), false for FO (27).
    \param dt [in] : Period between two calls (s), for the numerical derivative of the velocity.
  */
  void setFeedForward(bool enable, double dt = 0.);
  //! Desired feature rate \f$\dot{\bf s}^*\f$ (task dimension), added to the velocity law as in (25). Zero unless set.
  void setDesiredFeatureRate(const vpColVector &s_star_dot);
  //! Forgets the previous velocity (the next feed-forward term is zero).
  void reset();

  //! Velocity from vpServo::computeControlLaw() (25), then the acceleration (27) or (28).
  vpColVector computeControlLaw(const vpColVector &v_c);
  //! Velocity from vpServo::computeControlLaw(t) (26), then the acceleration (27) or (28).
  vpColVector computeControlLaw(const vpColVector &v_c, double t);

  //! Velocity of the first-order law at the last call.
  const vpColVector &getVelocity() const { return v; }
  //! Feed-forward term \f${\bf a}_{ff}\f$ at the last call (zero for FO).
  const vpColVector &getFeedForward() const { return a_ff; }
  double getGamma() const { return gamma; }
  bool hasFeedForward() const { return feedforward; }

private:
  vpColVector accelerationFrom(const vpColVector &v_c);

  vpServo *task;
  double gamma, dt;
  bool feedforward, hasPrevious;
  vpColVector v, v_prev, a_ff, sd_dot;
};

#endif
