// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the planned runs of the study on several threads and hands their results over in plan order.
#ifndef sovs_scheduler_h
#define sovs_scheduler_h

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <visp3/study/study.h>

namespace sovs::study
{
//! The runs to make, each with the options it runs under (one set for all, or one per value of a sweep).
struct Plan {
  std::vector<RunSpec> runs;    //!< the runs, in plan order
  std::vector<Options> options; //!< options[i] for runs[i]
};

//! What the scheduler reports while the runs go.
struct ScheduleProgress {
  size_t done = 0;        //!< runs finished
  size_t total = 0;       //!< runs planned
  double elapsed = 0.;    //!< in [s] since the first run started
  double remaining = -1.; //!< in [s], estimated from the work done so far; < 0 until it can be estimated
  std::string running;    //!< the ids of the runs in progress with their percentage
};

/*!
  Makes the runs of \e plan on \e jobs threads, each run with its own simulation objects and random stream (a run
  shares nothing with another: see runOne()). Whatever the number of threads, \e deliver receives the completed runs
  one at a time, on the calling thread, in plan order; the outputs written from it therefore do not depend on
  \e jobs.

  When \e stop becomes true the runs in progress end incomplete (their time series discarded) and no run starts;
  the runs completed so far, even those after a gap left by an incomplete one, are still delivered in plan order.
  An exception thrown by a run, or by \e deliver, stops the others and is rethrown once every thread has ended.

  \param show [in] : Called on the calling thread about every \e show_period seconds and after each delivery; may be
  empty.
  \return The indices in \e plan of the runs delivered, in increasing order.
*/
std::vector<size_t> runPlan(const Plan &plan, unsigned int jobs, const std::atomic<bool> &stop,
                            const std::function<void(size_t, const RunResult &)> &deliver,
                            const std::function<void(const ScheduleProgress &)> &show, double show_period = 0.5);

//! "1 min 05 s", "12 s": a duration in [s] for the progress display.
std::string formatDuration(double seconds);
} // namespace sovs::study

#endif
