"""The flight recorder: one MCAP file per flight, written with foxglove-sdk.

Topics (log time = the flight's ``t_s`` in nanoseconds; simulated or monotonic time):

============================  ===========================  ====================================
topic                         schema                       what
============================  ===========================  ====================================
/camera/image                 foxglove.CompressedImage     the onboard frames as JPEG, at a
                                                           reduced rate (``image_rate_hz``)
/camera/calibration           foxglove.CameraCalibration   the intrinsics, with each image
/camera/annotations           foxglove.ImageAnnotations    the candidates as boxes, the tracked
                                                           pad as a circle
/tf                           foxglove.FrameTransforms     map (ENU, for the 3D panel) → world
                                                           (NED) → vehicle → camera; world →
                                                           pad_estimate, world → pad (truth),
                                                           at ``tf_rate_hz`` (a 3D view)
/companion/inputs             companion.PipelineInputs     everything the cores read, lossless
/companion/detections         companion.Detections         one message per frame
/companion/estimate           companion.Estimate           per period
/companion/plan               companion.Plan               per planner output
/companion/setpoint           companion.Setpoint           the supervisor's output per period
/companion/telemetry          companion.Telemetry          the reported vehicle, per period
/companion/transitions        companion.Transition         per state change
/companion/truth              companion.Truth              simulator only
============================  ===========================  ====================================

The profile, the start mode and the pipeline's ground height go in the ``companion`` metadata
record, written first, so a file cut short by a killed process still replays.

Crash safety: MCAP chunks are written whole; the writer finishes the current chunk and flushes
it to the OS every ``flush_period_s`` of flight time (and whenever a chunk reaches
``chunk_size_bytes``). A process killed with SIGKILL leaves every message up to the last
finished chunk readable (:mod:`companion.record.reader` reads such a file record by record).
The messages are encoded and written in batches of ``RecorderOptions.batch_periods`` periods,
and always before a flush: the file, and what a killed process leaves, are those of a recorder
writing each call at once.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import TracebackType
from typing import Literal, Protocol, cast

import cv2
import foxglove
import numpy as np
from foxglove.channels import (
    CameraCalibrationChannel,
    CompressedImageChannel,
    FrameTransformsChannel,
    ImageAnnotationsChannel,
)
from foxglove.mcap import MCAPCompression, MCAPWriteOptions
from foxglove.messages import (
    CameraCalibration,
    CircleAnnotation,
    Color,
    CompressedImage,
    FrameTransform,
    FrameTransforms,
    ImageAnnotations,
    Point2,
    PointsAnnotation,
    PointsAnnotationType,
    Quaternion,
    Timestamp,
    Vector3,
)
from numpy.typing import NDArray

from companion.geometry import PinholeCamera, rot_to_quat
from companion.messages import Detections, VehicleState
from companion.mission.pipeline import PipelineInputs, PipelineOutput
from companion.mission.supervisor import StartMode
from companion.profile import Profile
from companion.record import codec
from companion.tracking.bank import TargetEstimate

FORMAT = "companion-flight/1"
METADATA_NAME = "companion"

TOPIC_IMAGE = "/camera/image"
TOPIC_CALIBRATION = "/camera/calibration"
TOPIC_ANNOTATIONS = "/camera/annotations"
TOPIC_TF = "/tf"
TOPIC_INPUTS = "/companion/inputs"
TOPIC_DETECTIONS = "/companion/detections"
TOPIC_ESTIMATE = "/companion/estimate"
TOPIC_PLAN = "/companion/plan"
TOPIC_SETPOINT = "/companion/setpoint"
TOPIC_TELEMETRY = "/companion/telemetry"
TOPIC_TRANSITIONS = "/companion/transitions"
TOPIC_TRUTH = "/companion/truth"

_JSON_TOPICS = {
    TOPIC_INPUTS: "companion.PipelineInputs",
    TOPIC_DETECTIONS: "companion.Detections",
    TOPIC_ESTIMATE: "companion.Estimate",
    TOPIC_PLAN: "companion.Plan",
    TOPIC_SETPOINT: "companion.Setpoint",
    TOPIC_TELEMETRY: "companion.Telemetry",
    TOPIC_TRANSITIONS: "companion.Transition",
    TOPIC_TRUTH: "companion.Truth",
}

# NED → ENU (Foxglove's 3D panel has z up): x_enu = y_ned, y_enu = x_ned, z_enu = −z_ned
# RecorderOptions.compression → the MCAP writer's (None: chunks stored uncompressed)
_COMPRESSION: dict[str, MCAPCompression | None] = {
    "lz4": MCAPCompression.Lz4, "zstd": MCAPCompression.Zstd, "none": None}
_R_ENU_NED = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
_ZERO3 = [0.0, 0.0, 0.0]
_RED = Color(r=1.0, g=0.2, b=0.2, a=1.0)
_GREEN = Color(r=0.1, g=1.0, b=0.2, a=1.0)


class PadTruthLike(Protocol):
    """The simulator's platform state (companion.sim.platform.PlatformState has these)."""

    @property
    def pos_ned_m(self) -> NDArray[np.float64]: ...
    @property
    def vel_ned_mps(self) -> NDArray[np.float64]: ...
    @property
    def yaw_rad(self) -> float: ...


@dataclass(frozen=True)
class RecorderOptions:
    """``image_rate_hz`` 0 records no images (a small log); frames come in at the camera's rate
    and one is kept whenever ``1 / image_rate_hz`` has passed since the last kept one (5 Hz:
    each kept frame costs the simulator a whole render and a JPEG, ≈ 2 ms, docs/results.md;
    ``companion simulate --video`` writes every frame).
    ``compression`` of the MCAP chunks: ``lz4`` (the default) costs ≈ 15 % less of the
    recorder's CPU time than ``zstd`` for a larger file (10 % with 10 Hz images, 60 % without:
    docs/recording.md); ``zstd`` is compressed on one thread, like the rest of the recorder.
    ``tf_rate_hz``: the frame transforms of the 3D view (vehicle, camera, pad, estimate), kept
    like the images (the same poses are in the JSON topics every period).
    ``batch_periods``: the messages are encoded and handed to the MCAP writer every
    ``batch_periods`` periods (and at every flush and at close), in the order of the calls;
    the file is the same byte for byte, but the work runs with warm caches: in the simulator
    ≈ a quarter less of the recorder's CPU than one period at a time (docs/results.md, session 5
    H2). 1 writes each call's messages at once (a live view does: :meth:`FlightRecorder.
    write_at_once`). Frames are JPEG-encoded at once (the caller may reuse the image); the
    other arguments are read when their batch is written, so a caller must not change them
    afterwards (the pipeline's inputs and outputs and the simulator's states are frozen
    dataclasses with fresh arrays). An error in an argument (a number of a type JSON cannot
    hold) is raised by the call that writes the batch."""

    image_rate_hz: float = 5.0
    tf_rate_hz: float = 20.0
    jpeg_quality: int = 80
    chunk_size_bytes: int = 256 * 1024
    flush_period_s: float = 1.0
    compression: Literal["lz4", "zstd", "none"] = "lz4"
    batch_periods: int = 50

    def __post_init__(self) -> None:
        if not (math.isfinite(self.image_rate_hz) and self.image_rate_hz >= 0.0):
            raise ValueError(f"image_rate_hz must be finite and ≥ 0, got {self.image_rate_hz}")
        if not (math.isfinite(self.tf_rate_hz) and self.tf_rate_hz > 0.0):
            raise ValueError(f"tf_rate_hz must be finite and > 0, got {self.tf_rate_hz}")
        if not 1 <= self.jpeg_quality <= 100:
            raise ValueError(f"jpeg_quality must be in 1..100, got {self.jpeg_quality}")
        if self.chunk_size_bytes < 1024:
            raise ValueError(f"chunk_size_bytes must be ≥ 1024, got {self.chunk_size_bytes}")
        if not (math.isfinite(self.flush_period_s) and self.flush_period_s > 0.0):
            raise ValueError(f"flush_period_s must be finite and > 0, got {self.flush_period_s}")
        if isinstance(self.batch_periods, bool) or not isinstance(self.batch_periods, int) \
                or self.batch_periods < 1:
            raise ValueError(f"batch_periods must be an integer ≥ 1, got {self.batch_periods!r}")
        if self.compression not in _COMPRESSION:
            raise ValueError(f"compression must be one of {sorted(_COMPRESSION)}, "
                             f"got {self.compression!r}")

    def write_options(self) -> MCAPWriteOptions:
        """The MCAP writer's options (one compression thread: a one-core recorder)."""
        return MCAPWriteOptions(chunk_size=self.chunk_size_bytes,
                                compression=_COMPRESSION[self.compression], compression_threads=0)


def log_time_ns(t_s: float) -> int:
    """A flight time as an MCAP log time (ns); flight times are finite and not negative."""
    if not math.isfinite(t_s) or t_s < 0.0:
        raise ValueError(f"flight time must be finite and ≥ 0 s for the log, got {t_s}")
    return round(t_s * 1e9)


def _stamp(ns: int) -> Timestamp:
    """A log time (:func:`log_time_ns`) as a Foxglove timestamp."""
    return Timestamp(ns // 1_000_000_000, ns % 1_000_000_000)


def _quat(q_wxyz: NDArray[np.float64] | Sequence[float]) -> Quaternion:
    w, x, y, z = q_wxyz if type(q_wxyz) is list else codec.floats(q_wxyz)
    return Quaternion(x=x, y=y, z=z, w=w)


def _transform(stamp: Timestamp, parent: str, child: str, pos: list[float],
               rotation: Quaternion) -> FrameTransform:
    """``pos``: the translation's floats (:func:`codec.floats`)."""
    return FrameTransform(timestamp=stamp, parent_frame_id=parent, child_frame_id=child,
                          translation=Vector3(x=pos[0], y=pos[1], z=pos[2]), rotation=rotation)


def _raw_log(ch: foxglove.Channel) -> Callable[[bytes, int], None]:
    """``ch.log(data, log_time=ns)`` for JSON bytes: the SDK's native channel when the wrapper
    has one (the wrapper only tests the message's type and forwards), else the wrapper."""
    base = getattr(ch, "base", None)
    if base is not None and callable(getattr(base, "log", None)):
        return cast(Callable[[bytes, int], None], base.log)
    return lambda data, ns: ch.log(data, log_time=ns)


def _yaw_quat(yaw_rad: float) -> Quaternion:
    """The rotation about z (down in NED) by yaw_rad."""
    return Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * yaw_rad), w=math.cos(0.5 * yaw_rad))


def pad_pixel(camera: PinholeCamera, pad_ned_m: NDArray[np.float64],
              vehicle: VehicleState) -> NDArray[np.float64] | None:
    """Where a pad position projects in the image (OpenCV pixels), None when not in view."""
    p_cam = camera.world_to_cam(pad_ned_m, vehicle.pos_ned_m, vehicle.R_world_body)
    if not p_cam[2] > 0.05:
        return None
    uv = camera.project(p_cam)
    return uv if bool(camera.in_image(uv)) and np.all(np.isfinite(uv)) else None


class FlightRecorder:
    """Writes one flight to ``path`` (an MCAP file). Use as a context manager, or ``close()``.

    Call :meth:`period` once per pipeline step with its inputs and output, :meth:`frame` for
    each camera frame (with its detections), and, in the simulator, :meth:`truth` once per
    period after the world stepped.
    """

    def __init__(self, path: str | Path | None, profile: Profile, *,
                 start: StartMode = StartMode.GROUND,
                 ground_down_m: float = 0.0, scenario: str = "", seed: int | None = None,
                 options: RecorderOptions | None = None, overwrite: bool = True) -> None:
        self.path = Path(path) if path is not None else None  # None: no file (a live view only)
        self.profile = profile
        self.start = start
        self.ground_down_m = float(ground_down_m)
        self.options = options or RecorderOptions()
        self.camera = PinholeCamera.from_config(profile.camera)
        self._ctx = foxglove.Context()  # our own: parallel recorders share nothing
        self._writer: foxglove.mcap.MCAPWriter | None = None
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._writer = foxglove.open_mcap(
                self.path, allow_overwrite=overwrite, context=self._ctx,
                writer_options=self.options.write_options())
            self._writer.write_metadata(METADATA_NAME, {
                "format": FORMAT,
                "profile_json": profile.model_dump_json(),
                "start": start.value,
                "ground_down_m": repr(self.ground_down_m),
                "scenario": scenario,
                "seed": "" if seed is None else str(seed),
            })
        self._json = {
            topic: foxglove.Channel(
                topic, context=self._ctx, message_encoding="json",
                schema=foxglove.Schema(name=name, encoding="jsonschema",
                                       data=codec.dumps(codec.SCHEMAS[name])))
            for topic, name in _JSON_TOPICS.items()
        }
        # each JSON topic's log(bytes, log_time_ns): the channel's own, below foxglove's
        # Python wrapper when it has one (≈ 20 % of the log call; docs/results.md, H2)
        self._logs = {topic: _raw_log(ch) for topic, ch in self._json.items()}
        self._image = CompressedImageChannel(TOPIC_IMAGE, context=self._ctx)
        self._calibration = CameraCalibrationChannel(TOPIC_CALIBRATION, context=self._ctx)
        self._annotations = ImageAnnotationsChannel(TOPIC_ANNOTATIONS, context=self._ctx)
        self._tf = FrameTransformsChannel(TOPIC_TF, context=self._ctx)
        # what does not change during a flight, built once
        self._q_enu_ned = _quat(rot_to_quat(_R_ENU_NED))
        self._q_body_cam = _quat(rot_to_quat(self.camera.R_body_cam))
        self._t_body_cam = codec.floats(self.camera.t_body_cam_m)
        c = self.camera
        self._calib = functools.partial(
            CameraCalibration, frame_id="camera", width=c.width_px, height=c.height_px,
            distortion_model="plumb_bob", D=[float(x) for x in c.dist],
            K=[float(x) for x in c.K.ravel()], R=[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            P=[c.fx, 0.0, c.cx, 0.0, 0.0, c.fy, c.cy, 0.0, 0.0, 0.0, 1.0, 0.0])
        self.periods = 0
        self.images = 0
        self._last_image_t_s = -math.inf
        self._last_tf_t_s = -math.inf
        self._tf_now = False  # whether this period's transforms are written (truth follows)
        self._batch = self.options.batch_periods
        self._pending: list[tuple[Callable[..., None], tuple[object, ...]]] = []
        self._pending_periods = 0
        self._last_flush_t_s: float | None = None
        self._closed = False

    # -- context manager --

    def __enter__(self) -> FlightRecorder:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    @property
    def context(self) -> foxglove.Context:
        """The foxglove context every channel logs to (a live server can share it)."""
        return self._ctx

    def close(self) -> None:
        if not self._closed:
            try:
                self._write_pending()
            finally:
                self._closed = True
                if self._writer is not None:
                    self._writer.close()

    def flush(self) -> None:
        """Write what is pending, finish the current chunk and hand it to the OS (a kill after
        this loses nothing)."""
        self._write_pending()
        if self._writer is not None:
            self._writer.flush()

    def write_at_once(self) -> None:
        """From now on every call's messages are written at once (``batch_periods`` 1): for a
        live view, whose clients should see each period as it happens."""
        self._write_pending()
        self._batch = 1

    def _write_pending(self) -> None:
        pending, self._pending, self._pending_periods = self._pending, [], 0
        for write, args in pending:
            write(*args)

    def _defer(self, write: Callable[..., None], args: tuple[object, ...]) -> None:
        if self._batch == 1:
            write(*args)
            return
        self._pending.append((write, args))
        if len(self._pending) >= 4 * self._batch:  # a caller without periods (truth, frames)
            self._write_pending()

    # -- what the runner calls --

    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError(f"{self.path}: the flight recorder is closed")

    @property
    def _current(self) -> int:
        return self.periods - 1

    def period(self, inputs: PipelineInputs, output: PipelineOutput) -> None:
        """One pipeline step: its inputs (lossless) and every stage's output."""
        self._check_open()
        k = self.periods
        self.periods += 1
        t = inputs.t_s
        ns = log_time_ns(t)  # once: every message of the period has this log time
        self._tf_now = t - self._last_tf_t_s >= 1.0 / self.options.tf_rate_hz - 1e-9
        if self._tf_now:
            self._last_tf_t_s = t
        self._defer(self._write_period, (k, ns, self._tf_now, inputs, output))
        self._pending_periods += 1
        if self._last_flush_t_s is None:
            self._last_flush_t_s = t
        elif t - self._last_flush_t_s >= self.options.flush_period_s:
            self.flush()
            self._last_flush_t_s = t
        if self._pending_periods >= self._batch:
            self._write_pending()

    def _write_period(self, k: int, ns: int, tf_now: bool, inputs: PipelineInputs,
                      output: PipelineOutput) -> None:
        t = inputs.t_s
        logs, dumps, sup = self._logs, codec.dumps, output.supervisor
        logs[TOPIC_INPUTS](dumps(codec.encode_inputs(k, inputs)), ns)
        for d in inputs.detections:
            logs[TOPIC_DETECTIONS](dumps(codec.encode_detections(d, period=k)), ns)
        logs[TOPIC_ESTIMATE](dumps(codec.encode_estimate(k, t, output.estimate, output.bank)), ns)
        if output.planner is not None:
            logs[TOPIC_PLAN](dumps(codec.encode_plan(k, output.planner)), ns)
        for tr in sup.transitions:
            logs[TOPIC_TRANSITIONS](dumps(codec.encode_transition(k, tr)), ns)
        # the setpoint last of the period's own messages: a period whose setpoint is in the
        # file is complete (messages reach the file in order), the reader's rule for a cut file
        logs[TOPIC_SETPOINT](dumps(codec.encode_supervisor(k, sup)), ns)
        logs[TOPIC_TELEMETRY](dumps(codec.encode_telemetry(k, inputs, sup)), ns)
        if tf_now:
            self._transforms(ns, inputs.vehicle, output.estimate)

    def _transforms(self, ns: int, vehicle: VehicleState | None,
                    est: TargetEstimate | None) -> None:
        stamp = _stamp(ns)
        tfs = [_transform(stamp, "map", "world", _ZERO3, self._q_enu_ned)]
        if vehicle is not None and vehicle.is_finite():
            tfs.append(_transform(stamp, "world", "vehicle", codec.floats(vehicle.pos_ned_m),
                                  _quat(vehicle.q_world_body)))
            tfs.append(_transform(stamp, "vehicle", "camera", self._t_body_cam, self._q_body_cam))
        if est is not None:
            pos = codec.floats(est.pos_ned_m)
            if all(map(math.isfinite, pos)) and math.isfinite(est.heading_rad):
                tfs.append(_transform(stamp, "world", "pad_estimate", pos,
                                      _yaw_quat(est.heading_rad)))
        self._tf.log(FrameTransforms(transforms=tfs), log_time=ns)

    def truth(self, t_s: float, vehicle: VehicleState, pad: PadTruthLike) -> None:
        """The simulator's true vehicle and pad at ``t_s`` (after the current period's step)."""
        self._check_open()
        self._defer(self._write_truth, (self._current, log_time_ns(t_s), self._tf_now, t_s,
                                        vehicle, pad))

    def _write_truth(self, k: int, ns: int, tf_now: bool, t_s: float, vehicle: VehicleState,
                     pad: PadTruthLike) -> None:
        f = codec.floats
        t, yaw = float(t_s), float(pad.yaw_rad)
        vp, vv, vq = f(vehicle.pos_ned_m), f(vehicle.vel_ned_mps), f(vehicle.q_world_body)
        pp, pv = f(pad.pos_ned_m), f(pad.vel_ned_mps)
        msg = {"period": k, "t_s": t,
               "vehicle": {"pos_ned_m": vp, "vel_ned_mps": vv, "q_world_body": vq},
               "pad": {"pos_ned_m": pp, "vel_ned_mps": pv, "yaw_rad": yaw}}
        try:  # one check of every number (codec.floats)
            ok = vehicle.is_finite() and math.isfinite(t + yaw + sum(pp) + sum(pv))
        except TypeError:  # not vectors: the general walk decides
            ok = False
        self._logs[TOPIC_TRUTH](codec.dumps(msg if ok else codec.json_safe(msg)), ns)
        if not tf_now:
            return
        stamp = _stamp(ns)
        self._tf.log(FrameTransforms(transforms=[
            _transform(stamp, "world", "pad", pp, _yaw_quat(yaw)),
            _transform(stamp, "world", "vehicle_true", vp, _quat(vq)),
        ]), log_time=ns)

    def wants_image(self, t_s: float) -> bool:
        """Whether :meth:`frame` would keep a frame captured at ``t_s`` (a caller that renders
        or copies images on demand asks first)."""
        rate = self.options.image_rate_hz
        return rate > 0.0 and t_s - self._last_image_t_s >= 1.0 / rate - 1e-9

    def frame(self, image: NDArray[np.uint8], t_s: float, detections: Detections,
              estimate: TargetEstimate | None, vehicle: VehicleState | None) -> bool:
        """A camera frame at its capture time; kept at ``image_rate_hz``. True when written."""
        if not self.wants_image(t_s):
            return False
        ok, jpeg = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, self.options.jpeg_quality])
        if not ok:
            raise ValueError(f"frame {detections.frame_id}: cannot encode the image as JPEG")
        self._check_open()
        ns = log_time_ns(t_s)
        self._last_image_t_s = t_s
        self.images += 1
        self._defer(self._write_frame, (ns, jpeg.tobytes(), detections, estimate, vehicle))
        return True

    def _write_frame(self, ns: int, jpeg: bytes, detections: Detections,
                     estimate: TargetEstimate | None, vehicle: VehicleState | None) -> None:
        stamp = _stamp(ns)
        self._image.log(CompressedImage(timestamp=stamp, frame_id="camera", data=jpeg,
                                        format="jpeg"), log_time=ns)
        c = self.camera
        self._calibration.log(self._calib(timestamp=stamp), log_time=ns)
        # Foxglove's pixel origin is the top-left pixel's corner, OpenCV's its centre: + 0.5
        boxes = [PointsAnnotation(
            timestamp=stamp, type=PointsAnnotationType.LineLoop, outline_color=_RED, thickness=2.0,
            points=[Point2(x=cd.u_px + 0.5 + sx * cd.width_px / 2, y=cd.v_px + 0.5 + sy * cd.height_px / 2)
                    for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))])
            for cd in detections.candidates]
        circles = []
        if estimate is not None and vehicle is not None and vehicle.is_finite():
            uv = pad_pixel(c, estimate.pos_ned_m, vehicle)
            if uv is not None:
                circles.append(CircleAnnotation(
                    timestamp=stamp, position=Point2(x=float(uv[0]) + 0.5, y=float(uv[1]) + 0.5),
                    diameter=16.0, thickness=3.0, outline_color=_GREEN,
                    fill_color=Color(r=0.0, g=0.0, b=0.0, a=0.0)))
        self._annotations.log(ImageAnnotations(timestamp=stamp, circles=circles, points=boxes),
                              log_time=ns)
