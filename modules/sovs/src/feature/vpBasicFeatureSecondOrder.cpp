#include <cmath>

#include <visp3/sovs/vpBasicFeatureSecondOrder.h>
#include <visp3/visual_features/vpFeatureException.h>

vpBasicFeatureSecondOrder::vpBasicFeatureSecondOrder() : vpBasicFeature() {}

vpMatrix vpBasicFeatureSecondOrder::interaction(unsigned int select)
{
  const unsigned int n = getDimension(select);
  Eigen::Matrix<double, Eigen::Dynamic, 6> L(n, 6), L_dot(n, 6);
  computeInteraction(Twist::Zero(), select, L, L_dot);
  vpMatrix Lv(n, 6);
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = 0; j < 6; ++j)
      Lv[i][j] = L(i, j);
  return Lv;
}

vpMatrix vpBasicFeatureSecondOrder::interactionDerivative(const vpColVector &v, unsigned int select)
{
  const Twist tw = toTwist(v);
  const unsigned int n = getDimension(select);
  Eigen::Matrix<double, Eigen::Dynamic, 6> L(n, 6), L_dot(n, 6);
  computeInteraction(tw, select, L, L_dot);
  vpMatrix Ld(n, 6);
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int j = 0; j < 6; ++j)
      Ld[i][j] = L_dot(i, j);
  return Ld;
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

void vpBasicFeatureSecondOrder::checkInitialized(const char *feature_name) const
{
  // vpServo::addFeature(s) stands for s* = 0 with s.duplicate() then init(), which clears the flags; the init() state
  // is that zero feature, and ViSP's own features skip their check for it in the same way.
  if (deallocate == vpBasicFeature::vpServo)
    return;
  if (!isInitialized())
    throw vpFeatureException(vpFeatureException::notInitializedError,
                             "%s: the feature was never built; call buildFrom() before using it", feature_name);
}

vpBasicFeatureSecondOrder::Twist vpBasicFeatureSecondOrder::toTwist(const vpColVector &v)
{
  if (v.size() != 6)
    throw vpFeatureException(vpFeatureException::sizeMismatchError,
                             "the camera twist must have 6 components (v, w), got %u", v.size());
  Twist tw;
  for (unsigned int i = 0; i < 6; ++i) {
    if (!std::isfinite(v[i]))
      throw vpFeatureException(vpFeatureException::badInitializationError,
                               "the camera twist component %u is not finite (%g)", i, v[i]);
    tw[i] = v[i];
  }
  return tw;
}
