/*!
  \file vpComputedTorque.h
  \brief From a camera acceleration to joint accelerations (21)-(23) and joint torques by computed torque (24).
*/
#ifndef vpComputedTorque_h
#define vpComputedTorque_h

#include <Eigen/Core>

#include <visp3/core/vpColVector.h>
#include <visp3/sovs/vpArmModel.h>

/*!
  \class vpComputedTorque
  \ingroup group_sovs_robot

  \brief Resolves a commanded classical camera acceleration \f${\bf a}\f$ into the joint acceleration that realises
  it, then into joint torques with the controller's model of the arm.

  \b Joint acceleration. With \f${\bf a} = {^c}{\bf J}_c\ddot\theta + {\bf a}_{drift}\f$ (see vpArmModel), the
  minimum-norm solution plus a null-space term for redundant arms is
  \f[ \ddot\theta = {^c}{\bf J}_c^+ ({\bf a} - {\bf a}_{drift})
      + ({\bf I} - {^c}{\bf J}_c^+ {^c}{\bf J}_c)\,\ddot\theta_0, \qquad
      \ddot\theta_0 = -k_{null}\,\dot\theta - k_{posture}(\theta - \theta_{rest}), \f]
  (23) with the drift term that (22) as printed leaves out. \f$\ddot\theta_0\f$ damps the self-motion of the
  seventh joint (default \f$k_{null}\f$ = 10 1/s) and, if a rest posture is set, pulls towards it
  (default \f$k_{posture}\f$ = 0); it does not disturb the camera since it lies in the null space of
  \f${^c}{\bf J}_c\f$. The pseudo-inverse is damped near singular configurations (damping \f$\lambda^2\f$ added to
  the smallest singular values only, see setDamping()).

  \b Torque (24): \f$\tau = {\bf M}\ddot\theta + {\bf h} + {\bf F}_v\dot\theta + {\bf
  F}_c\,\mathrm{sign}(\dot\theta)\f$, all from the model given here, which may differ from the simulated plant.
*/
class VISP_EXPORT vpComputedTorque
{
public:
  //! \param model [in] : The controller's model of the arm; kept by reference.
  explicit vpComputedTorque(vpArmModel &model);

  void setNullSpaceDamping(double k_null);
  void setRestPosture(const Eigen::VectorXd &q_rest, double k_posture);
  //! Damping of the Jacobian pseudo-inverse (default 1e-4); 0 gives the plain pseudo-inverse.
  void setDamping(double lambda);

  /*!
    Updates the model at \f$(\theta, \dot\theta)\f$ and computes \f$\ddot\theta\f$ and \f$\tau\f$ for the camera
    acceleration \e a. Does not allocate once sized.
    \param q [in] : Joint positions (rad).
    \param dq [in] : Joint velocities (rad/s).
    \param a [in] : Commanded classical camera acceleration in the camera frame (m/s², rad/s²).
    \param tau [out] : Joint torques (N·m).
  */
  void compute(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const vpArmModel::Vector6 &a, Eigen::VectorXd &tau);
  /*!
    Same as compute(), without the model update: for a control step that has already called
    getModel().update(q, dq) to evaluate its control law on \f${^f}{\bf M}_c\f$ and \f${^c}{\bf J}_c\f$, so that the
    model is evaluated once per step.
    \warning The model must have been updated at this \e q, \e dq; only the sizes and finiteness are checked.
  */
  void computeFromUpdatedModel(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const vpArmModel::Vector6 &a,
                               Eigen::VectorXd &tau);
  //! vpColVector front end of compute(); throws on size mismatch.
  vpColVector compute(const vpColVector &q, const vpColVector &dq, const vpColVector &a);

  //! Joint acceleration of the last compute().
  const Eigen::VectorXd &getJointAcceleration() const { return ddq; }
  //! Camera twist \f${^c}{\bf J}_c\dot\theta\f$ at the state of the last compute().
  const vpArmModel::Vector6 &getCameraVelocity() const { return v; }
  vpArmModel &getModel() { return model; }

private:
  void resolve(const Eigen::VectorXd &q, const Eigen::VectorXd &dq, const vpArmModel::Vector6 &a, Eigen::VectorXd &tau);

  vpArmModel &model;
  double k_null, k_posture, lambda;
  Eigen::VectorXd q_rest, ddq, ddq0;
  vpArmModel::Vector6 v;
  Eigen::MatrixXd Jp, N;
};

#endif
