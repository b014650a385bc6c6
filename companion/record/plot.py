"""Figures of a flight: the paper's Fig. 7 view (north, east, down, true and estimated, the pad,
the DDP plans, the side band shaded) and the lateral offset to the pad's track; the tracking
figure of a recorded flight; ``companion plot``."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from companion.record.log import FlightLog

if TYPE_CHECKING:
    from companion.record.reader import TrackingSeries


def lateral_offset_m(vehicle_ned: np.ndarray, pad_ned: np.ndarray, pad_yaw_rad: np.ndarray) -> np.ndarray:
    """Δy of eq. (51)–(52): the vehicle's offset from the pad across the pad's heading (right +)."""
    dn = vehicle_ned[:, 0] - pad_ned[:, 0]
    de = vehicle_ned[:, 1] - pad_ned[:, 1]
    return np.asarray(-np.sin(pad_yaw_rad) * dn + np.cos(pad_yaw_rad) * de)


def summary_figure(log: FlightLog, path: str | Path, *, max_plans: int = 25) -> Path:
    """Write the summary figure (PNG) of a flight and return its path."""
    a = log.arrays()
    t = a["t_s"]
    fig, axes = plt.subplots(4, 1, figsize=(9, 11), sharex=True)
    labels = ["north [m]", "east [m]", "down [m]"]
    step = max(1, math.ceil(len(log.plans) / max_plans)) if log.plans else 1
    for i, ax in enumerate(axes[:3]):
        ax.plot(t, a["pad_true_ned_m"][:, i], color="tab:orange", lw=1.5, label="pad (true)")
        ax.plot(t, a["pad_est_ned_m"][:, i], color="tab:orange", lw=1, ls="--", label="pad (estimated)")
        ax.plot(t, a["vehicle_true_ned_m"][:, i], color="tab:blue", lw=1.5, label="vehicle (true)")
        ax.plot(t, a["vehicle_est_ned_m"][:, i], color="tab:blue", lw=1, ls=":", label="vehicle (estimated)")
        for k, plan in enumerate(log.plans[::step]):
            ax.plot(plan.times_s, plan.pos_ned_m[:, i], color="tab:green", lw=0.8, alpha=0.7,
                    label="DDP plans" if k == 0 else None)
        ax.set_ylabel(labels[i])
        ax.grid(True, alpha=0.3)
    axes[2].invert_yaxis()
    dy = lateral_offset_m(a["vehicle_true_ned_m"], a["pad_true_ned_m"], a["pad_true_yaw_rad"])
    axes[3].plot(t, dy, color="tab:blue", label="vehicle Δy across the pad's heading")
    if log.side_band_m is not None:
        b = log.side_band_m
        _shade_outside(axes[3], t, np.zeros_like(t), b, label="penalised (eq. 51–52)")
        # the band on the east plot too, for a pad heading north (the paper's Fig. 7(a))
        if np.allclose(np.sin(a["pad_true_yaw_rad"]), 0.0, atol=1e-3):
            _shade_outside(axes[1], t, a["pad_true_ned_m"][:, 1], b)
    axes[3].set_ylabel("Δy [m]")
    axes[3].set_xlabel("time [s]")
    axes[3].grid(True, alpha=0.3)
    _mark_transitions(axes, log.transitions)
    axes[0].legend(fontsize=7, loc="best")
    axes[3].legend(fontsize=7, loc="best")
    fig.suptitle(f"{log.scenario}: vehicle, pad and DDP plans")
    return _save(fig, path)


def _shade_outside(ax: Any, t: np.ndarray, centre: np.ndarray, half_width: float,
                   label: str | None = None) -> None:
    """Shade what lies farther than ``half_width`` from ``centre`` (the penalised side band)."""
    lo, hi = ax.get_ylim()
    top, bottom = max(hi, float(centre.max()) + 2 * half_width), min(lo, float(centre.min()) - 2 * half_width)
    ax.fill_between(t, centre + half_width, top, color="tab:red", alpha=0.12, label=label)
    ax.fill_between(t, bottom, centre - half_width, color="tab:red", alpha=0.12)
    ax.set_ylim(bottom, top)


def _mark_transitions(axes: Any, transitions: list[tuple[float, str, str, str]]) -> None:
    """A grey line at every supervisor transition, named on the top axes."""
    for tr_t, _frm, to, _reason in transitions:
        for ax in axes:
            ax.axvline(tr_t, color="gray", lw=0.5, alpha=0.5)
        axes[0].annotate(to, (tr_t, 1.0), xycoords=("data", "axes fraction"), fontsize=6,
                         rotation=90, va="top", ha="right", color="gray")


def _save(fig: Any, path: str | Path) -> Path:
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def tracking_figure(series: TrackingSeries, path: str | Path, *, title: str = "",
                    transitions: list[tuple[float, str, str, str]] | None = None) -> Path:
    """Write the tracking figure (PNG): estimated and true pad north, east and heading, the
    position error with the estimate's ±3σ bounds (from its covariance), candidates per frame."""
    s = series
    t = s.t_s
    has_truth = bool(np.any(np.isfinite(s.pad_true_ned_m)))
    fig, axes = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    for i, name in enumerate(("north", "east")):
        ax = axes[i]
        if has_truth:
            ax.plot(t, s.pad_true_ned_m[:, i], color="tab:orange", lw=1.5, label="pad (true)")
        ax.plot(t, s.pad_est_ned_m[:, i], color="tab:blue", lw=1, ls="--", label="pad (estimated)")
        ax.set_ylabel(f"{name} [m]")
    ax = axes[2]
    if has_truth:
        ax.plot(t, np.degrees(s.heading_true_rad), color="tab:orange", lw=1.5, label="true")
    ax.plot(t, np.degrees(s.heading_est_rad), color="tab:blue", lw=1, ls="--", label="estimated")
    ax.fill_between(t, np.degrees(s.heading_est_rad - 3 * s.heading_std_rad),
                    np.degrees(s.heading_est_rad + 3 * s.heading_std_rad), color="tab:blue",
                    alpha=0.15, label="estimate ±3σ")
    ax.set_ylabel("pad heading [deg]")
    ax = axes[3]
    for i, (name, color) in enumerate((("north", "tab:red"), ("east", "tab:green"))):
        three = 3 * s.pos_std_ne_m[:, i]
        ax.fill_between(t, -three, three, color=color, alpha=0.12, label=f"±3σ {name}")
        if has_truth:
            ax.plot(t, s.pad_est_ned_m[:, i] - s.pad_true_ned_m[:, i], color=color, lw=1,
                    label=f"error {name}")
    err = s.pad_est_ned_m[:, :2] - s.pad_true_ned_m[:, :2]
    finite = np.isfinite(err).all(axis=1) & np.isfinite(s.pos_std_ne_m).all(axis=1)
    if finite.any():  # zoom on the error, not on the first, wide-open covariance
        lim = max(float(np.nanpercentile(np.abs(err[finite]), 99)) * 1.5,
                  float(np.nanpercentile(3 * s.pos_std_ne_m[finite], 90)) * 1.2, 0.01)
        ax.set_ylim(-lim, lim)
    ax.set_ylabel("estimate − true [m]" if has_truth else "±3σ [m]")
    ax = axes[4]
    if s.frame_t_s.size:
        ax.step(s.frame_t_s, s.frame_candidates, where="post", color="tab:purple", lw=1)
    ax.set_ylabel("candidates per frame")
    ax.set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    _mark_transitions(axes, transitions or [])
    for ax in axes[:4]:
        ax.legend(fontsize=7, loc="best")
    fig.suptitle(f"{title}: the tracked pad" if title else "the tracked pad")
    return _save(fig, path)


def plot_command(args: argparse.Namespace) -> int:
    """``companion plot FLIGHT.mcap [--out DIR]``: the summary and tracking figures as PNGs
    (``STEM_summary.png``, ``STEM_tracking.png``; DIR defaults to the flight's directory)."""
    from companion.record.reader import FlightLogError, flight_log, read_flight, tracking_series

    try:
        flight = read_flight(args.flight)
    except FlightLogError as e:
        print(f"companion plot: {e}", file=sys.stderr)
        return 1
    out_dir = Path(args.out) if args.out else flight.path.parent
    stem = flight.path.stem
    log = flight_log(flight)
    summary = summary_figure(log, out_dir / f"{stem}_summary.png")
    tracking = tracking_figure(tracking_series(flight), out_dir / f"{stem}_tracking.png",
                               title=log.scenario, transitions=log.transitions)
    note = f" (the file was cut short: {flight.truncated})" if flight.truncated else ""
    print(f"{flight.path}: {flight.periods} periods, {len(log.plans)} plans, "
          f"{len(log.transitions)} transitions{note}")
    print(f"wrote {summary}, {tracking}")
    return 0
