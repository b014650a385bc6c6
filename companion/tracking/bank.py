"""The EKF bank: up to ``max_filters`` target EKFs, Mahalanobis association, track life cycle.

Per frame (``step`` with a :class:`~companion.messages.Detections`), at the frame's capture
time t_f and through the vehicle pose interpolated at t_f:

1. every filter is predicted to t_f (eq. 2, P⁻ = F P Fᵀ + Q) and every valid candidate gets
   its squared Mahalanobis distance Z = rᵀ S⁻¹ r, S = H P⁻ Hᵀ + R (eq. 12–13);
2. pairs inside the chi-square gate (2 degrees of freedom) are assigned greedily by
   increasing Z: each filter takes at most one candidate, each candidate goes to at most one
   filter — the paper's "smallest Z per filter", made exclusive;
3. assigned filters are updated (eq. 5–7, Joseph form); the rest of the candidates go to a
   buffer of ``max_buffered_measurements`` as points on the pad's plane;
4. when a slot is free and enough buffered points from different frames lie on one
   constant-velocity line (for a still pad: around their mean, as in the paper) a new filter
   starts there.

Tracks are confirmed after ``confirm_updates`` updates; the primary track is the confirmed
track with the most updates and is kept until it is dropped (covariance past
``drop_position_std_m`` or unmeasured for ``drop_unmeasured_s``). Its confidence is
``min(1, confident_position_std_m / σ_position)``.
"""

from __future__ import annotations

import functools
import math
from collections import Counter, deque
from dataclasses import dataclass, fields
from enum import StrEnum
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray
from scipy.stats import chi2

from companion.geometry import PinholeCamera
from companion.messages import Detections, VehicleState
from companion.profile import Profile
from companion.tracking.ekf import (
    FrameGeometry,
    TargetEKF,
    inv2,
    position_std_m,
    position_std_of,
    predict_pixel,
)
from companion.tracking.kernel import EKFKernel, Gate, load_kernel
from companion.tracking.models import IA, IPSI, IV, IW, IX, IY, MotionModel
from companion.tracking.pose_history import FramePose, PoseError, PoseHistory

FloatArray = NDArray[np.float64]

MAX_SEEDS = 3  # points of one frame tried as the newest point of a new track


class RejectReason(StrEnum):
    NON_FINITE = "non_finite"  # a candidate's pixel (or a frame's time) is NaN or infinite
    OUTSIDE_IMAGE = "outside_image"  # a candidate's centre lies outside the image
    TIME_BACKWARDS = "time_backwards"  # a frame not after the previous one, or a step back in time
    FROM_FUTURE = "from_future"  # a frame captured after the step's time
    NO_POSE = "no_pose"  # the pose history does not cover the frame's capture time
    BAD_POSE = "bad_pose"  # a pose with non-finite values or a non-unit quaternion
    POSE_TIME_BACKWARDS = "pose_time_backwards"  # a pose not after the previous pose
    NO_GROUND_POINT = "no_ground_point"  # an unassigned candidate whose ray misses the pad plane
    NUMERICAL = "numerical"  # an update refused: it would not have been finite and positive


@dataclass(frozen=True)
class Rejections:
    """How many inputs were refused, by reason, since the bank started.

    Candidates count one each for pixel problems; frames count once for time and pose problems.
    """

    non_finite: int = 0
    outside_image: int = 0
    time_backwards: int = 0
    from_future: int = 0
    no_pose: int = 0
    bad_pose: int = 0
    pose_time_backwards: int = 0
    no_ground_point: int = 0
    numerical: int = 0

    @property
    def total(self) -> int:
        return sum(self.as_dict().values())

    def as_dict(self) -> dict[str, int]:
        return {name: getattr(self, name) for name in _REJECTION_FIELDS}


# the field names once: dataclasses.fields builds its tuple on every call, and the recorder
# asks for the counts every period
_REJECTION_FIELDS = tuple(f.name for f in fields(Rejections))


@dataclass(frozen=True)
class TargetEstimate:
    """The target at ``t_s``: NED position (z = the known platform top), velocity, heading ψ
    (from north towards east, equal to the direction of travel), speed, turn rate.

    ``covariance`` is the filter's state covariance, in the order of ``state_names``
    (a prefix of north, east, heading, speed, turn rate).
    """

    t_s: float
    pos_ned_m: FloatArray
    vel_ned_mps: FloatArray
    heading_rad: float
    speed_mps: float
    turn_rate_radps: float
    covariance: FloatArray
    state_names: tuple[str, ...]
    track_id: int
    age_s: float
    since_update_s: float
    confidence: float
    confirmed: bool
    accel_mps2: float = 0.0  # along-track (V̇), turn_rate_accel only; 0 for the other models

    @property
    def carries_accel(self) -> bool:
        """The state holds the along-track acceleration (its predictions include it)."""
        return len(self.state_names) > IA

    @property
    def position_std_m(self) -> float:
        """Square root of the largest eigenvalue of the horizontal position covariance."""
        return position_std_m(self.covariance)

    @property
    def pos_cov_ned_m2(self) -> FloatArray:
        """3×3 position covariance; the vertical is the known platform height (zero variance)."""
        C = np.zeros((3, 3))
        C[:2, :2] = self.covariance[:2, :2]
        return C


@dataclass(frozen=True)
class TargetMotion:
    """The primary track's position and velocity at ``t_s`` and the time since its last
    measurement: the numbers of the :class:`TargetEstimate` the bank predicts for ``t_s``."""

    t_s: float
    pos_ned_m: FloatArray
    vel_ned_mps: FloatArray
    since_update_s: float


@dataclass(frozen=True)
class BankOutput:
    """What one step of the bank produces for the supervisor."""

    t_s: float
    primary: TargetEstimate | None
    tracks: tuple[TargetEstimate, ...]
    confidence: float  # the primary's, 0 without one
    confident: bool  # a confirmed primary with σ_position ≤ confident_position_std_m
    primary_updated: bool  # the primary took a measurement in this step
    rejections: Rejections


@functools.cache
def _chi2_threshold(probability: float, dof: int) -> float:
    """scipy's chi-square ppf, computed once per (probability, dof): ≈ 0.3 ms a call, and a new
    filter's line test asks for it every time it tries (the same value every time)."""
    return float(chi2.ppf(probability, dof))


def motion_model(profile: Profile) -> MotionModel:
    """The profile's target model with its process-noise intensities (q = value²)."""
    tr = profile.tracker
    qv = tr.velocity_noise_mps**2
    return MotionModel(
        kind=tr.model,
        known_speed_mps=profile.target.expected_speed_mps,
        noise_density=(
            qv,
            qv,
            tr.heading_rate_noise_radps**2,
            tr.accel_noise_mps2**2,
            tr.turn_rate_noise_radps2**2,
        ),
        accel_noise_density=tr.jerk_noise_mps3**2,
        accel_decay_s=tr.accel_decay_s,
    )


@dataclass
class _Track:
    track_id: int
    ekf: TargetEKF
    created_t_s: float
    last_update_t_s: float
    n_updates: int = 0
    cached_prior: tuple[float, FloatArray, FloatArray] | None = None  # (t, x⁻, P⁻)

    def prior(self, t_s: float, kernel: EKFKernel | None) -> tuple[FloatArray, FloatArray]:
        c = self.cached_prior
        if c is not None and c[0] == t_s:
            return c[1], c[2]
        dt = t_s - self.ekf.t_s
        if kernel is None or dt == 0.0:  # the reference returns the filter's own arrays at dt = 0
            return self.ekf.prior(t_s)
        return kernel.prior(self.ekf.x, self.ekf.P, dt)


class _Prior(NamedTuple):
    """A track's prior at one time as an estimate needs it: x⁻ as floats, the position σ of
    P⁻ (:func:`position_std_m`), that of the symmetrised covariance, and the latter (a named
    tuple: made for every track every period, cheaper to build than a dataclass)."""

    x: list[float]
    std_m: float
    cov_std_m: float  # position_std_m(cov): what TargetEstimate.position_std_m returns
    cov: FloatArray  # ½ (P⁻ + P⁻ᵀ)


@dataclass(frozen=True)
class _Innovation:
    x: FloatArray
    P: FloatArray
    H: FloatArray
    S_inv: FloatArray
    r: FloatArray  # (m, 2) residuals of every candidate


class EKFBank:
    """Bank of target EKFs fed with detections and vehicle poses; a pure core (time is passed)."""

    def __init__(self, profile: Profile, *, compiled: bool = True) -> None:
        """``compiled=False`` runs the numpy reference instead of the C kernel (``kernel.py``;
        the reference also runs when the kernel cannot be built here)."""
        self.profile = profile
        self.cfg = profile.tracker
        self.camera = PinholeCamera.from_config(profile.camera)
        self._distorted = self.camera.has_distortion  # the profile's camera does not change
        self.model = motion_model(profile)
        self._state_names = self.model.state_names
        self._known_speed_mps = self.model.known_speed_mps
        self._confirm_updates = self.cfg.confirm_updates
        self._confident_std_m = self.cfg.confident_position_std_m
        self.pad_down_m = -profile.pad.platform_height_m
        self.R = np.eye(2) * self.cfg.pixel_noise_px**2
        self.kernel = load_kernel(self.model, self.R) if compiled else None
        # the image's largest pixel coordinates, as in PinholeCamera.in_image (smallest −0.5)
        self._uv_max = (self.camera.width_px - 0.5, self.camera.height_px - 0.5)
        self.gate = _chi2_threshold(self.cfg.gate_probability, 2)  # eq. (13) threshold
        self.max_speed_mps = profile.target.max_speed_mps
        self.poses = PoseHistory(self.cfg.pose_history_s, self.cfg.pose_max_extrapolation_s)
        self._tracks: list[_Track] = []
        self._primary_id: int | None = None
        self._next_id = 1
        self._last_frame_t_s = -math.inf
        # capture times of the frames measured within the start window: the detection rate the
        # start of a filter expects (a loaded companion detects fewer frames than the camera has)
        self._frame_times: deque[float] = deque()
        self._last_step_t_s = -math.inf
        self._counts: Counter[str] = Counter()
        self._rejections = Rejections()
        self._rejections_total = 0
        # buffer of unassigned measurements: capture times and points on the pad plane
        self._buf_t = np.zeros(0)
        self._buf_z = np.zeros(0, dtype=np.complex128)
        # the primary's estimate at the last step's time (predict to that time returns it: the
        # runner asks for "now" right after the step; the filters change only in step)
        self._now: tuple[float, TargetEstimate | None] | None = None

    # -- inputs --------------------------------------------------------------------------

    def add_pose(self, state: VehicleState) -> bool:
        """Push a vehicle pose into the history; False (and counted) when it is refused."""
        try:
            self.poses.add(state)
        except PoseError as e:
            self._counts[e.reason] += 1
            return False
        return True

    def step(self, detections: Detections | None, t_s: float) -> BankOutput:
        """Process one frame's candidates (or none) and report the tracks at ``t_s`` (now)."""
        if not math.isfinite(t_s) or t_s < self._last_step_t_s:
            self._counts[
                RejectReason.NON_FINITE if not math.isfinite(t_s) else RejectReason.TIME_BACKWARDS
            ] += 1
            if not math.isfinite(self._last_step_t_s):
                return BankOutput(t_s=0.0, primary=None, tracks=(), confidence=0.0,
                                  confident=False, primary_updated=False,
                                  rejections=self.rejections)
            t_s, detections = self._last_step_t_s, None
        self._last_step_t_s = t_s
        updated: set[int] = set()
        if detections is not None:
            updated = self._process(detections, t_s)
        return self._maintain(t_s, updated)

    # -- outputs -------------------------------------------------------------------------

    @property
    def rejections(self) -> Rejections:
        total = sum(self._counts.values())
        if total != self._rejections_total:
            self._rejections = Rejections(**{r.value: self._counts[r.value] for r in RejectReason})
            self._rejections_total = total
        return self._rejections

    @property
    def n_tracks(self) -> int:
        return len(self._tracks)

    def predict(self, t_s: float) -> TargetEstimate | None:
        """The primary track predicted to ``t_s`` (eq. 20), without changing any filter."""
        now = self._now
        if now is not None and now[0] == t_s:
            return now[1]
        track = self._primary()
        if track is None or not math.isfinite(t_s):
            return None
        return self._estimate(track, t_s)

    def predict_motion(self, t_s: float) -> TargetMotion | None:
        """:meth:`predict`'s position, velocity and measurement age alone (what the
        detector's region and the planner's final point read): the same numbers, without the
        covariance and the rest of an estimate."""
        now = self._now
        if now is not None and now[0] == t_s:
            e = now[1]
            return None if e is None else TargetMotion(t_s, e.pos_ned_m, e.vel_ned_mps,
                                                       e.since_update_s)
        track = self._primary()
        if track is None or not math.isfinite(t_s):
            return None
        kernel, dt = self.kernel, t_s - track.ekf.t_s
        if kernel is not None and self._kernel_prior(track, t_s, dt):
            x = kernel.prior_state(track.ekf.x, track.ekf.P, dt)
        else:
            x = track.prior(t_s, kernel)[0].tolist()
        pos, vel, _, _ = self._motion(x)
        return TargetMotion(t_s, pos, vel, t_s - track.last_update_t_s)

    # -- internals -----------------------------------------------------------------------

    def _primary(self) -> _Track | None:
        for tr in self._tracks:
            if tr.track_id == self._primary_id:
                return tr
        return None

    @staticmethod
    def _kernel_prior(tr: _Track, t_s: float, dt: float) -> bool:
        """Whether :meth:`_Track.prior` would predict in the kernel (not its cache, not the
        filter's own arrays at dt = 0)."""
        c = tr.cached_prior
        return dt != 0.0 and (c is None or c[0] != t_s)

    def _motion(self, x: list[float]) -> tuple[FloatArray, FloatArray, float, float]:
        """Position, velocity (NED), heading ψ wrapped and speed of a state's floats (eq. 20)."""
        psi = (x[IPSI] + math.pi) % (2.0 * math.pi) - math.pi
        speed = x[IV] if len(x) > IV else self._known_speed_mps
        return (np.array([x[IX], x[IY], self.pad_down_m]),
                np.array([speed * math.cos(psi), speed * math.sin(psi), 0.0]), psi, speed)

    def _prior(self, tr: _Track, t_s: float) -> _Prior:
        """Track ``tr``'s prior at ``t_s`` (eq. 2, P⁻ = F P Fᵀ + Q) in the parts an estimate
        reads; from the kernel in one call and two copies fewer when it runs (the same doubles
        as :meth:`_Track.prior`'s arrays, tested)."""
        dt = t_s - tr.ekf.t_s
        kernel = self.kernel
        if kernel is not None and self._kernel_prior(tr, t_s, dt):
            x, pf, cov = kernel.prior_parts(tr.ekf.x, tr.ekf.P, dt)
            n = len(x)
            a, b, b_t, d = pf[0], pf[1], pf[n], pf[n + 1]
        else:
            x_a, P = tr.prior(t_s, kernel)
            x = x_a.tolist()  # plain floats: cheaper than numpy scalars
            a, b, b_t, d = float(P[0, 0]), float(P[0, 1]), float(P[1, 0]), float(P[1, 1])
            cov = P + P.T
            cov *= 0.5  # the same doubles as 0.5 * (P + P.T), one array less
        # the symmetrised block's entries are the doubles cov holds: ½ (a + a) etc.
        cov_std = position_std_of(0.5 * (a + a), 0.5 * (b + b_t), 0.5 * (d + d))
        return _Prior(x, position_std_of(a, b, d), cov_std, cov)

    def _estimate(self, tr: _Track, t_s: float, prior: _Prior | None = None) -> TargetEstimate:
        """Track ``tr`` at ``t_s`` (eq. 20); ``prior`` (:meth:`_prior` at ``t_s``) when the caller
        has it (plain floats: it runs several times a period)."""
        p = self._prior(tr, t_s) if prior is None else prior
        x = p.x
        n = len(x)
        pos, vel, psi, speed = self._motion(x)
        confirmed = tr.n_updates >= self._confirm_updates
        std = p.std_m
        conf = min(1.0, self._confident_std_m / std) if confirmed and std > 0 else 0.0
        cov = p.cov
        return TargetEstimate(
            t_s=t_s,
            pos_ned_m=pos,
            vel_ned_mps=vel,
            heading_rad=psi,
            speed_mps=speed,
            turn_rate_radps=x[IW] if n > IW else 0.0,
            covariance=cov,
            state_names=self._state_names,
            track_id=tr.track_id,
            age_s=t_s - tr.created_t_s,
            since_update_s=t_s - tr.last_update_t_s,
            confidence=conf,
            confirmed=confirmed,
            accel_mps2=x[IA] if n > IA else 0.0,
        )

    def _process(self, det: Detections, now_s: float) -> set[int]:
        t = float(det.t_s)
        if not math.isfinite(t):
            self._counts[RejectReason.NON_FINITE] += 1
            return set()
        if t > now_s + 1e-9:
            self._counts[RejectReason.FROM_FUTURE] += 1
            return set()
        if t <= self._last_frame_t_s:
            self._counts[RejectReason.TIME_BACKWARDS] += 1
            return set()
        try:
            pose = self.poses.at(t)
        except PoseError as e:
            self._counts[e.reason] += 1
            return set()
        self._last_frame_t_s = t
        self._frame_times.append(t)
        while self._frame_times[0] < t - 2.0 * self.cfg.init_window_s:
            self._frame_times.popleft()
        if not det.candidates:
            return set()
        zs = self._valid_pixels(det)
        if zs.shape[0] == 0:
            return set()

        # eq. (12)–(13) for every filter against every candidate; Z inside the gate
        frame = FrameGeometry.of(self.camera, pose, self._distorted)
        size_px = self._pad_size_px(frame)
        limit = self.cfg.max_pad_image_fraction
        if limit is not None and size_px > limit * self.camera.height_px:
            return set()  # too close: the pad cannot be wholly in view, its box is biased
        R = self._frame_noise(size_px)
        kernel = self.kernel if not frame.distorted else None
        if kernel is not None:
            cam = self.camera
            kernel.set_frame(frame.L_ci, frame.origin_ned_m, self.pad_down_m, cam.fx, cam.fy,
                             cam.cx, cam.cy, zs)
            kernel.set_noise(R)
        pairs: list[tuple[float, int, int]] = []
        innovations: list[_Innovation | Gate | None] = []
        for i, tr in enumerate(self._tracks):
            if kernel is not None:
                status, g = kernel.gate(tr.ekf.x, tr.ekf.P, t - tr.ekf.t_s)
                tr.cached_prior = (t, g.x, g.P)
                innovations.append(g if status == 0 else None)
                if status == 0:  # (NaN is never inside the gate)
                    gate = self.gate
                    pairs.extend((d, i, j) for j, d in enumerate(g.d2.tolist()) if d <= gate)
                continue
            x_p, P_p = tr.ekf.prior(t)
            tr.cached_prior = (t, x_p, P_p)
            pred = predict_pixel(self.camera, x_p, self.pad_down_m, frame)
            S_inv = None if pred is None else inv2(tr.ekf.innovation_covariance(pred.H, P_p, R))
            if pred is None or S_inv is None:
                innovations.append(None)
                continue
            r = zs - pred.uv_px
            d2 = ((r @ S_inv) * r).sum(axis=1)  # Z = rᵀ S⁻¹ r, eq. (13)
            innovations.append(_Innovation(x_p, P_p, pred.H, S_inv, r))
            pairs.extend((float(d2[j]), i, int(j)) for j in np.flatnonzero(d2 <= self.gate))
        # greedy by increasing Z: one candidate per filter, one filter per candidate
        pairs.sort()
        used_tracks: set[int] = set()
        used_cands: set[int] = set()
        updated: set[int] = set()
        for _, i, j in pairs:
            if i in used_tracks or j in used_cands:
                continue
            used_tracks.add(i)
            used_cands.add(j)
            inn = innovations[i]
            tr = self._tracks[i]
            if isinstance(inn, Gate):
                assert kernel is not None
                u, v = zs[j].tolist()
                res = kernel.update(inn, u - float(inn.meas[0]), v - float(inn.meas[1]))
                ok = res is not None and tr.ekf.accept(t, res[0], res[1])
            else:
                assert inn is not None
                ok = tr.ekf.update(t, inn.x, inn.P, inn.r[j], inn.H, R, inn.S_inv)
            if ok:
                tr.last_update_t_s = t
                tr.n_updates += 1
                tr.cached_prior = None
                updated.add(tr.track_id)
            else:
                self._counts[RejectReason.NUMERICAL] += 1
        if len(used_cands) < zs.shape[0]:
            rest = [j for j in range(zs.shape[0]) if j not in used_cands]
            self._buffer(t, zs[rest], pose, frame)
        return updated

    def _valid_pixels(self, det: Detections) -> FloatArray:
        """The candidates' centres (m, 2) that are finite and inside the image; counts the rest."""
        pairs = [(c.u_px, c.v_px) for c in det.candidates]
        u_max, v_max = self._uv_max
        # plain floats for the common case (NaN fails both comparisons): all inside the image
        if all(-0.5 <= u <= u_max and -0.5 <= v <= v_max for u, v in pairs):
            return np.array(pairs, dtype=np.float64)
        uv = np.array(pairs, dtype=np.float64)
        finite = np.isfinite(uv).all(axis=1)
        if not finite.all():
            self._counts[RejectReason.NON_FINITE] += int(np.count_nonzero(~finite))
            uv = uv[finite]
        inside = self.camera.in_image(uv)
        if not inside.all():
            self._counts[RejectReason.OUTSIDE_IMAGE] += int(np.count_nonzero(~inside))
            uv = uv[inside]
        return uv

    def _pad_size_px(self, frame: FrameGeometry) -> float:
        """The pad's expected size in the image at the camera's height above it (eq. 1)."""
        depth_m = max(self.pad_down_m - float(frame.origin_ned_m[2]), 0.1)
        return self.profile.pad.size_m * min(self.camera.fx, self.camera.fy) / depth_m

    def _frame_noise(self, size_px: float) -> FloatArray:
        """R of this frame's pixel measurements (eq. 5): ``pixel_noise_px``, plus
        ``pixel_noise_size_fraction`` of the pad's expected size ``size_px`` (a detector's box,
        and so its centre, jitters in proportion to the box)."""
        frac = self.cfg.pixel_noise_size_fraction
        if frac <= 0.0:
            return self.R
        sigma_px = self.cfg.pixel_noise_px + frac * size_px
        return np.eye(2) * sigma_px**2

    def _point_sigma_m(self, pose: FramePose) -> float:
        """The pixel noise as a distance on the pad plane at this pose's depth: the same σ as
        the frame's R (:meth:`_frame_noise`), so a jittering box that the filter would accept
        also starts one (at 2.2 m above a 1 m pad, 3 % of its size is 5 px)."""
        depth_m = max(self.pad_down_m - float(pose.pos_ned_m[2]), 0.1)
        f_px = min(self.camera.fx, self.camera.fy)
        size_px = self.profile.pad.size_m * f_px / depth_m
        sigma_px = self.cfg.pixel_noise_px + self.cfg.pixel_noise_size_fraction * size_px
        return sigma_px * depth_m / f_px

    def _detection_rate_hz(self) -> float:
        """The frames per second the bank measured over the last two start windows, at most the
        camera's rate: "half of the frames a line spans" counts the frames that were detected in."""
        ft, rate = self._frame_times, self.profile.camera.rate_hz
        if len(ft) >= 2 and ft[-1] > ft[0]:
            rate = min(rate, (len(ft) - 1) / (ft[-1] - ft[0]))
        return rate

    def _start_window_s(self) -> float:
        """How long buffered points are kept: ``init_window_s``, or longer when fewer frames are
        measured than ``init_min_measurements`` in it (at 10 frames/s and the defaults, 5 frames
        span 0.4 s, so a frame that comes late would push the first out of a 0.5 s window)."""
        need = self.cfg.init_min_measurements
        return max(self.cfg.init_window_s, (need - 0.5) / self._detection_rate_hz())

    def _tolerance_m(self, pose: FramePose) -> float:
        """How far a buffered point may lie from a line to belong to it: 6 σ of the pixel
        noise on the pad plane (at least 5 cm), at most ``init_agreement_m``."""
        return min(self.cfg.init_agreement_m, max(6.0 * self._point_sigma_m(pose), 0.05))

    def _buffer(self, t: float, uv: FloatArray, pose: FramePose, frame: FrameGeometry) -> None:
        """Put unassigned candidates on the pad plane into the buffer; maybe start a filter.

        Points on the plane are kept as complex numbers north + i·east (distances are |a − b|).
        """
        tol = self._tolerance_m(pose)
        search = len(self._tracks) < self.cfg.max_filters
        window_s = self._start_window_s()
        if self.kernel is not None and not frame.distorted:
            # the same in C (kernel.c; the frame was set in _process): this code is its reference
            res = self.kernel.buffer(self._buf_t, self._buf_z, uv, t, window_s,
                                     tol, self.max_speed_mps, self.cfg.max_buffered_measurements,
                                     search, self.cfg.init_min_measurements, MAX_SEEDS,
                                     self._detection_rate_hz())
            if res is not None:
                n_ok, self._buf_t, self._buf_z, best = res
                if n_ok < uv.shape[0]:
                    self._counts[RejectReason.NO_GROUND_POINT] += uv.shape[0] - n_ok
                if best:
                    self._start_and_unbuffer(t, np.array(best), pose)
                return
        rays = frame.rays_ned(self.camera, uv)
        o = frame.origin_ned_m
        height = self.pad_down_m - float(o[2])  # > 0 when the camera is above the pad
        ok = rays[:, 2] > 1e-9 if height > 0.0 else np.zeros(rays.shape[0], dtype=bool)
        if not ok.all():
            self._counts[RejectReason.NO_GROUND_POINT] += rays.shape[0] - int(ok.sum())
            if not ok.any():
                return
            rays = rays[ok]
        s = height / rays[:, 2]
        z = (float(o[0]) + 1j * float(o[1])) + s * (rays[:, 0] + 1j * rays[:, 1])
        keep = self._buf_t >= t - window_s
        self._buf_t = np.concatenate([self._buf_t[keep], np.full(z.shape[0], t)])
        self._buf_z = np.concatenate([self._buf_z[keep], z])
        # support of a point: points of other frames a platform no faster than max_speed_mps
        # could connect it with, within the noise-level tolerance
        dt = np.abs(self._buf_t[:, None] - self._buf_t)
        near = np.abs(self._buf_z[:, None] - self._buf_z) <= tol + self.max_speed_mps * dt
        score = (near & (dt > 0.0)).sum(axis=1)
        excess = self._buf_t.shape[0] - self.cfg.max_buffered_measurements
        if excess > 0:  # evict the least supported points, the oldest first among equals
            keep_idx = np.sort(np.lexsort((self._buf_t, score))[excess:])
            self._buf_t, self._buf_z = self._buf_t[keep_idx], self._buf_z[keep_idx]
            score = score[keep_idx]
        if search:
            self._try_start(t, score, pose, tol)

    def _try_start(self, t: float, score: NDArray[np.int_], pose: FramePose, tol: float) -> None:
        """Start a filter on the best constant-velocity line through buffered points.

        Hypotheses: a point of this frame (the seed) and one of an earlier frame give a
        velocity; the points within ``tol`` of that line, one per frame, are its support. The
        support must cover at least half of the camera frames it spans (clutter scattered over
        the buffer's window can line up; a pad seen in most frames does not need to).
        """
        need = self.cfg.init_min_measurements
        times, z = self._buf_t, self._buf_z
        seeds = np.flatnonzero((times == t) & (score >= need - 1))
        if seeds.size == 0 or len(set(times.tolist())) < need:
            return
        if seeds.size > MAX_SEEDS:  # the best supported points of this frame
            seeds = seeds[np.argsort(-score[seeds], kind="stable")[:MAX_SEEDS]]
        earlier = np.flatnonzero(times < t)
        if earlier.size == 0:
            return
        # velocity hypotheses (S seeds × P earlier points) and every point's distance to each
        v = (z[seeds, None] - z[earlier]) / (t - times[earlier])
        err = np.abs(z[seeds, None, None] + (times - t) * v[:, :, None] - z)  # (S, P, m)
        inl = err <= tol
        inl &= (np.abs(v) <= self.max_speed_mps)[:, :, None]
        counts = inl.sum(axis=2)
        best: list[int] | None = None
        rate_hz = self._detection_rate_hz()
        times_l = times.tolist()  # plain floats below: cheaper than numpy scalars
        counts_l = counts.ravel().tolist()
        for flat in np.argsort(-counts, axis=None, kind="stable")[:MAX_SEEDS].tolist():
            si, k = divmod(flat, earlier.size)
            if counts_l[flat] < need:
                break
            chosen: dict[float, int] = {}  # one point per frame: the one nearest the line
            e = err[si, k].tolist()
            for m in np.flatnonzero(inl[si, k]).tolist():
                f = times_l[m]
                if f not in chosen or e[m] < e[chosen[f]]:
                    chosen[f] = m
            idx = sorted(chosen.values())
            # a pad is seen in most frames: at least half of the frames the points span
            span_frames = (t - times_l[idx[0]]) * rate_hz + 1.0
            if len(idx) >= max(need, 0.5 * span_frames) and (best is None or len(idx) > len(best)):
                best = idx
        if best is not None:
            self._start_and_unbuffer(t, np.array(best), pose)

    def _start_and_unbuffer(self, t: float, idx: NDArray[np.int_], pose: FramePose) -> None:
        """Start a filter on the buffered points ``idx``; they leave the buffer if it starts."""
        if self._start_filter(t, idx, pose):
            keep = np.ones(self._buf_t.shape[0], dtype=bool)
            keep[idx] = False
            self._buf_t, self._buf_z = self._buf_t[keep], self._buf_z[keep]

    def _line_gate(self, dof: int) -> float:
        """The chi-square threshold at ``gate_probability`` for ``dof`` degrees of freedom."""
        return _chi2_threshold(self.cfg.gate_probability, dof)

    def _start_filter(self, t: float, idx: NDArray[np.int_], pose: FramePose) -> bool:
        """Least-squares line p(τ) = a + b τ through the points (τ = 0 now): a filter at a.

        For a still pad this is the paper's start at the mean of consistent measurements.
        """
        tau = self._buf_t[idx] - t
        xy = np.stack([self._buf_z[idx].real, self._buf_z[idx].imag], axis=1)
        A = np.stack([np.ones_like(tau), tau], axis=1)
        AtA = A.T @ A
        if abs(np.linalg.det(AtA)) < 1e-12:
            return False
        coef = np.linalg.solve(AtA, A.T @ xy)  # rows: a (position now), b (velocity)
        resid = xy - A @ coef
        pos, vel = coef[0], coef[1]
        speed_fit = float(np.linalg.norm(vel))
        if speed_fit > self.max_speed_mps:
            return False
        # the points must fit the line at the pixel noise (projected to this depth): a
        # chi-square test on the 2(m − 2) residual degrees of freedom keeps clutter out
        sigma_pt = self._point_sigma_m(pose)
        dof = max(1, idx.size - 2)
        ssr = float(np.sum(resid**2))
        if ssr / sigma_pt**2 > self._line_gate(2 * dof):
            return False
        sigma2 = max(sigma_pt**2, ssr / (2 * dof))
        C = np.linalg.inv(AtA) * sigma2
        var_pos = 4.0 * C[0, 0] + 0.02**2
        var_vel = 4.0 * C[1, 1] + 0.05**2
        model = self.model
        n = model.n
        x0 = np.zeros(n)
        x0[IX], x0[IY] = pos
        x0[IPSI] = math.atan2(float(vel[1]), float(vel[0]))
        speed_ref = speed_fit if n > IV else max(speed_fit, model.known_speed_mps)
        var_psi = min(var_vel / max(speed_ref, 1e-3) ** 2, 1.5**2)
        P0 = np.zeros((n, n))
        P0[IX, IX] = P0[IY, IY] = var_pos
        P0[IPSI, IPSI] = var_psi
        if n > IV:
            x0[IV] = speed_fit
            P0[IV, IV] = var_vel
        if n > IW:
            P0[IW, IW] = (0.5 * math.radians(self.profile.target.max_turn_rate_dps)) ** 2 + 1e-4
        if n > IA:
            P0[IA, IA] = self.cfg.init_accel_std_mps2 ** 2
        ekf = TargetEKF(model, x0, P0, t)
        self._tracks.append(_Track(self._next_id, ekf, created_t_s=t, last_update_t_s=t))
        self._next_id += 1
        return True

    def _maintain(self, now_s: float, updated: set[int]) -> BankOutput:
        cfg = self.cfg
        # (track, its prior now, its north and east)
        alive: list[tuple[_Track, _Prior, float, float]] = []
        for tr in self._tracks:
            prior = self._prior(tr, now_s)
            std = prior.std_m
            unmeasured = now_s - tr.last_update_t_s
            confirmed = tr.n_updates >= cfg.confirm_updates
            if std > cfg.drop_position_std_m or unmeasured > cfg.drop_unmeasured_s:
                continue
            if not confirmed and unmeasured > cfg.init_window_s:
                continue
            alive.append((tr, prior, prior.x[IX], prior.x[IY]))
        # two filters on one target: keep the primary, else the one with more updates
        if len(alive) > 1:
            alive.sort(key=lambda a: (a[0].track_id != self._primary_id, -a[0].n_updates))
            kept: list[tuple[_Track, _Prior, float, float]] = []
            for a in alive:
                if all(math.hypot(a[2] - k[2], a[3] - k[3]) > cfg.init_agreement_m for k in kept):
                    kept.append(a)
            kept.sort(key=lambda a: a[0].track_id)
        else:
            kept = alive
        self._tracks = [k[0] for k in kept]
        if self._primary() is None:
            confirmed_tracks = [tr for tr in self._tracks if tr.n_updates >= cfg.confirm_updates]
            self._primary_id = (
                max(confirmed_tracks, key=lambda tr: (tr.n_updates, -tr.track_id)).track_id
                if confirmed_tracks else None
            )
        # (a loop, not generators: one track, most periods)
        estimates_l: list[TargetEstimate] = []
        primary: TargetEstimate | None = None
        primary_std_m = math.inf  # its position σ from its covariance (position_std_m's number)
        for tr, prior, _, _ in kept:
            e = self._estimate(tr, now_s, prior)
            estimates_l.append(e)
            if primary is None and tr.track_id == self._primary_id:
                primary, primary_std_m = e, prior.cov_std_m
        estimates = tuple(estimates_l)
        self._now = (now_s, primary)
        confident = (primary is not None and primary.confirmed
                     and primary_std_m <= cfg.confident_position_std_m)
        return BankOutput(
            t_s=now_s,
            primary=primary,
            tracks=estimates,
            confidence=primary.confidence if primary is not None else 0.0,
            confident=confident,
            primary_updated=primary is not None and primary.track_id in updated,
            rejections=self.rejections,
        )
