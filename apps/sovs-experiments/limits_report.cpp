// SPDX-License-Identifier: GPL-3.0-or-later
#include "report.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace sovs::study
{
namespace
{
// The columns of one run under one mode.
std::string columns(const RunResult &r)
{
  const Metrics &m = r.metrics;
  auto num = [](double x, int p) {
    std::ostringstream s;
    s << std::setprecision(p) << x;
    return s.str();
  };
  const bool range_end = m.note.find("joint range") != std::string::npos;
  std::ostringstream s;
  s << (m.t_conv >= 0. ? "yes, " + num(m.t_conv, 3) + " s" : "no") << " | " << num(m.dq_peak_ratio, 4) << " | "
    << num(m.tau_peak_ratio, 4) << " | " << (range_end ? "yes" : "no") << " | " << num(m.start_image_margin_px, 4)
    << " / " << num(m.min_image_margin_px, 4) << " / " << num(m.final_image_margin_px, 4) << " | " << m.lost_frames
    << " | " << m.active_steps << " / " << m.relaxed_steps << " / " << m.fallback_steps;
  return s.str();
}
} // namespace

void writeLimitsSection(std::ostream &md, const LimitsComparison &limits)
{
  md << "## Within the arm's limits and the camera's view\n\n"
     << "The SO-IBVS runs and the section IV SO runs at the paper's printed kd = 0.5 1/s, without the QP "
        "(--limits-mode none) and with it (--limits-mode qp: the torque, speed, range and viability rows of "
        "vpConstrainedJointMapping and, for these runs, the marker's corners kept in section IV's image). converged: "
        "whether and when the error stayed below 2 % of its start. dq and tau: the largest joint speed the dynamics "
        "asked for and the largest commanded torque over the plant's limits (above 1: the limit acted). range: a joint "
        "reached its range end. margin: the smallest distance of a corner to the border of section IV's image "
        "(1280 x 720, px; negative outside) at the start, over the run and at the end. lost: images without an "
        "accepted tag pose (section IV). rows: torque steps with a limit row active / with the visibility rows "
        "relaxed / with the hard rows relaxed.\n\n"
     << "| run | mode | converged | dq | tau | range | margin start / min / end (px) | lost | rows |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  const size_t n = std::min(limits.none.size(), limits.qp.size());
  for (size_t i = 0; i < n; ++i) {
    md << "| " << limits.none[i].spec.id() << " | none | " << columns(limits.none[i]) << " |\n";
    md << "| " << limits.qp[i].spec.id() << " | qp | " << columns(limits.qp[i]) << " |\n";
  }
  if (n == 0)
    md << "| - | - | - | - | - | - | - | - | - |\n";
  md << "\n";
}
} // namespace sovs::study
