/*!
  \file vpSimulatorMujocoArm.h
  \brief Simulated torque- or velocity-controlled serial arm with a camera, stepped by MuJoCo.
*/
#ifndef vpSimulatorMujocoArm_h
#define vpSimulatorMujocoArm_h

#include <string>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/robot/vpRobot.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>

/*!
  \class vpSimulatorMujocoArm
  \ingroup group_robot_mujoco

  \brief The plant: a serial arm simulated by MuJoCo, with its own \c mjModel and \c mjData, commanded in joint
  torque or, through an internal velocity loop, in joint or camera velocity.

  \b Dynamics. Each step() integrates, with MuJoCo's semi-implicit Euler scheme at the time step getTimeStep()
  (default 1 ms),
  \f[ {\bf M}(\theta)\ddot\theta + {\bf h}(\theta, \dot\theta) = \tau_{sat} - {\bf F}_v\dot\theta
      - {\bf F}_c\,\mathrm{sign}(\dot\theta) + \tau_{limits}, \f]
  with \f$\tau_{sat}\f$ the torque command clamped to the torque limits and \f$\tau_{limits}\f$ MuJoCo's joint-limit
  constraint forces. With FRICTION_EXPLICIT (default) the friction is applied as a generalised force of exactly the
  form a vpMujocoArmModel predicts, so that a controller whose model equals the plant is exact; FRICTION_MUJOCO uses
  MuJoCo's joint \c damping and \c frictionloss instead (implicit damping, frictionloss as a soft constraint with
  a real stiction regime).

  \b Velocity modes stand for the robot's internal velocity controller (as in the real Gen3 through the Kortex API).
  At every physics step a computed-torque velocity loop with the plant's exact model runs:
  \f[ \tau = {\bf M}\,k_v(\dot\theta_d - \dot\theta) + {\bf h} + {\bf F}_v\dot\theta + {\bf F}_c\,
      \mathrm{sign}(\dot\theta), \f]
  i.e. a first-order velocity response of time constant \f$1/k_v\f$ (default \f$k_v\f$ = 100 1/s). In
  CAMERA_VELOCITY_CONTROL, \f$\dot\theta_d = {^c}{\bf J}_c^{+}\,{\bf v}_c\f$ (damped pseudo-inverse, minimum norm,
  so no self-motion is commanded) is recomputed at each step.

  \b Limits are enforced and reported, never silently exceeded (see vpLimitStatus): a torque command outside
  \f$\pm\tau_{max}\f$ is clamped; a velocity command outside \f$\pm\dot\theta_{max}\f$ is scaled down uniformly
  (keeping the direction of the camera motion); a joint speed above \f$\dot\theta_{max}\f$ after a step (torque
  mode) is clamped, as the actuator's safety limit would stop it; a limited joint leaving its range is put back on
  the limit with its outward velocity removed (an inelastic stop) on top of MuJoCo's limit constraint.

  \code
  vpSimulatorMujocoArm robot(std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml", "camera_color_optical");
  robot.setCameraPose(fMc_init, q_guess);          // inverse kinematics, zero velocity
  vpColVector v(6, 0.0);
  v[2] = 0.05;                                      // 5 cm/s along the optical axis
  robot.setVelocity(vpRobot::CAMERA_FRAME, v);
  robot.step(1000);                                 // 1 s
  std::cout << robot.get_fMc() << std::endl;
  \endcode
*/
class VISP_EXPORT vpSimulatorMujocoArm
{
public:
  enum vpControlMode {
    TORQUE_CONTROL,          //!< setTorque(): joint torques (N·m) held until the next command
    JOINT_VELOCITY_CONTROL,  //!< setVelocity(vpRobot::JOINT_STATE, dq): internal velocity loop
    CAMERA_VELOCITY_CONTROL, //!< setVelocity(vpRobot::CAMERA_FRAME, v): camera twist (m/s, rad/s) in the camera frame
  };
  enum vpFrictionMode {
    FRICTION_EXPLICIT, //!< \f${\bf F}_v\dot\theta + {\bf F}_c\,\mathrm{sign}(\dot\theta)\f$ applied each step
    FRICTION_MUJOCO    //!< MuJoCo joint damping and frictionloss constraint
  };

  //! Counters and flags of limit enforcement. The \c *_active flags describe the last step only.
  struct vpLimitStatus {
    bool torque_active = false;             //!< a torque was clamped at the last step
    bool velocity_active = false;           //!< a joint speed was clamped at the last step
    bool joint_limit_active = false;        //!< a joint was stopped on its range at the last step
    unsigned long torque_clamp_steps = 0;   //!< steps with at least one torque clamped
    unsigned long velocity_clamp_steps = 0; //!< steps with a speed clamped (command or state)
    unsigned long joint_limit_steps = 0;    //!< steps with a joint stopped on its range
    Eigen::VectorXd max_torque_excess;      //!< in [N·m], largest \f$|\tau_{cmd}| - \tau_{max}\f$ per joint
    Eigen::VectorXd max_velocity_excess;    //!< in [rad/s], largest \f$|\dot\theta| - \dot\theta_{max}\f$ per joint
    Eigen::VectorXd max_joint_excess;       //!< in [rad], largest excursion beyond the range per joint
  };

  /*!
    \param mjcf_file [in] : MJCF file of the arm (see vpMujocoArmModel for what is read from it).
    \param camera_site [in] : Site holding the camera optical frame.
    \exception vpException : As vpMujocoArmModel's constructor.
  */
  vpSimulatorMujocoArm(const std::string &mjcf_file, const std::string &camera_site);
  ~vpSimulatorMujocoArm();
  vpSimulatorMujocoArm(const vpSimulatorMujocoArm &) = delete;
  vpSimulatorMujocoArm &operator=(const vpSimulatorMujocoArm &) = delete;

  unsigned int nq() const { return n; }

  //! Physics time step (s), > 0; default 1e-3.
  void setTimeStep(double dt);
  double getTimeStep() const { return m->opt.timestep; }
  //! Simulated time since construction or the last setState() (s).
  double getTime() const { return d->time; }

  //! Sets joint positions (rad) and velocities (rad/s), resets the time and the command (zero torque).
  void setState(const vpColVector &q, const vpColVector &dq);
  //! setState(q, 0).
  void setJointPositions(const vpColVector &q);
  //! Sets the velocities, keeping the positions.
  void setJointVelocities(const vpColVector &dq);
  vpColVector getJointPositions() const;
  vpColVector getJointVelocities() const;
  //! Joint accelerations (rad/s²) that the last step() integrated.
  vpColVector getJointAccelerations() const;
  //! Torques (N·m) the actuators applied at the last step(), after clamping.
  vpColVector getAppliedTorques() const;
  //! Camera pose in the base frame at the current state.
  vpHomogeneousMatrix get_fMc();
  //! Camera twist (m/s, rad/s) in the camera frame at the current state, (translation, rotation).
  vpColVector getCameraVelocity();

  /*!
    Torque command, held until the next command; switches to TORQUE_CONTROL.
    \param tau [in] : Joint torques (N·m), size nq(); values beyond the limits are clamped at step() and reported.
    \exception vpException::dimensionError, vpException::badValue : Wrong size or non-finite value.
  */
  void setTorque(const vpColVector &tau);
  /*!
    Velocity command of the internal loop, held until the next command.
    \param frame [in] : vpRobot::JOINT_STATE (\e vel = joint velocities, rad/s, size nq()) or vpRobot::CAMERA_FRAME
    (\e vel = camera twist \f$(\upsilon, \omega)\f$ in the camera frame, m/s and rad/s, size 6).
    \exception vpException::badValue, vpException::dimensionError : Other frame, wrong size, non-finite value.
  */
  void setVelocity(const vpRobot::vpControlFrameType frame, const vpColVector &vel);
  vpControlMode getControlMode() const { return mode; }

  //! Advances the simulation by \e steps physics steps.
  void step(unsigned int steps = 1);

  //! Torque limits (N·m), > 0, size nq(); default from the file.
  void setTorqueLimits(const vpColVector &tau_max);
  //! Speed limits (rad/s), > 0, size nq(); default from the file.
  void setVelocityLimits(const vpColVector &dq_max);
  vpColVector getTorqueLimits() const;
  vpColVector getVelocityLimits() const;
  //! Gain \f$k_v\f$ (1/s) of the internal velocity loop; must satisfy \f$k_v\,\Delta t < 1\f$.
  void setVelocityLoopGain(double kv);
  //! Damping of the pseudo-inverse of CAMERA_VELOCITY_CONTROL (default 1e-3).
  void setCameraVelocityDamping(double lambda);
  void setFrictionMode(vpFrictionMode friction_mode);
  //! Plant friction \f${\bf F}_v\f$ (N·m·s/rad), \f${\bf F}_c\f$ (N·m); default the file's damping and frictionloss.
  void setFriction(const vpColVector &Fv, const vpColVector &Fc);

  const vpLimitStatus &getLimitStatus() const { return status; }
  void resetLimitStatus();

  /*!
    Puts the camera at \e fMc with zero joint velocity, using the plant's inverse kinematics
    (vpMujocoArmModel::inverseKinematics()). \return The joint positions (rad).
    \exception vpException::fatalError : The pose is not reachable within the joint limits.
  */
  vpColVector setCameraPose(const vpHomogeneousMatrix &fMc, const vpColVector &q_guess,
                            const vpMujocoArmModel::IkParameters &params = vpMujocoArmModel::IkParameters());

  //! The plant's exact model (same file, unperturbed), used by the internal velocity loop and the IK.
  vpMujocoArmModel &getModel() { return model; }
  const mjModel *getMjModel() const { return m; }
  const mjData *getMjData() const { return d; }

private:
  void checkVector(const char *where, const char *name, const vpColVector &x, unsigned int size) const;
  void applyFrictionMode();
  void readState();
  void computeVelocityLoopTorque();

  vpMujocoArmModel model;
  mjModel *m;
  mjData *d;
  unsigned int n;
  std::vector<int> qpos_adr, dof_adr;
  vpControlMode mode;
  vpFrictionMode friction_mode;
  double kv, lambda_cam;
  vpLimitStatus status;

  Eigen::VectorXd q, dq, tau_cmd, tau_applied, dq_des, dq_ref, Fv, Fc, tau_max, dq_max, q_min, q_max;
  vpArmModel::Vector6 v_cam_des;
};

#endif
