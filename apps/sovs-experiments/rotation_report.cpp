// SPDX-License-Identifier: GPL-3.0-or-later
// The section "The rotation feature" of report.md: the quaternion (L1) against theta u (T1) from the large-rotation
// starts, per angle, controller and noise condition, with the checks and the verdict computed from the runs.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <map>
#include <sstream>

#include <visp3/study/output.h>

#include "report.h"
#include <visp3/study/scenarios.h>

namespace sovs::study
{
namespace
{
// The error stays below 2 % of its initial value from some time on; a limit may have acted on the way.
bool converged(const Metrics &m)
{
  return m.t_conv >= 0.;
}

// The runs of one angle, controller, feature and noise condition (one run noise-free, one per seed with noise).
struct Group {
  double angle = 0.;
  Controller controller = Controller::SO;
  Feature feature = Feature::L1;
  bool noise = false;
  std::vector<const RunResult *> runs;

  // Mean of a field over the runs; for t_conv and path_ratio undefined (< 0) if it is for any run.
  double mean(double Metrics::*field, bool optional) const
  {
    double sum = 0.;
    for (const RunResult *r : runs) {
      if (optional && r->metrics.*field < 0.)
        return -1.;
      sum += r->metrics.*field;
    }
    return runs.empty() ? -1. : sum / static_cast<double>(runs.size());
  }
  int convergedCount() const
  {
    return static_cast<int>(
        std::count_if(runs.begin(), runs.end(), [](const RunResult *r) { return converged(r->metrics); }));
  }
  int withinLimitsCount() const
  {
    return static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const RunResult *r) { return r->metrics.ok; }));
  }
};

typedef std::tuple<double, int, int, bool> Key; // angle, controller, feature, noise

double angleOf(const std::string &scenario)
{
  return std::strtod(scenario.c_str() + std::string(large_rotation_prefix).size(), nullptr);
}

// The run of \e feature paired with \e r: same angle, controller, noise and seed.
const RunResult *partner(const std::vector<RunResult> &runs, const RunResult &r, Feature feature)
{
  for (const RunResult &x : runs)
    if (x.spec.scenario == r.spec.scenario && x.spec.controller == r.spec.controller && x.spec.feature == feature &&
        x.spec.noise == r.spec.noise && x.spec.seed == r.spec.seed && x.spec.sweep_value == r.spec.sweep_value)
      return &x;
  return nullptr;
}
} // namespace

void writeRotationFeature(std::ostream &md, const std::vector<RunResult> &runs, const Options &opt)
{
  std::map<Key, Group> groups;
  std::vector<Key> order;
  for (const RunResult &r : runs) {
    if (r.spec.scenario.rfind(large_rotation_prefix, 0) != 0)
      continue;
    const Key k{angleOf(r.spec.scenario), static_cast<int>(r.spec.controller), static_cast<int>(r.spec.feature),
                r.spec.noise};
    Group &g = groups[k];
    if (g.runs.empty()) {
      order.push_back(k);
      g.angle = std::get<0>(k);
      g.controller = r.spec.controller;
      g.feature = r.spec.feature;
      g.noise = r.spec.noise;
    }
    g.runs.push_back(&r);
  }
  if (groups.empty())
    return;
  std::sort(order.begin(), order.end(), [](const Key &a, const Key &b) {
    // By angle, controller (SO first), noise, feature.
    if (std::get<0>(a) != std::get<0>(b))
      return std::get<0>(a) < std::get<0>(b);
    if (std::get<1>(a) != std::get<1>(b))
      return std::get<1>(a) > std::get<1>(b);
    if (std::get<3>(a) != std::get<3>(b))
      return std::get<3>(a) < std::get<3>(b);
    return std::get<2>(a) < std::get<2>(b);
  });

  md << "## The rotation feature\n\n"
     << "The paper takes the quaternion's vector part as the rotation feature because theta u's interaction matrix "
        "is singular at theta = 360n deg. A rotation between two frames is at most 180 deg, where theta u's matrix "
        "is regular and the quaternion's (det B1 = q0 / 8) loses rank. The scenario large-rotation starts from "
        "Table I's camera position with the desired orientation turned about the desired camera's optical axis by "
        "the angle A (large-rotation-A), so that the initial rotation error is exactly A; L1 = (c*t_c, quaternion) "
        "against T1 = (c*t_c, theta u), FO and SO (L v), noise-free and with the pose noise. At rest the SO law's "
        "first angular acceleration is kp * 2 tan(A/2) for the quaternion and kp * A for theta u (kp = "
     << fmt(opt.so_kp, 4) << " 1/s^2).\n\n"
     << "Per angle, controller, feature and noise condition (noisy: mean over the seeds; t_conv and path ratio - if "
        "any seed did not converge): convergence time, camera path ratio, peak angular acceleration commanded (norm "
        "of the angular part of the commanded camera acceleration; for FO the acceleration its law yields), peak "
        "camera speed, dq peak and tau peak (over the plant's limits), and the limits reached (which, first when).\n\n"
     << "| angle (deg) | controller | feature | noise | converged | within limits | t_conv (s) | path ratio | peak "
        "accel (rad/s^2) | "
        "peak speed (m/s) | dq peak | tau peak | limits reached |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Key &k : order) {
    const Group &g = groups[k];
    std::string limits;
    int not_ok = 0;
    for (const RunResult *r : g.runs)
      if (!r->metrics.ok) {
        if (not_ok == 0)
          limits =
              (g.runs.size() > 1 ? "seed " + std::to_string(r->spec.seed) + ": " : std::string()) + r->metrics.note;
        ++not_ok;
      }
    if (not_ok > 1)
      limits = std::to_string(not_ok) + " of " + std::to_string(g.runs.size()) + " runs; first, " + limits;
    if (limits.empty())
      limits = "none";
    md << "| " << fmt(g.angle) << " | " << name(g.controller) << " | " << name(g.feature) << " | " << (g.noise ? 1 : 0)
       << " | " << g.convergedCount() << "/" << g.runs.size() << " | " << g.withinLimitsCount() << "/" << g.runs.size()
       << " | " << fmt(g.mean(&Metrics::t_conv, true)) << " | " << fmt(g.mean(&Metrics::path_ratio, true), 4) << " | "
       << fmt(g.mean(&Metrics::a_w_peak, false), 4) << " | " << fmt(g.mean(&Metrics::v_peak, false)) << " | "
       << fmt(g.mean(&Metrics::dq_peak_ratio, false)) << " | " << fmt(g.mean(&Metrics::tau_peak_ratio, false)) << " | "
       << limits << " |\n";
  }

  // The checks: from 170 and 179 deg every theta u run converges, and its dq peak is at most a third of the
  // quaternion run's with the same controller, noise and seed.
  md << "\n### Checks (170 and 179 deg: every theta u run converges, and its dq peak is at most a third of its "
        "quaternion twin's, same controller, noise and seed)\n\n";
  int checked = 0, passed = 0;
  std::ostringstream failures;
  for (const RunResult &r : runs) {
    if (r.spec.scenario.rfind(large_rotation_prefix, 0) != 0 || r.spec.feature != Feature::T1)
      continue;
    const double a = angleOf(r.spec.scenario);
    if (a != 170. && a != 179.)
      continue;
    const RunResult *q = partner(runs, r, Feature::L1);
    ++checked;
    const bool conv = converged(r.metrics);
    const bool third = q != nullptr && 3. * r.metrics.dq_peak_ratio <= q->metrics.dq_peak_ratio;
    if (conv && third)
      ++passed;
    else
      failures << "- " << r.spec.id() << ": " << (conv ? "converged" : "**did not converge**") << ", dq peak "
               << fmt(r.metrics.dq_peak_ratio) << " against the quaternion's "
               << (q ? fmt(q->metrics.dq_peak_ratio) : std::string("(not run)")) << (third ? "" : " (**not a third**)")
               << "\n";
  }
  if (checked == 0)
    md << "Not run.\n";
  else
    md << passed << " of " << checked << " theta u runs pass both."
       << (passed == checked ? "\n" : " The others:\n\n" + failures.str());

  // The verdict: per angle, controller and noise condition, which feature is better by each criterion.
  struct Tally {
    std::vector<std::string> tu, quat, even;
  } conv, limits, accel, speed, path, time;
  for (const Key &k : order) {
    if (std::get<2>(k) != static_cast<int>(Feature::T1))
      continue;
    const Key kq{std::get<0>(k), std::get<1>(k), static_cast<int>(Feature::L1), std::get<3>(k)};
    if (!groups.count(kq))
      continue;
    const Group &t = groups[k], &q = groups[kq];
    std::ostringstream where_text;
    where_text << fmt(t.angle) << " deg " << name(t.controller) << (t.noise ? " noisy" : "");
    const std::string where = where_text.str(), of = " of " + std::to_string(t.runs.size()) + ")";
    auto count = [&](Tally &tally, int ct, int cq) {
      (ct > cq ? tally.tu : (cq > ct ? tally.quat : tally.even))
          .push_back(where + " (" + std::to_string(cq) + " against " + std::to_string(ct) + of);
    };
    count(conv, t.convergedCount(), q.convergedCount());
    count(limits, t.withinLimitsCount(), q.withinLimitsCount());
    // Lower is better, by more than the relative margin; for the path ratio, its excess over the straight line.
    auto compare = [&](Tally &tally, double Metrics::*field, bool optional, double margin, double floor,
                       const char *unit) {
      const double xt = t.mean(field, optional), xq = q.mean(field, optional);
      if (xt < 0. || xq < 0.)
        return;
      std::ostringstream text;
      text << where << " (" << fmt(xq, 4) << unit << " against " << fmt(xt, 4) << unit << ")";
      const double et = xt - floor, eq = xq - floor;
      (et < (1. - margin) * eq - 1e-3 ? tally.tu : (eq < (1. - margin) * et - 1e-3 ? tally.quat : tally.even))
          .push_back(text.str());
    };
    compare(accel, &Metrics::a_w_peak, false, 0.1, 0., " rad/s^2");
    compare(speed, &Metrics::dq_peak_ratio, false, 0.1, 0., "");
    compare(path, &Metrics::path_ratio, true, 0.1, 1., "");
    if (t.convergedCount() == static_cast<int>(t.runs.size()) && q.convergedCount() == static_cast<int>(q.runs.size()))
      compare(time, &Metrics::t_conv, true, 0.05, 0., " s");
  }
  auto list = [](const std::vector<std::string> &v) {
    if (v.empty())
      return std::string("-");
    std::string s;
    for (size_t i = 0; i < v.size(); ++i)
      s += (i ? "; " : "") + v[i];
    return s;
  };
  auto row = [&](const char *criterion, const Tally &tally) {
    md << "| " << criterion << " | " << list(tally.tu) << " | " << list(tally.quat) << " | " << list(tally.even)
       << " |\n";
  };
  md << "\n### Verdict\n\n"
     << "Computed from the runs above, per angle, controller and noise condition (noisy: means over the seeds); in "
        "brackets the quaternion's figure first, theta u's second.\n\n"
     << "| criterion | theta u better | quaternion better | even |\n|---|---|---|---|\n";
  row("runs that converge", conv);
  row("runs that reach no limit", limits);
  row("peak angular acceleration commanded, lower by more than 10 %", accel);
  row("dq peak (joint speed the dynamics asked for), lower by more than 10 %", speed);
  row("path ratio, excess over 1 smaller by more than 10 %", path);
  row("convergence time where every run of both converges, shorter by more than 5 %", time);
  auto better = [](std::initializer_list<const std::vector<std::string> *> lists) {
    for (const std::vector<std::string> *l : lists)
      if (!l->empty())
        return true;
    return false;
  };
  const bool quat_helps = better({&conv.quat, &limits.quat, &accel.quat, &speed.quat, &path.quat, &time.quat});
  const bool tu_helps = better({&conv.tu, &limits.tu, &accel.tu, &speed.tu, &path.tu, &time.tu});
  md << "\nThe paper's reason for the quaternion, the singularity of theta u at 360n deg, does not arise between two "
        "frames (at most 180 deg). In these runs the quaternion is better "
     << (quat_helps ? "where its column lists a condition" : "under no condition and by no criterion")
     << "; theta u is better " << (tu_helps ? "where its column lists one" : "under no condition and by no criterion")
     << ".\n\n";
}
} // namespace sovs::study
