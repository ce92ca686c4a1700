// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: second-order features and a vpServoSecondOrder task built from arbitrary bytes, then a few steps of
// the control law. A vpException is an accepted outcome. A defect is: a crash, a sanitizer report, another
// exception; a non-finite output (of the task, or of a feature's interaction matrix and its derivative) returned
// without an exception; and what the task accepts silently although issue 9 lists it as wrong: an error-derivative
// type outside the list, a desired feature of another type, a desired feature never built, no call to setGains()
// leaving zero gains. Input layout: see makeSeedCorpus.cpp.
#include <memory>
#include <vector>

#include <visp3/sovs/vpFeaturePointSecondOrder.h>
#include <visp3/sovs/vpFeatureQuaternion.h>
#include <visp3/sovs/vpFeatureTranslationSecondOrder.h>
#include <visp3/sovs/vpServoSecondOrder.h>

#include "fuzzInput.h"

namespace
{
const unsigned int maxFeatures = 4, maxSteps = 4;
// Feature kinds: quaternion cdRc and cRcd, translation cdMc, cMcd and cMo, image point.
const unsigned int nbKinds = 6;

std::unique_ptr<vpBasicFeatureSecondOrder> makeFeature(unsigned int kind)
{
  switch (kind) {
  case 0:
    return std::unique_ptr<vpBasicFeatureSecondOrder>(new vpFeatureQuaternion(vpFeatureQuaternion::cdRc));
  case 1:
    return std::unique_ptr<vpBasicFeatureSecondOrder>(new vpFeatureQuaternion(vpFeatureQuaternion::cRcd));
  case 2:
    return std::unique_ptr<vpBasicFeatureSecondOrder>(
        new vpFeatureTranslationSecondOrder(vpFeatureTranslationSecondOrder::cdMc));
  case 3:
    return std::unique_ptr<vpBasicFeatureSecondOrder>(
        new vpFeatureTranslationSecondOrder(vpFeatureTranslationSecondOrder::cMcd));
  case 4:
    return std::unique_ptr<vpBasicFeatureSecondOrder>(
        new vpFeatureTranslationSecondOrder(vpFeatureTranslationSecondOrder::cMo));
  default:
    return std::unique_ptr<vpBasicFeatureSecondOrder>(new vpFeaturePointSecondOrder);
  }
}

// How build() gave a feature its value.
enum Built { UNTOUCHED, BUILT, SET };

// Builds the feature with buildFrom(), sets it through its setters, or leaves it as constructed.
Built build(vpBasicFeatureSecondOrder &f, unsigned int kind, FuzzInput &in)
{
  const uint8_t how = in.byte();
  if (kind < 2) {
    vpFeatureQuaternion &q = static_cast<vpFeatureQuaternion &>(f);
    if (how % 3 == 0) {
      const double q0 = in.number(), q1 = in.number(), q2 = in.number(), q3 = in.number();
      q.buildFrom(q0, q1, q2, q3);
      return BUILT;
    }
    if (how % 3 == 1) {
      q.buildFrom(takePose(in));
      return BUILT;
    }
    return UNTOUCHED;
  }
  if (kind < 5) {
    vpFeatureTranslationSecondOrder &t = static_cast<vpFeatureTranslationSecondOrder &>(f);
    if (how % 4 == 0) {
      const double tx = in.number(), ty = in.number(), tz = in.number();
      double R[3][3];
      for (auto &row : R)
        for (double &r : row)
          r = in.number();
      t.buildFrom(tx, ty, tz, R);
      return BUILT;
    }
    if (how % 4 == 1) {
      t.buildFrom(takePose(in));
      return BUILT;
    }
    if (how % 4 == 2) {
      const double tx = in.number(), ty = in.number(), tz = in.number();
      t.set_t(tx, ty, tz);
      return SET;
    }
    return UNTOUCHED;
  }
  vpFeaturePointSecondOrder &p = static_cast<vpFeaturePointSecondOrder &>(f);
  if (how % 3 == 0) {
    const double x = in.number(), y = in.number(), Z = in.number();
    p.buildFrom(x, y, Z);
    return BUILT;
  }
  if (how % 3 == 1) {
    p.set_x(in.number());
    p.set_y(in.number());
    p.set_Z(in.number());
    return SET;
  }
  return UNTOUCHED;
}

// Most often of the task dimension, so that the values themselves get fuzzed.
vpColVector takeVector(FuzzInput &in, unsigned int usual_size)
{
  const uint8_t code = in.byte();
  vpColVector x(code < 240 ? usual_size : code - 240u);
  for (unsigned int i = 0; i < x.size(); ++i)
    x[i] = in.number();
  return x;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  FuzzInput in(data, size);
  // The features outlive the task, as addFeature() requires.
  std::vector<std::unique_ptr<vpBasicFeatureSecondOrder>> s, s_star;
  std::vector<unsigned int> kinds;
  bool desired_untouched = false, gains_set = false;
  vpServoSecondOrder task;
  try {
    const unsigned int n = 1 + in.byte() % maxFeatures;
    for (unsigned int i = 0; i < n; ++i) {
      const unsigned int kind = in.byte() % nbKinds;
      s.push_back(makeFeature(kind));
      kinds.push_back(kind);
      build(*s.back(), kind, in);
      // Bit 0: a desired feature is given; the others: its kind, which may differ from the current one's.
      const uint8_t desired = in.byte();
      const uint8_t select_code = in.byte();
      const unsigned int select =
          select_code == 0xff ? static_cast<unsigned int>(vpBasicFeature::FEATURE_ALL) : select_code;
      if (desired & 1) {
        const unsigned int desired_kind = (desired >> 1) % nbKinds;
        s_star.push_back(makeFeature(desired_kind));
        desired_untouched = build(*s_star.back(), desired_kind, in) == UNTOUCHED || desired_untouched;
        task.addFeature(*s.back(), *s_star.back(), select);
        if (desired_kind != kind)
          fuzzDefect("addFeature() accepted a desired feature of another type");
      } else {
        task.addFeature(*s.back(), select);
      }
    }

    const uint8_t settings = in.byte();
    if (settings & 1) {
      const double kp = in.number(), kd = in.number();
      task.setGains(kp, kd);
      gains_set = true;
    }
    if (settings & 2)
      task.setInteractionMatrixType(static_cast<vpServo::vpServoIteractionMatrixType>(in.byte() % 4));
    if (settings & 4) {
      // 0 to 5: the five types and one past them, inside the enumeration's range of values.
      const uint8_t type = in.byte() % 6;
      task.setErrorDerivative(static_cast<vpServoSecondOrder::vpErrorDerivativeType>(type), in.number());
      const int accepted = static_cast<int>(task.getErrorDerivativeType());
      if (accepted < 0 || accepted > static_cast<int>(vpServoSecondOrder::ERROR_DERIVATIVE_OBSERVER))
        fuzzDefect("setErrorDerivative() accepted the type " + std::to_string(accepted));
    }
    if (settings & 8)
      task.setDesiredFeatureRate(takeVector(in, task.getDimension()));
    if (settings & 16)
      task.setDesiredFeatureAcceleration(takeVector(in, task.getDimension()));

    const unsigned int steps = 1 + (settings >> 5) % maxSteps;
    vpColVector a;
    for (unsigned int k = 0; k < steps; ++k) {
      if (k > 0)
        for (size_t i = 0; i < s.size(); ++i)
          if (in.byte() & 1)
            build(*s[i], kinds[i], in);
      const vpColVector v = takeVector(in, 6);
      // The features' own outputs, as a caller of vpServo would use them.
      for (const auto &f : s)
        try {
          requireFinite(f->interaction(), "interaction()");
          requireFinite(f->interactionDerivative(v), "interactionDerivative()");
        } catch (const vpException &) {
        }
      if (k % 2 == 0)
        a = task.computeControlLaw(v);
      else
        task.computeControlLaw(v, a);
      requireFinite(a, "computeControlLaw(): a");
      if (!gains_set && task.getKp() == 0. && task.getKd() == 0.)
        fuzzDefect("computeControlLaw() ran without setGains(), with zero gains");
      if (desired_untouched)
        fuzzDefect("computeControlLaw() used a desired feature that was never built");
      requireFinite(task.getError(), "getError()");
      requireFinite(task.getErrorDerivative(), "getErrorDerivative()");
      requireFinite(task.getInteractionMatrix(), "getInteractionMatrix()");
      requireFinite(task.getInteractionMatrixDerivative(), "getInteractionMatrixDerivative()");
    }
  } catch (const vpException &) {
  }
  return 0;
}
