"""Physical models: robot arm dynamics, feeder power flow, SUMO network helpers."""
