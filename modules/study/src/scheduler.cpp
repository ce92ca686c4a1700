// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/scheduler.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <visp3/study/output.h>
#include <visp3/study/runs.h>

namespace sovs::study
{
RunResult runOne(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop, const Progress &progress)
{
  if (spec.scenario.rfind("real-", 0) == 0)
    return runVision(spec, options, stop, progress);
  return runTorque(spec, options, stop, progress);
}

namespace
{
// How often the calling thread looks at the stop flag while it waits for a result, in [s].
const double stop_poll = 0.05;

class Scheduler
{
public:
  Scheduler(const Plan &plan_, unsigned int jobs_, const std::atomic<bool> &stop_)
      : plan(plan_), n(plan_.runs.size()), jobs(jobs_), stop(stop_), halt(false), fraction(plan_.runs.size()),
        results(plan_.runs.size()), next(0), active(0)
  {
    for (std::atomic<double> &f : fraction)
      f = 0.;
  }

  std::vector<size_t> run(const std::function<void(size_t, const RunResult &)> &deliver,
                          const std::function<void(const ScheduleProgress &)> &show, double show_period)
  {
    const auto start = std::chrono::steady_clock::now();
    active = jobs;
    std::vector<std::thread> workers;
    for (unsigned int w = 0; w < jobs; ++w)
      workers.emplace_back([this]() { work(); });

    std::vector<size_t> delivered;
    size_t in_order = 0; // runs up to here are delivered or lost
    auto last_show = start;
    auto handOver = [&](size_t i, std::unique_ptr<RunResult> r) {
      if (!r || !r->complete || failed())
        return;
      try {
        deliver(i, *r);
        delivered.push_back(i);
      } catch (...) {
        fail(std::current_exception());
      }
    };
    auto progress = [&]() {
      ScheduleProgress p;
      p.total = n;
      p.done = delivered.size();
      p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      double work_done = 0.;
      std::ostringstream running;
      for (size_t i = 0; i < n; ++i) {
        const double f = fraction[i];
        work_done += f;
        if (f > 0. && f < 1.) {
          running << (running.tellp() > 0 ? ", " : "") << plan.runs[i].id() << " " << static_cast<int>(100 * f) << " %";
        }
      }
      p.running = running.str();
      if (work_done > 0.)
        p.remaining = p.elapsed * (static_cast<double>(n) - work_done) / work_done;
      return p;
    };

    std::unique_lock<std::mutex> lock(mutex);
    while (active > 0) {
      ready.wait_for(lock, std::chrono::duration<double>(stop_poll),
                     [&]() { return active == 0 || (in_order < n && results[in_order]); });
      if (stop)
        halt = true;
      bool handed = false;
      while (in_order < n && results[in_order]) {
        std::unique_ptr<RunResult> r = std::move(results[in_order]);
        const size_t i = in_order++;
        lock.unlock();
        handOver(i, std::move(r));
        handed = true;
        lock.lock();
      }
      const auto now = std::chrono::steady_clock::now();
      if (show && (handed || std::chrono::duration<double>(now - last_show).count() >= show_period)) {
        last_show = now;
        lock.unlock();
        show(progress());
        lock.lock();
      }
    }
    lock.unlock();
    for (std::thread &t : workers)
      t.join();
    // After a stop: the runs completed behind a gap, still in plan order.
    for (size_t i = in_order; i < n; ++i)
      handOver(i, std::move(results[i]));
    if (error)
      std::rethrow_exception(error);
    return delivered;
  }

private:
  bool failed()
  {
    std::lock_guard<std::mutex> guard(mutex);
    return static_cast<bool>(error);
  }

  void fail(std::exception_ptr e)
  {
    std::lock_guard<std::mutex> guard(mutex);
    if (!error)
      error = e;
    halt = true;
  }

  void work()
  {
    for (;;) {
      size_t i;
      {
        std::lock_guard<std::mutex> guard(mutex);
        if (halt || next >= n)
          break;
        i = next++;
      }
      std::unique_ptr<RunResult> r;
      try {
        r.reset(new RunResult(runOne(plan.runs[i], plan.options[i], halt, [this, i](double f) { fraction[i] = f; })));
        fraction[i] = 1.;
      } catch (...) {
        fail(std::current_exception());
      }
      std::lock_guard<std::mutex> guard(mutex);
      if (!r) {
        r.reset(new RunResult);
        r->spec = plan.runs[i];
        r->complete = false;
      }
      results[i] = std::move(r);
      ready.notify_all();
    }
    std::lock_guard<std::mutex> guard(mutex);
    --active;
    ready.notify_all();
  }

  const Plan &plan;
  const size_t n;
  const unsigned int jobs;
  const std::atomic<bool> &stop;
  std::atomic<bool> halt; // what the runs see: the caller's stop, or a failed run or delivery
  std::vector<std::atomic<double>> fraction;
  std::mutex mutex; // guards what follows
  std::condition_variable ready;
  std::vector<std::unique_ptr<RunResult>> results;
  size_t next;
  unsigned int active;
  std::exception_ptr error;
};
} // namespace

std::vector<size_t> runPlan(const Plan &plan, unsigned int jobs, const std::atomic<bool> &stop,
                            const std::function<void(size_t, const RunResult &)> &deliver,
                            const std::function<void(const ScheduleProgress &)> &show, double show_period)
{
  if (plan.runs.empty())
    return {};
  const unsigned int threads =
      static_cast<unsigned int>(std::max<size_t>(1, std::min<size_t>(jobs == 0 ? 1 : jobs, plan.runs.size())));
  Scheduler scheduler(plan, threads, stop);
  return scheduler.run(deliver, show, show_period);
}

std::string formatDuration(double seconds)
{
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof(text), "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  else if (s >= 60)
    std::snprintf(text, sizeof(text), "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(text, sizeof(text), "%ld s", s);
  return text;
}
} // namespace sovs::study
