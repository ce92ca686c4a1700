// SPDX-License-Identifier: GPL-3.0-or-later
// Planning of the runs, metrics.csv, the gnuplot figures and report.md.
#ifndef sovs_output_h
#define sovs_output_h

#include <atomic>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "runs.h"
#include "study.h"

namespace study
{
//! The runs of the study for a selection; a scenario fixes which features, controllers and estimators apply.
std::vector<RunSpec> planRuns(const std::set<std::string> &scenarios, const std::vector<Controller> &controllers,
                              const std::vector<Feature> &features, const std::vector<EDot> &edots,
                              const std::vector<bool> &noises, const std::vector<unsigned int> &seeds, double duration);

//! Runs one spec with the simulation its scenario needs.
RunResult runOne(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop, const Progress &progress);

//! metrics.csv, written one row per finished run and flushed at once; a failed write throws vpException::ioError.
//! In a sweep the swept option is the first column.
class MetricsFile
{
public:
  explicit MetricsFile(const std::string &path, const std::string &sweep_name = "");
  //! A row as metricsRow() writes it, or as read back from a shard's metrics.csv.
  void appendRow(const std::string &row);
  void append(const RunResult &r);

private:
  std::string path;
  std::ofstream f;
};

//! The metrics.csv line of a run, without its newline (also used by the tests of determinism).
std::string metricsRow(const RunResult &r);

//! The gnuplot figures; a script that cannot be written or a figure gnuplot fails to draw throws vpException::ioError.
void writeFigures(const std::vector<RunResult> &runs, const Options &options);
//! report.md for the runs made; \e missing, the planned runs an interruption left out, are named at its top.
void writeReport(const std::vector<RunResult> &runs, const Options &options, const std::vector<RunSpec> &missing);
} // namespace study

#endif
