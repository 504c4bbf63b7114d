"""Jobs in forked children (gimbalsym.runner.forked): order, errors, no survivors."""

from __future__ import annotations

import multiprocessing as mp
import os
import signal
import threading
import time

import pytest

from gimbalsym.files import atomic_write
from gimbalsym.runner.forked import run_forked


def test_results_come_back_in_order_from_other_processes():
    parent = os.getpid()
    data = list(range(5))  # seen by the children without pickling

    got = run_forked([lambda i=i: (data[i] ** 2, os.getpid()) for i in range(5)])
    assert [v for v, _ in got] == [0, 1, 4, 9, 16]
    pids = {p for _, p in got}
    assert parent not in pids and len(pids) == 5
    assert mp.active_children() == []


def test_first_error_in_order_is_raised_after_all_children_ended(tmp_path):
    def fail(name):
        def job():
            raise OSError(f"disk full writing {name}")
        return job

    def slow_ok():
        (tmp_path / "done").write_text("x")
        return 1

    with pytest.raises(OSError, match="disk full writing first"):
        run_forked([slow_ok, fail("first"), fail("second")])
    assert (tmp_path / "done").read_text() == "x"
    assert mp.active_children() == []


def test_a_child_that_dies_without_answer_is_an_error():
    with pytest.raises(ChildProcessError, match="exit code 3"):
        run_forked([lambda: 1, lambda: os._exit(3)])
    assert mp.active_children() == []


def test_one_job_runs_here():
    assert run_forked([os.getpid]) == [os.getpid()]


def test_ctrl_c_in_the_parent_stops_the_children_and_leaves_no_file(tmp_path):
    def slow_write(p):
        p.write_bytes(b"half")
        time.sleep(30)  # interrupted here: the half-written temporary must go
        p.write_bytes(b"whole")

    jobs = [lambda n=n: atomic_write(tmp_path / f"f{n}.png", slow_write) for n in range(2)]
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    t0 = time.monotonic()
    try:
        with pytest.raises(KeyboardInterrupt):
            run_forked(jobs)
    finally:
        timer.cancel()
    assert time.monotonic() - t0 < 10.0
    assert mp.active_children() == []
    assert sorted(tmp_path.iterdir()) == []
