"""`gvf-cli run --live`: a Foxglove WebSocket client (subprotocol ``foxglove.sdk.v1``, the SDK 0.30 name of ``foxglove.websocket.v1``; it refuses the old name) on
127.0.0.1 subscribes to every channel and decodes messages of each; the log recorded meanwhile
is the same bytes as without ``--live``."""

from __future__ import annotations

import asyncio
import base64
import json
import os
import socket
import struct
import subprocess
import time
from pathlib import Path

import pytest

websockets = pytest.importorskip("websockets")
from mcap.records import Schema  # noqa: E402
from mcap_protobuf.decoder import DecoderFactory  # noqa: E402

from check_mcap import _published_class  # noqa: E402
from gvf_cli import CASE2, CLI, shortened  # noqa: E402

TOPICS = {"/tf", "/scene", "/trails", "/vehicle/uav1/state"}
#: Wall-clock bound of the whole exchange, s.
BOUND_S = 60


def decoder(channel: dict):
    """How to decode a channel's messages: Foxglove's published class, else its advertised
    FileDescriptorSet."""
    assert channel["encoding"] == "protobuf" and channel["schemaEncoding"] == "protobuf", channel
    published = _published_class(channel["schemaName"]) if channel["schemaName"].startswith("foxglove.") else None
    if published is not None:
        return published.FromString
    schema = Schema(id=channel["id"], name=channel["schemaName"], encoding="protobuf", data=base64.b64decode(channel["schema"]))
    return DecoderFactory().decoder_for("protobuf", schema)


async def watch(port: int) -> tuple[dict, list[int]]:
    """Subscribes to every advertised channel; returns the first decoded message of each topic
    (with its timestamp) and the server times announced meanwhile."""
    first: dict = {}
    times: list[int] = []
    async with websockets.connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"]) as ws:
        assert ws.subprotocol == "foxglove.sdk.v1"
        subscriptions: dict = {}
        while set(first) != TOPICS:
            frame = await ws.recv()
            if isinstance(frame, str):
                msg = json.loads(frame)
                if msg["op"] == "advertise":
                    new = [c for c in msg["channels"] if c["topic"] in TOPICS]
                    subs = []
                    for c in new:
                        sub_id = len(subscriptions) + 1
                        subscriptions[sub_id] = (c["topic"], decoder(c))
                        subs.append({"id": sub_id, "channelId": c["id"]})
                    await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
            elif frame[0] == 0x01:  # messageData: subscription id u32, timestamp u64, payload
                sub_id, ts = struct.unpack_from("<IQ", frame, 1)
                topic, decode = subscriptions[sub_id]
                first.setdefault(topic, (ts, decode(frame[13:])))
            elif frame[0] == 0x02:  # time: timestamp u64
                times.append(struct.unpack_from("<Q", frame, 1)[0])
    return first, times


def test_live_view_serves_every_channel_and_logs_the_same_bytes(tmp_path: Path):
    scenario = tmp_path / "short.toml"
    scenario.write_text(shortened(CASE2, 30.0))
    live_log, plain_log = tmp_path / "live.mcap", tmp_path / "plain.mcap"

    async def main():
        proc = await asyncio.create_subprocess_exec(
            CLI, "run", str(scenario), "-o", str(live_log), "-q", "--live", "--port", "0", "--speed", "20",
            stderr=asyncio.subprocess.PIPE,
        )
        try:
            line = (await asyncio.wait_for(proc.stderr.readline(), BOUND_S)).decode()
            assert line.startswith("live: ws://127.0.0.1:"), line
            port = int(line.split()[1].rsplit(":", 1)[1])
            seen = await asyncio.wait_for(watch(port), BOUND_S)
            rest = await asyncio.wait_for(proc.stderr.read(), BOUND_S)
            code = await asyncio.wait_for(proc.wait(), BOUND_S)
            return seen, code, rest.decode()
        finally:
            if proc.returncode is None:
                proc.kill()
                await proc.wait()

    (first, times), code, stderr = asyncio.run(main())
    assert code == 0, stderr
    assert set(first) == TOPICS
    ts, state = first["/vehicle/uav1/state"]
    assert ts == round(state.t * 1e9) and 0 <= state.t <= 30.0
    assert [o.name for o in state.obstacles] == ["O1", "O2"]
    _, scene = first["/scene"]
    assert {e.id for e in scene.entities} == {"path", "obstacle/O1", "obstacle/O2", "vehicle/uav1"}
    _, tf = first["/tf"]
    assert {t.child_frame_id for t in tf.transforms} == {"target", "obstacle/O1", "obstacle/O2", "uav1"}
    _, trails = first["/trails"]
    assert [e.id for e in trails.entities] == ["trail/uav1"]
    assert times and times == sorted(times) and max(times) <= 30 * 10**9

    p = subprocess.run([CLI, "run", str(scenario), "-o", str(plain_log), "-q"], capture_output=True, text=True, timeout=BOUND_S)
    assert p.returncode == 0, p.stderr
    assert live_log.read_bytes() == plain_log.read_bytes()


def test_python_stepper_serves_its_samples_as_it_steps():
    """`gvf.Simulator(..., live=0)`: the same channels, each sample sent as it is stepped."""
    import gvf

    sim = gvf.Simulator(gvf.Scenario.from_toml(shortened(CASE2, 20.0)), live=0)
    port = sim.live_port
    assert isinstance(port, int) and port > 0

    def fly():
        assert sim.wait_for_viewer(BOUND_S)
        while not sim.done:
            sim.step()

    async def main():
        flying = asyncio.ensure_future(asyncio.to_thread(fly))
        seen = await asyncio.wait_for(watch(port), BOUND_S)
        await asyncio.wait_for(flying, BOUND_S)
        return seen

    first, times = asyncio.run(main())
    assert set(first) == TOPICS
    signals = sim.result().vehicles[0].signals
    ts, state = first["/vehicle/uav1/state"]
    k = int(round(state.t * 10))  # 10 Hz samples
    assert ts == round(state.t * 1e9) and (state.x, state.y, state.w_p) == (signals["x"][k], signals["y"][k], signals["w_p"][k])
    _, scene = first["/scene"]
    assert {e.id for e in scene.entities} == {"path", "obstacle/O1", "obstacle/O2", "vehicle/uav1"}
    assert times and times == sorted(times) and max(times) <= 20 * 10**9
    with pytest.raises(ValueError, match="live"):
        gvf.Simulator(sim.result().scenario, live=70000)
    with pytest.raises(ValueError, match="live"):
        gvf.Simulator(sim.result().scenario).wait_for_viewer(0)


def test_live_options_are_checked():
    for args, needle in [
        (["--live", "--speed=-1"], "--speed"),
        (["--live", "--speed", "nan"], "--speed"),
        (["--port", "9000"], "--live"),
    ]:
        p = subprocess.run([CLI, "run", str(CASE2), "-o", "/dev/null", *args], capture_output=True, text=True, timeout=BOUND_S)
        assert p.returncode == 2 and needle in p.stderr, (args, p.returncode, p.stderr)


def _frame(sock: socket.socket, buffer: bytearray) -> tuple[int, bytes]:
    """Reads one unmasked server frame: ``(opcode, payload)``."""

    def need(n: int) -> bytes:
        while len(buffer) < n:
            chunk = sock.recv(65536)
            if not chunk:
                raise ConnectionError("closed")
            buffer.extend(chunk)
        out = bytes(buffer[:n])
        del buffer[:n]
        return out

    head = need(2)
    n = head[1] & 0x7F
    if n == 126:
        n = struct.unpack(">H", need(2))[0]
    elif n == 127:
        n = struct.unpack(">Q", need(8))[0]
    return head[0] & 0x0F, need(n)


def _text(payload: bytes) -> bytes:
    """A masked client text frame (RFC 6455 5.3)."""
    mask = os.urandom(4)
    n = len(payload)
    head = bytes([0x81]) + (bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + struct.pack(">H", n))
    return head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(payload))


def subscribe_raw(port: int) -> socket.socket:
    """A WebSocket client on a plain socket with a small receive buffer: it reads until the
    channels are advertised, subscribes to every one, and returns the socket (never read
    again by a stalled client)."""
    sock = socket.socket()
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    sock.settimeout(BOUND_S)
    sock.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    sock.sendall(
        (
            f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
            f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.sdk.v1\r\n\r\n"
        ).encode()
    )
    buffer = bytearray()
    while b"\r\n\r\n" not in buffer:
        buffer.extend(sock.recv(4096))
    status, _, rest = bytes(buffer).partition(b"\r\n\r\n")
    assert status.startswith(b"HTTP/1.1 101"), status
    buffer = bytearray(rest)
    while True:
        opcode, payload = _frame(sock, buffer)
        if opcode == 1 and json.loads(payload)["op"] == "advertise":
            channels = json.loads(payload)["channels"]
            break
    subs = [{"id": i + 1, "channelId": c["id"]} for i, c in enumerate(channels)]
    sock.sendall(_text(json.dumps({"op": "subscribe", "subscriptions": subs}).encode()))
    return sock


@pytest.mark.parametrize("client", ["reading", "stalled"])
def test_a_client_never_holds_the_run_nor_changes_its_log(tmp_path: Path, client: str):
    """A log far larger than the socket buffers (case 2, 450 s, as fast as possible): with a
    client that reads everything and one that subscribes and then never reads, the process ends
    and its log is the same bytes as without ``--live``."""
    live_log, plain_log = tmp_path / "live.mcap", tmp_path / "plain.mcap"
    proc = subprocess.Popen(
        [CLI, "run", str(CASE2), "-o", str(live_log), "-q", "--live", "--port", "0", "--speed", "0"],
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        line = proc.stderr.readline()
        assert line.startswith("live: ws://127.0.0.1:"), line
        sock = subscribe_raw(int(line.split()[1].rsplit(":", 1)[1]))
        subscribed = time.monotonic()
        received = 0
        if client == "reading":
            try:
                while chunk := sock.recv(1 << 20):
                    received += len(chunk)
            except (ConnectionError, socket.timeout):
                pass
        _, err = proc.communicate(timeout=BOUND_S)
        ended = time.monotonic() - subscribed
        sock.close()
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 0, err
    print(f"{client} client: the process ended {ended:.2f} s after subscribing ({received} bytes read)")
    p = subprocess.run([CLI, "run", str(CASE2), "-o", str(plain_log), "-q"], capture_output=True, text=True, timeout=BOUND_S)
    assert p.returncode == 0, p.stderr
    assert plain_log.stat().st_size > 1 << 20, "the log is larger than any socket buffer"
    assert live_log.read_bytes() == plain_log.read_bytes()
