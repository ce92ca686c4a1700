# SPDX-License-Identifier: GPL-3.0-or-later
"""The simulated camera, the MuJoCo arm (model and plant, torque and velocity modes, limits) and computed torque
against closed forms and finite differences."""
import numpy as np
import pytest

import sovs
from support import exp_twist, raises_visp

E = sovs.VispException
gen3 = sovs.ArmDescription.gen3()


def placed():
    robot, model = sovs.SimulatorMujocoArm(gen3), sovs.MujocoArmModel(gen3)
    q = robot.setCameraPose(sovs.PaperScene.tableI_bMc0(), model.getKeyframe(gen3.home_keyframe))
    return robot, model, q


def test_simulator_camera_integrates_the_twist():
    cam = sovs.SimulatorCamera()
    cam.setSamplingTime(0.1)
    M0 = sovs.PaperScene.tableI_bMc0()
    cam.setPosition(M0)
    v = np.array([0.1, -0.2, 0.05, 0.1, 0.2, -0.1])
    cam.setVelocity(sovs.Robot.CAMERA_FRAME, v)
    np.testing.assert_allclose(cam.getPosition(), M0 @ exp_twist(v, 0.1), atol=1e-12)


def test_description_and_model():
    assert gen3.model_file.endswith(sovs.ArmDescription.gen3ModelName())
    assert gen3.camera_site == sovs.ArmDescription.gen3CameraSite()
    model = sovs.MujocoArmModel(gen3)
    assert model.nq() == 7 and model.getJointLowerLimits().shape == (7,)
    with raises_visp(E.ioError):
        sovs.MujocoArmModel("/nonexistent.xml", gen3.camera_site)
    with raises_visp(E.badValue, "nowhere"):
        model.getKeyframe("nowhere")


def test_camera_jacobian_against_central_differences():
    robot, model, q = placed()
    dq = np.array([0.3, -0.2, 0.1, 0.4, -0.3, 0.2, 0.1])
    model.update(q, dq)
    M0 = model.get_fMc()
    np.testing.assert_allclose(M0, model.computeCameraPose(q), atol=1e-15)
    np.testing.assert_allclose(M0, sovs.PaperScene.tableI_bMc0(), atol=1e-8)
    h = 1e-6
    Mp, Mm = model.computeCameraPose(q + h * dq), model.computeCameraPose(q - h * dq)
    R0 = M0[:3, :3]
    v = R0.T @ (Mp[:3, 3] - Mm[:3, 3]) / (2 * h)
    W = R0.T @ (Mp[:3, :3] - Mm[:3, :3]) / (2 * h)
    w = np.array([W[2, 1], W[0, 2], W[1, 0]])
    np.testing.assert_allclose(model.get_cJc() @ dq, np.r_[v, w], atol=1e-7)


def test_computed_torque_is_eqs_23_and_24():
    robot, model, q = placed()
    ct = sovs.ComputedTorque(model)
    ct.setNullSpaceDamping(0.0)
    dq = np.array([0.1, -0.1, 0.05, 0.2, -0.1, 0.1, 0.0])
    a = np.array([0.2, -0.1, 0.3, 0.5, -0.2, 0.1])
    tau = ct.compute(q, dq, a)
    ddq = ct.getJointAcceleration()
    # The camera gets the acceleration asked for (J ddq + drift = a), and tau = M ddq + h + friction.
    np.testing.assert_allclose(model.get_cJc() @ ddq + model.get_c_a_drift(), a, atol=1e-6)
    np.testing.assert_allclose(tau, model.get_M() @ ddq + model.get_h() + model.get_friction(), atol=1e-9)
    with raises_visp(E.dimensionError, "vpComputedTorque"):
        ct.compute(q[:6], dq, a)
    with raises_visp(E.badValue, "nan"):
        ct.compute(q, dq, np.array([np.nan, 0, 0, 0, 0, 0]))


def test_limit_aware_mapping_scales_the_acceleration():
    robot, model, q = placed()
    dq = np.zeros(7)
    free = sovs.ComputedTorque(model)
    tau_rest = free.compute(q, dq, np.zeros(6))  # gravity
    tau_max = np.abs(tau_rest) + 2.0  # 2 N m for the acceleration on every joint
    a = np.array([0.0, 0.0, 20.0, 0.0, 0.0, 0.0])
    tau_free = free.compute(q, dq, a)
    assert np.any(np.abs(tau_free) > tau_max)
    ct = sovs.ComputedTorque(model)
    ct.setLimits(np.full(7, 10.0), tau_max, 0.001)
    tau = ct.compute(q, dq, a)
    assert 0 < ct.getLastScale() < 1 and ct.getScaledSteps() == 1
    assert np.all(np.abs(tau) <= tau_max + 1e-9)
    # Scaled along its own direction, just enough: one joint on its limit.
    np.testing.assert_allclose(tau - tau_rest, ct.getLastScale() * (tau_free - tau_rest), atol=1e-9)
    assert np.max(np.abs(tau) - tau_max) == pytest.approx(0.0, abs=1e-9)
    with raises_visp(E.badValue):
        ct.setLimits(np.full(7, 10.0), np.full(7, -1.0), 0.001)


def test_torque_mode_realises_the_computed_acceleration():
    robot, model, q = placed()
    ct = sovs.ComputedTorque(model)
    a = np.array([0.1, 0.0, -0.1, 0.0, 0.2, 0.0])
    tau = ct.compute(robot.getJointPositions(), robot.getJointVelocities(), a)
    robot.setTorque(tau)
    robot.step()
    assert robot.getControlMode() == sovs.SimulatorMujocoArm.TORQUE_CONTROL
    # Same model in plant and controller: the plant's joint accelerations are those asked for, to the 1 ms step.
    np.testing.assert_allclose(robot.getJointAccelerations(), ct.getJointAcceleration(), rtol=0, atol=1e-3)
    with raises_visp(E.dimensionError, "vpSimulatorMujocoArm::setTorque", "size 6"):
        robot.setTorque(np.zeros(6))


def test_velocity_mode_and_limits():
    robot, model, q = placed()
    dq = np.array([0.2, 0.0, 0.0, 0.0, 0.0, 0.0, -0.2])
    robot.setVelocity(sovs.Robot.JOINT_STATE, dq)
    robot.step(200)
    assert robot.getControlMode() == sovs.SimulatorMujocoArm.JOINT_VELOCITY_CONTROL
    np.testing.assert_allclose(robot.getJointVelocities(), dq, atol=1e-2)
    # A speed limit below the command holds the joint at the limit, and the status says so.
    robot.setVelocityLimits(np.full(7, 0.1))
    robot.resetLimitStatus()
    robot.step(200)
    assert np.max(np.abs(robot.getJointVelocities())) <= 0.1 + 1e-6
    status = robot.getLimitStatus()
    assert status.velocity_clamp_steps > 0 and status.peak_velocity_ratio.shape == (7,)
    with raises_visp(E.badValue):
        robot.setVelocityLimits(np.full(7, -1.0))


def test_camera_velocity_mode():
    robot, model, q = placed()
    v = np.array([0.02, -0.01, 0.03, 0.05, 0.0, -0.05])
    robot.setVelocity(sovs.Robot.CAMERA_FRAME, v)
    robot.step(300)
    assert robot.getControlMode() == sovs.SimulatorMujocoArm.CAMERA_VELOCITY_CONTROL
    np.testing.assert_allclose(robot.getCameraVelocity(), v, atol=2e-3)
    with raises_visp(E.dimensionError):
        robot.setVelocity(sovs.Robot.CAMERA_FRAME, np.zeros(5))


def test_arm_descriptions_read_from_their_files():
    assert sovs.ArmDescription.names() == ["gen3", "ur5e", "panda"]
    expected = {"gen3": ("kinova_gen3.xml", 7), "ur5e": ("universal_robots_ur5e.xml", 6),
                "panda": ("franka_emika_panda.xml", 7)}
    for name, (file, nq) in expected.items():
        arm = sovs.ArmDescription.named(name)
        assert arm.model_file == f"{sovs.dataPath()}/{file}"
        assert arm.nq() == nq and len(arm.joints) == nq and arm.home.shape == (nq,)
        assert arm.viscous_friction.shape == (nq,) and arm.coulomb_friction.shape == (nq,)
        assert arm.torque_limits.shape == (nq,) and np.all(arm.torque_limits > 0)
        assert all(isinstance(d, str) for d in arm.defaults_taken)
        model = sovs.MujocoArmModel(arm)
        np.testing.assert_array_equal(model.getJointLowerLimits().shape, (nq,))
        # The camera site is the one the plant uses: its pose at home is the model's.
        np.testing.assert_allclose(model.computeCameraPose(arm.home),
                                   sovs.MujocoArmModel(arm.model_file, arm.camera_site).computeCameraPose(arm.home),
                                   rtol=0, atol=0)
    g = sovs.ArmDescription.named("gen3")
    assert (g.camera_site, g.hard_velocity_limits, g.home_keyframe) == (gen3.camera_site, gen3.hard_velocity_limits,
                                                                         gen3.home_keyframe)
    np.testing.assert_array_equal(g.home, sovs.MujocoArmModel(gen3).getKeyframe(gen3.home_keyframe))
    np.testing.assert_array_equal(g.velocityLimits("hard"), g.hard_speed_limits)
    np.testing.assert_array_equal(g.velocityLimits("none"), np.full(7, np.inf))
    f = sovs.ArmDescription.fromFile(g.model_file)
    assert f.joints == g.joints and f.camera_site == g.camera_site
    np.testing.assert_array_equal(f.home, g.home)
    p = sovs.ArmDescription.fromRobotOption(g.model_file)
    assert p.joints == g.joints


def test_arm_description_refusals_name_the_value():
    E = sovs.VispException
    with raises_visp(E.badValue, "vpArmDescription::named", '"ur6"', "gen3, ur5e, panda"):
        sovs.ArmDescription.named("ur6")
    with raises_visp(E.badValue, "vpArmDescription::fromRobotOption", '"kuka"'):
        sovs.ArmDescription.fromRobotOption("kuka")
    with raises_visp(E.ioError, "/no/such/arm.xml"):
        sovs.ArmDescription.fromFile("/no/such/arm.xml")
    with raises_visp(E.badValue, "no_such_site"):
        sovs.ArmDescription.fromFile(gen3.model_file, "no_such_site")
    with raises_visp(E.badValue, "bogus"):
        sovs.ArmDescription.named("gen3").velocityLimits("bogus")
    with pytest.raises(AttributeError):
        sovs.ArmDescription.named("gen3").joints = ["j"]  # read from the file, read-only


def test_qp_limits_mode_keeps_every_torque_within_its_limit():
    robot, model, q = placed()
    dq = np.zeros(7)
    free = sovs.ComputedTorque(model)
    tau_rest = free.compute(q, dq, np.zeros(6))  # gravity
    tau_max = np.abs(tau_rest) + 2.0
    a = np.array([0.0, 0.0, 20.0, 0.0, 0.0, 0.0])
    tau_free = free.compute(q, dq, a)
    assert np.any(np.abs(tau_free) > tau_max)
    qp = sovs.ConstrainedJointMapping(model, 0.001)
    qp.setTorqueLimits(tau_max)
    ct = sovs.ComputedTorque(model)
    ct.setConstrainedMapping(qp)
    ct.setLimitsMode(sovs.ComputedTorque.limitsQP)
    assert ct.getLimitsMode() == sovs.ComputedTorque.LimitsMode.limitsQP
    tau = ct.compute(q, dq, a)
    assert np.all(np.abs(tau) <= tau_max + 1e-9)
    assert qp.getStatus() == sovs.ConstrainedJointMapping.constrained and qp.getConstrainedSteps() == 1
    # The torque is that of the returned acceleration, (24) on the model.
    np.testing.assert_allclose(tau, model.get_M() @ ct.getJointAcceleration() + model.get_h() + model.get_friction(),
                               atol=1e-9)
    # Without a row active, the mapping gives the unconstrained acceleration itself.
    qp.setTorqueLimits(np.full(7, np.inf))
    np.testing.assert_allclose(ct.compute(q, dq, a), tau_free, atol=1e-9)
    assert qp.getStatus() == sovs.ConstrainedJointMapping.unconstrained


def test_constrained_mapping_refusals_name_the_value():
    robot, model, q = placed()
    qp = sovs.ConstrainedJointMapping(model, 0.001)
    with raises_visp(E.badValue, "vpConstrainedJointMapping"):
        sovs.ConstrainedJointMapping(model, -1.0)
    with raises_visp(E.badValue, "-1"):
        qp.setTorqueLimits(np.full(7, -1.0))
    with raises_visp(E.dimensionError, "vpConstrainedJointMapping"):
        qp.setTorqueLimits(np.ones(6))
    with raises_visp(E.dimensionError, "setObjectPoints", "2 columns"):
        qp.setObjectPoints(np.zeros((4, 2)))
    ct = sovs.ComputedTorque(model)
    with raises_visp(E.notInitialized, "vpComputedTorque::setLimitsMode"):
        ct.setLimitsMode(sovs.ComputedTorque.limitsQP)  # no mapping given
    assert ct.getLimitsMode() == sovs.ComputedTorque.limitsNone


def test_constrained_velocity_command_is_the_pseudo_inverse_within_the_limits():
    robot, model, q = placed()
    command = sovs.ConstrainedVelocityCommand(model, 0.05)
    assert command.nq() == 7 and command.getPeriod() == 0.05
    v = np.array([0.02, -0.01, 0.03, 0.1, -0.05, 0.08])
    dq = command.compute(q, np.zeros(7), v)
    assert command.getStatus() == sovs.ConstrainedJointMapping.unconstrained
    model.update(q, np.zeros(7))
    np.testing.assert_allclose(dq, np.linalg.pinv(model.get_cJc()) @ v, atol=1e-9)
    np.testing.assert_allclose(command.getCameraVelocity(), v, atol=1e-9)
    # A speed limit below what the twist asks: every joint within it, the camera as close as it allows.
    limit = 0.5 * np.max(np.abs(dq))
    command.setJointLimits(np.full(7, -np.inf), np.full(7, np.inf), np.full(7, limit))
    dq_lim = command.compute(q, np.zeros(7), v)
    assert command.getStatus() == sovs.ConstrainedJointMapping.constrained and command.getConstrainedSteps() == 1
    assert np.all(np.abs(dq_lim) <= limit + 1e-9)
    np.testing.assert_allclose(command.getJointVelocity(), dq_lim, atol=0)


def test_constrained_velocity_command_refusals_name_the_value():
    robot, model, q = placed()
    with raises_visp(E.badValue, "vpConstrainedVelocityCommand::vpConstrainedVelocityCommand", "dt = -1"):
        sovs.ConstrainedVelocityCommand(model, -1.0)
    command = sovs.ConstrainedVelocityCommand(model, 0.05)
    with raises_visp(E.badValue, "vpConstrainedVelocityCommand::setVisibility", "margin"):
        command.setVisibility(sovs.CameraParameters(600.0, 600.0, 320.0, 240.0), 640, 480, -1.0)
    with raises_visp(E.badValue, "vpConstrainedVelocityCommand::setAccelerationLimits", "-2"):
        command.setAccelerationLimits(np.full(7, -2.0))
    with raises_visp(E.dimensionError, "vpConstrainedVelocityCommand::compute", "q has size 6"):
        command.compute(np.zeros(6), np.zeros(7), np.zeros(6))
    with raises_visp(E.badValue, "v[2] = nan"):
        command.compute(q, np.zeros(7), np.array([0.0, 0.0, np.nan, 0.0, 0.0, 0.0]))
    with raises_visp(E.dimensionError, "setObjectPoints", "2 columns"):
        command.setObjectPoints(np.zeros((4, 2)))
    assert command.getConstrainedSteps() == 0 and np.all(command.getJointVelocity() == 0.0)
