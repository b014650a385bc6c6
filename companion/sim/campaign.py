"""Campaigns: many simulated landings in parallel processes, summarised.

``companion campaign SCENARIO_OR_DIR... [--seeds N] [--workers K] --out DIR`` runs every
scenario (sweeps expanded) with N seeds each, writes every run's ``result.json``, then
``campaign.json`` and ``campaign.csv``, and prints the table. A run that raises is an error
row, never dropped.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from collections.abc import Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.stats import binomtest

from companion.sim.result import Outcome, RunResult
from companion.sim.scenario import Scenario, load_scenario_profile, load_scenarios


@dataclass(frozen=True)
class Job:
    scenario: Scenario
    scenario_path: str
    seed: int

    @property
    def run_id(self) -> str:
        return f"{self.scenario.name}_seed{self.seed}"


def run_job(job: Job) -> RunResult:
    """One run in a worker process; any exception becomes an error row."""
    import cv2

    cv2.setNumThreads(1)  # one core per worker
    from companion.sim.run import run_scenario

    t0 = time.perf_counter()
    try:
        profile = load_scenario_profile(job.scenario, job.scenario_path)
        return run_scenario(job.scenario, profile, seed=job.seed).result
    except Exception as e:  # recorded, never dropped
        return RunResult.error_row(job.scenario.name, job.seed, e, time.perf_counter() - t0)


def jobs_for(paths: Sequence[str], seeds: int) -> list[Job]:
    jobs = []
    for path in paths:
        for sc in load_scenarios(path):
            jobs += [Job(sc, path, sc.seed + k) for k in range(seeds)]
    return jobs


def wilson_interval(successes: int, n: int) -> tuple[float, float]:
    if n == 0:
        return (0.0, 1.0)
    ci = binomtest(successes, n).proportion_ci(confidence_level=0.95, method="wilson")
    return float(ci.low), float(ci.high)


def _stat(values: Iterable[float | None], q: float) -> float | None:
    arr = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=np.float64)
    return float(np.percentile(arr, q)) if arr.size else None


def summarise(results: Sequence[RunResult], group: str = "all") -> dict[str, object]:
    n = len(results)
    landed = sum(r.outcome is Outcome.LANDED for r in results)
    lo, hi = wilson_interval(landed, n)
    tds = [r.touchdown for r in results if r.outcome is Outcome.LANDED and r.touchdown]
    return {
        "group": group,
        "runs": n,
        "landed": landed,
        "landed_rate": landed / n if n else None,
        "landed_wilson95": [lo, hi],
        "crashed": sum(r.outcome is Outcome.CRASHED for r in results),
        "aborted": sum(r.outcome is Outcome.ABORTED for r in results),
        "timeout": sum(r.outcome is Outcome.TIMEOUT for r in results),
        "errors": sum(r.outcome is None for r in results),
        "pad_offset_median_m": _stat((t.pad_offset_m for t in tds), 50),
        "pad_offset_p95_m": _stat((t.pad_offset_m for t in tds), 95),
        "vertical_speed_median_mps": _stat((t.vertical_speed_mps for t in tds), 50),
        "relative_speed_median_mps": _stat((t.relative_horizontal_speed_mps for t in tds), 50),
        "relative_speed_p95_mps": _stat((t.relative_horizontal_speed_mps for t in tds), 95),
        "time_to_land_median_s": _stat((r.time_to_land_s for r in results
                                        if r.outcome is Outcome.LANDED), 50),
    }


def _fmt(v: object, digits: int = 3) -> str:
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


def print_table(rows: Sequence[dict[str, object]]) -> None:
    from rich.console import Console
    from rich.table import Table

    table = Table(title="campaign")
    cols = [("group", "scenario"), ("runs", "runs"), ("landed_rate", "landed"),
            ("landed_wilson95", "Wilson 95 %"), ("crashed", "crashed"), ("aborted", "aborted"),
            ("timeout", "timeout"), ("errors", "errors"), ("pad_offset_median_m", "offset p50 [m]"),
            ("pad_offset_p95_m", "offset p95 [m]"), ("relative_speed_median_mps", "rel. v p50"),
            ("vertical_speed_median_mps", "vert. v p50"), ("time_to_land_median_s", "t land p50 [s]")]
    for _, title in cols:
        table.add_column(title, justify="right")
    for row in rows:
        cells = []
        for key, _ in cols:
            v = row[key]
            if key == "landed_wilson95" and isinstance(v, list):
                cells.append(f"[{v[0]:.2f}, {v[1]:.2f}]")
            else:
                cells.append(_fmt(v, 2 if key == "landed_rate" else 3))
        table.add_row(*cells)
    Console(width=200).print(table)


def run_campaign(jobs: Sequence[Job], out_dir: Path, workers: int) -> list[RunResult]:
    from rich.progress import Progress

    out_dir.mkdir(parents=True, exist_ok=True)
    results: list[RunResult] = []
    with Progress() as progress, ProcessPoolExecutor(max_workers=max(1, workers)) as pool:
        task = progress.add_task("landings", total=len(jobs))
        futures = {pool.submit(run_job, job): job for job in jobs}
        for fut in as_completed(futures):
            job = futures[fut]
            try:
                res = fut.result()
            except Exception as e:  # a worker that died still leaves a row
                res = RunResult.error_row(job.scenario.name, job.seed, e)
            res.write(out_dir / "runs" / f"{job.run_id}.json")
            results.append(res)
            progress.advance(task)
    results.sort(key=lambda r: (r.scenario, r.seed))
    return results


def write_outputs(results: Sequence[RunResult], out_dir: Path) -> list[dict[str, object]]:
    groups: dict[str, list[RunResult]] = {}
    for r in results:
        groups.setdefault(r.scenario, []).append(r)
    rows = [summarise(rs, name) for name, rs in groups.items()]
    rows.append(summarise(results, "all"))
    (out_dir / "campaign.json").write_text(json.dumps(
        {"summary": rows, "runs": [json.loads(r.to_json()) for r in results]}, indent=2) + "\n")
    with (out_dir / "campaign.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "seed", "outcome", "reason", "pad_offset_m", "vertical_speed_mps",
                    "relative_horizontal_speed_mps", "tilt_deg", "time_to_land_s",
                    "max_side_band_excess_m", "peak_horizontal_accel_mps2", "position_rmse_m",
                    "heading_rmse_deg", "solves", "median_solve_ms", "sim_time_s", "wall_time_s",
                    "error"])
        for r in results:
            td = r.touchdown
            w.writerow([r.scenario, r.seed, r.outcome.value if r.outcome else "", r.reason,
                        td.pad_offset_m if td else "", td.vertical_speed_mps if td else "",
                        td.relative_horizontal_speed_mps if td else "", td.tilt_deg if td else "",
                        r.time_to_land_s, r.max_side_band_excess_m, r.peak_horizontal_accel_mps2,
                        r.tracking.position_rmse_m, r.tracking.heading_rmse_deg, r.planner.solves,
                        r.planner.median_solve_ms, r.sim_time_s, r.wall_time_s, r.error or ""])
    return rows


def campaign_command(args: argparse.Namespace) -> int:
    if args.seeds < 1 or args.workers < 1:
        print(f"companion campaign: --seeds and --workers must be at least 1 "
              f"(got {args.seeds} and {args.workers})", file=sys.stderr)
        return 2
    jobs = jobs_for(args.scenarios, args.seeds)  # malformed scenarios fail here, before any run
    out_dir = Path(args.out)
    t0 = time.perf_counter()
    results = run_campaign(jobs, out_dir, args.workers)
    rows = write_outputs(results, out_dir)
    print_table(rows)
    print(f"{len(results)} runs in {time.perf_counter() - t0:.0f} s with {args.workers} workers; "
          f"wrote {out_dir / 'campaign.json'} and {out_dir / 'campaign.csv'}")
    return 0
