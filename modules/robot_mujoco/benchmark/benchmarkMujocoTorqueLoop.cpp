/*
  Cost of one 1 kHz torque-control step on the Gen3 (model update, joint mapping (23), computed torque (24)) and
  speed of the MuJoCo plant. Each benchmark reports the mean (Google Benchmark's time) and, as counters, the mean
  and worst single step in microseconds: a real-time loop is bounded by its worst case.

  Run: ./benchmarkMujocoTorqueLoop --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
*/
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <visp3/robot_mujoco/vpMujocoArmModel.h>
#include <visp3/robot_mujoco/vpSimulatorMujocoArm.h>
#include <visp3/sovs/vpComputedTorque.h>

namespace
{
const std::string arm_file = std::string(SOVS_DATA_DIR) + "/kinova_gen3.xml";
const char *camera_site = "camera_color_optical";
const double home[7] = {0.0, 0.26179939, 3.14159265, -2.26892803, 0.0, 0.95993109, 1.57079633};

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
  void report(benchmark::State &state)
  {
    state.counters["mean_us"] = mean();
    state.counters["worst_us"] = worst;
    if (!samples.empty()) {
      const std::size_t k =
          std::min(samples.size() - 1, static_cast<std::size_t>(0.999 * static_cast<double>(samples.size())));
      std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(k), samples.end());
      state.counters["p999_us"] = samples[k];
    }
  }

private:
  static constexpr std::size_t max_samples = 1 << 21;
  Clock::time_point t0;
  double worst = 0.0, total = 0.0;
  long count = 0;
  std::vector<double> samples;
};

// The controller side of one control period. cameraAcceleration() is the control law: a Cartesian PD on the
// camera pose stands in for it until the SO-PBVS law of vpServoSecondOrder (20) takes its place; everything after
// it, (23) and (24), is what this benchmark measures.
class TorqueLoop
{
public:
  TorqueLoop() : model(arm_file, camera_site), ct(model), q(7), dq(7), tau(7)
  {
    for (int i = 0; i < 7; ++i) {
      q(i) = home[i];
    }
    dq << 0.1, -0.2, 0.3, 0.1, -0.3, 0.2, 0.1;
    model.update(q, dq);
    fMcd = model.get_fMc() * vpHomogeneousMatrix(0.05, -0.02, 0.1, 0.1, 0.0, 0.2);
  }

  vpArmModel::Vector6 cameraAcceleration()
  {
    const vpHomogeneousMatrix cMcd = model.get_fMc().inverse() * fMcd;
    const vpTranslationVector t = cMcd.getTranslationVector();
    const vpThetaUVector tu(cMcd.getRotationMatrix());
    const vpArmModel::Vector6 v = model.get_cJc() * dq;
    vpArmModel::Vector6 a;
    a << t[0], t[1], t[2], tu[0], tu[1], tu[2];
    return kp * a - kd * v;
  }

  void step()
  {
    model.update(q, dq);
    const vpArmModel::Vector6 a = cameraAcceleration();
    ct.computeFromUpdatedModel(q, dq, a, tau);
  }

  vpMujocoArmModel model;
  vpComputedTorque ct;
  Eigen::VectorXd q, dq, tau;
  vpHomogeneousMatrix fMcd;
  double kp = 11.56, kd = 6.8; // the paper's SO-PBVS gains, 1/s² and 1/s
};

void BM_ModelUpdate(benchmark::State &state)
{
  TorqueLoop loop;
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

// vpComputedTorque::compute() updates the model itself; this is the whole joint-space side of a control step.
void BM_ComputedTorque(benchmark::State &state)
{
  TorqueLoop loop;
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

// One controller period with the stand-in law: model update, law, (23) and (24), the model evaluated once.
void BM_TorqueLoopStep(benchmark::State &state)
{
  TorqueLoop loop;
  StepTimer timer;
  for (auto _ : state) {
    timer.start();
    loop.step();
    timer.stop();
    benchmark::DoNotOptimize(loop.tau.data());
  }
  timer.report(state);
}
BENCHMARK(BM_TorqueLoopStep);

// One physics step of the plant in torque mode (1 ms of simulated time).
void BM_PlantStep(benchmark::State &state)
{
  vpSimulatorMujocoArm plant(arm_file, camera_site);
  plant.setJointPositions(vpColVector(std::vector<double>(home, home + 7)));
  plant.setTorque(vpColVector(7, 0.0));
  StepTimer timer;
  for (auto _ : state) {
    timer.start();
    plant.step();
    timer.stop();
  }
  timer.report(state);
}
BENCHMARK(BM_PlantStep);

// A 10 s closed-loop run at 1 kHz: controller step + plant step. real_time_factor = 10 s / wall-clock time.
void BM_ClosedLoop10s(benchmark::State &state)
{
  const unsigned int steps = 10000;
  StepTimer timer, run_timer;
  for (auto _ : state) {
    TorqueLoop loop;
    vpSimulatorMujocoArm plant(arm_file, camera_site);
    vpColVector q(7), dq(7), tau(7);
    for (unsigned int i = 0; i < 7; ++i) {
      q[i] = home[i];
      dq[i] = loop.dq(static_cast<Eigen::Index>(i));
    }
    plant.setState(q, dq);
    run_timer.start();
    for (unsigned int k = 0; k < steps; ++k) {
      timer.start();
      const vpColVector q_meas = plant.getJointPositions(), dq_meas = plant.getJointVelocities();
      loop.q = Eigen::Map<const Eigen::VectorXd>(q_meas.data, 7);
      loop.dq = Eigen::Map<const Eigen::VectorXd>(dq_meas.data, 7);
      loop.step();
      Eigen::Map<Eigen::VectorXd>(tau.data, 7) = loop.tau;
      plant.setTorque(tau);
      plant.step();
      timer.stop();
    }
    run_timer.stop();
    benchmark::DoNotOptimize(plant.getJointPositions().data);
  }
  timer.report(state);
  state.counters["real_time_factor"] = 10.0e6 / run_timer.mean();
}
BENCHMARK(BM_ClosedLoop10s)->Unit(benchmark::kMillisecond);
} // namespace

BENCHMARK_MAIN();
