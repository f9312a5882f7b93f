"""Non-learning baselines and references (dispatching rules, MILP/CP-SAT schedulers, signal and charging controllers)."""
