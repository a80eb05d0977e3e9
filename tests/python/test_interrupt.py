"""Ctrl-C (SIGINT) stops a long sweep, batch or fit as KeyboardInterrupt; the fit keeps what it had."""
import os
import subprocess
import sys
import textwrap

import pytest

SCRIPT = textwrap.dedent("""
    import os, signal, sys, threading, time
    import numpy as np
    import vfbeam
    kind = sys.argv[1]
    sent = []
    def interrupt():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)
    threading.Timer(0.5, interrupt).start()
    t0 = time.monotonic()
    try:
        if kind == "batch":
            rng = np.random.default_rng(1)
            vfbeam.batch(rng.uniform(0, 1, (200000, 5)), threads=2, elements=200)
        elif kind == "fit":
            x1 = np.linspace(0.0, 0.012, 25)
            try:
                vfbeam.fit(x1, 4e-4 * x1 / 0.012, starts=10000, threads=2, elements=30)
            except vfbeam.FitInterrupted as e:
                r = e.result
                print("fit-interrupted", r.status, len(r.solutions), r.evaluations_after_stop)
                raise
        else:
            vfbeam.sweep(start={"ta": 0}, end={"lca": 1, "ia": 1, "ta": 1}, max_step=1e-5, elements=1000)
        print("finished", time.monotonic() - t0)
    except KeyboardInterrupt:
        print("interrupted", time.monotonic() - sent[0])
""")


@pytest.mark.parametrize("kind", ["batch", "sweep"])
def test_ctrl_c_stops_a_sweep_or_batch(kind):
    # Either would run for minutes: a KeyboardInterrupt raised is the stop. (How soon, in
    # solves, is the library's to count: tests/apps/interrupt_test.cpp and the fit below.)
    p = subprocess.run([sys.executable, "-c", SCRIPT, kind], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert p.stdout.split()[0] == "interrupted", p.stdout


def test_ctrl_c_stops_a_fit_at_the_next_solve_with_what_it_has():
    # vfbeam.FitInterrupted (a KeyboardInterrupt) carries the result: the minima found so far,
    # and the point solves made after the signal were only those running (one per thread) and
    # one per minimum reported, to describe it. Counted in solves, not seconds.
    p = subprocess.run([sys.executable, "-c", SCRIPT, "fit"], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    lines = p.stdout.split("\n")
    word, status, solutions, after = lines[0].split()
    assert word == "fit-interrupted" and status == "interrupted", p.stdout
    assert lines[1].split()[0] == "interrupted", p.stdout
    assert int(after) <= int(solutions) + 2
