"""An in-memory flight log: what the summary figures and the result need of a flight.

The lockstep runner fills one as it flies; the flight recorder (MCAP) will read into the same
shape, so ``companion plot`` draws simulated and real flights alike.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

NAN3 = (float("nan"),) * 3


@dataclass(frozen=True)
class PlanRecord:
    """One DDP solve: absolute node times and planned NED positions (N+1, 3)."""

    t0_s: float
    times_s: FloatArray
    pos_ned_m: FloatArray
    latched: bool


@dataclass
class FlightLog:
    """Samples at the position-loop rate. NaN where a value did not exist (no track yet)."""

    t_s: list[float] = field(default_factory=list)
    vehicle_true_ned_m: list[tuple[float, float, float]] = field(default_factory=list)
    vehicle_est_ned_m: list[tuple[float, float, float]] = field(default_factory=list)
    pad_true_ned_m: list[tuple[float, float, float]] = field(default_factory=list)
    pad_true_yaw_rad: list[float] = field(default_factory=list)
    pad_est_ned_m: list[tuple[float, float, float]] = field(default_factory=list)
    pad_est_yaw_rad: list[float] = field(default_factory=list)
    accel_cmd_ned_mps2: list[tuple[float, float, float]] = field(default_factory=list)
    state: list[str] = field(default_factory=list)
    plans: list[PlanRecord] = field(default_factory=list)
    transitions: list[tuple[float, str, str, str]] = field(default_factory=list)
    side_band_m: float | None = None
    scenario: str = ""

    def arrays(self) -> dict[str, FloatArray]:
        """Every sampled series as an array, for plotting and statistics."""
        return {
            "t_s": np.asarray(self.t_s, dtype=np.float64),
            "vehicle_true_ned_m": np.asarray(self.vehicle_true_ned_m, dtype=np.float64).reshape(-1, 3),
            "vehicle_est_ned_m": np.asarray(self.vehicle_est_ned_m, dtype=np.float64).reshape(-1, 3),
            "pad_true_ned_m": np.asarray(self.pad_true_ned_m, dtype=np.float64).reshape(-1, 3),
            "pad_true_yaw_rad": np.asarray(self.pad_true_yaw_rad, dtype=np.float64),
            "pad_est_ned_m": np.asarray(self.pad_est_ned_m, dtype=np.float64).reshape(-1, 3),
            "pad_est_yaw_rad": np.asarray(self.pad_est_yaw_rad, dtype=np.float64),
            "accel_cmd_ned_mps2": np.asarray(self.accel_cmd_ned_mps2, dtype=np.float64).reshape(-1, 3),
        }
