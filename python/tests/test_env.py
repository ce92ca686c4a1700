# SPDX-License-Identifier: GPL-3.0-or-later
"""sovs.envs.ServoEnv: Gymnasium's API contract, seeding, the residual action, and the SO-PBVS law as the policy
converging as the study's run does."""
import numpy as np
import pytest

import sovs
import sovs.envs
import sovs.study
from support import raises_visp


def rollout(env, policy, seed):
    obs, info = env.reset(seed=seed)
    observations, samples = [obs], []
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        observations.append(obs)
        samples.append(info["samples"])
        if terminated or truncated:
            return np.array(observations), np.vstack(samples), terminated, truncated, info


def test_api_contract():
    env = sovs.envs.ServoEnv("fixed-L1", duration=0.5)
    assert env.observation_space.shape == (12,) and env.observation_space.dtype == np.float64
    assert env.action_space.shape == (6,) and np.all(env.action_space.high == 100.0)
    assert np.all(env.action_space.low == -100.0)
    obs, info = env.reset(seed=3)
    assert obs.shape == (12,) and obs.dtype == np.float64 and env.observation_space.contains(obs)
    assert info["time"] == 0.0 and info["bMc"].shape == (4, 4) and info["a_so"].shape == (6,)
    np.testing.assert_allclose(info["bMc"], sovs.PaperScene.tableI_bMc0(), atol=1e-8)
    np.testing.assert_allclose(obs[6:], 0.0, atol=1e-12)  # at rest
    out = env.step(env.action_space.sample())
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert isinstance(reward, float) and reward < 0
    assert (terminated, truncated) == (False, False)
    assert info["time"] == pytest.approx(env.dt) and info["samples"].shape == (50, 3)  # 1 kHz torque loop, 20 Hz servo
    for _ in range(9):
        *_, truncated, info = env.step(np.zeros(6))
    assert truncated and info["time"] == pytest.approx(0.5)


def test_bad_actions_and_arguments():
    env = sovs.envs.ServoEnv("fixed-L1", duration=0.2, a_max=5.0)
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(6,\)"):
        env.step(np.zeros(5))
    with raises_visp(sovs.VispException.badValue, "EnvCore::step", "nan"):
        env.step(np.array([np.nan, 0, 0, 0, 0, 0]))
    *_, info = env.step(np.full(6, 50.0))
    assert info["clipped"]
    with pytest.raises(ValueError, match="action must be"):
        sovs.envs.ServoEnv(action="torque")
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    with raises_visp(sovs.VispException.badValue, "--scenario: unknown value"):
        sovs.envs.ServoEnv("nowhere")
    with raises_visp(sovs.VispException.badValue, "not a PBVS feature"):
        sovs.envs.ServoEnv("fixed-ibvs", feature="G1")


def test_seeded_runs_are_reproducible():
    env_a, env_b = (sovs.envs.ServoEnv("fixed-L1", noise=True, duration=1.0) for _ in range(2))
    so = lambda obs, info: info["a_so"]  # noqa: E731
    a, _, _, _, _ = rollout(env_a, so, seed=7)
    b, _, _, _, _ = rollout(env_b, so, seed=7)
    np.testing.assert_array_equal(a, b)
    c, _, _, _, _ = rollout(env_a, so, seed=8)
    assert np.abs(a - c).max() > 1e-4  # another noise draw
    d, _, _, _, _ = rollout(env_a, so, seed=7)  # the same env, reset
    np.testing.assert_array_equal(a, d)


def test_a_zero_residual_is_the_so_law():
    acc, res = sovs.envs.ServoEnv("fixed-L1", duration=1.0), sovs.envs.ServoEnv("fixed-L1", duration=1.0,
                                                                               action="residual")
    a, _, _, _, _ = rollout(acc, lambda obs, info: info["a_so"], seed=1)
    r, _, _, _, _ = rollout(res, lambda obs, info: np.zeros(6), seed=1)
    np.testing.assert_array_equal(a, r)


def test_the_so_law_as_policy_converges_with_the_study_t_conv(tmp_path):
    env = sovs.envs.ServoEnv("fixed-L1")
    # The policy is the SO-PBVS law evaluated in Python from the measured pose and the observed twist.
    t = sovs.FeatureTranslationSecondOrder(sovs.FeatureTranslationSecondOrder.cdMc)
    q = sovs.FeatureQuaternion(sovs.FeatureQuaternion.cdRc)
    task = sovs.ServoSecondOrder()
    task.addFeature(t)
    task.addFeature(q)
    task.setGains(11.56, 6.8)

    def policy(obs, info):
        cdMc = np.linalg.inv(info["bMcd"]) @ info["bMc_measured"]
        t.buildFrom(cdMc)
        q.buildFrom(cdMc)
        a = task.computeControlLaw(obs[6:])
        np.testing.assert_allclose(a, info["a_so"], rtol=0, atol=1e-9)
        return a

    observations, samples, terminated, truncated, info = rollout(env, policy, seed=1)
    assert truncated and not terminated
    spec, options = sovs.study.plan(["--scenario", "fixed-L1", "--controller", "SO", "--edot", "Lv", "--noise", "0",
                                     "--out", str(tmp_path)])[0]
    study = sovs.study.run(spec, options).metrics
    t_conv = sovs.envs.convergence_time(samples)
    assert study.ok and study.t_conv > 0
    assert abs(t_conv - study.t_conv) <= 0.01 * study.t_conv, (t_conv, study.t_conv)
    assert np.linalg.norm(observations[-1, :6]) < 1e-5


def test_the_arm_is_chosen_at_construction():
    default = sovs.envs.ServoEnv("fixed-L1", action="residual", duration=0.3)
    assert default.options.robot == "" and default.options.model_file == sovs.ArmDescription.gen3().model_file
    assert default.options.camera_site == sovs.ArmDescription.gen3CameraSite()
    named = sovs.envs.ServoEnv("fixed-L1", action="residual", duration=0.3, robot="gen3")
    assert named.options.model_file == default.options.model_file
    # The Gen3 by name is the default Gen3: the same run to the last bit.
    for env in (default, named):
        env.reset(seed=2)
    for _ in range(3):
        a, b = default.step(np.zeros(6)), named.step(np.zeros(6))
        np.testing.assert_array_equal(a[0], b[0])
        np.testing.assert_array_equal(a[4]["q"], b[4]["q"])

    # The Panda's file has no hard speed-limit set: its nominal one is taken, as with sovs-experiments.
    panda = sovs.envs.ServoEnv("fixed-L1", action="residual", duration=0.5, robot="panda")
    assert panda.options.model_file.endswith("franka_emika_panda.xml")
    assert panda.options.camera_site == sovs.ArmDescription.named("panda").camera_site
    obs, info = panda.reset(seed=1)
    # At the scene's start, the scene placed in the Panda's workspace by the rigid transform of its data file that
    # places the scenes of Table I (a translation and a half turn about x).
    placement = sovs.ArmDescription.named("panda").scene_placement_section_iii
    assert len(placement) == 6 and placement[3] != 0.0
    P = np.asarray(sovs.PaperScene.pose(*placement))
    np.testing.assert_allclose(info["bMc"], P @ sovs.PaperScene.tableI_bMc0(), atol=1e-8)
    e0 = np.linalg.norm(obs[:6])
    for _ in range(10):
        obs, reward, terminated, truncated, info = panda.step(np.zeros(6))
        assert np.all(np.isfinite(obs)) and np.isfinite(reward) and not terminated, info["note"]
        assert info["q"].shape == (7,) and np.all(np.isfinite(info["q"])) and np.all(np.isfinite(info["tau"]))
    assert truncated and np.linalg.norm(obs[:6]) < e0  # the SO law's acceleration moves it towards the goal


def test_a_bad_arm_is_refused_with_its_name():
    with raises_visp(sovs.VispException.badValue, "vpArmDescription::fromRobotOption", '"ur6"', "gen3, ur5e, panda"):
        sovs.envs.ServoEnv("fixed-L1", robot="ur6")
    with pytest.raises(ValueError, match="robot must be"):
        sovs.envs.ServoEnv("fixed-L1", robot=5)
