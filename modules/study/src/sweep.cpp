// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/sweep.h>

#include <visp3/core/vpException.h>

#include <visp3/study/options.h>
#include <visp3/study/output.h>
#include <visp3/study/scheduler.h>

namespace sovs::study
{
Plan makePlan(const CommandLine &cl)
{
  const std::vector<RunSpec> runs = planRuns(cl.scenarios, cl.controllers, cl.features, cl.edots, cl.noises, cl.seeds,
                                             cl.duration, cl.features_given, cl.controllers_given);
  Plan plan;
  if (cl.sweep.name.empty()) {
    plan.runs = runs;
    plan.options.assign(runs.size(), cl.options);
    return plan;
  }
  if (cl.sweep.options.size() != cl.sweep.values.size())
    throw vpException(vpException::notInitialized,
                      "makePlan: the sweep of --%s has %zu values but %zu checked option sets (a command line "
                      "parsed with --help?)",
                      cl.sweep.name.c_str(), cl.sweep.values.size(), cl.sweep.options.size());
  for (size_t k = 0; k < cl.sweep.values.size(); ++k)
    for (RunSpec r : runs) {
      r.sweep_name = cl.sweep.name;
      r.sweep_value = cl.sweep.values[k];
      plan.runs.push_back(r);
      plan.options.push_back(cl.sweep.options[k]);
    }
  return plan;
}

} // namespace sovs::study
