// SPDX-License-Identifier: GPL-3.0-or-later
// report.md: the metrics table and each qualitative claim of the paper's sections III and IV, marked reproduced or
// not from the measured figures. A claim whose runs are missing from the selection is marked "not run".
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>

#include <visp3/core/vpException.h>

#include <visp3/study/output.h>
#include <visp3/study/scenarios.h>
#include <visp3/study/sweep.h>

#include "report.h"

namespace sovs::study
{
std::string fmt(double x, int p)
{
  if (x < 0.)
    return "-";
  std::ostringstream s;
  s << std::setprecision(p) << x;
  return s.str();
}

namespace
{
struct Claim {
  std::string where, text, evidence;
  int verdict; // 1 reproduced, 0 not reproduced, -1 not run
};

// The metrics of a run, averaged over the seeds that were run (noise-free runs have one). t_conv is "never" if it is
// for any seed; ok is the conjunction.
class Lookup
{
public:
  explicit Lookup(const std::vector<RunResult> &runs_) : runs(runs_) {}
  const Metrics *get(const std::string &scenario, Controller c, Feature f, EDot e, bool noise)
  {
    std::ostringstream key;
    key << scenario << name(c) << name(f) << name(e) << noise;
    auto found = cache.find(key.str());
    if (found != cache.end())
      return &found->second;
    std::vector<const Metrics *> seeds;
    for (const RunResult &r : runs)
      if (r.spec.scenario == scenario && r.spec.controller == c && r.spec.feature == f && r.spec.edot == e &&
          r.spec.noise == noise)
        seeds.push_back(&r.metrics);
    if (seeds.empty())
      return nullptr;
    // Mean of one field; for the optional ones, undefined (< 0) if it is for any seed.
    auto mean = [&](double Metrics::*field, bool optional) {
      double sum = 0.;
      for (const Metrics *x : seeds) {
        if (optional && x->*field < 0.)
          return -1.;
        sum += x->*field;
      }
      return sum / static_cast<double>(seeds.size());
    };
    Metrics m;
    m.t_conv = mean(&Metrics::t_conv, true);
    m.path_ratio = mean(&Metrics::path_ratio, true);
    m.img_path_ratio = mean(&Metrics::img_path_ratio, true);
    m.err_t_final = mean(&Metrics::err_t_final, false);
    m.err_r_final = mean(&Metrics::err_r_final, false);
    m.rms_err_t = mean(&Metrics::rms_err_t, false);
    m.rms_err_r = mean(&Metrics::rms_err_r, false);
    m.ss_err_t = mean(&Metrics::ss_err_t, false);
    m.tau_tv = mean(&Metrics::tau_tv, false);
    m.tau_max = mean(&Metrics::tau_max, false);
    for (const Metrics *x : seeds)
      m.ok = m.ok && x->ok;
    return &(cache[key.str()] = m);
  }

private:
  const std::vector<RunResult> &runs;
  std::map<std::string, Metrics> cache;
};

// A claim from a comparison of measured runs; `test` fills the evidence and returns the verdict.
Claim claim(const std::string &where, const std::string &text, const std::vector<const Metrics *> &needed,
            const std::function<bool(std::ostringstream &)> &test)
{
  Claim c{where, text, "", -1};
  for (const Metrics *m : needed)
    if (m == nullptr)
      return c;
  std::ostringstream ev;
  c.verdict = test(ev) ? 1 : 0;
  c.evidence = ev.str();
  return c;
}

// The claim that the run named first varies its torque most of the three (largest torque total variation).
Claim largestTorqueVariation(const std::string &where, const std::string &text, const char *const names[3],
                             const Metrics *first, const Metrics *second, const Metrics *third)
{
  return claim(where, text, {second, first, third}, [&](std::ostringstream &ev) {
    ev << "tau_tv " << names[0] << " " << fmt(first->tau_tv) << ", " << names[1] << " " << fmt(second->tau_tv) << ", "
       << names[2] << " " << fmt(third->tau_tv) << " N m/s";
    return first->tau_tv > second->tau_tv && first->tau_tv > third->tau_tv;
  });
}

const Controller FO = Controller::FO, FOFF = Controller::FOFF, SO = Controller::SO;
const EDot None = EDot::None, Lv = EDot::Lv, LvSd = EDot::LvSd, Fd = EDot::Fd, Motion = EDot::Motion,
           Observer = EDot::Observer;

const char *verdictText(int verdict, const char *yes, const char *no)
{
  return verdict == 1 ? yes : (verdict == 0 ? no : "not run");
}

// How many of \e claims hold (\e yes), how many do not and how many were not run, then their table under the header
// row \e header.
void writeClaimTable(std::ostream &md, const std::vector<Claim> &claims, const std::string &yes, const char *header)
{
  int held = 0, not_held = 0, missing = 0;
  for (const Claim &c : claims)
    (c.verdict == 1 ? held : (c.verdict == 0 ? not_held : missing))++;
  md << held << " " << yes << ", " << not_held << " not " << yes << ", " << missing << " not run.\n\n"
     << header << "\n|---|---|---|---|\n";
  const std::string no = "**not " + yes + "**";
  for (const Claim &c : claims)
    md << "| " << c.where << " | " << c.text << " | " << verdictText(c.verdict, yes.c_str(), no.c_str()) << " | "
       << c.evidence << " |\n";
}

// The checks of the issue "Tracking beyond the paper", from the means over the seeds of tracking-L2.
std::vector<Claim> beyondChecks(Lookup &L)
{
  const char *sc = "tracking-L2";
  const Feature f = Feature::L2;
  const Metrics *mo = L.get(sc, SO, f, Motion, false), *mon = L.get(sc, SO, f, Motion, true),
                *ob = L.get(sc, SO, f, Observer, false), *obn = L.get(sc, SO, f, Observer, true),
                *fd = L.get(sc, SO, f, Fd, false), *fdn = L.get(sc, SO, f, Fd, true),
                *sdn = L.get(sc, SO, f, LvSd, true), *fon = L.get(sc, FO, f, None, true),
                *ffn = L.get(sc, FOFF, f, None, true);
  std::vector<Claim> c;
  c.push_back(
      claim("a", "SO motion, noise-free: RMS error at most 2 mm and 0.2 deg", {mo}, [&](std::ostringstream &ev) {
        ev << fmt(1000 * mo->rms_err_t) << " mm, " << fmt(mo->rms_err_r) << " deg";
        return mo->rms_err_t <= 0.002 && mo->rms_err_r <= 0.2;
      }));
  c.push_back(claim("a", "SO motion, noisy: RMS error at most 4 mm and 0.4 deg", {mon}, [&](std::ostringstream &ev) {
    ev << fmt(1000 * mon->rms_err_t) << " mm, " << fmt(mon->rms_err_r) << " deg";
    return mon->rms_err_t <= 0.004 && mon->rms_err_r <= 0.4;
  }));
  c.push_back(
      claim("a", "SO motion, noisy: tau_tv at most 1.2 times SO Lv-sd's", {mon, sdn}, [&](std::ostringstream &ev) {
        ev << "tau_tv motion " << fmt(mon->tau_tv) << ", Lv-sd " << fmt(sdn->tau_tv) << " N m/s (ratio "
           << fmt(mon->tau_tv / sdn->tau_tv) << ")";
        return mon->tau_tv <= 1.2 * sdn->tau_tv;
      }));
  c.push_back(claim("b", "SO observer, noisy: RMS position error below SO fd's and every noisy FO/FOFF row's",
                    {obn, fdn, fon, ffn}, [&](std::ostringstream &ev) {
                      ev << "observer " << fmt(1000 * obn->rms_err_t) << " mm; fd " << fmt(1000 * fdn->rms_err_t)
                         << ", FO " << fmt(1000 * fon->rms_err_t) << ", FOFF " << fmt(1000 * ffn->rms_err_t) << " mm";
                      return obn->rms_err_t < std::min({fdn->rms_err_t, fon->rms_err_t, ffn->rms_err_t});
                    }));
  c.push_back(claim("b", "SO observer, noisy: tau_tv at most SO Lv-sd's", {obn, sdn}, [&](std::ostringstream &ev) {
    ev << "tau_tv observer " << fmt(obn->tau_tv) << ", Lv-sd " << fmt(sdn->tau_tv) << " N m/s";
    return obn->tau_tv <= sdn->tau_tv;
  }));
  c.push_back(
      claim("b", "SO observer, noise-free: RMS position error at most SO fd's", {ob, fd}, [&](std::ostringstream &ev) {
        ev << "observer " << fmt(1000 * ob->rms_err_t) << " mm / " << fmt(ob->rms_err_r) << " deg, fd "
           << fmt(1000 * fd->rms_err_t) << " mm / " << fmt(fd->rms_err_r) << " deg";
        return ob->rms_err_t <= fd->rms_err_t;
      }));
  return c;
}

// The section "Beyond the paper": the tracking rows beside the paper's five, the new estimators where the reference is
// fixed, and the judged checks with their verdicts.
void writeBeyond(std::ostream &md, Lookup &L, const Options &opt)
{
  struct Row {
    const char *scenario;
    Controller c;
    Feature f;
    EDot e;
  };
  const std::vector<Row> tracking = {
      {"tracking-L2", FO, Feature::L2, None},     {"tracking-L2", FOFF, Feature::L2, None},
      {"tracking-L2", SO, Feature::L2, Lv},       {"tracking-L2", SO, Feature::L2, LvSd},
      {"tracking-L2", SO, Feature::L2, Fd},       {"tracking-L2", SO, Feature::L2, Motion},
      {"tracking-L2", SO, Feature::L2, Observer}, {"tracking-L1", SO, Feature::L1, Motion},
      {"tracking-L1", SO, Feature::L1, Observer}};
  md << "\n## Beyond the paper\n\n"
     << "Two estimates of e-dot that the paper does not have. *motion*: the desired frame's twist and acceleration "
        "of (30)-(31), given to the task (vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION), which feeds forward the "
        "desired motion of every component, the rotation included. *observer*: the controller is told nothing about "
        "the trajectory; a pose filter (vpPoseFilter, static object) predicts the measured pose with the camera's own "
        "motion and feeds the features and the mapping's adjoint, and an observer (ERROR_DERIVATIVE_OBSERVER) "
        "estimates e-dot and the unexplained part of e-ddot. tracking-L1, the same moving target with L_s^1, the "
        "paper could not run. Pose filter in front of the other controllers: "
     << (opt.pose_filter ? "on (--pose-filter)" : "off") << ". The paper's gains throughout; means over the seeds.\n\n"
     << "| scenario | controller | e-dot | RMS (mm) | RMS (deg) | tau_tv (N m/s) | noisy RMS (mm) | noisy RMS (deg) | "
        "noisy tau_tv (N m/s) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Row &r : tracking) {
    const Metrics *m = L.get(r.scenario, r.c, r.f, r.e, false), *n = L.get(r.scenario, r.c, r.f, r.e, true);
    if (!m && !n)
      continue;
    md << "| " << r.scenario << " | " << name(r.c) << " | " << name(r.e);
    for (const Metrics *x : {m, n})
      md << " | " << (x ? fmt(1000 * x->rms_err_t) : "not run") << " | " << (x ? fmt(x->rms_err_r) : "-") << " | "
         << (x ? fmt(x->tau_tv) : "-");
    md << " |\n";
  }

  // At a fixed reference the observer is an option beside the paper's estimators.
  std::vector<Row> fixed;
  for (const char *sc : {"fixed-L1", "fixed-L2", "real-L1", "real-L2"}) {
    const Feature f = (std::string(sc) == "fixed-L1" || std::string(sc) == "real-L1") ? Feature::L1 : Feature::L2;
    for (EDot e : {Lv, Fd, Observer})
      if (L.get(sc, SO, f, e, false) || L.get(sc, SO, f, e, true))
        fixed.push_back({sc, SO, f, e});
  }
  if (!fixed.empty()) {
    md << "\nAt a fixed reference (SO only): convergence time and torque variation, noise-free, and the steady-state "
          "error and torque variation with noise (section IV: the detector's noise, no noisy runs).\n\n"
       << "| scenario | e-dot | t_conv (s) | tau_tv (N m/s) | noisy steady (mm) | noisy tau_tv (N m/s) |\n"
       << "|---|---|---|---|---|---|\n";
    for (const Row &r : fixed) {
      const Metrics *m = L.get(r.scenario, r.c, r.f, r.e, false), *n = L.get(r.scenario, r.c, r.f, r.e, true);
      md << "| " << r.scenario << " | " << name(r.e) << " | " << (m ? fmt(m->t_conv) : "not run") << " | "
         << (m ? fmt(m->tau_tv) : "-") << " | " << (n ? fmt(1000 * n->ss_err_t) : "-") << " | "
         << (n ? fmt(n->tau_tv) : "-") << " |\n";
    }
  }

  const std::vector<Claim> checks = beyondChecks(L);
  md << "\n### Judged checks (tracking-L2, means over the seeds)\n\n";
  writeClaimTable(md, checks, "met", "| | check | verdict | measured |");
}
} // namespace

void writeReport(const std::vector<RunResult> &runs, const Options &opt, const std::vector<RunSpec> &missing_runs,
                 const LimitsComparison *limits)
{
  const std::string path = opt.out_dir + "/report.md";
  std::ofstream md(path);
  checkWritten(md, path);
  Lookup L(runs);
  std::vector<Claim> claims;

  // Section III-A-1, L_s^1.
  for (const char *sc : {"fixed-L1"}) {
    const Metrics *fo = L.get(sc, FO, Feature::L1, None, false), *ff = L.get(sc, FOFF, Feature::L1, None, false),
                  *so = L.get(sc, SO, Feature::L1, Lv, false);
    claims.push_back(claim("III-A-1",
                           "With L_s^1 there is little difference between FO, FOFF and SO: convergence times "
                           "within 25 % of each other and path ratios within 5 %",
                           {fo, ff, so}, [&](std::ostringstream &ev) {
                             ev << "t_conv FO " << fmt(fo->t_conv) << " s, FOFF " << fmt(ff->t_conv) << " s, SO "
                                << fmt(so->t_conv) << " s; path ratio " << fmt(fo->path_ratio, 4) << ", "
                                << fmt(ff->path_ratio, 4) << ", " << fmt(so->path_ratio, 4);
                             if (fo->t_conv < 0 || ff->t_conv < 0 || so->t_conv < 0)
                               return false;
                             const double tmin = std::min({fo->t_conv, ff->t_conv, so->t_conv});
                             const double tmax = std::max({fo->t_conv, ff->t_conv, so->t_conv});
                             const double pmin = std::min({fo->path_ratio, ff->path_ratio, so->path_ratio});
                             const double pmax = std::max({fo->path_ratio, ff->path_ratio, so->path_ratio});
                             return tmax <= 1.25 * tmin && pmax <= 1.05 * pmin;
                           }));
    claims.push_back(claim("III-A-1", "With L_s^1 the FOFF keeps the straight-line camera path (path ratio below 1.01)",
                           {ff}, [&](std::ostringstream &ev) {
                             ev << "FOFF path ratio " << fmt(ff->path_ratio, 5);
                             return ff->path_ratio >= 0. && ff->path_ratio < 1.01;
                           }));
  }

  // Section III-A-1, L_s^2.
  {
    const char *sc = "fixed-L2";
    const Metrics *fo = L.get(sc, FO, Feature::L2, None, false), *ff = L.get(sc, FOFF, Feature::L2, None, false),
                  *so = L.get(sc, SO, Feature::L2, Lv, false);
    claims.push_back(claim("III-A-1", "With L_s^2 the SO gives a better 3D path than FO and FOFF (smaller path ratio)",
                           {fo, ff, so}, [&](std::ostringstream &ev) {
                             ev << "path ratio SO " << fmt(so->path_ratio, 4) << ", FO " << fmt(fo->path_ratio, 4)
                                << ", FOFF " << fmt(ff->path_ratio, 4);
                             return so->path_ratio < fo->path_ratio && so->path_ratio < ff->path_ratio;
                           }));
  }

  // Section III-A-1, noise.
  for (Feature f : {Feature::L1, Feature::L2}) {
    const std::string sc = f == Feature::L1 ? "fixed-L1" : "fixed-L2";
    const Metrics *fo = L.get(sc, FO, f, None, true), *ff = L.get(sc, FOFF, f, None, true),
                  *so = L.get(sc, SO, f, Lv, true);
    static const char *const foff_fo_so[3] = {"FOFF", "FO", "SO"};
    claims.push_back(
        largestTorqueVariation("III-A-1",
                               std::string("With noise (") + name(f) +
                                   "), FOFF suffers the most: its torque varies most (largest torque total variation)",
                               foff_fo_so, ff, fo, so));
    claims.push_back(claim("III-A-1",
                           std::string("With noise (") + name(f) +
                               "), FOFF stays farthest from the goal (largest RMS position error over the last 20 % "
                               "of the run)",
                           {fo, ff, so}, [&](std::ostringstream &ev) {
                             ev << "steady-state error FOFF " << fmt(1000 * ff->ss_err_t) << " mm, FO "
                                << fmt(1000 * fo->ss_err_t) << " mm, SO " << fmt(1000 * so->ss_err_t) << " mm";
                             return ff->ss_err_t > fo->ss_err_t && ff->ss_err_t > so->ss_err_t;
                           }));
  }

  // Section III-A-2, SO-IBVS against SO-PBVS.
  {
    const Metrics *l1 = L.get("fixed-L1", SO, Feature::L1, Lv, false),
                  *l2 = L.get("fixed-L2", SO, Feature::L2, Lv, false),
                  *g1 = L.get("fixed-ibvs", SO, Feature::G1, Lv, false),
                  *g2 = L.get("fixed-ibvs", SO, Feature::G2, Lv, false),
                  *g3 = L.get("fixed-ibvs", SO, Feature::G3, Lv, false);
    claims.push_back(claim("III-A-2",
                           "In the image, SO-PBVS with L_s^2 and SO-IBVS with G^1 behave best (the two smallest image "
                           "path ratios)",
                           {l1, l2, g1, g2, g3}, [&](std::ostringstream &ev) {
                             ev << "image path ratio L1 " << fmt(l1->img_path_ratio, 4) << ", L2 "
                                << fmt(l2->img_path_ratio, 4) << ", G1 " << fmt(g1->img_path_ratio, 4) << ", G2 "
                                << fmt(g2->img_path_ratio, 4) << ", G3 " << fmt(g3->img_path_ratio, 4);
                             const double worst_best = std::max(l2->img_path_ratio, g1->img_path_ratio);
                             return worst_best < l1->img_path_ratio && worst_best < g2->img_path_ratio &&
                                    worst_best < g3->img_path_ratio;
                           }));
    claims.push_back(claim("III-A-2", "SO-IBVS with G^1 makes a worse 3D path than SO-PBVS with L_s^1", {l1, g1},
                           [&](std::ostringstream &ev) {
                             ev << "path ratio G1 " << fmt(g1->path_ratio, 4) << ", L1 " << fmt(l1->path_ratio, 4);
                             return g1->path_ratio > l1->path_ratio;
                           }));
    claims.push_back(claim("III-A-2",
                           "In 3D, SO-IBVS with G^3 performs well but converges more slowly than SO-PBVS "
                           "with L_s^1",
                           {l1, g3}, [&](std::ostringstream &ev) {
                             ev << "t_conv G3 " << fmt(g3->t_conv) << " s, L1 " << fmt(l1->t_conv)
                                << " s; path ratio G3 " << fmt(g3->path_ratio, 4);
                             return l1->t_conv >= 0. && (g3->t_conv < 0. || g3->t_conv > l1->t_conv);
                           }));
    claims.push_back(
        claim("III-A-2",
              "SO-IBVS with G^2 deteriorates significantly (largest RMS position error of the "
              "five)",
              {l1, l2, g1, g2, g3}, [&](std::ostringstream &ev) {
                ev << "RMS position error G2 " << fmt(1000 * g2->rms_err_t) << " mm, G1 " << fmt(1000 * g1->rms_err_t)
                   << ", G3 " << fmt(1000 * g3->rms_err_t) << ", L1 " << fmt(1000 * l1->rms_err_t) << ", L2 "
                   << fmt(1000 * l2->rms_err_t) << " mm";
                return g2->rms_err_t > std::max({g1->rms_err_t, g3->rms_err_t, l1->rms_err_t, l2->rms_err_t});
              }));
  }

  // Section III-B, tracking.
  {
    const char *sc = "tracking-L2";
    const Feature f = Feature::L2;
    const Metrics *fo = L.get(sc, FO, f, None, false), *ff = L.get(sc, FOFF, f, None, false),
                  *s1 = L.get(sc, SO, f, Lv, false), *s2 = L.get(sc, SO, f, LvSd, false),
                  *s3 = L.get(sc, SO, f, Fd, false);
    const Metrics *fon = L.get(sc, FO, f, None, true), *ffn = L.get(sc, FOFF, f, None, true),
                  *s1n = L.get(sc, SO, f, Lv, true), *s2n = L.get(sc, SO, f, LvSd, true),
                  *s3n = L.get(sc, SO, f, Fd, true);
    claims.push_back(claim("III-B", "FO and FOFF track translation worse than every SO variant (RMS position error)",
                           {fo, ff, s1, s2, s3}, [&](std::ostringstream &ev) {
                             ev << "RMS position error FO " << fmt(1000 * fo->rms_err_t) << ", FOFF "
                                << fmt(1000 * ff->rms_err_t) << ", SO Lv " << fmt(1000 * s1->rms_err_t) << ", SO Lv-sd "
                                << fmt(1000 * s2->rms_err_t) << ", SO fd " << fmt(1000 * s3->rms_err_t) << " mm";
                             const double so_worst = std::max({s1->rms_err_t, s2->rms_err_t, s3->rms_err_t});
                             return std::min(fo->rms_err_t, ff->rms_err_t) > so_worst;
                           }));
    claims.push_back(claim("III-B", "FO and FOFF have a slight advantage over SO (Lv) and SO (Lv-sd) in orientation",
                           {fo, ff, s1, s2}, [&](std::ostringstream &ev) {
                             ev << "RMS rotation error FO " << fmt(fo->rms_err_r) << ", FOFF " << fmt(ff->rms_err_r)
                                << ", SO Lv " << fmt(s1->rms_err_r) << ", SO Lv-sd " << fmt(s2->rms_err_r) << " deg";
                             return std::max(fo->rms_err_r, ff->rms_err_r) < std::min(s1->rms_err_r, s2->rms_err_r);
                           }));
    claims.push_back(claim("III-B",
                           "With e-dot = L v - s*-dot the translation tracking error drops significantly "
                           "against e-dot = L v (by more than 30 %)",
                           {s1, s2}, [&](std::ostringstream &ev) {
                             ev << "RMS position error Lv-sd " << fmt(1000 * s2->rms_err_t) << " mm against Lv "
                                << fmt(1000 * s1->rms_err_t) << " mm";
                             return s2->rms_err_t < 0.7 * s1->rms_err_t;
                           }));
    claims.push_back(claim("III-B",
                           "The orientation error is unchanged between e-dot = L v and L v - s*-dot (within "
                           "5 %)",
                           {s1, s2}, [&](std::ostringstream &ev) {
                             ev << "RMS rotation error Lv " << fmt(s1->rms_err_r, 4) << " deg, Lv-sd "
                                << fmt(s2->rms_err_r, 4) << " deg";
                             return std::fabs(s1->rms_err_r - s2->rms_err_r) <= 0.05 * s1->rms_err_r;
                           }));
    claims.push_back(claim(
        "III-B",
        "Without noise, e-dot by finite difference tracks best (lowest RMS position and "
        "rotation errors of all five)",
        {fo, ff, s1, s2, s3}, [&](std::ostringstream &ev) {
          ev << "SO fd: " << fmt(1000 * s3->rms_err_t) << " mm, " << fmt(s3->rms_err_r) << " deg; best of the others: "
             << fmt(1000 * std::min({fo->rms_err_t, ff->rms_err_t, s1->rms_err_t, s2->rms_err_t})) << " mm, "
             << fmt(std::min({fo->rms_err_r, ff->rms_err_r, s1->rms_err_r, s2->rms_err_r})) << " deg";
          return s3->rms_err_t < std::min({fo->rms_err_t, ff->rms_err_t, s1->rms_err_t, s2->rms_err_t}) &&
                 s3->rms_err_r < std::min({fo->rms_err_r, ff->rms_err_r, s1->rms_err_r, s2->rms_err_r});
        }));
    static const char *const fd_lv_lvsd[3] = {"SO fd", "Lv", "Lv-sd"};
    claims.push_back(largestTorqueVariation("III-B",
                                            "With noise, e-dot by finite difference behaves worst of the SO variants "
                                            "(largest torque total variation)",
                                            fd_lv_lvsd, s3n, s1n, s2n));
    claims.push_back(claim("III-B",
                           "e-dot = L v - s*-dot is the best compromise: with noise it has the lowest RMS "
                           "position error of all five, with a torque variation below the finite "
                           "difference's",
                           {fon, ffn, s1n, s2n, s3n}, [&](std::ostringstream &ev) {
                             ev << "noisy RMS position error SO Lv-sd " << fmt(1000 * s2n->rms_err_t) << " mm, SO fd "
                                << fmt(1000 * s3n->rms_err_t) << ", SO Lv " << fmt(1000 * s1n->rms_err_t) << ", FO "
                                << fmt(1000 * fon->rms_err_t) << ", FOFF " << fmt(1000 * ffn->rms_err_t)
                                << " mm; tau_tv Lv-sd " << fmt(s2n->tau_tv) << ", fd " << fmt(s3n->tau_tv);
                             return s2n->rms_err_t <=
                                        std::min({fon->rms_err_t, ffn->rms_err_t, s1n->rms_err_t, s3n->rms_err_t}) &&
                                    s2n->tau_tv < s3n->tau_tv;
                           }));
  }

  // Section IV, vision in the loop at velocity level.
  for (Feature f : {Feature::L1, Feature::L2}) {
    const std::string sc = f == Feature::L1 ? "real-L1" : "real-L2";
    const Metrics *fo = L.get(sc, FO, f, None, false), *s1 = L.get(sc, SO, f, Fd, false),
                  *s2 = L.get(sc, SO, f, Lv, false);
    claims.push_back(claim("IV", std::string("With ") + name(f) + ", SO converges to the desired pose faster than FO",
                           {fo, s1, s2}, [&](std::ostringstream &ev) {
                             ev << "t_conv FO " << fmt(fo->t_conv) << " s, SO fd " << fmt(s1->t_conv) << " s, SO Lv "
                                << fmt(s2->t_conv) << " s";
                             return fo->t_conv >= 0. && s1->t_conv >= 0. && s2->t_conv >= 0. &&
                                    s1->t_conv < fo->t_conv && s2->t_conv < fo->t_conv;
                           }));
    claims.push_back(claim("IV",
                           std::string("With ") + name(f) +
                               ", SO with e-dot by finite difference is the noisiest command (largest torque "
                               "total variation of the velocity loop), SO with L v smooth",
                           {fo, s1, s2}, [&](std::ostringstream &ev) {
                             ev << "tau_tv SO fd " << fmt(s1->tau_tv) << ", SO Lv " << fmt(s2->tau_tv) << ", FO "
                                << fmt(fo->tau_tv) << " N m/s";
                             return s1->tau_tv > s2->tau_tv && s1->tau_tv > fo->tau_tv;
                           }));
  }
  {
    const Metrics *fo = L.get("real-L2", FO, Feature::L2, None, false),
                  *s1 = L.get("real-L2", SO, Feature::L2, Fd, false),
                  *s2 = L.get("real-L2", SO, Feature::L2, Lv, false);
    claims.push_back(claim("IV", "With L2, the SO formulations give a better 3D path than FO (smaller path ratio)",
                           {fo, s1, s2}, [&](std::ostringstream &ev) {
                             ev << "path ratio FO " << fmt(fo->path_ratio, 4) << ", SO fd " << fmt(s1->path_ratio, 4)
                                << ", SO Lv " << fmt(s2->path_ratio, 4);
                             return s1->path_ratio < fo->path_ratio && s2->path_ratio < fo->path_ratio;
                           }));
  }

  md << "# sovs-experiments report\n\n"
     << "The simulation study of Ribeiro et al., *Second-Order Position-Based Visual Servoing of a Robot "
        "Manipulator*, reproduced on a simulated "
     << opt.arm_name
     << " (MuJoCo, computed torque). Every figure below was "
        "measured by this run; nothing is copied from the paper.\n\n";
  // Only when --robot or --model named the plant, so that the default study's report keeps its bytes.
  if (!opt.arm_record.empty()) {
    md << "Plant:";
    for (size_t i = 0; i < opt.arm_record.size(); ++i)
      md << (i ? "; " : " ") << opt.arm_record[i];
    md << ".\n\n";
  }
  md << "Settings: servo " << opt.servo_rate << " Hz, torque loop " << opt.torque_rate << " Hz, physics "
     << opt.physics_rate << " Hz; SO kp = " << opt.so_kp << ", kd = " << opt.so_kd << "; FO kp = mu = " << opt.fo_kp
     << "/" << opt.fo_mu << ", gamma = " << opt.fo_gamma << " 1/s; finite-difference step " << opt.fd_dt
     << " s; noise sigma_t = " << opt.sigma_t << " m, sigma_r = " << opt.sigma_r_deg << " deg, " << opt.sigma_px
     << " px (IBVS). Controller model: mass x" << opt.mass_scale << ", friction x" << opt.friction_scale
     << ". First-order law (26) in the " << (opt.fo_form == "visp" ? "ViSP" : "paper's")
     << " form. Plant speed limits: " << opt.velocity_limits << "; initial posture: best conditioned of "
     << opt.ik_candidates << " inverse-kinematics solutions"
     << (opt.posture_range_margin > 0. ? " (of those clear of the joint stops by " + fmt(opt.posture_range_margin, 3) +
                                             " of each range, when any is)"
                                       : std::string())
     << "; null space: damping " << opt.null_damping << " 1/s, manipulability gradient " << opt.null_manipulability
     << " 1/s², joint centring " << opt.null_centring << " 1/s²; limits-aware mapping "
     << (opt.limits_aware ? "on" : "off") << "; pose filter in front of every controller "
     << (opt.pose_filter ? "on" : "off (the observer always has one)")
     << ". Noisy runs are made once per seed; the claims use their mean over the "
     << "seeds.\n\n";
  if (!runs.empty() && !runs.front().spec.sweep_name.empty())
    md << "--" << runs.front().spec.sweep_name << " is swept: each run used the value in its id and in the first "
       << "column of metrics.csv (see the sweep table), not the one stated above.\n\n";
  if (!missing_runs.empty()) {
    md << "**The study was interrupted** after " << runs.size() << " of " << runs.size() + missing_runs.size()
       << " runs; a claim that needs a missing run is marked \"not run\". Missing runs:";
    for (size_t i = 0; i < missing_runs.size(); ++i)
      md << (i ? ", " : " ") << missing_runs[i].id();
    md << ".\n\n";
  }

  md << "## Claims of the paper\n\n";
  writeClaimTable(md, claims, "reproduced", "| section | claim | verdict | measured |");
  writeBeyond(md, L, opt);

  md << "\n";
  writeRotationFeature(md, runs, opt);
  writeSweepSection(md, runs);
  if (limits)
    writeLimitsSection(md, *limits);
  md << "## Metrics\n\n"
     << "t_conv: first time after which the true position and rotation errors both stay below 2 % of their initial "
        "values (- if never, and for tracking, which starts on the trajectory). Errors are the true camera pose "
        "against the desired one; steady: RMS position error over the last 20 % of the run. path ratio: camera path "
        "length over the start-end distance (- for tracking, and "
        "when that distance is below 1 mm). image path: the same for the marker corners in the image. tau_tv: sum over "
        "joints of "
        "|tau_k - tau_(k-1)| per second. margin: smallest distance of a corner to the image border (negative: "
        "outside; the simulated camera of section III has no field-of-view limit). dq peak and tau peak: largest joint "
        "speed "
        "the dynamics asked for and largest commanded torque, over the plant's limit (above 1: the limit acted). "
        "sigma min: smallest singular value of the 6 x "
     << opt.arm_joints << " camera Jacobian over the run (m/rad).\n\n"
     << "| scenario | controller | feature | edot | noise | seed | t_conv (s) | final (mm) | final (deg) | RMS (mm) | "
        "RMS (deg) | steady (mm) | path ratio | image path | tau_tv (N m/s) | tau_max (N m) | margin (px) | dq peak | "
        "tau peak | sigma min | ok |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RunResult &r : runs) {
    const Metrics &m = r.metrics;
    md << "| " << r.spec.scenario << " | " << name(r.spec.controller) << " | " << name(r.spec.feature) << " | "
       << name(r.spec.edot) << " | " << (r.spec.noise ? 1 : 0) << " | " << r.spec.seed << " | " << fmt(m.t_conv)
       << " | " << fmt(1000 * m.err_t_final) << " | " << fmt(m.err_r_final) << " | " << fmt(1000 * m.rms_err_t) << " | "
       << fmt(m.rms_err_r) << " | " << fmt(1000 * m.ss_err_t) << " | " << fmt(m.path_ratio, 4) << " | "
       << fmt(m.img_path_ratio, 4) << " | " << fmt(m.tau_tv) << " | " << fmt(m.tau_max) << " | " << std::setprecision(4)
       << m.min_margin_px << " | " << fmt(m.dq_peak_ratio) << " | " << fmt(m.tau_peak_ratio) << " | "
       << fmt(m.sigma_min_J) << " | " << (m.ok ? "1" : "0") << " |\n";
  }

  // Every run that reached a limit or stopped, with what the plant reported: which limit, first when, on which
  // joint, how well conditioned the arm was and how fast the camera moved.
  md << "\n## Runs that reached a limit or stopped\n\n";
  double pbvs_speed = 0.;
  for (const RunResult &r : runs)
    if ((r.spec.feature == Feature::L1 || r.spec.feature == Feature::L2) &&
        r.spec.scenario.rfind(large_rotation_prefix, 0) != 0)
      pbvs_speed = std::max(pbvs_speed, r.metrics.v_peak);
  md << "For each, what the plant reported: which limit, on how many 1 ms steps, when first, on which joint, and "
        "the smallest singular value of the camera Jacobian and the camera speed at that moment; then the run's "
        "peak camera speed. For comparison, the fastest PBVS run of the paper's scenes moves the camera at "
     << fmt(pbvs_speed) << " m/s at most.\n\n";
  int not_ok = 0;
  for (const RunResult &r : runs)
    if (!r.metrics.ok) {
      md << "- " << r.spec.id() << ": " << r.metrics.note << "Peak camera speed " << fmt(r.metrics.v_peak) << " m/s.\n";
      ++not_ok;
    }
  if (not_ok == 0)
    md << "None.\n";
  // Only when a run passed near a singularity, so that a report with none keeps its bytes.
  const double near_singular = 0.02;
  std::vector<const RunResult *> singular;
  for (const RunResult &r : runs)
    if (r.metrics.sigma_min_J >= 0. && r.metrics.sigma_min_J < near_singular)
      singular.push_back(&r);
  if (!singular.empty()) {
    md << "\n## Runs that passed near a singularity\n\n"
       << "The runs whose camera Jacobian's smallest singular value fell below " << near_singular
       << " m/rad: there the joint speeds and torques that a camera motion needs grow like 1 / sigma min, so a limit "
          "reached near it is the posture's as much as the law's.\n\n";
    for (const RunResult *r : singular)
      md << "- " << r->spec.id() << ": sigma min " << fmt(r->metrics.sigma_min_J) << ", ok "
         << (r->metrics.ok ? "1" : "0") << ".\n";
  }
  md << "\n## Figures\n\n";
  for (const char *f : {"fig2-fixed-L1", "fig2-fixed-L2", "fig3-ibvs", "fig4-tracking", "fig5-real-L1", "fig6-real-L2",
                        "fig7-real-L1-image", "fig8-real-L2-image", "fig9-tracking-L1"})
    md << "- [" << f << ".png](" << f << ".png)\n";
  md.close();
  checkWritten(md, path);
}

void writeOutputs(const std::vector<RunResult> &runs, const Options &options, const std::vector<RunSpec> &missing,
                  const LimitsComparison *limits)
{
  writeReport(runs, options, missing, limits);
  if (options.plots)
    writeFigures(runs, options);
}
} // namespace sovs::study
