"""The paper's flight stack: eq. (41)-(50) in NED/FRD, checked by numbers and in closed loop."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from companion.control.attitude import (
    FlightStackParams,
    accel_from_pva,
    attitude_from_accel,
    euler_from_quat,
)
from companion.control.mixer import Mixer
from companion.geometry import euler_to_quat, quat_to_euler
from companion.profile import GRAVITY_MPS2, load_named_profile
from companion.sim.bench import attitude_step_response, tracked_acceleration

PROFILES = ["paper", "px4_x500", "ardupilot_quad"]
G = GRAVITY_MPS2


@pytest.fixture(scope="module")
def paper_params() -> FlightStackParams:
    return FlightStackParams.from_profile(load_named_profile("paper"))


@settings(max_examples=200, deadline=None)
@given(st.floats(-3.0, 3.0), st.floats(-1.5, 1.5), st.floats(-3.1, 3.1))
def test_scalar_euler_agrees_with_geometry(roll: float, pitch: float, yaw: float) -> None:
    q = euler_to_quat(roll, pitch, yaw)
    assert np.allclose(euler_from_quat(*q), quat_to_euler(q), atol=1e-9)


def test_plus_mixer_is_the_papers_matrix() -> None:
    m = Mixer("+", 0.0, 1e4)
    paper = [(0, 1, -1), (-1, 0, 1), (0, -1, -1), (1, 0, 1)]  # eq. (50), columns φ θ ψ
    assert m.coefficients() == tuple(tuple(float(c) for c in row) for row in paper)


@pytest.mark.parametrize("config", ["+", "x"])
def test_mix_agrees_with_its_coefficient_table(config: str) -> None:
    m = Mixer(config, 0.0, 1e4)  # type: ignore[arg-type]
    rng = np.random.default_rng(3)
    for _ in range(50):
        omega, dr, dp, dy = 800.0, *rng.uniform(-100, 100, 3)
        expected = [omega + cr * dr + cp * dp + cy * dy for cr, cp, cy in m.coefficients()]
        assert np.allclose(m.mix(omega, dr, dp, dy), expected, rtol=0, atol=1e-9)


def test_mixer_clamps_and_never_passes_nan() -> None:
    m = Mixer("+", 150.0, 1600.0)
    assert m.mix(2000.0, 0.0, 0.0, 0.0) == (1600.0,) * 4
    assert m.mix(100.0, 0.0, 0.0, 0.0) == (150.0,) * 4
    assert m.mix(float("nan"), 0.0, 0.0, 0.0) == (150.0,) * 4


def test_small_angle_map_in_ned(paper_params: FlightStackParams) -> None:
    # facing north: accelerate north = pitch nose down (θ < 0); east = roll right (φ > 0)
    sp = attitude_from_accel(paper_params, 1.0, 0.0, 0.0, 0.0)
    assert sp.pitch_rad == pytest.approx(-1.0 / G) and sp.roll_rad == pytest.approx(0.0)
    sp = attitude_from_accel(paper_params, 0.0, 1.0, 0.0, 0.0)
    assert sp.roll_rad == pytest.approx(1.0 / G) and sp.pitch_rad == pytest.approx(0.0)
    # facing east: north is to the left, so accelerating north rolls left
    sp = attitude_from_accel(paper_params, 1.0, 0.0, 0.0, math.pi / 2)
    assert sp.roll_rad == pytest.approx(-1.0 / G) and sp.pitch_rad == pytest.approx(0.0, abs=1e-12)
    # eq. (46): Δω_F = −m a_D / (8 k_F ω_h)
    p = paper_params
    sp = attitude_from_accel(p, 0.0, 0.0, -2.0, 0.0)
    assert sp.collective_radps == pytest.approx(
        p.mass_kg * 2.0 / (8 * p.k_f_n_per_rad2ps2 * p.hover_rotor_speed_radps))


def test_tilt_is_clamped_keeping_direction(paper_params: FlightStackParams) -> None:
    for exact in (False, True):
        sp = attitude_from_accel(paper_params, 30.0, 30.0, 0.0, 0.3, exact=exact)
        _, x, y, _ = euler_to_quat(sp.roll_rad, sp.pitch_rad, sp.yaw_rad)
        tilt = math.acos(1 - 2 * (x * x + y * y))
        assert tilt <= paper_params.max_tilt_rad + 0.02  # small-angle tilt ≈ √(φ²+θ²)
        assert tilt >= paper_params.max_tilt_rad - 0.05
        assert sp.pitch_rad < 0 and sp.roll_rad != 0.0


def test_exact_map_agrees_with_paper_for_small_commands(paper_params: FlightStackParams) -> None:
    a = attitude_from_accel(paper_params, 0.2, -0.1, 0.0, 0.7)
    b = attitude_from_accel(paper_params, 0.2, -0.1, 0.0, 0.7, exact=True)
    assert b.roll_rad == pytest.approx(a.roll_rad, rel=1e-3)
    assert b.pitch_rad == pytest.approx(a.pitch_rad, rel=1e-3)
    a = attitude_from_accel(paper_params, 0.0, 0.0, -0.2, 0.7)
    b = attitude_from_accel(paper_params, 0.0, 0.0, -0.2, 0.7, exact=True)
    assert b.collective_radps == pytest.approx(a.collective_radps, rel=0.01)


def test_non_finite_command_is_hover(paper_params: FlightStackParams) -> None:
    for exact in (False, True):
        sp = attitude_from_accel(paper_params, float("nan"), float("inf"), float("nan"),
                                 float("nan"), exact=exact)
        assert (sp.roll_rad, sp.pitch_rad, sp.yaw_rad) == (0.0, 0.0, 0.0)
        assert sp.collective_radps == pytest.approx(0.0, abs=1e-9)


def test_pva_is_pd_plus_feed_forward(paper_params: FlightStackParams) -> None:
    p = paper_params
    a = accel_from_pva(p, np.array([1.0, 2.0, -3.0]), np.array([0.5, 0.0, 0.0]),
                       np.array([0.1, 0.2, 0.3]), np.array([0.0, 2.0, -2.0]),
                       np.array([0.0, 1.0, 0.0]))
    expected = [0.1 + p.pva_kp[0] * 1.0 + p.pva_kd[0] * 0.5,
                0.2 + p.pva_kd[1] * -1.0,
                0.3 + p.pva_kp[2] * -1.0]
    assert np.allclose(a, expected)
    a = accel_from_pva(p, np.array([np.nan, 0.0, 0.0]), np.zeros(3), np.zeros(3), np.zeros(3),
                       np.zeros(3))
    assert np.array_equal(a, np.zeros(3))


# --- closed loop: the vehicle flies the stack ------------------------------------------------


@pytest.mark.parametrize("profile_name", PROFILES)
def test_attitude_steps_settle(profile_name: str) -> None:
    prof = load_named_profile(profile_name)
    for axis, settle_max_s in ((0, 0.25), (1, 0.25), (2, 1.0)):
        r = attitude_step_response(prof, axis, step_deg=10.0)
        assert r.overshoot_pct < 5.0, r
        assert r.settle_5pct_s < settle_max_s, r
        assert 0.0 < r.rise_90_s < r.settle_5pct_s, r


@pytest.mark.parametrize("profile_name", PROFILES)
def test_acceleration_commands_are_tracked(profile_name: str) -> None:
    prof = load_named_profile(profile_name)
    for a_cmd in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, -1.0), (0.0, 0.0, 1.0)):
        a = tracked_acceleration(prof, a_cmd, exact=False)
        axis = int(np.argmax(np.abs(a_cmd)))
        assert a[axis] == pytest.approx(a_cmd[axis], rel=0.05), (a_cmd, a)
        others = np.delete(a, axis)
        # the small-angle map loses cos(tilt) of the lift: 1 m/s² sideways sinks ≈ 0.005g
        assert np.all(np.abs(others) < 0.06), (a_cmd, a)
    a_cmd = (3.0, -2.0, -1.0)
    a = tracked_acceleration(prof, a_cmd, exact=True)
    assert np.allclose(a, a_cmd, atol=0.03), a
