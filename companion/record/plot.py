"""Figures of a flight: the paper's Fig. 7 view (north, east, down, true and estimated, the pad,
the DDP plans, the side band shaded) and the lateral offset to the pad's track."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from companion.record.log import FlightLog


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
        for ax_i, centre in ((3, np.zeros_like(t)),):
            ax = axes[ax_i]
            lo, hi = ax.get_ylim()
            top = max(hi, centre.max() + 2 * b)
            bottom = min(lo, centre.min() - 2 * b)
            ax.fill_between(t, centre + b, top, color="tab:red", alpha=0.12, label="penalised (eq. 51–52)")
            ax.fill_between(t, bottom, centre - b, color="tab:red", alpha=0.12)
            ax.set_ylim(bottom, top)
        # the band on the east plot too, for a pad heading north (the paper's Fig. 7(a))
        if np.allclose(np.sin(a["pad_true_yaw_rad"]), 0.0, atol=1e-3):
            pe = a["pad_true_ned_m"][:, 1]
            lo, hi = axes[1].get_ylim()
            axes[1].fill_between(t, pe + b, hi, color="tab:red", alpha=0.12)
            axes[1].fill_between(t, lo, pe - b, color="tab:red", alpha=0.12)
            axes[1].set_ylim(lo, hi)
    axes[3].set_ylabel("Δy [m]")
    axes[3].set_xlabel("time [s]")
    axes[3].grid(True, alpha=0.3)
    for tr_t, _frm, to, _reason in log.transitions:
        for ax in axes:
            ax.axvline(tr_t, color="gray", lw=0.5, alpha=0.5)
        axes[0].annotate(to, (tr_t, 1.0), xycoords=("data", "axes fraction"), fontsize=6,
                         rotation=90, va="top", ha="right", color="gray")
    axes[0].legend(fontsize=7, loc="best")
    axes[3].legend(fontsize=7, loc="best")
    fig.suptitle(f"{log.scenario}: vehicle, pad and DDP plans")
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
