// SPDX-License-Identifier: GPL-3.0-or-later
// Section IV with the camera in the loop: at each servo period the marker is rendered from the true camera pose,
// detected and its pose estimated by ViSP; PBVS turns that pose into a camera velocity command for the robot's own
// velocity controller (the Gen3 in MuJoCo, or ViSP's vpSimulatorCamera).
#include <cmath>
#include <limits>
#include <memory>

#include <visp3/core/vpMath.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>
#include <visp3/sovs/vpEigenViSP.h>
#include <visp3/sovs/vpJointVelocityLoop.h>
#include <visp3/sovs/vpPBVSVelocityController.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>
#include <visp3/tag_pose/vpTagPoseEstimator.h>

#include <visp3/study/constraints.h>
#include <visp3/study/recorder.h>
#include <visp3/study/runs.h>
#include <visp3/study/scenarios.h>

namespace sovs::study
{
namespace
{
// The paper's section IV gains: FO kp = 0.4; with L1, SO (finite difference) kp = 6 and SO (L v) kp = 4.5; with L2,
// kp = 5 for both SO variants. The observer, which like the finite difference estimates e-dot from the measured
// error, takes the finite difference's gains.
void gains(const RunSpec &spec, const Options &opt, double &kp, double &kd)
{
  if (spec.controller != Controller::SO) {
    kp = opt.real_fo_kp;
    kd = 0.;
    return;
  }
  kp = spec.feature == Feature::L2 ? 5. : (spec.edot == EDot::Lv ? 4.5 : 6.);
  if (opt.real_so_kp >= 0.)
    kp = opt.real_so_kp;
  // The paper prints "kp = 6/kd = 0.5". Read as kd = 0.5, the loop has a damping ratio of 0.1: the marker leaves the
  // image within the first seconds (measured), which contradicts the paper's own figures, so the printed kd is
  // ambiguous. The default is the critically damped kd = 2 sqrt(kp); --real-so-kd 0.5 gives the literal reading.
  kd = opt.real_so_kd >= 0. ? opt.real_so_kd : 2. * std::sqrt(kp);
}

// --limits-mode qp on the arm: the robot's velocity controller with the constrained joint mapping between its loop and
// the drives. At each physics step the loop (vpJointVelocityLoop, the plant's gain and damping, on a model of the
// plant) gives the joint acceleration kv (dq_r - dq) that it would command; the QP corrects it to hold the arm's
// limits and keep the marker in the image, and its torque drives the plant. The marker is where the last detected pose
// puts it.
class ConstrainedVelocityDrive
{
public:
  ConstrainedVelocityDrive(vpSimulatorMujocoArm &arm_, const Scene &scene, const Options &opt, bool visibility)
      : arm(arm_), arm_model(arm_.getModel().getModelFile(), opt.camera_site), loop(arm_model),
        qp(arm_model, 1. / opt.physics_rate), n(arm_.nq()), q(n), dq(n), tau_loop(n), ddq_ref(n), ddq(n), tau(n)
  {
    loop.setVelocityLimits(sovs::asEigen(arm.getVelocityLimits()));
    // No acceleration limit derived from the torques here: the velocity loop asks kv = 100 1/s times a speed error,
    // and such a box would cut the loop's own response below what the barrier needs to keep the marker in view.
    setArmLimits(qp, arm, arm_model, 1. / opt.physics_rate, false, opt);
    if (visibility)
      setVisibility(qp, scene, scene.bMo, opt);
  }
  //! The marker measured at \e cMo from the camera at \e bMc.
  void setObjectPose(const vpHomogeneousMatrix &bMc, const vpHomogeneousMatrix &cMo) { qp.setObjectPose(bMc * cMo); }
  //! One physics step towards the camera twist \e v (m/s, rad/s).
  void step(const vpColVector &v)
  {
    const vpColVector qv = arm.getJointPositions(), dqv = arm.getJointVelocities();
    for (unsigned int i = 0; i < n; ++i) {
      q[i] = qv[i];
      dq[i] = dqv[i];
    }
    vpArmModel::Vector6 v_c;
    for (unsigned int i = 0; i < 6; ++i)
      v_c[i] = v[i];
    loop.setCameraVelocity(v_c);
    loop.computeTorque(q, dq, tau_loop); // updates the model at (q, dq)
    ddq_ref = loop.getGain() * (loop.getReferenceVelocity() - dq);
    qp.compute(q, dq, ddq_ref, ddq, tau);
    arm.setTorque(sovs::toVisp(tau));
    arm.step(1);
  }
  const vpConstrainedJointMapping &mapping() const { return qp; }
  //! The model of the plant that the loop and the QP use, updated at the last step's state.
  const vpMujocoArmModel &model() const { return arm_model; }

private:
  vpSimulatorMujocoArm &arm;
  vpMujocoArmModel arm_model;
  vpJointVelocityLoop loop;
  vpConstrainedJointMapping qp;
  unsigned int n;
  Eigen::VectorXd q, dq, tau_loop, ddq_ref, ddq, tau;
};
} // namespace

RunResult runVision(const RunSpec &spec, const Options &opt, const std::atomic<bool> &stop, const Progress &progress)
{
  const Scene scene = placedScene(spec.scenario, opt);
  if (spec.controller == Controller::FOFF)
    throw vpException(vpException::badValue, "run %s: section IV compares FO and SO only", spec.id().c_str());
  const double dt = 1. / opt.servo_rate;
  const unsigned int physics_per_servo = static_cast<unsigned int>(std::lround(opt.physics_rate / opt.servo_rate));
  if (physics_per_servo < 1 || std::fabs(physics_per_servo * opt.servo_rate - opt.physics_rate) > 1e-6)
    throw vpException(vpException::badValue, "the physics rate (%g Hz) must be a multiple of the servo rate (%g Hz)",
                      opt.physics_rate, opt.servo_rate);
  const unsigned int physics_per_log =
      std::max(1u, static_cast<unsigned int>(std::lround(opt.physics_rate / std::min(opt.log_rate, opt.physics_rate))));

  // The robot, a vpRobot whose setVelocity() advances one physics step: the Gen3 behind its velocity controller, or a
  // free-flying camera.
  std::unique_ptr<vpSimulatorMujocoArm> arm;
  std::unique_ptr<vpSimulatorCamera> free_camera;
  if (opt.real_free_camera) {
    free_camera.reset(new vpSimulatorCamera);
    free_camera->setMaxRotationVelocity(vpMath::rad(360));
    free_camera->setMaxTranslationVelocity(5.);
    free_camera->setPosition(scene.bMc0);
  } else {
    arm.reset(new vpSimulatorMujocoArm(opt.model_file, opt.camera_site));
    arm->setTimeStep(1. / opt.physics_rate);
    applyVelocityLimits(*arm, opt);
    const std::string unreached = placeArmForRun(*arm, scene, opt, spec);
    if (!unreached.empty())
      return unstartedRun(spec, scene, opt, 6, arm->nq(), unreached);
  }
  vpRobotSimulator &robot = arm ? static_cast<vpRobotSimulator &>(*arm) : *free_camera;
  robot.setSamplingTime(1. / opt.physics_rate);
  auto pose = [&]() {
    vpColVector p;
    robot.getPosition(vpRobot::REFERENCE_FRAME, p);
    return vpHomogeneousMatrix(vpTranslationVector(p[0], p[1], p[2]), vpRotationMatrix(vpRxyzVector(p[3], p[4], p[5])));
  };
  // The arm measures its joint velocities; vpSimulatorCamera realises its command exactly.
  vpColVector v_command(6, 0.);
  auto velocity = [&]() { return arm ? arm->getVelocity(vpRobot::CAMERA_FRAME) : v_command; };

  const vpHomogeneousMatrix oMtag = renderedTagInMarker();
  vpSimulatedTagCamera camera(scene.cam, image_width, image_height, scene.marker_side);
  vpTagPoseEstimator estimator(scene.marker_side, 0, scene.cam);
  vpImage<unsigned char> I;

  if (spec.feature != Feature::L1 && spec.feature != Feature::L2)
    throw vpException(vpException::badValue, "run %s: section IV runs the quaternion features L1 and L2 only",
                      spec.id().c_str());
  const vpHomogeneousMatrix cdMo = scene.bMcd0.inverse() * scene.bMo;
  vpPBVSVelocityController servo(spec.controller == Controller::SO ? vpPBVSVelocityController::SECOND_ORDER
                                                                   : vpPBVSVelocityController::FIRST_ORDER,
                                 spec.feature == Feature::L2 ? vpPBVSVelocityController::TRANSLATION_CMO
                                                             : vpPBVSVelocityController::TRANSLATION_CDMC,
                                 cdMo);
  double kp = 0., kd = 0.;
  gains(spec, opt, kp, kd);
  servo.setGains(kp, kd);
  if (spec.controller == Controller::SO) {
    if (spec.edot != EDot::Lv && spec.edot != EDot::Fd && spec.edot != EDot::Observer)
      throw vpException(vpException::badValue, "run %s: section IV takes e-dot Lv, fd or observer", spec.id().c_str());
    if (spec.edot == EDot::Observer)
      servo.setErrorDerivative(vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER, dt);
    else
      servo.setErrorDerivative(spec.edot == EDot::Fd ? vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE
                                                     : vpServoSecondOrder::ERROR_DERIVATIVE_LV,
                               opt.fd_dt);
  }
  // Between the tag pose estimate and the law, with its default noise model (the paper's 0.5 cm and 0.5 deg).
  servo.setPoseFilter(opt.pose_filter || spec.edot == EDot::Observer);

  std::unique_ptr<ConstrainedVelocityDrive> drive;
  if (arm && opt.limits_mode == "qp")
    drive.reset(new ConstrainedVelocityDrive(*arm, scene, opt, hasVisibility(spec, opt)));
  double min_image_margin = std::numeric_limits<double>::infinity(), start_image_margin = 0., image_margin = 0.;
  const unsigned int n_joints = arm ? arm->nq() : 0;
  std::unique_ptr<LimitMonitor> limits;
  if (arm)
    limits.reset(new LimitMonitor(*arm));
  bool ok = true;
  std::string failure;
  Recorder rec(scene, opt.out_dir + "/" + spec.id() + ".csv", 6, n_joints);
  double a_w_peak = 0.; // in [rad/s²]
  ServoState state;
  state.s = vpColVector(6, 0.);
  state.s_star = vpColVector(6, 0.);
  state.e = vpColVector(6, 0.);
  state.e_dot = vpColVector(6, 0.);
  state.a = vpColVector(6, 0.);
  state.v = vpColVector(6, 0.);
  const vpColVector empty;
  double sum_t2 = 0., sum_r2 = 0.;
  int detected = 0, lost = 0;
  vpColVector e_prev(6, 0.);

  const unsigned long total = static_cast<unsigned long>(std::lround(spec.duration * opt.servo_rate));
  for (unsigned long k = 0; k <= total && !stop; ++k) {
    const double time = static_cast<double>(k) * dt;
    const vpHomogeneousMatrix bMc = pose();
    const vpHomogeneousMatrix cMo_true = bMc.inverse() * scene.bMo;
    const bool hidden =
        opt.occlusion_start >= 0. && time >= opt.occlusion_start && time < opt.occlusion_start + opt.occlusion_duration;
    try {
      if (hidden) {
        I.resize(image_height, image_width, 128);
      } else {
        camera.acquire(I, cMo_true * oMtag);
      }
    } catch (const vpException &) {
      // The tag behind the camera or degenerate: nothing to see.
      I.resize(image_height, image_width, 128);
    }
    const vpTagPoseEstimator::vpTagStatus status = estimator.track(I);
    const vpColVector v_meas = velocity();
    if (status == vpTagPoseEstimator::TAG_DETECTED) {
      const vpHomogeneousMatrix cMo_est = estimator.get_cMo() * oMtag.inverse();
      if (drive)
        drive->setObjectPose(bMc, cMo_est);
      const vpHomogeneousMatrix dM = cMo_true.inverse() * cMo_est;
      const double et = dM.getTranslationVector().frobeniusNorm();
      const double er = vpMath::deg(vpThetaUVector(dM.getRotationMatrix()).getTheta());
      sum_t2 += et * et;
      sum_r2 += er * er;
      ++detected;
      state.v = servo.update(cMo_est, v_meas, dt);
      state.e = servo.getError();
      if (spec.controller == Controller::SO && spec.edot == EDot::Fd && k > 0)
        state.e_dot = (state.e - e_prev) / dt;
      e_prev = state.e;
    } else {
      ++lost;
      state.v = servo.updateWithoutMeasurement(dt);
    }
    state.a = servo.getAcceleration();
    a_w_peak =
        std::max(a_w_peak, std::sqrt(state.a[3] * state.a[3] + state.a[4] * state.a[4] + state.a[5] * state.a[5]));
    v_command = state.v;

    for (unsigned int j = 0; j < physics_per_servo; ++j) {
      const double tj = time + j / opt.physics_rate;
      const vpHomogeneousMatrix bMcj = pose();
      const vpColVector tau = arm ? arm->getAppliedTorques() : empty;
      rec.sample(tj, bMcj, tau);
      image_margin = imageMargin(scene, bMcj);
      if (k == 0 && j == 0)
        start_image_margin = image_margin;
      min_image_margin = std::min(min_image_margin, image_margin);
      if ((k * physics_per_servo + j) % physics_per_log == 0)
        rec.log(tj, bMcj, state, arm ? arm->getJointPositions() : empty, arm ? arm->getJointVelocities() : empty, tau);
      if (k == total)
        break;
      try {
        if (drive)
          drive->step(state.v);
        else
          robot.setVelocity(vpRobot::CAMERA_FRAME, state.v);
      } catch (const vpException &e) {
        ok = false;
        failure = "diverged at t = " + std::to_string(tj) + " s: " + e.getMessage() + ". ";
        break;
      }
      if (arm)
        limits->sample(tj, drive ? drive->model().get_cJc() : arm->getModel().get_cJc(), arm->getCameraVelocity());
    }
    if (!ok)
      break;
    if (progress && k % 20 == 0)
      progress(static_cast<double>(k) / static_cast<double>(total));
  }
  RunResult r = finishRun(spec, rec, limits.get(), stop, ok, failure);
  if (detected > 0) {
    r.metrics.est_err_t = std::sqrt(sum_t2 / detected);
    r.metrics.est_err_r = std::sqrt(sum_r2 / detected);
  }
  r.metrics.lost_frames = lost;
  r.metrics.a_w_peak = a_w_peak;
  r.metrics.min_image_margin_px = min_image_margin;
  r.metrics.start_image_margin_px = start_image_margin;
  r.metrics.final_image_margin_px = image_margin;
  if (drive) {
    r.metrics.active_steps = drive->mapping().getConstrainedSteps();
    r.metrics.relaxed_steps = drive->mapping().getRelaxedSteps();
    r.metrics.fallback_steps = drive->mapping().getFallbackSteps();
  }
  return r;
}
} // namespace sovs::study
