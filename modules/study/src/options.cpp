// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/options.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <initializer_list>
#include <iomanip>
#include <sstream>
#include <thread>
#include <utility>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include <visp3/study/optionValues.h>

namespace sovs::study
{
namespace
{
using sovs_apps::aboveZero;
using sovs_apps::Bounds;
using sovs_apps::closed;
using sovs_apps::parseInteger;
using sovs_apps::parseNumber;

// One option of the table: its line in --help and what its value does ("" metavar: a flag, no value).
struct Option {
  std::string name, metavar, help;
  std::function<void(CommandLine &, const std::string &)> apply;
  double Options::*field = nullptr; //!< the number the option sets, which --sweep can vary
};

struct Section {
  std::string title;
  std::vector<Option> options;
};

template <typename T> using Names = std::vector<std::pair<std::string, T>>;

//! The values of an enum of study.h by their name().
template <typename T> Names<T> namesOf(std::initializer_list<T> values)
{
  Names<T> names;
  for (T v : values)
    names.emplace_back(name(v), v);
  return names;
}

template <typename T> std::string join(const Names<T> &names)
{
  std::string s;
  for (const auto &n : names)
    s += (s.empty() ? "" : ", ") + n.first;
  return s;
}

// A comma-separated list of names; an empty or repeated item is skipped (a repeated run would overwrite its own time
// series), an unknown one is refused.
template <typename T>
std::vector<T> parseList(const std::string &option, const std::string &value, const Names<T> &names)
{
  std::vector<T> out;
  std::stringstream ss(value);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty())
      continue;
    bool found = false;
    for (const auto &n : names)
      if (n.first == item) {
        if (std::find(out.begin(), out.end(), n.second) == out.end())
          out.push_back(n.second);
        found = true;
      }
    if (!found)
      throw vpException(vpException::badValue, "%s: unknown value '%s' (expected %s)", option.c_str(), item.c_str(),
                        join(names).c_str());
  }
  return out;
}

// The factories of the table's lines.
Option number(const char *name, const char *metavar, const char *help, Bounds b, double Options::*field)
{
  return {name, metavar, std::string(help) + "; " + b.text(metavar),
          [=](CommandLine &c, const std::string &v) { c.options.*field = parseNumber(name, v, metavar, b); }, field};
}

Option number(const char *name, const char *metavar, const char *help, Bounds b, double CommandLine::*field)
{
  return {name, metavar, std::string(help) + "; " + b.text(metavar),
          [=](CommandLine &c, const std::string &v) { c.*field = parseNumber(name, v, metavar, b); }};
}

Option flag(const char *name, const char *help, bool Options::*field, bool value)
{
  return {name, "", help, [=](CommandLine &c, const std::string &) { c.options.*field = value; }};
}

Option flag(const char *name, const char *help, bool CommandLine::*field)
{
  return {name, "", help, [=](CommandLine &c, const std::string &) { c.*field = true; }};
}

template <typename T>
Option list(const char *name, const char *help, const Names<T> &names, std::vector<T> CommandLine::*field)
{
  return {name, "LIST", join(names) + help,
          [=](CommandLine &c, const std::string &v) { c.*field = parseList(name, v, names); }};
}

// The option o that also records that it was given.
Option given(Option o, bool CommandLine::*flag)
{
  const std::function<void(CommandLine &, const std::string &)> apply = o.apply;
  o.apply = [=](CommandLine &c, const std::string &v) {
    apply(c, v);
    c.*flag = true;
  };
  return o;
}

// A value among names, kept as given.
Option choice(const char *name, const char *metavar, const char *help, const std::vector<std::string> &names,
              std::string Options::*field)
{
  Names<std::string> table;
  for (const std::string &n : names)
    table.push_back({n, n});
  return {name, metavar, help, [=](CommandLine &c, const std::string &v) {
            for (const auto &n : table)
              if (n.first == v) {
                c.options.*field = v;
                return;
              }
            throw vpException(vpException::badValue, "%s: unknown value '%s' (expected %s)", name, v.c_str(),
                              join(table).c_str());
          }};
}

Option path(const char *name, const char *metavar, const char *help, std::string Options::*field)
{
  return {name, metavar, help, [=](CommandLine &c, const std::string &v) {
            if (v.empty())
              throw vpException(vpException::badValue, "%s expects a path, got ''", name);
            c.options.*field = v;
          }};
}

const Names<std::string> scenario_names = {{"fixed-L1", "fixed-L1"},       {"fixed-L2", "fixed-L2"},
                                           {"fixed-ibvs", "fixed-ibvs"},   {"tracking-L2", "tracking-L2"},
                                           {"tracking-L1", "tracking-L1"}, {"real-L1", "real-L1"},
                                           {"real-L2", "real-L2"},         {"large-rotation", "large-rotation"}};

const Option *find(const std::string &name);

// --shard K/N, 1 <= K <= N <= 10000.
void parseShard(CommandLine &c, const std::string &v)
{
  const size_t slash = v.find('/');
  if (slash == std::string::npos)
    throw vpException(vpException::badValue, "--shard expects K/N (the K-th of N shards), got '%s'", v.c_str());
  const unsigned long n = parseInteger("--shard N", v.substr(slash + 1), 1, 10000);
  c.shard_index = static_cast<unsigned int>(parseInteger("--shard K", v.substr(0, slash), 1, n));
  c.shard_count = static_cast<unsigned int>(n);
}

// Each value of a sweep is a whole set of runs, and its options are kept for each.
const size_t max_sweep_values = 1000;

// A swept value as the run ids and the metrics column show it: 10 significant digits, or as many more as it takes
// to read back the very number (two values never share an id, and the id names the value the runs use).
std::string sweepText(double x)
{
  for (int digits = 10;; ++digits) {
    std::ostringstream text;
    text << std::setprecision(digits) << x;
    if (digits >= 17 || std::strtod(text.str().c_str(), nullptr) == x)
      return text.str();
  }
}

// --sweep NAME=LIST: NAME a numeric option of the table, each value within that option's bounds; a value repeated
// (the same number) makes one set of runs.
void parseSweep(CommandLine &c, const std::string &v)
{
  const size_t eq = v.find('=');
  if (eq == std::string::npos)
    throw vpException(vpException::badValue, "--sweep expects NAME=LIST (e.g. so-kp=4,8,11.56,16), got '%s'",
                      v.c_str());
  const std::string name = v.substr(0, eq);
  const Option *o = find("--" + name);
  if (o == nullptr || o->field == nullptr) {
    std::string names;
    for (const std::string &candidate : sweepableOptions())
      names += (names.empty() ? "" : ", ") + candidate;
    throw vpException(vpException::badValue, "--sweep: '%s' is not a numeric option (expected one of %s)", name.c_str(),
                      names.c_str());
  }
  Sweep sweep;
  sweep.name = name;
  std::vector<double> numbers;
  std::stringstream ss(v.substr(eq + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty())
      continue;
    CommandLine scratch;
    o->apply(scratch, item); // the option's own bounds and message
    const double x = scratch.options.*(o->field);
    if (std::find(numbers.begin(), numbers.end(), x) != numbers.end())
      continue;
    if (numbers.size() == max_sweep_values)
      throw vpException(vpException::badValue, "--sweep %s: more than %zu values in '%.80s...'", name.c_str(),
                        max_sweep_values, v.c_str());
    numbers.push_back(x);
    sweep.values.push_back(sweepText(x));
  }
  if (sweep.values.empty())
    throw vpException(vpException::badValue, "--sweep %s: no value in '%s'", name.c_str(), v.c_str());
  c.sweep = sweep;
}

// Every option, in the order of --help. Adding one is a line here (and its field in Options or CommandLine).
const std::vector<Section> &table()
{
  static const std::vector<Section> sections = {
      {"Selection (each list is comma-separated; by default the whole study runs):",
       {{"--scenario", "LIST", join(scenario_names),
         [](CommandLine &c, const std::string &v) {
           const std::vector<std::string> s = parseList("--scenario", v, scenario_names);
           c.scenarios = std::set<std::string>(s.begin(), s.end());
         }},
        given(list("--controller", " (large-rotation: FO and SO unless given)",
                   namesOf({Controller::FO, Controller::FOFF, Controller::SO}), &CommandLine::controllers),
              &CommandLine::controllers_given),
        given(list("--feature",
                   " (the scenario fixes L1/L2; T1/T2, theta u instead of the\n"
                   "quaternion, beside them in section III when listed; fixed-ibvs uses G1, G2, G3; large-rotation L1\n"
                   "and T1 unless given)",
                   namesOf({Feature::L1, Feature::L2, Feature::G1, Feature::G2, Feature::G3, Feature::T1, Feature::T2}),
                   &CommandLine::features),
              &CommandLine::features_given),
        list("--edot",
             " (SO only), each where it applies: Lv all but tracking-L1,\n"
             "Lv-sd tracking-L2, fd tracking-L2 and real-*, motion tracking-*, observer all but fixed-ibvs and\n"
             "large-rotation",
             namesOf({EDot::Lv, EDot::LvSd, EDot::Fd, EDot::Motion, EDot::Observer}), &CommandLine::edots),
        list("--noise", "", Names<bool>{{"0", false}, {"1", true}}, &CommandLine::noises),
        {"--seeds", "N",
         "seeds 1..N for the noisy runs (default 5; noise-free runs do not depend on it); integer 1 <= N <= 1000",
         [](CommandLine &c, const std::string &v) {
           const unsigned long n = parseInteger("--seeds", v, 1, 1000);
           c.seeds.clear();
           for (unsigned int s = 1; s <= n; ++s)
             c.seeds.push_back(s);
         }},
        {"--seed", "S", "a single seed S; integer 1 <= S <= 4294967295",
         [](CommandLine &c, const std::string &v) {
           c.seeds = {static_cast<unsigned int>(parseInteger("--seed", v, 1, 4294967295ul))};
         }},
        number("--duration", "T", "run length in s (default 10 for section III, 15 for section IV)", closed(0.1, 600.),
               &CommandLine::duration)}},
      {"Rates (Hz); the physics rate must be an integer multiple of the torque rate, the torque rate of the servo and\n"
       "log rates:",
       {number("--servo-rate", "R", "measurement and visual law (default 20)", closed(1., 1e5), &Options::servo_rate),
        number("--torque-rate", "R", "joint mapping and computed torque (default 1000)", closed(1., 1e5),
               &Options::torque_rate),
        number("--physics-rate", "R", "MuJoCo time step (default 1000), above the plant's 100 1/s velocity-loop gain",
               Bounds{100., 1e5, true}, &Options::physics_rate),
        number("--log-rate", "R", "rows of the per-run CSV (default 100); must divide the torque rate", aboveZero(1e5),
               &Options::log_rate),
        number("--fd-dt", "T", "finite-difference step of e-dot in s (default the servo period)", aboveZero(1.),
               &Options::fd_dt)}},
      {"Noise (section III); the noisy pose also enters the adjoint of the joint mapping (21)-(23), as in the paper:",
       {number("--sigma-t", "M", "position noise per axis in m (default 0.005)", closed(0., 0.1), &Options::sigma_t),
        number("--sigma-r", "DEG", "orientation noise per axis in deg (default 0.5)", closed(0., 10.),
               &Options::sigma_r_deg),
        number("--sigma-px", "PX", "image-point noise in px, IBVS (default 2)", closed(0., 50.), &Options::sigma_px),
        flag("--exact-mapping", "the joint mapping uses the encoders' kinematics, not the noisy pose",
             &Options::noisy_mapping, false),
        flag("--pose-filter",
             "a pose filter (vpPoseFilter) in front of every PBVS controller, the mapping's adjoint included\n"
             "(--edot observer always has one)",
             &Options::pose_filter, true)}},
      {"Gains (the paper's by default):",
       {number("--so-kp", "K", "SO proportional gain in 1/s^2 (default 11.56)", aboveZero(1e4), &Options::so_kp),
        number("--so-kd", "K", "SO derivative gain in 1/s (default 6.8)", aboveZero(1e3), &Options::so_kd),
        number("--fo-kp", "K", "FO gain lambda in 1/s (default 2.35)", aboveZero(100.), &Options::fo_kp),
        number("--fo-mu", "MU", "the mu of (26) in 1/s (default 2.35)", closed(0., 100.), &Options::fo_mu),
        number("--fo-gamma", "G", "the gamma of (27)-(28) in 1/s (default 8)", aboveZero(1e3), &Options::fo_gamma),
        choice("--fo-form", "F",
               "paper|visp: (26) as the paper writes it, e(0) through the current L^+ (default), or ViSP's\n"
               "vpServo::computeControlLaw(t), e(0) through the initial L^+",
               {"paper", "visp"}, &Options::fo_form)}},
      {"Model:",
       {path("--robot", "ARM",
             "gen3|ur5e|panda|FILE: the plant, an arm of the data folder or an MJCF file (default gen3)",
             &Options::robot),
        path("--camera-site", "NAME", "the model's site of the camera optical frame (default the file's own)",
             &Options::camera_site),
        path("--model", "FILE", "plant MJCF (default the built-in Gen3)", &Options::model_file),
        path("--controller-model", "FILE", "MJCF of the controller's model (default the plant's)",
             &Options::controller_model_file),
        number("--mass-scale", "S", "controller model mass / plant mass (default 1)", closed(0.1, 10.),
               &Options::mass_scale),
        number("--friction-scale", "S", "controller model friction / plant friction (default 1)", closed(0., 10.),
               &Options::friction_scale),
        choice("--velocity-limits", "L",
               "nominal|hard|none: the plant's joint speed limits: the model file's nominal set, its hard set\n"
               "(the default when the file has one, else the nominal set), or none; the arm's .md gives the figures",
               {"nominal", "hard", "none"}, &Options::velocity_limits),
        flag("--limits-aware",
             "the joint mapping scales the commanded acceleration so that the next joint speeds and torques stay\n"
             "within the plant's limits (off by default)",
             &Options::limits_aware, true),
        choice("--limits-mode", "M",
               "none|scale|qp: how the joint mapping keeps the arm's limits: not at all (default),\n"
               "by scaling the acceleration (scale, the same as --limits-aware), or by a QP at the torque\n"
               "rate with the torque, speed and range limits (and the acceleration and torque-rate\n"
               "limits where the arm's file has them) and, in section IV and the IBVS runs, the marker\n"
               "kept in the image (qp); writes DIR/constraints.csv and the report's comparison",
               {"none", "scale", "qp"}, &Options::limits_mode),
        number("--visibility-margin", "PX",
               "margin in px that the QP keeps between each marker corner and the image border\n"
               "(default 20); given, the section III PBVS runs get the visibility rows too",
               closed(0., 300.), &Options::visibility_margin)}},
      {"Posture and redundancy of the arm:",
       {{"--ik-candidates", "N",
         "the initial posture is the best conditioned of N inverse-kinematics solutions (default 20); integer\n"
         "1 <= N <= 1000",
         [](CommandLine &c, const std::string &v) {
           c.options.ik_candidates = static_cast<unsigned int>(parseInteger("--ik-candidates", v, 1, 1000));
         }},
        number("--null-damping", "K", "damping of the self-motion in 1/s (default 10)", closed(0., 1e3),
               &Options::null_damping),
        number("--null-manipulability", "K", "gain of the manipulability gradient in 1/s^2 (default 1)",
               closed(0., 1e3), &Options::null_manipulability),
        number("--null-centring", "K", "gain of the joint centring in 1/s^2 (default 1)", closed(0., 1e3),
               &Options::null_centring)}},
      {"Section IV (vision in the loop):",
       {number("--real-fo-kp", "K", "FO gain in 1/s (default 0.4)", aboveZero(100.), &Options::real_fo_kp),
        number("--real-so-kp", "K", "SO kp in 1/s^2 (default the paper's per run: 6, 4.5, 5)", aboveZero(1e4),
               &Options::real_so_kp),
        number("--real-so-kd", "K", "SO kd in 1/s (default 2 sqrt(kp); the paper prints 0.5)", closed(0., 1e3),
               &Options::real_so_kd),
        number("--occlusion", "T", "hide the marker from T s (default never); T below the run length", closed(0., 600.),
               &Options::occlusion_start),
        number("--occlusion-duration", "T", "in s (default 1)", aboveZero(600.), &Options::occlusion_duration),
        flag("--free-camera", "vpSimulatorCamera instead of the Gen3", &Options::real_free_camera, true)}},
      {"Output:",
       {path("--out", "DIR", "output folder (default ./results)", &Options::out_dir),
        flag("--no-plots", "skip the gnuplot figures", &Options::plots, false),
        flag("--video", "also write DIR/<run>.mp4, a video of each run (sovs-video makes them for runs on disk)",
             &CommandLine::video),
        flag("--quiet", "no progress display", &Options::quiet, true),
        flag("--list", "print the runs that would be made, and exit", &CommandLine::list),
        flag("--help", "this text", &CommandLine::help)}},
      {"Scaling (the outputs do not depend on --jobs; see doc/scaling.md):",
       {{"--jobs", "N",
         "runs made at once, each on its own thread (default the number of cores); integer\n"
         "1 <= N <= 1024",
         [](CommandLine &c, const std::string &v) {
           c.jobs = static_cast<unsigned int>(parseInteger("--jobs", v, 1, 1024));
         }},
        {"--shard", "K/N",
         "make only the K-th of N shards of the selected runs, the runs i (from 0, in the\n"
         "order of --list) with i mod N = K - 1, into --out; integers 1 <= K <= N <= 10000",
         parseShard},
        {"--merge", "DIR...",
         "write metrics.csv, the time series, report.md and the figures into --out from the\n"
         "folders of the N shards of one study (every shard once, each complete); makes no run",
         [](CommandLine &c, const std::string &v) { c.merge_dirs.push_back(v); }},
        {"--sweep", "NAME=LIST",
         "repeat the selected runs for each value of the numeric option --NAME (e.g.\n"
         "so-kp=4,8,11.56,16), each within that option's bounds, at most 1000 values; the value\n"
         "is appended to the run ids and is the first column of metrics.csv; --NAME itself is\n"
         "then not given",
         parseSweep}}},
  };
  return sections;
}

const Option *find(const std::string &name)
{
  for (const Section &s : table())
    for (const Option &o : s.options)
      if (o.name == name)
        return &o;
  return nullptr;
}

// n = fast / slow must be an integer: each slow step is n fast steps.
void checkDivides(const char *slow_name, double slow, const char *fast_name, double fast)
{
  const double n = fast / slow;
  if (n < 1. || std::fabs(n - std::round(n)) > 1e-9 * n)
    throw vpException(vpException::badValue, "%s %g Hz must be an integer multiple of %s %g Hz", fast_name, fast,
                      slow_name, slow);
}

void checkFile(const char *what, const std::string &file)
{
  if (!file.empty() && !vpIoTools::checkFilename(file))
    throw vpException(vpException::ioError, "%s '%s' does not exist", what, file.c_str());
}

// --robot or --model names the plant, and its camera site is --camera-site or the one its description finds; with
// none of the three, the default Gen3 keeps vpArmDescription::gen3()'s names without reading its file.
void resolveArm(Options &o, bool model_given, bool site_given, bool limits_given)
{
  if (o.robot.empty() && !model_given && !site_given)
    return;
  if (!o.robot.empty() && model_given)
    throw vpException(vpException::badValue, "--robot and --model both name the plant: give one of them");
  if (o.robot.empty())
    checkFile("the robot model", o.model_file);
  const std::string site = site_given ? o.camera_site : "";
  const vpArmDescription arm = o.robot.empty() ? vpArmDescription::fromFile(o.model_file, site)
                                               : vpArmDescription::fromRobotOption(o.robot, site);
  // Unless asked for, the hard set falls back to the nominal one, then to none, each recorded as a default taken.
  if (o.velocity_limits == "hard" && !limits_given && arm.hard_speed_limits.size() == 0)
    o.velocity_limits = arm.nominal_speed_limits.size() > 0 ? "nominal" : "none";
  if (o.velocity_limits == "hard")
    arm.velocityLimits(o.velocity_limits); // the file may have no hard set: said before any run starts
  o.model_file = arm.model_file;
  o.camera_site = arm.camera_site;
  o.arm_name = arm.display_name;
  o.arm_joints = arm.nq();
  o.arm_record = {"model file " + arm.model_file};
  for (const std::string &d : arm.defaults_taken)
    o.arm_record.push_back("default taken: " + d);
  o.scene_placement.assign(arm.scene_placement.data, arm.scene_placement.data + arm.scene_placement.size());
  o.scene_placement_section_iii.assign(arm.scene_placement_section_iii.data,
                                       arm.scene_placement_section_iii.data + arm.scene_placement_section_iii.size());
  o.posture_range_margin = arm.posture_range_margin;
  // The placement of the scenes in the arm's workspace, as the report states the plant.
  auto placement = [](const vpColVector &p) {
    std::ostringstream s;
    s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ") m, (" << p[3] << ", " << p[4] << ", " << p[5] << ") deg";
    return s.str();
  };
  o.arm_record.push_back("scenes placed by " + placement(arm.scene_placement) + ", those of Table I by " +
                         placement(arm.scene_placement_section_iii));
}

// What involves several options, once they are all read.
void checkTogether(CommandLine &c)
{
  Options &o = c.options;
  checkDivides("--servo-rate", o.servo_rate, "--torque-rate", o.torque_rate);
  checkDivides("--torque-rate", o.torque_rate, "--physics-rate", o.physics_rate);
  checkDivides("--log-rate", o.log_rate, "--torque-rate", o.torque_rate);
  if (o.fd_dt < 0.)
    o.fd_dt = 1. / o.servo_rate;
  const double vision_duration = c.duration > 0. ? c.duration : 15.;
  if (c.duration > 0. && c.duration < 1. / o.servo_rate)
    throw vpException(vpException::badValue, "--duration %g s is shorter than one servo period (%g s)", c.duration,
                      1. / o.servo_rate);
  if (o.occlusion_start >= vision_duration)
    throw vpException(vpException::badValue, "--occlusion %g s starts after the end of the section IV runs (%g s)",
                      o.occlusion_start, vision_duration);
  checkFile("the robot model", o.model_file);
  checkFile("the controller's model", o.controller_model_file);
}

std::string wrap(const std::string &help, size_t indent)
{
  std::string out;
  for (char ch : help)
    out += ch == '\n' ? "\n" + std::string(indent, ' ') : std::string(1, ch);
  return out;
}
} // namespace

CommandLine parseCommandLine(int argc, const char *const argv[], const std::string &default_model)
{
  CommandLine c;
  c.options.model_file = default_model;
  c.options.fd_dt = -1.; // the servo period unless given
  const unsigned int cores = std::thread::hardware_concurrency();
  c.jobs = cores > 0 ? cores : 1;
  const std::set<std::string> not_of_the_study = {"--out",      "--jobs",  "--shard", "--merge", "--quiet",
                                                  "--no-plots", "--video", "--list",  "--help"};
  std::set<std::string> given;
  for (int i = 1; i < argc; ++i) {
    const std::string name = argv[i];
    const Option *o = find(name);
    if (o == nullptr)
      throw vpException(vpException::badValue, "unknown option '%s' (see --help)", name.c_str());
    // A second value would replace the first without a word; --merge adds folders.
    if (!given.insert(name).second && name != "--merge")
      throw vpException(vpException::badValue, "option %s is given twice: give it once", name.c_str());
    const bool recorded = !not_of_the_study.count(name);
    if (recorded)
      c.study_args.push_back(name);
    if (o->metavar.empty()) {
      o->apply(c, "");
      continue;
    }
    if (i + 1 >= argc)
      throw vpException(vpException::badValue, "option %s needs a value (see --help)", name.c_str());
    // DIR...: every argument up to the next option.
    const bool many = o->metavar.size() > 3 && o->metavar.compare(o->metavar.size() - 3, 3, "...") == 0;
    do {
      if (recorded)
        c.study_args.push_back(argv[i + 1]);
      o->apply(c, argv[++i]);
    } while (many && i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0);
  }
  if (given.count("--seed") && given.count("--seeds"))
    throw vpException(vpException::badValue, "--seed and --seeds both choose the seeds: give one of them");
  if (!c.sweep.name.empty() && given.count("--" + c.sweep.name))
    throw vpException(vpException::badValue,
                      "--%s and --sweep %s=...: the sweep sets --%s for each run; give its values in the sweep only",
                      c.sweep.name.c_str(), c.sweep.name.c_str(), c.sweep.name.c_str());
  // --limits-aware is the name of --limits-mode scale.
  if (given.count("--limits-aware")) {
    if (given.count("--limits-mode") && c.options.limits_mode != "scale")
      throw vpException(vpException::badValue,
                        "--limits-aware (the mode scale) and --limits-mode %s contradict each other: give one of them",
                        c.options.limits_mode.c_str());
    c.options.limits_mode = "scale";
  }
  c.options.limits_aware = c.options.limits_mode == "scale";
  c.options.limits_mode_given = given.count("--limits-mode") > 0 || given.count("--limits-aware") > 0;
  c.options.visibility_margin_given = given.count("--visibility-margin") > 0 || c.sweep.name == "visibility-margin";
  if (c.options.visibility_margin_given && c.options.limits_mode != "qp")
    throw vpException(vpException::badValue,
                      "--visibility-margin acts through the QP of --limits-mode qp, and the limits mode is %s: give "
                      "--limits-mode qp with it",
                      c.options.limits_mode.c_str());
  if (!c.help) {
    resolveArm(c.options, given.count("--model") > 0, given.count("--camera-site") > 0,
               given.count("--velocity-limits") > 0);
    // Each value of a sweep with the options it goes with, checked together like the command line's own.
    const CommandLine unchecked = c;
    checkTogether(c);
    const Option *swept = c.sweep.name.empty() ? nullptr : find("--" + c.sweep.name);
    for (const std::string &value : c.sweep.values) {
      CommandLine variant = unchecked;
      swept->apply(variant, value);
      checkTogether(variant);
      c.sweep.options.push_back(variant.options);
    }
  }
  return c;
}

std::vector<std::string> sweepableOptions()
{
  std::vector<std::string> names;
  for (const Section &s : table())
    for (const Option &o : s.options)
      if (o.field != nullptr)
        names.push_back(o.name.substr(2));
  return names;
}

std::string usage()
{
  std::ostringstream s;
  s << "sovs-experiments: the simulation study of Ribeiro et al., \"Second-Order Position-Based Visual\n"
       "Servoing of a Robot Manipulator\", on a simulated Kinova Gen3 (MuJoCo) under computed torque.\n\n"
       "Usage: sovs-experiments [options]\n";
  const size_t column = 26;
  for (const Section &section : table()) {
    s << "\n" << section.title << "\n";
    for (const Option &o : section.options) {
      const std::string left = "  " + o.name + (o.metavar.empty() ? "" : " " + o.metavar);
      s << std::left << std::setw(static_cast<int>(column)) << left << (left.size() >= column ? " " : "")
        << wrap(o.help, column) << "\n";
    }
  }
  s << "\nWrites DIR/<run>.csv (time series), DIR/metrics.csv (one row per run), DIR/fig-*.png and DIR/report.md.\n"
       "Each time series is written as <run>.csv.part and renamed when its run is complete. An interrupted study\n"
       "(Ctrl-C, SIGTERM) keeps the runs already made and writes the report for them, naming the missing runs.\n"
       "Before it writes, a study (or --merge) removes from DIR the files an earlier study left there under the\n"
       "names it writes: metrics.csv, constraints.csv, report.md, shard.txt, shard-metrics.txt,\n"
       "fig<N>-<name>.png/.gp/.log and the files named after a run id (<run>.csv, .csv.part, .mp4,\n"
       ".mp4.ffmpeg.log); nothing else in DIR is touched (the folders limits-none and limits-qp are cleared\n"
       "the same way when a limits mode makes runs there).\n"
       "A shard also writes DIR/shard.txt, which --merge reads: the shard, the study's arguments and settings, and\n"
       "the size and hash of every file the shard wrote with each run's metrics. --merge refuses, naming the file,\n"
       "a shard whose files do not match it, a link or a file that is not regular, shards of different studies,\n"
       "a shard given twice or missing, and a metric no run can have. Each option is given once; a swept option\n"
       "is not also given on its own.\n";
  return s.str();
}
} // namespace sovs::study
