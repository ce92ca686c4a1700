// SPDX-License-Identifier: GPL-3.0-or-later
// The arm of the study: its speed limits, its initial posture, its null-space objective, and what each run reports
// of the limits it reached.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpComputedTorque.h>

#include <visp3/study/recorder.h>
#include <visp3/study/runs.h>
#include <visp3/study/scenarios.h>

namespace sovs::study
{
void applyVelocityLimits(vpSimulatorMujocoArm &plant, const Options &opt)
{
  if (opt.velocity_limits == "nominal")
    return;
  if (opt.velocity_limits == "hard") {
    plant.setVelocityLimits(
        vpArmDescription::fromFile(plant.getModel().getModelFile(), opt.camera_site).velocityLimits("hard"));
    return;
  }
  plant.setVelocityLimits(vpColVector(plant.nq(), 1e6));
}

double rangeMargin(const vpMujocoArmModel &model, const vpColVector &q)
{
  const Eigen::VectorXd &q_min = model.getJointLowerLimits(), &q_max = model.getJointUpperLimits();
  if (q.size() != model.nq())
    throw vpException(vpException::dimensionError, "rangeMargin: the posture has %u values, the arm %u joints",
                      q.size(), model.nq());
  double margin = 1.;
  for (unsigned int i = 0; i < model.nq(); ++i) {
    if (!std::isfinite(q[i]))
      throw vpException(vpException::badValue, "rangeMargin: joint %u of the posture is %g", i + 1, q[i]);
    if (std::isfinite(q_min(i)) && std::isfinite(q_max(i)) && q_max(i) > q_min(i))
      margin = std::min(margin, std::min(q[i] - q_min(i), q_max(i) - q[i]) / (q_max(i) - q_min(i)));
  }
  return margin;
}

std::size_t choosePosture(const std::vector<double> &sigma_min, const std::vector<double> &margin, double min_margin)
{
  if (sigma_min.empty() || sigma_min.size() != margin.size())
    throw vpException(vpException::dimensionError,
                      "choosePosture: %u conditioning values and %u range margins, expected as many and at least one",
                      static_cast<unsigned int>(sigma_min.size()), static_cast<unsigned int>(margin.size()));
  if (!(min_margin >= 0. && min_margin < 0.5))
    throw vpException(vpException::badValue, "choosePosture: the range margin %g is not in [0, 0.5)", min_margin);
  for (std::size_t k = 0; k < sigma_min.size(); ++k)
    if (!std::isfinite(sigma_min[k]) || !std::isfinite(margin[k]))
      throw vpException(vpException::badValue, "choosePosture: candidate %u has sigma_min %g and range margin %g",
                        static_cast<unsigned int>(k), sigma_min[k], margin[k]);
  std::size_t best = 0;
  bool best_clear = false;
  for (std::size_t k = 0; k < sigma_min.size(); ++k) {
    const bool clear = margin[k] >= min_margin;
    // A clear candidate beats any that is not; among clear ones the best conditioned wins, among the others the one
    // farthest from its stops. The first of equals is kept.
    const bool better =
        k > 0 && (clear != best_clear ? clear : (clear ? sigma_min[k] > sigma_min[best] : margin[k] > margin[best]));
    if (k == 0 || better) {
      best = k;
      best_clear = clear;
    }
  }
  return best;
}

vpColVector placeArm(vpSimulatorMujocoArm &plant, const Scene &scene, const Options &opt)
{
  vpMujocoArmModel::IkParameters params;
  params.candidates = opt.ik_candidates;
  vpMujocoArmModel &model = plant.getModel();
  const std::vector<vpColVector> candidates = model.inverseKinematicsSolutions(
      scene.bMc0, vpArmDescription::fromFile(model.getModelFile(), opt.camera_site).home, params);
  std::vector<double> sigma_min, margin;
  vpArmModel::Matrix6X cJc(6, model.nq());
  for (const vpColVector &q : candidates) {
    model.computeCameraPose(Eigen::Map<const Eigen::VectorXd>(q.data, q.size()), &cJc);
    const Eigen::Matrix<double, 6, 6> A = cJc * cJc.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(A, Eigen::EigenvaluesOnly);
    sigma_min.push_back(std::sqrt(std::max(eig.eigenvalues()(0), 0.)));
    margin.push_back(rangeMargin(model, q));
  }
  const vpColVector &q0 = candidates[choosePosture(sigma_min, margin, opt.posture_range_margin)];
  plant.setJointPositions(q0);
  return q0;
}

std::string placeArmForRun(vpSimulatorMujocoArm &plant, const Scene &scene, const Options &opt, const RunSpec &spec)
{
  try {
    placeArm(plant, scene, opt);
    return std::string();
  } catch (const vpException &e) {
    // Only a pose that no start of the inverse kinematics reached is the run's; anything else is the study's error.
    if (e.getCode() != vpException::fatalError)
      throw;
    const vpTranslationVector t = scene.bMc0.getTranslationVector();
    const vpThetaUVector tu(scene.bMc0.getRotationMatrix());
    std::ostringstream note;
    note << "run " << spec.id() << " not started: the arm cannot reach its initial camera pose (t = " << t[0] << " "
         << t[1] << " " << t[2] << " m, theta u = " << vpMath::deg(tu[0]) << " " << vpMath::deg(tu[1]) << " "
         << vpMath::deg(tu[2]) << " deg in the base frame): " << e.getMessage() << ". ";
    return note.str();
  }
}

RunResult unstartedRun(const RunSpec &spec, const Scene &scene, const Options &opt, unsigned int n_s,
                       unsigned int n_joints, const std::string &note)
{
  Recorder rec(scene, opt.out_dir + "/" + spec.id() + ".csv", n_s, n_joints);
  return finishRun(spec, rec, nullptr, false, false, note);
}

void configureNullSpace(vpComputedTorque &ct, const vpMujocoArmModel &model, const Options &opt)
{
  ct.setNullSpaceDamping(opt.null_damping);
  ct.setManipulabilityGain(opt.null_manipulability);
  ct.setJointCentring(model.getJointLowerLimits(), model.getJointUpperLimits(), opt.null_centring);
}

LimitMonitor::LimitMonitor(const vpSimulatorMujocoArm &plant_) : plant(plant_) {}

void LimitMonitor::sample(double t, const vpArmModel::Matrix6X &cJc, const vpColVector &v)
{
  const Eigen::Matrix<double, 6, 6> A = cJc * cJc.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(A, Eigen::EigenvaluesOnly);
  const double sigma = std::sqrt(std::max(eig.eigenvalues()(0), 0.));
  sigma_min = std::min(sigma_min, sigma);
  const vpSimulatorMujocoArm::vpLimitStatus &s = plant.getLimitStatus();
  const vpColVector q = plant.getJointPositions(), dq = plant.getJointVelocities(), tau = plant.getAppliedTorques();
  const vpColVector dq_max = plant.getVelocityLimits(), tau_max = plant.getTorqueLimits();
  const Eigen::VectorXd &q_min = plant.getModel().getJointLowerLimits(),
                        &q_max = plant.getModel().getJointUpperLimits();
  // The joint that is nearest to (or on) its limit when a limit is first reached.
  auto nearest = [&](int kind) {
    unsigned int best = 0;
    double best_ratio = -1.;
    for (unsigned int i = 0; i < plant.nq(); ++i) {
      double r = 0.;
      if (kind == 0)
        r = std::abs(tau[i]) / tau_max[i];
      else if (kind == 1)
        r = std::abs(dq[i]) / dq_max[i];
      else if (std::isfinite(q_min(i)))
        r = 1. - std::min(q[i] - q_min(i), q_max(i) - q[i]) / (q_max(i) - q_min(i));
      if (r > best_ratio) {
        best_ratio = r;
        best = i;
      }
    }
    return best;
  };
  const unsigned long counts[3] = {s.torque_clamp_steps, s.velocity_clamp_steps, s.joint_limit_steps};
  for (int kind = 0; kind < 3; ++kind)
    if (counts[kind] > 0 && first[kind].time < 0.) {
      first[kind].time = t;
      first[kind].joint = nearest(kind);
      first[kind].sigma = sigma;
      first[kind].speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }
}

void LimitMonitor::fill(Metrics &m) const
{
  const vpSimulatorMujocoArm::vpLimitStatus &s = plant.getLimitStatus();
  m.dq_peak_ratio = s.peak_velocity_ratio.maxCoeff();
  m.tau_peak_ratio = s.peak_torque_ratio.maxCoeff();
  m.sigma_min_J = std::isfinite(sigma_min) ? sigma_min : -1.;
}

std::string LimitMonitor::note() const
{
  const vpSimulatorMujocoArm::vpLimitStatus &s = plant.getLimitStatus();
  const char *names[3] = {"torque limit", "speed limit", "joint range"};
  const unsigned long counts[3] = {s.torque_clamp_steps, s.velocity_clamp_steps, s.joint_limit_steps};
  std::ostringstream note;
  for (int kind = 0; kind < 3; ++kind)
    if (counts[kind] > 0) {
      note << names[kind] << " on " << counts[kind] << " steps, first at t = " << first[kind].time << " s on joint "
           << first[kind].joint + 1 << " (sigma_min(J) " << first[kind].sigma << ", camera speed " << first[kind].speed
           << " m/s). ";
    }
  return note.str();
}

RunResult finishRun(const RunSpec &spec, Recorder &recorder, const LimitMonitor *limits, bool stopped, bool ok,
                    const std::string &note)
{
  std::string why = note;
  const std::string limit_note = limits ? limits->note() : std::string();
  why += limit_note;
  if (stopped)
    why += "interrupted. ";
  RunResult r;
  r.spec = spec;
  r.csv = spec.id() + ".csv";
  r.metrics = recorder.finish(ok && limit_note.empty() && !stopped, why);
  if (limits)
    limits->fill(r.metrics);
  // An interrupted run leaves no time series: every CSV in the folder has its metrics row.
  r.complete = !stopped;
  if (r.complete)
    recorder.commit();
  return r;
}
} // namespace sovs::study
