# SPDX-License-Identifier: GPL-3.0-or-later
"""The study from Python: the runs of a selection, one run's metrics.csv row against sovs-experiments', its time
series as arrays, and the refusals of the command line's checks."""
import csv
import os
import subprocess

import numpy as np
import pytest

import sovs
import sovs.study
from support import raises_visp

E = sovs.VispException
EXPERIMENTS = os.environ.get("SOVS_EXPERIMENTS", "")
ONE_RUN = ["--scenario", "fixed-L1", "--controller", "SO", "--edot", "Lv", "--noise", "0", "--duration", "4"]


def test_a_selection_gives_its_runs_and_options(tmp_path):
    runs = sovs.study.plan(ONE_RUN + ["--out", str(tmp_path), "--so-kp", "9"])
    assert [s.id() for s, _ in runs] == ["fixed-L1_SO_L1_Lv_noise0_seed1"]
    spec, options = runs[0]
    assert (spec.scenario, spec.controller, spec.feature, spec.edot, spec.noise, spec.duration) == (
        "fixed-L1", "SO", "L1", "Lv", False, 4.0)
    assert (options.out_dir, options.so_kp, options.so_kd, options.servo_rate) == (str(tmp_path), 9.0, 6.8, 20.0)
    assert len(sovs.study.plan(["--scenario", "fixed-L1", "--noise", "0"])) == 4  # FO, FOFF, SO Lv, SO observer


def test_bad_selections_are_refused_as_the_command_line_refuses_them():
    with raises_visp(E.badValue, "--servo-rate -3 is out of bounds"):
        sovs.study.plan(["--servo-rate", "-3"])
    with raises_visp(E.badValue, "unknown option '--bogus'"):
        sovs.study.plan(["--bogus"])
    with raises_visp(E.badValue, "--scenario: unknown value 'nowhere'"):
        sovs.study.plan(["--scenario", "nowhere"])
    with raises_visp(E.badValue, "sovs.study.plan", "not of a run"):
        sovs.study.plan(["--list"])


@pytest.mark.skipif(not EXPERIMENTS, reason="SOVS_EXPERIMENTS names no sovs-experiments (the ctest sets it)")
def test_a_run_from_python_gives_the_metrics_row_of_sovs_experiments(tmp_path):
    cpp_dir, py_dir = tmp_path / "cpp", tmp_path / "python"
    r = subprocess.run([EXPERIMENTS, *ONE_RUN, "--out", str(cpp_dir), "--jobs", "1", "--no-plots", "--quiet"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    with open(cpp_dir / "metrics.csv", newline="") as f:
        lines = f.read().splitlines()
    spec, options = sovs.study.plan(ONE_RUN + ["--out", str(py_dir)])[0]
    result = sovs.study.run(spec, options)
    assert lines[0] == sovs.study.metricsHeader()
    assert lines[1] == sovs.study.metricsRow(result)  # every printed digit
    assert result.metrics.ok and 0 < result.metrics.t_conv < 4.0
    # The time series are the same file, read back as arrays.
    assert (py_dir / result.csv).read_bytes() == (cpp_dir / result.csv).read_bytes()
    series = sovs.study.time_series(result, options)
    with open(cpp_dir / result.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    assert series["time"].shape == (len(rows),) and series["time"].dtype == np.float64
    np.testing.assert_array_equal(series["err_t"], [float(r["err_t"]) for r in rows])
    assert not series["err_t"].flags.writeable
    # t_conv is the first time after which both errors stay below 2 % of their start.
    t, et, er = series["time"], series["err_t"], series["err_r"]
    inside = (et < 0.02 * et[0]) & (er < 0.02 * er[0])
    first = np.argmax(inside & np.flip(np.cumprod(np.flip(inside))).astype(bool))
    assert abs(t[first] - result.metrics.t_conv) <= 0.01  # the log's rows are 10 ms apart


def test_a_run_into_a_missing_folder_makes_it(tmp_path):
    spec, options = sovs.study.plan(ONE_RUN[:-2] + ["--duration", "0.2", "--out", str(tmp_path / "a" / "b")])[0]
    result = sovs.study.run(spec, options)
    assert (tmp_path / "a" / "b" / result.csv).is_file()
    with raises_visp(E.ioError):
        sovs.study.RunLog(str(tmp_path / "missing.csv"))


def test_a_run_with_the_qp_keeps_the_limits_and_the_image_as_sovs_experiments_does(tmp_path):
    # The noise-free SO-IBVS run with G1, whose corner starts outside section IV's image.
    args = ["--scenario", "fixed-ibvs", "--feature", "G1", "--noise", "0", "--duration", "3", "--limits-mode", "qp"]
    spec, options = sovs.study.plan(args + ["--out", str(tmp_path)])[0]
    assert (options.limits_mode, options.visibility_margin) == ("qp", 20.0)
    m = sovs.study.run(spec, options).metrics
    assert m.ok and m.dq_peak_ratio <= 1.0 and m.tau_peak_ratio <= 1.0 and 0 < m.t_conv < 3.0
    assert m.active_steps > 0 and m.fallback_steps == 0
    assert m.start_image_margin_px < 0 <= m.final_image_margin_px
    assert m.min_image_margin_px >= m.start_image_margin_px - 1e-6  # never further out than at the start
    assert sovs.study.constraintsHeader().startswith("run,limits_mode,active_steps,")
    row = sovs.study.constraintsRow(sovs.study.run(spec, options), options).split(",")
    assert row[:2] == [spec.id(), "qp"] and int(row[2]) == m.active_steps
    # Without the QP the same run asks the joints for more than their speed limits.
    spec, options = sovs.study.plan(args[:-1] + ["none", "--out", str(tmp_path)])[0]
    assert sovs.study.run(spec, options).metrics.dq_peak_ratio > 1.0


def test_bad_limits_options_are_refused_naming_the_value():
    with raises_visp(E.badValue, "--limits-mode", "'quadratic'"):
        sovs.study.plan(["--limits-mode", "quadratic"])
    with raises_visp(E.badValue, "--visibility-margin", "-1"):
        sovs.study.plan(["--limits-mode", "qp", "--visibility-margin", "-1"])
