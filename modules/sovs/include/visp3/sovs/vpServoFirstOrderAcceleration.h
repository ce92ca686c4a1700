// SPDX-License-Identifier: GPL-3.0-or-later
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

  The velocity \f${\bf v}\f$ comes from ViSP's own vpServo: (25) through vpServo::computeControlLaw(), or (26), which
  adds an exponentially vanishing term so that \f${\bf v}(0) = 0\f$. (26) as printed leaves out the gain on the
  \f${\bf e}(0)\f$ term; restored, it comes in two forms (setDecayForm()):
  - PAPER_DECAY, the paper's: \f${\bf v} = \widehat{\bf L}_s^+\left(\dot{\bf s}^* - \lambda({\bf e} -
    e^{-\mu t}{\bf e}(0))\right)\f$. The \f${\bf e}(0)\f$ term goes through the \e current
    \f$\widehat{\bf L}_s^+\f$, so with \f${\bf L}_s\widehat{\bf L}_s^+ = {\bf I}\f$ (PBVS) the error obeys
    \f$\dot{\bf e} = -\lambda({\bf e} - e^{-\mu t}{\bf e}(0))\f$ and stays on the straight line from \f${\bf e}(0)\f$
    to 0 in feature space;
  - VISP_DECAY (default), vpServo::computeControlLaw(double t): \f${\bf v} = -\lambda\widehat{\bf L}_s^+{\bf e} +
    \lambda e^{-\mu t}\,\widehat{\bf L}_s^+(0){\bf e}(0)\f$, the \f${\bf e}(0)\f$ term frozen at the initial
    pseudo-inverse. With \f${\bf L}_s^2\f$, whose matrix changes along the motion, the two give different paths.

  The velocity is tracked by a first-order filter of bandwidth \f$\gamma\f$:
  - FO (27): \f$\dot{\bf v}_{des} = \gamma({\bf v} - {\bf v}_c)\f$;
  - FOFF (28): \f$\dot{\bf v}_{des} = {\bf a}_{ff} + \gamma({\bf v} - {\bf v}_c)\f$, with
    \f${\bf a}_{ff} = ({\bf v}_k - {\bf v}_{k-1})/\delta t\f$ the numerical derivative of the velocity law (zero at
    the first call).

  \f$\dot{\bf v}_{des}\f$ is a rate of the camera twist. The value returned is the classical camera acceleration of
  (16)-(24), \f${\bf a} = \dot{\bf v}_{des} - [v_c \times \omega_c;\ 0]\f$, so that the twist of a robot that
  realises \f${\bf a}\f$ exactly follows the filter above.

  \code
  vpServo task; // set up as usual: features, lambda = kp, mu
  vpServoFirstOrderAcceleration fo(task, 8.0);                  // gamma = 8 1/s
  fo.setDecayForm(vpServoFirstOrderAcceleration::PAPER_DECAY, 2.35); // the paper's (26), mu = 2.35 1/s
  fo.setFeedForward(true, 0.05);                                // FOFF, servo period 50 ms
  vpColVector a = fo.computeControlLaw(v_c, t);                 // (26) then (28)
  \endcode
*/
class VISP_EXPORT vpServoFirstOrderAcceleration
{
public:
  //! Where the vanishing \f$e^{-\mu t}{\bf e}(0)\f$ term of (26) enters the law.
  typedef enum {
    VISP_DECAY, //!< vpServo::computeControlLaw(t): through the initial pseudo-inverse, with the task's own mu.
    PAPER_DECAY //!< The paper's (26): inside the current pseudo-inverse, with the mu of setDecayForm().
  } vpDecayForm;

  /*!
    \param task [in] : ViSP task that gives the velocity; kept by reference.
    \param gamma [in] : Gain \f$\gamma > 0\f$ of (27) (1/s). The paper uses 8.
  */
  explicit vpServoFirstOrderAcceleration(vpServo &task, double gamma = 8.0);

  //! Gain \f$\gamma > 0\f$ (1/s) of (27); badValue otherwise.
  void setGamma(double gamma);
  /*!
    \param enable [in] : true for FOFF (28), false for FO (27).
    \param dt [in] : Period between two calls (s), for the numerical derivative of the velocity.
  */
  void setFeedForward(bool enable, double dt = 0.);
  //! Desired feature rate \f$\dot{\bf s}^*\f$ (task dimension), added to the velocity law as in (25). Zero unless set.
  void setDesiredFeatureRate(const vpColVector &s_star_dot);
  /*!
    \param form [in] : Form of (26) used by computeControlLaw(const vpColVector &, double).
    \param mu [in] : Rate \f$\mu \geq 0\f$ (1/s) of PAPER_DECAY; VISP_DECAY uses the task's (vpServo::setMu()).
  */
  void setDecayForm(vpDecayForm form, double mu = 0.);
  //! The form of (26) in use.
  vpDecayForm getDecayForm() const { return decay_form; }
  //! Forgets the previous velocity (the next feed-forward term is zero) and, for PAPER_DECAY, \f${\bf e}(0)\f$.
  void reset();

  /*!
    Velocity from vpServo::computeControlLaw() (25), then the acceleration (27) or (28).
    \exception vpException : dimensionError for a \e v_c that is not 6 long or a task that is not a 6-DoF camera
    task; badValue for a non-finite \e v_c or a non-finite error of the task (a NaN or infinite pose given to its
    features); fatalError for a velocity, feed-forward term or acceleration that is not finite. A refused call
    leaves this object as it was (previous velocity, feed-forward term, \f${\bf e}(0)\f$); the vpServo task itself
    holds what its own computeControlLaw() computed.
  */
  vpColVector computeControlLaw(const vpColVector &v_c);
  //! Velocity from (26) in the form of setDecayForm(), then the acceleration (27) or (28). \e t in [s], from the
  //! start of the task (finite and >= 0, badValue otherwise). Errors as computeControlLaw(const vpColVector &); with
  //! PAPER_DECAY, \f${\bf e}(0)\f$ is the error of the first call that succeeds.
  vpColVector computeControlLaw(const vpColVector &v_c, double t);

  //! Velocity of the first-order law at the last call.
  const vpColVector &getVelocity() const { return v; }
  //! Feed-forward term \f${\bf a}_{ff}\f$ at the last call (zero for FO).
  const vpColVector &getFeedForward() const { return a_ff; }
  //! Gain \f$\gamma\f$ (1/s).
  double getGamma() const { return gamma; }
  //! True for FOFF (28).
  bool hasFeedForward() const { return feedforward; }

private:
  // (27) or (28) from the velocity law; commits the state (and e(0) when keep_e0) only when every output is finite.
  vpColVector accelerationFrom(const vpColVector &v_c, const vpColVector &v_law, bool keep_e0,
                               const vpColVector &e_first);

  vpServo *task;
  double gamma, dt, mu_paper;
  bool feedforward, hasPrevious, has_e0;
  vpDecayForm decay_form;
  vpColVector v, v_prev, a_ff, sd_dot, e0;
};

#endif
