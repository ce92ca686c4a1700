// SPDX-License-Identifier: GPL-3.0-or-later
#include <cmath>

#include <visp3/core/vpException.h>
#include <visp3/sovs/vpPBVSVelocityController.h>

#include <visp3/sovs/vpEigenViSP.h>

#include "../feature/vpFeatureCheck.h"

vpPBVSVelocityController::vpPBVSVelocityController(vpLawType law_, vpTranslationType translation_,
                                                   const vpHomogeneousMatrix &cdMo_)
    : law(law_), translation(translation_),
      t(translation_ == TRANSLATION_CMO ? vpFeatureTranslationSecondOrder::cMo : vpFeatureTranslationSecondOrder::cdMc),
      t_star(t.getFeatureTranslationType()), q(vpFeatureQuaternion::cdRc), q_star(vpFeatureQuaternion::cdRc),
      tau_stop(0.2), gainsSet(false), braking(false), filtered(false), v(6, 0.), e(6, 0.), a(6, 0.),
      constrained(nullptr), dq_joint()
{
  if (law != FIRST_ORDER && law != SECOND_ORDER)
    throw vpException(vpException::badValue,
                      "vpPBVSVelocityController::vpPBVSVelocityController: the law type %d is not FIRST_ORDER (0) or "
                      "SECOND_ORDER (1)",
                      static_cast<int>(law));
  if (translation != TRANSLATION_CDMC && translation != TRANSLATION_CMO)
    throw vpException(vpException::badValue,
                      "vpPBVSVelocityController::vpPBVSVelocityController: the translation type %d is not "
                      "TRANSLATION_CDMC (0) or TRANSLATION_CMO (1)",
                      static_cast<int>(translation));
  setDesiredPose(cdMo_);
  buildFeatures(cdMo_); // at the goal until the first measurement
  if (law == FIRST_ORDER) {
    fo.setServo(vpServo::EYEINHAND_CAMERA);
    fo.setInteractionMatrixType(vpServo::CURRENT);
    fo.addFeature(t, t_star);
    fo.addFeature(q, q_star);
  } else {
    so.addFeature(t, t_star);
    so.addFeature(q, q_star);
  }
}

void vpPBVSVelocityController::setDesiredPose(const vpHomogeneousMatrix &cdMo_)
{
  cdMo = cdMo_;
  q_star.buildFrom(1., 0., 0., 0.);
  if (translation == TRANSLATION_CMO)
    t_star.buildFrom(cdMo);
  else
    t_star.buildFrom(vpHomogeneousMatrix());
}

void vpPBVSVelocityController::setGains(double kp, double kd)
{
  if (law == FIRST_ORDER) {
    if (!std::isfinite(kp) || kp < 0.)
      throw vpException(vpException::badValue, "vpPBVSVelocityController::setGains: kp = %g must be finite and >= 0",
                        kp);
    fo.setLambda(kp);
  } else {
    so.setGains(kp, kd);
  }
  gainsSet = true;
}

void vpPBVSVelocityController::setErrorDerivative(vpServoSecondOrder::vpErrorDerivativeType type, double dt)
{
  so.setErrorDerivative(type, dt);
}

void vpPBVSVelocityController::setPoseFilter(bool enable)
{
  filtered = enable;
  filter.reset();
}

void vpPBVSVelocityController::setStopTimeConstant(double tau)
{
  if (!std::isfinite(tau) || tau <= 0.)
    throw vpException(vpException::badValue,
                      "vpPBVSVelocityController::setStopTimeConstant: the time constant tau = %g s must be > 0", tau);
  tau_stop = tau;
}

void vpPBVSVelocityController::buildFeatures(const vpHomogeneousMatrix &cMo)
{
  const vpHomogeneousMatrix cdMc = cdMo * cMo.inverse();
  if (translation == TRANSLATION_CMO)
    t.buildFrom(cMo);
  else
    t.buildFrom(cdMc);
  q.buildFrom(cdMc);
}

const vpColVector &vpPBVSVelocityController::update(const vpHomogeneousMatrix &cMo, const vpColVector &v_measured,
                                                    double dt)
{
  if (!std::isfinite(dt) || dt <= 0.)
    throw vpException(vpException::badValue, "vpPBVSVelocityController::update: dt = %g s must be > 0", dt);
  if (law == SECOND_ORDER && !gainsSet)
    throw vpException(vpException::notInitialized,
                      "vpPBVSVelocityController::update: the gains were never set; call setGains(kp, kd) first");
  // The command, error and acceleration are committed at the end; a failure in between restarts the estimators that
  // may have moved (the documented reset).
  vpColVector v_new, e_new, a_new(6, 0.);
  try {
    buildFeatures(filtered ? filter.correct(cMo) : cMo);
    if (law == FIRST_ORDER) {
      v_new = fo.computeControlLaw();
      e_new = fo.getError();
      sovs_detail::checkFinite(sovs::asEigen(v_new), "vpPBVSVelocityController::update", "the FO velocity v",
                               vpException::fatalError);
      if (filtered)
        filter.predict(v_new, a_new, dt);
    } else {
      if (braking)
        so.resetErrorDerivative();
      so.computeControlLaw(v_measured, a_new);
      e_new = so.getError();
      if (filtered)
        filter.predict(v_measured, a_new, dt);
      v_new = integrator.integrate(a_new, dt);
    }
  } catch (...) {
    filter.reset();
    so.resetErrorDerivative();
    throw;
  }
  v = v_new;
  e = e_new;
  a = a_new;
  braking = false;
  return v;
}

const vpColVector &vpPBVSVelocityController::updateWithoutMeasurement(double dt)
{
  if (!std::isfinite(dt) || dt <= 0.)
    throw vpException(vpException::badValue,
                      "vpPBVSVelocityController::updateWithoutMeasurement: dt = %g s must be > 0", dt);
  v *= std::exp(-dt / tau_stop);
  a = 0.;
  filter.reset();
  integrator.reset(v);
  braking = true;
  return v;
}

void vpPBVSVelocityController::setConstrainedCommand(vpConstrainedVelocityCommand *command)
{
  constrained = command;
  dq_joint = command ? vpColVector(command->nq(), 0.) : vpColVector();
}

void vpPBVSVelocityController::setJointVelocity(const vpColVector &dq)
{
  if (!constrained)
    throw vpException(vpException::notInitialized,
                      "vpPBVSVelocityController::setJointVelocity: no constrained command; call "
                      "setConstrainedCommand() first");
  if (dq.size() != constrained->nq())
    throw vpException(vpException::dimensionError,
                      "vpPBVSVelocityController::setJointVelocity: dq has %u values, the arm has %u joints", dq.size(),
                      constrained->nq());
  for (unsigned int i = 0; i < dq.size(); ++i)
    if (!std::isfinite(dq[i]))
      throw vpException(vpException::badValue,
                        "vpPBVSVelocityController::setJointVelocity: dq[%u] = %g rad/s is not finite", i, dq[i]);
  dq_joint = dq;
}

const vpColVector &vpPBVSVelocityController::computeJointVelocity(const vpColVector &q_joint)
{
  return computeJointVelocity(q_joint, v);
}

const vpColVector &vpPBVSVelocityController::computeJointVelocity(const vpColVector &q_joint, const vpColVector &v_sent)
{
  if (!constrained)
    throw vpException(vpException::notInitialized,
                      "vpPBVSVelocityController::computeJointVelocity: no constrained command; call "
                      "setConstrainedCommand() first");
  vpColVector dq_next;
  try {
    dq_next = constrained->compute(q_joint, dq_joint, v_sent);
  } catch (const vpException &ex) {
    throw vpException(ex.getCode(), "vpPBVSVelocityController::computeJointVelocity: " + ex.getStringMessage());
  }
  // The camera follows the joint command: the SO law integrates on from the twist that command realises.
  const bool same_twist = v_sent.size() == v.size() && (v_sent - v).frobeniusNorm() == 0.;
  if (law == SECOND_ORDER && (constrained->getStatus() != vpConstrainedJointMapping::unconstrained || !same_twist))
    integrator.reset(sovs::toVisp(constrained->getCameraVelocity()));
  dq_joint = dq_next;
  return dq_joint;
}
