"""The operator's side of the control socket: ``companion arm|takeoff|track|land|abort|status``.

Connect, send one request, print the reply (text, or the reply's JSON line with ``--json``).
Exit status: 0 accepted (or a status), 1 refused, 69 (``EX_UNAVAILABLE``) when the service
cannot be reached or does not answer, with a message naming the socket path.

The socket path: ``--socket``, else ``$COMPANION_SOCKET``, else the service's default
(:func:`~companion.service.control_socket.socket_path`).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import socket
import sys
from pathlib import Path
from typing import TextIO

from companion.service.control_socket import socket_path
from companion.service.protocol import (
    MAX_LINE_BYTES,
    Accepted,
    ProtocolError,
    Refused,
    Request,
    RequestCommand,
    ServiceStatus,
    StatusReply,
    encode,
    parse_reply,
)

EXIT_ACCEPTED = 0
EXIT_REFUSED = 1
EXIT_UNAVAILABLE = 69  # sysexits EX_UNAVAILABLE


class ServiceUnreachableError(Exception):
    """No service on the socket, or no (valid) answer from it."""


def request(path: Path, req: Request, timeout_s: float = 5.0) -> Accepted | Refused | StatusReply:
    """One request, one reply (blocking, bounded by ``timeout_s`` for each step)."""
    try:
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
            sock.settimeout(timeout_s)
            sock.connect(str(path))
            with contextlib.suppress(BrokenPipeError):  # refused at once: read why
                sock.sendall(encode(req))
            buf = b""
            while not buf.endswith(b"\n"):
                chunk = sock.recv(MAX_LINE_BYTES + 1)
                if not chunk:
                    break
                buf += chunk
                if len(buf) > MAX_LINE_BYTES:
                    break
    except FileNotFoundError:
        raise ServiceUnreachableError(f"no control socket at {path}: is the service running?"
                                      ) from None
    except PermissionError:
        raise ServiceUnreachableError(
            f"permission denied on {path}: are you in the service's group?") from None
    except TimeoutError:
        raise ServiceUnreachableError(f"no answer on {path} within {timeout_s:g} s") from None
    except OSError as e:
        raise ServiceUnreachableError(f"cannot talk to the service on {path}: {e.strerror or e}"
                                      ) from None
    if not buf:
        raise ServiceUnreachableError(f"the service on {path} closed the connection without answering")
    try:
        reply = parse_reply(buf.split(b"\n", 1)[0] + b"\n")
    except ProtocolError as e:
        raise ServiceUnreachableError(f"the service on {path} sent an invalid reply: {e}") from None
    if reply.id is not None and reply.id != req.id:
        raise ServiceUnreachableError(
            f"the service on {path} answered request {reply.id!r}, not {req.id!r}")
    return reply


def _vec(v: tuple[float, float, float] | None, unit: str) -> str:
    return "—" if v is None else f"({v[0]:.2f}, {v[1]:.2f}, {v[2]:.2f}) {unit}"


def format_status(s: ServiceStatus) -> str:
    phase = f" ({s.phase.value})" if s.phase is not None else ""
    pending = ", land pending" if s.land_pending else ""
    conf = "—" if s.track_confidence is None else f"{s.track_confidence:.2f}"
    armed = "—" if s.armed is None else ("yes" if s.armed else "no")
    lines = [
        f"state:      {s.state.value}{phase}{pending}",
        f"track:      confidence {conf}",
        f"vehicle:    position NED {_vec(s.vehicle_pos_ned_m, 'm')}, "
        f"velocity {_vec(s.vehicle_vel_ned_mps, 'm/s')}, armed {armed}",
        f"link:       {'ok' if s.link.ok else 'DOWN'}{': ' + s.link.detail if s.link.detail else ''}",
        f"camera:     {'ok' if s.camera.ok else 'DOWN'}{': ' + s.camera.detail if s.camera.detail else ''}",
    ]
    if s.last_transitions:
        lines.append("last transitions:")
        lines += [f"  t={t.t_s:.2f} s  {t.from_state.value} -> {t.to_state.value}  ({t.reason.value})"
                  for t in s.last_transitions]
    return "\n".join(lines)


def format_reply(reply: Accepted | Refused | StatusReply, sent: RequestCommand | None = None
                 ) -> str:
    """One reply for a person; ``sent`` names the command when the reply could not (a refusal
    before the server read the request)."""
    if isinstance(reply, StatusReply):
        return format_status(reply.status)
    if isinstance(reply, Accepted):
        what = reply.command.value
        extra = " (pending: the approach starts once the track is confident)" if reply.pending else ""
        state = f"; state {reply.state.value}" if reply.state is not None else ""
        return f"{what}: accepted{extra}{state}"
    command = reply.command or sent
    what = command.value if command is not None else "request"
    detail = f": {reply.detail}" if reply.detail else ""
    return f"{what}: refused ({reply.reason.value}){detail}"


def operator_command(args: argparse.Namespace, out: TextIO | None = None,
                     err: TextIO | None = None) -> int:
    """The CLI's ``arm | takeoff | track | land | abort | status [--socket PATH] [--json]``."""
    out = sys.stdout if out is None else out
    err = sys.stderr if err is None else err
    path = socket_path(getattr(args, "socket", None))
    req = Request(id=os.getpid(), command=RequestCommand(args.command))
    try:
        reply = request(path, req, timeout_s=float(getattr(args, "timeout_s", 5.0)))
    except ServiceUnreachableError as e:
        if getattr(args, "json", False):
            print(json.dumps({"type": "unreachable", "socket": str(path), "detail": str(e)}), file=out)
        print(f"companion {args.command}: {e}", file=err)
        return EXIT_UNAVAILABLE
    if getattr(args, "json", False):
        print(reply.model_dump_json(), file=out)
    else:
        print(format_reply(reply, req.command), file=err if isinstance(reply, Refused) else out)
    return EXIT_REFUSED if isinstance(reply, Refused) else EXIT_ACCEPTED
