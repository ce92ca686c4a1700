// SPDX-License-Identifier: GPL-3.0-or-later
// One run of the study: the torque-level simulation of section III and the vision-in-the-loop runs of section IV.
#ifndef sovs_runs_h
#define sovs_runs_h

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/sovs/vpArmModel.h>

#include <visp3/study/scenarios.h>
#include <visp3/study/study.h>

class vpComputedTorque;
class vpMujocoArmModel;
class vpSimulatorMujocoArm;

namespace sovs::study
{
//! Called with the fraction of the run done, in [0, 1].
typedef std::function<void(double)> Progress;

//! Sets the plant's joint speed limits as Options::velocity_limits asks.
void applyVelocityLimits(vpSimulatorMujocoArm &plant, const Options &options);

/*!
  The range margin of posture \e q: over the joints with a finite range, the smallest distance to a range end as a
  fraction of the range, min_i min(q_i - q_min,i, q_max,i - q_i) / (q_max,i - q_min,i); 0 at a stop, 0.5 at mid-range
  on every joint, 1 when no joint has a finite range.
  \exception vpException::dimensionError : \e q does not have one value per joint of \e model.
  \exception vpException::badValue : A value of \e q is not finite.
*/
double rangeMargin(const vpMujocoArmModel &model, const vpColVector &q);

/*!
  The posture placeArm() keeps among inverse-kinematics candidates, from the smallest singular value of the camera
  Jacobian (\e sigma_min) and the range margin (\e margin, rangeMargin()) of each. A candidate is clear when its margin
  is at least \e min_margin. The score ranks a clear candidate above any that is not; among the clear ones, the best
  conditioned (the largest sigma_min) first; among the others, the one farthest from its stops (the largest margin).
  Of equal candidates, the first. When every candidate is clear, this is the best conditioned one.
  \return The index of the chosen candidate.
  \exception vpException::dimensionError : The two lists differ in length or are empty.
  \exception vpException::badValue : \e min_margin is not in [0, 0.5), or a value is not finite.
*/
std::size_t choosePosture(const std::vector<double> &sigma_min, const std::vector<double> &margin, double min_margin);

/*!
  Puts the arm's camera at the scene's start, at rest, in the posture of its inverse-kinematics candidates that is
  best conditioned and not at a stop. A 7-joint arm reaches a pose with a family of postures, any arm with several
  (elbow up or down, wrist flipped, a joint a turn away), and near a singularity the joint speeds a camera motion
  needs grow like 1 / sigma_min(J), while a joint that starts at a stop reaches its range end at the first motion.
  Inverse kinematics, started from the model's "home" keyframe and then from seeded random postures, finds
  Options::ik_candidates distinct postures (vpMujocoArmModel::inverseKinematicsSolutions()), and choosePosture()
  keeps one: the best conditioned of those whose every joint is at least Options::posture_range_margin (the arm
  description's) of its range from either stop, or when none is, the one farthest from its stops. Returns the joint
  positions (rad).
*/
vpColVector placeArm(vpSimulatorMujocoArm &plant, const Scene &scene, const Options &options);

/*!
  placeArm() for the run \e spec, which does not abort the study when the arm cannot reach the scene's start: it
  returns "" when the arm is placed, otherwise the note of a run that cannot start, naming the run, the unreached
  camera pose (in the base frame) and the best residual of the inverse kinematics. Other errors are thrown.
*/
std::string placeArmForRun(vpSimulatorMujocoArm &plant, const Scene &scene, const Options &options,
                           const RunSpec &spec);

/*!
  The result of a run that could not start (\e note from placeArmForRun()): not ok, with an empty time series, so
  that the study goes on and reports it.
*/
RunResult unstartedRun(const RunSpec &spec, const Scene &scene, const Options &options, unsigned int n_s,
                       unsigned int n_joints, const std::string &note);

//! The self-motion objective of the joint mapping (damping, manipulability gradient, joint centring).
void configureNullSpace(vpComputedTorque &ct, const vpMujocoArmModel &model, const Options &options);

/*!
  Follows what the plant reports of its limits during a run: the smallest singular value of the camera Jacobian, and
  when each kind of limit (torque, speed, range) was first reached, on which joint, how well conditioned the arm
  was and how fast the camera moved then.
*/
class LimitMonitor
{
public:
  //! Follows the limit status of \e plant, which must outlive the monitor.
  explicit LimitMonitor(const vpSimulatorMujocoArm &plant);
  //! After a plant step at time \e t: the camera Jacobian there and the camera twist \e v (m/s, rad/s).
  void sample(double t, const vpArmModel::Matrix6X &cJc, const vpColVector &v);
  //! dq_peak_ratio, tau_peak_ratio and sigma_min_J of the run.
  void fill(Metrics &m) const;
  //! "" when no limit was reached, otherwise which, how often, first when and where.
  std::string note() const;

private:
  struct Event {
    double time = -1.;
    unsigned int joint = 0;
    double sigma = 0., speed = 0.;
  };
  const vpSimulatorMujocoArm &plant;
  double sigma_min = 1e300;
  Event first[3];
};

class Recorder;

//! The result of a run: its metrics, not ok if a limit was reached (limits may be null); a run not stopped gets its
//! time series committed (Recorder::commit()), a stopped one is not complete.
RunResult finishRun(const RunSpec &spec, Recorder &recorder, const LimitMonitor *limits, bool stopped, bool ok,
                    const std::string &note);

//! Runs one spec with the simulation its scenario needs: runVision() for section IV, runTorque() otherwise.
RunResult runOne(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop, const Progress &progress);

//! The Gen3 in MuJoCo under computed torque, the controller of \e spec at the servo rate (section III).
RunResult runTorque(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop,
                    const Progress &progress);
//! A rendered tag36h11 marker, ViSP's detection and pose, velocity-level PBVS on the Gen3 or vpSimulatorCamera
//! (section IV).
RunResult runVision(const RunSpec &spec, const Options &options, const std::atomic<bool> &stop,
                    const Progress &progress);
} // namespace sovs::study

#endif
