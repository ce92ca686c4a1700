// SPDX-License-Identifier: GPL-3.0-or-later
#include <visp3/study/recorder.h>

#include <cmath>
#include <cstdio>
#include <iomanip>

#include <visp3/core/vpException.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpThetaUVector.h>

namespace sovs::study
{
namespace
{
void header(std::ofstream &f, const char *name, unsigned int n)
{
  for (unsigned int i = 0; i < n; ++i)
    f << ',' << name << i;
}

void values(std::ofstream &f, const vpColVector &x, unsigned int n)
{
  for (unsigned int i = 0; i < n; ++i)
    f << ',' << (i < x.size() ? x[i] : 0.);
}

double norm3(const vpColVector &x, unsigned int offset)
{
  if (x.size() < offset + 3)
    return 0.;
  return std::sqrt(x[offset] * x[offset] + x[offset + 1] * x[offset + 1] + x[offset + 2] * x[offset + 2]);
}

// Pixel coordinates of the four marker corners seen from bMc.
std::array<double, 8> project(const Scene &scene, const vpCameraParameters &cam, const vpHomogeneousMatrix &bMc)
{
  const vpHomogeneousMatrix cMo = bMc.inverse() * scene.bMo;
  std::array<double, 8> uv;
  const std::array<vpColVector, 4> P = scene.corners();
  for (int i = 0; i < 4; ++i) {
    const vpColVector cP = cMo * P[i];
    double u = 0., v = 0.;
    vpMeterPixelConversion::convertPoint(cam, cP[0] / cP[2], cP[1] / cP[2], u, v);
    uv[2 * i] = u;
    uv[2 * i + 1] = v;
  }
  return uv;
}
} // namespace

Recorder::Recorder(const Scene &scene_, const std::string &csv_path, unsigned int n_s_, unsigned int n_joints_)
    : scene(scene_), path(csv_path), part_path(csv_path + ".part"), csv(part_path), committed(false), n_s(n_s_),
      n_joints(n_joints_), rows(0), cam(scene_.cam), path_length(0.), tau_tv(0.), tau_max(0.), sum_t2(0.), sum_r2(0.),
      last_t(0.), has_prev(false), img_start(), img_prev(), img_length(), has_img(false), min_margin(1e9), v_peak(0.)
{
  checkWritten(csv, part_path);
  csv << std::setprecision(9) << "time";
  header(csv, "s", n_s);
  header(csv, "sd", n_s);
  header(csv, "e", n_s);
  header(csv, "edot", n_s);
  header(csv, "vel", 6);
  header(csv, "acc", 6);
  header(csv, "q", n_joints);
  header(csv, "dq", n_joints);
  header(csv, "tau", n_joints);
  csv << ",x,y,z,tx,ty,tz,xd,yd,zd,txd,tyd,tzd,err_t,err_r,px_u0,px_v0,px_u1,px_v1,px_u2,px_v2,px_u3,px_v3,tau_norm,v_"
         "norm,w_norm,"
         "a_lin_norm,a_ang_norm\n";
  checkWritten(csv, part_path);
}

Recorder::~Recorder()
{
  if (!committed) {
    csv.close();
    std::remove(part_path.c_str());
  }
}

void Recorder::commit()
{
  csv.close();
  checkWritten(csv, part_path);
  if (std::rename(part_path.c_str(), path.c_str()) != 0)
    throw vpException(vpException::ioError, "cannot rename '%s' to '%s'", part_path.c_str(), path.c_str());
  committed = true;
}

void Recorder::errors(double t, const vpHomogeneousMatrix &bMc, double &et, double &er) const
{
  const vpHomogeneousMatrix bMcd = scene.bMcd(t);
  const vpHomogeneousMatrix cdMc = bMcd.inverse() * bMc;
  et = cdMc.getTranslationVector().frobeniusNorm();
  er = vpMath::deg(vpThetaUVector(cdMc.getRotationMatrix()).getTheta());
}

void Recorder::sample(double t, const vpHomogeneousMatrix &bMc, const vpColVector &tau)
{
  double et = 0., er = 0.;
  errors(t, bMc, et, er);
  time.push_back(t);
  err_t.push_back(et);
  err_r.push_back(er);
  const vpTranslationVector p = bMc.getTranslationVector();
  if (!has_prev) {
    p_start = p;
    tau_prev = tau;
  } else {
    const double step = (p - p_prev).frobeniusNorm();
    path_length += step;
    if (t > last_t)
      v_peak = std::max(v_peak, step / (t - last_t));
    sum_t2 += et * et;
    sum_r2 += er * er;
    for (unsigned int i = 0; i < tau.size() && i < tau_prev.size(); ++i)
      tau_tv += std::fabs(tau[i] - tau_prev[i]);
  }
  for (unsigned int i = 0; i < tau.size(); ++i)
    tau_max = std::max(tau_max, std::fabs(tau[i]));
  tau_prev = tau;
  p_prev = p;
  last_t = t;
  has_prev = true;
}

void Recorder::log(double t, const vpHomogeneousMatrix &bMc, const ServoState &servo, const vpColVector &q,
                   const vpColVector &dq, const vpColVector &tau)
{
  double pose[6], pose_d[6], et = 0., er = 0.;
  vpPaperScene::toPose(bMc, pose);
  vpPaperScene::toPose(scene.bMcd(t), pose_d);
  errors(t, bMc, et, er);
  const std::array<double, 8> uv = project(scene, cam, bMc);
  if (!has_img) {
    img_start = uv;
    has_img = true;
  } else {
    for (int i = 0; i < 4; ++i)
      img_length[i] += std::hypot(uv[2 * i] - img_prev[2 * i], uv[2 * i + 1] - img_prev[2 * i + 1]);
  }
  img_prev = uv;
  for (int i = 0; i < 4; ++i) {
    const double margin = std::min(std::min(uv[2 * i], image_width - 1. - uv[2 * i]),
                                   std::min(uv[2 * i + 1], image_height - 1. - uv[2 * i + 1]));
    min_margin = std::min(min_margin, margin);
  }

  csv << t;
  values(csv, servo.s, n_s);
  values(csv, servo.s_star, n_s);
  values(csv, servo.e, n_s);
  values(csv, servo.e_dot, n_s);
  values(csv, servo.v, 6);
  values(csv, servo.a, 6);
  values(csv, q, n_joints);
  values(csv, dq, n_joints);
  values(csv, tau, n_joints);
  for (double x : pose)
    csv << ',' << x;
  for (double x : pose_d)
    csv << ',' << x;
  csv << ',' << et << ',' << er;
  for (double x : uv)
    csv << ',' << x;
  csv << ',' << tau.frobeniusNorm() << ',' << norm3(servo.v, 0) << ',' << norm3(servo.v, 3) << ',' << norm3(servo.a, 0)
      << ',' << norm3(servo.a, 3) << '\n';
  // A full disk shows within 50 rows, not at the end of the run.
  if (++rows % 50 == 0) {
    csv.flush();
    checkWritten(csv, part_path);
  }
}

Metrics Recorder::finish(bool ok, const std::string &note)
{
  Metrics m;
  m.ok = ok;
  m.note = note;
  if (time.empty())
    return m;
  const size_t n = time.size();
  m.err_t_final = err_t.back();
  m.err_r_final = err_r.back();
  m.rms_err_t = std::sqrt(sum_t2 / static_cast<double>(std::max<size_t>(1, n - 1)));
  m.rms_err_r = std::sqrt(sum_r2 / static_cast<double>(std::max<size_t>(1, n - 1)));

  // Convergence: the first sample after which both errors stay below 2 % of their initial values.
  const double bound_t = 0.02 * err_t.front(), bound_r = 0.02 * err_r.front();
  long last_violation = -1;
  for (size_t k = 0; k < n; ++k)
    if (!(err_t[k] < bound_t && err_r[k] < bound_r))
      last_violation = static_cast<long>(k);
  if (last_violation + 1 < static_cast<long>(n))
    m.t_conv = time[static_cast<size_t>(last_violation + 1)];

  // Tracking starts and ends at the same desired pose: its path ratio would only measure the final error.
  const double straight = (p_prev - p_start).frobeniusNorm();
  if (!scene.tracking && straight > 1e-3)
    m.path_ratio = path_length / straight;
  double ratio_sum = 0.;
  int ratio_count = 0;
  for (int i = 0; i < 4; ++i) {
    const double d = std::hypot(img_prev[2 * i] - img_start[2 * i], img_prev[2 * i + 1] - img_start[2 * i + 1]);
    if (d > 1.) {
      ratio_sum += img_length[i] / d;
      ++ratio_count;
    }
  }
  if (ratio_count == 4)
    m.img_path_ratio = ratio_sum / 4.;
  double sum_ss = 0.;
  size_t n_ss = 0;
  const double t_ss = time.front() + 0.8 * (time.back() - time.front());
  for (size_t k = 0; k < n; ++k)
    if (time[k] >= t_ss) {
      sum_ss += err_t[k] * err_t[k];
      ++n_ss;
    }
  m.ss_err_t = n_ss ? std::sqrt(sum_ss / static_cast<double>(n_ss)) : 0.;
  const double duration = time.back() - time.front();
  m.tau_tv = duration > 0. ? tau_tv / duration : 0.;
  m.tau_max = tau_max;
  m.v_peak = v_peak;
  m.min_margin_px = min_margin;
  return m;
}
} // namespace sovs::study
