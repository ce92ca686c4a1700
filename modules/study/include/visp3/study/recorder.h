// SPDX-License-Identifier: GPL-3.0-or-later
// Records one run: the time series written to its CSV file, and the metrics of metrics.csv.
#ifndef sovs_recorder_h
#define sovs_recorder_h

#include <array>
#include <fstream>
#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <visp3/study/scenarios.h>
#include <visp3/study/study.h>

namespace sovs::study
{
//! What the controller saw and commanded at one instant.
struct ServoState {
  /*! \var sovs::study::ServoState::s
    \brief Current task features.
  */
  /*! \var sovs::study::ServoState::s_star
    \brief Desired task features.
  */
  /*! \var sovs::study::ServoState::e
    \brief Task error.
  */
  vpColVector s, s_star, e, e_dot; //!< estimate of the derivative of the task error
  vpColVector v;                   //!< camera twist (m/s, rad/s), camera frame
  vpColVector a;                   //!< commanded classical camera acceleration (m/s², rad/s²), camera frame
};

//! Records one run: writes its time series (CSV) as it goes and accumulates its metrics (Metrics).
class Recorder
{
public:
  /*!
    \param scene [in] : The scene (object, desired trajectory, marker corners).
    \param csv_path [in] : Time series file. It is written as csv_path + ".part" as the run goes, and renamed by
    commit(); a run that ends without commit() (interrupted, or an exception) leaves no file.
    \param n_s [in] : Task dimension.
    \param n_joints [in] : Number of joints (0 for a free-flying camera).
  */
  Recorder(const Scene &scene, const std::string &csv_path, unsigned int n_s, unsigned int n_joints);
  ~Recorder();
  Recorder(const Recorder &) = delete;
  Recorder &operator=(const Recorder &) = delete;

  //! Every control (torque) step: accumulates the metrics. \e tau may be empty (no torque).
  void sample(double t, const vpHomogeneousMatrix &bMc, const vpColVector &tau);
  //! At the log rate: one CSV row. Joint vectors may be empty.
  void log(double t, const vpHomogeneousMatrix &bMc, const ServoState &servo, const vpColVector &q,
           const vpColVector &dq, const vpColVector &tau);
  //! Computes the metrics; \e ok and \e note come from the caller's limit and divergence checks.
  Metrics finish(bool ok, const std::string &note);
  //! The run is complete: the time series gets its final name. \exception vpException::ioError : a failed write.
  void commit();

  //! True position (m) and rotation (deg) errors against the desired pose at time t.
  void errors(double t, const vpHomogeneousMatrix &bMc, double &err_t, double &err_r) const;

private:
  const Scene &scene;
  std::string path, part_path;
  std::ofstream csv;
  bool committed;
  unsigned int n_s, n_joints, rows;
  vpCameraParameters cam;

  std::vector<double> time, err_t, err_r;
  double path_length, tau_tv, tau_max, sum_t2, sum_r2, last_t;
  bool has_prev;
  vpColVector tau_prev;
  vpTranslationVector p_start, p_prev;
  std::array<double, 8> img_start, img_prev;
  std::array<double, 4> img_length;
  bool has_img;
  double min_margin, v_peak;
};
} // namespace sovs::study

#endif
