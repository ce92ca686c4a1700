// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpPoseFilter.h
  \brief Filter of a measured camera-to-object pose that predicts with the camera's own motion.
*/
#ifndef vpPoseFilter_h
#define vpPoseFilter_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpConfig.h>
#include <visp3/core/vpHomogeneousMatrix.h>

/*!
  \class vpPoseFilter
  \ingroup group_sovs_servo

  \brief Removes the noise of a measured pose \f${^c}{\bf M}_o\f$ where it enters, using what the controller knows
  exactly: its own motion. Usable in front of any PBVS task (vpServo, vpServoSecondOrder, vpPBVSVelocityController).

  A filter on the error alone cannot tell measurement noise from the target's motion, and buys smoothness with lag.
  This one predicts the pose between measurements from the camera twist \f${\bf v}\f$ and the commanded classical
  acceleration \f${\bf a}\f$ (both in the camera frame), which a velocity- or torque-controlled robot realises, and
  pulls the prediction toward each new measurement with the gain of a Kalman filter.

  \b State. The camera pose in the object frame, \f${^o}{\bf M}_c = ({\bf R}, {\bf p})\f$, in which the paper's noise
  model of section III is exact: isotropic noise \f$\sigma_t\f$ on the camera position and \f$\sigma_r\f$ on its
  orientation, independent (the noise on \f${^c}{\bf t}_o\f$ would instead carry \f$\sigma_r\f$ times the distance).
  With the constant-velocity model the state also holds the drift \f$\boldsymbol\delta = (\delta_p, \delta_R)\f$ that
  the object's motion adds to the rate of \f$({\bf p}, {\bf R})\f$, in \f$o\f$.

  \b Prediction (predict()) over \f$\delta t\f$, with \f$\dot{\bf v} = {\bf a} + [v \times \omega;\ 0]\f$ held:
  \f[ {^o}{\bf M}_c \leftarrow {^o}{\bf M}_c\ \exp\!\left(\delta t\, {\bf v} + \tfrac{\delta t^2}{2} \dot{\bf v}\right),
      \qquad {\bf p} \leftarrow {\bf p} + \delta t\, \delta_p, \quad
      {\bf R} \leftarrow \exp(\delta t\, \delta_R)\, {\bf R}, \f]
  the exponential of SE(3) (as vpExponentialMap::direct()), exact to second order in \f$\delta t\f$ for the camera;
  \f$\boldsymbol\delta = 0\f$ for the static object.

  \b Correction (correct()) by the innovations \f$\delta{\bf p} = {\bf p}_m - {\bf p}\f$ and
  \f$\delta\theta = \log({\bf R}_m {\bf R}^\top)\f$ (both in \f$o\f$):
  \f[ {\bf p} \leftarrow {\bf p} + k_t\, \delta{\bf p}, \quad {\bf R} \leftarrow \exp(k_r\, \delta\theta)\, {\bf R},
      \quad \delta_p \leftarrow \delta_p + k'_t\, \delta{\bf p}, \quad \delta_R \leftarrow \delta_R + k'_r\,
      \delta\theta. \f]
  The gains are those of a Kalman filter per axis: the position and the orientation each have a scalar variance
  (2x2 with the drift), which grows in predict() by the process noise and shrinks in correct() by the measurement
  noise \f$\sigma^2\f$. From a reset the first measurement is taken as it is (gain 1), the next ones are averaged with
  a gain falling as \f$1/n\f$ toward the steady state
  \f[ k_\infty = \frac{\rho}{1 + \rho}, \qquad \rho = \frac{\lambda + \sqrt{\lambda^2 + 4\lambda}}{2},
      \qquad \lambda = \frac{q^2 T}{\sigma^2} \f]
  for measurements every \f$T\f$ seconds and a process noise \f$q\f$, the random walk of the prediction error (in
  m/\f$\sqrt{\rm s}\f$ or rad/\f$\sqrt{\rm s}\f$). With an exact prediction the filtered error is then
  \f$\sqrt{k_\infty / (2 - k_\infty)}\f$ times the measurement's, and a prediction drifting at \f$b\f$ (a twist
  error, say) lags by \f$b\,T / k_\infty\f$.

  \b Defaults: \f$\sigma_t\f$ = 0.5 cm and \f$\sigma_r\f$ = 0.5 deg, the paper's, and \f$q = \sigma / 10\f$ per
  \f$\sqrt{\rm s}\f$ (0.5 mm/\f$\sqrt{\rm s}\f$, 0.05 deg/\f$\sqrt{\rm s}\f$): at 20 Hz \f$\lambda = 5 \cdot
  10^{-4}\f$, \f$k_\infty = 0.022\f$, a steady error 0.11 times the measurement's and a lag of 2.3 s times \f$b\f$. A
  small gain costs no lag as long as the prediction is right, which it is for a robot that realises the commanded
  acceleration; a larger \f$q\f$ (\f$q = \sigma\f$ gives \f$k_\infty = 0.2\f$) follows an imperfect prediction
  more closely and passes more of the measurement noise to the command.
setMeasurementNoise() and setProcessNoise() change them.

  \b Constant-velocity \b object (CONSTANT_VELOCITY_OBJECT). For a moving target the drift is estimated as well,
  under a white-noise rate of spectral density \f$s^2\f$ (setObjectAccelerationNoise(); defaults \f$s_t\f$ = 0.02
  m/s\f$^2\f$ per \f$\sqrt{\rm Hz}\f$ and \f$s_r\f$ = 0.01 rad/s\f$^2\f$ per \f$\sqrt{\rm Hz}\f$, a drift that wanders
by 2 cm/s and 0.6 deg/s in a second); it starts at zero with the variance that this noise builds in one second. Position
  and orientation are kept apart: the drift is exact for an object that translates at a constant velocity, and for a
  rotating one seen from a constant relative pose; when the camera moves relative to a rotating object, the lever arm
  \f$\omega_o \times \dot{\bf p}\f$ makes the position drift vary.

  \b What \b it \b assumes: a static object (or one of constant drift with CONSTANT_VELOCITY_OBJECT), calibrated
  kinematics (the twist given to predict() is the camera's, in the camera frame; its error acts as the process noise),
  a robot that realises the commanded acceleration, and measurement errors independent from one image to the next.
  The output is on SE(3) at every step: the rotation is kept as a unit quaternion, normalised after each update.

  \b Lost \b measurement. Call reset() when an image gives no pose: the filter forgets its state, predict() does
  nothing until the next correct(), which starts again from that measurement.

  Errors: vpException::dimensionError for a twist or acceleration that is not 6 long, vpException::badValue for a
  non-finite value, a measurement that is not a rotation or a noise that is not positive, vpException::notInitialized
  for get_cMo() before the first measurement, vpException::fatalError for a step whose state would not be finite (a
  measurement or a motion of 1e300 m, say). A call that throws leaves the filter as it was: state, variances, gains,
  isInitialized() and get_cMo().
  predict() and correct() do not allocate.

  \code
#include <visp3/core/vpExponentialMap.h>
#include <visp3/sovs/vpPoseFilter.h>

int main()
{
  vpPoseFilter filter; // static object, the paper's noise at 20 Hz
  const double dt = 0.05;
  vpColVector v(6, 0.), a(6, 0.);
  v[0] = 0.1; // the camera moves at 10 cm/s along its x axis
  vpHomogeneousMatrix cMo(0., 0., 1., 0., 0., 0.);
  for (int k = 0; k < 20; ++k) {
    const vpHomogeneousMatrix cMo_filtered = filter.correct(cMo); // here, a noisy measurement
    // ... features from cMo_filtered, a = task.computeControlLaw(v) ...
    filter.predict(v, a, dt); // to the next image
    cMo = vpExponentialMap::direct(v, dt).inverse() * cMo;
  }
  std::cout << filter.get_cMo() << std::endl;
}
  \endcode
*/
class VISP_EXPORT vpPoseFilter
{
public:
  //! How the object moves between measurements. The fixed underlying type lets the setter refuse an unknown value.
  typedef enum : int {
    STATIC_OBJECT,           //!< The object is fixed in the world (default).
    CONSTANT_VELOCITY_OBJECT //!< The object moves; the filter estimates the drift its motion adds to the pose.
  } vpObjectMotionModel;

  //! A filter for an object that moves as \e model says, waiting for its first measurement.
  explicit vpPoseFilter(vpObjectMotionModel model = STATIC_OBJECT);

  /*!
    \param sigma_t [in] : Standard deviation of the measured camera position, per axis (m, > 0). Default 0.005.
    \param sigma_r [in] : Standard deviation of the measured orientation, per axis (rad, > 0). Default 0.5 deg.
  */
  void setMeasurementNoise(double sigma_t, double sigma_r);
  /*!
    \param q_t [in] : Random walk of the position prediction error (m/sqrt(s), > 0). Default 0.0005.
    \param q_r [in] : Random walk of the orientation prediction error (rad/sqrt(s), > 0). Default 0.05 deg.
  */
  void setProcessNoise(double q_t, double q_r);
  /*!
    For CONSTANT_VELOCITY_OBJECT: spectral density of the white-noise rate of the drift.
    \param s_t [in] : Linear (m/s² per sqrt(Hz), > 0). Default 0.02.
    \param s_r [in] : Angular (rad/s² per sqrt(Hz), > 0). Default 0.01.
  */
  void setObjectAccelerationNoise(double s_t, double s_r);
  //! Changes the model of the object's motion; the filter restarts (reset()).
  void setObjectMotionModel(vpObjectMotionModel model);

  /*!
    Propagates the pose over the next \e dt seconds with the camera's motion (nothing before the first measurement).
    \param v [in] : Camera twist \f$(v, \omega)\f$ at the start of the interval, in the camera frame (m/s, rad/s).
    \param a [in] : Classical camera acceleration commanded over the interval, in the camera frame (m/s², rad/s²).
    \param dt [in] : Duration (s, > 0).
  */
  void predict(const vpColVector &v, const vpColVector &a, double dt);
  /*!
    Corrects the pose toward a measurement, or starts from it after a reset().
    \param cMo [in] : Measured pose of the object in the camera frame.
    \return The filtered \f${^c}{\bf M}_o\f$.
  */
  const vpHomogeneousMatrix &correct(const vpHomogeneousMatrix &cMo);
  //! Forgets the state: call it when a measurement is lost.
  void reset();

  //! True once a measurement has been taken since the last reset().
  bool isInitialized() const { return initialized; }
  //! The filtered pose of the object in the camera frame.
  const vpHomogeneousMatrix &get_cMo() const;
  //! The object's twist \f$(u_o, \omega_o)\f$ in its own frame that the drift stands for, \f$\delta_R = -\omega_o\f$
  //! and \f$\delta_p = -u_o - \omega_o \times {\bf p}\f$ (m/s, rad/s); zero for STATIC_OBJECT.
  vpColVector getObjectVelocity() const;
  //! Position gain \f$k_t\f$ of the last correct() (1 for the first measurement after a reset).
  double getTranslationGain() const { return gain_t; }
  //! Orientation gain \f$k_r\f$ of the last correct().
  double getRotationGain() const { return gain_r; }
  //! How the object is assumed to move.
  vpObjectMotionModel getObjectMotionModel() const { return model; }

private:
  typedef Eigen::Matrix<double, 6, 1> Vector6;

  // Variances of one group (position or orientation): (pose, object velocity) per axis.
  struct Group {
    Eigen::Matrix2d P;
    double sigma, q, s; // measurement noise, process noise, object acceleration noise
  };

  void predictVariance(Group &g, double dt) const;
  // Kalman update of a group: returns the gains on the pose and on the object velocity.
  Eigen::Vector2d correctVariance(Group &g) const;
  void initializeVariance(Group &g) const;
  void writeOutput();
  // Throws fatalError unless the candidate state is finite.
  static void checkState(const char *where, const Eigen::Vector3d &p, const Eigen::Quaterniond &q,
                         const Vector6 &drift_new, const Group &pos, const Group &ori);

  vpObjectMotionModel model;
  bool initialized;
  Eigen::Quaterniond q_oc; // orientation of the camera in the object frame
  Eigen::Vector3d p_oc;    // position of the camera in the object frame
  Vector6 drift;           // rate of (p, R) due to the object's motion, in the object frame
  Group position, orientation;
  double gain_t, gain_r;
  vpHomogeneousMatrix cMo_filtered;
};

#endif
