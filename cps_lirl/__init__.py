"""cps-lirl: logic-informed reinforcement learning for cyber-physical systems."""

__version__ = "0.1.0"

from cps_lirl.registry import make, scenario_names  # noqa: E402

__all__ = ["__version__", "make", "scenario_names"]
