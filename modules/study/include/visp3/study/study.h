// SPDX-License-Identifier: GPL-3.0-or-later
// Shared types of the sovs-experiments application: what a run is, the options, and what a run measures.
#ifndef sovs_study_h
#define sovs_study_h

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/robot_mujoco/vpArmDescription.h>

namespace sovs::study
{
//! The controllers: FO the first-order law, FOFF the first-order law with its feed-forward term (section III only),
//! SO the second-order law.
enum class Controller { FO, FOFF, SO };
//! L1 = (c*t_c, q), L2 = (c t_o, q) with the quaternion q of c*Rc (the paper's); T1, T2 the same translations with
//! theta u of c*Rc (vpFeatureThetaUSecondOrder); G1 to G3 the image points.
enum class Feature { L1, L2, G1, G2, G3, T1, T2 };
//! True for the pose-based features (L1, L2, T1, T2).
bool isPbvs(Feature f);
//! True for the features whose rotation is theta u (T1, T2).
bool isThetaU(Feature f);
//! The estimators of e-dot: the paper's three, and beyond the paper the desired frame's motion given
//! (vpServoSecondOrder::ERROR_DERIVATIVE_FROM_MOTION) or told nothing, behind a pose filter
//! (ERROR_DERIVATIVE_OBSERVER).
enum class EDot { None, Lv, LvSd, Fd, Motion, Observer };

const char *name(Controller c);
const char *name(Feature f);
const char *name(EDot e);

//! One simulation run of the study.
struct RunSpec {
  std::string scenario; //!< fixed-L1, fixed-L2, fixed-ibvs, tracking-L2, tracking-L1, real-L1, real-L2,
                        //!< large-rotation-A (A in deg)
  Controller controller = Controller::SO; //!< the control law
  Feature feature = Feature::L1;          //!< the visual features
  EDot edot = EDot::None;                 //!< None for first order
  bool noise = false;                     //!< noisy measurements (section III; Options::sigma_t, sigma_r_deg, sigma_px)
  unsigned int seed = 1;                  //!< seed of the noise's random stream
  double duration = 10.;                  //!< in [s]
  /*! \var sovs::study::RunSpec::sweep_name
    \brief --sweep: the swept option, without "--"; empty: no sweep.
  */
  std::string sweep_name, sweep_value; //!< --sweep: the value of the swept option, as the run id shows it

  //! File-name stem, e.g. "fixed-L2_SO_L2_Lv_noise1_seed1", or "fixed-L2_SO_L2_Lv_noise1_seed1_so-kp8" in a sweep.
  std::string id() const;
};

//! Options shared by all runs (rates, noise levels, gains, model mismatch).
struct Options {
  std::string out_dir = "results";      //!< output folder (--out)
  std::string model_file;               //!< MJCF of the plant
  std::string controller_model_file;    //!< MJCF of the controller's model (the plant's unless set)
  std::string robot;                    //!< --robot: gen3, ur5e, panda or an MJCF file; empty: --model
  std::string arm_name = "Kinova Gen3"; //!< the plant's display name (its description's)
  unsigned int arm_joints = 7;          //!< the plant's number of arm joints
  //! The plant's description, when --robot or --model named it: its model file, then each default taken
  std::vector<std::string> arm_record;
  std::vector<double> scene_placement = {0., 0., 0.}; //!< x y z [m] (rx ry rz [deg]): the scenes' placement
  std::vector<double> scene_placement_section_iii;    //!< Table I's scenes' placement; empty: scene_placement
  double mass_scale = 1.;                             //!< controller model mass / plant mass
  double friction_scale = 1.;                         //!< controller model friction / plant friction
  double servo_rate = 20.;                            //!< in [Hz]: measurement and visual control law
  double torque_rate = 1000.;                         //!< in [Hz]: joint mapping and computed torque
  double physics_rate = 1000.;                        //!< in [Hz]: MuJoCo time step
  double log_rate = 100.;                             //!< in [Hz]: rows of the per-run CSV
  double fd_dt = 0.05;                                //!< in [s]: finite-difference step of e-dot, the servo period
  double sigma_t = 0.005;                             //!< in [m]: pose noise, per axis
  double sigma_r_deg = 0.5;                           //!< in [deg]: orientation noise, per axis of a rotation vector
  double sigma_px = 2.;                               //!< in [px]: image-point noise (IBVS)
  bool noisy_mapping = true; //!< the noisy pose also enters the adjoint of (21)-(23), as in the paper
  bool pose_filter = false;  //!< a vpPoseFilter in front of every PBVS controller (always for EDot::Observer)
  //! The model's site of the camera optical frame (--camera-site, or the one the model's description finds).
  std::string camera_site = vpArmDescription::gen3CameraSite();
  /*! \var sovs::study::Options::so_kp
    \brief SO proportional gain kp, in [1/s²]; the paper's by default.
  */
  double so_kp = 11.56, so_kd = 6.8; //!< SO derivative gain kd, in [1/s]; the paper's by default
  /*! \var sovs::study::Options::fo_kp
    \brief FO gain lambda, in [1/s].
  */
  double fo_kp = 2.35, fo_mu = 2.35; //!< in [1/s]: the mu of (26)
  double fo_gamma = 8.;              //!< in [1/s]: the gamma of (27)-(28)
  double real_fo_kp = 0.4;           //!< section IV FO gain (the paper's)
  /*! \var sovs::study::Options::real_so_kp
    \brief In [1/s²]: section IV SO gain kp; < 0: the paper's per run (6, 4.5 or 5, see vision_run.cpp).
  */
  double real_so_kp = -1., real_so_kd = -1.; //!< in [1/s]: section IV SO gain kd; < 0: 2 sqrt(kp)
  double occlusion_start = -1.;              //!< in [s]: section IV, hide the marker from this time (< 0: never)
  double occlusion_duration = 1.;            //!< in [s]
  bool real_free_camera = false;             //!< section IV on vpSimulatorCamera instead of the Gen3 velocity mode
  std::string velocity_limits = "hard";      //!< plant joint speed limits: nominal (the model file's), hard, none
  std::string fo_form = "paper";             //!< form of (26): paper (e(0) through the current L^+) or visp (ViSP's)
  bool limits_aware = false;                 //!< the joint mapping scales the acceleration to stay within the limits
  unsigned int ik_candidates = 20;           //!< IK solutions compared for the initial posture (see placeArm())
  double posture_range_margin = 0.;          //!< fraction of the joint ranges the initial posture keeps from the stops
  double null_damping = 10.;                 //!< in [1/s]: damping of the self-motion
  double null_manipulability = 1.;           //!< in [1/s²]: gain of the manipulability gradient in the null space
  double null_centring = 1.;                 //!< in [1/s²]: gain of the joint centring in the null space
  bool plots = true;                         //!< write the gnuplot figures (false with --no-plots)
  bool quiet = false;                        //!< no progress display (--quiet)
  std::string limits_mode = "none";          //!< --limits-mode: none, scale (limits_aware) or qp (the QP's rows)
  bool limits_mode_given = false;            //!< --limits-mode or --limits-aware given: constraints.csv is written
  double visibility_margin = 20.;            //!< in [px]: --visibility-margin, the margin of the visibility rows
  bool visibility_margin_given = false;      //!< --visibility-margin given: the section III PBVS runs get it too
};

//! The metrics of one run (metrics.csv columns).
struct Metrics {
  double t_conv = -1.;         //!< in [s]; < 0 when the error never stays below 2 % of its initial value
  double err_t_final = 0.;     //!< in [m]
  double err_r_final = 0.;     //!< in [deg]
  double rms_err_t = 0.;       //!< in [m]
  double rms_err_r = 0.;       //!< in [deg]
  double ss_err_t = 0.;        //!< in [m]: RMS position error over the last 20 % of the run (steady state)
  double path_ratio = -1.;     //!< camera path length over the start-end distance; < 0 when that distance is < 1 mm
  double img_path_ratio = -1.; //!< mean over the 4 corners of the image path length over the start-end distance
  double tau_tv = 0.;          //!< in [N·m/s]: sum of |tau_k - tau_(k-1)| over joints and samples, per second
  double tau_max = 0.;         //!< in [N·m]
  double v_peak = 0.;          //!< in [m/s]: largest speed of the camera origin
  double a_w_peak = 0.;        //!< in [rad/s²]: largest norm of the angular part of the commanded camera acceleration
  double min_margin_px = 0.;   //!< smallest distance of a marker corner to the image border (negative: outside)
  double est_err_t = -1.;      //!< in [m]: RMS error of the detected pose (section IV; < 0 otherwise)
  double est_err_r = -1.;      //!< in [deg]
  int lost_frames = 0;         //!< images without an accepted pose (section IV)
  double dq_peak_ratio = 0.;   //!< largest |dq_i| / dq_max,i the dynamics asked for (> 1: the speed limit acted)
  double tau_peak_ratio = 0.;  //!< largest |tau_i| / tau_max,i commanded (> 1: the torque limit acted)
  double sigma_min_J = -1.;    //!< smallest singular value of the 6 x 7 camera Jacobian over the run (< 0: no arm)
  unsigned long scaled_steps = 0;    //!< torque steps whose acceleration the limits-aware mapping scaled down
  bool ok = true;                    //!< no limit was hit and the state stayed finite and bounded
  std::string note;                  //!< why ok is false, if it is
  unsigned long active_steps = 0;    //!< torque steps where a limit row acted (the QP's rows, or the scaling)
  unsigned long relaxed_steps = 0;   //!< torque steps where the QP relaxed its visibility rows
  unsigned long fallback_steps = 0;  //!< torque steps where the QP's hard rows conflicted and were relaxed
  double min_image_margin_px = 0.;   //!< in [px]: smallest corner distance to the border of section IV's image
  double start_image_margin_px = 0.; //!< in [px]: that distance at the start of the run (negative: outside)
  double final_image_margin_px = 0.; //!< in [px]: that distance at the end of the run
};

//! What a run gives: its spec, its metrics and its time series.
struct RunResult {
  RunSpec spec;         //!< the run
  Metrics metrics;      //!< its metrics
  std::string csv;      //!< file name of the time series in the output folder (RunSpec::id() + ".csv")
  bool complete = true; //!< false when the run was interrupted: its time series was discarded
};

//! The Gen3 MJCF: the installed data folder next to the program \e argv0, else the source tree's.
std::string defaultModelFile(const char *argv0);

//! Throws vpException::ioError naming \e path (and the system's reason) unless every write to \e f succeeded.
void checkWritten(const std::ostream &f, const std::string &path);

//! Runs \e body, the work of the program \e program, and returns its exit status. An exception from it is written to
//! the standard error as "program: message" (the vpException's message, "out of memory", ...), and the status is then
//! EXIT_FAILURE.
int runProgram(const char *program, const std::function<int()> &body);
} // namespace sovs::study

#endif
