"""The shipped segment modes (``cps_lirl/domains/assembly/segment_modes.json``): they cover the shipped scenarios,
equal a fresh computation, are used without computing, and an entry that does not fit its segment is recomputed."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cps_lirl.domains.assembly import modes
from cps_lirl.registry import make
from cps_lirl.warmup import SHIPPED_ASSEMBLY

# A segment's energy optimum is a numerical optimum (a duration scan, Brent on T, an SLSQP polish): run with another
# BLAS thread count its float operations differ and it can stop elsewhere on a flat valley. Measured between
# OMP_NUM_THREADS=1 (the shipped table) and 2: over J10R3's segments energies within 1.6e-6 relative and durations
# within 0.17%; over every shipped scenario the worst energy 3.9e-4 relative and duration 2.1% (one J100R5 segment,
# the fresh run lower in energy and shorter: the valley is flat in T).
# Two optima are the same when their energies agree to ENERGY_RTOL and their durations to DURATION_RTOL.
ENERGY_RTOL = 1e-3
DURATION_RTOL = 5e-2


#: a grid table's other modes are best shapes at a fixed duration (an SLSQP from a warm start, stopped on its own
#: tolerance): across thread counts their energies differed by up to 0.08% (J10R3 segment 2, mode 4)
GRID_ENERGY_RTOL = 2e-3


def assert_same_optima(seg, a, b, where: str = "", energy_rtol: float = ENERGY_RTOL) -> None:
    """Rows of ``a`` and ``b`` (modes of ``seg``) are the same optima: equal energies and durations, both feasible."""
    a, b = np.atleast_2d(np.asarray(a, dtype=float)), np.atleast_2d(np.asarray(b, dtype=float))
    assert a.shape == b.shape, where
    A, bb = seg.polytope()
    lb, ub = seg.bounds()
    for x in (*a, *b):
        assert np.all(A @ x <= bb + 1e-9) and np.all(x >= lb - 1e-12) and np.all(x <= ub + 1e-12), where
    np.testing.assert_allclose([seg.energy(x) for x in a], [seg.energy(x) for x in b], rtol=energy_rtol, atol=0,
                               err_msg=where)
    np.testing.assert_allclose(a[:, 0], b[:, 0], rtol=DURATION_RTOL, atol=0, err_msg=where)


def _segments(name: str) -> list:
    spec = make(name).unwrapped.spec_logic
    out = {}
    for r, cell in enumerate(spec.sc.workcells):
        for p in range(spec.K + 1):
            for k in range(spec.K):
                if k in cell.eligible_ops or not spec.sc.multi_arm:
                    for seg in spec.path(r, p, k).segments:
                        out.setdefault(modes.segment_key(seg, "energy"), seg)
    return list(out.values())


@pytest.fixture(scope="module")
def j10r3():
    return _segments("assembly/J10R3")


@pytest.fixture(autouse=True)
def _fresh(monkeypatch, tmp_path):
    monkeypatch.setenv("CPS_LIRL_CACHE", str(tmp_path / "cache"))
    modes._MEMO.clear()
    modes._SHIPPED.clear()
    yield
    modes._MEMO.clear()
    modes._SHIPPED.clear()


def test_the_shipped_table_covers_j10r3(j10r3):
    shipped = modes.shipped_entries()
    assert len(j10r3) == 70
    assert all(modes.segment_key(seg, "energy") in shipped for seg in j10r3)


def test_shipped_modes_equal_a_fresh_computation(j10r3):
    shipped = modes.shipped_entries()
    for seg in (j10r3[0], j10r3[1], j10r3[-1]):  # an approach from home, a transfer, the last segment found
        fresh = modes.segment_modes(seg, "energy", use_cache=False)
        assert_same_optima(seg, shipped[modes.segment_key(seg, "energy")], fresh)


def test_the_grid_built_on_the_shipped_energy_optimum_is_the_fresh_grid(j10r3):
    seg = j10r3[2]
    shipped = modes.segment_modes(seg, "grid", 8)
    modes._MEMO.clear()
    assert_same_optima(seg, shipped, modes.segment_modes(seg, "grid", 8, use_cache=False), energy_rtol=GRID_ENERGY_RTOL)
    assert np.array_equal(shipped[8 - 3], modes.shipped_entries()[modes.segment_key(seg, "energy")][0])  # mode n - 3


def test_a_shipped_segment_is_not_computed(j10r3, monkeypatch, tmp_path):
    seg = j10r3[5]
    monkeypatch.setattr(type(seg), "energy_optimal", lambda self, *a, **k: pytest.fail("computed"))
    X = modes.segment_modes(seg, "energy")
    assert X.tolist() == modes.shipped_entries()[modes.segment_key(seg, "energy")]
    assert not (tmp_path / "cache").exists()  # nothing written to the disk cache either


def test_a_shipped_entry_that_does_not_fit_is_recomputed(j10r3, monkeypatch, tmp_path):
    seg = j10r3[3]
    bad = np.asarray(modes.shipped_entries()[modes.segment_key(seg, "energy")])
    bad[0, 0] = 0.5 * seg.T_min  # faster than the segment can move
    fake = tmp_path / "segment_modes.json"
    fake.write_text(json.dumps({"version": modes.CACHE_VERSION, "entries": {modes.segment_key(seg, "energy"): bad.tolist()}}))
    monkeypatch.setattr(modes, "SHIPPED_FILE", fake)
    sentinel = seg.time_optimal()
    monkeypatch.setattr(type(seg), "energy_optimal", lambda self, *a, **k: sentinel)
    assert np.array_equal(modes.segment_modes(seg, "energy"), sentinel[None, :])
    assert list((tmp_path / "cache" / "assembly-modes").glob("energy-*.json"))  # computed, then cached on disk
    fake.write_text(json.dumps({"version": "modes-v0", "entries": {}}))  # another version: no entries
    modes._SHIPPED.clear()
    assert modes.shipped_entries() == {}


@pytest.mark.slow
def test_every_shipped_entry_equals_a_fresh_computation():
    """Minutes: every segment of every shipped scenario is in the table and equal to its fresh computation, and the
    J10R3 energy mode table built from the shipped entries equals the one computed without them."""
    shipped = modes.shipped_entries()
    seen = set()
    for name in SHIPPED_ASSEMBLY:
        for seg in _segments(name):
            key = modes.segment_key(seg, "energy")
            seen.add(key)
            assert_same_optima(seg, shipped[key], modes.segment_modes(seg, "energy", use_cache=False), f"{name} {key}")
    assert seen == set(shipped)
    spec = make("assembly/J10R3").unwrapped.spec_logic
    a, b = modes.mode_table(spec, "energy"), modes.mode_table(spec, "energy", use_cache=False)
    np.testing.assert_allclose(a.energy, b.energy, rtol=ENERGY_RTOL, atol=0)
    np.testing.assert_allclose(a.duration, b.duration, rtol=DURATION_RTOL, atol=0)
