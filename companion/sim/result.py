"""``result.json``: what one simulated landing came to (format: docs/scenarios.md).

Written by ``companion simulate`` and by every run of a campaign. A run that raised is still a
row: ``outcome`` null with the exception in ``error`` (a campaign never drops a run).
Numbers are finite or null; distances in metres, speeds in m/s, times in seconds.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from enum import Enum
from pathlib import Path

import numpy as np
from pydantic import Field, ValidationError, model_validator

from companion.profile import Model, NonNeg, Safety, format_validation_error


class Outcome(Enum):
    LANDED = "landed"  # on the pad within the profile's touchdown limits
    ABORTED = "aborted"  # the supervisor aborted (and held) without touching anything
    CRASHED = "crashed"  # any other contact
    TIMEOUT = "timeout"  # duration_s ran out with none of the above


class Touchdown(Model):
    pad_offset_m: NonNeg = Field(description="horizontal distance of the vehicle from the pad centre")
    vertical_speed_mps: NonNeg = Field(description="relative to the platform, downwards")
    relative_horizontal_speed_mps: NonNeg
    tilt_deg: NonNeg = Field(le=180.0)


class TrackingStats(Model):
    position_rmse_m: NonNeg | None = Field(description="estimate vs truth while a track existed")
    heading_rmse_deg: NonNeg | None


def judge_touchdown(touchdown: Touchdown, on_pad: bool, safety: Safety) -> tuple[Outcome, str]:
    """``landed`` on the pad within every touchdown limit of ``safety``; any other contact is
    ``crashed``, with the first limit broken as the reason."""
    if not on_pad:
        return Outcome.CRASHED, "contact_off_pad"
    checks = [
        (touchdown.pad_offset_m, safety.touchdown_max_offset_m, "pad_offset"),
        (touchdown.vertical_speed_mps, safety.touchdown_max_vertical_speed_mps, "vertical_speed"),
        (touchdown.relative_horizontal_speed_mps, safety.touchdown_max_relative_speed_mps,
         "relative_horizontal_speed"),
        (touchdown.tilt_deg, safety.touchdown_max_tilt_deg, "tilt"),
    ]
    for value, limit, name in checks:
        if value > limit:
            return Outcome.CRASHED, f"touchdown_{name}_above_limit"
    return Outcome.LANDED, "touchdown_within_limits"


class SideBandExcess:
    """``max_side_band_excess_m``: max(0, |Δy| − band) from the first moment the vehicle is
    inside the band, Δy measured across the pad's heading (eq. 51–52). ``value`` is None until
    the vehicle has been inside."""

    def __init__(self, side_band_m: float) -> None:
        if not (math.isfinite(side_band_m) and side_band_m > 0.0):
            raise ValueError(f"side_band_m = {side_band_m} must be a positive finite number")
        self.side_band_m = side_band_m
        self.value: float | None = None

    def update(self, vehicle_pos_ned_m: Sequence[float], pad_pos_ned_m: Sequence[float],
               pad_heading_rad: float) -> None:
        dn = float(vehicle_pos_ned_m[0]) - float(pad_pos_ned_m[0])
        de = float(vehicle_pos_ned_m[1]) - float(pad_pos_ned_m[1])
        dy = -math.sin(pad_heading_rad) * dn + math.cos(pad_heading_rad) * de  # to the right
        excess = abs(dy) - self.side_band_m
        if self.value is None:
            if excess <= 0.0:
                self.value = 0.0
            return
        self.value = max(self.value, excess)


class PlannerStats(Model):
    solves: int = Field(ge=0)
    median_solve_ms: NonNeg | None = Field(description="null without solves")
    p99_solve_ms: NonNeg | None
    failures: int = Field(ge=0)

    @model_validator(mode="after")
    def _counts(self) -> PlannerStats:
        if self.failures > self.solves:
            raise ValueError("failures cannot exceed solves")
        return self

    @classmethod
    def from_solves(cls, solve_times_s: Sequence[float], failures: int) -> PlannerStats:
        """Statistics of the solve times (seconds) of a run; non-finite times are ignored."""
        ms = np.asarray([t for t in solve_times_s if math.isfinite(t)], dtype=np.float64) * 1e3
        if ms.size == 0:
            return cls(solves=len(solve_times_s), median_solve_ms=None, p99_solve_ms=None,
                       failures=failures)
        return cls(solves=len(solve_times_s), median_solve_ms=float(np.median(ms)),
                   p99_solve_ms=float(np.percentile(ms, 99)), failures=failures)


class RunResult(Model):
    scenario: str = Field(min_length=1)
    seed: int = Field(ge=0)
    outcome: Outcome | None = Field(description="null exactly for a run that raised (see error)")
    reason: str = Field(description="the supervisor's last transition reason, or why it ended")
    sim_time_s: NonNeg
    wall_time_s: NonNeg
    touchdown: Touchdown | None = None
    time_to_land_s: NonNeg | None = Field(default=None, description="from the land command")
    max_side_band_excess_m: NonNeg | None = Field(
        default=None, description="after the first exit from the band; null without a band"
    )
    peak_horizontal_accel_mps2: NonNeg | None = None
    tracking: TrackingStats = TrackingStats(position_rmse_m=None, heading_rmse_deg=None)
    planner: PlannerStats = PlannerStats(solves=0, median_solve_ms=None, p99_solve_ms=None,
                                         failures=0)
    error: str | None = Field(default=None, description="the exception of a run that raised")

    @model_validator(mode="after")
    def _consistent(self) -> RunResult:
        if (self.outcome is None) != (self.error is not None):
            raise ValueError("error is set exactly when outcome is null (a run that raised)")
        if self.outcome is Outcome.LANDED and self.touchdown is None:
            raise ValueError("a landed run needs its touchdown")
        if self.outcome in (Outcome.ABORTED, Outcome.TIMEOUT) and self.touchdown is not None:
            raise ValueError("an aborted or timed-out run has no touchdown")
        return self

    @classmethod
    def error_row(cls, scenario: str, seed: int, exc: BaseException, wall_time_s: float = 0.0,
                  sim_time_s: float = 0.0) -> RunResult:
        """The row of a run that raised."""
        return cls(scenario=scenario, seed=seed, outcome=None, reason="error", sim_time_s=sim_time_s, wall_time_s=wall_time_s,
                   error=f"{type(exc).__name__}: {exc}")

    def to_json(self) -> str:
        return self.model_dump_json(indent=2)

    def write(self, path: str | Path) -> Path:
        p = Path(path)
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(self.to_json() + "\n", encoding="utf-8")
        return p


class ResultError(ValueError):
    """A result file that does not match the format; names the file, key and reason."""


def load_result(path: str | Path) -> RunResult:
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as e:
        raise ResultError(f"{p}: cannot read: {e}") from e
    try:
        return RunResult.model_validate(data)
    except ValidationError as e:
        raise ResultError(format_validation_error(str(p), e)) from e
