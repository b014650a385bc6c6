"""Figure of the closed-loop landings with and without the side band (the paper's Fig. 7(a)),
and the correctness figures of docs/planner.md.

    python3 -m companion.planning.figures docs/img/planner_side_band.png
    python3 -m companion.planning.figures --check

Point-mass vehicle (see :mod:`companion.planning.point_mass`), the paper profile, a platform
moving north at 0.335 m/s, the vehicle starting 1 m behind, 1 m to the side and 1.5 m above
the platform top. Prints the figures the documentation quotes.
"""

from __future__ import annotations

import sys

import numpy as np

from companion.planning.point_mass import PointMassRun, run_point_mass
from companion.planning.receding import RecedingHorizonPlanner
from companion.profile import load_named_profile

BAND_M = 0.457
START_OFFSET_M = (-1.0, 1.0, -1.5)
CASES = (("no side band", None, 8.0), ("side band, w = 8 (paper)", BAND_M, 8.0),
         ("side band, w = 800 (per-node reading)", BAND_M, 800.0))


def runs() -> list[tuple[str, PointMassRun]]:
    profile = load_named_profile("paper")
    out = []
    for label, band, weight in CASES:
        cfg = profile.planner.model_copy(update={
            "constraints": profile.planner.constraints.model_copy(
                update={"side_band_m": band, "side_band_weight": weight})})
        planner = RecedingHorizonPlanner(cfg, profile.safety, profile.pad)
        out.append((label, run_point_mass(planner, np.array(START_OFFSET_M),
                                          pad_start_ned_m=np.array([0.0, 0.0, -0.1]),
                                          pad_speed_mps=0.335, heading_rad=0.0)))
    return out


def summary(label: str, run: PointMassRun) -> str:
    dy = run.lateral_offset_m
    first = int(np.nonzero(np.abs(dy) <= BAND_M)[0][0])
    return (f"{label}: band reached {run.t_s[first]:.2f} s, max |Δy| after {np.max(np.abs(dy[first:])):.3f} m, "
            f"peak |a_E| {np.max(np.abs(run.accel_ned_mps2[:, 1])):.2f} m/s², latch {run.latch_t_s:.2f} s, "
            f"touchdown {run.touchdown_t_s:.2f} s, error N/E {run.touchdown_error_ned_m[0]:+.3f}/"
            f"{run.touchdown_error_ned_m[1]:+.3f} m, vertical speed {run.touchdown_vel_rel_mps[2]:.2f} m/s, "
            f"solve median {1e3 * np.median(run.solve_times_s):.3f} ms, passes median "
            f"{np.median(run.iterations):.0f} max {np.max(run.iterations):.0f}")


def main(argv: list[str]) -> int:
    if argv and argv[0] == "--check":
        from companion.planning.bench import check_against_ipopt

        check_against_ipopt()
        return 0
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = argv[0] if argv else "docs/img/planner_side_band.png"
    results = runs()
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    ax_top, ax_dy, ax_h, ax_a = axes[0, 0], axes[0, 1], axes[1, 0], axes[1, 1]
    for label, run in results:
        rel = run.vehicle_pos_ned_m - run.pad_pos_ned_m
        ax_top.plot(run.vehicle_pos_ned_m[:, 1], run.vehicle_pos_ned_m[:, 0], label=label)
        ax_dy.plot(run.t_s, run.lateral_offset_m, label=label)
        ax_h.plot(run.t_s, -rel[:, 2], label=label)
        ax_a.plot(run.t_s, run.accel_ned_mps2[:, 1], label=label)
        for ax, y in ((ax_dy, run.lateral_offset_m), (ax_h, -rel[:, 2])):
            if np.isfinite(run.latch_t_s):
                ax.plot(run.latch_t_s, np.interp(run.latch_t_s, run.t_s, y), "k|", ms=12)
        print(summary(label, run))
    pad = results[0][1].pad_pos_ned_m
    ax_top.plot(pad[:, 1], pad[:, 0], "k--", label="pad")
    ax_top.set(xlabel="east (m)", ylabel="north (m)", title="top view")
    ax_top.set_aspect("equal")
    ax_dy.axhspan(BAND_M, 1.2, color="0.85")
    ax_dy.axhspan(-1.2, -BAND_M, color="0.85")
    ax_dy.set(xlabel="time (s)", ylabel="Δy across the heading (m)", ylim=(-0.6, 1.1),
              title="lateral offset (shaded: penalised, eq. 51–52)")
    ax_h.set(xlabel="time (s)", ylabel="height above the platform top (m)",
             title="descent (| = latch, eq. 32)")
    ax_a.set(xlabel="time (s)", ylabel="a_E (m/s²)", title="lateral acceleration command")
    ax_dy.legend(fontsize=8)
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3)
    fig.suptitle("Receding-horizon DDP, point-mass vehicle, platform at 0.335 m/s")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
