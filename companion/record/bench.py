"""What recording costs: ``python3 -m companion.record.bench [--repeats N]``.

Flies the paper_unconstrained landing in the lockstep simulator without a recorder, with one
recording no images and with one recording JPEG frames at 10 Hz; then reads and replays the
file. Prints medians over the repeats (wall time, so quote them with the machine's load).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from companion.mission.supervisor import StartMode
from companion.record.reader import read_flight
from companion.record.recorder import FlightRecorder, RecorderOptions
from companion.record.replay import replay
from companion.sim.run import run_scenario
from companion.sim.scenario import load_scenario, load_scenario_profile


def bench_recorder(repeats: int = 3, scenario_name: str = "paper_unconstrained") -> dict[str, object]:
    scenario = load_scenario(scenario_name)
    profile = load_scenario_profile(scenario, scenario_name)
    applied = scenario.apply_to(profile)
    runs: dict[str, list[float]] = {"none": [], "no_images": [], "images_10hz": []}
    sizes: dict[str, int] = {}
    periods = 0
    read_s: list[float] = []
    replay_s: list[float] = []
    with tempfile.TemporaryDirectory() as d:
        for _ in range(repeats):
            for mode in runs:
                path = Path(d) / f"{mode}.mcap"
                t0 = time.perf_counter()
                if mode == "none":
                    run_scenario(scenario, profile)
                else:
                    rate = 10.0 if mode == "images_10hz" else 0.0
                    with FlightRecorder(path, applied, start=StartMode(scenario.vehicle.start),
                                        options=RecorderOptions(image_rate_hz=rate)) as rec:
                        run_scenario(scenario, profile, recorder=rec)
                    sizes[mode] = path.stat().st_size
                runs[mode].append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            flight = read_flight(Path(d) / "images_10hz.mcap")
            read_s.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            report = replay(flight)
            replay_s.append(time.perf_counter() - t0)
            periods = flight.periods
            if not report.ok:
                raise RuntimeError(f"replay differs: max |Δ| {report.max_diff}")
    med = {k: statistics.median(v) for k, v in runs.items()}
    return {
        "scenario": scenario_name,
        "periods": periods,
        "repeats": repeats,
        "run_wall_s_median": {k: round(v, 3) for k, v in med.items()},
        "recorder_cost_ms_per_period_median": {
            k: round(1e3 * (med[k] - med["none"]) / periods, 3) for k in ("no_images", "images_10hz")},
        "file_bytes": sizes,
        "file_bytes_per_s_of_flight": {k: round(v / (periods / applied.control.position_rate_hz))
                                       for k, v in sizes.items()},
        "read_s_median": round(statistics.median(read_s), 3),
        "replay_s_median": round(statistics.median(replay_s), 3),
        "replay_ms_per_period_median": round(1e3 * statistics.median(replay_s) / periods, 3),
    }


def main() -> None:
    import json

    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--scenario", default="paper_unconstrained")
    args = p.parse_args()
    print(json.dumps(bench_recorder(args.repeats, args.scenario), indent=2))


if __name__ == "__main__":
    main()
