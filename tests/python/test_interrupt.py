"""Ctrl-C (SIGINT) stops a long sweep or batch within a second, and a fit, as KeyboardInterrupt."""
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
            x1 = np.linspace(0.0, 0.016, 25)
            vfbeam.fit(x1, 4e-4 * x1 / 0.016, starts=10000, threads=2, elements=30)
        else:
            vfbeam.sweep(start={"ta": 0}, end={"lca": 1, "ia": 1, "ta": 1}, max_step=1e-5, elements=1000)
        print("finished", time.monotonic() - t0)
    except KeyboardInterrupt:
        print("interrupted", time.monotonic() - sent[0])
""")


@pytest.mark.parametrize("kind", ["batch", "sweep"])
def test_ctrl_c_stops_within_a_second(kind):
    p = subprocess.run([sys.executable, "-c", SCRIPT, kind], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    word, seconds = p.stdout.split()
    assert word == "interrupted", p.stdout
    assert float(seconds) < 1.0


def test_ctrl_c_stops_a_fit():
    # The library checks the stop between starts and then still describes the minima found so
    # far (their profile-likelihood intervals): a fit stops within a few seconds, not one.
    p = subprocess.run([sys.executable, "-c", SCRIPT, "fit"], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    word, seconds = p.stdout.split()
    assert word == "interrupted", p.stdout
    assert float(seconds) < 10.0
