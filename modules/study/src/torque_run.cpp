// SPDX-License-Identifier: GPL-3.0-or-later
// Section III on a physics engine: the controller's pose measurement and visual law at the servo rate, the joint
// mapping (23) and computed torque (24) at the torque rate, MuJoCo at the physics rate.
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>

#include <Eigen/LU>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpMath.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>
#include <visp3/sovs/vpEigenViSP.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureThetaUSecondOrder.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPoseFilter.h>
#include <visp3/sovs/vpServoFirstOrderAcceleration.h>
#include <visp3/sovs/vpServoSecondOrder.h>
#include <visp3/vs/vpServo.h>

#include <visp3/study/constraints.h>
#include <visp3/study/recorder.h>
#include <visp3/study/runs.h>
#include <visp3/study/scenarios.h>

namespace sovs::study
{
namespace
{
unsigned int stepsPer(double slow_rate, const char *slow, double fast_rate, const char *fast)
{
  const double r = fast_rate / slow_rate;
  const long n = std::lround(r);
  if (n < 1 || std::fabs(r - static_cast<double>(n)) > 1e-9)
    throw vpException(vpException::badValue, "the %s (%g Hz) must be an integer multiple of the %s (%g Hz)", fast,
                      fast_rate, slow, slow_rate);
  return static_cast<unsigned int>(n);
}

// The paper computes the adjoint of (21)-(23) from the same noisy pose as the features. This model wraps the
// controller's: its camera Jacobian and drift are those of the true kinematics seen through the measured camera
// frame, T = A(bMc_meas) A(bMc)^-1 with A the adjoint of (21). Dynamics pass through unchanged.
class MeasuredFrameModel : public vpArmModel
{
public:
  explicit MeasuredFrameModel(vpArmModel &model_) : model(model_), T(Eigen::Matrix<double, 6, 6>::Identity()) {}
  //! The transform of twists from the true to the measured camera frame, for the next updates.
  void setMeasuredFrame(const vpHomogeneousMatrix &bMc, const vpHomogeneousMatrix &bMc_meas)
  {
    T = adjoint(bMc_meas) * adjoint(bMc).inverse();
  }
  unsigned int nq() const override { return model.nq(); }
  void update(const ConstVectorRef &q, const ConstVectorRef &dq) override
  {
    model.update(q, dq);
    cJc.noalias() = T * model.get_cJc();
    drift.noalias() = T * model.get_c_a_drift();
  }
  const vpHomogeneousMatrix &get_fMc() const override { return model.get_fMc(); }
  const Matrix6X &get_cJc() const override { return cJc; }
  const Vector6 &get_c_a_drift() const override { return drift; }
  const Eigen::MatrixXd &get_M() const override { return model.get_M(); }
  const Eigen::VectorXd &get_h() const override { return model.get_h(); }
  const Eigen::VectorXd &get_friction() const override { return model.get_friction(); }

private:
  // The matrix of (21): base-frame twist to camera-frame twist.
  static Eigen::Matrix<double, 6, 6> adjoint(const vpHomogeneousMatrix &bMc)
  {
    Eigen::Matrix3d R, S;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        R(i, j) = bMc[i][j];
    S << 0, -bMc[2][3], bMc[1][3], bMc[2][3], 0, -bMc[0][3], -bMc[1][3], bMc[0][3], 0;
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    A.topLeftCorner<3, 3>() = R.transpose();
    A.topRightCorner<3, 3>() = -R.transpose() * S;
    A.bottomRightCorner<3, 3>() = R.transpose();
    return A;
  }

  vpArmModel &model;
  Eigen::Matrix<double, 6, 6> T;
  Matrix6X cJc;
  Vector6 drift;
};

using sovs::toVisp;
} // namespace

RunResult runTorque(const RunSpec &spec, const Options &opt, const std::atomic<bool> &stop, const Progress &progress)
{
  const Scene scene = placedScene(spec.scenario, opt);
  const bool pbvs = isPbvs(spec.feature), theta_u = isThetaU(spec.feature);
  if (!pbvs && spec.controller != Controller::SO)
    throw vpException(vpException::badValue, "run %s: image-point features are run with the SO controller only",
                      spec.id().c_str());
  if (spec.controller == Controller::SO && spec.edot == EDot::None)
    throw vpException(vpException::badValue, "run %s: the SO controller needs an e-dot estimator", spec.id().c_str());
  if (!pbvs && spec.edot == EDot::Observer)
    throw vpException(vpException::badValue,
                      "run %s: the observer works behind the pose filter, which needs a measured pose (PBVS)",
                      spec.id().c_str());

  const unsigned int physics_per_torque = stepsPer(opt.torque_rate, "torque rate", opt.physics_rate, "physics rate");
  const unsigned int torque_per_servo = stepsPer(opt.servo_rate, "servo rate", opt.torque_rate, "torque rate");
  const double dt_torque = 1. / opt.torque_rate, dt_servo = 1. / opt.servo_rate;
  const unsigned int torque_per_log =
      std::max(1u, static_cast<unsigned int>(std::lround(opt.torque_rate / std::min(opt.log_rate, opt.torque_rate))));

  // Plant and controller model, apart so that a mismatch can be studied.
  vpSimulatorMujocoArm plant(opt.model_file, opt.camera_site);
  plant.setTimeStep(1. / opt.physics_rate);
  vpMujocoArmModel model(opt.controller_model_file.empty() ? opt.model_file : opt.controller_model_file,
                         opt.camera_site);
  if (opt.mass_scale != 1.)
    model.setMassScale(opt.mass_scale);
  if (opt.friction_scale != 1.)
    model.setFrictionScale(opt.friction_scale);
  MeasuredFrameModel mapping_model(model);
  vpComputedTorque ct(mapping_model);
  const unsigned int n = plant.nq();
  applyVelocityLimits(plant, opt);
  const std::string unreached = placeArmForRun(plant, scene, opt, spec);
  if (!unreached.empty())
    return unstartedRun(spec, scene, opt, pbvs ? 6 : 8, n, unreached);
  configureNullSpace(ct, model, opt);
  if (opt.limits_aware) {
    const vpColVector dq_max = plant.getVelocityLimits(), tau_max = plant.getTorqueLimits();
    ct.setLimits(dq_max, tau_max, dt_torque);
  }
  // --limits-mode qp: the arm's limits, and the image where the run has one (hasVisibility()), as the rows of one QP
  // per torque step. The IBVS object is where the scene puts it; a PBVS object where the last measured pose puts it.
  std::unique_ptr<vpConstrainedJointMapping> qp;
  const bool visibility = hasVisibility(spec, opt);
  if (opt.limits_mode == "qp") {
    qp.reset(new vpConstrainedJointMapping(mapping_model, dt_torque));
    setArmLimits(*qp, plant, mapping_model, dt_torque, true, opt);
    if (visibility)
      setVisibility(*qp, scene, scene.bMo, opt);
    ct.setConstrainedMapping(qp.get());
    ct.setLimitsMode(vpComputedTorque::limitsQP);
  }
  double min_image_margin = std::numeric_limits<double>::infinity(), start_image_margin = 0., image_margin = 0.;
  LimitMonitor limits(plant);

  // Features. The translation is c*t_c (L1, T1) or c t_o (L2, T2); the orientation the quaternion (L1, L2) or theta u
  // (T1, T2) of c*Rc.
  const bool cMo = spec.feature == Feature::L2 || spec.feature == Feature::T2;
  vpFeatureTranslationSecondOrder t(cMo ? vpFeatureTranslationSecondOrder::cMo : vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureTranslationSecondOrder t_star(t.getFeatureTranslationType());
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc), q_star(vpFeatureQuaternion::cdRc);
  q_star.buildFrom(1., 0., 0., 0.);
  vpFeatureThetaUSecondOrder tu(vpFeatureThetaUSecondOrder::cdRc), tu_star(vpFeatureThetaUSecondOrder::cdRc);
  tu_star.buildFrom(vpThetaUVector(0., 0., 0.));
  vpBasicFeatureSecondOrder &r = theta_u ? static_cast<vpBasicFeatureSecondOrder &>(tu) : q;
  vpBasicFeatureSecondOrder &r_star = theta_u ? static_cast<vpBasicFeatureSecondOrder &>(tu_star) : q_star;
  vpFeaturePointSecondOrder p[4], p_star[4];
  const std::array<vpColVector, 4> corners = scene.corners();
  const vpCameraParameters cam = scene.cam;

  auto updateFeatures = [&](double time, const vpHomogeneousMatrix &bMc_meas, const vpHomogeneousMatrix &bMc_true,
                            std::mt19937 &rng) {
    const vpHomogeneousMatrix bMcd = scene.bMcd(time);
    if (pbvs) {
      const vpHomogeneousMatrix cdMc = bMcd.inverse() * bMc_meas;
      t.buildFrom(bMc_meas, bMcd, scene.bMo, t_star);
      if (theta_u)
        tu.buildFrom(cdMc);
      else
        q.buildFrom(cdMc);
    } else {
      std::normal_distribution<double> noise(0., 1.);
      const vpHomogeneousMatrix cMo_true = bMc_true.inverse() * scene.bMo, cdMo = bMcd.inverse() * scene.bMo;
      for (int i = 0; i < 4; ++i) {
        const vpColVector X = cMo_true * corners[i], Xd = cdMo * corners[i];
        double x = X[0] / X[2], y = X[1] / X[2];
        if (spec.noise) {
          x += opt.sigma_px / cam.get_px() * noise(rng);
          y += opt.sigma_px / cam.get_py() * noise(rng);
        }
        p[i].buildFrom(x, y, X[2]);
        p_star[i].buildFrom(Xd[0] / Xd[2], Xd[1] / Xd[2], Xd[2]);
      }
    }
  };
  std::mt19937 rng(spec.seed);
  updateFeatures(0., scene.bMc0, scene.bMc0, rng);

  // The pose filter corrects each measured cMo and predicts it to the next measurement with the camera twist and the
  // commanded acceleration; its output stands for the measured pose everywhere, the mapping's adjoint included. It is
  // designed for the noise the options describe (the paper's by default), also in the noise-free runs.
  const bool filtered = pbvs && (opt.pose_filter || spec.edot == EDot::Observer);
  vpPoseFilter filter;
  if (opt.sigma_t > 0. && opt.sigma_r_deg > 0.)
    filter.setMeasurementNoise(opt.sigma_t, vpMath::rad(opt.sigma_r_deg));

  vpServoSecondOrder so;
  vpServo fo_task;
  std::unique_ptr<vpServoFirstOrderAcceleration> fo;
  if (pbvs) {
    so.addFeature(t, t_star);
    so.addFeature(r, r_star);
  } else {
    for (int i = 0; i < 4; ++i)
      so.addFeature(p[i], p_star[i]);
    so.setInteractionMatrixType(spec.feature == Feature::G1
                                    ? vpServo::CURRENT
                                    : (spec.feature == Feature::G2 ? vpServo::DESIRED : vpServo::MEAN));
  }
  so.setGains(opt.so_kp, opt.so_kd);
  if (spec.edot == EDot::Fd)
    so.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE, opt.fd_dt);
  else if (spec.edot == EDot::LvSd)
    so.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_LV_MINUS_SDOT);
  else if (spec.edot == EDot::Motion)
    so.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION);
  else if (spec.edot == EDot::Observer)
    so.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER, dt_servo);
  if (spec.controller != Controller::SO) {
    fo_task.setServo(vpServo::EYEINHAND_CAMERA);
    fo_task.setInteractionMatrixType(vpServo::CURRENT);
    fo_task.setLambda(opt.fo_kp);
    fo_task.setMu(opt.fo_mu);
    fo_task.addFeature(t, t_star);
    fo_task.addFeature(r, r_star);
    fo.reset(new vpServoFirstOrderAcceleration(fo_task, opt.fo_gamma));
    fo->setDecayForm(opt.fo_form == "visp" ? vpServoFirstOrderAcceleration::VISP_DECAY
                                           : vpServoFirstOrderAcceleration::PAPER_DECAY,
                     opt.fo_mu);
    fo->setFeedForward(spec.controller == Controller::FOFF, dt_servo);
  }
  const unsigned int dim = so.getDimension();

  Recorder rec(scene, opt.out_dir + "/" + spec.id() + ".csv", dim, n);
  ServoState servo;
  servo.a = vpColVector(6, 0.);
  Eigen::VectorXd q_e(n), dq_e(n), tau_e(n);
  vpArmModel::Vector6 a_e = vpArmModel::Vector6::Zero();
  vpColVector tau(n, 0.);
  bool ok = true;
  std::ostringstream note;
  const unsigned long total = static_cast<unsigned long>(std::lround(spec.duration * opt.torque_rate));
  double e0_t = -1.;
  double a_w_peak = 0.; // in [rad/s²]: of the commanded acceleration, FO's included

  vpHomogeneousMatrix bMc_meas;

  for (unsigned long k = 0; k <= total; ++k) {
    const double time = static_cast<double>(k) * dt_torque;
    const vpColVector qv = plant.getJointPositions(), dqv = plant.getJointVelocities();
    for (unsigned int i = 0; i < n; ++i) {
      q_e[i] = qv[i];
      dq_e[i] = dqv[i];
    }
    const vpHomogeneousMatrix bMc = plant.get_fMc();
    const bool servo_step = k % torque_per_servo == 0;

    // Measurement: the pose, noisy or not, which the joint mapping also sees when the mapping is noisy.
    if (servo_step) {
      bMc_meas =
          (spec.noise && pbvs) ? vpPaperScene::noisyPose(bMc, opt.sigma_t, vpMath::rad(opt.sigma_r_deg), rng) : bMc;
      if (filtered)
        bMc_meas = scene.bMo * filter.correct(bMc_meas.inverse() * scene.bMo).inverse();
      if (opt.noisy_mapping)
        mapping_model.setMeasuredFrame(bMc, bMc_meas);
      if (qp && visibility && pbvs)
        qp->setObjectPose(bMc * bMc_meas.inverse() * scene.bMo);
    }
    // One evaluation of the controller's model per torque step, for the law and for (23)-(24).
    try {
      mapping_model.update(q_e, dq_e);
    } catch (const vpException &e) {
      ok = false;
      note << "diverged at t = " << time << " s: " << e.getMessage() << ". ";
      break;
    }

    if (servo_step)
      try {
        // The camera twist from the encoders through the controller's model.
        const Eigen::Matrix<double, 6, 1> v_e = model.get_cJc() * dq_e;
        servo.v = toVisp(v_e);
        updateFeatures(time, bMc_meas, bMc, rng);

        vpColVector sd(3), sd_dot(3), sd_ddot(3);
        scene.desiredObjectTranslation(time, sd, sd_dot, sd_ddot);
        vpColVector s_star_dot(dim, 0.), s_star_ddot(dim, 0.);
        if (cMo)
          for (unsigned int i = 0; i < 3; ++i) {
            s_star_dot[i] = sd_dot[i];
            s_star_ddot[i] = sd_ddot[i];
          }
        if (spec.controller == Controller::SO) {
          if (spec.edot == EDot::Motion) {
            // The desired frame's twist and acceleration carry the whole motion of s*: no s*-dot on top.
            vpColVector v_star, a_star;
            scene.desiredCameraMotion(time, v_star, a_star);
            so.setDesiredCameraMotion(v_star, a_star);
          } else if (spec.edot != EDot::Observer) {
            // The observer is told nothing about the trajectory.
            so.setDesiredFeatureRate(s_star_dot);
            so.setDesiredFeatureAcceleration(s_star_ddot);
          }
          so.computeControlLaw(servo.v, servo.a);
          servo.e = so.getError();
          servo.e_dot = so.getErrorDerivative();
        } else {
          if (scene.tracking)
            fo->setDesiredFeatureRate(s_star_dot);
          servo.a = fo->computeControlLaw(servo.v, time);
          servo.e = fo_task.getError();
          servo.e_dot = vpColVector(dim, 0.);
        }
        if (filtered)
          filter.predict(servo.v, servo.a, dt_servo);
        servo.s = vpColVector(dim);
        servo.s_star = vpColVector(dim);
        for (unsigned int i = 0; i < dim; ++i)
          servo.s_star[i] = 0.;
        if (pbvs) {
          for (unsigned int i = 0; i < 3; ++i) {
            servo.s[i] = t[i];
            servo.s_star[i] = t_star[i];
            servo.s[3 + i] = r[i];
          }
        } else {
          for (unsigned int i = 0; i < 4; ++i) {
            servo.s[2 * i] = p[i].get_x();
            servo.s[2 * i + 1] = p[i].get_y();
            servo.s_star[2 * i] = p_star[i].get_x();
            servo.s_star[2 * i + 1] = p_star[i].get_y();
          }
        }
        for (unsigned int i = 0; i < 6; ++i)
          a_e[i] = servo.a[i];
        a_w_peak = std::max(a_w_peak, a_e.tail<3>().norm());
      } catch (const vpException &e) {
        // A feature that can no longer be measured (a point behind the camera, say) ends this run, not the study.
        ok = false;
        note << "stopped at t = " << time << " s: " << e.getMessage() << ". ";
        break;
      }

    try {
      ct.computeFromUpdatedModel(q_e, dq_e, a_e, tau_e);
    } catch (const vpException &e) {
      ok = false;
      note << "diverged at t = " << time << " s: " << e.getMessage() << ". ";
      break;
    }
    for (unsigned int i = 0; i < n; ++i)
      tau[i] = tau_e[i];
    limits.sample(time, model.get_cJc(), servo.v);

    rec.sample(time, bMc, tau);
    image_margin = imageMargin(scene, bMc);
    if (k == 0)
      start_image_margin = image_margin;
    min_image_margin = std::min(min_image_margin, image_margin);
    if (k % torque_per_log == 0)
      rec.log(time, bMc, servo, qv, dqv, tau);

    // A diverging state ends the run: non-finite values, or the camera 1 m beyond its initial error.
    double et = 0., er = 0.;
    rec.errors(time, bMc, et, er);
    if (e0_t < 0.)
      e0_t = et;
    if (!std::isfinite(tau.frobeniusNorm()) || !std::isfinite(et) || et > e0_t + 1.) {
      ok = false;
      note << "diverged at t = " << time << " s. ";
      break;
    }
    if (k == total || stop)
      break;
    plant.setTorque(tau);
    try {
      plant.step(physics_per_torque);
    } catch (const vpException &e) {
      // MuJoCo could not integrate the motion: the run diverged; the study goes on.
      ok = false;
      note << "diverged at t = " << time << " s: " << e.getMessage() << ". ";
      break;
    }
    if (progress && k % 500 == 0)
      progress(static_cast<double>(k) / static_cast<double>(total));
  }

  RunResult result = finishRun(spec, rec, &limits, stop, ok, note.str());
  result.metrics.scaled_steps = ct.getScaledSteps();
  result.metrics.active_steps = qp ? qp->getConstrainedSteps() : ct.getScaledSteps();
  result.metrics.relaxed_steps = qp ? qp->getRelaxedSteps() : 0;
  result.metrics.fallback_steps = qp ? qp->getFallbackSteps() : 0;
  result.metrics.min_image_margin_px = min_image_margin;
  result.metrics.start_image_margin_px = start_image_margin;
  result.metrics.final_image_margin_px = image_margin;
  result.metrics.a_w_peak = a_w_peak;
  return result;
}
} // namespace sovs::study
