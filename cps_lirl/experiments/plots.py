"""Figures generated from the project's own models and results (matplotlib, Agg backend)."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from cps_lirl.domains.assembly.env import resolve_scenario
from cps_lirl.domains.assembly.spec import AssemblySpec
from cps_lirl.errors import UserError
from cps_lirl.io import atomic_write_bytes


def _pyplot():
    try:
        import matplotlib  # lazy: optional extra [plot]

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt  # lazy: optional extra [plot], after the backend is set
    except ImportError:
        raise UserError("plotting needs matplotlib: pip install 'cps-lirl[plot]'") from None
    return plt


def png_bytes(fig) -> bytes:
    """A finished figure as PNG bytes (tight layout, 120 dpi); the figure is closed."""
    import matplotlib.pyplot as plt  # lazy: optional extra [plot]; the figure's maker has set the backend

    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=120)
    plt.close(fig)
    return buf.getvalue()


def energy_curve_plot(scenario: str, out: Path | None = None, points: int = 25) -> Path:
    """Energy [J] vs duration [s] of each operation from the home pose of workcell 0 (shape optimised at each T);
    in a multi-arm workcell each arm's motion (without the machine step and the waiting)."""
    if not scenario.startswith("assembly/") and not scenario.endswith(".json"):
        raise UserError(f"energy-curve: scenario {scenario!r} is not an assembly scenario (allowed: assembly/...)")
    sc = resolve_scenario(scenario)
    spec = AssemblySpec(sc)
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, op in enumerate(sc.operations):
        pose = k  # the arm stands at the previous operation's goal (home for the first)
        path = spec.path(0, pose, k)
        motions = getattr(path, "motions", (path,))  # a multi-arm workcell: one curve per arm's motion
        for a, motion in enumerate(motions):
            Ts, E = motion.energy_curve(points)
            arm = f", arm {a}" if len(motions) > 1 else ""
            ax.plot(Ts, E, marker=".", label=f"{k}: {op.name}{arm} ({op.motions[a].payload_kg:g} kg)")
            i = int(np.argmin(E))
            ax.plot(Ts[i], E[i], "k*", ms=9)
    ax.set_xlabel("operation duration T [s]")
    ax.set_ylabel("electrical energy [J]")
    ax.set_title(f"{sc.name}: energy vs duration (workcell 0, {sc.workcells[0].robot}); * = minimum")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    out = out or Path(f"energy-curve_{sc.name.replace('/', '-')}.png")
    atomic_write_bytes(out, png_bytes(fig))
    return out
