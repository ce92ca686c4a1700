# SPDX-License-Identifier: GPL-3.0-or-later
"""The task, the integrator, the first-order baselines, the pose filter and the observer against closed forms."""
import numpy as np
import pytest

import sovs
from support import exp_twist, random_pose, raises_visp

S = sovs.ServoSecondOrder
T = sovs.FeatureTranslationSecondOrder
Q = sovs.FeatureQuaternion


def pbvs(kp=11.56, kd=6.8):
    t, q, task = T(T.cdMc), Q(Q.cdRc), S()
    task.addFeature(t)
    task.addFeature(q)
    task.setGains(kp, kd)
    return t, q, task


def test_control_law_is_eq_20():
    # a = L^+ (-kp e - kd e_dot - L_dot v) - [v x w; 0], with e_dot = L v (the default estimate).
    rng = np.random.default_rng(5)
    t, q, task = pbvs()
    for _ in range(5):
        M, v = random_pose(rng), rng.normal(size=6) * 0.3
        t.buildFrom(M)
        q.buildFrom(M)
        a = task.computeControlLaw(v)
        L, L_dot, e = task.getInteractionMatrix(), task.getInteractionMatrixDerivative(), task.getError()
        np.testing.assert_allclose(e, np.r_[t.get_s(), q.get_s()], rtol=0, atol=1e-15)
        np.testing.assert_allclose(task.getErrorDerivative(), L @ v, rtol=0, atol=1e-14)
        expected = np.linalg.solve(L, -11.56 * e - 6.8 * L @ v - L_dot @ v) - np.r_[np.cross(v[:3], v[3:]), 0, 0, 0]
        np.testing.assert_allclose(a, expected, rtol=0, atol=1e-10)
        np.testing.assert_allclose(task.getPseudoInverse() @ L, np.eye(6), atol=1e-10)
    assert task.getRank() == 6 and task.getDimension() == 6
    assert (task.getKp(), task.getKd()) == (11.56, 6.8)
    assert task.getErrorDerivativeType() == S.ERROR_DERIVATIVE_LV


def test_error_derivative_estimators():
    rng = np.random.default_rng(12)
    M1 = random_pose(rng)
    v = np.array([0.1, -0.2, 0.1, 0.3, 0.1, -0.2])
    M2 = M1 @ exp_twist(v, 0.05)
    # Finite difference: (e_k - e_{k-1}) / dt from the second call on.
    t, q, task = pbvs()
    task.setErrorDerivative(S.ERROR_DERIVATIVE_FINITE_DIFFERENCE, 0.05)
    for M in (M1, M2):
        t.buildFrom(M)
        q.buildFrom(M)
        task.computeControlLaw(v)
        e = task.getError() if M is M1 else (task.getError() - e) / 0.05
    np.testing.assert_allclose(task.getErrorDerivative(), e, rtol=0, atol=1e-12)
    with raises_visp(sovs.VispException.badValue, "vpServoSecondOrder::setErrorDerivative", "dt = -1"):
        task.setErrorDerivative(S.ERROR_DERIVATIVE_FINITE_DIFFERENCE, -1.0)
    # From the motion: e_dot = L v + L_cd v*; a desired frame moving with the camera on it leaves e_dot = 0.
    t, q, task = pbvs()
    task.setErrorDerivative(S.ERROR_DERIVATIVE_FROM_MOTION)
    task.setDesiredCameraMotion(v, np.zeros(6))
    assert task.hasDesiredCameraMotion()
    t.buildFrom(np.eye(4))
    q.buildFrom(np.eye(4))
    task.computeControlLaw(v)
    np.testing.assert_allclose(task.getErrorDerivative(), 0.0, atol=1e-15)
    with raises_visp(sovs.VispException.dimensionError, "vpServoSecondOrder::setDesiredCameraMotion"):
        task.setDesiredCameraMotion(np.zeros(5), np.zeros(6))


def test_free_camera_converges_with_the_pd_dynamics():
    # Camera moved by the integrated twist: the error follows e_ddot = -kp e - kd e_dot, critically damped for
    # kd^2 = 4 kp: the double pole at -3.4 leaves (1 + 3.4 t) exp(-3.4 t) = 1.8e-5 of |e(0)| at 4 s, below the bound
    # of 1e-4 unless the law or the integration is wrong.
    bMc, bMcd = sovs.PaperScene.tableI_bMc0(), sovs.PaperScene.tableI_bMcd()
    t, q, task = pbvs()
    integ = sovs.CameraVelocityIntegrator()
    dt = 0.001
    e0 = None
    for k in range(4001):
        cdMc = np.linalg.inv(bMcd) @ bMc
        t.buildFrom(cdMc)
        q.buildFrom(cdMc)
        a = task.computeControlLaw(integ.getVelocity())
        e0 = np.linalg.norm(task.getError()) if e0 is None else e0
        v_prev = integ.getVelocity()
        v = integ.integrate(a, dt)
        bMc = bMc @ exp_twist((v_prev + v) / 2, dt)
    assert np.linalg.norm(task.getError()) < 1e-4 * e0


def test_integrator_is_exact_without_rotation_and_heun_otherwise():
    i = sovs.CameraVelocityIntegrator(np.array([0.1, 0, 0, 0, 0, 0]))
    a = np.array([1.0, 2.0, 3.0, 0, 0, 0])
    np.testing.assert_allclose(i.integrate(a, 0.1), [0.2, 0.2, 0.3, 0, 0, 0], atol=1e-15)
    # v_dot = a + [v x w; 0]: one Heun step by hand.
    v0, a, dt = np.array([0.3, -0.1, 0.2, 0.5, -0.4, 0.2]), np.array([0.1, 0.2, -0.3, 0.4, 0.1, 0.2]), 0.01
    f = lambda v: a + np.r_[np.cross(v[:3], v[3:]), 0, 0, 0]  # noqa: E731
    k1 = f(v0)
    k2 = f(v0 + dt * k1)
    i.reset(v0)
    np.testing.assert_allclose(i.integrate(a, dt), v0 + dt / 2 * (k1 + k2), rtol=0, atol=1e-15)
    i.reset()
    np.testing.assert_array_equal(i.getVelocity(), np.zeros(6))


def test_first_order_baselines_are_eqs_27_and_28():
    servo = sovs.Servo()
    servo.setServo(sovs.Servo.EYEINHAND_CAMERA)
    servo.setInteractionMatrixType(sovs.Servo.CURRENT)
    servo.setLambda(2.35)
    t, q = T(T.cdMc), Q(Q.cdRc)
    servo.addFeature(t)
    servo.addFeature(q)
    M = random_pose(np.random.default_rng(2))
    t.buildFrom(M)
    q.buildFrom(M)
    v_law = servo.computeControlLaw()
    fo = sovs.ServoFirstOrderAcceleration(servo, 8.0)
    v_c = np.array([0.1, 0.2, -0.1, 0.3, -0.2, 0.1])
    a = fo.computeControlLaw(v_c)
    np.testing.assert_allclose(fo.getVelocity(), v_law, rtol=0, atol=1e-14)
    np.testing.assert_allclose(a, 8.0 * (v_law - v_c) - np.r_[np.cross(v_c[:3], v_c[3:]), 0, 0, 0], atol=1e-13)
    # FOFF: the numerical derivative of the law's twist (zero at the first call) is added.
    ff = sovs.ServoFirstOrderAcceleration(servo, 8.0)
    ff.setFeedForward(True, 0.05)
    ff.computeControlLaw(v_c)
    np.testing.assert_array_equal(ff.getFeedForward(), np.zeros(6))
    M2 = M @ exp_twist(v_law, 0.05)
    t.buildFrom(M2)
    q.buildFrom(M2)
    v1 = fo.getVelocity()
    a2 = ff.computeControlLaw(v_c)
    v2 = ff.getVelocity()
    np.testing.assert_allclose(ff.getFeedForward(), (v2 - v1) / 0.05, atol=1e-12)
    np.testing.assert_allclose(a2, (v2 - v1) / 0.05 + 8.0 * (v2 - v_c) - np.r_[np.cross(v_c[:3], v_c[3:]), 0, 0, 0],
                               atol=1e-11)
    assert ff.hasFeedForward() and not fo.hasFeedForward() and fo.getGamma() == 8.0


def test_pose_filter_takes_the_first_measurement_and_follows_the_camera():
    f = sovs.PoseFilter(sovs.PoseFilter.STATIC_OBJECT)
    assert not f.isInitialized()
    cMo = random_pose(np.random.default_rng(9))
    np.testing.assert_allclose(f.correct(cMo), cMo, atol=1e-12)
    # A static object seen from a camera moving at v for dt: cMo becomes exp(v dt)^-1 cMo (to second order in dt).
    v, dt = np.array([0.1, 0, 0.05, 0, 0.1, 0]), 0.01
    f.predict(v, np.zeros(6), dt)
    np.testing.assert_allclose(f.get_cMo(), np.linalg.inv(exp_twist(v, dt)) @ cMo, atol=1e-6)
    with raises_visp(sovs.VispException.dimensionError, "vpPoseFilter::predict"):
        f.predict(np.zeros(5), np.zeros(6), dt)


def test_observer_gain_places_the_poles():
    # The eigenvalues of (I - K C) A are exp(s_i T), s_i the third-order Butterworth pattern of radius omega_o.
    w, T_ = 15.0, 0.05
    K = sovs.ErrorObserver.gain(w, T_)
    A = np.array([[1, T_, T_**2 / 2], [0, 1, T_], [0, 0, 1]])
    C = np.array([[1.0, 0, 0]])
    z = np.sort_complex(np.linalg.eigvals((np.eye(3) - np.outer(K, C)) @ A))
    s = w * np.array([-1, np.exp(2j * np.pi / 3), np.exp(-2j * np.pi / 3)])
    np.testing.assert_allclose(z, np.sort_complex(np.exp(s * T_)), atol=1e-12)
    o = sovs.ErrorObserver(w, T_)
    np.testing.assert_array_equal(o.getGain(), K)
    # A ramp e = 0.1 + 0.5 t is followed exactly (no disturbance, no input).
    o.initialize(np.array([0.1]), np.array([0.5]))
    for k in range(1, 5):
        o.update(np.array([0.1 + 0.5 * k * T_]))
    assert o.getErrorDerivative()[0] == pytest.approx(0.5, abs=1e-12)
    view = o.getError()
    assert not view.flags.writeable  # a view of the observer's state
    o.update(np.array([0.1 + 0.5 * 5 * T_]))
    assert view[0] == pytest.approx(0.1 + 0.5 * 5 * T_, abs=1e-12)


def test_pbvs_velocity_controller_joint_output_is_the_pseudo_inverse_within_the_limits():
    gen3 = sovs.ArmDescription.gen3()
    robot, model = sovs.SimulatorMujocoArm(gen3), sovs.MujocoArmModel(gen3)
    q = robot.setCameraPose(sovs.PaperScene.tableII_bMc0(), model.getKeyframe(gen3.home_keyframe))
    P = sovs.PBVSVelocityController
    cdMo = np.linalg.inv(sovs.PaperScene.tableII_bMcd()) @ sovs.PaperScene.tableII_bMo()
    cMo = np.linalg.inv(sovs.PaperScene.tableII_bMc0()) @ sovs.PaperScene.tableII_bMo()
    servo = P(P.SECOND_ORDER, P.TRANSLATION_CDMC, cdMo)
    servo.setGains(4.5, 2.0 * np.sqrt(4.5))
    with raises_visp(sovs.VispException.notInitialized, "vpPBVSVelocityController::computeJointVelocity"):
        servo.computeJointVelocity(q)
    command = sovs.ConstrainedVelocityCommand(model, 0.05)
    servo.setConstrainedCommand(command)
    v = servo.update(cMo, np.zeros(6), 0.05)
    dq = servo.computeJointVelocity(q)
    model.update(q, np.zeros(7))
    np.testing.assert_allclose(dq, np.linalg.pinv(model.get_cJc()) @ v, atol=1e-9)
    np.testing.assert_allclose(servo.getJointVelocity(), dq, atol=0)
    # A speed limit below the command: every joint within it.
    limit = 0.5 * np.max(np.abs(dq))
    command.setJointLimits(np.full(7, -np.inf), np.full(7, np.inf), np.full(7, limit))
    servo.setJointVelocity(np.zeros(7))
    assert np.all(np.abs(servo.computeJointVelocity(q)) <= limit + 1e-9)
    with raises_visp(sovs.VispException.dimensionError, "vpPBVSVelocityController::computeJointVelocity",
                     "q has size 6"):
        servo.computeJointVelocity(np.zeros(6))
