"""The extended EV latent (``--env-opt latent=extended``): three more weights for decisions the default cannot express.

The default latent (:class:`~cps_lirl.domains.evgrid.spec.EVSpec`, 7 discrete + 5 continuous weights) reads the
tariff *now* only. Against the offline plan the default latent loses revenue where the plan buys a car's energy in
a cheaper hour of the same stay, and where it keeps a fast charger for a car that comes soon (docs/evgrid.md,
"Room to beat the default latent"). The extended latent adds one discrete and two continuous features, with weight
0 in its prior, so that ``z = 0`` is the default latent's decision bit for bit:

Discrete, column 7 of the candidates' features (after the default's 0-6):
    ``hold = (p_lim_r / P) rho(t)``, the charger's power limit over the station's largest times ``rho(t)``, the
    station sampler's mean arrival rate over the next hour over its highest hourly rate (0 without an arrivals
    rate). A negative weight keeps fast chargers for the cars expected soon in busy hours.

Continuous, per connected car ``i`` (entries 5 and 6 of the continuous part, after the default's 0-4):
    ``cheaper_i = clip(2 (c_t - min c_{t+1 .. t+s_i}) / price_i, 0, 1)``: how much cheaper the tariff ``c`` gets
    within the car's slack, ``s_i = min(d_i - t - 1, floor(laxity_i / dt))`` steps (``laxity_i`` its time left less
    its time to finish at its bound ``ub_i``; 0 where it has no slack), so deferring to that step still finishes it;
    ``dearer_i = clip(2 (max c_{t+1 .. d_i - 1} - c_t) / price_i, 0, 1)``: how much dearer the tariff gets before
    it leaves. ``dearer`` enters the default's sum: ``s_i = phi_i . w`` over the default's 5 features and it, so the
    preliminary set-point is ``v_i = clip(ub_i + K P s_i, 0, ub_i + K P)`` as the default's (where a grid row binds,
    a positive weight serves first the cars whose energy gets dearer later). ``cheaper`` defers: its weight
    ``w_c`` caps the set-point at ``min(v_i, r_i max(0, 1 + 2 min(w_c, 0) cheaper_i))`` (``r_i`` the lower of the
    charger's and the car's power limits; ``w_c >= 0``: no cap).
    It is a cap, not a term of ``s_i``, because the default prior's own terms make ``s_i`` +0.2 to +1.2 (an
    overshoot that is a priority: a commuter on AC early in its stay about +0.7), while ``cheaper`` is 0.3-0.7 for
    the stations' tariff steps, so a weight in [-1, 1] on it lowers a priority but seldom brings ``v_i`` below
    ``ub_i``: a car could hardly be told to wait (a search over that additive form found nothing, docs/evgrid.md).

With a battery its entry stays the continuous part's last (entry 7). The projection's rows, bounds and the checker
are the default spec's, unchanged: only the scores of the assignment and the decoded point the projection starts
from differ. Not fused into one compiled call as the default's front is (:mod:`~.kernels`): the features are
computed here with numpy, then the QP's first paths at the decoded point by the same kernel.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from cps_lirl.domains.evgrid.battery import Battery
from cps_lirl.domains.evgrid.grid import GridModel
from cps_lirl.domains.evgrid.kernels import N_CONTINUOUS, N_FEATURES, _decode_battery, _decode_powers
from cps_lirl.domains.evgrid.spec import _NO_LATENT, EVSpec, EVState, StationLogic
from cps_lirl.domains.evgrid.station import Station
from cps_lirl.errors import ConfigError
from cps_lirl.logic.spec import Block, Candidates, as_vector
from cps_lirl.projection.first_paths import FirstPaths, first_paths_kernel

#: the ``latent`` option's values
LATENTS = ("default", "extended")
#: entries the extended latent adds: discrete, continuous
N_EXTRA_FEATURES, N_EXTRA_CONTINUOUS = 1, 2


def arrivals_soon(rate_per_hour: np.ndarray, steps: int, step_minutes: float) -> np.ndarray:
    """``rho(t)`` per step: the mean hourly arrival rate over the hour after step ``t`` (wrapping past midnight)
    over the highest hourly rate; zeros where every rate is 0."""
    rate = np.asarray(rate_per_hour, dtype=np.float64)
    top = float(np.max(rate)) if rate.size else 0.0
    if not top > 0:
        return np.zeros(steps)
    per_step = rate[(np.arange(steps) * step_minutes // 60).astype(np.int64) % rate.size]
    k = max(int(round(60.0 / step_minutes)), 1)  # steps in an hour
    ahead = np.array([per_step[(t + 1 + np.arange(k)) % steps].mean() for t in range(steps)])
    return ahead / top


class ExtendedEVSpec(EVSpec):
    """:class:`EVSpec` with the extended latent of the module docstring (8 discrete + 7 continuous weights, one more
    continuous with a battery); the same constraints, rows and checker."""

    n_features = N_FEATURES + N_EXTRA_FEATURES
    n_continuous = N_CONTINUOUS + N_EXTRA_CONTINUOUS
    #: the default prior with 0 on the new weights: ``z = 0`` decides as the default latent does
    LATENT_PRIOR = np.concatenate([EVSpec.LATENT_PRIOR[:N_FEATURES], np.zeros(N_EXTRA_FEATURES),
                                   EVSpec.LATENT_PRIOR[N_FEATURES:], np.zeros(N_EXTRA_CONTINUOUS)])
    latent_prior = LATENT_PRIOR
    choice_and_blocks = None  # no fused front: the projector scores the candidates, then asks for the blocks

    def __init__(self, grid: GridModel, info: StationLogic, tariff: np.ndarray, soon: np.ndarray,
                 battery: Battery | None = None) -> None:
        super().__init__(grid, info, battery)
        self.n_continuous = N_CONTINUOUS + N_EXTRA_CONTINUOUS + self.nb
        self.latent_prior = np.append(self.LATENT_PRIOR, 0.0) if self.nb else self.LATENT_PRIOR
        self.tariff = np.asarray(tariff, dtype=np.float64)  # (steps,) per kWh
        self.soon = np.asarray(soon, dtype=np.float64)  # (steps,) rho(t)

    # -- discrete ----------------------------------------------------------------------------------------
    def _soon_at(self, t: int) -> float:
        """``rho(t)``; the day's last value at its end (the env reads the candidates once more at step ``steps``)."""
        return float(self.soon[min(t, self.soon.shape[0] - 1)])

    def candidates(self, state: EVState) -> Candidates:
        """The default's candidates with the ``hold`` column appended (module docstring)."""
        c = super().candidates(state)
        feats = np.empty((c.features.shape[0], self.n_features))
        feats[:, :N_FEATURES] = c.features
        feats[:, N_FEATURES] = c.features[:, 2] * self._soon_at(state.t)
        return Candidates.from_kernel(c.tasks, c.resources, feats, c.slots, c.allow_unassigned)

    def candidates_reference(self, state: EVState) -> Candidates:
        c = super().candidates_reference(state)
        feats = np.column_stack([c.features, c.features[:, 2] * self._soon_at(state.t)])
        return Candidates(c.tasks, c.resources, feats, c.slots, allow_unassigned=c.allow_unassigned)

    # -- continuous --------------------------------------------------------------------------------------
    def tariff_features(self, state: EVState, cars: np.ndarray, chargers: np.ndarray,
                        ub: np.ndarray) -> np.ndarray:
        """``(cheaper, dearer)`` per connected car (module docstring), ``(n, 2)`` in [0, 1]."""
        t, c_now, dt_h = state.t, self.tariff[state.t], state.dt_h
        last = self.tariff.shape[0] - 1
        out = np.zeros((cars.shape[0], 2))
        for i, (car, r) in enumerate(zip(cars.tolist(), chargers.tolist())):
            price = max(float(self.info.sell_price[r]), 1e-9)
            end = min(int(state.departure[car]) - 1, last)  # the last step it is still plugged in
            if end <= t:
                continue
            lax_h = (int(state.departure[car]) - t) * dt_h - float(state.energy_rem[car]) / max(float(ub[i]), 1e-9)
            reach = min(end, t + int(np.floor(max(lax_h, 0.0) / dt_h)))
            if reach > t:
                out[i, 0] = 2.0 * (c_now - float(np.min(self.tariff[t + 1:reach + 1]))) / price
            out[i, 1] = 2.0 * (float(np.max(self.tariff[t + 1:end + 1])) - c_now) / price
        return np.clip(out, 0.0, 1.0)

    def _block(self, state: EVState, pairs: np.ndarray, z_c: np.ndarray,
               dual_iter: int) -> tuple[Block | None, np.ndarray | None, Any]:
        """The default's block (same rows and bounds) with the extended features and decoder; the decoded point
        at ``z_c`` and the QP's first paths at it as :meth:`EVSpec._block` returns them."""
        blk, _, _ = super()._block(state, pairs, _NO_LATENT, 0)
        if blk is None:
            return None, None, None
        lab = blk.label
        n_car = lab["cars"].shape[0]
        ub = blk.ub
        phi = np.zeros((blk.n, self.n_continuous - self.nb))
        phi[:, :N_CONTINUOUS] = lab["phi"]
        phi[:n_car, N_CONTINUOUS:] = self.tariff_features(state, lab["cars"], lab["chargers"][:n_car], ub[:n_car])
        gain, k = self._gain, N_CONTINUOUS + N_EXTRA_CONTINUOUS
        rate = np.minimum(self.grid.p_limit_kw[lab["chargers"][:n_car]], state.max_power[lab["cars"]])
        if self.nb:
            lo, hi = float(blk.lb[n_car]), float(blk.ub[n_car])

            def decoder(z: np.ndarray, _phi=phi[:n_car], _ub=ub[:n_car], _r=rate, _g=gain, _lo=lo,
                        _hi=hi) -> np.ndarray:
                z = as_vector(z)
                return np.append(_decode_ext(_phi, _ub, _r, _g, z), _decode_battery(_lo, _hi, z[k]))
        else:
            def decoder(z: np.ndarray, _phi=phi, _ub=ub, _r=rate, _g=gain) -> np.ndarray:
                return _decode_ext(_phi, _ub, _r, _g, as_vector(z))
        out = Block.from_kernel(blk.pattern, blk.lb, blk.ub, blk.A, blk.b, blk.anchor, decoder, {**lab, "phi": phi})
        if z_c.shape[0] == 0:
            return out, None, None
        v = decoder(z_c)
        first = None
        if dual_iter > 0:
            first = FirstPaths.from_kernel(*first_paths_kernel(v, blk.A, blk.b, blk.lb, blk.ub, blk.anchor,
                                                               dual_iter))
        return out, v, first


def _decode_ext(phi: np.ndarray, ub: np.ndarray, rate: np.ndarray, gain: float, z_c: np.ndarray) -> np.ndarray:
    """The extended decoder (module docstring): the default's over its 5 features plus ``dearer`` (column 6, added
    after them), then the cap of ``cheaper`` (column 5); 0 on both new weights gives the default's numbers bit for
    bit."""
    w_c, w_d = z_c[N_CONTINUOUS], z_c[N_CONTINUOUS + 1]
    if w_d != 0.0:  # the default's sum with ``dearer`` as its sixth term, through the same kernel
        cols = np.ascontiguousarray(phi[:, [*range(N_CONTINUOUS), N_CONTINUOUS + 1]])
        v = _decode_powers(cols, ub, gain, np.append(z_c[:N_CONTINUOUS], w_d))
    else:
        v = _decode_powers(np.ascontiguousarray(phi[:, :N_CONTINUOUS]), ub, gain, z_c)
    if w_c < 0.0:
        v = np.minimum(v, rate * np.maximum(0.0, 1.0 + 2.0 * w_c * phi[:, N_CONTINUOUS]))
    return v


def make_spec(latent: str, st: Station, info: StationLogic) -> EVSpec:
    """The env's spec of station ``st`` for its ``latent`` option (``default``: :class:`EVSpec`, as before)."""
    if latent == "default":
        return EVSpec(st.grid, info, st.battery)
    if latent == "extended":
        soon = arrivals_soon(st.rate_per_hour, st.tariff.shape[0], st.step_minutes)
        return ExtendedEVSpec(st.grid, info, st.tariff, soon, st.battery)
    raise ConfigError("env", "latent", f"is {latent!r}", LATENTS)


__all__ = ["LATENTS", "ExtendedEVSpec", "arrivals_soon", "make_spec"]
