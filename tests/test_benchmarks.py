"""The benchmark scripts measure what they say: the SLSQP reference solves the same QP as ours (its
solutions agree with our exact projections), on a few steps (numbers only, no timing asserted)."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))


def test_evgrid_reference_solves_the_same_qp():
    from bench_evgrid import bench

    out = bench("evgrid/default", steps=150, n_ref=40, seed=0)
    assert out["steps"] == 150 and out["reference_steps"] > 0
    assert out["reference_failures"] < out["reference_steps"]
    assert out["reference_max_abs_diff"] < 0.5  # kW; SLSQP's own accuracy, not a different point


def test_assembly_reference_solves_the_same_qp():
    from bench_assembly import bench

    out = bench("J10R3", 60, 10, 0)
    assert out["reference_max_abs_diff"] < 1e-3


def test_agent_benchmark_compares_the_same_update():
    from bench_agents import bench

    out = bench("J10R3", updates=20)
    assert out["obs_dim"] == 30 and out["update_ms_p50"] > 0 and out["reference_ms_p50"] > 0
    assert out["max_param_diff_10"] < 1e-6  # the same DDPG update, rounded differently
