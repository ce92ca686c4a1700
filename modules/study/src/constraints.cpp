// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/constraints.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/robot_mujoco/vpArmDescription.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>
#include <visp3/sovs/vpEigenViSP.h>
#include <visp3/vision_sim/vpSimulatedTagCamera.h>

namespace sovs::study
{
vpCameraParameters visibilityCamera()
{
  return vpSimulatedTagCamera::getGen3ColorCamera720p();
}

double imageMargin(const Scene &scene, const vpHomogeneousMatrix &bMc)
{
  static const vpCameraParameters cam = visibilityCamera();
  const vpHomogeneousMatrix cMo = bMc.inverse() * scene.bMo;
  double margin = std::numeric_limits<double>::infinity();
  for (const vpColVector &P : scene.corners()) {
    const vpColVector cP = cMo * P;
    if (!(cP[2] >= 1e-3))
      return -std::numeric_limits<double>::infinity();
    double u = 0., v = 0.;
    vpMeterPixelConversion::convertPoint(cam, cP[0] / cP[2], cP[1] / cP[2], u, v);
    margin = std::min({margin, u, image_width - 1. - u, v, image_height - 1. - v});
  }
  return margin;
}

namespace
{
// The plant counts a step where its dynamics ask for a speed even 1e-15 rad/s beyond the limit, or a torque on the
// limit itself, as a step on that limit; the QP holds its rows to the rounding of its solve and of the plant's step.
// Its limits are therefore a relative 1e-6 inside the plant's.
const double inside = 1. - 1e-6;
} // namespace

void setArmLimits(vpConstrainedJointMapping &qp, const vpSimulatorMujocoArm &plant, vpArmModel &model_qp, double dt,
                  bool derive_acceleration, const Options &opt)
{
  const vpMujocoArmModel &model = plant.getModel();
  const Eigen::VectorXd tau_max = inside * sovs::asEigen(plant.getTorqueLimits()),
                        dq_max = inside * sovs::asEigen(plant.getVelocityLimits());
  const vpArmDescription arm = vpArmDescription::fromFile(model.getModelFile(), opt.camera_site);
  const bool from_file = arm.acceleration_limits.size() == plant.nq();
  Eigen::VectorXd ddq_max(plant.nq());
  if (from_file) {
    ddq_max = sovs::asEigen(arm.acceleration_limits);
  } else {
    // Without an acceleration limit the viability rows would take any deceleration, which the torque limits do not
    // give: a joint near its range end, fast, asks for more torque than there is. The acceleration each joint's
    // torque limit gives it alone at the posture of the start, tau_max,i / M_ii, stands for it; the torque rows stay
    // hard beside it.
    const vpColVector q0 = plant.getJointPositions();
    model_qp.update(sovs::asEigen(q0), Eigen::VectorXd::Zero(q0.size()));
    const Eigen::MatrixXd &M = model_qp.get_M();
    for (Eigen::Index i = 0; i < ddq_max.size(); ++i)
      ddq_max[i] = tau_max[i] / M(i, i);
  }
  // The QP predicts the position at the end of the step as q + dt dq + dt^2 ddq / 2, MuJoCo's semi-implicit Euler
  // scheme reaches up to dt^2 ddq / 2 further: each finite range is narrowed by that much at each end.
  Eigen::VectorXd q_min = model.getJointLowerLimits(), q_max = model.getJointUpperLimits();
  for (Eigen::Index i = 0; i < q_min.size(); ++i)
    if (std::isfinite(q_min[i]) && std::isfinite(q_max[i])) {
      const double middle = 0.5 * (q_min[i] + q_max[i]),
                   half = 0.5 * inside * (q_max[i] - q_min[i]) - 0.5 * dt * dt * ddq_max[i];
      q_min[i] = middle - half;
      q_max[i] = middle + half;
    }
  qp.setTorqueLimits(tau_max);
  qp.setJointLimits(q_min, q_max, dq_max);
  if (from_file || derive_acceleration)
    qp.setAccelerationLimits(ddq_max);
  if (arm.torque_rate_limits.size() == plant.nq())
    qp.setTorqueRateLimits(sovs::asEigen(arm.torque_rate_limits));
}

void setVisibility(vpConstrainedJointMapping &qp, const Scene &scene, const vpHomogeneousMatrix &fMo,
                   const Options &opt)
{
  qp.setVisibility(visibilityCamera(), image_width, image_height, opt.visibility_margin);
  std::vector<vpPoint> points;
  for (const vpColVector &P : scene.corners())
    points.emplace_back(P[0], P[1], P[2]);
  qp.setObjectPoints(points);
  qp.setObjectPose(fMo);
}

bool hasVisibility(const RunSpec &spec, const Options &opt)
{
  return opt.limits_mode == "qp" &&
         (!isPbvs(spec.feature) || spec.scenario.rfind("real-", 0) == 0 || opt.visibility_margin_given);
}

bool isLimitsComparisonRun(const RunSpec &spec)
{
  return spec.controller == Controller::SO && (spec.scenario == "fixed-ibvs" || spec.scenario.rfind("real-", 0) == 0);
}

bool comparesAs(const RunSpec &spec, const Options &opt, const std::string &mode)
{
  return isLimitsComparisonRun(spec) && opt.limits_mode == mode &&
         (spec.scenario.rfind("real-", 0) != 0 || opt.real_so_kd == 0.5);
}

std::string limitsComparisonFolder(const std::string &out_dir, const std::string &mode)
{
  return out_dir + "/limits-" + mode;
}

Plan limitsComparisonPlan(const Plan &study, const std::string &mode)
{
  Plan plan;
  for (size_t i = 0; i < study.runs.size(); ++i) {
    const RunSpec &spec = study.runs[i];
    if (!isLimitsComparisonRun(spec) || comparesAs(spec, study.options[i], mode))
      continue;
    Options o = study.options[i];
    o.limits_mode = mode;
    o.limits_aware = false;
    if (spec.scenario.rfind("real-", 0) == 0)
      o.real_so_kd = 0.5;
    o.out_dir = limitsComparisonFolder(study.options[i].out_dir, mode);
    o.plots = false;
    plan.runs.push_back(spec);
    plan.options.push_back(o);
  }
  return plan;
}

std::string constraintsHeader()
{
  return "run,limits_mode,active_steps,relaxed_steps,fallback_steps,start_image_margin_px,min_image_margin_px,"
         "final_image_margin_px";
}

std::string constraintsRow(const RunResult &r, const Options &opt)
{
  const Metrics &m = r.metrics;
  std::ostringstream s;
  s << r.spec.id() << ',' << opt.limits_mode << ',' << m.active_steps << ',' << m.relaxed_steps << ','
    << m.fallback_steps << ',' << std::setprecision(6) << m.start_image_margin_px << ',' << m.min_image_margin_px << ','
    << m.final_image_margin_px;
  return s.str();
}

ConstraintsFile::ConstraintsFile(const std::string &path_) : path(path_), f(path_)
{
  checkWritten(f, path);
  f << constraintsHeader() << '\n';
  f.flush();
  checkWritten(f, path);
}

void ConstraintsFile::append(const RunResult &r, const Options &opt)
{
  f << constraintsRow(r, opt) << '\n';
  f.flush();
  checkWritten(f, path);
}
} // namespace sovs::study
