"""The projection operator Pi_s: constrained assignment for the discrete part, a QP for the continuous part."""

from cps_lirl.projection.discrete import assign
from cps_lirl.projection.projector import Preference, ProjectionResult, Projector, decode_block, encode_block, sanitize_latent
from cps_lirl.projection.first_paths import FirstPaths, QPPath
from cps_lirl.projection.qp import BACKENDS, QPProjector, QPResult

__all__ = [
    "BACKENDS", "FirstPaths", "Preference", "ProjectionResult", "Projector", "QPPath", "QPProjector", "QPResult",
    "assign", "decode_block", "encode_block", "sanitize_latent",
]
