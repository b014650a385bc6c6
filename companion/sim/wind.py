"""Wind: a mean NED wind plus gusts, a first-order Gauss–Markov process per axis.

The gust g on each axis follows dg = −g/τ dt + σ √(2/τ) dW, sampled exactly at the step:
g_{k+1} = e^{−dt/τ} g_k + σ √(1 − e^{−2dt/τ}) n_k, n_k ~ N(0, 1) from a seeded Generator. Its
stationary standard deviation is σ (``gust_std_mps``) and its correlation time τ
(``gust_time_constant_s``): a Dryden-like low-pass gust without the altitude-dependent scales.
The first gust value is drawn from the stationary distribution.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from pydantic import Field

from companion.profile import Model, NonNegVec3, Pos, Vec3

FloatArray = NDArray[np.float64]


class WindConfig(Model):
    mean_ned_mps: Vec3 = (0.0, 0.0, 0.0)
    gust_std_mps: NonNegVec3 = Field(default=(0.0, 0.0, 0.0), description="per NED axis")
    gust_time_constant_s: Pos = 2.0


class Wind:
    """``step(dt_s)`` advances the gusts; ``ned_mps`` is the wind now."""

    def __init__(self, config: WindConfig, rng: np.random.Generator) -> None:
        self.config = config
        self._rng = rng
        self._mean = np.asarray(config.mean_ned_mps, dtype=np.float64)
        self._std = np.asarray(config.gust_std_mps, dtype=np.float64)
        self._gusty = bool(np.any(self._std > 0.0))
        self._gust = self._std * rng.standard_normal(3) if self._gusty else np.zeros(3)
        self._cached_dt = -1.0
        self._phi = 0.0
        self._drive = np.zeros(3)

    @property
    def ned_mps(self) -> FloatArray:
        return np.asarray(self._mean + self._gust, dtype=np.float64)

    def step(self, dt_s: float) -> FloatArray:
        """Advance by dt_s and return the new wind (NED, m/s)."""
        if self._gusty:
            if dt_s != self._cached_dt:
                if not (math.isfinite(dt_s) and dt_s > 0.0):
                    raise ValueError(f"dt_s must be positive and finite, got {dt_s}")
                tau = self.config.gust_time_constant_s
                self._cached_dt = dt_s
                self._phi = math.exp(-dt_s / tau)
                self._drive = self._std * math.sqrt(1.0 - self._phi * self._phi)
            self._gust = self._phi * self._gust + self._drive * self._rng.standard_normal(3)
        return self.ned_mps
