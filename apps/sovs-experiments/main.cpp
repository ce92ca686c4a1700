// SPDX-License-Identifier: GPL-3.0-or-later
//! \example sovs-experiments
//! The paper's simulation study in one command: every scenario, controller, feature, e-dot estimator and noise
//! condition of section III (and the vision-in-the-loop runs of section IV), with metrics, figures and a report.
#include <atomic>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <new>
#include <sstream>
#include <unistd.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "childProcess.h"
#include <visp3/study/constraints.h>
#include <visp3/study/merge.h>
#include <visp3/study/options.h>
#include <visp3/study/output.h>
#include "report.h"
#include <visp3/study/runs.h>
#include <visp3/study/scheduler.h>
#include <visp3/study/study.h>
#include <visp3/study/sweep.h>
#include "video.h"

namespace
{
// The signal that stopped the study, 0 while none did.
std::atomic<int> stop_signal{0};
std::atomic<bool> stop_requested{false};

extern "C" void onSignal(int sig)
{
  stop_signal = sig;
  stop_requested = true;
  sovs::interruptChildren();
}

// The line of a finished run.
std::string summary(const sovs::study::RunResult &res)
{
  std::ostringstream s;
  s << res.spec.id() << "  t_conv " << (res.metrics.t_conv >= 0 ? std::to_string(res.metrics.t_conv) + " s" : "-")
    << ", final " << res.metrics.err_t_final * 1000 << " mm / " << res.metrics.err_r_final << " deg"
    << (res.metrics.ok ? "" : "  [not ok: " + res.metrics.note + "]");
  return s.str();
}

std::string counter(size_t done, size_t total)
{
  std::ostringstream s;
  s << "[" << std::setw(static_cast<int>(std::to_string(total).size())) << done << "/" << total << "]";
  return s.str();
}

std::string timeLeft(const sovs::study::ScheduleProgress &p)
{
  return p.remaining < 0. ? std::string() : ", about " + sovs::study::formatDuration(p.remaining) + " left";
}
} // namespace

int main(int argc, char **argv)
{
  using namespace sovs::study;
  return runProgram("sovs-experiments", [&]() -> int {
    const std::string default_model = defaultModelFile(argv[0]);
    const CommandLine cl = parseCommandLine(argc, argv, default_model);
    if (cl.help) {
      std::cout << usage() << std::flush;
      checkWritten(std::cout, "the standard output");
      return EXIT_SUCCESS;
    }
    const Options &opt = cl.options;
    if (!cl.merge_dirs.empty()) {
      if (cl.shard_count || cl.list || cl.video)
        throw vpException(vpException::badValue, "%s does not go with --merge, which makes no run",
                          cl.shard_count ? "--shard" : (cl.list ? "--list" : "--video"));
      const size_t n = mergeShards(cl, default_model,
                                   [](const std::vector<RunResult> &runs, const Options &o) { writeOutputs(runs, o); });
      if (!opt.quiet)
        std::cout << "merged " << n << " runs from " << cl.merge_dirs.size() << " shards into " << opt.out_dir
                  << std::endl;
      return EXIT_SUCCESS;
    }
    if (cl.video)
      checkVideoSupport();
    const Plan whole = makePlan(cl);
    if (whole.runs.empty())
      throw vpException(vpException::badValue, "the selection leaves no run to make (see --help for valid pairs)");
    const Plan plan = cl.shard_count ? shardOf(whole, cl.shard_index, cl.shard_count) : whole;
    if (cl.list) {
      for (const RunSpec &r : plan.runs)
        std::cout << r.id() << "\n";
      std::cout.flush();
      checkWritten(std::cout, "the standard output");
      return EXIT_SUCCESS;
    }

    if (cl.shard_count)
      checkShardManifest(cl, default_model);
    vpIoTools::makeDirectory(opt.out_dir);
    clearStudyOutputs(opt.out_dir);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const bool tty = isatty(STDOUT_FILENO) && !opt.quiet;
    const size_t total = plan.runs.size();

    MetricsFile metrics(opt.out_dir + "/metrics.csv", cl.sweep.name);
    // Only when a limits mode was asked for, so that the default study writes the files it always did.
    std::unique_ptr<ConstraintsFile> constraints;
    if (opt.limits_mode_given)
      constraints.reset(new ConstraintsFile(opt.out_dir + "/constraints.csv"));
    std::vector<RunResult> done;
    size_t status_width = 0; // of the status line a tty shows, to be blanked before a run's line
    size_t printed = 0;      // runs whose line is out
    auto deliver = [&](size_t, const RunResult &res) {
      metrics.append(res);
      if (constraints)
        constraints->append(res, opt);
      done.push_back(res);
      if (cl.video)
        writeRunVideo(res.spec, opt, stop_requested);
    };
    auto show = [&](const ScheduleProgress &p) {
      if (opt.quiet)
        return;
      // The runs finished since the last call, each on its line, then (on a tty) what is running.
      for (; printed < done.size(); ++printed)
        std::cout << (tty ? "\r" + std::string(status_width, ' ') + "\r" : "") << counter(printed + 1, total) << " "
                  << summary(done[printed]) << (tty ? "" : timeLeft(p)) << std::endl;
      if (tty) {
        std::string status = counter(p.done, total) + (p.running.empty() ? "" : " running: " + p.running) + timeLeft(p);
        if (status.size() > 160)
          status = status.substr(0, 157) + "...";
        std::cout << "\r" << std::string(status_width, ' ') << "\r" << status << std::flush;
        status_width = status.size();
      }
    };
    const std::vector<size_t> made = runPlan(plan, cl.jobs, stop_requested, deliver, show);
    if (tty)
      std::cout << "\r" << std::string(status_width, ' ') << "\r" << std::flush;
    std::vector<RunSpec> missing;
    for (size_t i = 0, k = 0; i < total; ++i) {
      if (k < made.size() && made[k] == i)
        ++k;
      else
        missing.push_back(plan.runs[i]);
    }
    if (cl.shard_count)
      writeShardManifest(cl, default_model, whole.runs.size(), done);
    if (!missing.empty())
      std::cout << "\ninterrupted: " << done.size() << " of " << total << " runs kept" << std::endl;
    // --limits-mode: the report sets the SO-IBVS and section IV runs without and with the QP side by side, making
    // those that the study did not make under that mode (a whole study, not a shard, which --merge could not match).
    std::unique_ptr<LimitsComparison> limits;
    if (opt.limits_mode_given && !cl.shard_count && missing.empty()) {
      limits.reset(new LimitsComparison);
      std::map<std::string, RunResult> made_for[2];
      const char *const modes[2] = {"none", "qp"};
      for (int m = 0; m < 2 && !stop_requested; ++m) {
        const Plan p = limitsComparisonPlan(plan, modes[m]);
        if (p.runs.empty())
          continue;
        const std::string folder = limitsComparisonFolder(opt.out_dir, modes[m]);
        vpIoTools::makeDirectory(folder);
        clearStudyOutputs(folder);
        if (!opt.quiet)
          std::cout << "limits comparison: " << p.runs.size() << " runs with --limits-mode " << modes[m] << " into "
                    << folder << std::endl;
        MetricsFile comparison_metrics(folder + "/metrics.csv", cl.sweep.name);
        ConstraintsFile comparison_constraints(folder + "/constraints.csv");
        runPlan(p, cl.jobs, stop_requested,
                [&](size_t i, const RunResult &res) {
                  comparison_metrics.append(res);
                  comparison_constraints.append(res, p.options[i]);
                  made_for[m][res.spec.id()] = res;
                },
                {});
      }
      for (size_t i = 0; i < plan.runs.size() && !stop_requested; ++i) {
        if (!isLimitsComparisonRun(plan.runs[i]))
          continue;
        for (int m = 0; m < 2; ++m)
          if (comparesAs(plan.runs[i], plan.options[i], modes[m]))
            (m == 0 ? limits->none : limits->qp).push_back(done[i]);
          else if (made_for[m].count(plan.runs[i].id()))
            (m == 0 ? limits->none : limits->qp).push_back(made_for[m][plan.runs[i].id()]);
      }
      // An interrupted comparison leaves the section out rather than pair the wrong runs.
      if (stop_requested || limits->none.size() != limits->qp.size())
        limits.reset();
    }
    writeOutputs(done, opt, missing, limits.get());
    if (!opt.quiet)
      std::cout << "wrote " << opt.out_dir << "/metrics.csv and " << opt.out_dir << "/report.md" << std::endl;
    return missing.empty() && stop_signal == 0 ? EXIT_SUCCESS : 128 + stop_signal;
  });
}
