"""The camera adapter against a video file written here and against the mock's MJPEG stream."""

from __future__ import annotations

import asyncio
import threading
import time
from pathlib import Path

import cv2
import numpy as np
import pytest

from companion.service.camera import (
    CameraOpenError,
    CameraStalledError,
    OpenCvCamera,
    capture_args,
)
from companion.sim.mavlink_camera import MjpegServer
from companion.sim.mock_autopilot import (
    Fault,
    Flavour,
    MockAutopilot,
    MockOptions,
    free_udp_port,
    world_from_scenario,
)


def _write_video(path: Path, n: int) -> None:
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"MJPG"), 30.0, (64, 48))
    assert writer.isOpened()
    for i in range(n):
        img = np.full((48, 64, 3), 10 + i * 4, np.uint8)
        writer.write(img)
    writer.release()


def test_sources_choose_their_backend() -> None:
    assert capture_args(0).api == cv2.CAP_V4L2
    assert capture_args("/dev/video2").api == cv2.CAP_V4L2
    assert capture_args("videotestsrc ! appsink").api == cv2.CAP_GSTREAMER
    assert capture_args("gst: videotestsrc ! appsink").source == "videotestsrc ! appsink"
    assert capture_args("http://127.0.0.1:8080/camera.mjpg").api == cv2.CAP_FFMPEG


def test_a_video_file_delivers_every_frame_in_order_then_ends(tmp_path: Path) -> None:
    path = tmp_path / "clip.avi"
    _write_video(path, 20)

    async def read() -> list[float]:
        cam = OpenCvCamera(str(path), latency_s=0.05)
        await cam.open(5.0)
        means = []
        received = []
        try:
            while True:
                frame = await cam.next_frame(2.0)
                assert frame.image.ndim == 2 and frame.image.shape == (48, 64)
                assert frame.t_s == pytest.approx(frame.received_s - 0.05)
                means.append(float(frame.image.mean()))
                received.append(frame.received_s)
        except CameraStalledError as e:
            assert "ended" in str(e)
        finally:
            stats = cam.stats
            await cam.close()
        assert stats.frames == 20
        assert stats.frames - stats.dropped == len(means)
        assert len(means) >= 15  # a consumer that keeps up gets (nearly) every frame
        assert 0.02 < float(np.median(np.diff(received))) < 0.06  # played at the file's 30 fps
        return means

    means = asyncio.run(asyncio.wait_for(read(), 20.0))
    assert means == sorted(means)  # in order
    assert means[-1] - means[0] > 40.0


def test_a_camera_that_cannot_be_opened_is_a_typed_error(tmp_path: Path) -> None:
    async def open_missing() -> None:
        await OpenCvCamera(str(tmp_path / "missing.avi")).open(1.0)

    t0 = time.monotonic()
    with pytest.raises(CameraOpenError, match="no frame within"):
        asyncio.run(asyncio.wait_for(open_missing(), 10.0))
    assert time.monotonic() - t0 < 5.0
    with pytest.raises(ValueError, match="latency_s"):
        OpenCvCamera("x.avi", latency_s=-1.0)


def test_reconnects_after_the_stream_goes_away() -> None:
    server = MjpegServer()
    url = server.url
    port = int(url.rsplit(":", 1)[1].split("/")[0])
    stop = threading.Event()

    def publish(srv: MjpegServer) -> None:
        i = 0
        while not stop.is_set():
            srv.publish(i, i * 0.05, np.full((48, 64), i % 250, np.uint8))
            i += 1
            time.sleep(0.05)

    th = threading.Thread(target=publish, args=(server,), daemon=True)
    th.start()

    async def run() -> None:
        nonlocal server, th
        cam = OpenCvCamera(url, reconnect_s=0.2, read_timeout_s=1.0)
        await cam.open(5.0)
        try:
            await cam.next_frame(2.0)
            stop.set()
            th.join()
            server.close()  # the stream dies
            with pytest.raises(CameraStalledError):
                for _ in range(100):
                    await cam.next_frame(0.5)
            stop.clear()
            server = MjpegServer(port=port)
            th = threading.Thread(target=publish, args=(server,), daemon=True)
            th.start()
            frame = await cam.next_frame(8.0)  # back
            assert frame.image.shape == (48, 64)
            assert cam.stats.reconnects >= 1 and cam.stats.failures >= 1
        finally:
            await cam.close()

    try:
        asyncio.run(asyncio.wait_for(run(), 30.0))
    finally:
        stop.set()
        th.join()
        server.close()


def test_the_mock_camera_stream_opens_and_a_frozen_camera_stalls() -> None:
    profile, config = world_from_scenario(None, Flavour.PX4)
    mock = MockAutopilot(profile, config, MockOptions(target_port=free_udp_port(),
                                                      camera_rate_hz=20.0))

    async def run() -> None:
        assert mock.camera_url is not None
        cam = OpenCvCamera(mock.camera_url, read_timeout_s=1.0)
        await cam.open(5.0)
        try:
            frames = [await cam.next_frame(2.0) for _ in range(10)]
            h, w = frames[-1].image.shape
            assert (w, h) == (profile.camera.width_px, profile.camera.height_px)
            gaps = np.diff([f.received_s for f in frames[3:]])  # after FFmpeg's probe burst
            assert 0.02 < float(np.median(gaps)) < 0.2  # 20 Hz (0.05 s), loose for a loaded machine
            mock.inject(Fault.FREEZE_CAMERA)
            await asyncio.sleep(0.3)
            with pytest.raises(CameraStalledError):
                for _ in range(20):
                    await cam.next_frame(1.0)
            assert cam.stats.stale > 0
            mock.inject(Fault.FREEZE_CAMERA, False)
            await cam.next_frame(3.0)
        finally:
            await cam.close()

    with mock:
        asyncio.run(asyncio.wait_for(run(), 40.0))


def test_the_mock_capture_stamps_reach_the_companion() -> None:
    """With ``source_stamps`` the mock's X-Capture-Time-S (autopilot boot clock) and
    X-Frame-Id come with every frame: the latency-compensation side channel."""
    profile, config = world_from_scenario(None, Flavour.PX4)
    mock = MockAutopilot(profile, config, MockOptions(target_port=free_udp_port(),
                                                      camera_rate_hz=20.0))
    ages: list[float] = []

    async def run() -> list[tuple[float, int]]:
        assert mock.camera_url is not None
        cam = OpenCvCamera(mock.camera_url, source_stamps=True, read_timeout_s=1.0)
        await cam.open(5.0)
        stamps = []
        try:
            for _ in range(10):
                f = await cam.next_frame(2.0)
                assert f.source_t_s is not None and f.source_frame_id is not None
                assert f.image.shape == (profile.camera.height_px, profile.camera.width_px)
                ages.append(mock.t_s - f.source_t_s)
                stamps.append((f.source_t_s, f.source_frame_id))
        finally:
            await cam.close()
        return stamps

    with mock:
        stamps = asyncio.run(asyncio.wait_for(run(), 30.0))
    times = np.array([t for t, _ in stamps])
    ids = np.array([i for _, i in stamps])
    assert np.all(np.diff(ids) >= 1) and np.all(np.diff(times) > 0)
    assert np.allclose(np.diff(times) / np.diff(ids), 1.0 / 20.0, atol=0.011)  # 20 Hz capture
    assert 0.0 <= float(np.median(ages)) < 0.3  # stamped on the autopilot's clock, just now
    with pytest.raises(ValueError, match="http"):
        OpenCvCamera("clip.avi", source_stamps=True)
