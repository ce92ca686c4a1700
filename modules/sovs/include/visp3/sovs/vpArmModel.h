// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpArmModel.h
  \brief The small model interface that the joint-space mapping and the computed torque of sovs need of a serial arm.
*/
#ifndef vpArmModel_h
#define vpArmModel_h

#include <Eigen/Core>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpConfig.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>

/*!
  \class vpArmModel
  \ingroup group_sovs_robot

  \brief Kinematic and dynamic model of a serial arm carrying a camera, evaluated at one state \f$(\theta,
  \dot\theta)\f$. The joints are those of one chain, ordered from the base to the camera.

  In the manner of Pinocchio's Model/Data split, update() computes everything at the given state and the getters read
  the results, so one update() serves the whole control step. The quantities, all at the state of the last update():
  - get_fMc(): pose of the camera in the base frame;
  - get_cJc(): camera body Jacobian, \f${\bf v} = {^c}{\bf J}_c \dot\theta\f$ with \f${\bf v}\f$ the camera twist in
    the camera frame. It is the product \f$\mathbb{A}{\bf J}\f$ of (21);
  - get_c_a_drift(): the classical camera acceleration (camera frame) when \f$\ddot\theta = 0\f$, so that
    \f${\bf a} = {^c}{\bf J}_c\ddot\theta + {\bf a}_{drift}\f$. Since \f$\dot{\bf v} = {\bf a} + [v\times\omega;\ 0]\f$,
    \f${\bf a}_{drift} = \frac{d}{dt}(\mathbb{A}{\bf J})\dot\theta - [v\times\omega;\ 0]\f$: this is the
    \f$\mathbb{A}\dot{\bf J}\dot\theta + \dot{\mathbb{A}}{\bf J}\dot\theta\f$ term that (22) needs, with the
    classical-acceleration correction;
  - get_M(): joint-space inertia matrix \f${\bf M}(\theta)\f$;
  - get_h(): bias forces \f${\bf C}(\theta,\dot\theta)\dot\theta + {\bf G}(\theta)\f$;
  - get_friction(): \f${\bf F}_v\dot\theta + {\bf F}_c\,\mathrm{sign}(\dot\theta)\f$.

  A derived class implements the Eigen interface (update() on Eigen::Ref vectors, getters returning references to
  its results), which a control loop calls without a copy. The vpColVector and vpMatrix overloads copy the same
  values into ViSP types; a derived class that overrides a getter brings them back into scope with
  `using vpArmModel::get_cJc;` (and so on).
*/
class VISP_EXPORT vpArmModel
{
public:
  //! A 6 x nq() matrix: a camera Jacobian.
  typedef Eigen::Matrix<double, 6, Eigen::Dynamic> Matrix6X;
  //! A camera twist or acceleration (linear, angular).
  typedef Eigen::Matrix<double, 6, 1> Vector6;
  //! A read-only joint vector: binds to an Eigen::VectorXd or to an Eigen::Map of a vpColVector without a copy.
  typedef Eigen::Ref<const Eigen::VectorXd> ConstVectorRef;

  virtual ~vpArmModel() = default;

  //! Number of joints.
  virtual unsigned int nq() const = 0;
  //! Evaluates the model at joint positions \e q (rad) and velocities \e dq (rad/s), both of size nq().
  virtual void update(const ConstVectorRef &q, const ConstVectorRef &dq) = 0;

  //! Camera pose in the base frame at the last update().
  virtual const vpHomogeneousMatrix &get_fMc() const = 0;
  //! Camera Jacobian \f${^c}{\bf J}_c\f$ (6 x nq()) in the camera frame at the last update().
  virtual const Matrix6X &get_cJc() const = 0;
  //! Drift \f${\bf a}(\ddot\theta = 0)\f$: the classical camera acceleration (m/s², rad/s²) at zero joint acceleration,
  //! camera frame.
  virtual const Vector6 &get_c_a_drift() const = 0;
  //! Joint-space inertia matrix \f${\bf M}(\theta)\f$ (nq() x nq()).
  virtual const Eigen::MatrixXd &get_M() const = 0;
  //! Bias forces \f${\bf C}\dot\theta + {\bf G}\f$ (N·m).
  virtual const Eigen::VectorXd &get_h() const = 0;
  //! Friction torques \f${\bf F}_v\dot\theta + {\bf F}_c\,\mathrm{sign}(\dot\theta)\f$ (N·m).
  virtual const Eigen::VectorXd &get_friction() const = 0;

  //! vpColVector front end of update(): \e q (rad) and \e dq (rad/s), both of size nq().
  void update(const vpColVector &q, const vpColVector &dq);
  //! \param cJc [out] : get_cJc() as a 6 x nq() vpMatrix.
  void get_cJc(vpMatrix &cJc) const;
  //! \param a_drift [out] : get_c_a_drift() as a vpColVector of 6 values (m/s², rad/s²).
  void get_c_a_drift(vpColVector &a_drift) const;
  //! \param M [out] : get_M() as an nq() x nq() vpMatrix.
  void get_M(vpMatrix &M) const;
  //! \param h [out] : get_h() as a vpColVector (N·m).
  void get_h(vpColVector &h) const;
  //! \param friction [out] : get_friction() as a vpColVector (N·m).
  void get_friction(vpColVector &friction) const;
};

/*!
  \class vpStoredArmModel
  \ingroup group_sovs_robot

  \brief A vpArmModel that keeps its results: update() writes them into the protected members below, and the
  getters return references to them.

  This is the data half of the Model/Data split held once, for every model that computes its own results
  (vpMujocoArmModel, an analytic model of one's own arm). A model that forwards another model's results, in another
  frame say, derives from vpArmModel directly.
*/
class VISP_EXPORT vpStoredArmModel : public vpArmModel
{
public:
  const vpHomogeneousMatrix &get_fMc() const override { return fMc; }
  const Matrix6X &get_cJc() const override { return cJc; }
  const Vector6 &get_c_a_drift() const override { return c_a_drift; }
  const Eigen::MatrixXd &get_M() const override { return M; }
  const Eigen::VectorXd &get_h() const override { return h; }
  const Eigen::VectorXd &get_friction() const override { return friction; }
  using vpArmModel::get_c_a_drift;
  using vpArmModel::get_cJc;
  using vpArmModel::get_friction;
  using vpArmModel::get_h;
  using vpArmModel::get_M;

protected:
  //! Results for \e nq joints at rest: the pose the identity, the Jacobian, drift, inertia, bias and friction zero.
  explicit vpStoredArmModel(unsigned int nq = 0) { resizeResults(nq); }
  //! Sizes the results for \e nq joints and sets them as the constructor does.
  void resizeResults(unsigned int nq);

  vpHomogeneousMatrix fMc;  //!< Camera pose in the base frame.
  Matrix6X cJc;             //!< Camera Jacobian, 6 x nq().
  Vector6 c_a_drift;        //!< Drift, the classical camera acceleration at zero joint acceleration.
  Eigen::MatrixXd M;        //!< Joint-space inertia matrix.
  Eigen::VectorXd h;        //!< Bias forces.
  Eigen::VectorXd friction; //!< Friction torques.
};

#endif
