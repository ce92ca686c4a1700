// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpConstrainedJointMapping.h
  \brief The joint acceleration closest to the unconstrained mapping (23) within the arm's limits and the camera's
  view: a small QP at the torque rate.
*/
#ifndef vpConstrainedJointMapping_h
#define vpConstrainedJointMapping_h

#include <vector>

#include <Eigen/Core>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPoint.h>
#include <visp3/sovs/vpArmModel.h>
#include <visp3/sovs/vpDualActiveSetQP.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>

/*!
  \class vpConstrainedJointMapping
  \ingroup group_sovs_robot

  \brief Corrects the joint acceleration \f$\ddot\theta_{ref}\f$ of the unconstrained mapping (vpComputedTorque,
  (23) with its null-space terms) as little as possible so that the torques, the joint speeds and ranges, and the
  image points of the target stay within their limits over the next torque step.

  \b Cost. With \f$\ddot\theta = \ddot\theta_{ref} + \delta\f$,
  \f[ \min_{\delta,\sigma}\ \tfrac12\,\delta^T({^c}{\bf J}_c^T{^c}{\bf J}_c + \epsilon{\bf I})\,\delta
      + w\,\sigma + \tfrac12\mu\,\sigma^2, \qquad \sigma \ge 0, \f]
  that is \f$\tfrac12\|{^c}{\bf J}_c\ddot\theta - {^c}{\bf J}_c\ddot\theta_{ref}\|^2 + \tfrac\epsilon2
  \|\ddot\theta - \ddot\theta_{ref}\|^2\f$ (with \f$\mu = 1\f$, which only keeps the Hessian positive definite): the
  camera acceleration is kept as close as possible to the one that \f$\ddot\theta_{ref}\f$ realises, in the unweighted
  metric of the pseudo-inverse of (23), and a deviation goes into the self-motion of a redundant arm first (weighted by
  \f$\epsilon\f$, setCostWeights()). Since the cost has no linear term in \f$\delta\f$, its unconstrained minimum is
  \f$\delta = 0\f$: when no row is active the output is \f$\ddot\theta_{ref}\f$ itself, the same weighting and
  null-space terms as vpComputedTorque. The slack \f$\sigma\f$ relaxes the visibility rows only (below).

  \b Hard \b rows. The torque of computed torque (24), \f$\tau = {\bf M}\ddot\theta + {\bf h} + {\bf f}\f$, is
  kept within \f$\underline\tau \le \tau \le \overline\tau\f$, with \f$\overline\tau_i = \min(\tau_{max,i},
  \tau^-_i + \Delta t\,\dot\tau_{max,i})\f$ and \f$\underline\tau_i = \max(-\tau_{max,i}, \tau^-_i - \Delta t\,
  \dot\tau_{max,i})\f$ (setTorqueLimits(), setTorqueRateLimits(); \f$\tau^-\f$ the torque of the previous
  compute(), or setLastTorque(); no rate row before either). Each joint's acceleration is kept within a box that makes
  its speed and range limits viable in discrete time, in the manner of A. Del Prete, "Joint Position and Velocity Bounds
  in Discrete-Time Acceleration/Torque Control of Robot Manipulators", RA-L 2018. Over the step \f$\Delta t\f$,
  \f$\dot\theta^+ = \dot\theta + \Delta t\,\ddot\theta\f$ and \f$\theta^+ = \theta + \Delta t\,\dot\theta +
  \tfrac12\Delta t^2 \ddot\theta\f$; the box is the intersection of
  - the acceleration limit \f$|\ddot\theta_i| \le \ddot\theta_{max,i}\f$ (setAccelerationLimits());
  - the speed limit at the end of the step, \f$|\dot\theta^+_i| \le \dot\theta_{max,i}\f$;
  - the range at the end of the step, \f$\theta_{min,i} \le \theta^+_i \le \theta_{max,i}\f$;
  - viability: with the deceleration \f$D = \ddot\theta_{max,i}\f$ still available, the joint can stop before its
    range end, \f$(\dot\theta^+)^2 \le 2D(\theta_{max} - \theta^+)\f$ when moving towards it. Substituted, this is
    \f$\Delta t^2\ddot\theta^2 + \Delta t(2\dot\theta + D\Delta t)\ddot\theta + \dot\theta^2 - 2D(\theta_{max} -
    \theta - \Delta t\dot\theta) \le 0\f$, whose larger root bounds \f$\ddot\theta\f$ from above. An
    acceleration that stops the joint within the step, \f$\ddot\theta \le -\dot\theta/\Delta t\f$, satisfies
    the row too (the range row keeps \f$\theta^+\f$ inside), so the bound is the larger of that root and
    \f$-\dot\theta/\Delta t\f$, the latter alone when the quadratic has no root (the two roots meet as the joint
    comes to rest, where rounding can remove them); the lower range end by symmetry. Without an acceleration
    limit this row is left out (the joint stops in one step).

  \b Visibility (setVisibility(), setObjectPoints(), setObjectPose()). Each point \f${^o}{\bf P}\f$ of the target is
  predicted in the camera frame from the encoders' kinematics and the last measured pose of the object,
  \f${^c}{\bf P} = ({^f}{\bf M}_c(\theta))^{-1}\,{^f}{\bf M}_o\,{^o}{\bf P}\f$, and projected to \f$(x, y) = (X/Z,
  Y/Z)\f$, in pixels \f$u = u_0 + p_x x\f$, \f$v = v_0 + p_y y\f$. Each of its four distances to the image border
  less the margin \e m, e.g. \f$h = (W - 1 - m) - u\f$, is held non-negative by a second-order (exponential)
  control barrier function,
  \f[ \ddot h + k_1\dot h + k_0 h \ge 0. \f]
  With \f$k_1 = p_1 + p_2\f$, \f$k_0 = p_1 p_2\f$ (\f$p_1, p_2 > 0\f$) the row reads \f$\frac{d}{dt}(\dot h + p_1 h)
  + p_2(\dot h + p_1 h) \ge 0\f$: a point that starts inside with \f$\dot h + p_1 h \ge 0\f$ stays inside, the
  point approaching the margin no faster than \f$e^{-p_1 t}\f$; a point that starts outside (\f$h < 0\f$) and not
  moving further out (\f$\dot h \ge 0\f$) goes no further out and is brought back, at least as fast as the solution of
  \f$\ddot h + k_1\dot h + k_0 h = 0\f$. The defaults \f$k_0 = 100\f$ 1/s², \f$k_1 = 20\f$ 1/s (\f$p_1 = p_2 =
  10\f$ 1/s: a time constant of 0.1 s, short beside a servo's seconds, long beside the step) and \f$m = 20\f$ px.
  The row is linear in \f$\ddot\theta\f$ through the point's interaction matrix and its derivative
  (vpFeaturePointSecondOrder, (16)): \f$\ddot{\bf s} = {\bf L}_s({\bf a} + [v\times\omega;\ 0]) + \dot{\bf L}_s{\bf
  v}\f$ with \f${\bf a} = {^c}{\bf J}_c\ddot\theta + {\bf a}_{drift}\f$ and \f${\bf v} = {^c}{\bf J}_c\dot\theta\f$.
  With a minimum depth \f$Z_{min}\f$ (setMinimumDepth()), \f$h = Z - Z_{min}\f$ has the same barrier, with
  \f$\ddot Z = {\bf e}_3^T\ddot{\bf P}\f$, \f$\ddot{\bf P} = -\dot{\bf v}_{lin} + {\bf P}\times\dot\omega - \omega
  \times\dot{\bf P}\f$, \f$\dot{\bf P} = -{\bf v}_{lin} - \omega\times{\bf P}\f$; that row is multiplied by \f$p_x\f$
  so that all visibility rows read in pixels per s² at a depth of 1 m. A point at a depth below 1 mm has no image
  rows (it has no image; its border distance, getBorderDistance(), is then \f$-\infty\f$).

  \b Relaxation. The visibility rows share one slack, \f$\ddot h + k_1\dot h + k_0 h + \sigma \ge 0\f$, with the
  exact (linear) penalty \e w: while a solution exists that holds them all with a multiplier below \e w, \f$\sigma =
  0\f$ and they hold exactly; otherwise the largest violation is made as small as the hard rows allow (the
  \f$L_\infty\f$ relaxation). compute() then returns relaxed and getRelaxedSteps() counts it. When the hard rows
  conflict among themselves (a torque limit below what the drift alone needs, a speed beyond its limit that the
  acceleration limit cannot bring back in one step), the QP is solved again with each hard row divided by its norm
  and relaxed by a second shared slack with the penalty \f$w_h\f$: the least largest violation of the hard rows,
  then the visibility rows as before. compute() returns fallback and getFallbackSteps() counts it. Should even that
  fail (which rounding alone could cause), the output is \f$\ddot\theta_{ref}\f$ projected on the acceleration box
  (its middle where the box is empty). The output is finite in every case.

  \b Checks. Setters check sizes (vpException::dimensionError) and values (vpException::badValue) and change
  nothing when they throw. compute() checks its inputs and the model's outputs (vpException::fatalError for a value
  that is not finite) before it changes anything. It does not allocate once the problem's shape is set.

  \code
  vpComputedTorque ct(model);
  vpConstrainedJointMapping qp(model, 0.001);                 // 1 kHz torque loop
  qp.setTorqueLimits(tau_max);
  qp.setJointLimits(q_min, q_max, dq_max);
  qp.setAccelerationLimits(ddq_max);
  qp.setVisibility(cam, 640, 480, 20.0, 100.0, 20.0);         // margin 20 px, k0, k1
  qp.setObjectPoints(tag_corners);
  qp.setObjectPose(fMo);                                      // at each measurement
  ct.compute(q, dq, a, tau);                                  // updates the model, gives ddq_ref
  qp.compute(q, dq, ct.getJointAcceleration(), ddq, tau);    // the torque to send
  \endcode
*/
class VISP_EXPORT vpConstrainedJointMapping
{
public:
  //! A read-only joint vector, bound without a copy.
  using ConstVectorRef = vpArmModel::ConstVectorRef;

  //! Outcome of compute().
  enum Status {
    unconstrained, //!< No row active: the output is \f$\ddot\theta_{ref}\f$.
    constrained,   //!< Some rows active, every row held.
    relaxed,       //!< The hard rows held, the visibility rows relaxed by \f$\sigma > 0\f$.
    fallback       //!< The hard rows conflict: their least largest violation.
  };

  /*!
    \param model [in] : The controller's model of the arm, updated by the caller at each step; kept by reference.
    \param dt [in] : Torque period (s) over which the next state is predicted, finite and > 0.
    \exception vpException::badValue : \e dt not finite or not > 0. vpException::dimensionError : a model with no
    joint.
  */
  vpConstrainedJointMapping(vpArmModel &model, double dt);

  //! \param tau_max [in] : Torque limits (N·m), > 0 (+inf for none), size nq().
  void setTorqueLimits(const ConstVectorRef &tau_max);
  //! \param dtau_max [in] : Torque-rate limits (N·m/s), > 0 (+inf for none), size nq().
  void setTorqueRateLimits(const ConstVectorRef &dtau_max);
  /*!
    \param q_min, q_max [in] : Joint ranges (rad), \e q_min < \e q_max (infinite for a joint without range).
    \param dq_max [in] : Joint speed limits (rad/s), > 0 (+inf for none).
  */
  void setJointLimits(const ConstVectorRef &q_min, const ConstVectorRef &q_max, const ConstVectorRef &dq_max);
  //! \param ddq_max [in] : Joint acceleration limits (rad/s²), > 0 (+inf for none), size nq().
  void setAccelerationLimits(const ConstVectorRef &ddq_max);
  /*!
    Enables the visibility rows (see the class description).
    \param cam [in] : Intrinsics without distortion (\f$p_x, p_y > 0\f$).
    \param width, height [in] : Image size (px), > 0.
    \param margin [in] : Margin (px) kept from each border, >= 0 and below half of each size; default 20.
    \param k0 [in] : Barrier stiffness (1/s²), > 0. \param k1 [in] : Barrier damping (1/s), > 0.
  */
  void setVisibility(const vpCameraParameters &cam, unsigned int width, unsigned int height, double margin = 20.0,
                     double k0 = 100.0, double k1 = 20.0);
  //! Disables the visibility and depth rows.
  void clearVisibility();
  //! \param points [in] : The target's points, their coordinates in the object frame (vpPoint::get_oX() ...; m).
  void setObjectPoints(const std::vector<vpPoint> &points);
  //! \param fMo [in] : Last measured pose of the object in the base frame.
  void setObjectPose(const vpHomogeneousMatrix &fMo);
  //! \param Z_min [in] : Minimum depth (m) of every point, >= 0; 0 (default) leaves the depth rows out.
  void setMinimumDepth(double Z_min);
  /*!
    \param epsilon [in] : Weight of \f$\|\delta\|^2\f$ beside \f$\|{^c}{\bf J}_c\delta\|^2\f$, > 0; default 1e-3.
    \param w_visibility [in] : Linear penalty \e w of the visibility slack, > 0; default 1e3.
    \param w_hard [in] : Linear penalty \f$w_h\f$ of the hard rows' slack in the fallback, > 0; default 1e6.
  */
  void setCostWeights(double epsilon, double w_visibility, double w_hard);
  //! \param tau [in] : Torque (N·m) from which the next compute() counts the torque rate, size nq(), finite.
  void setLastTorque(const ConstVectorRef &tau);

  /*!
    Solves the step. The model must have been updated at \e q, \e dq (as vpComputedTorque::compute() does).
    \param q [in] : Joint positions (rad). \param dq [in] : Joint velocities (rad/s).
    \param ddq_ref [in] : Unconstrained joint acceleration (rad/s²), e.g. vpComputedTorque::getJointAcceleration().
    \param ddq [out] : Joint acceleration (rad/s²). \param tau [out] : Its torque (24) (N·m).
    \return The status of the step; the counters count it.
    \exception vpException : dimensionError for a size, badValue for an input that is not finite, fatalError for a
    model output that is not finite. A call that throws changes nothing.
  */
  Status compute(const ConstVectorRef &q, const ConstVectorRef &dq, const ConstVectorRef &ddq_ref, Eigen::VectorXd &ddq,
                 Eigen::VectorXd &tau);
  //! vpColVector front end of compute(): returns the torque (N·m).
  vpColVector compute(const vpColVector &q, const vpColVector &dq, const vpColVector &ddq_ref);

  //! Joint acceleration of the last compute() (rad/s²).
  const Eigen::VectorXd &getJointAcceleration() const { return ddq_out; }
  //! Torque of the last compute() (N·m).
  const Eigen::VectorXd &getTorque() const { return tau_out; }
  //! Status of the last compute().
  Status getStatus() const { return last.status; }
  //! Slack \f$\sigma\f$ of the visibility rows at the last compute() (px/s²).
  double getVisibilitySlack() const { return last.sigma; }
  //! Number of rows active at the last compute() (the slacks' own bounds left out).
  unsigned int getActiveRows() const { return last.active; }
  /*!
    Smallest distance (px) of a point to the image border (not the margin) at the last compute(), negative outside
    the image; +inf without visibility rows.
  */
  double getBorderDistance() const { return last.border; }
  //! Smallest getBorderDistance() since the last resetCounters() (px).
  double getSmallestBorderDistance() const { return smallest_border; }
  //! compute() calls with a row active (constrained, relaxed or fallback) since resetCounters().
  unsigned long getConstrainedSteps() const { return constrained_steps; }
  //! compute() calls that relaxed the visibility rows (status relaxed) since resetCounters().
  unsigned long getRelaxedSteps() const { return relaxed_steps; }
  //! compute() calls whose hard rows conflicted (status fallback) since resetCounters().
  unsigned long getFallbackSteps() const { return fallback_steps; }
  //! The arm model given to the constructor.
  vpArmModel &getModel() { return model; }
  //! Resets the counters and the smallest border distance.
  void resetCounters();
  //! The acceleration box of the last compute() (rad/s²): lower bounds.
  const Eigen::VectorXd &getAccelerationLowerBound() const { return box_lo_out; }
  //! The acceleration box of the last compute() (rad/s²): upper bounds.
  const Eigen::VectorXd &getAccelerationUpperBound() const { return box_hi_out; }

private:
  void shapeProblem();
  void accelerationBox(const ConstVectorRef &q, const ConstVectorRef &dq);
  void visibilityRows(const ConstVectorRef &dq, const ConstVectorRef &ddq_ref, int first_row, int slack_col);

  vpArmModel &model;
  int n;
  double dt;
  Eigen::VectorXd tau_max, dtau_max, q_min, q_max, dq_max, ddq_max, tau_last;
  bool has_tau_last;
  // Visibility: the image and the barrier of its rows, set together by setVisibility().
  struct ImageBarrier {
    double px, py, u0, v0;      // intrinsics (px)
    unsigned int width, height; // image size (px)
    double margin;              // px
    double k0, k1;              // barrier gains (1/s², 1/s)
  };
  bool visibility;
  ImageBarrier image;
  double Z_min;
  std::vector<Eigen::Vector3d> oP;
  vpHomogeneousMatrix fMo;
  vpFeaturePointSecondOrder point;
  double epsilon, w_vis, w_hard, mu;
  // The problem: variables (delta, sigma_v, sigma_h), rows (box, torque, visibility, slack bounds).
  int n_vis_rows, n_rows_fallback;
  vpDualActiveSetQP qp, qp_fb; // the first solve and the fallback, each with its own warm start
  Eigen::MatrixXd H, C, C_fb, G;
  Eigen::RowVectorXd Gz;
  Eigen::VectorXd g, d, d_fb, x, box_lo, box_hi, tau_ref, ddq_next, tau_next;
  std::vector<Eigen::Vector3d> fP; // the points in the base frame
  // Results committed at the end of compute().
  Eigen::VectorXd ddq_out, tau_out, box_lo_out, box_hi_out;
  // What the last compute() reports.
  struct StepReport {
    Status status;
    double sigma, border;
    unsigned int active;
  };
  StepReport last;
  double smallest_border, border_next;
  unsigned long constrained_steps, relaxed_steps, fallback_steps;
};

#endif
