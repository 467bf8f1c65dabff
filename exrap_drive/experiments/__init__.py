"""Scenarios, schedules, metrics, the episode runner and sweeps."""
