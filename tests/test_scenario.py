"""Scenario files and result.json: the shipped ones load; malformed ones are refused naming the
file, the key path and the reason; the script player fires commands when it should."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml

from companion.mission.events import Command, State
from companion.profile import ProfileError, load_named_profile
from companion.sim.result import Outcome, ResultError, RunResult, Touchdown, load_result
from companion.sim.scenario import (
    SCENARIO_DIR,
    Scenario,
    ScenarioError,
    ScriptCommand,
    ScriptPlayer,
    load_scenario,
    load_scenario_profile,
    load_scenarios,
)

SHIPPED = sorted(SCENARIO_DIR.glob("*.yaml"))


def write(tmp_path: Path, data: object, name: str = "s.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data, encoding="utf-8")
    return p


def minimal(**over: object) -> dict:
    d: dict = {"name": "t", "profile": "paper", "duration_s": 10.0,
               "script": [{"command": "track", "at_s": 0.0}]}
    d.update(over)
    return d


# --- the shipped scenarios --------------------------------------------------------------


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_scenarios_load_with_their_profiles(path: Path) -> None:
    cases = load_scenarios(path)
    assert cases
    for s in cases:
        prof = load_scenario_profile(s, path)
        assert prof.name == s.profile


def test_the_paper_cases() -> None:
    c, u = load_scenario("paper_constrained"), load_scenario("paper_unconstrained")
    for s in (c, u):
        assert s.platform.pattern == "straight"
        assert s.platform.speed_mps == pytest.approx(1.1 * 0.3048, abs=1e-3)
        assert s.vehicle.start == "hover"
        assert s.vehicle.start_relative_ned_m[0] < 0.0  # behind the platform (heading north)
        assert s.vehicle.start_relative_ned_m[2] < 0.0  # above it
    assert c.constraints is not None and c.constraints.side_band_m == pytest.approx(0.457)
    assert abs(c.vehicle.start_relative_ned_m[1]) > c.constraints.side_band_m  # outside the band
    assert u.constraints is not None and u.constraints.side_band_m is None
    # the two differ by the band only
    strip = {"name", "description", "constraints"}
    assert c.model_dump(exclude=strip) == u.model_dump(exclude=strip)
    assert load_scenario_profile(c).planner.constraints.side_band_m == pytest.approx(0.457)
    assert load_scenario_profile(u).planner.constraints.side_band_m is None


def test_the_sweep_covers_patterns_and_speeds() -> None:
    cases = load_scenarios("sweep")
    got = {(s.platform.pattern, s.platform.speed_mps) for s in cases}
    assert got == {(p, v) for p in ("straight", "circle", "reverse_box")
                   for v in (0.0, 0.335, 1.0, 2.0, 5.0)}
    assert len({s.name for s in cases}) == 15
    assert "sweep_reverse_box_0.335" in {s.name for s in cases}
    fast = load_scenarios("sweep_fast")
    assert max(s.platform.speed_mps for s in fast) == 15.0
    for s in fast:  # the profile, not the scenario, decides the envelope
        assert load_scenario_profile(s).target.max_speed_mps >= s.platform.speed_mps


def test_a_directory_loads_every_file() -> None:
    names = [s.name for s in load_scenarios(SCENARIO_DIR)]
    assert {"paper_constrained", "paper_unconstrained", "sweep_circle_5"} <= set(names)
    assert len(names) == len(set(names))


# --- refusals -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("data", "key", "words"),
    [
        (minimal(colour="red"), "colour", "unknown key"),
        (minimal(platform={"pattern": "zigzag"}), "platform.pattern", "Input should be"),
        (minimal(platform={"pattern": "circle", "speed_mps": 1.0}), "platform", "radius_m"),
        (minimal(duration_s=-1.0), "duration_s", "greater than 0"),
        (minimal(duration_s=float("nan")), "duration_s", "finite"),
        (minimal(wind={"mean_ned_mps": [0.0, 1.0]}), "wind.mean_ned_mps.2", "Field required"),
        (minimal(camera={"dropouts_s": [[2.0, 1.0]]}), "camera", "start must be before end"),
        (minimal(camera={"dropouts_s": [[-1.0, 1.0]]}), "camera.dropouts_s.0.0", "greater than"),
        (minimal(script=[{"command": "land", "at_s": 1.0, "when": "tracking"}]), "script.0",
         "exactly one of at_s and when"),
        (minimal(script=[{"command": "land"}]), "script.0", "exactly one"),
        (minimal(script=[{"command": "land", "when": "chasing"}]), "script.0.when",
         "Input should be"),
        (minimal(script=[{"command": "jump", "at_s": 0.0}]), "script.0.command", "Input should be"),
        (minimal(script=[{"command": "land", "at_s": 99.0}]), "(top level)", "after duration_s"),
        (minimal(vehicle={"start": "ground", "start_relative_ned_m": [0, 0, 0]}), "(top level)",
         "needs 'arm' and 'takeoff'"),
        (minimal(vehicle={"start": "ground", "start_relative_ned_m": [0, 0, -1]}), "vehicle",
         "down must be 0"),
        (minimal(vehicle={"start": "hover", "start_relative_ned_m": [0, 0, 1]}), "vehicle",
         "down < 0"),
        (minimal(constraints={"side_band_m": 0.0}), "constraints.side_band_m", "greater than 0"),
        (minimal(clutter={"distractors": -1}), "clutter.distractors", "greater than or equal"),
        (minimal(name="a b"), "name", "pattern"),
        (minimal(seed=-3), "seed", "greater than or equal"),
        ({"profile": "paper", "duration_s": 1.0}, "name", "Field required"),
    ],
)
def test_malformed_scenarios_are_refused_naming_file_key_and_reason(
    tmp_path: Path, data: dict, key: str, words: str
) -> None:
    path = write(tmp_path, data)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    msg = str(info.value)
    assert msg.startswith(f"{path}: ")
    lines = [ln for ln in msg.splitlines() if f": {key}: " in ln]
    assert lines, msg
    assert any(words in ln for ln in lines), msg
    assert isinstance(info.value, ProfileError)  # the CLI exits with EX_CONFIG


@pytest.mark.parametrize(
    ("text", "words"),
    [("- a\n- b\n", "must be a mapping"), ("name: [unclosed\n", "not valid YAML")],
)
def test_unreadable_files_name_the_file(tmp_path: Path, text: str, words: str) -> None:
    path = write(tmp_path, text)
    with pytest.raises(ScenarioError, match=words) as info:
        load_scenario(path)
    assert str(path) in str(info.value)


def test_unknown_scenario_name() -> None:
    with pytest.raises(ScenarioError, match="no such scenario"):
        load_scenario("no_such_scenario_here")


@pytest.mark.parametrize(
    ("sweep", "words"),
    [
        ({"name": "x", "base": minimal(), "vary": {"seed": [1]}}, "sweep.base.name"),
        ({"name": "x", "base": {}, "vary": {"seed": 1}}, "sweep.vary.seed: a non-empty list"),
        ({"name": "x", "base": {}, "vary": {}}, "sweep.vary"),
        ({"name": "x", "base": {}, "vary": {"seed": [1]}, "extra": 1}, "sweep.extra: unknown"),
        ({"base": {}, "vary": {"seed": [1]}}, "sweep.name"),
    ],
)
def test_malformed_sweeps(tmp_path: Path, sweep: dict, words: str) -> None:
    path = write(tmp_path, {"sweep": sweep})
    with pytest.raises(ScenarioError, match=words):
        load_scenarios(path)


def test_a_bad_sweep_case_names_the_case(tmp_path: Path) -> None:
    base = minimal()
    del base["name"]
    path = write(tmp_path, {"sweep": {"name": "x", "base": base,
                                      "vary": {"platform.speed_mps": [1.0, -2.0]}}})
    with pytest.raises(ScenarioError) as info:
        load_scenarios(path)
    assert "(case x_-2): platform.speed_mps:" in str(info.value)
    with pytest.raises(ScenarioError, match="a sweep file"):
        load_scenario(path)


def test_overrides_reach_the_profile(tmp_path: Path) -> None:
    s = Scenario.model_validate(minimal(
        constraints={"side_band_m": 0.3}, camera={"latency_s": 0.07},
        vehicle={"start": "hover", "start_relative_ned_m": [0, 0, -2], "chase_offset_m": [1, 2, -3]}))
    base = load_named_profile("paper")
    p = s.apply_to(base)
    assert p.planner.constraints.side_band_m == 0.3
    assert p.camera.latency_s == 0.07
    assert p.control.chase_offset_m == (1.0, 2.0, -3.0)
    assert p.planner.horizon_s == base.planner.horizon_s and p.airframe == base.airframe
    assert Scenario.model_validate(minimal()).apply_to(base) is base  # no overrides


def test_a_profile_path_is_relative_to_the_scenario(tmp_path: Path) -> None:
    prof = load_named_profile("paper").model_dump(mode="json")
    prof["name"] = "local"
    (tmp_path / "mine.yaml").write_text(yaml.safe_dump(prof), encoding="utf-8")
    path = write(tmp_path, minimal(profile="mine.yaml"), "case.yaml")
    s = load_scenario(path)
    assert load_scenario_profile(s, path).name == "local"


def test_dropped_frames() -> None:
    s = Scenario.model_validate(minimal(camera={"dropouts_s": [[1.0, 2.0], [5.0, 5.5]]}))
    assert [s.camera.dropped(t) for t in (0.9, 1.0, 1.99, 2.0, 5.2, 6.0)] == [
        False, True, True, False, True, False]


# --- the script player ------------------------------------------------------------------------


def test_script_player_fires_each_command_once_at_its_time_or_state() -> None:
    script = (
        ScriptCommand(command="arm", at_s=0.5),
        ScriptCommand(command="takeoff", at_s=0.5),
        ScriptCommand(command="track", when="hover"),
        ScriptCommand(command="land", when="tracking", delay_s=1.0),
    )
    player = ScriptPlayer(script)
    timeline = [(0.0, State.IDLE), (0.5, State.IDLE), (0.6, State.ARMED), (1.0, State.HOVER),
                (1.1, State.TRACKING), (1.6, State.TRACKING), (1.7, State.ABORTING),
                (2.0, State.TRACKING), (2.9, State.TRACKING), (3.0, State.TRACKING),
                (4.0, State.TRACKING)]
    fired = {t: player.step(t, state) for t, state in timeline}
    assert fired[0.5] == (Command.ARM, Command.TAKEOFF)
    assert fired[1.0] == (Command.TRACK,)
    # tracking was interrupted at 1.7: the delay counts from re-entering at 2.0
    assert fired[2.9] == () and fired[3.0] == (Command.LAND,)
    assert sum(len(v) for v in fired.values()) == 4


# --- result.json ------------------------------------------------------------------------------


def landed_result(**over: object) -> RunResult:
    d: dict = dict(
        scenario="paper_constrained", seed=1, outcome="landed", reason="touchdown_settled",
        sim_time_s=14.2, wall_time_s=1.1,
        touchdown={"pad_offset_m": 0.04, "vertical_speed_mps": 0.3,
                   "relative_horizontal_speed_mps": 0.05, "tilt_deg": 2.0},
        time_to_land_s=9.5, max_side_band_excess_m=0.01, peak_horizontal_accel_mps2=1.2,
        tracking={"position_rmse_m": 0.03, "heading_rmse_deg": 4.0},
        planner={"solves": 80, "median_solve_ms": 3.0, "p99_solve_ms": 9.0, "failures": 0},
    )
    d.update(over)
    return RunResult.model_validate(d)


def test_result_has_the_issues_fields_and_round_trips(tmp_path: Path) -> None:
    r = landed_result()
    data = json.loads(r.to_json())
    assert set(data) == {
        "scenario", "seed", "outcome", "reason", "sim_time_s", "wall_time_s", "touchdown",
        "time_to_land_s", "max_side_band_excess_m", "peak_horizontal_accel_mps2", "tracking",
        "planner", "error"}
    assert set(data["touchdown"]) == {"pad_offset_m", "vertical_speed_mps",
                                      "relative_horizontal_speed_mps", "tilt_deg"}
    assert set(data["tracking"]) == {"position_rmse_m", "heading_rmse_deg"}
    assert set(data["planner"]) == {"solves", "median_solve_ms", "p99_solve_ms", "failures"}
    assert data["outcome"] == "landed"
    assert {o.value for o in Outcome} == {"landed", "aborted", "crashed", "timeout"}
    assert load_result(r.write(tmp_path / "run" / "result.json")) == r


def test_an_error_row() -> None:
    try:
        raise RuntimeError("the planner exploded")
    except RuntimeError as e:
        row = RunResult.error_row("sweep_circle_5", 3, e, wall_time_s=0.5)
    data = json.loads(row.to_json())
    assert data["outcome"] is None and data["error"] == "RuntimeError: the planner exploded"
    assert data["touchdown"] is None and data["planner"]["solves"] == 0


@pytest.mark.parametrize(
    ("over", "words"),
    [
        ({"touchdown": None}, "a landed run needs its touchdown"),
        ({"outcome": "aborted"}, "no touchdown"),
        ({"error": "boom"}, "error is set exactly"),
        ({"outcome": None}, "error is set exactly"),
        ({"outcome": "hovered"}, "Input should be"),
        ({"sim_time_s": math.inf}, "finite"),
        ({"planner": {"solves": 1, "median_solve_ms": 1, "p99_solve_ms": 1, "failures": 2}},
         "failures cannot exceed solves"),
        ({"extra": 1}, "Extra inputs"),
    ],
)
def test_inconsistent_results_are_refused(over: dict, words: str) -> None:
    with pytest.raises(ValueError, match=words):
        landed_result(**over)


def test_a_bad_result_file_names_file_and_key(tmp_path: Path) -> None:
    data = json.loads(landed_result().to_json())
    data["touchdown"]["tilt_deg"] = -1.0
    p = tmp_path / "result.json"
    p.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(ResultError, match=r"result.json: touchdown.tilt_deg: "):
        load_result(p)
    p.write_text("{", encoding="utf-8")
    with pytest.raises(ResultError, match="cannot read"):
        load_result(p)


def test_touchdown_model_refuses_negative_offsets() -> None:
    with pytest.raises(ValueError):
        Touchdown(pad_offset_m=-0.1, vertical_speed_mps=0.0, relative_horizontal_speed_mps=0.0,
                  tilt_deg=0.0)


# --- result helpers ---------------------------------------------------------------------------


def test_judge_touchdown_against_the_profile_limits() -> None:
    from companion.sim.result import judge_touchdown

    safety = load_named_profile("paper").safety
    good = Touchdown(pad_offset_m=0.05, vertical_speed_mps=0.5, relative_horizontal_speed_mps=0.1,
                     tilt_deg=3.0)
    assert judge_touchdown(good, True, safety) == (Outcome.LANDED, "touchdown_within_limits")
    assert judge_touchdown(good, False, safety)[0] is Outcome.CRASHED
    far = good.model_copy(update={"pad_offset_m": safety.touchdown_max_offset_m + 0.01})
    assert judge_touchdown(far, True, safety) == (Outcome.CRASHED,
                                                  "touchdown_pad_offset_above_limit")
    hard = good.model_copy(update={"vertical_speed_mps": safety.touchdown_max_vertical_speed_mps
                                   + 0.1})
    assert judge_touchdown(hard, True, safety)[1] == "touchdown_vertical_speed_above_limit"


def test_side_band_excess_counts_from_the_first_entry() -> None:
    from companion.sim.result import SideBandExcess

    band = SideBandExcess(0.457)
    pad = [0.0, 0.0, 0.0]
    band.update([0.0, 0.8, 0.0], pad, 0.0)  # starts outside, to the east (right of north)
    assert band.value is None
    band.update([0.0, 0.40, 0.0], pad, 0.0)  # inside
    assert band.value == 0.0
    band.update([0.0, -0.50, 0.0], pad, 0.0)  # overshoots to the other side by 0.043
    band.update([0.0, 0.30, 0.0], pad, 0.0)
    assert band.value == pytest.approx(0.043)
    heading_east = SideBandExcess(0.457)  # across an eastward heading is north-south
    heading_east.update([0.3, 5.0, 0.0], pad, math.pi / 2)
    heading_east.update([-0.6, 9.0, 0.0], pad, math.pi / 2)
    assert heading_east.value == pytest.approx(0.6 - 0.457)
    with pytest.raises(ValueError, match="side_band_m"):
        SideBandExcess(0.0)


def test_planner_stats_from_solve_times() -> None:
    from companion.sim.result import PlannerStats

    stats = PlannerStats.from_solves([0.001 * k for k in range(1, 101)], failures=2)
    assert stats.solves == 100 and stats.failures == 2
    assert stats.median_solve_ms == pytest.approx(50.5)
    assert stats.p99_solve_ms == pytest.approx(99.01)
    empty = PlannerStats.from_solves([], failures=0)
    assert empty.median_solve_ms is None and empty.solves == 0
