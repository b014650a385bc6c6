"""The simulated world: vehicle, platform, wind, contact, sensors and (optionally) the camera.

``World.step(command, t_s)`` applies a command from ``t_s`` for one outer period (default
10 ms, the paper's 100 Hz position loop) and returns what happened by the end of it. Inside,
the paper's flight stack (:mod:`companion.control.attitude`) and the rigid body run at the
inner rate (default 1000 Hz, the paper's attitude loop). Time is explicit (an integer count
of inner steps); randomness comes from one seed split into one stream per component
(``np.random.SeedSequence(seed, spawn_key=(i,))`` with a fixed i per component, so adding a
component never shifts the others' streams): same seed, bit-identical run.

Commands (held over the outer period):

- :class:`~companion.control.setpoint.Setpoint` of kind ACCELERATION — NED acceleration
  (0 = hover) and yaw, through eq. (41)–(50); of kind PVA — position, velocity and
  acceleration feed-forward through the PVA loop, then as above;
- :class:`AttitudeSetpoint` — straight into the attitude loops (eq. 47–50);
- :class:`RotorSpeeds` — rotor speed commands passed through to the motors.

The flight stack inside the world (like an autopilot's own estimator) uses the truth; what the
companion sees is ``WorldStep.state``, the sensor model's report. Camera frames are captured
at ``camera.rate_hz`` (the capture at inner step k shows the state at t = k·dt), rendered at
once (or, with ``lazy_frames``, when first used and only as much as is asked for), and
delivered ``camera.latency_s`` later, stamped with their capture time. The inner loop runs
compiled (``inner.c``, bit-identical to the Python code here) when it builds.
``None`` as the command means disarmed: the motors are off and spin down to zero.

Contact (:mod:`companion.sim.contact`) is classified once, at the moment the vehicle meets
the platform top or the ground. From then on the vehicle *rests* on that surface: on the
platform it is carried with it, keeping its offset and heading relative to the pad; on the
ground it stays put. A resting vehicle lifts off again when its thrust carries it more than
1 mm above the surface (a take-off), and the next contact is classified again. A vehicle can
also start resting (``initial.resting``: on the platform top when it starts over the
footprint, else on the ground), which is how a take-off from the ground is simulated.
"""

from __future__ import annotations

import functools
import math
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol

import numpy as np
from numpy.typing import NDArray
from pydantic import Field, model_validator

from companion.control.attitude import (
    AttitudeController,
    AttitudeSetpoint,
    FlightStackParams,
    accel_from_pva,
    attitude_from_accel,
    euler_from_quat,
)
from companion.control.mixer import RotorSpeeds
from companion.control.setpoint import Setpoint, SetpointKind
from companion.geometry import PinholeCamera, euler_to_quat, quat_to_rot
from companion.messages import VehicleState
from companion.profile import Finite, Model, NonNeg, Pos, Profile, Vec3
from companion.sim.contact import ContactModel, Touchdown
from companion.sim.inner_kernel import load_inner_kernel
from companion.sim.platform import Platform, PlatformConfig, PlatformState
from companion.sim.sensors import SensorConfig, Sensors
from companion.sim.vehicle import Vehicle
from companion.sim.wind import Wind, WindConfig

FloatArray = NDArray[np.float64]
Command = Setpoint | AttitudeSetpoint | RotorSpeeds | None

# one random stream per component; append new components, never renumber
STREAM_WIND, STREAM_SENSORS, STREAM_PLATFORM, STREAM_RENDERER = 0, 1, 2, 3


_NO_ROTOR_CMD = RotorSpeeds(0.0, 0.0, 0.0, 0.0)  # (an immutable tuple: one for every step)


def component_rng(seed: int, stream: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(stream,)))


LIFTOFF_M = 1e-3  # a resting vehicle this far above its surface is flying again
MIN_INNER_RATE_HZ = 250.0  # the attitude PD and the motor lag need at least this


class VehicleInit(Model):
    pos_ned_m: Vec3 = Field(default=(0.0, 0.0, -3.0),
                            description="with resting: only north and east are used")
    vel_ned_mps: Vec3 = (0.0, 0.0, 0.0)
    yaw_deg: Finite = 0.0
    resting: bool = Field(default=False, description="start standing on the surface below")
    armed: bool = True


def _rate_ratio(inner_hz: float, outer_hz: float) -> int:
    ratio = inner_hz / outer_hz
    if ratio < 1.0 - 1e-9 or abs(ratio - round(ratio)) > 1e-9:
        raise ValueError(
            f"inner rate {inner_hz:g} Hz / outer rate {outer_hz:g} Hz = {ratio:g} must be a "
            "whole number ≥ 1"
        )
    return round(ratio)


class WorldConfig(Model):
    """The simulated world (a scenario embeds it).

    The inner (attitude loop and rigid body) and outer (``step``) rates default to the
    profile's ``control.attitude_rate_hz`` and ``control.position_rate_hz`` (the paper: 1000
    and 100 Hz).
    """

    inner_rate_hz: Pos | None = Field(default=None, ge=MIN_INNER_RATE_HZ, le=20000.0)
    outer_rate_hz: Pos | None = Field(default=None, le=20000.0)
    attitude_mapping: Literal["paper", "exact"] = Field(
        default="paper", description="eq. (41)-(46) small-angle map, or the exact one"
    )
    gear_height_m: NonNeg = Field(default=0.05, le=2.0, description="CoM to the gear's bottom")
    initial: VehicleInit = VehicleInit()
    platform: PlatformConfig = PlatformConfig()
    wind: WindConfig = WindConfig()
    sensors: SensorConfig = SensorConfig()

    @model_validator(mode="after")
    def _consistent(self) -> WorldConfig:
        if self.inner_rate_hz is not None and self.outer_rate_hz is not None:
            _rate_ratio(self.inner_rate_hz, self.outer_rate_hz)
        if not self.initial.resting and self.initial.pos_ned_m[2] + self.gear_height_m >= 0.0:
            raise ValueError("initial.pos_ned_m must put the vehicle above the ground (down < 0)")
        return self

    def rates_hz(self, profile: Profile) -> tuple[float, float]:
        """(inner, outer) rates for this profile."""
        inner = self.inner_rate_hz or profile.control.attitude_rate_hz
        outer = self.outer_rate_hz or profile.control.position_rate_hz
        if inner < MIN_INNER_RATE_HZ:
            raise ValueError(f"inner rate {inner:g} Hz is below {MIN_INNER_RATE_HZ:g} Hz: the "
                             "attitude loop and rigid body would not be stable")
        _rate_ratio(inner, outer)
        return inner, outer


class FrameRenderer(Protocol):
    def render(
        self,
        vehicle_pos_ned: FloatArray,
        R_world_body: FloatArray,
        platform_pos_ned: FloatArray,
        platform_yaw_rad: float,
        *,
        vel_ned_mps: FloatArray | None = ...,
        omega_body_radps: FloatArray | None = ...,
        t_s: float = ...,
        platform_vel_ned_mps: FloatArray | None = ...,
    ) -> NDArray[np.uint8]: ...


Region = tuple[int, int, int, int]  # x0, y0, x1, y1 (pixels x0 ≤ u < x1, y0 ≤ v < y1)


@dataclass(frozen=True)
class CameraFrame:
    """One onboard image, stamped with its capture time.

    ``image`` is the full frame. A world built with ``lazy_frames`` renders it only when it is
    first asked for; ``region_image(region)`` then renders just that part (the rest of the
    frame is 0, the part itself pixel-identical to the full frame's), for a detector that
    searches only there. Once the full image exists, ``region_image`` returns it.
    """

    t_s: float
    frame_id: int
    _render: Callable[[Region | None], NDArray[np.uint8]] = field(repr=False, compare=False)

    @functools.cached_property
    def image(self) -> NDArray[np.uint8]:
        return self._render(None)

    def region_image(self, region: Region) -> NDArray[np.uint8]:
        if "image" in self.__dict__:  # rendered already
            return self.image
        return self._render(region)

    @staticmethod
    def of(t_s: float, frame_id: int, image: NDArray[np.uint8]) -> CameraFrame:
        """A frame whose image exists already."""
        return CameraFrame(t_s, frame_id, lambda _region: image)


@dataclass(frozen=True)
class WorldStep:
    """The world at the end of a step.

    ``touchdown`` is the first contact once it happened (a landing or crash ends most runs);
    ``truth.landed`` says whether the vehicle rests on a surface now.
    """

    t_s: float
    state: VehicleState
    truth: VehicleState
    platform: PlatformState
    wind_ned_mps: FloatArray
    frames: tuple[CameraFrame, ...]
    touchdown: Touchdown | None


@dataclass(frozen=True)
class _Rest:
    """Where a resting vehicle stands: pad-frame offset and heading relative to the pad when
    on the platform, or north, east and yaw on the ground."""

    on_platform: bool
    x_m: float
    y_m: float
    yaw_rad: float


@dataclass(frozen=True)
class _Capture:
    k: int
    frame_id: int
    pos: tuple[float, float, float]
    vel: tuple[float, float, float]
    q: tuple[float, float, float, float]
    omega: tuple[float, float, float]


class World:
    """Lockstep world. Build, then call ``step(command, world.t_s)`` repeatedly."""

    def __init__(
        self,
        profile: Profile,
        config: WorldConfig,
        seed: int,
        *,
        renderer: FrameRenderer | None = None,
        render: bool = False,
        render_options: Any = None,
        compiled: bool = True,
        lazy_frames: bool = False,
    ) -> None:
        self.profile = profile
        self.config = config
        self.seed = seed
        self._inner_rate_hz, outer_rate_hz = config.rates_hz(profile)
        self._dt = 1.0 / self._inner_rate_hz
        self._n_inner = _rate_ratio(self._inner_rate_hz, outer_rate_hz)
        self._params = FlightStackParams.from_profile(profile)
        self._controller = AttitudeController(self._params)
        self._exact = config.attitude_mapping == "exact"
        ini = config.initial
        self.vehicle = Vehicle(
            profile.airframe,
            pos_ned_m=ini.pos_ned_m,
            vel_ned_mps=ini.vel_ned_mps,
            q_world_body=tuple(euler_to_quat(0.0, 0.0, math.radians(ini.yaw_deg))),
            rotor_speeds_radps=None if ini.armed and not ini.resting else (0.0,) * 4,
        )
        self.vehicle.armed = ini.armed
        self.platform = Platform(
            config.platform, profile.pad.platform_height_m, component_rng(seed, STREAM_PLATFORM)
        )
        self.wind = Wind(config.wind, component_rng(seed, STREAM_WIND))
        self.sensors = Sensors(config.sensors, component_rng(seed, STREAM_SENSORS))
        self.contact = ContactModel(profile.pad, profile.safety, config.gear_height_m)
        self.camera = PinholeCamera.from_config(profile.camera)
        if renderer is None and render:
            from companion.sim.render import Renderer, RenderOptions

            options = render_options if render_options is not None else RenderOptions()
            renderer = Renderer(
                self.camera, profile.pad, options, component_rng(seed, STREAM_RENDERER),
                clutter_centre_ne_m=config.platform.start_ned_m,
            )
        self.renderer = renderer
        # render each frame when first used, and only the region asked for (the renderer draws
        # its noise at capture, so what is rendered later or never keeps the streams in step)
        self._lazy = lazy_frames and renderer is not None and hasattr(renderer, "draw_noise_pick")
        if lazy_frames and renderer is not None and not self._lazy:
            raise ValueError("lazy_frames needs a renderer with draw_noise_pick and region "
                             "rendering (companion.sim.render.Renderer)")
        self._k = 0
        self.touchdowns: list[Touchdown] = []
        self._rest: _Rest | None = None
        self._next_frame_id = 0
        self._next_capture_k = 0
        self._pending: deque[CameraFrame] = deque()
        self._platform_memo: PlatformState | None = None
        p0 = self.platform.state(0.0)
        offset = self.contact.pad_frame_offset(np.asarray(ini.pos_ned_m), p0.pos_ned_m, p0.yaw_rad)
        over = self.contact.over_footprint(offset)
        yaw0 = math.radians(ini.yaw_deg)
        if ini.resting:
            self._rest = (_Rest(True, float(offset[0]), float(offset[1]), yaw0 - p0.yaw_rad)
                          if over else
                          _Rest(False, float(ini.pos_ned_m[0]), float(ini.pos_ned_m[1]), yaw0))
            self._place(0.0)
        elif over and ini.pos_ned_m[2] + config.gear_height_m >= self.contact.top_down_m:
            raise ValueError("initial.pos_ned_m puts the vehicle inside the platform")
        self._prev_bottom = self.vehicle.pd + config.gear_height_m
        # the compiled inner loop (bit-identical to the Python one below), when it builds here
        self._kernel = (load_inner_kernel(self.vehicle, self._params, self.contact.gear_height_m,
                                          self.contact.top_down_m) if compiled else None)

    @property
    def t_s(self) -> float:
        return self._k * self._dt

    @property
    def dt_s(self) -> float:
        """The outer period: how far one ``step`` advances."""
        return self._n_inner * self._dt

    @property
    def touchdown(self) -> Touchdown | None:
        """The first contact, if any."""
        return self.touchdowns[0] if self.touchdowns else None

    @property
    def resting(self) -> bool:
        return self._rest is not None

    def truth(self) -> VehicleState:
        return self.vehicle.state(self.t_s, landed=self._rest is not None)

    # -- commands --

    def _attitude_setpoint(self, command: Command) -> AttitudeSetpoint | None:
        v = self.vehicle
        if type(command) is not Setpoint:  # (every period's command is one: no other test)
            if isinstance(command, AttitudeSetpoint):
                return command
            if command is None or isinstance(command, RotorSpeeds):
                return None
            if not isinstance(command, Setpoint):
                raise TypeError(f"unknown world command {type(command).__name__}")
        a = np.asarray(command.accel_ned_mps2, dtype=np.float64)
        if command.kind is SetpointKind.PVA:
            if command.pos_ned_m is None or command.vel_ned_mps is None:
                raise ValueError("a PVA setpoint needs pos_ned_m and vel_ned_mps")
            a = accel_from_pva(self._params, command.pos_ned_m, command.vel_ned_mps, a,
                               np.array([v.pn, v.pe, v.pd]), np.array([v.vn, v.ve, v.vd]))
        ax, ay, az = a.tolist() if a.shape == (3,) else (float(a[0]), float(a[1]), float(a[2]))
        return attitude_from_accel(self._params, ax, ay, az, command.yaw_rad, exact=self._exact)

    # -- stepping --

    def step(self, command: Command, t_s: float) -> WorldStep:
        """Apply ``command`` from ``t_s`` (must be the world's time) for one outer period."""
        if not abs(t_s - self.t_s) <= 1e-9:
            raise ValueError(f"world is at t = {self.t_s:.6f} s, step was asked at {t_s!r}")
        wind = self.wind.step(self._n_inner * self._dt)  # (dt_s, without the property)
        wn, we, wd = np.asarray(wind, dtype=np.float64).ravel()[:3].tolist()
        self.vehicle.armed = command is not None
        sp = self._attitude_setpoint(command)
        rotor_cmd = command if isinstance(command, RotorSpeeds) else _NO_ROTOR_CMD
        captures: list[_Capture] = []
        end_k = self._k + self._n_inner
        while self._k < end_k:
            if self._rest is None:
                self._fly(sp, rotor_cmd, wn, we, wd, end_k, captures)
            else:
                self._rest_on_surface(sp, rotor_cmd, wn, we, wd, end_k, captures)
        v = self.vehicle
        if not math.isfinite(v.pn + v.pe + v.pd + v.vn + v.ve + v.vd + v.qw + v.qx + v.qy + v.qz
                             + v.p + v.q + v.r):
            raise RuntimeError(f"vehicle state became non-finite at t = {self.t_s:.3f} s")
        self._render(captures)
        t_end = self.t_s
        frames: list[CameraFrame] = []
        latency = self.profile.camera.latency_s
        while self._pending and self._pending[0].t_s + latency <= t_end + 1e-9:
            frames.append(self._pending.popleft())
        truth = self.truth()
        return WorldStep(
            t_s=t_end,
            state=self.sensors.step(truth),
            truth=truth,
            platform=self._platform_at(t_end),
            wind_ned_mps=wind,
            frames=tuple(frames),
            touchdown=self.touchdown,
        )

    def _platform_at(self, t_s: float) -> PlatformState:
        """``platform.state(t_s)``, kept for the last time asked: a frame captured at the start
        of a step is at the time the step before ended (the platform's state is a function of
        time alone; nobody writes into its arrays)."""
        memo = self._platform_memo
        if memo is not None and memo.t_s == t_s:
            return memo
        self._platform_memo = self.platform.state(t_s)
        return self._platform_memo

    def _capture_due(self) -> bool:
        return self.renderer is not None and self._k >= self._next_capture_k

    def _take_capture(self, captures: list[_Capture]) -> None:
        v = self.vehicle
        captures.append(_Capture(self._k, self._next_frame_id, (v.pn, v.pe, v.pd),
                                 (v.vn, v.ve, v.vd), (v.qw, v.qx, v.qy, v.qz), (v.p, v.q, v.r)))
        self._next_frame_id += 1
        rate = self.profile.camera.rate_hz
        self._next_capture_k = math.ceil(
            self._next_frame_id * self._inner_rate_hz / rate - 1e-9
        )

    def _fly(self, sp: AttitudeSetpoint | None, rotor_cmd: RotorSpeeds, wn: float, we: float,
             wd: float, end_k: int, captures: list[_Capture]) -> None:
        """Inner steps until end_k, or until the first contact (the hot loop: locals only)."""
        v, dt = self.vehicle, self._dt
        step, rotor_speeds = v.step, self._controller.rotor_speeds
        top = self.contact.top_down_m
        gear = self.contact.gear_height_m
        cameras = self.renderer is not None
        kernel = self._kernel
        k = self._k
        while k < end_k:
            if cameras and k >= self._next_capture_k:
                self._take_capture(captures)
            if kernel is not None:  # up to the next capture or the period's end, in C
                stop = min(end_k, self._next_capture_k) if cameras else end_k
                n, self._prev_bottom = kernel.fly(v, sp, rotor_cmd, stop - k, dt, wn, we, wd,
                                                  self._prev_bottom)
                k += n
                self._k = k
                bottom = v.pd + gear
                if bottom >= top and self._check_contact():
                    return
                self._prev_bottom = bottom
                continue
            if sp is not None:
                roll, pitch, yaw = euler_from_quat(v.qw, v.qx, v.qy, v.qz)
                rotor_cmd = rotor_speeds(sp, roll, pitch, yaw, v.p, v.q, v.r)
            step(rotor_cmd, dt, wn, we, wd)
            k += 1
            self._k = k
            bottom = v.pd + gear
            if bottom >= top and self._check_contact():
                return
            self._prev_bottom = bottom

    def _check_contact(self) -> bool:
        v = self.vehicle
        t = self.t_s
        plat = self.platform.state(t)
        tilt = math.acos(max(-1.0, min(1.0, 1.0 - 2.0 * (v.qx * v.qx + v.qy * v.qy))))
        td = self.contact.check(t, np.array([v.pn, v.pe, v.pd]), np.array([v.vn, v.ve, v.vd]),
                                tilt, plat.pos_ned_m, plat.vel_ned_mps, plat.yaw_rad,
                                self._prev_bottom)
        if td is None:
            return False
        self.touchdowns.append(td)
        yaw = v.euler()[2]
        self._rest = (_Rest(True, float(td.offset_pad_m[0]), float(td.offset_pad_m[1]),
                            yaw - plat.yaw_rad)
                      if td.on_platform else _Rest(False, v.pn, v.pe, yaw))
        self._place(t)
        return True

    def _surface_down_m(self) -> float:
        assert self._rest is not None
        return self.contact.top_down_m if self._rest.on_platform else 0.0

    def _place(self, t: float, *, keep_height: bool = False) -> None:
        """Put the resting vehicle on its surface: carried by the platform, or at rest.

        ``keep_height`` keeps a vehicle that is rising within the lift-off band where it is
        vertically (its height and climb rate), so thrust can carry it off.
        """
        rest, v = self._rest, self.vehicle
        assert rest is not None
        floor = self._surface_down_m() - self.contact.gear_height_m
        down, v_down = (v.pd, v.vd) if keep_height and v.pd < floor else (floor, 0.0)
        if not rest.on_platform:
            v.set_state((rest.x_m, rest.y_m, down), (0.0, 0.0, v_down),
                        tuple(euler_to_quat(0.0, 0.0, rest.yaw_rad)), (0.0, 0.0, 0.0))
            return
        plat = self.platform.state(t)
        x, y, rate = rest.x_m, rest.y_m, plat.yaw_rate_radps
        c, s = math.cos(plat.yaw_rad), math.sin(plat.yaw_rad)
        dn, de = c * x - s * y, s * x + c * y
        pos = (float(plat.pos_ned_m[0]) + dn, float(plat.pos_ned_m[1]) + de, down)
        vel = (float(plat.vel_ned_mps[0]) - rate * de, float(plat.vel_ned_mps[1]) + rate * dn,
               v_down)
        v.set_state(pos, vel, tuple(euler_to_quat(0.0, 0.0, plat.yaw_rad + rest.yaw_rad)),
                    (0.0, 0.0, rate))

    def _rest_on_surface(self, sp: AttitudeSetpoint | None, rotor_cmd: RotorSpeeds, wn: float,
                         we: float, wd: float, end_k: int, captures: list[_Capture]) -> None:
        """Inner steps until end_k standing on the surface (the motors still run): the vehicle
        neither sinks, slides nor tips, but may rise; more than LIFTOFF_M up, it flies."""
        v, ctl, dt = self.vehicle, self._controller, self._dt
        self._place(self.t_s, keep_height=True)
        floor = self._surface_down_m() - self.contact.gear_height_m
        hold_q = (v.qw, v.qx, v.qy, v.qz)
        hold_v = (v.vn, v.ve, v.r)
        while self._k < end_k:
            if self._capture_due():
                self._take_capture(captures)
            if sp is not None:
                e = v.euler()
                rotor_cmd = ctl.rotor_speeds(sp, e[0], e[1], e[2], v.p, v.q, v.r)
            v.step(rotor_cmd, dt, wn, we, wd)
            self._k += 1
            v.vn, v.ve, v.r = hold_v
            v.p = v.q = 0.0
            v.qw, v.qx, v.qy, v.qz = hold_q
            if v.pd >= floor:
                v.pd, v.vd = floor, 0.0
        if v.pd < floor - LIFTOFF_M:
            self._rest = None
            self._prev_bottom = v.pd + self.contact.gear_height_m
        else:
            self._place(self.t_s, keep_height=True)

    def _render(self, captures: list[_Capture]) -> None:
        if self.renderer is None:
            return
        renderer = self.renderer
        for cap in captures:
            t = cap.k * self._dt
            plat = self._platform_at(t)
            args = (np.array(cap.pos), quat_to_rot(np.array(cap.q)), plat.pos_ned_m, plat.yaw_rad)
            kw: dict[str, Any] = {"vel_ned_mps": np.array(cap.vel),
                                  "omega_body_radps": np.array(cap.omega), "t_s": t,
                                  "platform_vel_ned_mps": plat.vel_ned_mps}
            if self._lazy:
                kw["noise_pick"] = renderer.draw_noise_pick()  # type: ignore[attr-defined]

                def draw(region: Region | None, args: tuple[Any, ...] = args,
                         kw: dict[str, Any] = kw) -> NDArray[np.uint8]:
                    return renderer.render(*args, **kw, region=region)  # type: ignore[call-arg]

                self._pending.append(CameraFrame(t, cap.frame_id, draw))
            else:
                self._pending.append(CameraFrame.of(t, cap.frame_id, renderer.render(*args, **kw)))
