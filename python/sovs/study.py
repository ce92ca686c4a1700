# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's study as a library: choose runs with sovs-experiments' own arguments, make them, read their metrics
and time series as NumPy arrays.

>>> import sovs.study
>>> spec, options = sovs.study.plan(["--scenario", "fixed-L1", "--controller", "SO", "--noise", "0",
...                                  "--out", "/tmp/runs"])[0]
>>> result = sovs.study.run(spec, options)
>>> result.metrics.t_conv, sovs.study.time_series(result, options)["t"]
"""
import os

from ._sovs._study import (Metrics, Options, RunLog, RunResult, RunSpec, constraintsHeader,  # noqa: F401
                           constraintsRow, metricsHeader, metricsRow, plan)
from ._sovs._study import run as _run

__all__ = ["Metrics", "Options", "RunLog", "RunResult", "RunSpec", "constraintsHeader", "constraintsRow",
           "metricsHeader", "metricsRow", "plan", "run", "time_series"]


def run(spec, options):
    """Makes one run into options.out_dir (created if missing) and returns its RunResult."""
    os.makedirs(options.out_dir, exist_ok=True)
    return _run(spec, options)


def time_series(result, options):
    """The run's CSV time series as a dict of column name to read-only float64 array."""
    log = RunLog(os.path.join(options.out_dir, result.csv))
    return {name: log.column(name) for name in log.columnNames()}
