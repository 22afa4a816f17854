"""C and Python on the same recording: every field of the result is
bit-identical (the meson test 'bindings C = Python = Rust' adds Rust)."""
from __future__ import annotations

import bindlib


def test_c_and_python_bit_identical(tmp_path, replay_exe):
    path = str(tmp_path / "stream.f32")
    bindlib.make_stream(path)
    c = bindlib.run([replay_exe, path, "--chunk", "1000"] + bindlib.schedule_args(bindlib.SCHEDULE))
    py = bindlib.replay_python(path)
    py_chunked = bindlib.replay_python(path, chunk=4093)
    assert c == py == py_chunked
    fields = dict(line.split(" ", 1) for line in c)
    assert fields["positions"] == "3" and fields["rejected"] == "%d" % len(bindlib.NAN_AT)
    assert fields["state"] in ("1", "2")


def test_c_and_python_center_method(tmp_path, replay_exe):
    path = str(tmp_path / "stream.f32")
    bindlib.make_stream(path, length=900_000, schedule=((450_000, 1.0),), nan_at=(7,))
    sched = ((450_000, 1.0),)
    c = bindlib.run([replay_exe, path, "--method", "center", "--chunk", "333"]
                    + bindlib.schedule_args(sched))
    assert c == bindlib.replay_python(path, schedule=sched, method="center")
