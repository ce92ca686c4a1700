// SPDX-License-Identifier: GPL-3.0-or-later
/*!
  \file vpConstrainedJointMapping.cpp
  \brief The rows of the constrained joint mapping and its two solves.
*/
#include <visp3/sovs/vpConstrainedJointMapping.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>

#include <visp3/core/vpException.h>
#include <visp3/sovs/vpEigenViSP.h>

#include "../feature/vpFeatureCheck.h"

namespace
{
const double inf = std::numeric_limits<double>::infinity();
// Depth (m) below which a point has no image rows.
const double min_image_depth = 1e-3;
// Quadratic weight of each slack beside its linear penalty: keeps the Hessian positive definite; small beside the
// penalties, so that the relaxation stays close to the least largest violation.
const double slack_quadratic = 1.0;
// Relative crossing of the two ends of an acceleration box that is taken for rounding.
const double box_rounding = 1e-9;

void checkSize(const char *where, const char *name, Eigen::Index size, int expected)
{
  if (size != expected) {
    std::ostringstream os;
    os << "vpConstrainedJointMapping::" << where << ": " << name << " has size " << size << ", the model has "
       << expected << " joints";
    throw vpException(vpException::dimensionError, os.str());
  }
}

// A vector of limits: each entry > 0 (or +inf), none NaN.
void checkPositive(const char *where, const char *name, const vpConstrainedJointMapping::ConstVectorRef &v, int n,
                   const char *unit)
{
  checkSize(where, name, v.size(), n);
  for (int i = 0; i < n; ++i)
    if (!(v(i) > 0.0)) {
      std::ostringstream os;
      os << "vpConstrainedJointMapping::" << where << ": joint " << i + 1 << ": " << name << " = " << v(i) << unit
         << " must be > 0";
      throw vpException(vpException::badValue, os.str());
    }
}

void checkScalar(const char *where, const char *name, double value, bool ok)
{
  if (!ok) {
    std::ostringstream os;
    os << "vpConstrainedJointMapping::" << where << ": " << name << " = " << value << " is out of range";
    throw vpException(vpException::badValue, os.str());
  }
}

// The bound of the viability row at the upper range end (see the class description): the larger root of
// a x^2 + b x + c, or -dq / dt, which stops the joint within the step, if larger or if there is no root.
double viableUpper(double q, double dq, double q_max, double D, double dt)
{
  const double a = dt * dt, b = dt * (2.0 * dq + D * dt), c = dq * dq - 2.0 * D * (q_max - q - dt * dq);
  const double stop = -dq / dt;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0)
    return stop;
  // The root of the larger magnitude without cancellation, the other from the product of the roots c / a.
  const double big = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  const double r1 = big / a, r2 = big != 0.0 ? c / big : r1;
  return std::max(stop, std::max(r1, r2));
}
} // namespace

vpConstrainedJointMapping::vpConstrainedJointMapping(vpArmModel &arm_model, double dt_)
    : model(arm_model), n(static_cast<int>(arm_model.nq())), dt(dt_), tau_max(), dtau_max(), q_min(), q_max(), dq_max(),
      ddq_max(), tau_last(), has_tau_last(false), visibility(false), image{1.0, 1.0, 0.0, 0.0, 0, 0, 0.0, 100.0, 20.0},
      Z_min(0.0), oP(), fMo(), point(), epsilon(1e-3), w_vis(1e3), w_hard(1e6), mu(slack_quadratic), n_vis_rows(0),
      n_rows_fallback(0), qp(), qp_fb(), H(), C(), C_fb(), G(), Gz(), g(), d(), d_fb(), x(), box_lo(), box_hi(),
      tau_ref(), ddq_next(), tau_next(), fP(), ddq_out(), tau_out(), box_lo_out(),
      box_hi_out(), last{unconstrained, 0.0, inf, 0}, smallest_border(inf), border_next(inf), constrained_steps(0),
      relaxed_steps(0), fallback_steps(0)
{
  if (!(std::isfinite(dt) && dt > 0.0))
    throw vpException(
        vpException::badValue,
        "vpConstrainedJointMapping::vpConstrainedJointMapping: the torque period dt = %g s must be finite "
        "and > 0",
        dt);
  if (n == 0)
    throw vpException(vpException::dimensionError,
                      "vpConstrainedJointMapping::vpConstrainedJointMapping: the arm model has no joint");
  tau_max = dtau_max = q_max = dq_max = ddq_max = Eigen::VectorXd::Constant(n, inf);
  q_min = Eigen::VectorXd::Constant(n, -inf);
  G = Eigen::MatrixXd::Zero(2, n);
  Gz = Eigen::RowVectorXd::Zero(n);
  tau_last = box_lo = box_hi = tau_ref = ddq_next = tau_next = ddq_out = tau_out = box_lo_out = box_hi_out =
      Eigen::VectorXd::Zero(n);
  shapeProblem();
}

void vpConstrainedJointMapping::shapeProblem()
{
  n_vis_rows = visibility ? static_cast<int>(oP.size()) * (Z_min > 0.0 ? 5 : 4) : 0;
  const int nv = n + 2, m = 4 * n + n_vis_rows + 2;
  n_rows_fallback = m;
  qp.resize(static_cast<unsigned int>(nv), 0, static_cast<unsigned int>(m));
  qp_fb.resize(static_cast<unsigned int>(nv), 0, static_cast<unsigned int>(m));
  H = Eigen::MatrixXd::Zero(nv, nv);
  C = C_fb = Eigen::MatrixXd::Zero(m, nv);
  g = x = Eigen::VectorXd::Zero(nv);
  d = d_fb = Eigen::VectorXd::Zero(m);
}

void vpConstrainedJointMapping::setTorqueLimits(const ConstVectorRef &tau_max_)
{
  checkPositive("setTorqueLimits", "tau_max", tau_max_, n, " N·m");
  tau_max = tau_max_;
}

void vpConstrainedJointMapping::setTorqueRateLimits(const ConstVectorRef &dtau_max_)
{
  checkPositive("setTorqueRateLimits", "dtau_max", dtau_max_, n, " N·m/s");
  dtau_max = dtau_max_;
}

void vpConstrainedJointMapping::setJointLimits(const ConstVectorRef &q_min_, const ConstVectorRef &q_max_,
                                               const ConstVectorRef &dq_max_)
{
  checkSize("setJointLimits", "q_min", q_min_.size(), n);
  checkSize("setJointLimits", "q_max", q_max_.size(), n);
  for (int i = 0; i < n; ++i)
    if (!(q_min_(i) < q_max_(i)) || q_min_(i) == inf || q_max_(i) == -inf) {
      std::ostringstream os;
      os << "vpConstrainedJointMapping::setJointLimits: joint " << i + 1 << ": q_min = " << q_min_(i)
         << " and q_max = " << q_max_(i) << " rad: the range is empty or not a number";
      throw vpException(vpException::badValue, os.str());
    }
  checkPositive("setJointLimits", "dq_max", dq_max_, n, " rad/s");
  q_min = q_min_;
  q_max = q_max_;
  dq_max = dq_max_;
}

void vpConstrainedJointMapping::setAccelerationLimits(const ConstVectorRef &ddq_max_)
{
  checkPositive("setAccelerationLimits", "ddq_max", ddq_max_, n, " rad/s²");
  ddq_max = ddq_max_;
}

void vpConstrainedJointMapping::setVisibility(const vpCameraParameters &cam, unsigned int width_, unsigned int height_,
                                              double margin_, double k0_, double k1_)
{
  checkScalar("setVisibility", "px", cam.get_px(), std::isfinite(cam.get_px()) && cam.get_px() > 0.0);
  checkScalar("setVisibility", "py", cam.get_py(), std::isfinite(cam.get_py()) && cam.get_py() > 0.0);
  checkScalar("setVisibility", "u0", cam.get_u0(), std::isfinite(cam.get_u0()));
  checkScalar("setVisibility", "v0", cam.get_v0(), std::isfinite(cam.get_v0()));
  checkScalar("setVisibility", "width (px)", width_, width_ > 0);
  checkScalar("setVisibility", "height (px)", height_, height_ > 0);
  checkScalar("setVisibility", "margin (px, below half of each image size)", margin_,
              margin_ >= 0.0 && 2.0 * margin_ < std::min(width_, height_) - 1.0);
  checkScalar("setVisibility", "k0 (1/s²)", k0_, std::isfinite(k0_) && k0_ > 0.0);
  checkScalar("setVisibility", "k1 (1/s)", k1_, std::isfinite(k1_) && k1_ > 0.0);
  image = ImageBarrier{cam.get_px(), cam.get_py(), cam.get_u0(), cam.get_v0(), width_, height_, margin_, k0_, k1_};
  visibility = true;
  shapeProblem();
}

void vpConstrainedJointMapping::clearVisibility()
{
  visibility = false;
  shapeProblem();
}

void vpConstrainedJointMapping::setObjectPoints(const std::vector<vpPoint> &points)
{
  std::vector<Eigen::Vector3d> next;
  next.reserve(points.size());
  for (size_t j = 0; j < points.size(); ++j) {
    const Eigen::Vector3d p(points[j].get_oX(), points[j].get_oY(), points[j].get_oZ());
    if (!p.allFinite()) {
      std::ostringstream os;
      os << "vpConstrainedJointMapping::setObjectPoints: point " << j << " = (" << p.transpose() << ") m is not finite";
      throw vpException(vpException::badValue, os.str());
    }
    next.push_back(p);
  }
  oP.swap(next);
  fP.resize(oP.size());
  setObjectPose(fMo);
  shapeProblem();
}

void vpConstrainedJointMapping::setObjectPose(const vpHomogeneousMatrix &fMo_)
{
  for (unsigned int i = 0; i < 4; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      if (!std::isfinite(fMo_[i][j])) {
        std::ostringstream os;
        os << "vpConstrainedJointMapping::setObjectPose: fMo[" << i << "][" << j << "] = " << fMo_[i][j]
           << " is not finite";
        throw vpException(vpException::badValue, os.str());
      }
  fMo = fMo_;
  for (size_t j = 0; j < oP.size(); ++j)
    for (unsigned int i = 0; i < 3; ++i)
      fP[j](i) = fMo[i][0] * oP[j](0) + fMo[i][1] * oP[j](1) + fMo[i][2] * oP[j](2) + fMo[i][3];
}

void vpConstrainedJointMapping::setMinimumDepth(double Z_min_)
{
  checkScalar("setMinimumDepth", "Z_min (m)", Z_min_, std::isfinite(Z_min_) && Z_min_ >= 0.0);
  Z_min = Z_min_;
  shapeProblem();
}

void vpConstrainedJointMapping::setCostWeights(double epsilon_, double w_visibility, double w_hard_)
{
  checkScalar("setCostWeights", "epsilon", epsilon_, std::isfinite(epsilon_) && epsilon_ > 0.0);
  checkScalar("setCostWeights", "w_visibility", w_visibility, std::isfinite(w_visibility) && w_visibility > 0.0);
  checkScalar("setCostWeights", "w_hard", w_hard_, std::isfinite(w_hard_) && w_hard_ > 0.0);
  epsilon = epsilon_;
  w_vis = w_visibility;
  w_hard = w_hard_;
}

void vpConstrainedJointMapping::setLastTorque(const ConstVectorRef &tau)
{
  checkSize("setLastTorque", "tau", tau.size(), n);
  sovs_detail::checkFinite(tau, "vpConstrainedJointMapping::setLastTorque", "tau");
  tau_last = tau;
  has_tau_last = true;
}

void vpConstrainedJointMapping::resetCounters()
{
  constrained_steps = relaxed_steps = fallback_steps = 0;
  smallest_border = inf;
}

void vpConstrainedJointMapping::accelerationBox(const ConstVectorRef &q, const ConstVectorRef &dq)
{
  for (int i = 0; i < n; ++i) {
    double lo = -ddq_max(i), hi = ddq_max(i);
    if (std::isfinite(dq_max(i))) {
      hi = std::min(hi, (dq_max(i) - dq(i)) / dt);
      lo = std::max(lo, (-dq_max(i) - dq(i)) / dt);
    }
    const double drift = q(i) + dt * dq(i);
    if (std::isfinite(q_max(i))) {
      hi = std::min(hi, 2.0 * (q_max(i) - drift) / (dt * dt));
      if (std::isfinite(ddq_max(i)))
        hi = std::min(hi, viableUpper(q(i), dq(i), q_max(i), ddq_max(i), dt));
    }
    if (std::isfinite(q_min(i))) {
      lo = std::max(lo, 2.0 * (q_min(i) - drift) / (dt * dt));
      if (std::isfinite(ddq_max(i)))
        lo = std::max(lo, -viableUpper(-q(i), -dq(i), -q_min(i), ddq_max(i), dt));
    }
    // Bounds that cross by rounding only (the range rows subtract positions of unit order, to 1e-16 each, and
    // divide by dt^2) meet in the middle.
    if (lo > hi && lo - hi <= box_rounding * (1.0 + std::max(std::abs(lo), std::abs(hi))))
      lo = hi = 0.5 * (lo + hi);
    box_lo(i) = lo;
    box_hi(i) = hi;
  }
}

void vpConstrainedJointMapping::visibilityRows(const ConstVectorRef &dq, const ConstVectorRef &ddq_ref, int first,
                                               int slack_col)
{
  const vpArmModel::Matrix6X &J = model.get_cJc();
  const vpHomogeneousMatrix &fMc = model.get_fMc();
  Eigen::Matrix3d fRc;
  Eigen::Vector3d ftc;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      fRc(i, j) = fMc[static_cast<unsigned int>(i)][static_cast<unsigned int>(j)];
    ftc(i) = fMc[static_cast<unsigned int>(i)][3];
  }
  sovs_detail::checkFinite(fRc, "vpConstrainedJointMapping::compute", "model fMc", vpException::fatalError);
  sovs_detail::checkFinite(ftc, "vpConstrainedJointMapping::compute", "model fMc", vpException::fatalError);
  vpArmModel::Vector6 v, vdot;
  v.noalias() = J * dq;
  // The twist rate at delta = 0: v_dot = a + [v x w; 0] with a = J ddq_ref + a_drift.
  vdot.noalias() = J * ddq_ref;
  vdot += model.get_c_a_drift();
  vdot.head<3>() += v.head<3>().cross(v.tail<3>());
  const Eigen::Vector3d v_lin = v.head<3>(), w = v.tail<3>();
  Eigen::Matrix<double, 2, 6> L, L_dot;
  int row = first;
  const int cols = static_cast<int>(C.cols());
  for (size_t j = 0; j < oP.size(); ++j) {
    const Eigen::Vector3d P = fRc.transpose() * (fP[j] - ftc);
    const double Z = P(2);
    if (Z >= min_image_depth) {
      const double xn = P(0) / Z, yn = P(1) / Z;
      point.buildFrom(xn, yn, Z);
      point.computeInteraction(v, vpBasicFeature::FEATURE_ALL, L, L_dot);
      const Eigen::Vector2d s_dot = L * v;
      const Eigen::Vector2d s_ddot = L * vdot + L_dot * v;
      G.noalias() = L * J;
      const double u = image.u0 + image.px * xn, vv = image.v0 + image.py * yn;
      const double h[4] = {u - image.margin, (image.width - 1.0 - image.margin) - u, vv - image.margin,
                           (image.height - 1.0 - image.margin) - vv};
      const double sign[4] = {1.0, -1.0, 1.0, -1.0};
      const int axis[4] = {0, 0, 1, 1};
      const double f[2] = {image.px, image.py};
      for (int k = 0; k < 4; ++k) {
        // h_dd + k1 h_d + k0 h + sigma >= 0, h_dd = sign f (G delta + s_ddot), h_d = sign f s_dot.
        const double scale = sign[k] * f[axis[k]];
        C.row(row).head(n) = scale * G.row(axis[k]);
        C.row(row).tail(cols - n).setZero();
        C(row, slack_col) = 1.0;
        d(row) = -(scale * s_ddot(axis[k]) + image.k1 * scale * s_dot(axis[k]) + image.k0 * h[k]);
        ++row;
      }
      border_next =
          std::min(border_next, std::min(std::min(u, image.width - 1.0 - u), std::min(vv, image.height - 1.0 - vv)));
    } else {
      for (int k = 0; k < 4; ++k, ++row) {
        C.row(row).setZero();
        d(row) = -inf;
      }
      border_next = -inf;
    }
    if (Z_min > 0.0) {
      // Z_dd = e3^T (-v_dot_lin + P x w_dot - w x P_dot), P_dot = -v_lin - w x P; in px at 1 m.
      const Eigen::Vector3d P_dot = -v_lin - w.cross(P);
      const double Z_dot = P_dot(2);
      const Eigen::Vector3d vdot_lin = vdot.head<3>(), wdot = vdot.tail<3>();
      const double Z_ddot = -vdot_lin(2) + P(0) * wdot(1) - P(1) * wdot(0) - w.cross(P_dot)(2);
      Gz = -J.row(2) - P(1) * J.row(3) + P(0) * J.row(4);
      C.row(row).head(n) = image.px * Gz;
      C.row(row).tail(cols - n).setZero();
      C(row, slack_col) = 1.0;
      d(row) = -image.px * (Z_ddot + image.k1 * Z_dot + image.k0 * (Z - Z_min));
      ++row;
    }
  }
}

vpConstrainedJointMapping::Status vpConstrainedJointMapping::compute(const ConstVectorRef &q, const ConstVectorRef &dq,
                                                                     const ConstVectorRef &ddq_ref,
                                                                     Eigen::VectorXd &ddq, Eigen::VectorXd &tau)
{
  checkSize("compute", "q", q.size(), n);
  checkSize("compute", "dq", dq.size(), n);
  checkSize("compute", "ddq_ref", ddq_ref.size(), n);
  sovs_detail::checkFinite(q, "vpConstrainedJointMapping::compute", "q");
  sovs_detail::checkFinite(dq, "vpConstrainedJointMapping::compute", "dq");
  sovs_detail::checkFinite(ddq_ref, "vpConstrainedJointMapping::compute", "ddq_ref");
  const vpArmModel::Matrix6X &J = model.get_cJc();
  const Eigen::MatrixXd &M = model.get_M();
  if (J.cols() != n || M.rows() != n || M.cols() != n || model.get_h().size() != n ||
      model.get_friction().size() != n) {
    std::ostringstream os;
    os << "vpConstrainedJointMapping::compute: the arm model of " << n << " joints returned cJc 6 x " << J.cols()
       << ", M " << M.rows() << " x " << M.cols() << ", h of size " << model.get_h().size() << " and friction of size "
       << model.get_friction().size();
    throw vpException(vpException::dimensionError, os.str());
  }
  const char *where = "vpConstrainedJointMapping::compute";
  sovs_detail::checkFinite(J, where, "model cJc", vpException::fatalError);
  sovs_detail::checkFinite(model.get_c_a_drift(), where, "model a_drift", vpException::fatalError);
  sovs_detail::checkFinite(M, where, "model M", vpException::fatalError);
  sovs_detail::checkFinite(model.get_h(), where, "model h", vpException::fatalError);
  sovs_detail::checkFinite(model.get_friction(), where, "model friction", vpException::fatalError);

  const bool vis = visibility && n_vis_rows > 0;
  const int nv1 = n + (vis ? 1 : 0), m1 = 4 * n + n_vis_rows + (vis ? 1 : 0);
  const int col_v = n, col_h = nv1;
  const int nv2 = nv1 + 1, m2 = m1 + 1;

  // Cost: J^T J + epsilon I on delta, the slacks' quadratic weights; the slacks' linear penalties.
  H.setZero();
  for (int i = 0; i < n; ++i)
    for (int k = 0; k <= i; ++k) {
      const double v = J.col(i).dot(J.col(k));
      H(i, k) = H(k, i) = v;
    }
  for (int i = 0; i < n; ++i)
    H(i, i) += epsilon;
  g.setZero();
  if (vis) {
    H(col_v, col_v) = mu;
    g(col_v) = w_vis;
  }
  H(col_h, col_h) = mu;
  g(col_h) = w_hard;

  // Hard rows: the acceleration box, then the torque band.
  accelerationBox(q, dq);
  tau_ref.noalias() = M * ddq_ref;
  tau_ref += model.get_h();
  tau_ref += model.get_friction();
  C.setZero();
  for (int i = 0; i < n; ++i) {
    C(i, i) = 1.0;
    d(i) = box_lo(i) - ddq_ref(i);
    C(n + i, i) = -1.0;
    d(n + i) = ddq_ref(i) - box_hi(i);
    double lo = -tau_max(i), hi = tau_max(i);
    if (has_tau_last && std::isfinite(dtau_max(i))) {
      lo = std::max(lo, tau_last(i) - dt * dtau_max(i));
      hi = std::min(hi, tau_last(i) + dt * dtau_max(i));
    }
    C.row(2 * n + i).head(n) = M.row(i);
    d(2 * n + i) = lo - tau_ref(i);
    C.row(3 * n + i).head(n) = -M.row(i);
    d(3 * n + i) = tau_ref(i) - hi;
  }
  border_next = inf;
  if (vis) {
    visibilityRows(dq, ddq_ref, 4 * n, col_v);
    C(m1 - 1, col_v) = 1.0; // sigma_v >= 0
    d(m1 - 1) = 0.0;
  }
  for (int i = 0; i < m1; ++i)
    if (std::isnan(d(i)) || d(i) == inf)
      throw vpException(vpException::fatalError, "vpConstrainedJointMapping::compute: row %d has the bound %g", i,
                        d(i));
  sovs_detail::checkFinite(C.topRows(m1), where, "row", vpException::fatalError);

  // Everything that can throw is behind; from here the step is solved and committed.
  Status st = unconstrained;
  unsigned int active = 0;
  double sigma = 0.0;
  vpDualActiveSetQP::Status qs =
      qp.solve(H.topLeftCorner(nv1, nv1), g.head(nv1), C.topLeftCorner(m1, nv1), d.head(m1), x.head(nv1));
  if (qs == vpDualActiveSetQP::optimal) {
    for (int i = 0; i < m1 - (vis ? 1 : 0); ++i)
      active += qp.isActive(static_cast<unsigned int>(i)) ? 1u : 0u;
    if (vis && !qp.isActive(static_cast<unsigned int>(m1 - 1)))
      sigma = std::max(0.0, x(col_v));
    st = sigma > 0.0 ? relaxed : (active > 0 ? constrained : unconstrained);
    ddq_next = ddq_ref + x.head(n);
  } else {
    // The hard rows conflict: each divided by its norm and relaxed by sigma_h; the visibility rows as before.
    C_fb.setZero();
    for (int i = 0; i < 4 * n; ++i) {
      const double norm = C.row(i).head(n).norm();
      C_fb.row(i).head(n) = C.row(i).head(n) / norm;
      C_fb(i, col_h) = 1.0;
      d_fb(i) = d(i) / norm;
    }
    for (int i = 4 * n; i < m1; ++i) {
      C_fb.row(i).head(nv1) = C.row(i).head(nv1);
      d_fb(i) = d(i);
    }
    C_fb(m2 - 1, col_h) = 1.0; // sigma_h >= 0
    d_fb(m2 - 1) = 0.0;
    st = fallback;
    qs = qp_fb.solve(H.topLeftCorner(nv2, nv2), g.head(nv2), C_fb.topLeftCorner(m2, nv2), d_fb.head(m2), x.head(nv2));
    if (qs == vpDualActiveSetQP::optimal) {
      for (int i = 0; i < m2 - 1 - (vis ? 1 : 0); ++i)
        active += qp_fb.isActive(static_cast<unsigned int>(i)) ? 1u : 0u;
      if (vis && !qp_fb.isActive(static_cast<unsigned int>(m1 - 1)))
        sigma = std::max(0.0, x(col_v));
      ddq_next = ddq_ref + x.head(n);
    } else {
      for (int i = 0; i < n; ++i)
        ddq_next(i) = box_lo(i) <= box_hi(i) ? std::min(std::max(ddq_ref(i), box_lo(i)), box_hi(i))
                                             : 0.5 * (box_lo(i) + box_hi(i));
      active = 0;
    }
  }
  tau_next.noalias() = M * ddq_next;
  tau_next += model.get_h();
  tau_next += model.get_friction();
  if (!ddq_next.allFinite() || !tau_next.allFinite()) {
    // Only a model at the edge of overflow gets here: the reference itself, whose torque is finite when the model's
    // values are.
    ddq_next = ddq_ref;
    tau_next = tau_ref;
    st = fallback;
  }

  ddq_out.swap(ddq_next);
  tau_out.swap(tau_next);
  box_lo_out = box_lo;
  box_hi_out = box_hi;
  tau_last = tau_out;
  has_tau_last = true;
  last = {st, sigma, border_next, active};
  smallest_border = std::min(smallest_border, border_next);
  if (st != unconstrained)
    ++constrained_steps;
  if (st == relaxed || (st == fallback && sigma > 0.0))
    ++relaxed_steps;
  if (st == fallback)
    ++fallback_steps;
  if (ddq.size() != n)
    ddq.resize(n);
  if (tau.size() != n)
    tau.resize(n);
  ddq = ddq_out;
  tau = tau_out;
  return st;
}

vpColVector vpConstrainedJointMapping::compute(const vpColVector &q, const vpColVector &dq, const vpColVector &ddq_ref)
{
  Eigen::VectorXd ddq, tau;
  compute(sovs::asEigen(q), sovs::asEigen(dq), sovs::asEigen(ddq_ref), ddq, tau);
  return sovs::toVisp(tau);
}
