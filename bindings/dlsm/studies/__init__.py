"""Numerical studies of the engine itself: accuracy probes against analytic truths, the cost and
error of each simplification, and the throughput bench."""
