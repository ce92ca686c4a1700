// SPDX-License-Identifier: GPL-3.0-or-later
#include "merge.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "output.h"
#include "sweep.h"

namespace study
{
namespace
{
const char *manifest_name = "shard.txt";
const char *exact_name = "shard-metrics.txt";
const char *manifest_title = "sovs-experiments shard ";

struct Shard {
  std::string dir;
  unsigned int index = 0, count = 0;
  size_t total = 0;
  std::vector<std::string> args;
  std::string header;             // the first line of its metrics.csv
  std::vector<std::string> rows;  // the others
  std::map<std::string, Metrics> exact; // by time-series file name, from shard-metrics.txt
};

// The numbers of Metrics in the order of shard-metrics.txt.
std::vector<double *> numbers(Metrics &m)
{
  return {&m.t_conv,     &m.err_t_final,    &m.err_r_final,   &m.rms_err_t,      &m.rms_err_r,   &m.ss_err_t,
          &m.path_ratio, &m.img_path_ratio, &m.tau_tv,        &m.tau_max,        &m.v_peak,      &m.min_margin_px,
          &m.est_err_t,  &m.est_err_r,      &m.dq_peak_ratio, &m.tau_peak_ratio, &m.sigma_min_J, &m.a_w_peak};
}

double field(const std::string &text, bool optional)
{
  if (text.empty() && optional)
    return -1.;
  char *end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    throw vpException(vpException::badValue, "--merge: '%s' in a metrics row is not a number", text.c_str());
  return x;
}

std::ifstream openForReading(const std::string &path)
{
  std::ifstream f(path);
  if (!f)
    throw vpException(vpException::ioError, "--merge: cannot read '%s'", path.c_str());
  return f;
}

Shard readShard(const std::string &dir)
{
  Shard s;
  s.dir = dir;
  const std::string path = dir + "/" + manifest_name;
  if (!vpIoTools::checkFilename(path))
    throw vpException(vpException::badValue, "--merge: '%s' has no %s: it is not the folder of a --shard run",
                      dir.c_str(), manifest_name);
  std::ifstream f = openForReading(path);
  std::string title, runs;
  std::getline(f, title);
  std::getline(f, runs);
  const std::string count_prefix = "runs ";
  unsigned int k = 0, n = 0;
  char slash = 0;
  std::istringstream shard_text(title.substr(title.rfind(' ') + 1));
  if (title.rfind(manifest_title, 0) != 0 || !(shard_text >> k >> slash >> n) || slash != '/' || k < 1 || k > n ||
      runs.rfind(count_prefix, 0) != 0)
    throw vpException(vpException::badValue, "--merge: '%s' is not a shard manifest (it starts '%s')", path.c_str(),
                      title.c_str());
  s.index = k;
  s.count = n;
  s.total = std::strtoul(runs.c_str() + count_prefix.size(), nullptr, 10);
  for (std::string line; std::getline(f, line);)
    s.args.push_back(line);

  std::ifstream metrics = openForReading(dir + "/metrics.csv");
  std::getline(metrics, s.header);
  for (std::string line; std::getline(metrics, line);)
    if (!line.empty())
      s.rows.push_back(line);

  // csv, the numbers, lost_frames, scaled_steps, ok, note; tab-separated.
  std::ifstream exact = openForReading(dir + "/" + exact_name);
  for (std::string line; std::getline(exact, line);) {
    std::istringstream in(line);
    std::vector<std::string> f;
    Metrics m;
    const size_t columns = numbers(m).size() + 4;
    for (std::string item; f.size() < columns && std::getline(in, item, '\t');)
      f.push_back(item);
    std::getline(in, m.note);
    if (f.size() != columns)
      throw vpException(vpException::badValue, "--merge: '%s/%s' has a bad line: '%s'", dir.c_str(), exact_name,
                        line.c_str());
    size_t k = 1;
    for (double *x : numbers(m))
      *x = field(f[k++], false); // strtod: also nan and inf, which a diverged run may hold
    m.lost_frames = static_cast<int>(field(f[k++], false));
    m.scaled_steps = static_cast<unsigned long>(field(f[k++], false));
    m.ok = f[k] == "1";
    s.exact[f[0]] = m;
  }
  return s;
}

std::string describe(const Shard &s)
{
  std::ostringstream t;
  t << "shard " << s.index << "/" << s.count << " ('" << s.dir << "')";
  return t.str();
}

// A metrics.csv row back into the metrics (at the precision metrics.csv keeps) and the time series' file name.
void parseRow(const std::string &row, bool sweep, RunResult &r)
{
  const size_t fixed_fields = (sweep ? 1 : 0) + 27; // up to and with ok; then the quoted note, then the csv
  std::vector<std::string> f;
  size_t pos = 0;
  for (size_t k = 0; k < fixed_fields; ++k) {
    const size_t comma = row.find(',', pos);
    if (comma == std::string::npos)
      throw vpException(vpException::badValue, "--merge: the metrics row '%s' has too few fields", row.c_str());
    f.push_back(row.substr(pos, comma - pos));
    pos = comma + 1;
  }
  const size_t note_end = row.rfind("\",");
  if (row.compare(pos, 1, "\"") != 0 || note_end == std::string::npos || note_end < pos)
    throw vpException(vpException::badValue, "--merge: the metrics row '%s' has no quoted note", row.c_str());
  r.csv = row.substr(note_end + 2);
  Metrics &m = r.metrics;
  m.note = row.substr(pos + 1, note_end - pos - 1);
  size_t k = (sweep ? 1 : 0) + 6; // after scenario, controller, feature, edot, noise, seed
  m.t_conv = field(f[k++], true);
  for (double *x : {&m.err_t_final, &m.err_r_final, &m.rms_err_t, &m.rms_err_r, &m.ss_err_t})
    *x = field(f[k++], false);
  m.path_ratio = field(f[k++], true);
  m.img_path_ratio = field(f[k++], true);
  for (double *x : {&m.tau_tv, &m.tau_max, &m.v_peak, &m.a_w_peak, &m.min_margin_px})
    *x = field(f[k++], false);
  m.est_err_t = field(f[k++], true);
  m.est_err_r = field(f[k++], true);
  m.lost_frames = static_cast<int>(field(f[k++], false));
  for (double *x : {&m.dq_peak_ratio, &m.tau_peak_ratio, &m.sigma_min_J})
    *x = field(f[k++], false);
  m.scaled_steps = static_cast<unsigned long>(field(f[k++], false));
  m.ok = f[k] == "1";
}

// A hard link where the file system allows it, else a copy.
void placeSeries(const std::string &from, const std::string &to)
{
  std::error_code ec;
  std::filesystem::remove(to, ec);
  std::filesystem::create_hard_link(from, to, ec);
  if (!ec)
    return;
  std::filesystem::copy_file(from, to, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec)
    throw vpException(vpException::ioError, "--merge: cannot copy '%s' to '%s' (%s)", from.c_str(), to.c_str(),
                      ec.message().c_str());
}
} // namespace

ShardMetricsFile::ShardMetricsFile(const std::string &dir) : path(dir + "/" + exact_name), f(path)
{
  f << std::setprecision(17);
  checkWritten(f, path);
}

void ShardMetricsFile::append(const RunResult &r)
{
  Metrics m = r.metrics;
  f << r.csv;
  for (double *x : numbers(m))
    f << '\t' << *x;
  f << '\t' << m.lost_frames << '\t' << m.scaled_steps << '\t' << (m.ok ? 1 : 0) << '\t' << m.note << '\n';
  f.flush();
  checkWritten(f, path);
}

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

void writeShardManifest(const CommandLine &cl, size_t total)
{
  const std::string path = cl.options.out_dir + "/" + manifest_name;
  std::ofstream f(path);
  f << manifest_title << cl.shard_index << "/" << cl.shard_count << "\nruns " << total << "\n";
  for (const std::string &a : cl.study_args) {
    if (a.find('\n') != std::string::npos)
      throw vpException(vpException::badValue, "--shard: the argument '%s' holds a line break, which %s cannot record",
                        a.c_str(), manifest_name);
    f << a << "\n";
  }
  f.close();
  checkWritten(f, path);
}

size_t mergeShards(const CommandLine &cl, const std::string &default_model)
{
  if (!cl.study_args.empty())
    throw vpException(vpException::badValue,
                      "--merge takes the study from the shards' %s: leave out '%s' (only --out, --no-plots and "
                      "--quiet go with --merge)",
                      manifest_name, cl.study_args.front().c_str());
  std::vector<Shard> shards;
  for (const std::string &dir : cl.merge_dirs)
    shards.push_back(readShard(dir));

  // One study, each of its shards once.
  const Shard &first = shards.front();
  std::map<unsigned int, const Shard *> by_index;
  for (const Shard &s : shards) {
    if (s.count != first.count || s.total != first.total || s.args != first.args || s.header != first.header)
      throw vpException(vpException::badValue, "--merge: %s and %s are shards of different studies",
                        describe(first).c_str(), describe(s).c_str());
    const auto seen = by_index.find(s.index);
    if (seen != by_index.end())
      throw vpException(vpException::badValue, "--merge: overlapping shards: %s and %s", describe(*seen->second).c_str(),
                        describe(s).c_str());
    by_index[s.index] = &s;
  }
  std::string absent;
  for (unsigned int k = 1; k <= first.count; ++k)
    if (!by_index.count(k))
      absent += (absent.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first.count);
  if (!absent.empty())
    throw vpException(vpException::badValue, "--merge: missing shard %s of the %u", absent.c_str(), first.count);
  for (const Shard &s : shards)
    if (vpIoTools::getAbsolutePathname(s.dir) == vpIoTools::getAbsolutePathname(cl.options.out_dir))
      throw vpException(vpException::badValue, "--merge: --out '%s' is the folder of %s: merge into another",
                        cl.options.out_dir.c_str(), describe(s).c_str());

  // The study again, from the recorded arguments.
  std::vector<const char *> argv = {"sovs-experiments"};
  for (const std::string &a : first.args)
    argv.push_back(a.c_str());
  CommandLine study = parseCommandLine(static_cast<int>(argv.size()), argv.data(), default_model);
  const Plan plan = makePlan(study);
  if (plan.runs.size() != first.total)
    throw vpException(vpException::badValue,
                      "--merge: the shards' arguments now plan %zu runs, the shards were made for %zu (another version "
                      "of sovs-experiments?)",
                      plan.runs.size(), first.total);
  std::map<std::string, size_t> index_of;
  for (size_t i = 0; i < plan.runs.size(); ++i)
    index_of[plan.runs[i].id() + ".csv"] = i;

  // Every run of the plan once, from the shard it belongs to.
  const bool sweep = !study.sweep.name.empty();
  std::vector<const Shard *> source(plan.runs.size(), nullptr);
  std::vector<RunResult> results(plan.runs.size());
  std::vector<std::string> rows(plan.runs.size());
  for (const Shard &s : shards)
    for (const std::string &row : s.rows) {
      RunResult r;
      parseRow(row, sweep, r);
      const auto found = index_of.find(r.csv);
      if (found == index_of.end())
        throw vpException(vpException::badValue, "--merge: %s has a run the study does not plan: %s",
                          describe(s).c_str(), r.csv.c_str());
      const size_t i = found->second;
      if (source[i] != nullptr)
        throw vpException(vpException::badValue, "--merge: overlapping runs: %s is in %s and in %s", r.csv.c_str(),
                          describe(*source[i]).c_str(), describe(s).c_str());
      if (i % s.count != s.index - 1)
        throw vpException(vpException::badValue, "--merge: %s holds %s, which belongs to shard %zu/%u",
                          describe(s).c_str(), r.csv.c_str(), i % s.count + 1, s.count);
      source[i] = &s;
      r.spec = plan.runs[i];
      const auto exact = s.exact.find(r.csv);
      if (exact == s.exact.end())
        throw vpException(vpException::badValue, "--merge: %s has no line for %s in %s", describe(s).c_str(),
                          r.csv.c_str(), exact_name);
      r.metrics = exact->second;
      results[i] = r;
      rows[i] = row;
    }
  std::string missing;
  size_t n_missing = 0;
  for (size_t i = 0; i < plan.runs.size(); ++i)
    if (source[i] == nullptr && ++n_missing <= 10)
      missing += (missing.empty() ? "" : ", ") + plan.runs[i].id() + " (shard " +
                 std::to_string(i % first.count + 1) + "/" + std::to_string(first.count) + ")";
  if (n_missing > 0)
    throw vpException(vpException::badValue, "--merge: %zu of the %zu runs are missing (an interrupted shard?): %s%s",
                      n_missing, plan.runs.size(), missing.c_str(), n_missing > 10 ? ", ..." : "");

  Options opt = study.options;
  opt.out_dir = cl.options.out_dir;
  opt.plots = cl.options.plots;
  opt.quiet = cl.options.quiet;
  vpIoTools::makeDirectory(opt.out_dir);
  const std::string path = opt.out_dir + "/metrics.csv";
  {
    std::ofstream f(path);
    f << first.header << "\n";
    for (const std::string &row : rows)
      f << row << "\n";
    f.close();
    checkWritten(f, path);
  }
  for (size_t i = 0; i < plan.runs.size(); ++i)
    placeSeries(source[i]->dir + "/" + results[i].csv, opt.out_dir + "/" + results[i].csv);
  writeReport(results, opt, {});
  if (opt.plots)
    writeFigures(results, opt);
  return results.size();
}
} // namespace study
