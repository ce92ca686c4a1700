// One run of the study: the torque-level simulation of section III and the vision-in-the-loop runs of section IV.
#ifndef sovs_runs_h
#define sovs_runs_h

#include <atomic>
#include <functional>
#include <string>

#include <visp3/core/vpColVector.h>

#include "study.h"

class vpSimulatorMujocoArm;

namespace study
{
//! Called with the fraction of the run done, in [0, 1].
typedef std::function<void(double)> Progress;

//! A Gen3 joint configuration near the Table I and II poses, where inverse kinematics starts for every run (rad).
vpColVector gen3IkGuess();

//! "" when the plant never hit a limit, otherwise which limits and on how many steps.
std::string limitNote(const vpSimulatorMujocoArm &plant);

class Recorder;

//! The result of a run: its metrics, not ok if a limit was hit (plant may be null); a run not stopped gets its time
//! series committed (Recorder::commit()), a stopped one is not complete.
RunResult finishRun(const RunSpec &spec, Recorder &recorder, const vpSimulatorMujocoArm *plant, bool stopped, bool ok,
                    const std::string &note);

//! Sets the plant's joint speed limits as Options::velocity_limits asks.
void applyVelocityLimits(vpSimulatorMujocoArm &plant, const Options &options);

//! The Gen3 in MuJoCo under computed torque, the controller of \e spec at the servo rate (section III).
RunResult runTorque(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop,
                    const Progress &progress);
//! A rendered tag36h11 marker, ViSP's detection and pose, velocity-level PBVS on the Gen3 or vpSimulatorCamera
//! (section IV).
RunResult runVision(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop,
                    const Progress &progress);
} // namespace study

#endif
