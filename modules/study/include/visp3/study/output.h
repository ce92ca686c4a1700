// SPDX-License-Identifier: GPL-3.0-or-later
// Planning of the runs, metrics.csv and the files a study writes.
#ifndef sovs_output_h
#define sovs_output_h

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <visp3/study/study.h>

namespace sovs::study
{
//! The initial rotation errors (deg) of the scenario large-rotation, one scenario large-rotation-A each.
const char *const largeRotationAngles[] = {"90", "150", "170", "179"};

/*!
  The runs of the study for a selection; a scenario fixes which features, controllers and estimators apply. The
  Table I/II scenarios plan the paper's quaternion features, and theta u beside them (not for section IV) only when
  \e features_given (--feature was on the command line); large-rotation (the scenarios large-rotation-A) plans L1 and
  T1, FO and SO, unless --feature or --controller say otherwise, and L v as its only estimator.
*/
std::vector<RunSpec> planRuns(const std::set<std::string> &scenarios, const std::vector<Controller> &controllers,
                              const std::vector<Feature> &features, const std::vector<EDot> &edots,
                              const std::vector<bool> &noises, const std::vector<unsigned int> &seeds, double duration,
                              bool features_given = false, bool controllers_given = false);

//! The first line of metrics.csv, without its newline; in a sweep the swept option is the first column.
std::string metricsHeader(const std::string &sweep_name);

//! True for a file name a study writes (see clearStudyOutputs()).
bool isStudyOutput(const std::string &file);

/*!
  Removes from \e dir the regular files a study writes there, so that an earlier study's outputs do not remain beside
  the new ones: metrics.csv, report.md, shard.txt (and shard-metrics.txt), the figures fig<N>-<name>.png, .gp and
  .log, and each file named after a run id (RunSpec::id()) ending .csv, .csv.part, .mp4 or .mp4.ffmpeg.log. Any
  other file, a symbolic link and a sub-folder stay. Returns the number of files removed.
  \exception vpException::ioError : a folder that cannot be listed, a file that cannot be removed.
*/
size_t clearStudyOutputs(const std::string &dir);

//! metrics.csv, written one row per finished run and flushed at once; a failed write throws vpException::ioError.
//! In a sweep the swept option is the first column.
class MetricsFile
{
public:
  /*!
    Creates (or truncates) \e path and writes the header, metricsHeader() of \e sweep_name (empty: no sweep).
    \exception vpException::ioError : the file cannot be created or written.
  */
  explicit MetricsFile(const std::string &path, const std::string &sweep_name = "");
  //! A row as metricsRow() writes it, or as read back from a shard's metrics.csv.
  void appendRow(const std::string &row);
  //! The row of \e r, metricsRow(), preceded in a sweep by the swept value (RunSpec::sweep_value).
  void append(const RunResult &r);

private:
  std::string path;
  std::ofstream f;
};

//! The metrics.csv line of a run, without its newline (also used by the tests of determinism).
std::string metricsRow(const RunResult &r);
} // namespace sovs::study

#endif
