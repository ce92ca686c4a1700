// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <typeinfo>

#include <visp3/core/vpException.h>
#include <visp3/sovs/vpBasicFeatureSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

namespace
{
typedef Eigen::Matrix<double, Eigen::Dynamic, 6> MatrixX6;

vpMatrix toVisp(const MatrixX6 &M)
{
  vpMatrix out(static_cast<unsigned int>(M.rows()), 6);
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < 6; ++j)
      out[static_cast<unsigned int>(i)][static_cast<unsigned int>(j)] = M(i, j);
  return out;
}
} // namespace

vpBasicFeatureSecondOrder::vpBasicFeatureSecondOrder() : vpBasicFeature() {}

vpBasicFeatureSecondOrder::vpBasicFeatureSecondOrder(const vpBasicFeatureSecondOrder &f) : vpBasicFeature(f) {}

vpBasicFeatureSecondOrder &vpBasicFeatureSecondOrder::operator=(const vpBasicFeatureSecondOrder &f)
{
  vpBasicFeature::operator=(f);
  return *this;
}

vpBasicFeatureSecondOrder::~vpBasicFeatureSecondOrder()
{
  for (vpServoSecondOrder *task : tasks)
    task->forgetFeature(this);
}

vpMatrix vpBasicFeatureSecondOrder::interaction(unsigned int select)
{
  const unsigned int n = getDimension(select);
  MatrixX6 L(n, 6), L_dot(n, 6);
  computeInteraction(Twist::Zero(), select, L, L_dot);
  return toVisp(L);
}

vpMatrix vpBasicFeatureSecondOrder::interactionDerivative(const vpColVector &v, unsigned int select)
{
  const Twist tw = toTwist(v, "vpBasicFeatureSecondOrder::interactionDerivative", "v");
  const unsigned int n = getDimension(select);
  MatrixX6 L(n, 6), L_dot(n, 6);
  computeInteraction(tw, select, L, L_dot);
  return toVisp(L_dot);
}

vpMatrix vpBasicFeatureSecondOrder::interactionDerivative(const vpColVector &v, const vpColVector &v_cd,
                                                          unsigned int select)
{
  const Twist tw = toTwist(v, "vpBasicFeatureSecondOrder::interactionDerivative", "v");
  const Twist tw_cd = toTwist(v_cd, "vpBasicFeatureSecondOrder::interactionDerivative", "v_cd");
  const unsigned int n = getDimension(select);
  MatrixX6 L(n, 6), L_dot(n, 6), L_cd(n, 6), L_cd_dot(n, 6);
  computeInteractionWithDesiredMotion(tw, tw_cd, select, L, L_dot, L_cd, L_cd_dot);
  return toVisp(L_dot);
}

vpMatrix vpBasicFeatureSecondOrder::interactionDesiredFrame(unsigned int select)
{
  const unsigned int n = getDimension(select);
  MatrixX6 L(n, 6), L_dot(n, 6), L_cd(n, 6), L_cd_dot(n, 6);
  computeInteractionWithDesiredMotion(Twist::Zero(), Twist::Zero(), select, L, L_dot, L_cd, L_cd_dot);
  return toVisp(L_cd);
}

vpMatrix vpBasicFeatureSecondOrder::interactionDesiredFrameDerivative(const vpColVector &v, const vpColVector &v_cd,
                                                                      unsigned int select)
{
  const Twist tw = toTwist(v, "vpBasicFeatureSecondOrder::interactionDesiredFrameDerivative", "v");
  const Twist tw_cd = toTwist(v_cd, "vpBasicFeatureSecondOrder::interactionDesiredFrameDerivative", "v_cd");
  const unsigned int n = getDimension(select);
  MatrixX6 L(n, 6), L_dot(n, 6), L_cd(n, 6), L_cd_dot(n, 6);
  computeInteractionWithDesiredMotion(tw, tw_cd, select, L, L_dot, L_cd, L_cd_dot);
  return toVisp(L_cd_dot);
}

void vpBasicFeatureSecondOrder::computeInteractionWithDesiredMotion(const Twist &v, const Twist &, unsigned int select,
                                                                    InteractionBlock L, InteractionBlock L_dot,
                                                                    InteractionBlock L_cd,
                                                                    InteractionBlock L_cd_dot) const
{
  computeInteraction(v, select, L, L_dot);
  L_cd.setZero();
  L_cd_dot.setZero();
}

bool vpBasicFeatureSecondOrder::hasSameTypeAs(const vpBasicFeatureSecondOrder &other) const
{
  return typeid(*this) == typeid(other);
}

void vpBasicFeatureSecondOrder::selectedValues(unsigned int select, double *values) const
{
  unsigned int k = 0;
  for (unsigned int i = 0; i < dim_s; ++i)
    if (FEATURE_LINE[i] & select)
      values[k++] = s[i];
}

bool vpBasicFeatureSecondOrder::isInitialized() const
{
  if (flags == nullptr)
    return false;
  for (unsigned int i = 0; i < nbParameters; ++i)
    if (!flags[i])
      return false;
  return true;
}

void vpBasicFeatureSecondOrder::checkInitialized(const char *where) const
{
  // vpServo::addFeature(s) stands for s* = 0 with s.duplicate() then init(), which clears the flags; the init() state
  // is that zero feature, and ViSP's own features skip their check for it in the same way.
  if (deallocate == vpBasicFeature::vpServo)
    return;
  if (!isInitialized())
    throw vpException(vpException::notInitialized, "%s: the feature was never built; call buildFrom() before using it",
                      where);
}

vpBasicFeatureSecondOrder::Twist vpBasicFeatureSecondOrder::toTwist(const vpColVector &v, const char *where,
                                                                    const char *name)
{
  if (v.size() != 6)
    throw vpException(vpException::dimensionError, "%s: the twist %s must have 6 components (v, w), got %u", where,
                      name, v.size());
  Twist tw;
  for (unsigned int i = 0; i < 6; ++i) {
    if (!std::isfinite(v[i]))
      throw vpException(vpException::badValue, "%s: %s[%u] is not finite (%g)", where, name, i, v[i]);
    tw[i] = v[i];
  }
  return tw;
}
