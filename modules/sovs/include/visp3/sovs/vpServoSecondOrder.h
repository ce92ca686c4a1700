/*!
  \file vpServoSecondOrder.h
  \brief Second-order (acceleration-level) visual servoing task, modelled on vpServo.
*/
#ifndef vpServoSecondOrder_h
#define vpServoSecondOrder_h

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <visp3/sovs/vpBasicFeatureSecondOrder.h>
#include <visp3/vs/vpServo.h>

/*!
  \class vpServoSecondOrder
  \ingroup group_sovs_servo

  \brief Turns visual features into a camera \b acceleration, the law (20) of Ribeiro et al.

  With the error \f${\bf e} = {\bf s} - {\bf s}^*\f$ and the second-order model (16), imposing the critically damped
  (or any PD) error dynamics (19), \f$\ddot{\bf e} + k_d \dot{\bf e} + k_p {\bf e} = 0\f$, gives
  \f[ {\bf a} = \widehat{\bf L}_s^+ \left(\ddot{\bf s}^* - k_d \dot{\bf e} - k_p {\bf e}
      - {\bf L}_s \begin{bmatrix} v \times \omega \\ 0 \end{bmatrix} - \dot{\widehat{\bf L}}_s {\bf v}\right), \f]
  the classical camera acceleration in the camera frame: linear part = acceleration of the camera origin, angular part
  = angular acceleration. The twist rate that a velocity-controlled robot integrates is
  \f$\dot{\bf v} = {\bf a} + [v \times \omega;\ 0]\f$ (see vpCameraVelocityIntegrator).

  \f$\widehat{\bf L}_s\f$ is chosen by setInteractionMatrixType(), as in vpServo (the paper's \f${\bf G}^1, {\bf G}^2,
  {\bf G}^3\f$ of section III-A-2):
  - vpServo::CURRENT: \f$\widehat{\bf L}_s = {\bf L}_s\f$, \f$\dot{\widehat{\bf L}}_s = \dot{\bf L}_s\f$ (default);
  - vpServo::DESIRED: \f$\widehat{\bf L}_s = {\bf L}_{s^*}\f$, computed from the desired features at every call, and
    \f$\dot{\widehat{\bf L}}_s = 0\f$ (for a fixed \f${\bf s}^*\f$ it is constant);
  - vpServo::MEAN: \f$\widehat{\bf L}_s = \frac12({\bf L}_s + {\bf L}_{s^*})\f$,
    \f$\dot{\widehat{\bf L}}_s = \frac12 \dot{\bf L}_s\f$.

  \f${\bf L}_s\f$ in the Coriolis term is always the current one. The error derivative \f$\dot{\bf e}\f$ is estimated
  as chosen with setErrorDerivative() (section III-B):
  - ERROR_DERIVATIVE_LV: \f$\dot{\bf e} = {\bf L}_s {\bf v}\f$ (the default, exact for a fixed \f${\bf s}^*\f$);
  - ERROR_DERIVATIVE_LV_MINUS_SDOT: \f$\dot{\bf e} = {\bf L}_s {\bf v} - \dot{\bf s}^*\f$ (exact when tracking);
  - ERROR_DERIVATIVE_FINITE_DIFFERENCE: \f$\dot{\bf e}_k = ({\bf e}_k - {\bf e}_{k-1})/\delta t\f$; the first call,
    which has no previous error, uses \f${\bf L}_s{\bf v} - \dot{\bf s}^*\f$.

  The pseudo-inverse goes through the 6x6 normal matrix \f$\widehat{\bf L}_s^\top\widehat{\bf L}_s\f$: a
  Cholesky solve when it is well conditioned, otherwise its eigen decomposition, dropping the singular values below
  setPseudoInverseThreshold() times the largest one, so the command stays finite where \f$\widehat{\bf L}_s\f$
  loses rank (a rotation of \f$\pi\f$ for the quaternion features).

  After the features have been added, computeControlLaw(const vpColVector &, vpColVector &) does not allocate.

  \code
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

int main()
{
  vpHomogeneousMatrix cdMc(0.1, -0.2, 0.3, 0.2, -0.1, 0.4);
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  t.buildFrom(cdMc);
  q.buildFrom(cdMc);

  vpServoSecondOrder task;
  task.addFeature(t); // s* = 0
  task.addFeature(q);
  task.setGains(11.56, 6.8);

  vpColVector v(6, 0.); // current camera twist
  vpColVector a = task.computeControlLaw(v);
  std::cout << "camera acceleration: " << a.t() << std::endl;
}
  \endcode
*/
class VISP_EXPORT vpServoSecondOrder
{
public:
  //! How the error derivative \f$\dot{\bf e}\f$ multiplied by \f$k_d\f$ is obtained.
  typedef enum {
    ERROR_DERIVATIVE_LV,               //!< \f${\bf L}_s {\bf v}\f$.
    ERROR_DERIVATIVE_LV_MINUS_SDOT,    //!< \f${\bf L}_s {\bf v} - \dot{\bf s}^*\f$.
    ERROR_DERIVATIVE_FINITE_DIFFERENCE //!< \f$({\bf e}_k - {\bf e}_{k-1})/\delta t\f$.
  } vpErrorDerivativeType;

  vpServoSecondOrder();
  vpServoSecondOrder(const vpServoSecondOrder &) = delete;
  vpServoSecondOrder &operator=(const vpServoSecondOrder &) = delete;

  /*!
    Adds a feature and its desired value. Both are kept by reference and must outlive the task; their values are read
    at each computeControlLaw().
    \param s [in] : Current feature.
    \param s_star [in] : Desired feature, of the same dimension.
    \param select [in] : Components of the feature used in the task.
  */
  void addFeature(vpBasicFeatureSecondOrder &s, vpBasicFeatureSecondOrder &s_star,
                  unsigned int select = vpBasicFeature::FEATURE_ALL);
  //! Adds a feature whose desired value is zero.
  void addFeature(vpBasicFeatureSecondOrder &s, unsigned int select = vpBasicFeature::FEATURE_ALL);

  void setInteractionMatrixType(const vpServo::vpServoIteractionMatrixType &type);
  /*!
    \param kp [in] : Proportional gain \f$k_p \geq 0\f$ (1/s²). The paper uses 11.56.
    \param kd [in] : Derivative gain \f$k_d \geq 0\f$ (1/s). The paper uses 6.8.
  */
  void setGains(double kp, double kd);
  /*!
    \param type [in] : Estimator of \f$\dot{\bf e}\f$.
    \param dt [in] : Period between two calls to computeControlLaw() (s), needed by the finite difference only.
  */
  void setErrorDerivative(vpErrorDerivativeType type, double dt = 0.);
  //! Desired feature rate \f$\dot{\bf s}^*\f$ (task dimension). Zero unless set.
  void setDesiredFeatureRate(const vpColVector &s_star_dot);
  //! Desired feature acceleration \f$\ddot{\bf s}^*\f$ (task dimension). Zero unless set.
  void setDesiredFeatureAcceleration(const vpColVector &s_star_ddot);
  //! Relative threshold on the singular values kept by the pseudo-inverse (default 1e-6).
  void setPseudoInverseThreshold(double threshold);
  //! Forgets the previous error, so that the next finite difference restarts.
  void resetErrorDerivative();

  /*!
    Computes the camera acceleration (20).
    \param v [in] : Current camera twist \f$(v, \omega)\f$ in the camera frame (m/s, rad/s).
    \return Camera acceleration (m/s², rad/s²) in the camera frame.
  */
  vpColVector computeControlLaw(const vpColVector &v);
  //! Same as computeControlLaw(const vpColVector &), writing into \e a (resized to 6 if needed) without allocating.
  void computeControlLaw(const vpColVector &v, vpColVector &a);

  unsigned int getDimension() const { return dim; }
  vpColVector getError() const;
  vpColVector getErrorDerivative() const;
  //! Current \f${\bf L}_s\f$ of the last call.
  vpMatrix getInteractionMatrix() const;
  //! \f$\widehat{\bf L}_s\f$ used for the inversion at the last call.
  vpMatrix getInteractionMatrixEstimate() const;
  //! \f$\dot{\widehat{\bf L}}_s\f$ of the last call.
  vpMatrix getInteractionMatrixDerivative() const;
  vpMatrix getPseudoInverse() const;
  unsigned int getRank() const { return rank; }
  double getKp() const { return kp; }
  double getKd() const { return kd; }
  vpErrorDerivativeType getErrorDerivativeType() const { return edotType; }
  vpServo::vpServoIteractionMatrixType getInteractionMatrixType() const { return lType; }

  void print(std::ostream &os = std::cout) const;

private:
  typedef Eigen::Matrix<double, Eigen::Dynamic, 6> MatrixX6;
  typedef Eigen::Matrix<double, 6, 6> Matrix6;
  typedef Eigen::Matrix<double, 6, 1> Vector6;

  struct Entry {
    vpBasicFeatureSecondOrder *s;
    vpBasicFeatureSecondOrder *s_star; // the user's, or a zero feature owned by the task
    unsigned int select;
    unsigned int dim;
  };

  void addEntry(vpBasicFeatureSecondOrder &s, vpBasicFeatureSecondOrder *s_star, unsigned int select);
  void resize();
  void pseudoInverse(); // fills Lp and rank from L_hat

  std::vector<Entry> features;
  std::vector<std::unique_ptr<vpBasicFeatureSecondOrder>> ownedDesired;
  unsigned int dim;
  vpServo::vpServoIteractionMatrixType lType;
  vpErrorDerivativeType edotType;
  double kp, kd, dt_fd, threshold;
  bool hasPrevious;
  unsigned int rank;

  Eigen::VectorXd e, e_prev, e_dot, sd_dot, sd_ddot, rhs, values, values_star;
  MatrixX6 L, L_dot, L_star, L_star_dot, L_hat, L_hat_dot;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Lp;
  Eigen::LLT<Matrix6> llt;
  Eigen::SelfAdjointEigenSolver<Matrix6> eig;
};

#endif
