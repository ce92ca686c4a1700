// SPDX-License-Identifier: GPL-3.0-or-later
/*
  Cost of one 1 kHz torque-control step on the Gen3 (model update, SO-PBVS law (20), joint mapping (23), computed
  torque (24); with and without the constrained mapping's QP) beside one step of the MuJoCo plant, and speed of the
  closed loop. Each benchmark reports the mean (Google Benchmark's time) and, as counters, the mean, 99.9th percentile
  and worst single step in microseconds: a real-time loop is bounded by its worst case.

  Run: ./benchmarkMujocoTorqueLoop --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
*/
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <visp3/core/vpMath.h>
#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPaperScene.h>
#include <visp3/sovs/vpServoSecondOrder.h>

namespace
{
const std::string arm_file = vpArmDescription::gen3().model_file;
const char *camera_site = vpArmDescription::gen3CameraSite();
// The model's home keyframe, where inverse kinematics starts.
const vpColVector home = vpMujocoArmModel(arm_file, camera_site).getKeyframe(vpArmDescription::gen3().home_keyframe);

typedef std::chrono::steady_clock Clock;

// Per-step timing beside Google Benchmark's own, for the worst case and the tail it does not report. On a shared
// machine the worst case includes preemptions by the OS; the 99.9th percentile shows the step's own tail.
class StepTimer
{
public:
  StepTimer() { samples.reserve(max_samples); }
  void start() { t0 = Clock::now(); }
  void stop()
  {
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    worst = std::max(worst, us);
    total += us;
    ++count;
    if (samples.size() < max_samples) {
      samples.push_back(us);
    }
  }
  double mean() const { return count ? total / static_cast<double>(count) : 0.0; }
  //! Counters \e prefix mean_us, p999_us and worst_us.
  void report(benchmark::State &state, const std::string &prefix = "")
  {
    state.counters[prefix + "mean_us"] = mean();
    state.counters[prefix + "worst_us"] = worst;
    if (!samples.empty()) {
      const std::size_t k =
          std::min(samples.size() - 1, static_cast<std::size_t>(0.999 * static_cast<double>(samples.size())));
      std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k), samples.end());
      state.counters[prefix + "p999_us"] = samples[k];
    }
  }

private:
  static constexpr std::size_t max_samples = 1 << 21;
  Clock::time_point t0;
  double worst = 0.0, total = 0.0;
  long count = 0;
  std::vector<double> samples;
};

// The controller side of one control period: the model evaluated once at the measured state, the SO-PBVS law (20)
// on the camera pose and twist it gives (L_s^1: translation cdMc and quaternion cdRc, s* = 0), then the joint mapping
// (23) and computed torque (24) on the same model evaluation. The null-space terms are sovs-experiments' defaults
// (damping 10 1/s, manipulability and joint centring 1 1/s²).
class TorqueLoop
{
public:
  TorqueLoop(const Eigen::VectorXd &q0, const Eigen::VectorXd &dq0)
      : model(arm_file, camera_site), ct(model), t(vpFeatureTranslationSecondOrder::cdMc), r(vpFeatureQuaternion::cdRc),
        q(q0), dq(dq0), tau(7), v(6, 0.0), a(6, 0.0)
  {
    task.addFeature(t);
    task.addFeature(r);
    task.setGains(11.56, 6.8); // the paper's gains, 1/s² and 1/s
    ct.setNullSpaceDamping(10.0);
    ct.setManipulabilityGain(1.0);
    ct.setJointCentring(model.getJointLowerLimits(), model.getJointUpperLimits(), 1.0);
    a_e.setZero();
  }

  void setDesiredPose(const vpHomogeneousMatrix &fMcd) { cdMf = fMcd.inverse(); }

  // The visual law alone, on the state of the last model update.
  void servoLaw()
  {
    const vpHomogeneousMatrix cdMc = cdMf * model.get_fMc();
    t.buildFrom(cdMc);
    r.buildFrom(cdMc);
    v_e.noalias() = model.get_cJc() * dq;
    for (unsigned int i = 0; i < 6; ++i) {
      v[i] = v_e[static_cast<Eigen::Index>(i)];
    }
    task.computeControlLaw(v, a);
    for (unsigned int i = 0; i < 6; ++i) {
      a_e[static_cast<Eigen::Index>(i)] = a[i];
    }
  }

  // One torque step; with update_law false the last camera acceleration is held, as at a slower servo rate.
  void step(bool update_law = true)
  {
    model.update(q, dq);
    if (update_law) {
      servoLaw();
    }
    ct.computeFromUpdatedModel(q, dq, a_e, tau);
  }

  vpMujocoArmModel model;
  vpComputedTorque ct;
  vpFeatureTranslationSecondOrder t;
  vpFeatureQuaternion r;
  vpServoSecondOrder task;
  vpHomogeneousMatrix cdMf;
  Eigen::VectorXd q, dq, tau;
  vpColVector v, a;
  vpArmModel::Vector6 v_e, a_e;
};

// A moving state near the Table I postures, its goal a few centimetres and degrees away.
Eigen::VectorXd homePosture()
{
  return Eigen::Map<const Eigen::VectorXd>(home.data, 7);
}

Eigen::VectorXd movingVelocity()
{
  Eigen::VectorXd dq(7);
  dq << 0.1, -0.2, 0.3, 0.1, -0.3, 0.2, 0.1;
  return dq;
}

class MovingLoop : public TorqueLoop
{
public:
  MovingLoop() : TorqueLoop(homePosture(), movingVelocity())
  {
    setDesiredPose(model.computeCameraPose(q) * vpHomogeneousMatrix(0.05, -0.02, 0.1, 0.1, 0.0, 0.2));
    model.update(q, dq);
  }
};

void BM_ModelUpdate(benchmark::State &state)
{
  MovingLoop loop;
  StepTimer timer;
  for (auto _ : state) {
    timer.start();
    loop.model.update(loop.q, loop.dq);
    timer.stop();
    benchmark::DoNotOptimize(loop.model.get_c_a_drift().data());
  }
  timer.report(state);
}
BENCHMARK(BM_ModelUpdate);

// The SO-PBVS law on an updated model: feature updates from the pose, then vpServoSecondOrder (20).
void BM_ServoLaw(benchmark::State &state)
{
  MovingLoop loop;
  StepTimer timer;
  for (auto _ : state) {
    timer.start();
    loop.servoLaw();
    timer.stop();
    benchmark::DoNotOptimize(loop.a_e.data());
  }
  timer.report(state);
}
BENCHMARK(BM_ServoLaw);

// vpComputedTorque::compute() updates the model itself; this is the whole joint-space side of a control step.
void BM_ComputedTorque(benchmark::State &state)
{
  MovingLoop loop;
  vpArmModel::Vector6 a;
  a << 0.1, -0.2, 0.3, 0.2, -0.1, 0.3;
  StepTimer timer;
  for (auto _ : state) {
    timer.start();
    loop.ct.compute(loop.q, loop.dq, a, loop.tau);
    timer.stop();
    benchmark::DoNotOptimize(loop.tau.data());
  }
  timer.report(state);
}
BENCHMARK(BM_ComputedTorque);

// Times the steps of \e loop, the law every range(0) steps, its acceleration held in between.
void timeTorqueLoopSteps(benchmark::State &state, MovingLoop &loop)
{
  const long torque_per_servo = state.range(0);
  StepTimer timer;
  long k = 0;
  for (auto _ : state) {
    timer.start();
    loop.step(k++ % torque_per_servo == 0);
    timer.stop();
    benchmark::DoNotOptimize(loop.tau.data());
  }
  timer.report(state);
}

// One 1 kHz torque-loop step: model update, (23) and (24), and the SO-PBVS law (20) every range(0) steps, its
// acceleration held in between (50: sovs-experiments' 20 Hz servo rate; 1: the law at every step). The mean is over
// the steps; the 99.9th percentile and the worst case are the steps that evaluate the law.
void BM_TorqueLoopStep(benchmark::State &state)
{
  MovingLoop loop;
  timeTorqueLoopSteps(state, loop);
}
BENCHMARK(BM_TorqueLoopStep)->ArgName("torque_per_servo")->Arg(50)->Arg(1);

// The same step with the constrained joint mapping (limitsQP): the Gen3's torque, speed and range limits, an
// acceleration limit of 10 rad/s², a torque-rate limit of 1e4 N·m/s, and the visibility rows of the four corners of a
// 10 cm square 0.6 m ahead of the start, its left corners on the margin (20 px in a 640 x 480 image, px = 600), with a
// minimum depth of 0.1 m.
// qp_active_fraction: the share of steps with a row active.
class QPLoop : public MovingLoop
{
public:
  QPLoop() : qp(model, 1e-3)
  {
    qp.setTorqueLimits(model.getTorqueLimits());
    qp.setTorqueRateLimits(Eigen::VectorXd::Constant(7, 1e4));
    qp.setJointLimits(model.getJointLowerLimits(), model.getJointUpperLimits(), model.getVelocityLimits());
    qp.setAccelerationLimits(Eigen::VectorXd::Constant(7, 10.0));
    qp.setVisibility(vpCameraParameters(600.0, 600.0, 320.0, 240.0), 640, 480, 20.0);
    qp.setMinimumDepth(0.1);
    qp.setObjectPoints(
        {vpPoint(-0.05, -0.05, 0.0), vpPoint(0.05, -0.05, 0.0), vpPoint(0.05, 0.05, 0.0), vpPoint(-0.05, 0.05, 0.0)});
    qp.setObjectPose(model.get_fMc() * vpHomogeneousMatrix(-0.25, 0.0, 0.6, 0.0, 0.0, 0.0));
    ct.setConstrainedMapping(&qp);
    ct.setLimitsMode(vpComputedTorque::limitsQP);
  }
  vpConstrainedJointMapping qp;
};

void BM_TorqueLoopStepQP(benchmark::State &state)
{
  QPLoop loop;
  timeTorqueLoopSteps(state, loop);
  state.counters["qp_active_fraction"] =
      static_cast<double>(loop.qp.getConstrainedSteps()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TorqueLoopStepQP)->ArgName("torque_per_servo")->Arg(50)->Arg(1);

// One physics step of the plant in torque mode (1 ms of simulated time), with zero torque from the home posture: the
// arm falls onto its joint stops and rests there, so the speed and range limits act on most steps and each such step
// solves for the stop torques (vpSimulatorMujocoArm::step()). The plant's step in the closed loop, where no limit
// acts, is timed by BM_ClosedLoop10s.
void BM_PlantStep(benchmark::State &state)
{
  vpSimulatorMujocoArm plant(arm_file, camera_site);
  plant.setJointPositions(home);
  plant.setTorque(vpColVector(7, 0.0));
  StepTimer timer;
  long limited = 0;
  for (auto _ : state) {
    timer.start();
    plant.step();
    timer.stop();
    const vpSimulatorMujocoArm::vpLimitStatus &limits = plant.getLimitStatus();
    limited += limits.velocity_active || limits.joint_limit_active;
  }
  timer.report(state);
  state.counters["limited_fraction"] = static_cast<double>(limited) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PlantStep);

// A 10 s closed-loop run at 1 kHz from the Table I start to its goal: controller step + plant step, the law every
// range(0) torque steps (1: 1 kHz; 50: the study's default 20 Hz). The counters without prefix time the two together,
// ctrl_ the controller side (state read, law, (23), (24), torque command) and plant_ the physics step;
// real_time_factor = 10 s / wall-clock time; e_final = |e| at the end, to show that the loop timed is the converging
// one.
void BM_ClosedLoop10s(benchmark::State &state)
{
  const unsigned int steps = 10000, torque_per_servo = static_cast<unsigned int>(state.range(0));
  StepTimer timer, ctrl_timer, plant_timer, run_timer;
  double e_final = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    vpSimulatorMujocoArm plant(arm_file, camera_site);
    plant.setVelocityLimits(
        plant.getModel().getNumeric(vpArmDescription::gen3().hard_velocity_limits)); // as sovs-experiments
    const vpColVector q0 = plant.setCameraPose(vpPaperScene::tableI_bMc0(), home);
    TorqueLoop loop(Eigen::Map<const Eigen::VectorXd>(q0.data, 7), Eigen::VectorXd::Zero(7));
    loop.setDesiredPose(vpPaperScene::tableI_bMcd());
    vpColVector tau(7);
    state.ResumeTiming();
    run_timer.start();
    for (unsigned int k = 0; k < steps; ++k) {
      timer.start();
      ctrl_timer.start();
      const vpColVector q_meas = plant.getJointPositions(), dq_meas = plant.getJointVelocities();
      loop.q = Eigen::Map<const Eigen::VectorXd>(q_meas.data, 7);
      loop.dq = Eigen::Map<const Eigen::VectorXd>(dq_meas.data, 7);
      loop.step(k % torque_per_servo == 0);
      Eigen::Map<Eigen::VectorXd>(tau.data, 7) = loop.tau;
      plant.setTorque(tau);
      ctrl_timer.stop();
      plant_timer.start();
      plant.step();
      plant_timer.stop();
      timer.stop();
    }
    run_timer.stop();
    e_final = loop.task.getError().frobeniusNorm();
    benchmark::DoNotOptimize(plant.getJointPositions().data);
  }
  timer.report(state);
  ctrl_timer.report(state, "ctrl_");
  plant_timer.report(state, "plant_");
  state.counters["real_time_factor"] = 10.0e6 / run_timer.mean();
  state.counters["e_final"] = e_final;
}
BENCHMARK(BM_ClosedLoop10s)->Arg(1)->Arg(50)->Unit(benchmark::kMillisecond);
} // namespace

BENCHMARK_MAIN();
