"""Scenarios: one simulated landing as a YAML file, validated before anything runs.

Format: docs/scenarios.md. A scenario names its mission profile and seed, how the platform
moves (``platform``: :class:`companion.sim.platform.PlatformConfig`), where the vehicle starts,
the wind (:class:`companion.sim.wind.WindConfig`), camera latency and dropouts, clutter, the
side-band constraint, and the operator's script (commands at a time or on entering a
supervisor state).

A *sweep* file (top-level key ``sweep``) expands one base scenario over the Cartesian product
of a few values (``vary``: dotted key → list), naming each case after its values.

Errors come out as :class:`ScenarioError` (a :class:`~companion.profile.ProfileError`, so the
CLI exits with EX_CONFIG) naming the file, the key path and the reason.
"""

from __future__ import annotations

import copy
import itertools
import math
import re
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, ValidationError, model_validator

from companion.mission.events import Command, State
from companion.profile import (
    PROFILE_DIR,
    Finite,
    Model,
    NonNeg,
    Pos,
    Profile,
    ProfileError,
    Vec3,
    format_validation_error,
    load_profile,
    read_yaml_mapping,
    resolve_profile_path,
)
from companion.sim.platform import PlatformConfig
from companion.sim.wind import WindConfig

SCENARIO_DIR = PROFILE_DIR / "scenarios"

CommandName = Literal["arm", "takeoff", "track", "land", "abort"]
StateName = Literal[
    "idle", "armed", "takeoff", "hover", "tracking", "approach", "final", "touchdown", "landed",
    "aborting", "abort_hold",
]
assert set(StateName.__args__) == {s.value for s in State}  # type: ignore[attr-defined]


class ScenarioError(ProfileError):
    """A scenario that cannot be run; the message names the file, the key path and the reason."""


class VehicleStart(Model):
    """Where the vehicle is at t = 0, relative to the pad centre (NED, metres).

    ``ground``: standing on the ground (down component 0 means "on the ground"; only north and
    east are used, and the down component must be 0). ``hover``: hovering there (down < 0 is
    above the pad).
    """

    start: Literal["ground", "hover"] = "hover"
    start_relative_ned_m: Vec3 = (-1.0, 0.0, -1.5)
    yaw_deg: Finite = 0.0
    chase_offset_m: Vec3 | None = Field(
        default=None, description="overrides profile.control.chase_offset_m (pad heading frame)"
    )

    @model_validator(mode="after")
    def _consistent(self) -> VehicleStart:
        down = self.start_relative_ned_m[2]
        if self.start == "ground" and down != 0.0:
            raise ValueError("start 'ground' stands on the ground: start_relative_ned_m down must be 0")
        if self.start == "hover" and down >= 0.0:
            raise ValueError("start 'hover' needs start_relative_ned_m down < 0 (above the pad)")
        return self


class CameraScenario(Model):
    latency_s: NonNeg | None = Field(default=None, le=1.0, description="None: the profile's")
    dropouts_s: tuple[tuple[NonNeg, NonNeg], ...] = Field(
        default=(), description="[start, end] intervals with no frames"
    )

    @model_validator(mode="after")
    def _intervals(self) -> CameraScenario:
        for i, (a, b) in enumerate(self.dropouts_s):
            if not a < b:
                raise ValueError(f"dropouts_s[{i}] = [{a}, {b}]: start must be before end")
        return self

    def dropped(self, t_s: float) -> bool:
        """No frame is captured at ``t_s``."""
        return any(a <= t_s < b for a, b in self.dropouts_s)


class Clutter(Model):
    distractors: int = Field(default=0, ge=0, le=100, description="pad-like shapes on the ground")


class ScenarioConstraints(Model):
    side_band_m: Pos | None = Field(
        default=None, description="|Δy| to the pad's track (eq. 51–52); null: none"
    )


class ScriptCommand(Model):
    """One operator command, at ``at_s`` or ``delay_s`` after entering the state ``when``."""

    command: CommandName
    at_s: NonNeg | None = None
    when: StateName | None = None
    delay_s: NonNeg = 0.0

    @model_validator(mode="after")
    def _one_trigger(self) -> ScriptCommand:
        if (self.at_s is None) == (self.when is None):
            raise ValueError("give exactly one of at_s and when")
        if self.at_s is not None and self.delay_s:
            raise ValueError("delay_s goes with when, not at_s")
        return self


class Scenario(Model):
    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.\-]+$")
    description: str = ""
    profile: str = Field(min_length=1, description="shipped profile name or YAML path")
    seed: int = Field(default=0, ge=0, le=2**63 - 1)
    duration_s: Pos = Field(le=3600.0)
    platform: PlatformConfig = PlatformConfig()
    vehicle: VehicleStart = VehicleStart()
    wind: WindConfig = WindConfig()
    camera: CameraScenario = CameraScenario()
    clutter: Clutter = Clutter()
    constraints: ScenarioConstraints | None = Field(
        default=None, description="absent: the profile's planner constraints as they are"
    )
    script: tuple[ScriptCommand, ...] = ()

    @model_validator(mode="after")
    def _sense(self) -> Scenario:
        commands = [c.command for c in self.script]
        if self.vehicle.start == "ground" and not {"arm", "takeoff"} <= set(commands):
            raise ValueError("a ground start needs 'arm' and 'takeoff' in the script")
        for i, c in enumerate(self.script):
            if c.at_s is not None and c.at_s > self.duration_s:
                raise ValueError(f"script[{i}].at_s = {c.at_s} is after duration_s")
        for i, (a, _) in enumerate(self.camera.dropouts_s):
            if a > self.duration_s:
                raise ValueError(f"camera.dropouts_s[{i}] starts after duration_s")
        return self

    def apply_to(self, profile: Profile) -> Profile:
        """``profile`` with this scenario's overrides: side band, camera latency, chase offset."""
        updates: dict[str, Any] = {}
        if self.vehicle.chase_offset_m is not None:
            updates["control"] = profile.control.model_copy(
                update={"chase_offset_m": self.vehicle.chase_offset_m}
            )
        if self.constraints is not None:
            planner = profile.planner
            cons = planner.constraints.model_copy(update={"side_band_m": self.constraints.side_band_m})
            updates["planner"] = planner.model_copy(update={"constraints": cons})
        if self.camera.latency_s is not None:
            updates["camera"] = profile.camera.model_copy(update={"latency_s": self.camera.latency_s})
        return profile.model_copy(update=updates) if updates else profile


# --- playing the script ------------------------------------------------------------------------


class ScriptPlayer:
    """The operator of a scenario: ``step(t_s, state)`` gives the commands due now.

    A command with ``at_s`` fires at the first step with ``t_s ≥ at_s``; one with ``when`` at
    the first step at which the supervisor has been in that state for ``delay_s`` without
    interruption. Each command fires once; commands due in the same step keep the script's
    order. Pure: time and state come in as arguments.
    """

    def __init__(self, script: tuple[ScriptCommand, ...]) -> None:
        self._script = script
        self._fired = [False] * len(script)
        self._state: State | None = None
        self._since_s = 0.0

    def step(self, t_s: float, state: State) -> tuple[Command, ...]:
        if state is not self._state:
            self._state, self._since_s = state, t_s
        due = []
        for i, c in enumerate(self._script):
            if self._fired[i]:
                continue
            if c.at_s is not None:
                ready = t_s >= c.at_s - 1e-9
            else:
                ready = state.value == c.when and t_s - self._since_s >= c.delay_s - 1e-9
            if ready:
                self._fired[i] = True
                due.append(Command(c.command))
        return tuple(due)


# --- loading ---------------------------------------------------------------------------------


def resolve_scenario_path(name_or_path: str | Path) -> Path:
    """A YAML path, or the name of a shipped scenario (``paper_constrained``, ``sweep``)."""
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p
    candidate = SCENARIO_DIR / f"{name_or_path}.yaml"
    if candidate.exists():
        return candidate
    raise ScenarioError(f"{name_or_path}: no such scenario file or shipped scenario name")


def _validate(data: dict[str, Any], source: str) -> Scenario:
    try:
        return Scenario.model_validate(data)
    except ValidationError as e:
        raise ScenarioError(format_validation_error(source, e)) from e


def _read(path: str | Path) -> dict[str, Any]:
    try:
        return read_yaml_mapping(path)
    except ProfileError as e:
        raise ScenarioError(str(e)) from e


def load_scenario(path: str | Path) -> Scenario:
    """One scenario file (not a sweep). Raises :class:`ScenarioError`."""
    p = resolve_scenario_path(path)
    data = _read(p)
    if "sweep" in data:
        raise ScenarioError(f"{p}: (top level): a sweep file: load it with load_scenarios")
    return _validate(data, str(p))


def load_scenarios(path: str | Path) -> list[Scenario]:
    """A scenario file, a sweep file or a directory of them (sorted by file name)."""
    p = resolve_scenario_path(path)
    if p.is_dir():
        files = sorted(list(p.glob("*.yaml")) + list(p.glob("*.yml")))
        if not files:
            raise ScenarioError(f"{p}: no scenario files (*.yaml) in this directory")
        out: list[Scenario] = []
        for f in files:
            out += load_scenarios(f)
        return out
    data = _read(p)
    return expand_sweep(data, str(p)) if "sweep" in data else [_validate(data, str(p))]


def expand_sweep(data: dict[str, Any], source: str) -> list[Scenario]:
    """``{sweep: {name, base, vary}}`` → one scenario per combination of the ``vary`` values.

    ``base`` is a scenario mapping without ``name``; ``vary`` maps dotted keys
    (``platform.speed_mps``) to lists. Case names: ``<name>_<value>_<value>...``.
    """
    if set(data) != {"sweep"} or not isinstance(data["sweep"], dict):
        raise ScenarioError(f"{source}: (top level): a sweep file holds only the mapping 'sweep'")
    sweep = data["sweep"]
    unknown = set(sweep) - {"name", "base", "vary", "description"}
    if unknown:
        raise ScenarioError(f"{source}: sweep.{sorted(unknown)[0]}: unknown key")
    name, base, vary = sweep.get("name"), sweep.get("base"), sweep.get("vary")
    if not isinstance(name, str) or not name:
        raise ScenarioError(f"{source}: sweep.name: a non-empty string is required")
    if not isinstance(base, dict):
        raise ScenarioError(f"{source}: sweep.base: a scenario mapping is required")
    if "name" in base:
        raise ScenarioError(f"{source}: sweep.base.name: the cases are named by the sweep")
    if not isinstance(vary, dict) or not vary:
        raise ScenarioError(f"{source}: sweep.vary: a mapping of dotted keys to lists is required")
    for key, values in vary.items():
        if not isinstance(values, list) or not values:
            raise ScenarioError(f"{source}: sweep.vary.{key}: a non-empty list is required")
    keys = list(vary)
    cases = []
    for combo in itertools.product(*(vary[k] for k in keys)):
        case = copy.deepcopy(base)
        for key, value in zip(keys, combo, strict=True):
            _set_dotted(case, key, value, source)
        case["name"] = "_".join([name, *(_label(v) for v in combo)])
        cases.append(_validate(case, f"{source} (case {case['name']})"))
    return cases


def _set_dotted(mapping: dict[str, Any], dotted: str, value: object, source: str) -> None:
    parts = dotted.split(".")
    node = mapping
    for part in parts[:-1]:
        child = node.setdefault(part, {})
        if not isinstance(child, dict):
            raise ScenarioError(f"{source}: sweep.vary.{dotted}: '{part}' is not a mapping")
        node = child
    node[parts[-1]] = value


def _label(value: object) -> str:
    if isinstance(value, float):
        text = f"{value:g}" if math.isfinite(value) else str(value)
    else:
        text = str(value)
    return re.sub(r"[^A-Za-z0-9_.\-]+", "-", text)


def scenario_profile_path(scenario: Scenario, scenario_path: str | Path | None = None) -> Path:
    """The profile file: a shipped name, or a path relative to the scenario's directory."""
    ref = Path(scenario.profile)
    if scenario_path is not None and ref.suffix in (".yaml", ".yml") and not ref.is_absolute():
        beside = Path(scenario_path).parent / ref
        if beside.exists():
            return beside
    return resolve_profile_path(scenario.profile)


def load_scenario_profile(scenario: Scenario, scenario_path: str | Path | None = None) -> Profile:
    """The scenario's profile with the scenario's overrides applied."""
    return scenario.apply_to(load_profile(scenario_profile_path(scenario, scenario_path)))
