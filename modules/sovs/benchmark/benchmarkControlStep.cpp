// SPDX-License-Identifier: GPL-3.0-or-later
// One visual servoing control step: feature update from a pose, then the control law. ViSP's first-order PBVS
// (vpFeatureTranslation + vpFeatureThetaU through vpServo::computeControlLaw()) runs beside the second-order laws, in
// the same binary, on the same poses. Each benchmark also reports the worst step seen. The L_s^2 step is timed with
// each e-dot estimator that needs more than L v: the desired camera motion (FROM_MOTION, its twist and acceleration
// given at each step) and the observer, with and without vpPoseFilter in front. At the end it prints each step's time
// over ViSP's FO-PBVS step, from the fastest repetition of each (run with --benchmark_repetitions=5 on a busy
// machine).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <visp3/core/vpMath.h>
#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpPoseFilter.h>
#include <visp3/sovs/vpServoSecondOrder.h>
#include <visp3/visual_features/vpFeatureThetaU.h>
#include <visp3/visual_features/vpFeatureTranslation.h>
#include <visp3/vs/vpServo.h>

namespace
{
// A small cycle of poses around the Table I start, so that each step sees new values.
std::vector<vpHomogeneousMatrix> poses()
{
  std::vector<vpHomogeneousMatrix> M;
  for (int i = 0; i < 64; ++i) {
    const double k = i / 64.;
    M.emplace_back(-0.32 + 0.1 * k, 0.36 - 0.05 * k, -0.4 + 0.2 * k, vpMath::rad(-5 + 10 * k), vpMath::rad(3 * k),
                   vpMath::rad(-70 + 20 * k));
  }
  return M;
}

const vpHomogeneousMatrix cdMo(-0.486, 0.030, 1.422, vpMath::rad(180), 0., 0.);

// Times the loop body and records the worst iteration as a counter.
template <typename Step> void timeSteps(benchmark::State &state, Step step)
{
  double worst = 0.;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    step();
    const auto t1 = std::chrono::steady_clock::now();
    worst = std::max(worst, std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  state.counters["worst_us"] = worst;
}

// Times a PBVS step on the cycle of poses: the translation and rotation features built from c*Mc, then law(). The
// tasks read the features only in law(), so they need not be built before.
template <typename Translation, typename Rotation, typename Law>
void timePBVS(benchmark::State &state, Translation &t, Rotation &r, Law law)
{
  const std::vector<vpHomogeneousMatrix> M = poses();
  size_t k = 0;
  timeSteps(state, [&] {
    const vpHomogeneousMatrix &cdMc = M[k++ % M.size()];
    t.buildFrom(cdMc);
    r.buildFrom(cdMc);
    law();
  });
}

void BM_ViSP_FO_PBVS(benchmark::State &state)
{
  vpFeatureTranslation t(vpFeatureTranslation::cdMc);
  vpFeatureThetaU tu(vpFeatureThetaU::cdRc);
  vpServo task;
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(vpServo::CURRENT);
  task.setLambda(2.35);
  task.addFeature(t);
  task.addFeature(tu);
  vpColVector v;
  timePBVS(state, t, tu, [&] {
    v = task.computeControlLaw();
    benchmark::DoNotOptimize(v.data);
  });
}

void BM_SO_PBVS_L1(benchmark::State &state)
{
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cdMc);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  vpServoSecondOrder task;
  task.addFeature(t);
  task.addFeature(q);
  task.setGains(11.56, 6.8);
  vpColVector v(6, 0.), a(6);
  v[0] = 0.05;
  v[4] = 0.1;
  timePBVS(state, t, q, [&] {
    task.computeControlLaw(v, a);
    benchmark::DoNotOptimize(a.data);
  });
}

// L_s^2 with the estimator of state.range(0); range(1) = 1 puts vpPoseFilter in front (correct, then predict).
void BM_SO_PBVS_L2(benchmark::State &state)
{
  const vpServoSecondOrder::vpErrorDerivativeType type =
      static_cast<vpServoSecondOrder::vpErrorDerivativeType>(state.range(0));
  const bool filtered = state.range(1) != 0;
  const std::vector<vpHomogeneousMatrix> M = poses();
  vpFeatureTranslationSecondOrder t(vpFeatureTranslationSecondOrder::cMo), td(vpFeatureTranslationSecondOrder::cMo);
  vpFeatureQuaternion q(vpFeatureQuaternion::cdRc);
  td.buildFrom(cdMo);
  t.buildFrom(M[0].inverse() * cdMo);
  q.buildFrom(M[0]);
  vpServoSecondOrder task;
  task.addFeature(t, td);
  task.addFeature(q);
  task.setGains(11.56, 6.8);
  task.setErrorDerivative(type, 0.05);
  vpColVector v(6, 0.), a(6), v_star(6, 0.), a_star(6, 0.);
  v[0] = 0.05;
  v[4] = 0.1;
  v_star[1] = 0.04;
  v_star[5] = 0.2;
  a_star[0] = 0.1;
  // The c t_o poses are computed outside the timed loop, as a pose estimator would deliver them.
  std::vector<vpHomogeneousMatrix> cMo;
  for (const vpHomogeneousMatrix &cdMc : M)
    cMo.push_back(cdMc.inverse() * cdMo);
  vpPoseFilter filter;
  vpHomogeneousMatrix cdMc;
  size_t k = 0;
  timeSteps(state, [&] {
    const size_t i = k++ % M.size();
    if (filtered) {
      const vpHomogeneousMatrix &cMo_f = filter.correct(cMo[i]);
      t.buildFrom(cMo_f);
      // c*Mc = c*Mo (cMo)^-1, written in place: the ViSP product and inverse would allocate.
      for (unsigned int r = 0; r < 3; ++r)
        for (unsigned int c = 0; c < 3; ++c) {
          double x = 0.;
          for (unsigned int j = 0; j < 3; ++j)
            x += cdMo[r][j] * cMo_f[c][j];
          cdMc[r][c] = x;
        }
      q.buildFrom(cdMc);
    } else {
      t.buildFrom(cMo[i]);
      q.buildFrom(M[i]);
    }
    if (type == vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION)
      task.setDesiredCameraMotion(v_star, a_star);
    task.computeControlLaw(v, a);
    if (filtered)
      filter.predict(v, a, 0.05);
    benchmark::DoNotOptimize(a.data);
  });
}

void BM_SO_IBVS_4points(benchmark::State &state)
{
  const std::vector<vpHomogeneousMatrix> M = poses();
  const double h = 0.05; // half side of the square marker (m)
  const double P[4][3] = {{-h, -h, 0}, {h, -h, 0}, {h, h, 0}, {-h, h, 0}};
  std::vector<vpHomogeneousMatrix> cMo;
  for (const vpHomogeneousMatrix &cdMc : M)
    cMo.push_back(cdMc.inverse() * cdMo);
  vpFeaturePointSecondOrder p[4], pd[4];
  vpServoSecondOrder task;
  for (int j = 0; j < 4; ++j) {
    vpColVector X(4, 1.);
    X[0] = P[j][0], X[1] = P[j][1], X[2] = P[j][2];
    const vpColVector cX = cdMo * X, cXc = cMo[0] * X;
    pd[j].buildFrom(cX[0] / cX[2], cX[1] / cX[2], cX[2]);
    p[j].buildFrom(cXc[0] / cXc[2], cXc[1] / cXc[2], cXc[2]);
    task.addFeature(p[j], pd[j]);
  }
  task.setGains(11.56, 6.8);
  vpColVector v(6, 0.), a(6);
  v[0] = 0.05;
  v[4] = 0.1;
  size_t k = 0;
  timeSteps(state, [&] {
    const vpHomogeneousMatrix &c = cMo[k++ % cMo.size()];
    for (int j = 0; j < 4; ++j) {
      const double X = c[0][0] * P[j][0] + c[0][1] * P[j][1] + c[0][3];
      const double Y = c[1][0] * P[j][0] + c[1][1] * P[j][1] + c[1][3];
      const double Z = c[2][0] * P[j][0] + c[2][1] * P[j][1] + c[2][3];
      p[j].buildFrom(X / Z, Y / Z, Z);
    }
    task.computeControlLaw(v, a);
    benchmark::DoNotOptimize(a.data);
  });
}
} // namespace

BENCHMARK(BM_ViSP_FO_PBVS);
BENCHMARK(BM_SO_PBVS_L1);
BENCHMARK(BM_SO_PBVS_L2)
    ->ArgNames({"edot", "pose_filter"})
    ->Args({vpServoSecondOrder::ERROR_DERIVATIVE_LV, 0})
    ->Args({vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION, 0})
    ->Args({vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER, 0})
    ->Args({vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER, 1});
BENCHMARK(BM_SO_IBVS_4points);

namespace
{
// The console output, and the fastest repetition of each benchmark (CPU and wall-clock time per step).
class RatioReporter : public benchmark::ConsoleReporter
{
public:
  RatioReporter() : ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run> &runs) override
  {
    ConsoleReporter::ReportRuns(runs);
    for (const Run &r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred)
        continue;
      const std::string name = r.run_name.str();
      auto it = best.find(name);
      if (it == best.end()) {
        order.push_back(name);
        best[name] = {r.GetAdjustedCPUTime(), r.GetAdjustedRealTime()};
      } else {
        it->second.first = std::min(it->second.first, r.GetAdjustedCPUTime());
        it->second.second = std::min(it->second.second, r.GetAdjustedRealTime());
      }
    }
  }
  void printRatios() const
  {
    const auto fo = best.find("BM_ViSP_FO_PBVS");
    if (fo == best.end())
      return;
    std::printf("\nFastest repetition of each step (CPU ns, wall-clock ns), over ViSP's FO-PBVS step\n");
    for (const std::string &name : order) {
      const std::pair<double, double> &t = best.at(name);
      std::printf("  %-40s %9.0f %9.0f   %.3f  %.3f\n", name.c_str(), t.first, t.second, t.first / fo->second.first,
                  t.second / fo->second.second);
    }
  }

private:
  std::vector<std::string> order;
  std::map<std::string, std::pair<double, double>> best;
};
} // namespace

int main(int argc, char **argv)
{
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.printRatios();
  benchmark::Shutdown();
  return 0;
}
