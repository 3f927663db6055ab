"""Evaluation: metrics (pure functions), experiments, and plots (functions that take an Axes)."""
