// SPDX-License-Identifier: GPL-3.0-or-later
// The QP of one torque step and the whole constrained mapping step. vpDualActiveSetQP (warm and cold) runs beside
// ViSP's vpQuadProg::solveQPi() on the same sequence of slowly drifting problems of the torque step's size (8
// variables, 45 rows, a few of them active); vpQuadProg is given its least-squares form once, outside the timed loop.
// The mapping step (rows built from a 7-joint model with the Gen3's limits' orders of magnitude and four image points,
// then the QP) runs on a drifting state that keeps rows active. Each benchmark reports the median and the worst step
// (median_us, worst_us), and the mean number of active rows.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include <visp3/core/vpQuadProg.h>
#include <visp3/sovs/vpArmModel.h>
#include <visp3/sovs/vpComputedTorque.h>
#include <visp3/sovs/vpConstrainedJointMapping.h>
#include <visp3/sovs/vpDualActiveSetQP.h>
#include <visp3/sovs/vpEigenViSP.h>

#include "../test/sovsTestArms.h"

namespace
{
const int n_var = 8, n_rows = 45, n_problems = 256;

struct Problem {
  Eigen::MatrixXd H, C;
  Eigen::VectorXd g, d;
};

// A sequence of problems whose linear term drifts along a circle: consecutive problems share most of their active
// set, as consecutive torque steps do.
std::vector<Problem> problems()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(n_var, n_var);
  for (int i = 0; i < n_var; ++i)
    for (int j = 0; j < n_var; ++j)
      A(i, j) = u(rng);
  Problem base;
  base.H = A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(n_var, n_var);
  base.C.resize(n_rows, n_var);
  base.d.resize(n_rows);
  for (int i = 0; i < n_rows; ++i) {
    for (int j = 0; j < n_var; ++j)
      base.C(i, j) = u(rng);
    base.d(i) = -1.0 - 0.5 * (1.0 + u(rng));
  }
  std::vector<Problem> out;
  for (int k = 0; k < n_problems; ++k) {
    Problem p = base;
    p.g = Eigen::VectorXd::Zero(n_var);
    const double phase = 2.0 * M_PI * k / n_problems;
    p.g(0) = 6.0 * std::cos(phase);
    p.g(1) = 6.0 * std::sin(phase);
    p.g(2) = 3.0;
    out.push_back(p);
  }
  return out;
}

// Times each step, then reports the median and the worst.
template <typename Step> void timeSteps(benchmark::State &state, Step step)
{
  std::vector<double> us;
  us.reserve(1 << 20);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    step();
    const auto t1 = std::chrono::steady_clock::now();
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  if (us.empty())
    return;
  std::nth_element(us.begin(), us.begin() + static_cast<long>(us.size() / 2), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["worst_us"] = *std::max_element(us.begin(), us.end());
}

void dualActiveSet(benchmark::State &state, bool warm)
{
  const std::vector<Problem> ps = problems();
  vpDualActiveSetQP qp(n_var, 0, n_rows);
  Eigen::VectorXd x(n_var);
  size_t k = 0;
  double active = 0.0, steps = 0.0;
  timeSteps(state, [&]() {
    const Problem &p = ps[k++ % ps.size()];
    if (!warm)
      qp.resetActiveSet();
    qp.solve(p.H, p.g, p.C, p.d, x);
    benchmark::DoNotOptimize(x.data());
  });
  for (const Problem &p : ps) {
    qp.solve(p.H, p.g, p.C, p.d, x);
    active += qp.getActiveInequalities();
    steps += 1.0;
  }
  state.counters["active_rows"] = active / steps;
}

void BM_QP_DualActiveSet_Warm(benchmark::State &state)
{
  dualActiveSet(state, true);
}
void BM_QP_DualActiveSet_Cold(benchmark::State &state)
{
  dualActiveSet(state, false);
}

void BM_QP_ViSP_vpQuadProg(benchmark::State &state)
{
  const std::vector<Problem> ps = problems();
  // vpQuadProg: min |Q x - r|^2 with C x <= d.
  std::vector<vpMatrix> Q(ps.size());
  std::vector<vpColVector> r(ps.size());
  for (size_t k = 0; k < ps.size(); ++k)
    vpQuadProg::fromCanonicalCost(sovs::toVisp(ps[k].H), sovs::toVisp(Eigen::VectorXd(ps[k].g)), Q[k], r[k]);
  const vpMatrix C = sovs::toVisp(Eigen::MatrixXd(-ps[0].C));
  const vpColVector d = sovs::toVisp(Eigen::VectorXd(-ps[0].d));
  vpQuadProg qp;
  vpColVector x(n_var);
  size_t k = 0;
  timeSteps(state, [&]() {
    const size_t i = k++ % ps.size();
    qp.solveQPi(Q[i], r[i], C, d, x);
    benchmark::DoNotOptimize(x.data);
  });
  // Both solvers on every problem of the sequence: the largest difference of their solutions.
  vpDualActiveSetQP gi(n_var, 0, n_rows);
  Eigen::VectorXd x_gi(n_var);
  double diff = 0.0;
  for (size_t i = 0; i < ps.size(); ++i) {
    qp.solveQPi(Q[i], r[i], C, d, x);
    gi.solve(ps[i].H, ps[i].g, ps[i].C, ps[i].d, x_gi);
    for (int j = 0; j < n_var; ++j)
      diff = std::max(diff, std::abs(x[static_cast<unsigned int>(j)] - x_gi(j)));
  }
  state.counters["max_diff_to_dual_active_set"] = diff;
}

void BM_ConstrainedMappingStep(benchmark::State &state)
{
  // The 7-joint model of the mapping's tests with gravity-like bias forces of 20 N·m and neither friction nor the
  // quadratic drift term; its evaluation is not part of the timed step (the caller updates the model once per step
  // for the law and vpComputedTorque in any case).
  sovs_test::AffineArm arm(20.0, 0.0, 0.0);
  vpComputedTorque ct(arm);
  vpConstrainedJointMapping map(arm, 1e-3);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(7);
  map.setTorqueLimits(30.0 * ones);
  map.setTorqueRateLimits(1e4 * ones);
  map.setJointLimits(-2.0 * ones, 2.0 * ones, 1.4 * ones);
  map.setAccelerationLimits(10.0 * ones);
  map.setVisibility(vpCameraParameters(600.0, 600.0, 320.0, 240.0), 640, 480, 20.0);
  map.setMinimumDepth(0.1);
  map.setObjectPoints(
      {vpPoint(-0.05, -0.05, 0.0), vpPoint(0.05, -0.05, 0.0), vpPoint(0.05, 0.05, 0.0), vpPoint(-0.05, 0.05, 0.0)});
  // States and commands along a slow cycle; the target drifts towards the left border and back.
  std::vector<Eigen::VectorXd> q(n_problems), dq(n_problems), ddq_ref(n_problems);
  std::vector<vpHomogeneousMatrix> fMo(n_problems);
  for (int k = 0; k < n_problems; ++k) {
    const double phase = 2.0 * M_PI * k / n_problems;
    q[k] = Eigen::VectorXd::Constant(7, 1.9 * std::sin(phase));
    dq[k] = Eigen::VectorXd::Constant(7, 1.2 * std::cos(phase));
    arm.update(q[k], dq[k]);
    vpArmModel::Vector6 a = vpArmModel::Vector6::Zero();
    a(0) = 15.0 * std::sin(3.0 * phase);
    a(4) = 8.0 * std::cos(2.0 * phase);
    Eigen::VectorXd tau(7);
    ct.computeFromUpdatedModel(q[k], dq[k], a, tau);
    ddq_ref[k] = ct.getJointAcceleration();
    fMo[k] = vpHomogeneousMatrix(-0.45 * (1.0 + std::sin(phase)) / 2.0, 0.0, 0.8, 0.0, 0.0, 0.0);
  }
  Eigen::VectorXd ddq(7), tau(7);
  // The model update and the pose are outside the samples (median_us, worst_us), inside Google Benchmark's time.
  std::vector<double> us;
  us.reserve(1 << 20);
  size_t k = 0;
  for (auto _ : state) {
    const size_t i = k++ % q.size();
    arm.update(q[i], dq[i]);
    map.setObjectPose(fMo[i]);
    const auto t0 = std::chrono::steady_clock::now();
    map.compute(q[i], dq[i], ddq_ref[i], ddq, tau);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(tau.data());
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  if (!us.empty()) {
    std::nth_element(us.begin(), us.begin() + static_cast<long>(us.size() / 2), us.end());
    state.counters["median_us"] = us[us.size() / 2];
    state.counters["worst_us"] = *std::max_element(us.begin(), us.end());
  }
  double active = 0.0;
  map.resetCounters();
  for (size_t i = 0; i < q.size(); ++i) {
    arm.update(q[i], dq[i]);
    map.setObjectPose(fMo[i]);
    map.compute(q[i], dq[i], ddq_ref[i], ddq, tau);
    active += map.getActiveRows();
  }
  state.counters["active_rows"] = active / static_cast<double>(q.size());
  state.counters["constrained_share"] = static_cast<double>(map.getConstrainedSteps()) / static_cast<double>(q.size());
}
} // namespace

BENCHMARK(BM_QP_DualActiveSet_Warm);
BENCHMARK(BM_QP_DualActiveSet_Cold);
BENCHMARK(BM_QP_ViSP_vpQuadProg);
BENCHMARK(BM_ConstrainedMappingStep);

BENCHMARK_MAIN();
