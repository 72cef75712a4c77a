"""Time-parameterised joint trajectories: what planners produce and backends execute."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class JointTrajectory:
    """Waypoints at times ``times`` (s, from 0, increasing), positions (rad) and velocities (rad/s).

    Shapes: ``times`` (N,), ``positions`` (N, dof), ``velocities`` (N, dof).
    """

    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray

    @property
    def duration_s(self) -> float:
        return float(self.times[-1]) if len(self.times) else 0.0

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Position and velocity at time ``t`` (s), linearly interpolated, clamped to the ends."""
        t = min(max(t, 0.0), self.duration_s)
        i = int(np.searchsorted(self.times, t, side="right")) - 1
        i = min(max(i, 0), len(self.times) - 2) if len(self.times) > 1 else 0
        if len(self.times) == 1:
            return self.positions[0].copy(), self.velocities[0].copy()
        t0, t1 = self.times[i], self.times[i + 1]
        a = 0.0 if t1 <= t0 else (t - t0) / (t1 - t0)
        q = (1 - a) * self.positions[i] + a * self.positions[i + 1]
        v = (1 - a) * self.velocities[i] + a * self.velocities[i + 1]
        return q, v
