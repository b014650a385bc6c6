"""Mission profiles: the shipped ones load; bad ones are refused naming file, key and reason."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from companion.cli import EXIT_CONFIG, main
from companion.profile import PROFILE_DIR, ProfileError, load_named_profile, load_profile

SHIPPED = sorted(PROFILE_DIR.glob("*.yaml"))


def test_three_profiles_ship() -> None:
    assert {p.stem for p in SHIPPED} >= {"paper", "px4_x500", "ardupilot_quad"}


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_profiles_load(path: Path) -> None:
    prof = load_profile(path)
    assert prof.airframe.thrust_to_weight > 1.3
    assert prof.camera.fx > 0


def test_paper_profile_is_the_paper_in_si() -> None:
    p = load_named_profile("paper")
    assert p.airframe.configuration == "+"
    assert p.airframe.mass_kg < 0.5
    assert p.target.expected_speed_mps == pytest.approx(1.1 * 0.3048, abs=1e-3)
    assert p.planner.terminal_weights[:5] == (100, 100, 100, 50, 50)
    assert p.planner.control_weights == (40, 40, 400)
    assert p.planner.latch_tolerance_m == pytest.approx((0.2 * 0.3048,) * 3, abs=1e-3)
    assert p.planner.horizon_s == 1.0 and p.planner.replan_rate_hz == 10.0
    assert p.tracker.max_filters == 3 and p.tracker.max_buffered_measurements == 20
    assert p.control.attitude_rate_hz == 1000.0 and p.control.position_rate_hz == 100.0
    # hover rotor speed ω_h: 4 k_F ω_h² = m g
    w = p.airframe.hover_rotor_speed_radps
    assert 4 * p.airframe.k_f_n_per_rad2ps2 * w * w == pytest.approx(p.airframe.mass_kg * 9.80665)


def _write(tmp_path: Path, edit: dict[str, object]) -> Path:
    data = yaml.safe_load((PROFILE_DIR / "paper.yaml").read_text())
    for dotted, value in edit.items():
        node = data
        *head, last = dotted.split(".")
        for k in head:
            node = node[k]
        if value is _DELETE:
            del node[last]
        else:
            node[last] = value
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


_DELETE = object()


@pytest.mark.parametrize(
    ("edit", "key", "reason"),
    [
        ({"airframe.mass_kg": -1.0}, "airframe.mass_kg", "greater than 0"),
        ({"airframe.mass_kg": "heavy"}, "airframe.mass_kg", "valid number"),
        ({"airframe.colour": "red"}, "airframe.colour", "unknown key"),
        ({"camera.fov_x_deg": math.inf}, "camera.fov_x_deg", "finite"),
        ({"camera.fov_x_deg": math.nan}, "camera.fov_x_deg", "finite"),
        ({"airframe.rotor_speed_max_radps": 500.0}, "airframe", "cannot lift"),
        ({"airframe.configuration": "y6"}, "airframe.configuration", "'+' or 'x'"),
        ({"pad.size_m": 2.0}, "pad", "larger than the platform"),
        ({"safety.max_horizontal_accel_mps2": 50.0}, "(top level)", "tilt"),
        ({"target": _DELETE}, "target", "Field required"),
        ({"planner.control_weights": [40.0, 0.0, 400.0]}, "planner.control_weights.1", "greater than 0"),
    ],
)
def test_bad_profiles_are_refused_with_file_key_and_reason(
    tmp_path: Path, edit: dict[str, object], key: str, reason: str
) -> None:
    path = _write(tmp_path, edit)
    with pytest.raises(ProfileError) as err:
        load_profile(path)
    msg = str(err.value)
    assert str(path) in msg
    assert f": {key}" in msg
    assert reason in msg


def test_profile_is_frozen() -> None:
    p = load_named_profile("paper")
    with pytest.raises(Exception, match="frozen"):
        p.airframe.mass_kg = 1.0  # type: ignore[misc]


def test_unreadable_and_non_mapping_files(tmp_path: Path) -> None:
    with pytest.raises(ProfileError, match="cannot read"):
        load_profile(tmp_path / "missing.yaml")
    bad = tmp_path / "list.yaml"
    bad.write_text("- 1\n- 2\n")
    with pytest.raises(ProfileError, match="mapping"):
        load_profile(bad)
    bad.write_text("a: [1, 2\n")
    with pytest.raises(ProfileError, match="not valid YAML"):
        load_profile(bad)


def test_cli_profile_check(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["profile", "check", str(PROFILE_DIR / "paper.yaml")]) == 0
    assert "ok" in capsys.readouterr().out
    bad = _write(tmp_path, {"airframe.mass_kg": 0.0})
    assert main(["profile", "check", str(bad)]) == EXIT_CONFIG
    assert "airframe.mass_kg" in capsys.readouterr().err
