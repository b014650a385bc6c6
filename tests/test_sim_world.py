"""The lockstep world: determinism, contact, sensors, wind, camera timing, bad configuration."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from companion.control.mixer import RotorSpeeds
from companion.control.setpoint import Setpoint, SetpointKind
from companion.messages import VehicleState
from companion.profile import Profile, load_named_profile
from companion.sim.contact import ContactModel, ContactOutcome
from companion.sim.platform import PlatformConfig
from companion.sim.sensors import SensorConfig, Sensors
from companion.sim.wind import Wind, WindConfig
from companion.sim.world import World, WorldConfig

HOVER = Setpoint(0.0, SetpointKind.ACCELERATION, np.zeros(3), 0.0)


def pva(pos: np.ndarray, vel: np.ndarray) -> Setpoint:
    return Setpoint(0.0, SetpointKind.PVA, np.zeros(3), 0.0, pos, vel)


@pytest.fixture(scope="module")
def paper() -> Profile:
    return load_named_profile("paper")


def _noisy_config(**kw: object) -> WorldConfig:
    base: dict[str, object] = {
        "platform": PlatformConfig(pattern="random_turns", speed_mps=1.0, turn_rate_max_dps=40.0),
        "wind": WindConfig(mean_ned_mps=(1.0, 0.0, 0.0), gust_std_mps=(0.5, 0.5, 0.2)),
        "sensors": SensorConfig(position_noise_std_m=(0.05, 0.05, 0.1),
                                velocity_noise_std_mps=(0.1, 0.1, 0.1),
                                attitude_noise_std_deg=0.5, gyro_noise_std_radps=0.01),
    }
    base.update(kw)
    return WorldConfig(**base)  # type: ignore[arg-type]


def _fly(world: World, seconds: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    truth, reported, platform = [], [], []
    for _ in range(round(seconds / world.dt_s)):
        plat = world.platform.state(world.t_s)
        sp = pva(plat.pos_ned_m + np.array([0.0, 0.0, -2.0]), plat.vel_ned_mps)
        out = world.step(sp, world.t_s)
        truth.append(np.concatenate([out.truth.pos_ned_m, out.truth.q_world_body]))
        reported.append(np.concatenate([out.state.pos_ned_m, out.state.q_world_body]))
        platform.append(out.platform.pos_ned_m)
    return np.array(truth), np.array(reported), np.array(platform)


def test_same_seed_is_bit_identical_and_seeds_differ(paper: Profile) -> None:
    a = _fly(World(paper, _noisy_config(), seed=11), 2.0)
    b = _fly(World(paper, _noisy_config(), seed=11), 2.0)
    c = _fly(World(paper, _noisy_config(), seed=12), 2.0)
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x, y)
    for x, z in zip(a, c, strict=True):
        assert not np.array_equal(x, z)


def test_streams_are_independent(paper: Profile) -> None:
    """Sensor noise does not feed the flight stack, and does not shift the wind's stream."""
    a = _fly(World(paper, _noisy_config(), seed=5), 1.0)
    b = _fly(World(paper, _noisy_config(sensors=SensorConfig.ideal()), seed=5), 1.0)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[2], b[2])
    assert not np.array_equal(a[1], b[1])


def test_hover_in_the_world_holds_position(paper: Profile) -> None:
    world = World(paper, WorldConfig(sensors=SensorConfig.ideal()), seed=0)
    for _ in range(1000):
        out = world.step(HOVER, world.t_s)
    assert out.t_s == pytest.approx(10.0)
    assert np.linalg.norm(out.truth.pos_ned_m - [0.0, 0.0, -3.0]) < 1e-3
    assert np.array_equal(out.state.pos_ned_m, out.truth.pos_ned_m)


def test_step_time_must_be_the_worlds(paper: Profile) -> None:
    world = World(paper, WorldConfig(), seed=0)
    world.step(HOVER, 0.0)
    with pytest.raises(ValueError, match="world is at"):
        world.step(HOVER, 0.0)
    with pytest.raises(TypeError, match="unknown world command"):
        world.step("up", world.t_s)  # type: ignore[arg-type]


# --- contact -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def contact(paper: Profile) -> ContactModel:
    return ContactModel(paper.pad, paper.safety, gear_height_m=0.05)


def _touch(contact: ContactModel, offset_ne: tuple[float, float], vel: tuple[float, float, float],
           tilt_deg: float = 0.0, platform_yaw: float = 0.0, down_m: float | None = None,
           prev_bottom: float = -0.5):
    plat_pos = np.array([10.0, 5.0, contact.top_down_m])
    plat_vel = np.array([0.3, 0.0, 0.0])
    down = contact.top_down_m - contact.gear_height_m + 0.001 if down_m is None else down_m
    pos = np.array([10.0 + offset_ne[0], 5.0 + offset_ne[1], down])
    return contact.check(1.0, pos, plat_vel + np.array(vel), math.radians(tilt_deg),
                         plat_pos, plat_vel, platform_yaw, prev_bottom)


def test_contact_classification(contact: ContactModel, paper: Profile) -> None:
    sf = paper.safety
    td = _touch(contact, (0.03, -0.02), (0.1, 0.0, 0.3))
    assert td is not None and td.outcome is ContactOutcome.LANDED and td.on_platform
    assert td.offset_m == pytest.approx(math.hypot(0.03, 0.02))
    assert td.vertical_speed_mps == pytest.approx(0.3)
    assert td.horizontal_speed_mps == pytest.approx(0.1)
    cases = [
        (((0.14, 0.0), (0.0, 0.0, 0.2)), ContactOutcome.CRASH_OFF_PAD),  # on the top, off the pad
        (((0.0, 0.0), (0.0, 0.0, sf.touchdown_max_vertical_speed_mps + 0.1)),
         ContactOutcome.CRASH_VERTICAL_SPEED),
        (((0.0, 0.0), (sf.touchdown_max_relative_speed_mps + 0.1, 0.0, 0.2)),
         ContactOutcome.CRASH_HORIZONTAL_SPEED),
    ]
    for (offset, vel), expected in cases:
        td = _touch(contact, offset, vel)
        assert td is not None and td.outcome is expected, (offset, vel, td)
    td = _touch(contact, (0.0, 0.0), (0.0, 0.0, 0.2), tilt_deg=sf.touchdown_max_tilt_deg + 1)
    assert td is not None and td.outcome is ContactOutcome.CRASH_TILT
    # beside the platform, above the ground: nothing; at the ground: a crash
    assert _touch(contact, (0.5, 0.0), (0.0, 0.0, 0.2)) is None
    td = _touch(contact, (0.5, 0.0), (0.0, 0.0, 0.2), down_m=-0.04)
    assert td is not None and td.outcome is ContactOutcome.CRASH_GROUND and not td.on_platform
    # came over the footprint below the top: the side
    td = _touch(contact, (0.0, 0.0), (0.0, 0.0, 0.0), prev_bottom=0.0)
    assert td is not None and td.outcome is ContactOutcome.CRASH_PLATFORM_SIDE


def test_contact_footprint_turns_with_the_platform(paper: Profile) -> None:
    pad = paper.pad.model_copy(update={"platform_length_m": 1.0, "platform_width_m": 0.4})
    contact = ContactModel(pad, paper.safety, 0.05)
    ahead = (0.4, 0.0)  # 0.4 m north: inside along the heading, outside across it
    assert _touch(contact, ahead, (0.0, 0.0, 0.2), platform_yaw=0.0) is not None
    assert _touch(contact, ahead, (0.0, 0.0, 0.2), platform_yaw=math.pi / 2) is None


def test_landing_on_the_moving_platform_then_riding(paper: Profile) -> None:
    cfg = WorldConfig(platform=PlatformConfig(pattern="circle", speed_mps=0.5, radius_m=3.0),
                      sensors=SensorConfig.ideal(), initial={"pos_ned_m": (0.0, 0.0, -1.5)})
    world = World(paper, cfg, seed=0)
    out = None
    for _ in range(1000):
        plat = world.platform.state(world.t_s)
        down = min(-1.5 + 0.4 * world.t_s, 0.0)  # descend at 0.4 m/s through the top
        sp = pva(np.array([plat.pos_ned_m[0], plat.pos_ned_m[1], down]),
                 np.array([plat.vel_ned_mps[0], plat.vel_ned_mps[1], 0.4]))
        out = world.step(sp, world.t_s)
        if out.touchdown is not None:
            break
    assert out is not None and out.touchdown is not None
    assert out.touchdown.outcome is ContactOutcome.LANDED, out.touchdown.reason
    offset = out.truth.pos_ned_m[:2] - out.platform.pos_ned_m[:2]
    for _ in range(100):
        out = world.step(sp, world.t_s)
    assert out.truth.landed
    # carried around the circle: same distance from the pad centre, at the platform's speed
    later = out.truth.pos_ned_m[:2] - out.platform.pos_ned_m[:2]
    assert np.linalg.norm(later) == pytest.approx(np.linalg.norm(offset), abs=1e-9)
    assert np.linalg.norm(out.truth.vel_ned_mps) == pytest.approx(0.5, rel=0.05)


def test_falling_onto_the_ground_is_a_crash_and_stops(paper: Profile) -> None:
    world = World(paper, WorldConfig(platform=PlatformConfig(start_ned_m=(20.0, 0.0))), seed=0)
    out = None
    for _ in range(300):
        out = world.step(RotorSpeeds(0.0, 0.0, 0.0, 0.0), world.t_s)
    assert out is not None and out.touchdown is not None
    assert out.touchdown.outcome is ContactOutcome.CRASH_GROUND
    assert out.touchdown.vertical_speed_mps > 5.0
    assert np.allclose(out.truth.vel_ned_mps, 0.0)
    assert out.truth.pos_ned_m[2] == pytest.approx(-0.05)


# --- sensors and wind ---------------------------------------------------------------------


def _truth(t: float) -> VehicleState:
    return VehicleState(t_s=t, pos_ned_m=np.array([t, 2 * t, -1.0]),
                        vel_ned_mps=np.array([1.0, 2.0, 0.0]), q_world_body=np.array([1.0, 0, 0, 0]))


def test_sensors_sample_hold_delay_bias_and_noise() -> None:
    cfg = SensorConfig(position_rate_hz=10.0, delay_s=0.05, position_bias_m=(0.0, 0.0, 0.5))
    s = Sensors(cfg, np.random.default_rng(0))
    times = np.round(np.arange(0.0, 1.0, 0.01), 10)
    reported = np.array([s.step(_truth(t)).pos_ned_m for t in times])
    changes = times[1:][np.any(np.diff(reported, axis=0) != 0.0, axis=1)]
    assert np.allclose(np.diff(changes), 0.1)  # new fixes at 10 Hz only
    k = 30  # t = 0.30 s: a fix taken now shows the truth of 0.25 s, plus the bias
    assert np.allclose(reported[k], [0.25, 0.5, -0.5])
    noisy = Sensors(SensorConfig(position_rate_hz=None, position_noise_std_m=(0.1, 0.2, 0.0)),
                    np.random.default_rng(1))
    err = np.array([noisy.step(_truth(t)).pos_ned_m - _truth(t).pos_ned_m
                    for t in np.arange(0.0, 20.0, 0.01)])
    assert np.std(err, axis=0) == pytest.approx([0.1, 0.2, 0.0], abs=0.01)
    ideal = Sensors(SensorConfig.ideal(), np.random.default_rng(2))
    assert np.array_equal(ideal.step(_truth(0.37)).pos_ned_m, _truth(0.37).pos_ned_m)


def test_wind_gusts_have_the_configured_statistics() -> None:
    cfg = WindConfig(mean_ned_mps=(2.0, -1.0, 0.0), gust_std_mps=(1.0, 0.5, 0.0),
                     gust_time_constant_s=1.0)
    wind = Wind(cfg, np.random.default_rng(4))
    dt = 0.01
    samples = np.array([wind.step(dt) for _ in range(200_000)])
    # standard error of the mean: σ √(2τ/T) ≈ 0.03 m/s here
    assert samples.mean(axis=0) == pytest.approx([2.0, -1.0, 0.0], abs=0.1)
    assert samples.std(axis=0) == pytest.approx([1.0, 0.5, 0.0], abs=0.05)
    g = samples[:, 0] - samples[:, 0].mean()
    lag = round(1.0 / dt)
    rho = float(np.mean(g[:-lag] * g[lag:]) / np.var(g))
    assert rho == pytest.approx(math.exp(-1.0), abs=0.06)  # correlation time τ


# --- camera timing with a stand-in renderer -----------------------------------------------


class _RecordingRenderer:
    def __init__(self) -> None:
        self.calls: list[tuple[float, np.ndarray]] = []

    def render(self, vehicle_pos_ned, R_world_body, platform_pos_ned, platform_yaw_rad, *,
               vel_ned_mps=None, omega_body_radps=None, t_s=0.0, platform_vel_ned_mps=None):  # type: ignore[no-untyped-def]
        self.calls.append((t_s, np.array(vehicle_pos_ned)))
        return np.full((4, 4), len(self.calls), dtype=np.uint8)


def test_frames_at_camera_rate_with_latency(paper: Profile) -> None:
    prof = paper.model_copy(update={
        "camera": paper.camera.model_copy(update={"rate_hz": 30.0, "latency_s": 0.045}),
        "airframe": paper.airframe.model_copy(update={"linear_drag_n_per_mps": (0.0, 0.0, 0.0)}),
    })
    rec = _RecordingRenderer()
    cfg = WorldConfig(initial={"vel_ned_mps": (1.0, 0.0, 0.0)}, sensors=SensorConfig.ideal())
    world = World(prof, cfg, seed=0, renderer=rec)
    delivered = []
    for _ in range(100):
        out = world.step(HOVER, world.t_s)
        for f in out.frames:
            delivered.append((out.t_s, f))
    capture_t = np.array([f.t_s for _, f in delivered])
    # captures at the first inner step at or after k/30 s
    assert np.allclose(capture_t, np.ceil(np.arange(len(capture_t)) * 1000 / 30 - 1e-9) / 1000)
    assert [f.frame_id for _, f in delivered] == list(range(len(delivered)))
    for t_out, f in delivered:
        assert t_out >= f.t_s + 0.045 - 1e-9 and t_out < f.t_s + 0.045 + world.dt_s + 1e-9
    # the renderer saw the vehicle where it was at the capture time (flying north at 1 m/s)
    assert len(rec.calls) > len(delivered)  # the last captures are still in flight
    for t, pos in rec.calls:
        assert pos[0] == pytest.approx(t, abs=1e-9)


# --- configuration ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kw", "match"),
    [
        ({"inner_rate_hz": 1000.0, "outer_rate_hz": 300.0}, "whole number"),
        ({"inner_rate_hz": 400.0, "outer_rate_hz": 800.0}, "whole number"),
        ({"inner_rate_hz": 100.0}, "greater than or equal to 250"),
        ({"initial": {"pos_ned_m": (0.0, 0.0, 1.0)}}, "above the ground"),
        ({"wind": {"gust_std_mps": (-1.0, 0.0, 0.0)}}, "greater than or equal"),
        ({"sensors": {"delay_s": -0.1}}, "greater than or equal"),
        ({"platform": {"pattern": "circle", "speed_mps": 2.0}}, "needs radius_m"),
        ({"gravity": 3.0}, "Extra inputs"),
    ],
)
def test_impossible_worlds_are_refused(kw: dict[str, object], match: str) -> None:
    with pytest.raises(ValidationError, match=match):
        WorldConfig(**kw)  # type: ignore[arg-type]


def test_rates_come_from_the_profile_unless_given(paper: Profile) -> None:
    world = World(paper, WorldConfig(), seed=0)
    assert world.dt_s == pytest.approx(1.0 / paper.control.position_rate_hz)
    world = World(paper, WorldConfig(inner_rate_hz=2000.0, outer_rate_hz=50.0), seed=0)
    assert world.dt_s == pytest.approx(0.02)
    world.step(HOVER, 0.0)
    assert world.t_s == pytest.approx(0.02)
    slow = paper.model_copy(update={"control": paper.control.model_copy(
        update={"position_rate_hz": 300.0})})
    with pytest.raises(ValueError, match="whole number"):
        World(slow, WorldConfig(), seed=0)


def test_starting_inside_the_platform_is_refused(paper: Profile) -> None:
    with pytest.raises(ValueError, match="inside the platform"):
        World(paper, WorldConfig(initial={"pos_ned_m": (0.0, 0.0, -0.1)}), seed=0)


# --- resting, take-off and disarming ----------------------------------------------------------


def test_take_off_from_the_ground_and_land_again(paper: Profile) -> None:
    cfg = WorldConfig(initial={"pos_ned_m": (5.0, 0.0, 0.0), "resting": True, "armed": False},
                      sensors=SensorConfig.ideal())
    world = World(paper, cfg, seed=0)
    for _ in range(100):  # disarmed on the ground: stays, motors off
        out = world.step(None, world.t_s)
    assert out.truth.landed and not out.truth.armed
    assert np.allclose(out.truth.pos_ned_m, [5.0, 0.0, -0.05]) and out.touchdown is None
    target = np.array([5.0, 0.0, -2.0])
    for _ in range(500):  # armed, climb to 2 m
        out = world.step(pva(target, np.zeros(3)), world.t_s)
    assert not out.truth.landed and out.touchdown is None
    assert np.linalg.norm(out.truth.pos_ned_m - target) < 0.05
    for _ in range(800):  # descend at 0.5 m/s to below the ground: lands on it
        down = min(out.truth.pos_ned_m[2] + 0.005, 0.5)
        out = world.step(pva(np.array([5.0, 0.0, down]), np.array([0.0, 0.0, 0.5])), world.t_s)
        if out.touchdown is not None:
            break
    assert out.touchdown is not None and out.touchdown.outcome is ContactOutcome.CRASH_GROUND
    assert out.touchdown.vertical_speed_mps < 1.0  # a gentle touchdown, but not on the pad
    assert out.truth.landed


def test_standing_on_the_moving_platform_rides_then_takes_off(paper: Profile) -> None:
    cfg = WorldConfig(platform=PlatformConfig(pattern="straight", speed_mps=1.0),
                      initial={"pos_ned_m": (0.05, 0.0, 0.0), "resting": True},
                      sensors=SensorConfig.ideal())
    world = World(paper, cfg, seed=0)
    out = world.step(None, 0.0)
    for _ in range(199):
        out = world.step(None, world.t_s)
    assert out.truth.landed
    assert out.truth.pos_ned_m[0] - out.platform.pos_ned_m[0] == pytest.approx(0.05, abs=1e-9)
    assert out.truth.pos_ned_m[2] == pytest.approx(-0.1 - 0.05)
    assert out.truth.vel_ned_mps[0] == pytest.approx(1.0)
    for _ in range(200):
        p = out.platform
        out = world.step(pva(p.pos_ned_m + np.array([0.0, 0.0, -1.5]), p.vel_ned_mps), world.t_s)
    assert not out.truth.landed and out.touchdown is None
    assert out.truth.pos_ned_m[2] < -1.0


def test_disarmed_in_flight_the_motors_stop_and_it_falls(paper: Profile) -> None:
    world = World(paper, WorldConfig(platform=PlatformConfig(start_ned_m=(20.0, 0.0))), seed=0)
    for _ in range(50):
        out = world.step(None, world.t_s)
    assert max(world.vehicle.rotor_speeds) < 1.0 and not out.truth.armed
    assert out.truth.vel_ned_mps[2] > 3.0


_WILD = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                  st.sampled_from([1e308, -1e308, float("nan"), float("inf"), 0.0]))


@settings(max_examples=30, deadline=None)
@given(st.lists(st.tuples(_WILD, _WILD, _WILD, _WILD, st.booleans()), min_size=1, max_size=8))
def test_nothing_non_finite_comes_out_whatever_the_commands(
    commands: list[tuple[float, float, float, float, bool]],
) -> None:
    world = World(load_named_profile("paper"), WorldConfig(sensors=SensorConfig.ideal()), seed=0)
    for a, b, c, yaw, as_pva in commands:
        vec = np.array([a, b, c])
        sp = (Setpoint(world.t_s, SetpointKind.PVA, vec, yaw, vec, vec) if as_pva
              else Setpoint(world.t_s, SetpointKind.ACCELERATION, vec, yaw))
        for _ in range(5):
            out = world.step(sp, world.t_s)
            assert out.truth.is_finite() and out.state.is_finite()
            assert all(math.isfinite(w) for w in world.vehicle.rotor_speeds)


def test_the_real_renderer_delivers_camera_sized_frames(paper: Profile) -> None:
    pytest.importorskip("companion.sim.render")
    world = World(paper, WorldConfig(), seed=0, render=True)
    frames = []
    for _ in range(10):
        frames += world.step(HOVER, world.t_s).frames
    assert [f.t_s for f in frames] == pytest.approx([0.0, 0.02, 0.04, 0.06, 0.08])
    for f in frames:
        assert f.image.dtype == np.uint8
        assert f.image.shape == (paper.camera.height_px, paper.camera.width_px)
    again = World(paper, WorldConfig(), seed=0, render=True)
    first = again.step(HOVER, 0.0).frames[0]
    assert np.array_equal(first.image, frames[0].image)  # same seed, same pixels
