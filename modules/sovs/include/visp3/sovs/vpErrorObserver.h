// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpErrorObserver.h
  \brief Steady-state observer of a task error, its rate and the unexplained part of its acceleration.
*/
#ifndef vpErrorObserver_h
#define vpErrorObserver_h

#include <Eigen/Core>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpConfig.h>

/*!
  \class vpErrorObserver
  \ingroup group_sovs_servo

  \brief Estimates, per component of a task error \f${\bf e}\f$ sampled every \f$T\f$ seconds, the error, its rate
  \f$\dot{\bf e}\f$ and the disturbance \f${\bf d}\f$ in \f$\ddot{\bf e} = {\bf u} + {\bf d}\f$, where \f${\bf u}\f$
  is the part of the error's acceleration that the controller explains (what its command makes of it) and
  \f${\bf d}\f$ what it does not (for a servoing task, the motion of the desired frame that the task is not told).
  vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER runs one.

  \b Model. With \f$d\f$ held between two samples, each component \f$x = (e, \dot e, d)\f$ follows the exact
  discretisation of the chain of integrators \f$\ddot e = u + d\f$, \f$\dot d = 0\f$:
  \f[ x_k = A x_{k-1} + B u_{k-1}, \qquad
      A = \begin{bmatrix} 1 & T & T^2/2 \\ 0 & 1 & T \\ 0 & 0 & 1 \end{bmatrix},\ \
      B = \begin{bmatrix} T^2/2 \\ T \\ 0 \end{bmatrix},\ \ e_k = C x_k,\ C = [1\ 0\ 0]. \f]
  update() predicts with the input \f$u_{k-1}\f$ given by setInput() and corrects with the measured error:
  \f[ \hat x^-_k = A \hat x_{k-1} + B u_{k-1}, \qquad \hat x_k = \hat x^-_k + K \nu_k, \quad
      \nu_k = e_k - \hat e^-_k. \f]

  \b Gain. \f$K\f$ places the eigenvalues of the estimation error dynamics \f$(I - KC)A\f$ at the roots of
  \f$z^3 + c_2 z^2 + c_1 z + c_0\f$: matching the characteristic polynomial of \f$(I - KC)A\f$, whose
  coefficients are affine in \f$K\f$, term by term gives
  \f[ K = \left(1 + c_0,\ \ \frac{3 - 3c_0 - c_1 + c_2}{2T},\ \ \frac{1 + c_0 + c_1 + c_2}{T^2}\right). \f]
  The roots are the images \f$z_i = e^{s_i T}\f$ of the third-order Butterworth pattern
  \f$s_i \in \omega_o\{-1,\ e^{\pm 2i\pi/3}\}\f$ of radius \f$\omega_o\f$ (setBandwidth()), the pole pattern of the
  steady-state Kalman filter of this chain with white noise on \f$\dot d\f$. For a small \f$\omega_o T\f$ the last
  two gains are differences of numbers of order one that are of order \f$(\omega_o T)^2\f$ and
  \f$(\omega_o T)^3\f$; below \f$\omega_o T = 1/2\f$ they are evaluated through \f$\epsilon_i = z_i - 1\f$ (with
  expm1): \f$K = (-(s_1 + s_2 + s_3),\ (s_2 + \frac32 s_3)/T,\ -s_3/T^2)\f$ for the elementary symmetric functions
  \f$s_j\f$ of the \f$\epsilon_i\f$, accurate to rounding at any \f$\omega_o T\f$ (gain()).

  \b Behaviour. The continuous-time limit follows a ramp of \f$d\f$ with the lag
  \f$\tilde d = 2\dot d/\omega_o\f$, and amplifies the measurement noise on \f$\hat d\f$ by
  \f$K_3 \approx \omega_o^3 T\f$: a larger bandwidth tracks a moving disturbance more closely and passes more noise.
  The observer assumes a period of exactly \f$T\f$ between updates and an input that was realised.

  \b Use. initialize() starts the state from a measured error and an estimate of its rate, with \f$\hat d = 0\f$;
  then, at each sample, update() with the new error, and setInput() with the \f$u\f$ that holds until the next one.
  Errors: vpException::badValue for a non-finite input or a bandwidth or period that is not positive,
  vpException::dimensionError for a vector whose size is not that of the state, vpException::notInitialized for
  update() before initialize(), vpException::fatalError for a state that would not be finite, after which the
  observer is reset (isInitialized() is false) and restarts from the next initialize(). A call that throws for a bad
  input leaves the observer as it was. Once initialized, update() and setInput() do not allocate.

  \code
#include <visp3/sovs/vpErrorObserver.h>

int main()
{
  vpErrorObserver observer(15., 0.05); // 15 rad/s, 20 Hz
  Eigen::VectorXd e = Eigen::VectorXd::Constant(1, 0.1), u = Eigen::VectorXd::Zero(1);
  observer.initialize(e, Eigen::VectorXd::Zero(1));
  for (int k = 1; k <= 100; ++k) {
    const double t = 0.05 * k;
    e[0] = 0.1 + 0.5 * t * t; // d = 1 with u = 0
    observer.update(e);
    observer.setInput(u);
  }
  std::cout << "d_hat = " << observer.getDisturbance()[0] << std::endl; // close to 1
}
  \endcode
*/
class VISP_EXPORT vpErrorObserver
{
public:
  /*!
    \param omega_o [in] : Bandwidth \f$\omega_o > 0\f$ (rad/s).
    \param T [in] : Period between two updates (s), \f$T > 0\f$.
  */
  vpErrorObserver(double omega_o = 15., double T = 0.05);

  /*!
    Gain \f$K\f$ placing the eigenvalues of \f$(I - KC)A\f$ at the images of the Butterworth pattern (see the class
    documentation). Throws vpException::badValue unless both arguments are finite and positive.
    \param omega_o [in] : Bandwidth (rad/s).
    \param T [in] : Period (s).
    \return \f$(K_1, K_2, K_3)\f$, in 1, 1/s and 1/s².
  */
  static Eigen::Vector3d gain(double omega_o, double T);

  //! Sets the bandwidth \f$\omega_o > 0\f$ (rad/s), badValue otherwise; the state is kept for the next update().
  void setBandwidth(double omega_o);
  //! Sets the period \f$T > 0\f$ (s), badValue otherwise; the state is kept for the next update().
  void setPeriod(double T);
  //! Bandwidth \f$\omega_o\f$ (rad/s).
  double getBandwidth() const { return omega_o; }
  //! Period \f$T\f$ (s).
  double getPeriod() const { return T; }
  //! Gain \f$K\f$ of the bandwidth and period.
  const Eigen::Vector3d &getGain() const { return K; }

  /*!
    Starts the state from \f$\hat{\bf e} = {\bf e}\f$, \f$\hat{\dot{\bf e}} = \dot{\bf e}\f$, \f$\hat{\bf d} = 0\f$,
    with a zero input; the size of \e e sets the number of components (at least one).
    \param e [in] : Measured error.
    \param e_dot [in] : Estimate of its rate (1/s times the units of e), of the size of \e e.
  */
  void initialize(const Eigen::Ref<const Eigen::VectorXd> &e, const Eigen::Ref<const Eigen::VectorXd> &e_dot);
  //! initialize() from ViSP vectors.
  void initialize(const vpColVector &e, const vpColVector &e_dot);
  /*!
    Predicts over \f$T\f$ with the input of setInput() and \f$\hat{\bf d}\f$ held, then corrects with \e e.
    \param e [in] : Measured error, of the size of the state.
  */
  void update(const Eigen::Ref<const Eigen::VectorXd> &e);
  //! update() from a ViSP vector.
  void update(const vpColVector &e);
  /*!
    The input \f${\bf u}\f$ (units of e per s²) that holds until the next update().
    \param u [in] : Explained part of the error's acceleration, of the size of the state.
  */
  void setInput(const Eigen::Ref<const Eigen::VectorXd> &u);
  //! Forgets the state: isInitialized() is false until the next initialize().
  void reset() { initialized = false; }

  //! True once initialize() was called, and since no reset.
  bool isInitialized() const { return initialized; }
  //! Number of components of the state (0 before the first initialize()).
  Eigen::Index size() const { return e_hat.size(); }
  //! Estimate \f$\hat{\bf e}\f$ of the error.
  const Eigen::VectorXd &getError() const { return e_hat; }
  //! Estimate \f$\hat{\dot{\bf e}}\f$ of the error's rate.
  const Eigen::VectorXd &getErrorDerivative() const { return e_dot_hat; }
  //! Estimate \f$\hat{\bf d}\f$ of the disturbance.
  const Eigen::VectorXd &getDisturbance() const { return d_hat; }
  //! Innovation \f$\nu\f$ of the last update() (zero after initialize()).
  const Eigen::VectorXd &getInnovation() const { return nu; }
  //! Input \f${\bf u}\f$ in use.
  const Eigen::VectorXd &getInput() const { return u; }

private:
  void checkVector(const Eigen::Ref<const Eigen::VectorXd> &x, const char *where, const char *name) const;

  double omega_o, T;
  Eigen::Vector3d K;
  bool initialized;
  Eigen::VectorXd e_hat, e_dot_hat, d_hat, nu, u;
};

#endif
