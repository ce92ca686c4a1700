// One run of the study: the torque-level simulation of section III and the vision-in-the-loop runs of section IV.
#ifndef sovs_runs_h
#define sovs_runs_h

#include <atomic>
#include <functional>

#include "study.h"

namespace study
{
//! Called with the fraction of the run done, in [0, 1].
typedef std::function<void(double)> Progress;

//! The Gen3 in MuJoCo under computed torque, the controller of \e spec at the servo rate (section III).
RunResult runTorque(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop,
                    const Progress &progress);
} // namespace study

#endif
