"""Declarative constraints: discrete predicates, continuous polytopes, and the independent checker."""

from cps_lirl.logic.constraints import Availability, Capacity, Eligibility, Precedence
from cps_lirl.logic.spec import (
    CHECK_TOL,
    Block,
    Candidates,
    Checker,
    ContinuousConstraint,
    DecodedBlock,
    DiscreteConstraint,
    HybridAction,
    HybridSpec,
    SlotTable,
    block_row_violations,
)

__all__ = [
    "CHECK_TOL", "Availability", "Block", "Candidates", "Capacity", "Checker", "ContinuousConstraint",
    "DecodedBlock", "DiscreteConstraint", "Eligibility", "HybridAction", "HybridSpec", "Precedence", "SlotTable",
    "block_row_violations",
]
