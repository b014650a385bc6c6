"""The simulated quadrotor's physics: hover, free fall, motors, drag, rigid-body rotation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from companion.control.attitude import (
    AttitudeController,
    FlightStackParams,
    attitude_from_accel,
)
from companion.control.mixer import Mixer
from companion.geometry import euler_to_quat, quat_to_rot
from companion.profile import GRAVITY_MPS2, Airframe, load_named_profile
from companion.sim.vehicle import Vehicle

PROFILES = ["paper", "px4_x500", "ardupilot_quad"]


def _airframe(name: str = "paper", **update: object) -> Airframe:
    return load_named_profile(name).airframe.model_copy(update=update)


@pytest.mark.parametrize("profile_name", PROFILES)
def test_open_loop_hover_at_hover_speed_holds_position(profile_name: str) -> None:
    af = _airframe(profile_name)
    w = af.hover_rotor_speed_radps
    v = Vehicle(af, pos_ned_m=(1.0, 2.0, -3.0), rotor_speeds_radps=(w, w, w, w))
    for _ in range(10_000):
        v.step((w, w, w, w), 0.001)
    drift = math.dist((v.pn, v.pe, v.pd), (1.0, 2.0, -3.0))
    assert drift < 1e-3
    assert abs(v.p) + abs(v.q) + abs(v.r) < 1e-9


@pytest.mark.parametrize("profile_name", PROFILES)
def test_closed_loop_hover_with_zero_command_holds_position(profile_name: str) -> None:
    prof = load_named_profile(profile_name)
    params = FlightStackParams.from_profile(prof)
    ctl = AttitudeController(params)
    v = Vehicle(prof.airframe, pos_ned_m=(0.0, 0.0, -3.0),
                q_world_body=tuple(euler_to_quat(0.0, 0.0, 0.5)))
    sp = attitude_from_accel(params, 0.0, 0.0, 0.0, 0.5)
    for _ in range(10_000):
        e = v.euler()
        v.step(ctl.rotor_speeds(sp, e[0], e[1], e[2], v.p, v.q, v.r), 0.001)
    assert math.dist((v.pn, v.pe, v.pd), (0.0, 0.0, -3.0)) < 1e-3
    assert v.euler()[2] == pytest.approx(0.5, abs=1e-6)


@pytest.mark.parametrize("w_rotor", [0.0, 150.0])
def test_free_fall_conserves_energy(w_rotor: float) -> None:
    af = _airframe(rotor_speed_min_radps=0.0, linear_drag_n_per_mps=(0.0, 0.0, 0.0))
    v = Vehicle(af, pos_ned_m=(0.0, 0.0, -100.0), vel_ned_mps=(1.0, -2.0, 0.5),
                rotor_speeds_radps=(w_rotor,) * 4)
    thrust_accel = 4.0 * af.k_f_n_per_rad2ps2 * w_rotor**2 / af.mass_kg  # upwards, level

    def energy_per_kg() -> float:
        # kinetic + potential − work of the (constant, vertical) thrust: down is +z
        return 0.5 * (v.vn**2 + v.ve**2 + v.vd**2) - (GRAVITY_MPS2 - thrust_accel) * v.pd

    e0 = energy_per_kg()
    for _ in range(3000):
        v.step((w_rotor,) * 4, 0.001)
    assert v.vd > 20.0  # it did fall
    assert energy_per_kg() == pytest.approx(e0, rel=1e-12, abs=1e-9)


def test_motor_lag_is_first_order_and_clamped() -> None:
    af = _airframe()
    v = Vehicle(af, rotor_speeds_radps=(500.0,) * 4)
    tau = af.motor_time_constant_s
    n = round(tau / 0.0001)
    for _ in range(n):
        v.step((1000.0, 1000.0, 5000.0, -10.0), 0.0001)
    assert v.w1 == pytest.approx(500.0 + 500.0 * (1 - math.exp(-1)), rel=1e-9)
    hi, lo = af.rotor_speed_max_radps, af.rotor_speed_min_radps
    assert v.w3 == pytest.approx(500.0 + (hi - 500.0) * (1 - math.exp(-1)), rel=1e-9)
    assert v.w4 == pytest.approx(500.0 + (lo - 500.0) * (1 - math.exp(-1)), rel=1e-9)
    v.step((float("nan"),) * 4, 0.001)
    assert all(math.isfinite(w) for w in v.rotor_speeds)


@pytest.mark.parametrize("configuration", ["+", "x"])
def test_mixer_deviations_turn_the_right_way(configuration: str) -> None:
    """A positive Δω_φ, Δω_θ, Δω_ψ gives a positive roll, pitch, yaw rate (FRD)."""
    af = _airframe(configuration=configuration)
    mixer = Mixer(af.configuration, af.rotor_speed_min_radps, af.rotor_speed_max_radps)
    w_h = af.hover_rotor_speed_radps
    for axis in range(3):
        dev = [0.0, 0.0, 0.0]
        dev[axis] = 50.0
        cmd = mixer.mix(w_h, *dev)
        v = Vehicle(af, pos_ned_m=(0.0, 0.0, -10.0), rotor_speeds_radps=cmd)
        v.step(cmd, 0.001)
        rates = np.array([v.p, v.q, v.r])
        assert rates[axis] > 0.0
        # cross-coupling only through the second-order terms of ω² (k_M Δω² in yaw)
        assert np.all(np.abs(np.delete(rates, axis)) < 5e-3 * abs(rates[axis]))
        # the total thrust changes only to second order: Σ k_F Δω² / m at most
        assert abs(v.accel_d) <= 4 * af.k_f_n_per_rad2ps2 * 50.0**2 / af.mass_kg + 1e-12


def test_drag_is_against_the_air_and_in_body_axes() -> None:
    # isotropic drag: the hovering vehicle drifts to the wind speed
    af = _airframe(linear_drag_n_per_mps=(0.2, 0.2, 0.2))
    w = af.hover_rotor_speed_radps
    v = Vehicle(af, pos_ned_m=(0.0, 0.0, -50.0))
    for _ in range(30_000):
        v.step((w,) * 4, 0.001, 0.0, 2.0, 0.0)
    assert v.ve == pytest.approx(2.0, abs=1e-3) and abs(v.vn) < 1e-9
    # anisotropic: facing east, the body-x coefficient acts on the east velocity
    af = _airframe(linear_drag_n_per_mps=(0.3, 0.1, 0.0))
    v = Vehicle(af, pos_ned_m=(0.0, 0.0, -50.0), vel_ned_mps=(1.0, 1.0, 0.0),
                q_world_body=tuple(euler_to_quat(0.0, 0.0, math.pi / 2)))
    v.step((w,) * 4, 0.001)
    assert v.accel_e == pytest.approx(-0.3 / af.mass_kg, rel=1e-9)
    assert v.accel_n == pytest.approx(-0.1 / af.mass_kg, rel=1e-9)


def test_torque_free_rotation_conserves_angular_momentum_and_energy() -> None:
    af = _airframe(inertia_kgm2=(0.002, 0.003, 0.0045), rotor_speed_min_radps=0.0)
    v = Vehicle(af, q_world_body=tuple(euler_to_quat(0.2, -0.1, 0.3)),
                omega_body_radps=(3.0, 0.1, 1.0), rotor_speeds_radps=(0.0,) * 4)
    inertia = np.array(af.inertia_kgm2)

    def momentum_world() -> np.ndarray:
        R = quat_to_rot(np.array([v.qw, v.qx, v.qy, v.qz]))
        return np.asarray(R @ (inertia * np.array([v.p, v.q, v.r])))

    def energy() -> float:
        w = np.array([v.p, v.q, v.r])
        return float(0.5 * w @ (inertia * w))

    L0, E0 = momentum_world(), energy()
    for _ in range(2000):
        v.step((0.0,) * 4, 0.0005)
    assert np.allclose(momentum_world(), L0, rtol=0, atol=2e-3 * np.linalg.norm(L0))
    assert energy() == pytest.approx(E0, rel=2e-3)
    assert math.isclose(v.qw**2 + v.qx**2 + v.qy**2 + v.qz**2, 1.0, rel_tol=1e-12)


def test_state_is_a_vehicle_state_and_bad_input_is_refused() -> None:
    v = Vehicle(_airframe(), pos_ned_m=(1.0, 2.0, -3.0))
    s = v.state(1.5)
    assert s.t_s == 1.5 and s.is_finite()
    assert np.allclose(s.pos_ned_m, [1.0, 2.0, -3.0])
    with pytest.raises(ValueError, match="finite"):
        Vehicle(_airframe(), pos_ned_m=(float("nan"), 0.0, 0.0))
    with pytest.raises(ValueError, match="dt_s"):
        v.step((0.0,) * 4, 0.0)


# --- the fast scalar step against a plain vector reference ----------------------------------


def _reference_step(af: Airframe, x: dict[str, np.ndarray], cmd: np.ndarray, dt: float,
                    wind: np.ndarray) -> dict[str, np.ndarray]:
    """The same physics written with vectors and cross products, straight from the equations."""
    from companion.control.mixer import LAYOUTS
    from companion.geometry import quat_mul

    lo, hi = af.rotor_speed_min_radps, af.rotor_speed_max_radps
    w = x["w"] + (np.clip(cmd, lo, hi) - x["w"]) * (1 - math.exp(-dt / af.motor_time_constant_s))
    thrust = af.k_f_n_per_rad2ps2 * w**2
    R = quat_to_rot(x["q"])
    drag_body = -np.array(af.linear_drag_n_per_mps) * (R.T @ (x["v"] - wind))
    force_world = R @ (np.array([0.0, 0.0, -thrust.sum()]) + drag_body)
    a = force_world / af.mass_kg + np.array([0.0, 0.0, GRAVITY_MPS2])
    moment = np.zeros(3)
    for rotor, t_i, w_i in zip(LAYOUTS[af.configuration], thrust, w, strict=True):
        arm = af.arm_length_m * np.array([rotor.x, rotor.y, 0.0])
        moment += np.cross(arm, [0.0, 0.0, -t_i])
        moment[2] += rotor.yaw_sign * af.k_m_nm_per_rad2ps2 * w_i**2
    inertia = np.array(af.inertia_kgm2)
    omega = x["omega"] + dt * (moment - np.cross(x["omega"], inertia * x["omega"])) / inertia
    angle = np.linalg.norm(omega) * dt
    axis = omega / np.linalg.norm(omega)
    dq = np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])
    q = quat_mul(x["q"], dq)
    return {"p": x["p"] + x["v"] * dt + 0.5 * a * dt * dt, "v": x["v"] + a * dt,
            "q": q / np.linalg.norm(q), "omega": omega, "w": w}


@pytest.mark.parametrize("configuration", ["+", "x"])
def test_fast_step_agrees_with_the_vector_reference(configuration: str) -> None:
    rng = np.random.default_rng(42)
    for drag in ((0.05, 0.05, 0.05), (0.3, 0.1, 0.02)):
        af = _airframe(configuration=configuration, linear_drag_n_per_mps=drag,
                       inertia_kgm2=(0.002, 0.003, 0.0045))
        for _ in range(20):
            q = rng.normal(size=4)
            x = {"p": rng.normal(size=3), "v": rng.normal(size=3) * 3,
                 "q": q / np.linalg.norm(q), "omega": rng.normal(size=3) * 2,
                 "w": rng.uniform(200, 1500, 4)}
            cmd, wind, dt = rng.uniform(0, 2000, 4), rng.normal(size=3), 0.001
            v = Vehicle(af, x["p"], x["v"], x["q"], x["omega"], x["w"])
            v.step(tuple(cmd), dt, *wind)
            ref = _reference_step(af, x, cmd, dt, wind)
            assert np.allclose([v.pn, v.pe, v.pd], ref["p"], rtol=0, atol=1e-12)
            assert np.allclose([v.vn, v.ve, v.vd], ref["v"], rtol=0, atol=1e-12)
            assert np.allclose([v.p, v.q, v.r], ref["omega"], rtol=0, atol=1e-12)
            assert np.allclose([v.qw, v.qx, v.qy, v.qz], ref["q"], rtol=0, atol=1e-12)
            assert np.allclose(v.rotor_speeds, ref["w"], rtol=0, atol=1e-9)
