// SPDX-License-Identifier: GPL-3.0-or-later
// What sovs-experiments writes from the runs made: the gnuplot figures and report.md.
#ifndef sovs_report_h
#define sovs_report_h

#include <ostream>
#include <string>
#include <vector>

#include <visp3/study/study.h>

namespace sovs::study
{
//! The runs of the report's section on the limits modes (--limits-mode): the same runs without and with the QP, in
//! the same order (none[i] and qp[i] are one spec), each made by the study or by limitsComparisonPlan().
struct LimitsComparison {
  std::vector<RunResult> none; //!< under --limits-mode none
  std::vector<RunResult> qp;   //!< under --limits-mode qp
};
//! The gnuplot figures; a script that cannot be written or a figure gnuplot fails to draw throws vpException::ioError.
void writeFigures(const std::vector<RunResult> &runs, const Options &options);
//! \e x at \e p significant digits for the report, "-" when negative (not measured).
std::string fmt(double x, int p = 3);
//! The section "The rotation feature" of report.md (nothing if no large-rotation run was made): per angle,
//! controller, feature and noise condition, the checks at 170 and 179 deg and the verdict, all from the runs.
void writeRotationFeature(std::ostream &md, const std::vector<RunResult> &runs, const Options &options);
//! report.md for the runs made; \e missing, the planned runs an interruption left out, are named at its top;
//! \e limits, when given, the section on the limits modes (writeLimitsSection()).
void writeReport(const std::vector<RunResult> &runs, const Options &options, const std::vector<RunSpec> &missing,
                 const LimitsComparison *limits = nullptr);
//! report.md (writeReport()) and, unless Options::plots is false, the figures (writeFigures()).
void writeOutputs(const std::vector<RunResult> &runs, const Options &options, const std::vector<RunSpec> &missing = {},
                  const LimitsComparison *limits = nullptr);
/*!
  The section "Within the arm's limits and the camera's view" of report.md: the SO-IBVS runs and the section IV SO
  runs at the paper's printed kd, without and with the QP side by side: whether and when each converged, its joint
  speed and torque peaks over the limits, whether a range end was reached, its image margin at the start, smallest and
  at the end (section IV's camera), and the steps where a limit row acted and where the visibility or the hard rows
  were relaxed.
*/
void writeLimitsSection(std::ostream &md, const LimitsComparison &limits);
//! The summary table of a sweep in report.md (nothing without one): per value and controller, how many runs
//! converged, and the mean convergence time, final and RMS errors and torque variation.
void writeSweepSection(std::ostream &md, const std::vector<RunResult> &runs);
} // namespace sovs::study

#endif
