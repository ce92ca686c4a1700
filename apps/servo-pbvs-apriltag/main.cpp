// SPDX-License-Identifier: GPL-3.0-or-later
// Position-based visual servoing on an AprilTag for a robot that takes camera-frame velocity commands, with the
// first- or second-order law of vpPBVSVelocityController (the paper's section IV). The loop is that of ViSP's
// servoFrankaPBVS and servoAfma6AprilTagPBVS examples: grab, detect, estimate cMo, compute v, send it, log.
// By default everything is simulated (the tag rendered from the pose of the simulated Gen3, or of ViSP's
// free-flying camera), so the program runs end to end without hardware. With --limits-mode qp the twist is turned into
// the arm's joint velocity command by vpConstrainedVelocityCommand, within the arm's limits and keeping the tag in
// view.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <visp3/core/vpExponentialMap.h>
#include <visp3/core/vpImagePoint.h>
#include <visp3/core/vpIoTools.h>
#include <visp3/core/vpRxyzVector.h>
#include <visp3/core/vpThetaUVector.h>
#include <visp3/core/vpTime.h>
#include <visp3/core/vpXmlParserCamera.h>
#include <visp3/gui/vpDisplayX.h>
#include <visp3/io/vpVideoReader.h>
#include <visp3/robot/vpSimulatorCamera.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpConstrainedVelocityCommand.h>
#include <visp3/sovs/vpEigenViSP.h>
#include <visp3/sovs/vpPBVSVelocityController.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/tag_pose/vpTagPoseEstimator.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>
#include <visp3/study/optionValues.h>
#ifdef VISP_HAVE_V4L2
#include <visp3/sensor/vpV4l2Grabber.h>
#endif
#ifdef SOVS_HAVE_OPENCV_VIDEOIO
#include <opencv2/videoio.hpp>
#include <visp3/core/vpImageConvert.h>
#endif

namespace
{
// Table II and the marker of section IV, in the Gen3 base frame. The paper's marker has z out of its face; the tag
// frame of vpTagPoseEstimator has z into it, hence the half turn about x.
const vpHomogeneousMatrix bMtag = vpPaperScene::tableII_bMo() * vpHomogeneousMatrix(0., 0., 0., M_PI, 0., 0.);
const vpHomogeneousMatrix bMc0 = vpPaperScene::tableII_bMc0();
const vpHomogeneousMatrix bMcd = vpPaperScene::tableII_bMcd();

struct Options {
  std::string source = "sim", robot = "gen3-sim", intrinsics, camera_name = "Camera", law = "SO-Lv", feature = "L1";
  std::string csv = "servo-pbvs-apriltag.csv", camera_site; // camera_site: empty, the arm file's own
  std::string limits_mode = "none";                         // none: camera twists; qp: constrained joint velocities
  double visibility_margin = 20.;                           // in [px]: with --limits-mode qp
  bool visibility_margin_given = false;
  vpArmDescription arm;    // the simulated arm, unless --robot camera-sim
  double tag_size = 0.025; // in [m]: black border; the Table II start keeps a 0.025 m tag in view
  int tag_id = 0;
  double kp = -1., kd = -1.; // negative: the paper's gains
  double duration = 10.;     // in [s]
  double rate = 20.;         // in [Hz]: the simulated camera's frame rate
  double max_vt = 0.5;       // in [m/s]: camera speed saturation
  double max_vr = 90.;       // in [deg/s]: camera rotation speed saturation
  vpHomogeneousMatrix cdMo = bMcd.inverse() * bMtag;
  bool no_display = false, check = false, help = false;
};

// The bounds of the numeric options, stated by usage() and enforced by parseOptions().
const sovs_apps::Bounds tag_size_bounds = sovs_apps::closed(1e-4, 1.), duration_bounds = sovs_apps::aboveZero(3600.);
// At 20 Hz the sampled loop needs kp dt < 2 (FO) and kd dt < 2 (SO).
const sovs_apps::Bounds gain_bounds = sovs_apps::aboveZero(40.);
const int max_tag_id = 586; // tag36h11 has 587 ids
const sovs_apps::Bounds vt_bounds = sovs_apps::aboveZero(10.), vr_bounds = sovs_apps::aboveZero(720.);
// Below half of the smaller side of a 640 x 480 image, less a pixel.
const sovs_apps::Bounds margin_bounds = sovs_apps::closed(0., 200.);

void usage(const char *name)
{
  std::cout << "Usage: " << name << " [options]\n"
            << "  --source sim | v4l2:/dev/videoN | opencv:N | seq:path/%04d.png   image source (sim)\n"
            << "  --robot gen3-sim | gen3 | ur5e | panda | FILE | camera-sim   a simulated arm in camera-velocity\n"
            << "                            mode (gen3-sim: the Gen3; FILE: an MJCF file), or vpSimulatorCamera\n"
            << "  --camera-site <name>      the arm model's site of the camera (default the file's own)\n"
            << "  --tag-size <m> (0.025; " << tag_size_bounds.text("size") << ")  --tag-id <id> (0; 0 to " << max_tag_id
            << ")\n"
            << "  --intrinsics <file.xml> [--camera-name <name>]   default: Gen3 colour 1280x720\n"
            << "  --law FO | SO-fd | SO-Lv (SO-Lv)  --feature L1 | L2 (L1)\n"
            << "  --kp <gain> --kd <gain>   default FO 0.4; SO kp 6 (fd) / 4.5 (Lv) with L1, 5 with L2; kd 2 sqrt(kp)\n"
            << "                            " << gain_bounds.text("kp") << ", " << gain_bounds.text("kd")
            << " (the 20 Hz loop needs kp dt, kd dt < 2); FO takes no kd\n"
            << "  --cdMo x y z rx ry rz     desired tag pose in the camera, m and deg, R = Rz Ry Rx (Table II); z > 0\n"
            << "  --max-velocity <m/s> <deg/s>   camera twist saturation (0.5 90; " << vt_bounds.text("vt") << ", "
            << vr_bounds.text("vr") << ")\n"
            << "  --limits-mode none | qp (none)   qp: joint velocity commands within the arm's limits\n"
            << "                            (speed, range, acceleration) that keep the tag in view\n"
            << "  --visibility-margin <px>  kept from the image border with qp (20; " << margin_bounds.text("PX")
            << ")\n"
            << "  --duration <s> (10; " << duration_bounds.text("T") << ")  --csv <file>  --no-display\n"
            << "  --check                   exit 1 unless the final error is below 2 mm and 0.5 deg\n";
}

std::string oneOf(const std::string &option, const std::string &value, const std::vector<std::string> &names)
{
  std::string list;
  for (const std::string &n : names) {
    if (n == value)
      return value;
    list += (list.empty() ? "" : ", ") + n;
  }
  throw vpException(vpException::badValue, "%s: unknown value '%s' (expected %s)", option.c_str(), value.c_str(),
                    list.c_str());
}

// The image source: sim, or a kind and its argument (v4l2:/dev/video0, opencv:0, seq:images/%04d.png).
void checkSource(const std::string &source)
{
  const std::string kind = source.substr(0, source.find(':'));
  const std::string arg = source.find(':') == std::string::npos ? "" : source.substr(source.find(':') + 1);
  if (kind == "sim" && arg.empty())
    return;
  if ((kind == "v4l2" || kind == "seq") && !arg.empty())
    return;
  if (kind == "opencv") {
    sovs_apps::parseInteger("--source opencv:N", arg, 0, 255);
    return;
  }
  throw vpException(vpException::badValue,
                    "--source: '%s' is none of sim, v4l2:/dev/videoN, opencv:N, seq:path/%%04d.png", source.c_str());
}

// Every value is checked where it is read, and the message names the option and the value.
Options parseOptions(int argc, char **argv)
{
  Options o;
  bool kd_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](int k = 1) -> std::string {
      if (i + k >= argc)
        throw vpException(vpException::badValue, "option %s needs %d value(s) (see --help)", a.c_str(), k);
      return argv[++i];
    };
    if (a == "--source") {
      o.source = value();
      checkSource(o.source);
    } else if (a == "--robot") {
      o.robot = value();
    } else if (a == "--camera-site") {
      o.camera_site = value();
    } else if (a == "--intrinsics") {
      o.intrinsics = value();
      if (!vpIoTools::checkFilename(o.intrinsics))
        throw vpException(vpException::ioError, "--intrinsics: '%s' does not exist", o.intrinsics.c_str());
    } else if (a == "--camera-name") {
      o.camera_name = value();
    } else if (a == "--law") {
      o.law = oneOf(a, value(), {"FO", "SO-fd", "SO-Lv"});
    } else if (a == "--feature") {
      o.feature = oneOf(a, value(), {"L1", "L2"});
    } else if (a == "--csv") {
      o.csv = value();
      if (o.csv.empty())
        throw vpException(vpException::badValue, "--csv expects a file name, got ''");
    } else if (a == "--tag-size") {
      o.tag_size = sovs_apps::parseNumber(a, value(), "size", tag_size_bounds);
    } else if (a == "--tag-id") {
      o.tag_id = static_cast<int>(sovs_apps::parseInteger(a, value(), 0, max_tag_id));
    } else if (a == "--kp") {
      o.kp = sovs_apps::parseNumber(a, value(), "kp", gain_bounds);
    } else if (a == "--kd") {
      o.kd = sovs_apps::parseNumber(a, value(), "kd", gain_bounds);
      kd_given = true;
    } else if (a == "--max-velocity") {
      o.max_vt = sovs_apps::parseNumber("--max-velocity vt", value(2), "vt", vt_bounds);
      o.max_vr = sovs_apps::parseNumber("--max-velocity vr", value(), "vr", vr_bounds);
    } else if (a == "--limits-mode") {
      o.limits_mode = oneOf(a, value(), {"none", "qp"});
    } else if (a == "--visibility-margin") {
      o.visibility_margin = sovs_apps::parseNumber(a, value(), "PX", margin_bounds);
      o.visibility_margin_given = true;
    } else if (a == "--duration") {
      o.duration = sovs_apps::parseNumber(a, value(), "T", duration_bounds);
    } else if (a == "--cdMo") {
      double p[6];
      const char *names[6] = {"x", "y", "z", "rx", "ry", "rz"};
      for (int k = 0; k < 6; ++k)
        p[k] = sovs_apps::parseNumber("--cdMo " + std::string(names[k]), value(6 - k), names[k],
                                      k == 2 ? sovs_apps::aboveZero(10.) : sovs_apps::closed(-1e3, 1e3));
      o.cdMo = vpPaperScene::pose(p[0], p[1], p[2], p[3], p[4], p[5]);
    } else if (a == "--no-display") {
      o.no_display = true;
    } else if (a == "--check") {
      o.check = true;
    } else if (a == "--help") {
      o.help = true;
    } else {
      throw vpException(vpException::badValue, "unknown option '%s' (see --help)", a.c_str());
    }
  }
  if (o.robot == "camera-sim" && !o.camera_site.empty())
    throw vpException(vpException::badValue, "--camera-site %s: --robot camera-sim has no arm", o.camera_site.c_str());
  if (o.robot == "camera-sim" && o.limits_mode == "qp")
    throw vpException(vpException::badValue, "--limits-mode qp: --robot camera-sim has no arm, no joint to command");
  if (o.visibility_margin_given && o.limits_mode != "qp")
    throw vpException(vpException::badValue, "--visibility-margin %g: the margin applies with --limits-mode qp only",
                      o.visibility_margin);
  if (o.robot != "camera-sim")
    o.arm = vpArmDescription::fromRobotOption(o.robot == "gen3-sim" ? "gen3" : o.robot, o.camera_site);
  if (kd_given && o.law == "FO")
    throw vpException(vpException::badValue, "--kd %g: the FO law has no derivative gain", o.kd);
  return o;
}

// The camera pose in the robot's reference frame, as vpRobot::getPosition() gives it: (x, y, z) in m and
// vpRxyzVector angles in rad, the convention of ViSP's robots and simulators.
vpHomogeneousMatrix get_fMc(vpRobot &robot)
{
  vpColVector p;
  robot.getPosition(vpRobot::REFERENCE_FRAME, p);
  return vpHomogeneousMatrix(vpTranslationVector(p[0], p[1], p[2]), vpRotationMatrix(vpRxyzVector(p[3], p[4], p[5])));
}

// The simulated robots at the Table II start; each setVelocity() call then advances one camera period. A real robot
// is created here instead (vpRobotFranka, vpRobotAfma6, ... with its eMc set) and servo() drives it unchanged.
std::unique_ptr<vpRobot> makeSimulatedRobot(const Options &o)
{
  if (o.robot != "camera-sim") {
    std::unique_ptr<vpSimulatorMujocoArm> arm(new vpSimulatorMujocoArm(o.arm));
    // The arm's hard joint speed limits (its nominal ones where its file has no hard set), which its velocity
    // controller keeps by scaling a command beyond them along its own direction (the limits-aware mapping at velocity
    // level); the steps it scaled are reported.
    arm->setVelocityLimits(o.arm.velocityLimits(o.arm.hard_speed_limits.size() > 0 ? "hard" : "nominal"));
    arm->setCameraPose(bMc0, o.arm.home);
    arm->setSamplingTime(1. / o.rate);
    return std::unique_ptr<vpRobot>(arm.release());
  }
  std::unique_ptr<vpSimulatorCamera> camera(new vpSimulatorCamera);
  // Its own saturation (1 m/s, 90 deg/s by default) lifted: servo() saturates the command to --max-velocity.
  camera->setMaxTranslationVelocity(5.);
  camera->setMaxRotationVelocity(vpMath::rad(360.));
  camera->setPosition(bMc0);
  camera->setSamplingTime(1. / o.rate);
  return std::unique_ptr<vpRobot>(camera.release());
}

// Returns a function filling I with the next image, false at the end of a sequence.
std::function<bool(vpImage<unsigned char> &)> openSource(const Options &o, vpRobot &robot,
                                                         const vpCameraParameters &cam)
{
  const std::string kind = o.source.substr(0, o.source.find(':'));
  const std::string arg = o.source.find(':') == std::string::npos ? "" : o.source.substr(o.source.find(':') + 1);
  if (kind == "sim") {
    auto camera = std::make_shared<vpSimulatedTagCamera>(cam, vpSimulatedTagCamera::gen3Width,
                                                         vpSimulatedTagCamera::gen3Height, o.tag_size, o.tag_id);
    return [camera, &robot](vpImage<unsigned char> &I) {
      camera->acquire(I, get_fMc(robot).inverse() * bMtag);
      return true;
    };
  }
#ifdef VISP_HAVE_V4L2
  if (kind == "v4l2") {
    auto g = std::make_shared<vpV4l2Grabber>();
    g->setDevice(arg);
    g->setScale(1);
    return [g](vpImage<unsigned char> &I) {
      if (I.getSize() == 0)
        g->open(I);
      g->acquire(I);
      return true;
    };
  }
#endif
#ifdef SOVS_HAVE_OPENCV_VIDEOIO
  if (kind == "opencv") {
    auto cap = std::make_shared<cv::VideoCapture>(std::stoi(arg));
    if (!cap->isOpened())
      throw vpException(vpException::ioError, "cannot open camera %s", arg.c_str());
    return [cap](vpImage<unsigned char> &I) {
      cv::Mat frame;
      if (!cap->read(frame))
        return false;
      vpImageConvert::convert(frame, I);
      return true;
    };
  }
#endif
  if (kind == "seq") {
    auto reader = std::make_shared<vpVideoReader>();
    reader->setFileName(arg);
    return [reader](vpImage<unsigned char> &I) {
      if (I.getSize() == 0)
        reader->open(I);
      else if (reader->end())
        return false;
      reader->acquire(I);
      return true;
    };
  }
  throw vpException(vpException::badValue, "image source '%s' unknown or not built in", o.source.c_str());
}
// Draws the detection; false when the user clicked to stop.
bool show(const vpImage<unsigned char> &I, const vpTagPoseEstimator &estimator, const vpCameraParameters &cam,
          const Options &o, bool detected)
{
  vpDisplay::display(I);
  if (detected) {
    for (const vpImagePoint &c : estimator.getCorners())
      vpDisplay::displayCross(I, c, 15, vpColor::green, 2);
    vpDisplay::displayFrame(I, estimator.get_cMo(), cam, o.tag_size, vpColor::none, 2);
  }
  vpDisplay::displayText(I, 20, 20, detected ? o.law + " " + o.feature : "tag lost: braking",
                         detected ? vpColor::green : vpColor::red);
  vpDisplay::displayText(I, 40, 20, "Click to stop", vpColor::red);
  vpDisplay::flush(I);
  return !vpDisplay::getClick(I, false);
}
// The loop of a real robot program, for any vpRobot in camera-frame velocity control: grab, detect, estimate cMo,
// compute v, saturate it, send it, log. The measured camera twist is that between the robot's poses at two successive
// images. A simulated robot advances one camera period per setVelocity() and runs on simulated time; a real one moves
// by itself, on the clock, the grabber setting the pace. Returns true when the final error meets --check.
bool servo(vpRobot &robot, const Options &o, const vpCameraParameters &cam, bool simulated)
{
  auto acquire = openSource(o, robot, cam);
  const bool fo = o.law == "FO";
  vpPBVSVelocityController servo(fo ? vpPBVSVelocityController::FIRST_ORDER : vpPBVSVelocityController::SECOND_ORDER,
                                 o.feature == "L1" ? vpPBVSVelocityController::TRANSLATION_CDMC
                                                   : vpPBVSVelocityController::TRANSLATION_CMO,
                                 o.cdMo);
  // The paper's gains; its printed kd = 0.5 lets the tag leave the image, so kd defaults to critical damping.
  const double kp = o.kp >= 0. ? o.kp : (fo ? 0.4 : (o.feature == "L2" ? 5. : (o.law == "SO-fd" ? 6. : 4.5)));
  servo.setGains(kp, o.kd >= 0. ? o.kd : 2. * std::sqrt(kp));
  if (!fo)
    servo.setErrorDerivative(o.law == "SO-fd" ? vpServoSecondOrder::ERROR_DERIVATIVE_FINITE_DIFFERENCE
                                              : vpServoSecondOrder::ERROR_DERIVATIVE_LV,
                             1. / o.rate);
  vpTagPoseEstimator estimator(o.tag_size, o.tag_id, cam);
  const double half = 0.5 * o.tag_size;
  const std::vector<vpPoint> corners = {vpPoint(-half, -half, 0.), vpPoint(half, -half, 0.), vpPoint(half, half, 0.),
                                        vpPoint(-half, half, 0.)};
  // --limits-mode qp: the twist becomes a joint velocity command within the arm's speed, range and acceleration limits
  // that keeps the tag's corners the margin away from the image border, sent to the arm's joint velocity interface.
  std::unique_ptr<vpMujocoArmModel> model;
  std::unique_ptr<vpConstrainedVelocityCommand> command;
  bool visibility_set = false;
  if (o.limits_mode == "qp") {
    model.reset(new vpMujocoArmModel(o.arm));
    const double period = 1. / o.rate;
    command.reset(new vpConstrainedVelocityCommand(*model, period));
    const Eigen::VectorXd dq_max =
        sovs::asEigen(o.arm.velocityLimits(o.arm.hard_speed_limits.size() > 0 ? "hard" : "nominal"));
    // The rows predict the position at the end of a period as a ramp from the old command to the new one; a drive that
    // reaches the new one at once goes up to dt dq_max / 2 further: each finite range is narrowed by that much.
    Eigen::VectorXd q_min = model->getJointLowerLimits(), q_max = model->getJointUpperLimits();
    for (Eigen::Index i = 0; i < q_min.size(); ++i)
      if (std::isfinite(q_min[i]) && std::isfinite(q_max[i]) && std::isfinite(dq_max[i])) {
        q_min[i] += 0.5 * period * dq_max[i];
        q_max[i] -= 0.5 * period * dq_max[i];
      }
    command->setJointLimits(q_min, q_max, dq_max);
    if (o.arm.acceleration_limits.size() == model->nq())
      command->setAccelerationLimits(sovs::asEigen(o.arm.acceleration_limits));
    command->setObjectPoints(corners);
    servo.setConstrainedCommand(command.get());
  }
  auto jointPositions = [&robot]() {
    vpColVector q;
    robot.getPosition(vpRobot::JOINT_STATE, q);
    return q;
  };
  // The camera twist is saturated as ViSP's robots do (vpRobot::saturateVelocities(), which keeps its direction),
  // before it is sent and logged; a real robot keeps its own saturation besides.
  vpColVector v_max(6);
  for (unsigned int i = 0; i < 3; ++i) {
    v_max[i] = o.max_vt;
    v_max[i + 3] = vpMath::rad(o.max_vr);
  }
  robot.setRobotState(vpRobot::STATE_VELOCITY_CONTROL);

  vpImage<unsigned char> I;
  std::unique_ptr<vpDisplay> display;
  std::ofstream csv(o.csv);
  // A log that cannot be written stops the loop (and the robot, below): a run is not made blind.
  auto checkLog = [&]() {
    if (!csv)
      throw vpException(vpException::ioError, "cannot write %s", o.csv.c_str());
  };
  checkLog();
  csv << "t,detected,e0,e1,e2,e3,e4,e5,v0,v1,v2,v3,v4,v5\n";
  const double t0 = vpTime::measureTimeMs();
  double t = 0., t_prev = 0.;
  bool detected = false;
  unsigned long saturated = 0, images = 0, lost = 0;
  // The true smallest distance of the tag's corners to the image border (px, negative outside), simulated images only.
  double border = std::numeric_limits<double>::infinity();
  vpHomogeneousMatrix fMc_prev = get_fMc(robot);
  vpColVector v_measured(6, 0.);
  for (unsigned long k = 0;; ++k) {
    const double t_loop_ms = vpTime::measureTimeMs();
    t = simulated ? static_cast<double>(k) / o.rate : 1e-3 * (t_loop_ms - t0);
    if (t >= o.duration || !acquire(I))
      break;
#ifdef VISP_HAVE_X11
    if (!o.no_display && !display && std::getenv("DISPLAY"))
      display.reset(new vpDisplayX(I, 0, 0, "servo-pbvs-apriltag"));
#endif
    const double dt = k == 0 ? 1. / o.rate : std::max(t - t_prev, 1e-3);
    t_prev = t;
    const vpHomogeneousMatrix fMc = get_fMc(robot);
    if (k > 0)
      v_measured = vpExponentialMap::inverse(fMc_prev.inverse() * fMc, dt);
    fMc_prev = fMc;
    detected = estimator.track(I) == vpTagPoseEstimator::TAG_DETECTED;
    ++images;
    lost += !detected;
    if (simulated) {
      const vpHomogeneousMatrix cMtag = fMc.inverse() * bMtag;
      for (vpPoint p : corners) {
        p.changeFrame(cMtag);
        const double u = cam.get_u0() + cam.get_px() * p.get_X() / p.get_Z();
        const double w = cam.get_v0() + cam.get_py() * p.get_Y() / p.get_Z();
        border = std::min({border, u, I.getWidth() - 1. - u, w, I.getHeight() - 1. - w});
      }
    }
    const vpColVector v_law = detected ? servo.update(estimator.get_cMo(), v_measured, dt)
                                       : servo.updateWithoutMeasurement(dt); // brake smoothly while the tag is lost
    vpColVector v = vpRobot::saturateVelocities(v_law, v_max);
    saturated += (v - v_law).frobeniusNorm() > 0.;
    vpColVector dq;
    if (command) {
      const vpColVector q = jointPositions();
      if (detected) { // the tag's pose in the base frame of the model, from the joint positions
        model->update(sovs::asEigen(q), Eigen::VectorXd::Zero(q.size()));
        command->setObjectPose(model->get_fMc() * estimator.get_cMo());
        if (!visibility_set) {
          command->setVisibility(cam, I.getWidth(), I.getHeight(), o.visibility_margin);
          visibility_set = true;
        }
      }
      dq = servo.computeJointVelocity(q, v);
      v = sovs::toVisp(command->getCameraVelocity()); // the twist the joint command realises, logged
    }

    csv << t << "," << detected;
    for (unsigned int i = 0; i < 12; ++i)
      csv << "," << (i < 6 ? servo.getError()[i] : v[i - 6]);
    csv << "\n";
    checkLog();
    if (display && !show(I, estimator, cam, o, detected))
      break;
    if (command)
      robot.setVelocity(vpRobot::JOINT_STATE, dq);
    else
      robot.setVelocity(vpRobot::CAMERA_FRAME, v);
    if (simulated && display) // at the camera's rate, to be watched
      vpTime::wait(t_loop_ms, 1e3 / o.rate);
  }
  robot.setRobotState(vpRobot::STATE_STOP);
  csv.close();
  checkLog();

  // The error a real program knows: the last measured pose against the desired one.
  const vpHomogeneousMatrix cdMc = o.cdMo * estimator.get_cMo().inverse();
  const double et = cdMc.getTranslationVector().frobeniusNorm();
  const double er = vpMath::deg(vpThetaUVector(cdMc.getRotationMatrix()).getTheta());
  std::cout << o.law << " " << o.feature << " after " << t << " s: measured error " << 1e3 * et << " mm, " << er
            << " deg" << (detected ? "" : " (tag not seen in the last image)");
  if (simulated) {
    const vpHomogeneousMatrix cdMc_true = o.cdMo * bMtag.inverse() * get_fMc(robot);
    std::cout << "; true " << 1e3 * cdMc_true.getTranslationVector().frobeniusNorm() << " mm, "
              << vpMath::deg(vpThetaUVector(cdMc_true.getRotationMatrix()).getTheta()) << " deg";
  }
  std::cout << "; tag lost in " << lost << " of " << images << " images";
  if (simulated)
    std::cout << ", its corners " << border << " px from the image border at the closest";
  if (command)
    std::cout << "; limits qp: " << command->getConstrainedSteps() << " joint commands constrained, "
              << command->getRelaxedSteps() << " relaxed, " << command->getFallbackSteps() << " fallback";
  std::cout << "; " << saturated << " commands saturated to " << o.max_vt << " m/s, " << o.max_vr << " deg/s; log in "
            << o.csv << std::endl;
  return detected && et < 2e-3 && er < 0.5;
}
} // namespace

int main(int argc, char **argv)
{
  try {
    const Options o = parseOptions(argc, argv);
    if (o.help) {
      usage(argv[0]);
      return EXIT_SUCCESS;
    }
    vpCameraParameters cam = vpSimulatedTagCamera::getGen3ColorCamera720p();
    vpXmlParserCamera parser;
    if (!o.intrinsics.empty() &&
        parser.parse(cam, o.intrinsics, o.camera_name, vpCameraParameters::perspectiveProjWithoutDistortion) !=
            vpXmlParserCamera::SEQUENCE_OK)
      throw vpException(vpException::ioError, "no camera '%s' in %s", o.camera_name.c_str(), o.intrinsics.c_str());

    std::unique_ptr<vpRobot> robot = makeSimulatedRobot(o);
    const bool converged = servo(*robot, o, cam, o.source == "sim");
    if (const vpSimulatorMujocoArm *arm = dynamic_cast<const vpSimulatorMujocoArm *>(robot.get()))
      std::cout << "Arm limits: " << arm->getLimitStatus().velocity_clamp_steps
                << " physics steps with the joint speeds scaled to their limits, "
                << arm->getLimitStatus().torque_clamp_steps << " with a torque at its limit" << std::endl;
    return o.check && !converged ? EXIT_FAILURE : EXIT_SUCCESS;
  } catch (const vpException &e) {
    std::cerr << "servo-pbvs-apriltag: " << e.getStringMessage() << std::endl;
  } catch (const std::exception &e) {
    std::cerr << "servo-pbvs-apriltag: " << e.what() << std::endl;
  } catch (...) {
    std::cerr << "servo-pbvs-apriltag: unknown exception" << std::endl;
  }
  return EXIT_FAILURE;
}
