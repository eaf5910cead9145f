"""Forecasting stage: data checks and repair, features, the global LightGBM model, baselines, backtests."""

import os

# LightGBM's OpenMP threads spin while they wait; on a shared machine with more runnable
# processes than cores that makes training over ten times slower. Sleeping waits cost nothing
# when the machine is idle. Must be set before lightgbm loads its OpenMP runtime.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
