"""Ctrl-C (SIGINT) stops a long sweep or batch within a second, as KeyboardInterrupt."""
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
