"""``companion track --detections FILE.jsonl``: offline replay of detections and poses."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from companion.cli import main as cli_main
from companion.tracking.bench import bench_tracker
from companion.tracking.replay import events_to_jsonl
from companion.tracking.replay import main as replay_main
from companion.tracking.synth import ctrv_truth


@pytest.fixture(scope="module")
def example(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("replay") / "example.jsonl"
    assert replay_main(["--write-example", str(path), "--seconds", "3", "--seed", "2"]) == 0
    return path


def test_replay_prints_one_estimate_per_frame(example: Path, capsys: pytest.CaptureFixture[str]
                                              ) -> None:
    assert cli_main(["track", "--detections", str(example), "--json"]) == 0
    lines = [json.loads(s) for s in capsys.readouterr().out.splitlines()]
    summary = lines.pop()["summary"]
    n_frames = sum(1 for s in example.read_text().splitlines() if '"detections"' in s)
    assert len(lines) == summary["frames"] == n_frames
    assert summary["rejections"]["non_finite"] == 0
    with_primary = [r for r in lines if r["primary"] is not None]
    assert len(with_primary) == summary["frames_with_primary"] > 0.8 * n_frames
    # the example's pad starts at the origin and moves at the paper's 0.335 m/s, heading 0.4
    truth = ctrv_truth(3.0, 0.02, 0.335, 0.0, heading_rad=0.4)
    last = with_primary[-1]
    k = round(last["t_s"] / 0.02)
    assert math.dist(last["primary"]["pos_ned_m"][:2], truth.state[k, :2]) < 0.05
    assert last["t_s"] > last["frame_t_s"]  # stepped at arrival, measured at capture
    assert len(last["primary"]["covariance"]) == len(last["primary"]["state_names"])


def test_replay_counts_bad_values_and_reports_bad_lines(tmp_path: Path) -> None:
    good = tmp_path / "in.jsonl"
    lines = [
        {"type": "pose", "t_s": 0.0, "pos_ned_m": [0, 0, -5], "q_world_body": [1, 0, 0, 0]},
        {"type": "pose", "t_s": 0.02, "pos_ned_m": [0, 0, -5], "q_world_body": [1, 0, 0, 0]},
        {"type": "detections", "t_s": 0.01, "received_t_s": 0.02,
         "candidates": [{"u_px": float("nan"), "v_px": 1.0}, {"u_px": 9999.0, "v_px": 1.0}]},
    ]
    good.write_text("\n".join(json.dumps(x) for x in lines) + "\n")
    proc = subprocess.run([sys.executable, "-m", "companion", "track", "--detections", str(good),
                           "--json"], capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads(proc.stdout.splitlines()[-1])["summary"]
    assert summary["rejections"]["non_finite"] == 1
    assert summary["rejections"]["outside_image"] == 1
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps(lines[0]) + "\n" + '{"type": "pose", "t_s": 1.0}\n')
    proc = subprocess.run([sys.executable, "-m", "companion", "track", "--detections", str(bad)],
                          capture_output=True, text=True, check=False)
    assert proc.returncode == 1
    assert "bad.jsonl:2" in proc.stderr and "pos_ned_m" in proc.stderr
    proc = subprocess.run([sys.executable, "-m", "companion", "track", "--detections",
                           str(tmp_path / "missing.jsonl")], capture_output=True, text=True,
                          check=False)
    assert proc.returncode == 1 and "cannot read" in proc.stderr


def test_events_round_trip(tmp_path: Path) -> None:
    from companion.geometry import PinholeCamera
    from companion.profile import load_named_profile
    from companion.tracking.replay import read_events
    from companion.tracking.synth import scenario

    prof = load_named_profile("paper")
    cam = PinholeCamera.from_config(prof.camera)
    evs = list(scenario(cam, ctrv_truth(0.5, 0.02, 0.5), -0.1, np.random.default_rng(0),
                        n_clutter=2, latency_s=0.05))
    path = tmp_path / "x.jsonl"
    with path.open("w") as fh:
        events_to_jsonl(evs, fh)
    back = list(read_events(path, 0.0))
    assert len(back) == len(evs)
    for a, b in zip(evs, back, strict=True):
        assert a.t_s == b.t_s
        if a.detections is not None:
            assert b.detections is not None
            assert a.detections.candidates == b.detections.candidates


def test_bench_reports_bank_step_us() -> None:
    import argparse

    res = bench_tracker(argparse.Namespace(repeats=20, profile="paper", json=True))
    assert res["steps_timed"] >= 20
    assert 0.0 < res["bank_step_us"] < 1e5
    assert res["candidates_per_frame"] == 20
