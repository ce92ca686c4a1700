// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpMujocoArmModel.h
  \brief vpArmModel of a serial arm read from an MJCF file, evaluated with MuJoCo.
*/
#ifndef vpMujocoArmModel_h
#define vpMujocoArmModel_h

#include <string>
#include <vector>

#include <Eigen/Core>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpMujocoPtr.h>
#include <visp3/sovs/vpArmModel.h>

/*!
  \class vpMujocoArmModel
  \ingroup group_robot_mujoco

  \brief Kinematics and rigid-body dynamics of a serial arm with a camera, from an MJCF file.

  The arm is any chain of hinge or slide joints (one DoF each, \f$n\f$ joints); the camera is an MJCF \c site whose
  frame is the camera optical frame in the ViSP convention (z along the optical axis, x right, y down). The arm's
  joints are those on the path from the root body (the child of the world that carries the camera) down to the
  camera site's body, in that order: joints of other branches (a gripper's fingers, an object) are not the arm's,
  and the model holds them at the file's \c qpos0. Actuators on the arm's joints must be torque sources
  (<tt>\<motor\></tt>): a <tt>\<position\></tt> or <tt>\<velocity\></tt> servo would pull its joint towards its
  set point inside the physics whatever torque a controller commands, and is refused. The class
  owns its own \c mjModel and \c mjData: it is meant to be the \e controller's model, built from the same file as the
  simulated plant (vpSimulatorMujocoArm) and possibly perturbed with setMassScale() or setFrictionScale() so that
  a model mismatch can be studied.

  update() evaluates, at \f$(\theta, \dot\theta)\f$ and with MuJoCo's own recursive algorithms:
  - \f${^f}{\bf M}_c\f$, from the forward kinematics (\c mj_kinematics);
  - the camera body Jacobian. With \f${^f}{\bf J}_p, {^f}{\bf J}_r\f$ the site Jacobians of \c mj_jacSite (linear
    velocity of the camera origin and angular velocity, both in the base frame),
    \f[ {^c}{\bf J}_c = \begin{bmatrix} {^f}{\bf R}_c^T\,{^f}{\bf J}_p \\ {^f}{\bf R}_c^T\,{^f}{\bf J}_r
    \end{bmatrix}, \qquad {\bf v} = (\upsilon, \omega) = {^c}{\bf J}_c\,\dot\theta, \f]
    which is \f$\mathbb{A}{\bf J}\f$ of (21) in ViSP's (translation, rotation) order;
  - the drift \f${\bf a}_{drift}\f$, the classical camera acceleration at \f$\ddot\theta = 0\f$: linear part
    \f${^f}{\bf R}_c^T\,\ddot{\bf p}\f$ with \f${\bf p}\f$ the camera origin in the base frame, angular part
    \f${^f}{\bf R}_c^T\dot\omega\f$. MuJoCo 2.2 has no \c mj_jacDot; with \f$\ddot\theta = 0\f$ the spatial
    acceleration \f$\dot{\bf J}\dot\theta\f$ of each body is its parent's plus \c cdof_dot \f$\dot\theta\f$, the
    forward pass of \c mj_rnePostConstraint (computed here without the interaction forces that function adds), and
    \c mj_objectAcceleration turns it into the classical acceleration of the site. MuJoCo seeds that recursion with
    \f$-{\bf g}\f$ at the root (so that accelerometers read the specific force); it is removed here:
    \f${\bf a}_{drift,\upsilon} = {\bf a}_{mj,\upsilon} + {^f}{\bf R}_c^T{\bf g}\f$;
  - \f${\bf M}(\theta)\f$ from the composite rigid-body algorithm (\c mj_crb, \c mj_fullM), joint armature included;
  - \f${\bf h} = {\bf C}\dot\theta + {\bf G}\f$ from the recursive Newton-Euler algorithm at zero acceleration
    (\c mj_rne);
  - the friction \f${\bf F}_v\dot\theta + {\bf F}_c\,\mathrm{sign}(\dot\theta)\f$, \f$\mathrm{sign}(0) = 0\f$, with
    \f${\bf F}_v, {\bf F}_c\f$ defaulting to the MJCF joint \c damping and \c frictionloss.

  Velocity and torque limits come from the file: a custom numeric \c sovs_velocity_limit (rad/s or m/s, one per
  joint) and the motor actuators on each joint (N·m or N): gear times the smaller of the gain times the
  \c ctrlrange bound and the \c forcerange bound. Missing ones are infinite.

  \code
  #include <visp3/robot_mujoco/vpMujocoArmModel.h>
  #include <visp3/sovs/vpComputedTorque.h>

  int main()
  {
    vpMujocoArmModel model(vpArmDescription::gen3());
    model.setMassScale(1.05); // the controller believes the arm 5 % heavier than it is
    vpComputedTorque ct(model);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7), dq = Eigen::VectorXd::Zero(7), tau;
    vpArmModel::Vector6 a;
    a << 0.1, 0, 0, 0, 0, 0.2; // m/s², rad/s², camera frame
    ct.compute(q, dq, a, tau);
  }
  \endcode
*/
class VISP_EXPORT vpMujocoArmModel : public vpStoredArmModel
{
public:
  //! Options of inverseKinematics().
  struct IkParameters {
    double tolerance_translation = 1e-9; //!< in [m], on \f$\|{^c}{\bf t}_{c^*}\|\f$
    double tolerance_rotation = 1e-9;    //!< in [rad], on the angle of \f${^c}{\bf R}_{c^*}\f$
    unsigned int max_iterations = 200;   //!< Gauss-Newton iterations per start
    unsigned int restarts = 200;         //!< random starts tried after the initial guess
    unsigned int seed = 1;               //!< seed of the random starts, for reproducible results
    //! Solutions to collect before choosing: 1 returns the first one found; more keeps, among the first
    //! \e candidates solutions, the best conditioned one (largest smallest singular value of \f${^c}{\bf J}_c\f$).
    unsigned int candidates = 1;
    double damping = 0.05; //!< Levenberg damping factor, \f$\lambda^2 = \mu^2\|{\bf e}\|^2\f$
    double max_step = 0.5; //!< in [rad], largest joint step per iteration
  };

  /*!
    Loads the arm.
    \param mjcf_file [in] : Path to the MJCF file.
    \param camera_site [in] : Name of the site holding the camera optical frame.
    \exception vpException::ioError : The file cannot be read or compiled.
    \exception vpException::badValue : The site does not exist or is fixed to the world (it would not move with the
    arm), a joint of the arm is not a hinge or slide, or an actuator on an arm joint is a servo (position,
    velocity) rather than a torque source; the message names the file, the element and the fix.
  */
  vpMujocoArmModel(const std::string &mjcf_file, const std::string &camera_site);
  //! Loads the arm that \e arm describes (its model file and camera site), as the constructor above.
  explicit vpMujocoArmModel(const vpArmDescription &arm) : vpMujocoArmModel(arm.model_file, arm.camera_site) {}
  ~vpMujocoArmModel() override;
  vpMujocoArmModel(const vpMujocoArmModel &) = delete;
  vpMujocoArmModel &operator=(const vpMujocoArmModel &) = delete;

  unsigned int nq() const override { return n; }
  /*!
    Evaluates the model. Allocation-free.
    \param q [in] : Joint positions (rad), size nq().
    \param dq [in] : Joint velocities (rad/s), size nq().
    \exception vpException::dimensionError, vpException::badValue : Wrong size, non-finite value.
  */
  void update(const ConstVectorRef &q, const ConstVectorRef &dq) override;
  //! vpColVector front end of update().
  void update(const vpColVector &q, const vpColVector &dq);

  /*!
    Forward kinematics only, on a scratch copy of the data: the results of the last update() stay valid.
    \param q [in] : Joint positions (rad).
    \param cJc_out [out] : If not null, the camera body Jacobian at \e q.
  */
  vpHomogeneousMatrix computeCameraPose(const ConstVectorRef &q, Matrix6X *cJc_out = nullptr);

  /*!
    Numerical inverse kinematics: joint positions, inside the joint limits, placing the camera at \e fMc_des.

    Gauss-Newton on SE(3) with Levenberg damping: with \f${\bf e} = \log({^f}{\bf M}_c(\theta)^{-1}\,
    {^f}{\bf M}_{c^*})\f$ (vpExponentialMap::inverse, camera frame) and since \f${^f}{\bf M}_c(\theta +
    \delta\theta) \approx {^f}{\bf M}_c(\theta)\exp({^c}{\bf J}_c\delta\theta)\f$, each iteration takes
    \f[ \delta\theta = {^c}{\bf J}_c^T({^c}{\bf J}_c{^c}{\bf J}_c^T + \mu^2\|{\bf e}\|^2{\bf I}_6)^{-1}{\bf e}, \f]
    which becomes Newton's step (quadratic convergence) as \f${\bf e} \to 0\f$, then clamps \f$\theta\f$ to the
    joint limits. It starts from \e q_guess, then from seeded random configurations (limited joints uniform in their
    range, unlimited ones in \f$[-\pi, \pi]\f$). Unlimited revolute joints of the result are wrapped to
    \f$[-\pi, \pi]\f$.

    A redundant arm reaches a pose with a family of postures, some near a singularity, where the joint speeds that a
    camera motion needs grow like \f$1/\sigma_{min}({^c}{\bf J}_c)\f$. With IkParameters::candidates > 1 the search
    goes on after the first solution and returns, of the first \e candidates ones, the one with the largest
    \f$\sigma_{min}\f$.
    \param fMc_des [in] : Desired camera pose in the base frame.
    \param q_guess [in] : First start (rad), size nq().
    \param params [in] : Tolerances and options.
    \return Joint positions (rad).
    \exception vpException::fatalError : No start reached the tolerance; the message gives the best residual.
  */
  vpColVector inverseKinematics(const vpHomogeneousMatrix &fMc_des, const vpColVector &q_guess,
                                const IkParameters &params);
  //! The same with the default IkParameters.
  vpColVector inverseKinematics(const vpHomogeneousMatrix &fMc_des, const vpColVector &q_guess)
  {
    return inverseKinematics(fMc_des, q_guess, IkParameters());
  }
  /*!
    The postures that inverseKinematics() chooses from: up to IkParameters::candidates distinct solutions (more than
    1e-3 rad apart), in the order the starts found them, the first one from \e q_guess if it converges. For a caller
    that ranks the redundant postures by its own criterion.
    \exception vpException::fatalError : No start reached the tolerance.
  */
  std::vector<vpColVector> inverseKinematicsSolutions(const vpHomogeneousMatrix &fMc_des, const vpColVector &q_guess,
                                                      const IkParameters &params);

  /*!
    Scales the mass and rotational inertia of every body, relative to the file (scale 1 restores it).
    \exception vpException::badValue : \e scale is not finite and > 0.
  */
  void setMassScale(double scale);
  //! Same as setMassScale() for one body. \exception vpException::badValue : unknown body or bad scale.
  void setBodyMassScale(const std::string &body, double scale);
  /*!
    Sets \f${\bf F}_v\f$ (N·m·s/rad) and \f${\bf F}_c\f$ (N·m), both of size nq(), finite and >= 0.
  */
  void setFriction(const Eigen::VectorXd &Fv, const Eigen::VectorXd &Fc);
  //! \f${\bf F}_v, {\bf F}_c\f$ = \e scale times the file's \c damping and \c frictionloss.
  void setFrictionScale(double scale);
  //! Viscous friction coefficients \f${\bf F}_v\f$ (N·m·s/rad).
  const Eigen::VectorXd &getViscousFriction() const { return Fv; }
  //! Coulomb friction torques \f${\bf F}_c\f$ (N·m).
  const Eigen::VectorXd &getCoulombFriction() const { return Fc; }

  //! Lower joint limits (rad or m); \f$-\infty\f$ for unlimited joints.
  const Eigen::VectorXd &getJointLowerLimits() const { return q_min; }
  //! Upper joint limits (rad or m); \f$+\infty\f$ for unlimited joints.
  const Eigen::VectorXd &getJointUpperLimits() const { return q_max; }
  //! Joint speed limits (rad/s or m/s); \f$+\infty\f$ where the file gives none.
  const Eigen::VectorXd &getVelocityLimits() const { return dq_max; }
  //! Joint torque limits (N·m or N); \f$+\infty\f$ where the file gives none.
  const Eigen::VectorXd &getTorqueLimits() const { return tau_max; }
  //! Name of joint \e i, as in the file.
  std::string getJointName(unsigned int i) const;
  //! MuJoCo joint ids of the arm's joints, from the root body to the camera (see the class description).
  const std::vector<int> &getJointIds() const { return joint_ids; }
  //! Path of the MJCF file the model was loaded from.
  const std::string &getModelFile() const { return file; }
  /*!
    Joint positions (rad or m) of the MJCF keyframe \e name (<tt>\<keyframe\>\<key name=... qpos=.../\></tt>).
    \exception vpException::badValue : No such keyframe; the message names the file and what to add to it.
  */
  vpColVector getKeyframe(const std::string &name) const;
  /*!
    Values of the MJCF custom numeric \e name (<tt>\<custom\>\<numeric name=... data=.../\></tt>).
    \exception vpException::badValue : No such numeric; the message names the file and what to add to it.
  */
  vpColVector getNumeric(const std::string &name) const;

  //! MuJoCo model (read-only: use the setters to perturb it).
  const mjModel *getMjModel() const { return m.get(); }
  //! Index of the camera site in the MuJoCo model.
  int getCameraSiteId() const { return site_id; }

private:
  void checkState(const char *where, const ConstVectorRef &q, const ConstVectorRef &dq) const;
  void checkBodyScale(const char *where, double scale) const;
  void evaluateKinematics(mjData *data, const ConstVectorRef &q, vpHomogeneousMatrix &pose, Matrix6X &J);

  vpMujocoModelPtr m;
  vpMujocoDataPtr d;    // state of update()
  vpMujocoDataPtr d_fk; // scratch for computeCameraPose() and inverseKinematics()
  std::string file;
  unsigned int n;
  int site_id;
  std::vector<int> joint_ids, qpos_adr, dof_adr;
  std::vector<double> body_mass0, body_inertia0;
  Eigen::VectorXd damping0, frictionloss0;

  Eigen::VectorXd Fv, Fc;
  Eigen::VectorXd q_min, q_max, dq_max, tau_max;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M_rowmajor, jacp, jacr;
};

#endif
