"""Agents (LIRL learners and hybrid-action baselines) and shared non-learning policies."""
