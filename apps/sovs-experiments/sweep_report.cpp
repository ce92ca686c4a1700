// SPDX-License-Identifier: GPL-3.0-or-later
#include "report.h"

#include <iomanip>
#include <map>
#include <utility>

namespace sovs::study
{
void writeSweepSection(std::ostream &md, const std::vector<RunResult> &runs)
{
  if (runs.empty() || runs.front().spec.sweep_name.empty())
    return;
  struct Row {
    int runs = 0, converged = 0, not_ok = 0;
    double t_conv = 0., err_t = 0., err_r = 0., rms_t = 0., rms_r = 0., tau_tv = 0.;
  };
  // Values and controllers in the order of the plan.
  std::vector<std::pair<std::string, std::string>> order;
  std::map<std::pair<std::string, std::string>, Row> rows;
  for (const RunResult &r : runs) {
    const std::pair<std::string, std::string> key(r.spec.sweep_value, name(r.spec.controller));
    if (!rows.count(key))
      order.push_back(key);
    Row &row = rows[key];
    const Metrics &m = r.metrics;
    ++row.runs;
    if (m.t_conv >= 0.) {
      ++row.converged;
      row.t_conv += m.t_conv;
    }
    row.not_ok += m.ok ? 0 : 1;
    row.err_t += m.err_t_final;
    row.err_r += m.err_r_final;
    row.rms_t += m.rms_err_t;
    row.rms_r += m.rms_err_r;
    row.tau_tv += m.tau_tv;
  }
  auto fmt = [](double x) {
    std::ostringstream s;
    s << std::setprecision(3) << x;
    return s.str();
  };
  const std::string &option = runs.front().spec.sweep_name;
  md << "## Sweep of --" << option << "\n\n"
     << "The selected runs were made for each value of --" << option
     << "; the claims above pool every value. Means over the runs of each value and controller (all scenarios, "
        "features, estimators, noise conditions and seeds); t_conv over the runs that converged.\n\n"
     << "| " << option
     << " | controller | runs | converged | t_conv (s) | final (mm) | final (deg) | RMS (mm) | "
        "RMS (deg) | tau_tv (N m/s) | not ok |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &key : order) {
    const Row &row = rows[key];
    const double n = row.runs;
    md << "| " << key.first << " | " << key.second << " | " << row.runs << " | " << row.converged << " | "
       << (row.converged ? fmt(row.t_conv / row.converged) : "-") << " | " << fmt(1000 * row.err_t / n) << " | "
       << fmt(row.err_r / n) << " | " << fmt(1000 * row.rms_t / n) << " | " << fmt(row.rms_r / n) << " | "
       << fmt(row.tau_tv / n) << " | " << row.not_ok << " |\n";
  }
  md << "\n";
}
} // namespace sovs::study
