"""A local OpenAI-compatible chat server that plays the teacher: for tests, benchmarks, demos.

It answers ``POST .../chat/completions`` with an IDM-based acceleration written the way the
prompt asks (reasoning, then ``{"vacc": X}``), varied per request ``seed``. A ``behaviour``
callable can script any reply: status codes, Retry-After, garbage, delays, dropped connections.
It listens on 127.0.0.1 (port 0 = any free port) and speaks HTTP/1.1 with keep-alive.

Run standalone: ``python -m kidl_train.fake_teacher --port 8765`` (prints its base URL).
"""
from __future__ import annotations

import argparse
import asyncio
import json
import logging
import math
import re
import threading
from dataclasses import dataclass, field
from typing import Any, Callable

log = logging.getLogger(__name__)

_SCENARIO = re.compile(r"vsp = ([-\d.]+) m/s, vgap = ([-\d.]+) m, lvsp = ([-\d.]+) m/s")
_REASONS = {200: "OK", 400: "Bad Request", 401: "Unauthorized", 404: "Not Found",
            429: "Too Many Requests", 500: "Internal Server Error", 502: "Bad Gateway",
            503: "Service Unavailable"}


@dataclass
class FakeReply:
    """What the server does with one request."""

    status: int = 200
    content: str | None = None
    """Answer text for a 200 (None: the default IDM answer)."""
    body: bytes | None = None
    """Raw response body, overriding everything else (e.g. non-JSON garbage)."""
    headers: dict[str, str] = field(default_factory=dict)
    delay_s: float = 0.0
    """Wait this long before replying [s]."""
    drop: bool = False
    """Close the connection without replying."""


def idm_acceleration(v: float, s: float, v_leader: float) -> float:
    """IDM acceleration [m/s^2] (v0 30 m/s, T 1.5 s, s0 2 m, a 1.5, b 2 m/s^2), clipped to +-5."""
    v0, t_h, s0, a, b = 30.0, 1.5, 2.0, 1.5, 2.0
    dv = v - v_leader
    s_star = s0 + max(0.0, v * t_h + v * dv / (2.0 * math.sqrt(a * b)))
    acc = a * (1.0 - (v / v0) ** 4 - (s_star / max(s, 1e-3)) ** 2)
    return max(-5.0, min(5.0, acc))


def default_answer(user_message: str, seed: int | None) -> str:
    """An answer in the prompt's format: one reasoning sentence, then ``{"vacc": X}``."""
    m = _SCENARIO.search(user_message)
    if not m:
        return "I cannot read the scenario."
    v, s, vl = (float(x) for x in m.groups())
    jitter = (((seed or 0) % 5) - 2) * 0.1
    acc = max(-5.0, min(5.0, round(idm_acceleration(v, s, vl) + jitter, 1)))
    head = s / v if v > 0 else float("inf")
    return (f"Gap {s} m at {v} m/s gives a time headway of {head:.2f} s; the leader drives "
            f"{vl} m/s. I choose a moderate response.\n{json.dumps({'vacc': acc})}")


def completion_body(content: str, model: str, prompt_tokens: int = 250,
                    completion_tokens: int = 60) -> bytes:
    """An OpenAI chat-completions response body."""
    return json.dumps({
        "id": "fake-1", "object": "chat.completion", "model": model,
        "choices": [{"index": 0, "finish_reason": "stop",
                     "message": {"role": "assistant", "content": content}}],
        "usage": {"prompt_tokens": prompt_tokens, "completion_tokens": completion_tokens,
                  "total_tokens": prompt_tokens + completion_tokens},
    }).encode()


Behaviour = Callable[[int, dict[str, Any]], FakeReply]


class FakeTeacherServer:
    """The server, run on its own event loop in a daemon thread (``with`` starts and stops it).

    ``requests`` holds every parsed request body, in arrival order.
    """

    def __init__(self, behaviour: Behaviour | None = None, host: str = "127.0.0.1",
                 port: int = 0) -> None:
        self.behaviour = behaviour or (lambda i, body: FakeReply())
        self.host = host
        self.port = port
        self.requests: list[dict[str, Any]] = []
        self.headers_seen: list[dict[str, str]] = []
        self._lock = threading.Lock()
        self._loop: asyncio.AbstractEventLoop | None = None
        self._server: asyncio.AbstractServer | None = None
        self._thread: threading.Thread | None = None
        self._ready = threading.Event()

    @property
    def base_url(self) -> str:
        """The base URL clients use (``.../v1``)."""
        return f"http://{self.host}:{self.port}/v1"

    async def _handle(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        try:
            while True:
                try:
                    head = await reader.readuntil(b"\r\n\r\n")
                except (asyncio.IncompleteReadError, asyncio.LimitOverrunError,
                        ConnectionError):
                    return
                lines = head.decode("latin-1").split("\r\n")
                method, path, _ = (lines[0].split(" ", 2) + ["", ""])[:3]
                headers = {}
                for ln in lines[1:]:
                    if ":" in ln:
                        k, v = ln.split(":", 1)
                        headers[k.strip().lower()] = v.strip()
                n = int(headers.get("content-length", "0") or 0)
                raw = await reader.readexactly(n) if n else b""
                try:
                    body = json.loads(raw) if raw else {}
                except json.JSONDecodeError:
                    body = {}
                with self._lock:
                    idx = len(self.requests)
                    self.requests.append(body)
                    self.headers_seen.append(headers)
                if method != "POST" or not path.endswith("/chat/completions"):
                    reply = FakeReply(status=404, body=b'{"error": "not found"}')
                else:
                    reply = self.behaviour(idx, body)
                if reply.delay_s > 0:
                    await asyncio.sleep(reply.delay_s)
                if reply.drop:
                    writer.transport.abort()
                    return
                if reply.body is not None:
                    payload = reply.body
                elif reply.status == 200:
                    msgs = body.get("messages") or [{}]
                    content = reply.content if reply.content is not None else default_answer(
                        str(msgs[-1].get("content", "")), body.get("seed"))
                    payload = completion_body(content, str(body.get("model", "fake")))
                else:
                    payload = json.dumps({"error": {"message": f"status {reply.status}"}}).encode()
                hdrs = {"Content-Type": "application/json", "Content-Length": str(len(payload)),
                        "Connection": "keep-alive", **reply.headers}
                status_line = f"HTTP/1.1 {reply.status} {_REASONS.get(reply.status, 'Status')}"
                out = "\r\n".join([status_line] + [f"{k}: {v}" for k, v in hdrs.items()])
                writer.write(out.encode("latin-1") + b"\r\n\r\n" + payload)
                await writer.drain()
                if headers.get("connection", "").lower() == "close":
                    return
        except (ConnectionError, asyncio.CancelledError):
            return
        finally:
            if not writer.transport.is_closing():
                writer.close()

    async def _serve(self) -> None:
        self._server = await asyncio.start_server(self._handle, self.host, self.port)
        self.port = self._server.sockets[0].getsockname()[1]
        self._ready.set()
        async with self._server:
            await self._server.serve_forever()

    def _run(self) -> None:
        assert self._loop is not None
        asyncio.set_event_loop(self._loop)
        try:
            self._loop.run_until_complete(self._serve())
        except asyncio.CancelledError:
            pass
        finally:
            self._loop.close()

    def start(self) -> "FakeTeacherServer":
        """Start listening; returns when the port is bound."""
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._run, name="fake-teacher", daemon=True)
        self._thread.start()
        if not self._ready.wait(10):
            raise RuntimeError("fake teacher server did not start")
        return self

    def stop(self) -> None:
        """Stop the server and its thread."""
        if self._loop is not None and self._server is not None:
            def _cancel() -> None:
                for task in asyncio.all_tasks(self._loop):
                    task.cancel()
            self._loop.call_soon_threadsafe(_cancel)
        if self._thread is not None:
            self._thread.join(5)

    def __enter__(self) -> "FakeTeacherServer":
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


def main(argv: list[str] | None = None) -> int:
    """Serve until interrupted: ``--port``, ``--delay`` [s] per reply."""
    ap = argparse.ArgumentParser(prog="python -m kidl_train.fake_teacher", description=__doc__)
    ap.add_argument("--port", type=int, default=8765)
    ap.add_argument("--delay", type=float, default=0.0, help="seconds before each reply")
    args = ap.parse_args(argv)
    srv = FakeTeacherServer(lambda i, b: FakeReply(delay_s=args.delay), port=args.port).start()
    print(srv.base_url, flush=True)
    try:
        threading.Event().wait()
    except KeyboardInterrupt:
        srv.stop()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
