// SPDX-License-Identifier: GPL-3.0-or-later
// The limits modes of the study's runs (--limits-mode, --visibility-margin): the constrained joint mapping set up from
// the arm's limits and the scene's marker, the image margin every run measures, and constraints.csv.
#ifndef sovs_study_constraints_h
#define sovs_study_constraints_h

#include <fstream>
#include <string>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <visp3/study/scenarios.h>
#include <visp3/study/scheduler.h>
#include <visp3/study/study.h>

class vpArmModel;
class vpConstrainedJointMapping;
class vpSimulatorMujocoArm;

namespace sovs::study
{
//! The camera whose image the visibility rows and the image margin of every run refer to: section IV's Gen3 colour
//! camera (1280 x 720), also for section III, whose simulated camera has no field of view.
vpCameraParameters visibilityCamera();

/*!
  Smallest distance (px) of the scene's four marker corners (IBVS: its points) seen from \e bMc to the border of the
  image of visibilityCamera(), \f$\min(u, W - 1 - u, v, H - 1 - v)\f$ over the corners: negative outside the image,
  \f$-\infty\f$ for a corner less than 1 mm in front of the camera (it has no image).
*/
double imageMargin(const Scene &scene, const vpHomogeneousMatrix &bMc);

/*!
  The hard rows of \e qp from the plant's limits as the run sets them: its torque limits, its joint ranges and speed
  limits (Options::velocity_limits), and where the arm's file gives them its acceleration and torque-rate limits.
  Without acceleration limits in the file, the acceleration each joint's torque limit gives it alone at the plant's
  posture, \f$\tau_{max,i} / M_{ii}\f$ (\e model_qp, the QP's model, is updated there), stands for them: as the
  acceleration limit with \e derive_acceleration (the torque runs), so that the viability rows ask for no more torque
  than there is, and in any case in the narrowing of the ranges below. Each limit is a relative 1e-6 inside the
  plant's, which counts a step on its limit even at a rounding's excess, and each range is narrowed by
  \f$\Delta t^2\ddot\theta_{max}/2\f$ (\e dt the QP's step, s), the most that MuJoCo's semi-implicit Euler step goes
  beyond the QP's prediction.
*/
void setArmLimits(vpConstrainedJointMapping &qp, const vpSimulatorMujocoArm &plant, vpArmModel &model_qp, double dt,
                  bool derive_acceleration, const Options &options);

/*!
  The visibility rows of \e qp: the four marker corners of \e scene in the image of visibilityCamera(), kept
  Options::visibility_margin px from each border (the barrier gains of vpConstrainedJointMapping), the object at
  \e fMo until the next vpConstrainedJointMapping::setObjectPose().
*/
void setVisibility(vpConstrainedJointMapping &qp, const Scene &scene, const vpHomogeneousMatrix &fMo,
                   const Options &options);

//! True when a run of \e spec gets the visibility rows in mode qp: section IV, the IBVS runs, and the section III PBVS
//! runs when --visibility-margin was given.
bool hasVisibility(const RunSpec &spec, const Options &options);

/*!
  The runs that the report's section on the limits modes compares under \e mode (none or qp): the SO runs of
  fixed-ibvs and of section IV in \e study, the latter at the paper's printed kd = 0.5 (--real-so-kd 0.5). Each is
  made into the folder limitsComparisonFolder() of its options' Options::out_dir, without figures; a run that the
  study itself makes under the same options (its mode is \e mode, and for section IV its kd is 0.5) is left out, the
  study's own result standing for it.
*/
Plan limitsComparisonPlan(const Plan &study, const std::string &mode);
//! The folder of the runs of limitsComparisonPlan() under \e mode, in the study's folder \e out_dir.
std::string limitsComparisonFolder(const std::string &out_dir, const std::string &mode);
//! True when the run \e spec of the study, made with \e options, is the one limitsComparisonPlan() compares under
//! \e mode.
bool comparesAs(const RunSpec &spec, const Options &options, const std::string &mode);
//! True when limitsComparisonPlan() compares the run \e spec (an SO run of fixed-ibvs or of section IV).
bool isLimitsComparisonRun(const RunSpec &spec);

//! The first line of constraints.csv, without its newline.
std::string constraintsHeader();
//! The constraints.csv line of a run, without its newline: its id, the limits mode, the steps where a limit row acted,
//! where the visibility rows were relaxed, where the hard rows were, and the image margin at the start, its smallest
//! value and at the end (imageMargin(), px).
std::string constraintsRow(const RunResult &r, const Options &options);

//! constraints.csv, one row per finished run, flushed at once; a failed write throws vpException::ioError.
class ConstraintsFile
{
public:
  //! Creates (or truncates) \e path and writes constraintsHeader(). \exception vpException::ioError : a failed write.
  explicit ConstraintsFile(const std::string &path);
  //! The row of \e r, constraintsRow(), under \e options' limits mode.
  void append(const RunResult &r, const Options &options);

private:
  std::string path;
  std::ofstream f;
};
} // namespace sovs::study

#endif
