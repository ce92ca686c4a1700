//! \example sovs-experiments
//! The paper's simulation study in one command: every scenario, controller, feature, e-dot estimator and noise
//! condition of section III (and the vision-in-the-loop runs of section IV), with metrics, figures and a report.
#include <atomic>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <unistd.h>

#include <visp3/core/vpException.h>
#include <visp3/core/vpIoTools.h>

#include "options.h"
#include "output.h"
#include "runs.h"
#include "study.h"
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
}

} // namespace

int main(int argc, char **argv)
{
  using namespace study;
  try {
    const CommandLine cl = parseCommandLine(argc, argv, defaultModelFile(argv[0]));
    if (cl.help) {
      std::cout << usage() << std::flush;
      checkWritten(std::cout, "the standard output");
      return EXIT_SUCCESS;
    }
    const Options &opt = cl.options;
    if (cl.video)
      checkVideoSupport();
    const std::vector<RunSpec> runs =
        planRuns(cl.scenarios, cl.controllers, cl.features, cl.edots, cl.noises, cl.seeds, cl.duration);
    if (runs.empty())
      throw vpException(vpException::badValue, "the selection leaves no run to make (see --help for valid pairs)");
    if (cl.list) {
      for (const RunSpec &r : runs)
        std::cout << r.id() << "\n";
      std::cout.flush();
      checkWritten(std::cout, "the standard output");
      return EXIT_SUCCESS;
    }

    vpIoTools::makeDirectory(opt.out_dir);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const bool tty = isatty(STDOUT_FILENO) && !opt.quiet;

    MetricsFile metrics(opt.out_dir + "/metrics.csv");
    std::vector<RunResult> done;
    for (size_t i = 0; i < runs.size() && !stop_requested; ++i) {
      const RunSpec &r = runs[i];
      if (!opt.quiet)
        std::cout << "[" << std::setw(2) << i + 1 << "/" << runs.size() << "] " << r.id() << std::flush;
      auto progress = [&](double f) {
        if (tty)
          std::cout << "\r[" << std::setw(2) << i + 1 << "/" << runs.size() << "] " << r.id() << "  " << std::setw(3)
                    << static_cast<int>(100 * f) << " %" << std::flush;
      };
      const RunResult res = runOne(r, opt, stop_requested, progress);
      if (!res.complete)
        break;
      metrics.append(res);
      done.push_back(res);
      if (cl.video)
        writeRunVideo(r, opt, stop_requested);
      if (!opt.quiet) {
        std::cout << (tty ? "\r" : "  ") << "[" << std::setw(2) << i + 1 << "/" << runs.size() << "] " << r.id()
                  << "  t_conv " << (res.metrics.t_conv >= 0 ? std::to_string(res.metrics.t_conv) + " s" : "-")
                  << ", final " << res.metrics.err_t_final * 1000 << " mm / " << res.metrics.err_r_final << " deg"
                  << (res.metrics.ok ? "" : "  [not ok: " + res.metrics.note + "]") << std::endl;
      }
    }
    const std::vector<RunSpec> missing(runs.begin() + static_cast<long>(done.size()), runs.end());
    if (!missing.empty())
      std::cout << "\ninterrupted: " << done.size() << " of " << runs.size() << " runs kept" << std::endl;
    writeReport(done, opt, missing);
    if (opt.plots)
      writeFigures(done, opt);
    if (!opt.quiet)
      std::cout << "wrote " << opt.out_dir << "/metrics.csv and " << opt.out_dir << "/report.md" << std::endl;
    return missing.empty() ? EXIT_SUCCESS : 128 + stop_signal;
  } catch (const vpException &e) {
    std::cerr << "sovs-experiments: " << e.getMessage() << std::endl;
  } catch (const std::exception &e) {
    std::cerr << "sovs-experiments: " << e.what() << std::endl;
  }
  return EXIT_FAILURE;
}
