"""The independent MCAP checker itself: it accepts a good log and rejects each kind of broken
one, so that a passing check of gvf's logs means something."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from google.protobuf import descriptor_pb2
from mcap.writer import CompressionType, Writer

from check_mcap import McapCheckError, check_mcap
from gvf_cli import CLI, ROOT


def file_set(descriptor) -> descriptor_pb2.FileDescriptorSet:
    """The FileDescriptorSet of a published file descriptor and its dependencies."""
    out, seen = descriptor_pb2.FileDescriptorSet(), set()

    def add(fd):
        if fd.name in seen:
            return
        seen.add(fd.name)
        for dep in fd.dependencies:
            add(dep)
        proto = out.file.add()
        fd.CopyToProto(proto)

    add(descriptor)
    return out


TF_SCHEMA = file_set(FrameTransform.DESCRIPTOR.file).SerializeToString()


def tf(t: int, **over) -> bytes:
    m = FrameTransform(parent_frame_id="world", child_frame_id="robot", **over)
    m.timestamp.FromNanoseconds(t)
    m.rotation.w = 1.0
    return m.SerializeToString()


def write(path: Path, msgs, compression=CompressionType.ZSTD, schema=TF_SCHEMA, enc="protobuf", senc="protobuf"):
    with open(path, "wb") as f:
        w = Writer(f, compression=compression, chunk_size=256)
        w.start()
        sid = w.register_schema("foxglove.FrameTransform", senc, schema)
        cid = w.register_channel("/tf", enc, sid)
        for t, data in msgs:
            w.add_message(cid, log_time=t, publish_time=t, data=data)
        w.finish()
    return path


def expect_fail(path: Path, needle: str):
    with pytest.raises(McapCheckError) as e:
        check_mcap(path)
    assert any(needle in p for p in e.value.problems), e.value.problems


@pytest.fixture(scope="module")
def gvf_log(tmp_path_factory) -> bytes:
    out = tmp_path_factory.mktemp("log") / "case2.mcap"
    p = subprocess.run(
        [CLI, "run", str(ROOT / "scenarios" / "paper-case2-moving-circle.toml"), "--output", str(out), "-q"],
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    return out.read_bytes()


def test_accepts_good_logs(tmp_path: Path, gvf_log: bytes):
    ok = write(tmp_path / "ok.mcap", [(t, tf(t)) for t in (0, 10, 20)])
    assert check_mcap(ok)["topics"] == {"/tf": 3}
    p = tmp_path / "gvf.mcap"
    p.write_bytes(gvf_log)
    s = check_mcap(p)
    assert s["topics"]["/tf"] > 0 and s["topics"]["/scene"] > 0 and s["topics"]["/trails"] > 0
    assert s["schemas"]["/vehicle/uav1/state"] == "sample.Sample"


@pytest.mark.parametrize("where", ["data", "summary"])
def test_rejects_flipped_bytes(tmp_path: Path, gvf_log: bytes, where: str):
    b = bytearray(gvf_log)
    b[len(b) // 3 if where == "data" else len(b) - 100] ^= 0x40
    p = tmp_path / "flip.mcap"
    p.write_bytes(bytes(b))
    with pytest.raises(McapCheckError):
        check_mcap(p)


def test_rejects_truncated(tmp_path: Path, gvf_log: bytes):
    p = tmp_path / "trunc.mcap"
    p.write_bytes(gvf_log[: len(gvf_log) // 2])
    with pytest.raises(McapCheckError):
        check_mcap(p)


def test_rejects_each_defect(tmp_path: Path):
    expect_fail(write(tmp_path / "order.mcap", [(t, tf(t)) for t in (0, 20, 10)]), "decreases")
    expect_fail(write(tmp_path / "ts.mcap", [(5, tf(6))]), "differs from log time")
    expect_fail(write(tmp_path / "lz4.mcap", [(0, tf(0))], compression=CompressionType.LZ4), "compression")
    expect_fail(write(tmp_path / "none.mcap", [(0, tf(0))], compression=CompressionType.NONE), "compression")
    expect_fail(write(tmp_path / "enc.mcap", [(0, tf(0))], enc="json"), "message encoding")
    expect_fail(write(tmp_path / "senc.mcap", [(0, tf(0))], senc="jsonschema"), "encoding")
    expect_fail(write(tmp_path / "bad.mcap", [(0, b"\xff\xff\xff")]), "does not decode")
    # Field 15 (varint 1) is not in foxglove.FrameTransform.
    expect_fail(write(tmp_path / "unknown.mcap", [(0, tf(0) + b"\x78\x01")]), "unknown to foxglove.FrameTransform")


def test_rejects_schema_that_differs_from_foxglove(tmp_path: Path):
    fds = descriptor_pb2.FileDescriptorSet.FromString(TF_SCHEMA)
    (mine,) = [f for f in fds.file if f.name == "foxglove/FrameTransform.proto"]
    mine.message_type[0].field[1].name = "parent"
    p = write(tmp_path / "schema.mcap", [(0, tf(0))], schema=fds.SerializeToString())
    expect_fail(p, "differs from the published one")
    expect_fail(write(tmp_path / "garbage.mcap", [(0, tf(0))], schema=b"\xff\x00"), "does not build")
