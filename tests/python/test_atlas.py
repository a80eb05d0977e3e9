"""vfbeam.atlas: atlases on Dask equal the library's batch calls to the last bit (1 and 2 local
workers, an external scheduler with two dask-worker processes), survive a killed worker and an
interrupted driver, and refuse bad input before writing anything.

Run with the built package on the path:
    PYTHONPATH=build/python /usr/bin/python3 -m pytest -q tests/python/test_atlas.py
"""

import json
import os
import pickle
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("distributed")
pytest.importorskip("zarr")
xr = pytest.importorskip("xarray")

import vfbeam  # noqa: E402
import vfbeam.atlas as atlas  # noqa: E402

ELEMENTS = 40
# A short run keeps the tests quick; the measures are those of a 0.25 s run.
VOICE = dict(duration=0.25, analysis=0.1)
GRID = "lca=0.3:0.9:3,ta=0:0.4:3,lung_pressure=600:1000:2"


def _reference(acts, pressures, measures=("shape", "voice"), **options):
    """The library's batch calls on the same points (several C++ threads, one call)."""
    out = {}
    if "shape" in measures:
        r = vfbeam.batch(acts, threads=2, elements=ELEMENTS, **{k: v for k, v in options.items() if k == "set"})
        out["gap_area_m2"] = r["gap_area"]
        out["max_gap_m"] = r["max_gap"]
        out["posterior_gap_m"] = r["posterior_gap"]
        out["contact_length_m"] = r["contact_length"]
        out["strain"] = r["strain"]
        out["theta_g"] = r["theta_g"]
        out["pattern_names"] = r["pattern"]
        out["shape_status_names"] = r["status"]
    if "voice" in measures:
        r = vfbeam.phonate_batch(acts, lung_pressure=pressures, threads=2, elements=ELEMENTS, **VOICE)
        for k, v in r.items():
            if k not in ("a_lca", "a_ia", "a_pca", "a_ct", "a_ta", "lung_pressure_pa", "status", "oscillates"):
                out[k] = v
        out["oscillates"] = r["oscillates"]
        out["voice_status_names"] = r["status"]
    return out


def _assert_equal_to_reference(ds, ref):
    codes = json.loads(ds.attrs["pattern_codes"])
    status = json.loads(ds.attrs["shape_status_codes"])
    vstatus = json.loads(ds.attrs["voice_status_codes"])
    for name, want in ref.items():
        if name == "pattern_names":
            got = ds["pattern"].values.ravel()
            assert list(got) == [codes.get(p, -1) for p in want]
        elif name == "shape_status_names":
            assert list(ds["shape_status"].values.ravel()) == [status[s] for s in want]
        elif name == "voice_status_names":
            assert list(ds["voice_status"].values.ravel()) == [vstatus[s] for s in want]
        elif name == "oscillates":
            assert list(ds["oscillates"].values.ravel()) == [int(b) for b in want]
        else:
            got = ds[name].values.ravel()
            # To the last bit, NaN where a measure does not exist.
            assert np.array_equal(got, np.asarray(want, dtype=float), equal_nan=True), name


@pytest.fixture(scope="module")
def reference():
    design = atlas.Design(GRID, tie="ia=lca", chunk=10**7)
    inputs, _ = design.inputs(0)
    acts = np.column_stack([inputs[m] for m in vfbeam.MUSCLES])
    return _reference(acts, inputs["lung_pressure"])


def _run(tmp_path, name, **kw):
    args = dict(grid=GRID, tie="ia=lca", measures="shape,voice", elements=ELEMENTS, chunk=4, progress=False, **VOICE)
    args.update(kw)
    return atlas.run(output=tmp_path / name, **args)


@pytest.mark.parametrize("workers", [1, 2])
def test_local_cluster_equals_batch_calls(tmp_path, reference, workers):
    ds = _run(tmp_path, f"w{workers}.zarr", workers=workers)
    assert ds.sizes["lca"] == 3 and ds.sizes["ta"] == 3 and ds.sizes["lung_pressure"] == 2
    assert "ia" not in ds.dims and np.array_equal(ds["ia"].values, ds["lca"].values)
    assert ds.attrs["tied"] == "ia=lca"
    assert ds.attrs["complete"] == 1 and ds.attrs["last_run_workers"] == workers
    assert ds.attrs["last_run_chunks_computed"] == ds.attrs["chunks"]
    assert int(ds["chunk_done"].sum()) == ds.attrs["chunks"]
    assert float(ds["pca"]) == 0.0 and float(ds["ct"]) == 0.0
    _assert_equal_to_reference(ds, reference)
    # The same store opened by xarray directly and by vfbeam.atlas.open.
    again = xr.open_zarr(tmp_path / f"w{workers}.zarr")
    assert np.array_equal(again["f0_hz"].values, ds["f0_hz"].values, equal_nan=True)
    assert atlas.open(tmp_path / f"w{workers}.zarr")["pattern"].dtype == np.int8
    assert ds["max_gap_m"].attrs["units"] == "m" and ds["f0_hz"].attrs["units"] == "Hz"


def test_sobol_sample_equals_batch_calls(tmp_path):
    ds = atlas.run(grid="lca=0:1,ta=0:1,ct=0.2", sample="sobol:8", seed=7, measures="shape", elements=ELEMENTS,
                   output=tmp_path / "s.zarr", workers=1, chunk=3, progress=False)
    assert list(ds.dims) == ["sample"] or set(ds.dims) == {"sample", "chunk"}
    assert ds.sizes["sample"] == 8
    lca, ta = ds["lca"].values, ds["ta"].values
    assert np.all((0 <= lca) & (lca <= 1)) and len(set(lca)) == 8
    # Scrambled Sobol points with this seed, from SciPy directly.
    from scipy.stats import qmc
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        u = qmc.Sobol(d=2, scramble=True, seed=7).random(8)
    assert np.array_equal(lca, u[:, 0]) and np.array_equal(ta, u[:, 1])
    acts = np.column_stack([lca, np.zeros(8), np.zeros(8), np.full(8, 0.2), ta])
    r = vfbeam.batch(acts, threads=2, elements=ELEMENTS)
    assert np.array_equal(ds["max_gap_m"].values, r["max_gap"], equal_nan=True)
    assert np.array_equal(ds["theta_g"].values, r["theta_g"], equal_nan=True)
    # Without a seed, one is drawn and recorded: a resumed sample draws the same points.
    unseeded = atlas.run(grid="lca=0:1,ta=0:1", sample="sobol:4", measures="shape", elements=ELEMENTS,
                         output=tmp_path / "u.zarr", workers=1, progress=False)
    seed = json.loads(unseeded.attrs["vfbeam_atlas"])["design"]["seed"]
    assert isinstance(seed, int) and unseeded.attrs["sample"] == f"sobol:4 seed {seed}"
    resumed = atlas.run(grid="lca=0:1,ta=0:1", sample="sobol:4", measures="shape", elements=ELEMENTS,
                        output=tmp_path / "u.zarr", workers=1, progress=False, resume=True)
    assert resumed.attrs["last_run_chunks_computed"] == 0
    assert np.array_equal(resumed["lca"].values, unseeded["lca"].values)


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _dask_command(name):
    path = shutil.which(name)
    if path is None:
        pytest.skip(f"{name} is not installed (Debian's python3-distributed)")
    return [path]


@pytest.fixture
def external_cluster():
    """A dask-scheduler and two dask-worker processes (one thread each) on 127.0.0.1, started
    and stopped here."""
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = dict(os.environ)
    procs = [subprocess.Popen(_dask_command("dask-scheduler") + ["--host", "127.0.0.1", "--port", str(port),
                                                                   "--dashboard-address", ":0"],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        from distributed import Client
        deadline = time.monotonic() + 60
        while True:
            try:
                with socket.create_connection(("127.0.0.1", port), timeout=1):
                    break
            except OSError:
                if time.monotonic() > deadline:
                    raise RuntimeError("dask-scheduler did not start")
                time.sleep(0.2)
        for _ in range(2):
            procs.append(subprocess.Popen(_dask_command("dask-worker") + [address, "--nthreads", "1", "--nworkers", "1",
                                                                           "--host", "127.0.0.1"],
                                          env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                          start_new_session=True))
        with Client(address, timeout="30s") as c:
            c.wait_for_workers(2, timeout=60)
        yield address, procs
    finally:
        for p in procs[::-1]:
            try:
                os.killpg(p.pid, signal.SIGTERM) if p is not procs[0] else p.terminate()
            except (ProcessLookupError, PermissionError):
                pass
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def test_external_scheduler_equals_batch_calls_and_survives_a_killed_worker(tmp_path, reference, external_cluster):
    address, procs = external_cluster
    ds = _run(tmp_path, "ext.zarr", scheduler=address)
    assert ds.attrs["last_run_workers"] == 2
    _assert_equal_to_reference(ds, reference)

    # Again, killing one worker process (SIGKILL, after the first finished chunk): its nanny
    # starts a new one, the scheduler recomputes the lost chunks, the atlas is the same.
    from distributed import Client
    with Client(address, timeout="30s") as c:
        before = set(c.run(os.getpid).values())
    assert len(before) == 2
    killed = []

    def kill_once(done, total):
        if not killed:
            victim = min(before)
            os.kill(victim, signal.SIGKILL)
            killed.append(victim)

    ds2 = _run(tmp_path, "ext-killed.zarr", scheduler=address, chunk=1, progress=kill_once)
    assert killed
    assert ds2.attrs["complete"] == 1
    _assert_equal_to_reference(ds2, reference)
    with Client(address, timeout="30s") as c:
        c.wait_for_workers(2, timeout=60)
        after = set(c.run(os.getpid).values())
    assert killed[0] not in after and len(after) == 2  # the killed worker was replaced


def _cli(*args, **kw):
    env = dict(os.environ)
    return subprocess.run([sys.executable, "-m", "vfbeam.atlas", *args], env=env, capture_output=True, text=True,
                          timeout=kw.get("timeout", 300))


def test_an_interrupted_driver_resumes_computing_only_unmarked_chunks(tmp_path, reference):
    out = tmp_path / "int.zarr"
    args = ["--grid", GRID, "--tie", "ia=lca", "--elements", str(ELEMENTS), "--duration", "0.25", "--analysis", "0.1",
            "--chunk", "1", "--workers", "1", "-o", str(out)]
    p = subprocess.Popen([sys.executable, "-m", "vfbeam.atlas", *args], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    import zarr
    deadline = time.monotonic() + 120
    done = 0
    while time.monotonic() < deadline:
        if (out / "chunk_done").exists():
            try:
                done = int(np.sum(zarr.open_group(str(out), mode="r")["chunk_done"][...]))
            except Exception:
                done = 0
            if done >= 3:
                break
        time.sleep(0.05)
    assert done >= 3, "the atlas did not start"
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    assert "--resume" in err
    marked = int(np.sum(zarr.open_group(str(out), mode="r")["chunk_done"][...]))
    total = 18
    assert 3 <= marked < total
    # Without --resume an existing atlas is refused and left alone.
    r = _cli(*args)
    assert r.returncode == 2 and "--output" in r.stderr and "resume" in r.stderr
    # Resumed with other settings: refused, naming the difference.
    other = [a if a != "0.25" else "0.3" for a in args]
    r = _cli(*other, "--resume")
    assert r.returncode == 2 and "duration" in r.stderr, r.stderr
    r = _cli(*args, "--resume")
    assert r.returncode == 0, r.stderr
    summary = json.loads(r.stdout)
    assert summary["chunks"] == total
    assert summary["chunks_computed"] == total - marked
    assert summary["chunks_already_done"] == marked
    _assert_equal_to_reference(atlas.open(out), reference)


def test_bad_input_is_an_error_naming_the_option_and_writes_nothing(tmp_path):
    out = tmp_path / "bad.zarr"
    base = ["--measures", "shape", "--elements", str(ELEMENTS), "-o", str(out), "--workers", "1"]
    r = _cli("--grid", "lca=0:1:3,foo=0:1:2", *base)
    assert r.returncode == 2 and "--grid" in r.stderr and "foo" in r.stderr
    r = _cli("--grid", "lca=0:1:0", *base)
    assert r.returncode == 2 and "--grid" in r.stderr and "empty range" in r.stderr
    r = _cli("--grid", "lca=1:0:3", *base)
    assert r.returncode == 2 and "empty range" in r.stderr
    r = _cli("--grid", "LCA = 0:1:3", "--tie", "ia=xyz", *base)
    assert r.returncode == 2 and "--tie" in r.stderr and "xyz" in r.stderr
    r = _cli("--grid", "lca=0:1:3", "--elements", "5", "--measures", "voice", "-o", str(out), "--workers", "1")
    assert r.returncode == 2 and "--elements" in r.stderr, r.stderr
    assert not out.exists()
    # A scheduler that does not answer within the timeout.
    port = _free_port()
    t0 = time.monotonic()
    r = _cli("--grid", "lca=0:1:3", "--measures", "shape", "-o", str(out), "--scheduler", f"tcp://127.0.0.1:{port}",
             "--timeout", "1")
    assert r.returncode == 2 and "--scheduler" in r.stderr and "within 1 s" in r.stderr, r.stderr
    assert time.monotonic() - t0 < 60
    assert not out.exists()
    # A path that exists and is not an atlas is never touched, with or without --resume.
    other = tmp_path / "notes"
    other.mkdir()
    (other / "keep.txt").write_text("mine")
    for extra in ([], ["--resume"]):
        r = _cli("--grid", "lca=0:1:3", "--measures", "shape", "-o", str(other), "--workers", "1", *extra)
        assert r.returncode == 2 and "--output" in r.stderr and "not an atlas" in r.stderr, r.stderr
    assert [p.name for p in other.iterdir()] == ["keep.txt"] and (other / "keep.txt").read_text() == "mine"
    assert not list(tmp_path.glob(".*creating*"))


def test_library_errors_name_fields_and_unknown_options_are_type_errors(tmp_path):
    with pytest.raises(vfbeam.InvalidInputError) as e:
        atlas.run(grid="lca=0:2:3", output=tmp_path / "x.zarr", progress=False)
    assert e.value.argument == "grid" and "[0, 1]" in str(e.value)
    with pytest.raises(vfbeam.InvalidInputError) as e:
        atlas.run(grid="lca=0:1:3", measures="sound", output=tmp_path / "x.zarr", progress=False)
    assert e.value.argument == "measures"
    with pytest.raises(TypeError):
        atlas.run(grid="lca=0:1:3", output=tmp_path / "x.zarr", colour="red")
    with pytest.raises(vfbeam.InvalidInputError) as e:
        atlas.run(grid="lca=0:1:3", measures="shape", duration=0.3, output=tmp_path / "x.zarr", progress=False)
    assert "duration" in str(e.value)
    assert not (tmp_path / "x.zarr").exists()


def test_a_model_object_pickles_and_drives_an_atlas(tmp_path):
    m = vfbeam.Model(elements=ELEMENTS)
    m2 = pickle.loads(pickle.dumps(m))
    a = m.shape(lca=0.6, ia=0.6, ta=0.1)
    b = m2.shape(lca=0.6, ia=0.6, ta=0.1)
    assert a.beam.max_gap == b.beam.max_gap and m2.options == m.options
    ds = atlas.run(grid="lca=0.2:0.8:3,ta=0.1", tie="ia=lca", measures="shape", model=m, output=tmp_path / "m.zarr",
                   workers=1, progress=False)
    r = m.batch(np.column_stack([[0.2, 0.5, 0.8], [0.2, 0.5, 0.8], [0] * 3, [0] * 3, [0.1] * 3]))
    assert np.array_equal(ds["max_gap_m"].values, r["max_gap"], equal_nan=True)


def test_slice_plots_a_measure_and_the_pattern_with_boundaries(tmp_path):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ds = atlas.run(grid="lca=0.2:1:5,ta=0:1:5", tie="ia=lca", measures="shape", elements=ELEMENTS,
                   output=tmp_path / "p.zarr", workers=1, progress=False)
    ax = atlas.plot.slice(ds, x="lca", y="ta", measure="pattern", resolution=0.05)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert set(labels) <= {"complete", "hourglass", "bowed", "posterior-opening", "open", "no shape"} and labels
    assert len(ax.lines) >= 1  # a traced boundary
    assert "a_lca = a_ia" in ax.get_xlabel()
    ax2 = atlas.plot.slice(ds, x="lca", y="ta", measure="max_gap_m", boundaries=False)
    assert ax2.collections
    with pytest.raises(vfbeam.InvalidInputError):
        atlas.plot.slice(ds, x="lca", y="ct", measure="pattern")
    plt.close("all")


def test_the_voice_atlas_example_writes_its_store_and_figure(tmp_path):
    example = Path(__file__).resolve().parents[2] / "examples" / "voice_atlas.py"
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(example), str(tmp_path / "va"), "--levels", "3", "--elements",
                        str(ELEMENTS), "--workers", "1", "--resolution", "0.05"], env=env, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    store, figure = r.stdout.split()
    assert Path(figure).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    ds = atlas.open(store)
    assert ds.sizes["lca"] == 3 and ds.sizes["ta"] == 3
    for k in ("f0_hz", "spl_db", "flow_mean_m3s", "pattern"):
        assert k in ds
