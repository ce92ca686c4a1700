//! \example sovs-experiments
//! The paper's simulation study in one command: every scenario, controller, feature, e-dot estimator and noise
//! condition of section III (and the vision-in-the-loop runs of section IV), with metrics, figures and a report.
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "output.h"
#include "runs.h"
#include "study.h"
#include "video.h"

namespace
{
std::atomic<bool> stop_requested{false};

extern "C" void onSignal(int)
{
  stop_requested = true;
}

const char *usage = R"(sovs-experiments: the simulation study of Ribeiro et al., "Second-Order Position-Based Visual
Servoing of a Robot Manipulator", on a simulated Kinova Gen3 (MuJoCo) under computed torque.

Usage: sovs-experiments [options]

Selection (each option takes a comma-separated list; by default the whole study runs):
  --scenario LIST     fixed-L1, fixed-L2, fixed-ibvs, tracking-L2, real-L1, real-L2
  --controller LIST   FO, FOFF, SO
  --feature LIST      L1, L2, G1, G2, G3 (the scenario fixes L1/L2; fixed-ibvs uses G1, G2, G3)
  --edot LIST         Lv, Lv-sd, fd (SO only)
  --noise LIST        0, 1
  --seeds N           seeds 1..N for the noisy runs (default 5); noise-free runs do not depend on it
  --seed S            a single seed S
  --duration T        run length in s (default 10 for section III, 15 for section IV)

Rates (Hz):
  --servo-rate R      measurement and visual law (default 20)
  --torque-rate R     joint mapping and computed torque (default 1000)
  --physics-rate R    MuJoCo time step (default 1000)
  --log-rate R        rows of the per-run CSV (default 100)
  --fd-dt T           finite-difference step of e-dot in s (default 0.05)

Noise (section III): --sigma-t M (0.005), --sigma-r DEG (0.5), --sigma-px PX (2); the noisy pose also enters
       the adjoint of the joint mapping (21)-(23), as in the paper, unless --exact-mapping
Gains (the paper's): --so-kp 11.56 --so-kd 6.8 --fo-kp 2.35 --fo-mu 2.35 --fo-gamma 8
       --fo-form paper|visp: (26) as the paper writes it, e(0) through the current L^+ (default), or ViSP's
       vpServo::computeControlLaw(t), e(0) through the initial L^+
Model: --model FILE (plant MJCF, default the built-in Gen3), --controller-model FILE,
       --mass-scale S and --friction-scale S (the controller's model against the plant's),
       --velocity-limits nominal|hard|none: the plant's joint speed limits: the model file's (for the Gen3 the
       URDF's 1.40 / 1.22 rad/s), the Gen3 User Guide hard limits (150 / 250 deg/s, the default), or none
Posture and redundancy: --ik-candidates N (20): initial posture = best conditioned of N IK solutions;
       --null-damping K (10 1/s), --null-manipulability K (1 1/s^2), --null-centring K (1 1/s^2): the self-motion
       objective of the joint mapping; --limits-aware: the mapping scales the commanded acceleration so that the
       next joint speeds and torques stay within the plant's limits (off by default)

Section IV (vision in the loop): --real-fo-kp K (0.4), --real-so-kp K (the paper's per run: 6, 4.5, 5),
       --real-so-kd K (default 2 sqrt(kp); the paper prints 0.5), --occlusion T (hide the marker from T s),
       --occlusion-duration T (1 s), --free-camera (vpSimulatorCamera instead of the Gen3)

Output:
  --out DIR           output folder (default ./results)
  --no-plots          skip the gnuplot figures
  --video             also write DIR/<run>.mp4, a video of each run (sovs-video makes them for runs on disk)
  --quiet             no progress display
  --list              print the runs that would be made, and exit
  --help              this text

Writes DIR/<run>.csv (time series), DIR/metrics.csv (one row per run), DIR/fig-*.png and DIR/report.md.
An interrupted study (Ctrl-C) keeps the runs already written and still writes the report for them.
)";

std::vector<std::string> split(const std::string &s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty())
      out.push_back(item);
  return out;
}

double toNumber(const std::string &option, const std::string &value, bool positive)
{
  char *end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !std::isfinite(x) || (positive && x <= 0.))
    throw vpException(vpException::badValue, "%s expects a %snumber, got '%s'", option.c_str(),
                      positive ? "positive " : "", value.c_str());
  return x;
}

template <typename T>
std::vector<T> parseList(const std::string &option, const std::string &value,
                         const std::vector<std::pair<std::string, T>> &names)
{
  std::vector<T> out;
  for (const std::string &item : split(value)) {
    bool found = false;
    for (const auto &n : names)
      if (n.first == item) {
        out.push_back(n.second);
        found = true;
      }
    if (!found) {
      std::string valid;
      for (const auto &n : names)
        valid += (valid.empty() ? "" : ", ") + n.first;
      throw vpException(vpException::badValue, "%s: unknown value '%s' (expected %s)", option.c_str(), item.c_str(),
                        valid.c_str());
    }
  }
  return out;
}
} // namespace

int main(int argc, char **argv)
{
  using namespace study;
  try {
    Options opt;
    opt.model_file = defaultModelFile(argv[0]);
    std::set<std::string> scenarios = {"fixed-L1", "fixed-L2", "fixed-ibvs", "tracking-L2", "real-L1", "real-L2"};
    std::vector<Controller> controllers = {Controller::FO, Controller::FOFF, Controller::SO};
    std::vector<Feature> features = {Feature::L1, Feature::L2, Feature::G1, Feature::G2, Feature::G3};
    std::vector<EDot> edots = {EDot::Lv, EDot::LvSd, EDot::Fd};
    std::vector<bool> noises = {false, true};
    // Noisy runs are repeated over 5 seeds so that a claim does not rest on one draw of the noise.
    std::vector<unsigned int> seeds = {1, 2, 3, 4, 5};
    double duration = -1.;
    bool list_only = false, video = false;

    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc)
          throw vpException(vpException::badValue, "option %s needs a value (see --help)", a.c_str());
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::cout << usage;
        return EXIT_SUCCESS;
      } else if (a == "--scenario") {
        const std::vector<std::string> v = parseList<std::string>(a, value(),
                                                                  {{"fixed-L1", "fixed-L1"},
                                                                   {"fixed-L2", "fixed-L2"},
                                                                   {"fixed-ibvs", "fixed-ibvs"},
                                                                   {"tracking-L2", "tracking-L2"},
                                                                   {"real-L1", "real-L1"},
                                                                   {"real-L2", "real-L2"}});
        scenarios = std::set<std::string>(v.begin(), v.end());
      } else if (a == "--controller")
        controllers = parseList<Controller>(
            a, value(), {{"FO", Controller::FO}, {"FOFF", Controller::FOFF}, {"SO", Controller::SO}});
      else if (a == "--feature")
        features = parseList<Feature>(
            a, value(),
            {{"L1", Feature::L1}, {"L2", Feature::L2}, {"G1", Feature::G1}, {"G2", Feature::G2}, {"G3", Feature::G3}});
      else if (a == "--edot")
        edots = parseList<EDot>(a, value(), {{"Lv", EDot::Lv}, {"Lv-sd", EDot::LvSd}, {"fd", EDot::Fd}});
      else if (a == "--noise")
        noises = parseList<bool>(a, value(), {{"0", false}, {"1", true}});
      else if (a == "--seeds") {
        const double n = toNumber(a, value(), true);
        seeds.clear();
        for (unsigned int s = 1; s <= static_cast<unsigned int>(n); ++s)
          seeds.push_back(s);
      } else if (a == "--seed")
        seeds = {static_cast<unsigned int>(toNumber(a, value(), true))};
      else if (a == "--duration")
        duration = toNumber(a, value(), true);
      else if (a == "--servo-rate")
        opt.servo_rate = toNumber(a, value(), true);
      else if (a == "--torque-rate")
        opt.torque_rate = toNumber(a, value(), true);
      else if (a == "--physics-rate")
        opt.physics_rate = toNumber(a, value(), true);
      else if (a == "--log-rate")
        opt.log_rate = toNumber(a, value(), true);
      else if (a == "--fd-dt")
        opt.fd_dt = toNumber(a, value(), true);
      else if (a == "--sigma-t")
        opt.sigma_t = toNumber(a, value(), false);
      else if (a == "--sigma-r")
        opt.sigma_r_deg = toNumber(a, value(), false);
      else if (a == "--sigma-px")
        opt.sigma_px = toNumber(a, value(), false);
      else if (a == "--exact-mapping")
        opt.noisy_mapping = false;
      else if (a == "--so-kp")
        opt.so_kp = toNumber(a, value(), true);
      else if (a == "--so-kd")
        opt.so_kd = toNumber(a, value(), true);
      else if (a == "--fo-kp")
        opt.fo_kp = toNumber(a, value(), true);
      else if (a == "--fo-mu")
        opt.fo_mu = toNumber(a, value(), true);
      else if (a == "--fo-gamma")
        opt.fo_gamma = toNumber(a, value(), true);
      else if (a == "--fo-form") {
        opt.fo_form = value();
        if (opt.fo_form != "paper" && opt.fo_form != "visp")
          throw vpException(vpException::badValue, "--fo-form: unknown value '%s' (expected paper or visp)",
                            opt.fo_form.c_str());
      } else if (a == "--ik-candidates") {
        const double n = toNumber(a, value(), true);
        if (n != std::floor(n) || n > 1000)
          throw vpException(vpException::badValue, "--ik-candidates expects an integer in [1, 1000], got '%s'",
                            argv[i]);
        opt.ik_candidates = static_cast<unsigned int>(n);
      } else if (a == "--null-damping")
        opt.null_damping = toNumber(a, value(), false);
      else if (a == "--null-manipulability")
        opt.null_manipulability = toNumber(a, value(), false);
      else if (a == "--null-centring")
        opt.null_centring = toNumber(a, value(), false);
      else if (a == "--limits-aware")
        opt.limits_aware = true;
      else if (a == "--real-so-kp")
        opt.real_so_kp = toNumber(a, value(), true);
      else if (a == "--real-so-kd")
        opt.real_so_kd = toNumber(a, value(), false);
      else if (a == "--real-fo-kp")
        opt.real_fo_kp = toNumber(a, value(), true);
      else if (a == "--occlusion")
        opt.occlusion_start = toNumber(a, value(), false);
      else if (a == "--occlusion-duration")
        opt.occlusion_duration = toNumber(a, value(), true);
      else if (a == "--free-camera")
        opt.real_free_camera = true;
      else if (a == "--velocity-limits") {
        opt.velocity_limits = value();
        if (opt.velocity_limits != "nominal" && opt.velocity_limits != "hard" && opt.velocity_limits != "none")
          throw vpException(vpException::badValue,
                            "--velocity-limits: unknown value '%s' (expected nominal, hard or "
                            "none)",
                            opt.velocity_limits.c_str());
      } else if (a == "--model")
        opt.model_file = value();
      else if (a == "--controller-model")
        opt.controller_model_file = value();
      else if (a == "--mass-scale")
        opt.mass_scale = toNumber(a, value(), true);
      else if (a == "--friction-scale")
        opt.friction_scale = toNumber(a, value(), false);
      else if (a == "--out")
        opt.out_dir = value();
      else if (a == "--no-plots")
        opt.plots = false;
      else if (a == "--video") {
        checkVideoSupport();
        video = true;
      } else if (a == "--quiet")
        opt.quiet = true;
      else if (a == "--list")
        list_only = true;
      else
        throw vpException(vpException::badValue, "unknown option '%s' (see --help)", a.c_str());
    }
    for (const std::pair<const char *, double> &g : {std::make_pair("--null-damping", opt.null_damping),
                                                       std::make_pair("--null-manipulability", opt.null_manipulability),
                                                       std::make_pair("--null-centring", opt.null_centring)})
      if (g.second < 0.)
        throw vpException(vpException::badValue, "%s must be >= 0, got %g", g.first, g.second);
    if (opt.fo_mu < 0.)
      throw vpException(vpException::badValue, "--fo-mu must be >= 0");
    if (!vpIoTools::checkFilename(opt.model_file))
      throw vpException(vpException::ioError, "the robot model '%s' does not exist", opt.model_file.c_str());

    const std::vector<RunSpec> runs = planRuns(scenarios, controllers, features, edots, noises, seeds, duration);
    if (runs.empty())
      throw vpException(vpException::badValue, "the selection leaves no run to make (see --help for valid pairs)");
    if (list_only) {
      for (const RunSpec &r : runs)
        std::cout << r.id() << "\n";
      return EXIT_SUCCESS;
    }

    vpIoTools::makeDirectory(opt.out_dir);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const bool tty = isatty(STDOUT_FILENO) && !opt.quiet;

    MetricsFile metrics(opt.out_dir + "/metrics.csv");
    std::vector<RunResult> done;
    for (size_t i = 0; i < runs.size() && !stop_requested; ++i) {
      const RunSpec &r = runs[i];
      if (!opt.quiet)
        std::cout << "[" << std::setw(2) << i + 1 << "/" << runs.size() << "] " << r.id() << std::flush;
      auto progress = [&](double f) {
        if (tty)
          std::cout << "\r[" << std::setw(2) << i + 1 << "/" << runs.size() << "] " << r.id() << "  " << std::setw(3)
                    << static_cast<int>(100 * f) << " %" << std::flush;
      };
      const RunResult res = runOne(r, opt, stop_requested, progress);
      if (stop_requested)
        break;
      metrics.append(res);
      done.push_back(res);
      if (!opt.quiet) {
        std::cout << (tty ? "\r" : "  ") << "[" << std::setw(2) << i + 1 << "/" << runs.size() << "] " << r.id()
                  << "  t_conv " << (res.metrics.t_conv >= 0 ? std::to_string(res.metrics.t_conv) + " s" : "-")
                  << ", final " << res.metrics.err_t_final * 1000 << " mm / " << res.metrics.err_r_final << " deg"
                  << (res.metrics.ok ? "" : "  [not ok: " + res.metrics.note + "]") << std::endl;
      }
      if (video)
        writeRunVideo(r, opt, stop_requested);
    }
    if (stop_requested)
      std::cout << "\ninterrupted: " << done.size() << " of " << runs.size() << " runs kept" << std::endl;
    if (opt.plots)
      writeFigures(done, opt);
    writeReport(done, opt);
    if (!opt.quiet)
      std::cout << "wrote " << opt.out_dir << "/metrics.csv and " << opt.out_dir << "/report.md" << std::endl;
    return stop_requested ? 130 : EXIT_SUCCESS;
  } catch (const vpException &e) {
    std::cerr << "sovs-experiments: " << e.getMessage() << std::endl;
    return EXIT_FAILURE;
  }
}
