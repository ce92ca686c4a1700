// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/output.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include <visp3/core/vpException.h>

#include <visp3/study/options.h>

namespace sovs::study
{
namespace
{
bool has(const std::vector<Controller> &v, Controller c)
{
  return std::find(v.begin(), v.end(), c) != v.end();
}
bool has(const std::vector<Feature> &v, Feature f)
{
  return std::find(v.begin(), v.end(), f) != v.end();
}

std::string number(double x, int precision = 6)
{
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

// Empty for "not defined" (negative sentinel), as metrics.csv asks.
std::string optional(double x, int precision = 6)
{
  return x < 0. ? std::string() : number(x, precision);
}
} // namespace

std::vector<RunSpec> planRuns(const std::set<std::string> &scenarios, const std::vector<Controller> &controllers,
                              const std::vector<Feature> &features, const std::vector<EDot> &edots,
                              const std::vector<bool> &noises, const std::vector<unsigned int> &seeds, double duration,
                              bool features_given, bool controllers_given)
{
  std::vector<RunSpec> runs;
  std::vector<std::string> order = {"fixed-L1",    "fixed-L2", "fixed-ibvs", "tracking-L2",
                                    "tracking-L1", "real-L1",  "real-L2"};
  for (const char *angle : largeRotationAngles)
    order.push_back(std::string("large-rotation-") + angle);
  for (const std::string &sc : order) {
    const bool large = sc.rfind("large-rotation-", 0) == 0;
    if (!scenarios.count(large ? std::string("large-rotation") : sc))
      continue;
    const bool real = sc.rfind("real-", 0) == 0;
    const bool tracking = sc.rfind("tracking-", 0) == 0;
    const bool ibvs = sc == "fixed-ibvs";
    std::vector<std::pair<Controller, Feature>> pairs;
    if (ibvs) {
      for (Feature f : {Feature::G1, Feature::G2, Feature::G3})
        if (has(features, f) && has(controllers, Controller::SO))
          pairs.push_back({Controller::SO, f});
    } else if (large) {
      // The rotation feature compared: by default L1 against T1, FO and SO, with L v; what --feature and
      // --controller list otherwise.
      for (Feature f : {Feature::L1, Feature::T1, Feature::L2, Feature::T2})
        if (has(features, f) && (features_given || f == Feature::L1 || f == Feature::T1))
          for (Controller c : controllers)
            if (controllers_given || c != Controller::FOFF)
              pairs.push_back({c, f});
    } else {
      const bool l1 = sc == "fixed-L1" || sc == "real-L1" || sc == "tracking-L1";
      // The paper's quaternion feature; theta u beside it (section III only) when --feature lists it.
      std::vector<Feature> fs;
      if (has(features, l1 ? Feature::L1 : Feature::L2))
        fs.push_back(l1 ? Feature::L1 : Feature::L2);
      if (features_given && !real && has(features, l1 ? Feature::T1 : Feature::T2))
        fs.push_back(l1 ? Feature::T1 : Feature::T2);
      // tracking-L1 is beyond the paper, which could not track with L_s^1: SO with the two new estimators only.
      for (Feature f : fs)
        for (Controller c : controllers)
          if (!(real && c == Controller::FOFF) && !(sc == "tracking-L1" && c != Controller::SO))
            pairs.push_back({c, f});
    }
    // The estimators of e-dot that each scenario compares: L v alone at a fixed reference (section III-A), all
    // three for tracking (III-B), the finite difference and L v on the real robot (IV). Beyond the paper: the
    // desired frame's motion given wherever it moves (at a fixed reference it would be L v exactly), and the pose
    // filter with the observer in every PBVS scenario.
    auto applies = [&](EDot e) {
      switch (e) {
      case EDot::Lv:
        return sc != "tracking-L1";
      case EDot::LvSd:
        return sc == "tracking-L2";
      case EDot::Fd:
        return sc == "tracking-L2" || real;
      case EDot::Motion:
        return tracking;
      case EDot::Observer:
        return !ibvs && !large;
      default:
        return false;
      }
    };
    std::vector<EDot> scenario_edots;
    for (EDot e : edots)
      if (applies(e))
        scenario_edots.push_back(e);
    for (unsigned int seed : seeds)
      for (bool noise : noises) {
        if (real && noise)
          continue; // section IV: the noise is the detector's
        if (!noise && seed != seeds.front())
          continue; // a noise-free run does not depend on the seed
        for (const auto &p : pairs) {
          std::vector<EDot> es = p.first == Controller::SO ? scenario_edots : std::vector<EDot>{EDot::None};
          for (EDot e : es) {
            RunSpec r;
            r.scenario = sc;
            r.controller = p.first;
            r.feature = p.second;
            r.edot = e;
            r.noise = noise;
            r.seed = seed;
            r.duration = duration > 0. ? duration : (real ? 15. : 10.);
            runs.push_back(r);
          }
        }
      }
  }
  return runs;
}

std::string metricsHeader(const std::string &sweep_name)
{
  return (sweep_name.empty() ? "" : sweep_name + ",") +
         "scenario,controller,feature,edot,noise,seed,t_conv,err_t_final,err_r_final,rms_err_t,rms_err_r,ss_err_t,"
         "path_ratio,img_path_ratio,tau_tv,tau_max,v_peak,a_w_peak,min_margin_px,est_err_t,est_err_r,lost_frames,dq_"
         "peak_ratio,"
         "tau_peak_ratio,sigma_min_J,scaled_steps,ok,note,csv";
}

MetricsFile::MetricsFile(const std::string &path_, const std::string &sweep_name) : path(path_), f(path_)
{
  checkWritten(f, path);
  f << metricsHeader(sweep_name) << '\n';
  f.flush();
  checkWritten(f, path);
}

std::string metricsRow(const RunResult &r)
{
  const Metrics &m = r.metrics;
  std::ostringstream s;
  s << r.spec.scenario << ',' << name(r.spec.controller) << ',' << name(r.spec.feature) << ',' << name(r.spec.edot)
    << ',' << (r.spec.noise ? 1 : 0) << ',' << r.spec.seed << ',' << optional(m.t_conv) << ',' << number(m.err_t_final)
    << ',' << number(m.err_r_final) << ',' << number(m.rms_err_t) << ',' << number(m.rms_err_r) << ','
    << number(m.ss_err_t) << ',' << optional(m.path_ratio) << ',' << optional(m.img_path_ratio) << ','
    << number(m.tau_tv) << ',' << number(m.tau_max) << ',' << number(m.v_peak, 4) << ',' << number(m.a_w_peak, 6) << ','
    << number(m.min_margin_px, 4) << ',' << optional(m.est_err_t) << ',' << optional(m.est_err_r) << ','
    << m.lost_frames << ',' << number(m.dq_peak_ratio, 4) << ',' << number(m.tau_peak_ratio, 4) << ','
    << number(m.sigma_min_J, 4) << ',' << m.scaled_steps << ',' << (m.ok ? 1 : 0) << ",\"" << m.note << "\"," << r.csv;
  return s.str();
}

void MetricsFile::append(const RunResult &r)
{
  appendRow((r.spec.sweep_name.empty() ? "" : r.spec.sweep_value + ",") + metricsRow(r));
}

void MetricsFile::appendRow(const std::string &row)
{
  f << row << '\n';
  f.flush();
  checkWritten(f, path);
}

bool isStudyOutput(const std::string &file)
{
  std::string names;
  for (const std::string &n : sweepableOptions())
    names += (names.empty() ? "" : "|") + n;
  // A run id (RunSpec::id()) with the suffixes of its time series, its unfinished time series and its video.
  static const std::regex owned("metrics\\.csv|report\\.md|shard\\.txt|shard\\.txt\\.part|shard-metrics\\.txt|"
                                "fig[0-9]+-[A-Za-z0-9-]+\\.(png|gp|log)|constraints\\.csv|"
                                "(fixed-L1|fixed-L2|fixed-ibvs|tracking-L2|tracking-L1|real-L1|real-L2)_(FO|FOFF|SO)_"
                                "(L1|L2|G1|G2|G3)(_(Lv|Lv-sd|fd|motion|observer))?_noise[01]_seed[0-9]+(_(" +
                                names + ")[-+.0-9e]+)?\\.(csv|csv\\.part|mp4|mp4\\.ffmpeg\\.log)");
  return std::regex_match(file, owned);
}

size_t clearStudyOutputs(const std::string &dir)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return 0;
  std::vector<fs::path> owned;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && !it->is_symlink(ec) && isStudyOutput(it->path().filename().string()))
      owned.push_back(it->path());
  if (ec)
    throw vpException(vpException::ioError, "cannot list the folder '%s' (%s)", dir.c_str(), ec.message().c_str());
  for (const fs::path &p : owned)
    if (!fs::remove(p, ec) && ec)
      throw vpException(vpException::ioError, "cannot remove '%s', left by an earlier study (%s)", p.c_str(),
                        ec.message().c_str());
  return owned.size();
}
} // namespace sovs::study
