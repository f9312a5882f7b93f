"""The EV spec's compiled kernels: the candidates' features, the QP block's numbers, the decoded set-points.

:func:`_front_numbers` runs the projector's discrete front and the block's numbers in one call (the projection's
only compiled call on most steps).

They run every decision step, where a Python loop or a dozen small numpy calls cost more than the
arithmetic, so each is one ``njit`` call over plain arrays. Each has a definition written with numpy
beside the code that calls it (:meth:`~cps_lirl.domains.evgrid.spec.EVSpec.candidates_reference`,
:meth:`~cps_lirl.domains.evgrid.grid.GridModel.margins_reference`), and ``tests/test_evgrid_env.py``
checks them equal.
"""

from __future__ import annotations

import numpy as np

from cps_lirl._jit import njit
from cps_lirl.logic.spec import _bounds_error
from cps_lirl.projection.first_paths import first_paths_kernel
from cps_lirl.projection.projector import latent_choice

#: features of a (car, charger) pair, the columns of ``Candidates.features`` (see ``EVSpec``)
N_FEATURES = 7
#: continuous latent entries (the per-car priority weights, see ``EVSpec``)
N_CONTINUOUS = 5


@njit
def _cars_after(car_at: np.ndarray, waiting: np.ndarray, pairs: np.ndarray) -> np.ndarray:
    """:func:`cars_after` (compiled; the block kernel calls it too): pair ``(c, r)`` plugs car ``c`` into
    charger ``r`` when ``r`` is free, ``c`` is waiting and not plugged in elsewhere; in the pairs' order."""
    car = car_at.copy()
    R, T = car.shape[0], waiting.shape[0]
    for k in range(pairs.shape[0]):
        c, r = pairs[k, 0], pairs[k, 1]
        if not (0 <= r < R and car[r] < 0 and 0 <= c < T and waiting[c]):
            continue
        plugged = False
        for q in range(R):
            if car[q] == c:
                plugged = True
                break
        if not plugged:
            car[r] = c
    return car


@njit
def _margins_kernel(s_down: np.ndarray, i_cap: np.ndarray, loss_cap_below: np.ndarray, v_lo: float,
                    shrink: np.ndarray, Mp: np.ndarray, Mq: np.ndarray) -> np.ndarray:
    """:meth:`GridModel.margins` from ``s_down`` (|S| at or below every branch): ``shrink * hypot(Mp i^2, Mq i^2)``
    with ``i = min(i_cap, (s_down + loss_cap_below) / v_lo)``; plain loops (the matrices are a few dozen
    entries a side, where a BLAS call costs more than its arithmetic)."""
    B = s_down.shape[0]
    i2 = np.empty(B)
    for j in range(B):
        i = min(i_cap[j], (s_down[j] + loss_cap_below[j]) / v_lo)
        i2[j] = i * i
    m = Mp.shape[0]
    out = np.empty(m)
    for k in range(m):
        p = 0.0
        q = 0.0
        for j in range(B):
            p += Mp[k, j] * i2[j]
            q += Mq[k, j] * i2[j]
        out[k] = shrink[k] * np.hypot(p, q)
    return out


def pack_block_static(p_limit_kw: np.ndarray, sell_price: np.ndarray, A_full: np.ndarray, K_ub: np.ndarray,
                      i_cap: np.ndarray, loss_cap_below: np.ndarray, shrink: np.ndarray, Mp: np.ndarray,
                      Mq: np.ndarray) -> np.ndarray:
    """The block kernel's constant arrays (``R`` chargers, ``C`` columns of the rows -- ``R``, or ``R + 1`` with a
    battery --, ``m`` rows, ``B`` branches: ``(R,) (R,) (m, C) (B, C) (B,) (B,) (m,) (m, B) (m, B)``) in one float64
    buffer, row-major, in this order (:func:`_unpack_static`)."""
    return np.concatenate([np.asarray(a, dtype=np.float64).ravel() for a in
                           (p_limit_kw, sell_price, A_full, K_ub, i_cap, loss_cap_below, shrink, Mp, Mq)])


@njit
def _unpack_static(static: np.ndarray, R: int, C: int, m: int, B: int):
    """Views of :func:`pack_block_static`'s buffer."""
    o = 0
    p_limit_kw = static[o:o + R]
    o += R
    sell_price = static[o:o + R]
    o += R
    A_full = static[o:o + m * C].reshape((m, C))
    o += m * C
    K_ub = static[o:o + B * C].reshape((B, C))
    o += B * C
    i_cap = static[o:o + B]
    o += B
    loss_cap_below = static[o:o + B]
    o += B
    shrink = static[o:o + m]
    o += m
    Mp = static[o:o + m * B].reshape((m, B))
    o += m * B
    Mq = static[o:o + m * B].reshape((m, B))
    return p_limit_kw, sell_price, A_full, K_ub, i_cap, loss_cap_below, shrink, Mp, Mq


@njit
def _block_buffer_size(n: int, m: int) -> int:
    """Entries of :func:`_block_numbers`' float buffer for ``n`` chargers with a car and ``m`` rows (the parts of
    :func:`_unpack_block`)."""
    return 5 * n + m + m * n + n * N_CONTINUOUS


@njit
def _unpack_block(out: np.ndarray, n: int, m: int):
    """Views of :func:`_block_numbers`' float buffer, the one definition of its layout (the kernel fills them,
    :meth:`EVSpec._block` reads them): ``lb, ub, anchor`` (``n`` each), ``b`` (``m``), ``A`` (``m x n``, row-major),
    ``phi`` (``n x 5``), ``v, x`` (``n`` each), in this order."""
    o = 0
    lb = out[o:o + n]
    o += n
    ub = out[o:o + n]
    o += n
    anchor = out[o:o + n]
    o += n
    b = out[o:o + m]
    o += m
    A = out[o:o + m * n].reshape((m, n))
    o += m * n
    phi = out[o:o + n * N_CONTINUOUS].reshape((n, N_CONTINUOUS))
    o += n * N_CONTINUOUS
    v = out[o:o + n]
    o += n
    x = out[o:o + n]
    return lb, ub, anchor, b, A, phi, v, x


#: :func:`_unpack_block` as plain Python, for the views on the Python side (a compiled call costs more than the slices)
_unpack_block_py = getattr(_unpack_block, "py_func", _unpack_block)

#: the path code :func:`_block_numbers` returns where it did not run the QP's first paths (no :class:`~cps_lirl.projection.first_paths.QPPath`)
_FIRST_PATHS_NOT_RUN = -1


@njit
def _block_numbers(t: int, dt_h: float, tariff: float, car_at: np.ndarray, waiting: np.ndarray, pairs: np.ndarray,
                   energy_rem: np.ndarray, max_power: np.ndarray, energy_req: np.ndarray, departure: np.ndarray,
                   rhs_base: np.ndarray, base_abs_down: np.ndarray, static: np.ndarray, m: int, B: int, v_lo: float,
                   laxity_scale_h: float, z_c: np.ndarray, gain: float, dual_iter: int, C: int, bat_lb: float,
                   bat_ub: float):
    """The numbers of :meth:`EVSpec.block_for` for the ``n`` chargers with a car once ``pairs`` are executed
    (:func:`cars_after`), packed (every returned array costs a microsecond to hand back):
    ``(ints, floats, bad, viol, ok, path, pull)`` with ``ints = [cols; cars]`` (``(2, n)``: the chargers and the
    car at each), ``floats`` the buffer of :func:`_unpack_block` (``lb, ub, anchor, b, A, phi, v, x``; views of it
    make the block; ``v`` is the block's decoded point :func:`_decode_powers` at ``z_c``, unused with ``z_c``
    empty; ``x, viol, ok, path, pull`` are the QP's first paths
    (:func:`~cps_lirl.projection.first_paths.first_paths_kernel`) at ``v`` with ``dual_iter`` > 0 and ``z_c`` given, else
    ``path`` is ``_FIRST_PATHS_NOT_RUN``), ``bad`` the bound check of :func:`~cps_lirl.logic.spec.Block` (0:
    finite and ``lb <= ub``).

    Compiled: it runs every step, where unboxing each array argument costs about a microsecond too, so the
    station's constant arrays come packed in ``static`` (:func:`pack_block_static`); ``rhs_base`` and
    ``base_abs_down`` are :class:`GridModel`'s ``(steps, m)`` / ``(steps, B)`` tables, read at row ``t``.

    With a battery (``C = R + 1`` columns) the block's last variable is its power, column ``R`` (car ``-1``), in
    ``[bat_lb, bat_ub]``, with a zero ``phi`` row; its ``|S|`` bound in the margins is ``max(ub, -lb)``, and its
    decoded point is :func:`_decode_battery` of ``z_c[N_CONTINUOUS]``.
    """
    R = car_at.shape[0]
    p_limit_kw, sell_price, A_full, K_ub, i_cap, loss_cap_below, shrink, Mp, Mq = _unpack_static(static, R, C, m, B)
    rhs_base_t, base_abs_down_t = rhs_base[t], base_abs_down[t]
    car = _cars_after(car_at, waiting, pairs)
    n = 0
    for r in range(R):
        n += car[r] >= 0
    n_car = n
    n += C - R  # the battery, last
    ints = np.empty((2, n), dtype=np.int64)
    out = np.empty(_block_buffer_size(n, m))
    lb, ub, anchor, b, A, phi, v, x = _unpack_block(out, n, m)
    c = 0
    for r in range(R):
        if car[r] >= 0:
            ints[0, c] = r
            ints[1, c] = car[r]
            lb[c] = 0.0
            ub[c] = max(min(p_limit_kw[r], min(max_power[car[r]], energy_rem[car[r]] / dt_h)), 0.0)
            c += 1
    if n > n_car:
        ints[0, n_car] = R
        ints[1, n_car] = -1
        lb[n_car] = bat_lb
        ub[n_car] = bat_ub
    cols, cars = ints[0], ints[1]
    for k in range(m):
        for c in range(n):
            A[k, c] = A_full[k, cols[c]]
    s_down = base_abs_down_t.copy()  # + K_ub @ ub over the connected chargers only
    for j in range(B):
        for c in range(n_car):
            s_down[j] += K_ub[j, cols[c]] * ub[c]
        if n > n_car:
            s_down[j] += K_ub[j, R] * max(bat_ub, -bat_lb)
    margin = _margins_kernel(s_down, i_cap, loss_cap_below, v_lo, shrink, Mp, Mq)
    for k in range(m):
        b[k] = rhs_base_t[k] - margin[k]
    tau = 1.0  # the anchor tau ub with tau half the largest step from 0 towards ub that the rows allow
    for k in range(m):
        au = 0.0  # (A ub)_k
        for c in range(n):
            au += A[k, c] * ub[c]
        if au > 0.0:
            tau = min(tau, b[k] / au)
    tau *= 0.5
    for c in range(n):
        anchor[c] = tau * ub[c]
    for c in range(n_car):
        d = departure[cars[c]]
        rem = energy_rem[cars[c]]
        lax = (d - t) * dt_h - rem / max(ub[c], 1e-9)
        phi[c, 0] = 1.0
        phi[c, 1] = 1.0 - 2.0 * lax / laxity_scale_h
        price = sell_price[cols[c]]
        phi[c, 2] = 2.0 * (price - tariff) / max(price, 1e-9) - 1.0  # the sale's margin over the tariff
        phi[c, 3] = 2.0 * rem / max(energy_req[cars[c]], 1e-9) - 1.0
        if n_car > 1:  # departure rank: +1 earliest .. -1 latest (ties share the mean rank)
            less = 0
            same = 0  # cars at the same departure step, this one included
            for e in range(n_car):
                de = departure[cars[e]]
                if de < d:
                    less += 1
                elif de == d:
                    same += 1
            phi[c, 4] = 1.0 - (less + 0.5 * (same - 1)) / (n_car - 1)
        else:
            phi[c, 4] = 1.0
        for j in range(N_CONTINUOUS):
            phi[c, j] = min(max(phi[c, j], -1.0), 1.0)
    for c in range(n_car, n):
        for j in range(N_CONTINUOUS):
            phi[c, j] = 0.0
    bad = _bounds_error(lb, ub)
    viol, ok, path, pull = np.inf, False, _FIRST_PATHS_NOT_RUN, 0.0
    if z_c.shape[0] >= N_CONTINUOUS + n - n_car:
        if n == n_car:
            v[:] = _decode_powers(phi, ub, gain, z_c)
        else:
            v[:n_car] = _decode_powers(phi[:n_car], ub[:n_car], gain, z_c)
            v[n_car] = _decode_battery(bat_lb, bat_ub, z_c[N_CONTINUOUS])
        if dual_iter > 0 and bad == 0 and n > 0:
            xf, viol, ok, path, pull = first_paths_kernel(v, A, b, lb, ub, anchor, dual_iter)
            x[:] = xf
    else:
        v[:] = 0.0
    if path == _FIRST_PATHS_NOT_RUN:
        x[:] = v
    return ints, out, bad, viol, ok, path, pull


@njit
def _front_numbers(z: np.ndarray, offset: np.ndarray, n_features: int, feasible: np.ndarray, tasks: np.ndarray,
                   resources: np.ndarray, features: np.ndarray, scores_in: np.ndarray, keys: np.ndarray,
                   vals: np.ndarray, allow_unassigned: bool, shortcut: bool, t: int, dt_h: float, tariff: float,
                   car_at: np.ndarray, waiting: np.ndarray, energy_rem: np.ndarray, max_power: np.ndarray,
                   energy_req: np.ndarray, departure: np.ndarray, rhs_base: np.ndarray, base_abs_down: np.ndarray,
                   static: np.ndarray, m: int, B: int, v_lo: float, laxity_scale_h: float, gain: float,
                   dual_iter: int, C: int, bat_lb: float, bat_ub: float):
    """The projection's discrete front and the power block in one compiled call (it runs every step, and a compiled
    call costs several microseconds between two steps of the simulation): the projector's
    :func:`~cps_lirl.projection.projector.latent_choice` on ``z`` (the first twelve arguments), then, where its
    shortcut decided the pairs (``done``), :func:`_block_numbers` of those pairs at the sanitised latent's continuous
    part (the other arguments). Returns ``latent_choice``'s ``(z, n_feasible, chosen, pairs, done)`` followed by
    ``_block_numbers``' ``(ints, floats, bad, viol, ok, path, pull)``; where not ``done`` the block's part is empty
    (``ints`` ``(2, 0)``) and the caller builds the block of the full assignment's pairs itself. The same
    functions in the same order as the two calls: the same numbers, bit for bit (``tests/test_evgrid_env.py``)."""
    zz, n_feasible, chosen, pairs, done = latent_choice(z, offset, n_features, feasible, tasks, resources, features,
                                                         scores_in, keys, vals, allow_unassigned, shortcut)
    if done:
        ints, out, bad, viol, ok, path, pull = _block_numbers(
            t, dt_h, tariff, car_at, waiting, pairs, energy_rem, max_power, energy_req, departure, rhs_base,
            base_abs_down, static, m, B, v_lo, laxity_scale_h, zz[n_features:], gain, dual_iter, C, bat_lb, bat_ub)
    else:
        ints, out = np.empty((2, 0), dtype=np.int64), np.empty(0)
        bad, viol, ok, path, pull = 0, np.inf, False, _FIRST_PATHS_NOT_RUN, 0.0
    return zz, n_feasible, chosen, pairs, done, ints, out, bad, viol, ok, path, pull


@njit
def _candidate_numbers(waiting: np.ndarray, t: int, dt_h: float, arrival: np.ndarray, departure: np.ndarray,
                       energy_rem: np.ndarray, energy_req: np.ndarray, max_power: np.ndarray, available: np.ndarray,
                       capacity: np.ndarray, load: np.ndarray, p_limit_kw: np.ndarray, p_lim_max: float,
                       max_wait: int, laxity_scale_h: float, energy_scale_kwh: float):
    """The arrays of :meth:`EVSpec.candidates`: ``(tasks, resources, features, free chargers, their free
    slots)``, each feature computed as :meth:`EVSpec.candidates_reference` does."""
    T, R = waiting.shape[0], p_limit_kw.shape[0]
    nw = 0
    for c in range(T):
        nw += waiting[c]
    tasks = np.empty(nw * R, dtype=np.int64)
    res = np.empty(nw * R, dtype=np.int64)
    feats = np.empty((nw * R, N_FEATURES))
    k = 0
    for c in range(T):
        if not waiting[c]:
            continue
        car_max = max_power[c]
        wait = min(max((t - arrival[c]) / max_wait, 0.0), 1.0)
        left_h = (departure[c] - t) * dt_h
        req = min(max(energy_req[c] / energy_scale_kwh, 0.0), 1.0)
        for r in range(R):
            p_lim = p_limit_kw[r]
            rate = min(p_lim, car_max)
            tasks[k] = c
            res[k] = r
            feats[k, 0] = 1.0
            feats[k, 1] = wait
            feats[k, 2] = p_lim / p_lim_max
            feats[k, 3] = rate / max(car_max, 1e-9)
            lax = left_h - energy_rem[c] / max(rate, 1e-9)
            feats[k, 4] = min(max(1.0 - 2.0 * lax / laxity_scale_h, -1.0), 1.0)
            feats[k, 5] = req
            feats[k, 6] = max(p_lim - car_max, 0.0) / p_lim_max
            k += 1
    nf = 0
    for r in range(R):
        nf += available[r]
    free = np.empty(nf, dtype=np.int64)
    slots = np.empty(nf, dtype=np.int64)
    j = 0
    for r in range(R):
        if available[r]:
            free[j] = r
            slots[j] = capacity[r] - load[r]
            j += 1
    return tasks, res, feats, free, slots


@njit
def _decode_powers(phi: np.ndarray, ub: np.ndarray, gain: float, z_c: np.ndarray) -> np.ndarray:
    """The block's decoder (see :class:`EVSpec`): ``clip(ub + gain (phi . w), 0, ub + gain)``, ``w = z_c[:m]`` over
    ``phi``'s ``m`` columns (the default spec's 5; the extended latent's decoder passes its own columns)."""
    n = ub.shape[0]
    v = np.empty(n)
    for i in range(n):
        s = 0.0
        for j in range(phi.shape[1]):
            s += phi[i, j] * z_c[j]
        x = ub[i] + gain * s
        hi = ub[i] + gain
        v[i] = 0.0 if x < 0.0 else (hi if x > hi else x)
    return v


@njit
def _decode_battery(lb: float, ub: float, w: float) -> float:
    """The battery's preliminary power from its latent entry ``w`` in [-1, 1]: ``w ub`` for ``w >= 0`` (towards full
    charging), ``-w lb`` for ``w < 0`` (towards full discharging); ``0`` is idle."""
    w = min(max(w, -1.0), 1.0)
    return w * ub if w >= 0.0 else -w * lb


__all__ = ["N_CONTINUOUS", "N_FEATURES", "pack_block_static"]
