// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>
#include <iostream>
#include <typeinfo>

#include <visp3/core/vpException.h>
#include <visp3/sovs/vpBasicFeatureSecondOrder.h>
#include <visp3/sovs/vpEigenViSP.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "vpFeatureCheck.h"

namespace
{
typedef Eigen::Matrix<double, Eigen::Dynamic, 6> MatrixX6;
typedef vpBasicFeatureSecondOrder::Twist Twist;

// The four blocks of computeInteractionWithDesiredMotion(), in its order.
enum Block { L_s, L_s_dot, L_s_cd, L_s_cd_dot };

// L_s (which = L_s) or L_s_dot of computeInteraction() as a vpMatrix.
vpMatrix cameraBlock(const vpBasicFeatureSecondOrder &f, const Twist &v, unsigned int select, Block which)
{
  const unsigned int n = f.getDimension(select);
  MatrixX6 L(n, 6), L_dot(n, 6);
  f.computeInteraction(v, select, L, L_dot);
  return sovs::toVisp(which == L_s ? L : L_dot);
}

// One block of computeInteractionWithDesiredMotion() as a vpMatrix.
vpMatrix movingBlock(const vpBasicFeatureSecondOrder &f, const Twist &v, const Twist &v_cd, unsigned int select,
                     Block which)
{
  const unsigned int n = f.getDimension(select);
  MatrixX6 blocks[4] = {MatrixX6(n, 6), MatrixX6(n, 6), MatrixX6(n, 6), MatrixX6(n, 6)};
  f.computeInteractionWithDesiredMotion(v, v_cd, select, blocks[L_s], blocks[L_s_dot], blocks[L_s_cd],
                                        blocks[L_s_cd_dot]);
  return sovs::toVisp(blocks[which]);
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
  return cameraBlock(*this, Twist::Zero(), select, L_s);
}

vpMatrix vpBasicFeatureSecondOrder::interactionDerivative(const vpColVector &v, unsigned int select)
{
  return cameraBlock(*this, toTwist(v, "vpBasicFeatureSecondOrder::interactionDerivative", "v"), select, L_s_dot);
}

vpMatrix vpBasicFeatureSecondOrder::interactionDerivative(const vpColVector &v, const vpColVector &v_cd,
                                                          unsigned int select)
{
  const char *where = "vpBasicFeatureSecondOrder::interactionDerivative";
  const Twist tw = toTwist(v, where, "v");
  return movingBlock(*this, tw, toTwist(v_cd, where, "v_cd"), select, L_s_dot);
}

vpMatrix vpBasicFeatureSecondOrder::interactionDesiredFrame(unsigned int select)
{
  return movingBlock(*this, Twist::Zero(), Twist::Zero(), select, L_s_cd);
}

vpMatrix vpBasicFeatureSecondOrder::interactionDesiredFrameDerivative(const vpColVector &v, const vpColVector &v_cd,
                                                                      unsigned int select)
{
  const char *where = "vpBasicFeatureSecondOrder::interactionDesiredFrameDerivative";
  const Twist tw = toTwist(v, where, "v");
  return movingBlock(*this, tw, toTwist(v_cd, where, "v_cd"), select, L_s_cd_dot);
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
  return sovs_detail::toVector6(v, where, name);
}

void vpBasicFeatureSecondOrder::resetComponents(unsigned int dim, unsigned int parameters)
{
  dim_s = dim;
  nbParameters = parameters;
  s.resize(dim_s, true);
  if (flags == nullptr)
    flags = new bool[nbParameters];
  for (unsigned int i = 0; i < nbParameters; ++i)
    flags[i] = false;
}

void vpBasicFeatureSecondOrder::selectRows(const ConstInteractionBlock &full, unsigned int select,
                                           InteractionBlock rows) const
{
  // Every component of a 3D feature kept (the common case): one fixed-size block copy, not a test per row.
  if (full.rows() == 3 && rows.rows() == 3 && keepsAll(select)) {
    rows.topRows<3>() = full.topRows<3>();
    return;
  }
  Eigen::Index row = 0;
  for (unsigned int i = 0; i < dim_s; ++i)
    if (FEATURE_LINE[i] & select)
      rows.row(row++) = full.row(i);
}

bool vpBasicFeatureSecondOrder::keepsAll(unsigned int select) const
{
  for (unsigned int i = 0; i < dim_s; ++i)
    if (!(FEATURE_LINE[i] & select))
      return false;
  return true;
}

void vpBasicFeatureSecondOrder::printSelected(unsigned int select, const char *const names[]) const
{
  for (unsigned int i = 0; i < dim_s; ++i)
    if (FEATURE_LINE[i] & select)
      std::cout << "  " << names[i] << " = " << s[i];
  std::cout << std::endl;
}

void vpBasicFeatureSecondOrder::display(const vpCameraParameters &, const vpImage<unsigned char> &, const vpColor &,
                                        unsigned int) const
{
}

void vpBasicFeatureSecondOrder::display(const vpCameraParameters &, const vpImage<vpRGBa> &, const vpColor &,
                                        unsigned int) const
{
}
