"""What ``companion bench simulate`` reads: the runner's per-part times, and the bench's wiring.

Timings themselves are not asserted (the machine is shared); what is checked is that the parts
are measured where they happen and add up to the loop."""

from __future__ import annotations

import argparse
import math
from types import SimpleNamespace

import numpy as np
import pytest

from companion.cli import build_parser
from companion.messages import Candidate, Detections, VehicleState
from companion.mission.pipeline import LandingPipeline, PipelineInputs
from companion.mission.supervisor import StartMode
from companion.profile import load_named_profile
from companion.sim.bench import bench_simulate
from companion.sim.run import run_scenario
from companion.sim.scenario import load_scenario, load_scenario_profile


def test_loop_times_cover_each_part_once() -> None:
    sc = load_scenario("paper_unconstrained").model_copy(update={"duration_s": 1.0})
    run = run_scenario(sc, load_scenario_profile(sc, "paper_unconstrained"))
    t = run.times
    # 50 Hz camera over 1 s of flight: frames are rendered when detected, once delivered
    assert run.frames_seen in (48, 49, 50)  # the last frames are still in flight (latency)
    assert t.frames_rendered == run.frames_seen
    for part in (t.detect_s, t.pipeline_s, t.render_s, t.physics_s, t.other_s, t.setup_s):
        assert part > 0.0
    assert t.recorder_s == 0.0  # no recorder given
    assert 0 < t.regions_rendered < t.frames_rendered  # gated frames drawn only where searched
    assert t.detect_s + t.pipeline_s + t.physics_s + t.render_s + t.recorder_s < t.loop_s
    assert t.loop_s < run.result.wall_time_s


def test_bench_simulate_is_a_cli_bench() -> None:
    args = build_parser().parse_args(["bench", "simulate", "--json", "--repeats", "1"])
    assert args.what == "simulate" and args.repeats == 1


@pytest.mark.slow
def test_bench_simulate_reports_a_deterministic_landing() -> None:
    args = argparse.Namespace(repeats=1)
    r = bench_simulate(args)
    assert r["outcome"] == "landed" and r["same_result_every_run"] is True
    parts = r["ms_per_simulated_s"]
    assert set(parts) == {"render", "detect", "pipeline", "physics", "recorder", "other"}
    assert all(v > 0.0 for k, v in parts.items() if k != "other")
    total_ms = sum(parts.values())  # the parts (CPU time) add up to the loop's CPU time
    assert abs(1e3 / r["realtime_factor_cpu"] - total_ms) < 0.02 * total_ms + 1.0
    assert r["regions_rendered"] > 100


def test_region_rendering_flies_the_same_run() -> None:
    """Frames the detector searches only around the track are rendered only there; the
    detections, and so the whole run, are those of full frames."""
    sc = load_scenario("paper_unconstrained").model_copy(update={"duration_s": 3.0})
    profile = load_scenario_profile(sc, "paper_unconstrained")
    a = run_scenario(sc, profile)
    b = run_scenario(sc, profile, region_rendering=False)
    assert a.times.regions_rendered > 100 and b.times.regions_rendered == 0
    assert a.detections == b.detections > 0
    assert a.log.vehicle_true_ned_m == b.log.vehicle_true_ned_m
    assert a.log.pad_est_ned_m == b.log.pad_est_ned_m
    assert a.log.state == b.log.state


def test_a_fresh_track_is_searched_around_and_the_whole_frame_every_50th() -> None:
    """The full-frame search cadence: every ``full_search_every_frames`` (50) frames while the
    track is fresh; every frame while it is stale or there is none. The rest are searched
    around the pad's predicted pixel."""
    profile = load_named_profile("paper")
    assert profile.detector.full_search_every_frames == 50
    pipe = LandingPipeline(profile, start=StartMode.HOVER)
    z = np.zeros(3)
    above = VehicleState(0.0, np.array([0.0, 0.0, -3.1]), z, np.array([1.0, 0.0, 0.0, 0.0]), z,
                         True, False)
    fresh = SimpleNamespace(pos_ned_m=np.array([0.0, 0.0, -0.1]), since_update_s=0.0)
    stale = SimpleNamespace(pos_ned_m=np.array([0.0, 0.0, -0.1]), since_update_s=1.0)
    for est, every in ((fresh, 50), (stale, 1), (None, 1)):
        pipe.bank = SimpleNamespace(predict=lambda t_s, est=est: est,  # type: ignore[assignment]
                                    predict_motion=lambda t_s, est=est: est,
                                    poses=pipe.bank.poses)  # empty: the given pose is used
        gates = [pipe.detect_gate(k * 0.02, k, above) for k in range(200)]
        assert [k for k, g in enumerate(gates) if g.predicted_px is None] == list(range(0, 200, every))
        assert all(g.height_m is not None and abs(g.height_m - 3.0) < 0.1 for g in gates)
        region = [g.predicted_px for g in gates if g.predicted_px is not None]
        assert all(abs(u - 319.5) < 1.0 and abs(v - 239.5) < 1.0 for u, v in region)


def test_the_region_is_predicted_from_the_pose_at_the_frames_capture() -> None:
    """A frame reaches the detector the camera's latency after it was taken: the pad's
    predicted pixel is projected through the pose of that moment (the tracker's history), not
    the newest one; with no pose of that moment, through the one given."""
    profile = load_named_profile("paper")
    pipe = LandingPipeline(profile, start=StartMode.HOVER)
    z = np.zeros(3)
    level = VehicleState(0.0, np.array([0.0, 0.0, -3.1]), z, np.array([1.0, 0.0, 0.0, 0.0]), z,
                         True, False)
    roll = 0.1  # rad, reached 50 ms later
    rolled = VehicleState(0.05, level.pos_ned_m, z,
                          np.array([math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0]), z, True,
                          False)
    fresh = SimpleNamespace(pos_ned_m=np.array([0.0, 0.0, -0.1]), since_update_s=0.0)
    real = pipe.bank
    assert real.add_pose(level) and real.add_pose(rolled)
    pipe.bank = SimpleNamespace(predict=lambda t_s: fresh,  # type: ignore[assignment]
                                predict_motion=lambda t_s: fresh, poses=real.poses)
    u, v = pipe.detect_gate(0.0, 1, rolled).predicted_px or (math.nan, math.nan)
    assert abs(u - 319.5) < 0.5 and abs(v - 239.5) < 0.5  # straight below, as it was at 0.0 s
    u_now, _ = pipe.detect_gate(0.05, 1, rolled).predicted_px or (math.nan, math.nan)
    assert abs(u_now - 319.5) > 20.0  # rolled 5.7°: the pad left the image centre
    u_old, _ = pipe.detect_gate(-1.0, 1, rolled).predicted_px or (math.nan, math.nan)
    assert u_old == pytest.approx(u_now)  # older than the history: the pose given


def test_with_no_track_the_previous_lone_detection_is_searched_around() -> None:
    """No fresh track: the whole frame every ``untracked_full_search_every_frames`` (5) frames;
    in between around the previous frame's detection, when it was that frame's only candidate
    and is fresher than ``roi_max_track_age_s`` (0.2 s); else the whole frame."""
    profile = load_named_profile("paper")
    assert profile.detector.untracked_full_search_every_frames == 5
    pipe = LandingPipeline(profile, start=StartMode.HOVER)
    pipe.bank = SimpleNamespace(predict=lambda t_s: None, add_pose=lambda v: None,  # type: ignore[assignment]
                                predict_motion=lambda t_s: None,
                                step=lambda d, t_s: None, poses=pipe.bank.poses)
    z = np.zeros(3)
    above = VehicleState(0.0, np.array([0.0, 0.0, -3.1]), z, np.array([1.0, 0.0, 0.0, 0.0]), z,
                         True, False)

    def seen(t_s: float, *uv: tuple[float, float]) -> None:
        cands = tuple(Candidate(u, v, 40.0, 40.0, 3.0) for u, v in uv)
        pipe.step(PipelineInputs(t_s=t_s, vehicle=above,
                                 detections=(Detections(t_s, 0, cands),)))

    seen(0.0, (100.0, 200.0))
    gates = [pipe.detect_gate(0.015 * k, k, above) for k in range(1, 12)]
    assert [k for k, g in enumerate(gates, 1) if g.predicted_px is None] == [5, 10]
    assert {g.predicted_px for g in gates if g.predicted_px is not None} == {(100.0, 200.0)}
    assert pipe.detect_gate(0.21, 11, above).predicted_px is None  # too old
    seen(0.0, (100.0, 200.0), (300.0, 100.0))  # two candidates: which one is the pad?
    assert pipe.detect_gate(0.02, 1, above).predicted_px is None
    seen(0.0)  # none
    assert pipe.detect_gate(0.02, 1, above).predicted_px is None
    seen(0.0, (300.0, 100.0))
    assert pipe.detect_gate(0.02, 1, above).predicted_px == (300.0, 100.0)
    # a fresh track's prediction takes precedence over the lone detection
    fresh = SimpleNamespace(pos_ned_m=np.array([0.0, 0.0, -0.1]), since_update_s=0.0)
    pipe.bank = SimpleNamespace(predict=lambda t_s: fresh,  # type: ignore[assignment]
                                predict_motion=lambda t_s: fresh, poses=pipe.bank.poses)
    u, v = pipe.detect_gate(0.02, 1, above).predicted_px or (math.nan, math.nan)
    assert abs(u - 319.5) < 1.0 and abs(v - 239.5) < 1.0
    # 1: the whole frame every frame with no track (the behaviour before session 3's cut)
    profile1 = profile.model_copy(update={"detector": profile.detector.model_copy(
        update={"untracked_full_search_every_frames": 1})})
    pipe = LandingPipeline(profile1, start=StartMode.HOVER)
    pipe.bank = SimpleNamespace(predict=lambda t_s: None, add_pose=lambda v: None,  # type: ignore[assignment]
                                predict_motion=lambda t_s: None, step=lambda d, t_s: None)
    seen(0.0, (100.0, 200.0))
    assert all(pipe.detect_gate(0.015 * k, k, above).predicted_px is None for k in range(1, 12))
