// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/merge.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include <visp3/study/constraints.h>
#include <visp3/study/manifest.h>
#include <visp3/study/output.h>
#include <visp3/study/sweep.h>

namespace sovs::study
{
namespace
{
struct Shard {
  std::string dir, canonical;
  ShardManifest m;
  std::string header;                        // the first line of its metrics.csv
  std::vector<std::string> rows;             // the others
  std::string constraints_header;            // the first line of its constraints.csv, with m.has_constraints
  std::vector<std::string> constraints_rows; // the others
};

std::string describe(const Shard &s)
{
  std::ostringstream t;
  t << "shard " << s.m.index << "/" << s.m.count << " ('" << s.dir << "')";
  return t.str();
}

std::string manifestPath(const Shard &s)
{
  return s.dir + "/" + manifest_name;
}

// The lines of the table \e csv, whose bytes must be those \e manifest records: its header and its rows.
void readTable(const std::string &csv, const FileDigest &recorded, const std::string &manifest, std::string &header,
               std::vector<std::string> &rows)
{
  const std::string text = readRegularFile(csv, recorded.size);
  FileDigest d;
  d.size = text.size();
  d.hash = fnv1a64(text.data(), text.size());
  if (!(d == recorded))
    throw vpException(
        vpException::badValue,
        "--merge: '%s' does not match its size and hash in '%s' (it was changed after the shard was made)", csv.c_str(),
        manifest.c_str());
  if (text.empty() || text.back() != '\n')
    throw vpException(vpException::badValue, "--merge: '%s' does not end with a line break", csv.c_str());
  for (size_t pos = 0; pos < text.size();) {
    const size_t end = text.find('\n', pos);
    if (pos == 0)
      header = text.substr(0, end);
    else
      rows.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
}

Shard readShard(const std::string &dir)
{
  namespace fs = std::filesystem;
  Shard s;
  s.dir = dir;
  std::error_code ec;
  s.canonical = fs::weakly_canonical(fs::absolute(dir, ec), ec).string();
  const std::string path = manifestPath(s);
  if (!fs::exists(fs::symlink_status(path, ec)))
    throw vpException(vpException::badValue, "--merge: '%s' has no %s: it is not the folder of a --shard run",
                      dir.c_str(), manifest_name);
  s.m = parseManifest(readRegularFile(path, max_manifest_bytes), path);

  readTable(dir + "/metrics.csv", s.m.metrics_csv, path, s.header, s.rows);
  if (s.m.has_constraints)
    readTable(dir + "/constraints.csv", s.m.constraints_csv, path, s.constraints_header, s.constraints_rows);
  return s;
}

// The first place where two lists differ, for the message.
template <typename T, typename F> std::string firstDifference(const std::vector<T> &a, const std::vector<T> &b, F text)
{
  for (size_t k = 0; k < a.size() || k < b.size(); ++k) {
    const std::string x = k < a.size() ? text(a[k]) : "nothing", y = k < b.size() ? text(b[k]) : "nothing";
    if (x != y)
      return "'" + x + "' against '" + y + "'";
  }
  return "";
}

std::string settingText(const std::pair<std::string, std::string> &s)
{
  return s.first + " " + s.second;
}

void checkSameStudy(const Shard &a, const Shard &b)
{
  std::string what;
  if (a.m.count != b.m.count)
    what = "one of " + std::to_string(a.m.count) + " shards against one of " + std::to_string(b.m.count);
  else if (a.m.total != b.m.total)
    what = std::to_string(a.m.total) + " runs against " + std::to_string(b.m.total);
  else if (a.m.args != b.m.args)
    what = "arguments " + firstDifference(a.m.args, b.m.args, [](const std::string &x) { return x; });
  else if (a.m.settings != b.m.settings)
    what = "settings " + firstDifference(a.m.settings, b.m.settings, settingText);
  if (!what.empty())
    throw vpException(vpException::badValue, "--merge: %s and %s are shards of different studies: %s",
                      describe(a).c_str(), describe(b).c_str(), what.c_str());
}

// The study the shards record: their arguments parsed again, which must give their settings and hold only the
// study's options.
CommandLine recordedStudy(const Shard &s, const std::string &default_model)
{
  std::vector<const char *> argv = {"sovs-experiments"};
  for (const std::string &a : s.m.args)
    argv.push_back(a.c_str());
  CommandLine study;
  try {
    study = parseCommandLine(static_cast<int>(argv.size()), argv.data(), default_model);
  } catch (const vpException &e) {
    throw vpException(vpException::badValue, "--merge: the arguments recorded in '%s' are refused: %s",
                      manifestPath(s).c_str(), e.getMessage());
  }
  if (study.study_args != s.m.args || study.help)
    throw vpException(vpException::badValue,
                      "--merge: '%s' records arguments that do not define a study (%s): only the study's options "
                      "are recorded",
                      manifestPath(s).c_str(),
                      firstDifference(s.m.args, study.study_args, [](const std::string &x) { return x; }).c_str());
  const auto settings = studySettings(study, default_model);
  if (settings != s.m.settings)
    throw vpException(vpException::badValue,
                      "--merge: the settings of '%s' are not those its arguments give: %s (recorded against parsed)",
                      manifestPath(s).c_str(), firstDifference(s.m.settings, settings, settingText).c_str());
  return study;
}

// A metric of a run read back from a manifest must be one the run could have measured.
class MetricsCheck
{
public:
  MetricsCheck(const Metrics &m_, const std::string &where_) : m(m_), where(where_) {}

  // min <= x <= max; or x = -1, "not defined", with \e sentinel; non-finite only in a run that is not ok.
  void number(const char *field, double x, double min, double max, bool sentinel = false) const
  {
    if (sentinel && x == -1.)
      return;
    if (!std::isfinite(x)) {
      if (!m.ok)
        return;
      fail(field, x, "a run that is ok has finite metrics");
    }
    if (x < min || x > max) {
      std::ostringstream s;
      s << (sentinel ? "-1 or " : "") << min << " to " << max;
      fail(field, x, s.str());
    }
  }
  void count(const char *field, double n, double max) const { number(field, n, 0., max); }

private:
  [[noreturn]] void fail(const char *field, double x, const std::string &expected) const
  {
    std::ostringstream s;
    s << std::setprecision(17) << x;
    throw vpException(vpException::badValue, "--merge: %s: %s %s is impossible (expected %s)", where.c_str(), field,
                      s.str().c_str(), expected.c_str());
  }
  const Metrics &m;
  std::string where;
};

void checkMetrics(const Metrics &m, const RunSpec &spec, const Options &o, const std::string &where)
{
  const MetricsCheck c(m, where);
  const double big = DBL_MAX;
  c.number("t_conv", m.t_conv, 0., spec.duration * (1. + 1e-9) + 1e-9, true);
  for (const auto &f : {std::make_pair("err_t_final", m.err_t_final), std::make_pair("rms_err_t", m.rms_err_t),
                        std::make_pair("ss_err_t", m.ss_err_t), std::make_pair("tau_tv", m.tau_tv),
                        std::make_pair("tau_max", m.tau_max), std::make_pair("v_peak", m.v_peak),
                        std::make_pair("a_w_peak", m.a_w_peak), std::make_pair("dq_peak_ratio", m.dq_peak_ratio),
                        std::make_pair("tau_peak_ratio", m.tau_peak_ratio)})
    c.number(f.first, f.second, 0., big);
  c.number("err_r_final", m.err_r_final, 0., 180. + 1e-9);
  c.number("rms_err_r", m.rms_err_r, 0., 180. + 1e-9);
  c.number("path_ratio", m.path_ratio, 0., big, true);
  c.number("img_path_ratio", m.img_path_ratio, 0., big, true);
  c.number("min_margin_px", m.min_margin_px, -big, big);
  c.number("est_err_t", m.est_err_t, 0., big, true);
  c.number("est_err_r", m.est_err_r, 0., 180. + 1e-9, true);
  c.number("sigma_min_J", m.sigma_min_J, 0., big, true);
  c.count("lost_frames", m.lost_frames, std::round(spec.duration * o.servo_rate) + 1.);
  c.count("scaled_steps", static_cast<double>(m.scaled_steps), std::round(spec.duration * o.torque_rate) + 1.);
}

// The constraints.csv columns of a run read back from a manifest: step counts the run could have made (a torque step
// or, in a section IV run, a physics step each), margins that are numbers (infinite where no corner has an image).
void checkConstraintMetrics(const Metrics &m, const RunSpec &spec, const Options &o, const std::string &where)
{
  const MetricsCheck c(m, where);
  const double steps = std::round(spec.duration * std::max(o.torque_rate, o.physics_rate)) + 1.;
  c.count("active_steps", static_cast<double>(m.active_steps), steps);
  c.count("relaxed_steps", static_cast<double>(m.relaxed_steps), steps);
  c.count("fallback_steps", static_cast<double>(m.fallback_steps), steps);
  for (const auto &f : {std::make_pair("start_image_margin_px", m.start_image_margin_px),
                        std::make_pair("min_image_margin_px", m.min_image_margin_px),
                        std::make_pair("final_image_margin_px", m.final_image_margin_px)})
    if (std::isnan(f.second))
      throw vpException(vpException::badValue, "--merge: %s: %s nan is impossible (expected a number)", where.c_str(),
                        f.first);
}

// Copies a verified time series: the bytes are hashed as they are copied, and the copy kept only if they are those
// of the manifest.
void copySeries(const std::string &from, const std::string &to, const FileDigest &expected, const std::string &manifest)
{
  const std::string part = to + ".part";
  std::ofstream f(part, std::ios::binary | std::ios::trunc);
  checkWritten(f, part);
  FileDigest d;
  try {
    d = digestFile(from, expected.size, true, &f, part);
    f.close();
    checkWritten(f, part);
  } catch (...) {
    std::remove(part.c_str());
    throw;
  }
  if (!(d == expected)) {
    std::remove(part.c_str());
    throw vpException(vpException::badValue, "--merge: '%s' changed while merged: it no longer matches '%s'",
                      from.c_str(), manifest.c_str());
  }
  if (std::rename(part.c_str(), to.c_str()) != 0)
    throw vpException(vpException::ioError, "--merge: cannot rename '%s' to '%s'", part.c_str(), to.c_str());
}
// The table \e csv of shard \e s, read by readShard(), must start with \e expected and hold a row per recorded run.
void checkTable(const Shard &s, const std::string &csv, const std::string &header, const std::vector<std::string> &rows,
                const std::string &expected)
{
  if (header != expected)
    throw vpException(vpException::badValue, "--merge: '%s' starts '%s', expected the header '%s'", csv.c_str(),
                      header.substr(0, 200).c_str(), expected.c_str());
  if (rows.size() != s.m.runs.size())
    throw vpException(vpException::badValue, "--merge: '%s' has %zu rows, '%s' records %zu runs", csv.c_str(),
                      rows.size(), manifestPath(s).c_str(), s.m.runs.size());
}

void writeTable(const std::string &path, const std::string &header, const std::vector<std::string> &rows)
{
  std::ofstream f(path);
  f << header << "\n";
  for (const std::string &row : rows)
    f << row << "\n";
  f.close();
  checkWritten(f, path);
}
} // namespace

Plan shardOf(const Plan &plan, unsigned int index, unsigned int count)
{
  Plan part;
  for (size_t i = 0; i < plan.runs.size(); ++i)
    if (i % count == index - 1) {
      part.runs.push_back(plan.runs[i]);
      part.options.push_back(plan.options[i]);
    }
  return part;
}

void checkShardManifest(const CommandLine &cl, const std::string &default_model)
{
  ShardManifest m;
  m.args = cl.study_args;
  m.settings = studySettings(cl, default_model);
  manifestText(m);
}

void writeShardManifest(const CommandLine &cl, const std::string &default_model, size_t total,
                        const std::vector<RunResult> &done)
{
  const std::string &dir = cl.options.out_dir;
  ShardManifest m;
  m.index = cl.shard_index;
  m.count = cl.shard_count;
  m.total = total;
  m.args = cl.study_args;
  m.settings = studySettings(cl, default_model);
  m.metrics_csv = digestFile(dir + "/metrics.csv", UINT64_MAX, false);
  m.has_constraints = cl.options.limits_mode_given;
  if (m.has_constraints)
    m.constraints_csv = digestFile(dir + "/constraints.csv", UINT64_MAX, false);
  for (const RunResult &r : done) {
    ShardRun run;
    run.file = r.csv;
    run.digest = digestFile(dir + "/" + r.csv, UINT64_MAX, false);
    run.metrics = r.metrics;
    m.runs.push_back(run);
  }
  const std::string text = manifestText(m);
  const std::string path = dir + "/" + manifest_name, part = path + ".part";
  std::ofstream f(part, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  checkWritten(f, part);
  if (std::rename(part.c_str(), path.c_str()) != 0)
    throw vpException(vpException::ioError, "--shard: cannot rename '%s' to '%s'", part.c_str(), path.c_str());
}

size_t mergeShards(const CommandLine &cl, const std::string &default_model,
                   const std::function<void(const std::vector<RunResult> &, const Options &)> &write_outputs)
{
  if (!cl.study_args.empty())
    throw vpException(vpException::badValue,
                      "--merge takes the study from the shards' %s: leave out '%s' (only --out, --no-plots, "
                      "--quiet and --jobs go with --merge)",
                      manifest_name, cl.study_args.front().c_str());
  if (cl.merge_dirs.empty())
    throw vpException(vpException::badValue, "--merge expects the folders of the shards");
  std::vector<Shard> shards;
  for (const std::string &dir : cl.merge_dirs) {
    Shard s = readShard(dir);
    for (const Shard &t : shards)
      if (t.canonical == s.canonical)
        throw vpException(vpException::badValue, "--merge: '%s' and '%s' are the same folder, given twice",
                          t.dir.c_str(), s.dir.c_str());
    shards.push_back(std::move(s));
  }

  // One study, each of its shards once.
  const Shard &first = shards.front();
  std::map<unsigned int, const Shard *> by_index;
  for (const Shard &s : shards) {
    checkSameStudy(first, s);
    const auto seen = by_index.find(s.m.index);
    if (seen != by_index.end())
      throw vpException(vpException::badValue, "--merge: overlapping shards: %s and %s",
                        describe(*seen->second).c_str(), describe(s).c_str());
    by_index[s.m.index] = &s;
  }
  std::string absent;
  for (unsigned int k = 1; k <= first.m.count; ++k)
    if (!by_index.count(k))
      absent += (absent.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first.m.count);
  if (!absent.empty())
    throw vpException(vpException::badValue, "--merge: missing shard %s of the %u", absent.c_str(), first.m.count);
  const std::string out_canonical =
      std::filesystem::weakly_canonical(std::filesystem::absolute(cl.options.out_dir)).string();
  for (const Shard &s : shards)
    if (s.canonical == out_canonical)
      throw vpException(vpException::badValue, "--merge: --out '%s' is the folder of %s: merge into another",
                        cl.options.out_dir.c_str(), describe(s).c_str());

  // The study again, from the recorded arguments; its size is checked before it is planned in full.
  const CommandLine study = recordedStudy(first, default_model);
  const size_t base = planRuns(study.scenarios, study.controllers, study.features, study.edots, study.noises,
                               study.seeds, study.duration)
                          .size();
  const size_t values = study.sweep.name.empty() ? 1 : study.sweep.values.size();
  if (base * values != first.m.total)
    throw vpException(vpException::badValue,
                      "--merge: the shards' arguments now plan %zu runs, the shards were made for %zu (another version "
                      "of sovs-experiments?)",
                      base * values, first.m.total);
  const Plan plan = makePlan(study);
  std::map<std::string, size_t> index_of;
  for (size_t i = 0; i < plan.runs.size(); ++i)
    index_of[plan.runs[i].id() + ".csv"] = i;

  // Every run of the plan once, from the shard it belongs to, its row that of its recorded metrics.
  const std::string header = metricsHeader(study.sweep.name);
  std::vector<const Shard *> source(plan.runs.size(), nullptr);
  std::vector<const ShardRun *> recorded(plan.runs.size(), nullptr);
  std::vector<RunResult> results(plan.runs.size());
  std::vector<std::string> rows(plan.runs.size()), constraint_rows(plan.runs.size());
  const bool constraints = study.options.limits_mode_given;
  for (const Shard &s : shards) {
    const std::string csv = s.dir + "/metrics.csv", constraints_csv = s.dir + "/constraints.csv";
    checkTable(s, csv, s.header, s.rows, header);
    if (s.m.has_constraints != constraints)
      throw vpException(vpException::badValue, "--merge: '%s' %s constraints.csv, which its arguments %s",
                        manifestPath(s).c_str(), constraints ? "records no" : "records a",
                        constraints ? "(--limits-mode or --limits-aware) write" : "do not write");
    if (constraints)
      checkTable(s, constraints_csv, s.constraints_header, s.constraints_rows, constraintsHeader());
    for (size_t k = 0; k < s.m.runs.size(); ++k) {
      const ShardRun &run = s.m.runs[k];
      const auto found = index_of.find(run.file);
      if (found == index_of.end())
        throw vpException(vpException::badValue, "--merge: '%s' records a run the study does not plan: %s",
                          manifestPath(s).c_str(), run.file.c_str());
      const size_t i = found->second;
      if (source[i] != nullptr)
        throw vpException(vpException::badValue, "--merge: overlapping runs: %s is in %s and in %s", run.file.c_str(),
                          describe(*source[i]).c_str(), describe(s).c_str());
      if (i % s.m.count != s.m.index - 1)
        throw vpException(vpException::badValue, "--merge: %s holds %s, which belongs to shard %zu/%u",
                          describe(s).c_str(), run.file.c_str(), i % s.m.count + 1, s.m.count);
      RunResult &r = results[i];
      r.spec = plan.runs[i];
      r.metrics = run.metrics;
      r.csv = run.file;
      checkMetrics(r.metrics, r.spec, plan.options[i], "'" + manifestPath(s) + "', run " + run.file);
      const std::string row = (r.spec.sweep_name.empty() ? "" : r.spec.sweep_value + ",") + metricsRow(r);
      if (s.rows[k] != row)
        throw vpException(vpException::badValue,
                          "--merge: row %zu of '%s' ('%s') is not the row of the metrics recorded in '%s' ('%s')",
                          k + 1, csv.c_str(), s.rows[k].substr(0, 300).c_str(), manifestPath(s).c_str(), row.c_str());
      if (constraints) {
        checkConstraintMetrics(r.metrics, r.spec, plan.options[i], "'" + manifestPath(s) + "', run " + run.file);
        constraint_rows[i] = constraintsRow(r, plan.options[i]);
        if (s.constraints_rows[k] != constraint_rows[i])
          throw vpException(vpException::badValue,
                            "--merge: row %zu of '%s' ('%s') is not the row of the metrics recorded in '%s' ('%s')",
                            k + 1, constraints_csv.c_str(), s.constraints_rows[k].substr(0, 300).c_str(),
                            manifestPath(s).c_str(), constraint_rows[i].c_str());
      }
      source[i] = &s;
      recorded[i] = &run;
      rows[i] = row;
    }
  }
  std::string missing;
  size_t n_missing = 0;
  for (size_t i = 0; i < plan.runs.size(); ++i)
    if (source[i] == nullptr && ++n_missing <= 10)
      missing += (missing.empty() ? "" : ", ") + plan.runs[i].id() + " (shard " +
                 std::to_string(i % first.m.count + 1) + "/" + std::to_string(first.m.count) + ")";
  if (n_missing > 0)
    throw vpException(vpException::badValue, "--merge: %zu of the %zu runs are missing (an interrupted shard?): %s%s",
                      n_missing, plan.runs.size(), missing.c_str(), n_missing > 10 ? ", ..." : "");
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    const std::string series = source[i]->dir + "/" + recorded[i]->file;
    if (!(digestFile(series, recorded[i]->digest.size, true) == recorded[i]->digest))
      throw vpException(vpException::badValue,
                        "--merge: '%s' does not match its size and hash in '%s' (it was changed after the shard was "
                        "made)",
                        series.c_str(), manifestPath(*source[i]).c_str());
  }

  // Everything checked: the outputs, the files of an earlier study in --out removed first.
  Options opt = study.options;
  opt.out_dir = cl.options.out_dir;
  opt.plots = cl.options.plots;
  opt.quiet = cl.options.quiet;
  vpIoTools::makeDirectory(opt.out_dir);
  clearStudyOutputs(opt.out_dir);
  writeTable(opt.out_dir + "/metrics.csv", header, rows);
  if (constraints)
    writeTable(opt.out_dir + "/constraints.csv", constraintsHeader(), constraint_rows);
  for (size_t i = 0; i < plan.runs.size(); ++i)
    copySeries(source[i]->dir + "/" + recorded[i]->file, opt.out_dir + "/" + recorded[i]->file, recorded[i]->digest,
               manifestPath(*source[i]));
  if (write_outputs)
    write_outputs(results, opt);
  return results.size();
}
} // namespace sovs::study
