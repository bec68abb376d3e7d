"""The vehicle run's compiled host (vehicle_host/, target/release/wrw_vehicle) against the Python
co-simulation it compiles (`cosim.CoSimulation` with the `rk4` integrator): the same car, coupling,
track and FMUs, so the recorded rows must agree to rounding, or to the FMU's load tolerance where a
rounding difference flips a solve's acceptance (measured: ≤ 1e-7 relative on straight track over
100 m, 1.2e-6 in one wheelset's F_z; 5e-6 on the curve, where numpy's and Rust's cos and the order
of a few sums differ); and the curved track's quasi-static balance: in the full curve the rails carry the car's
uncompensated lateral force, Σ F_y = M a_nc (measured within 0.7 %)."""

import numpy as np
import pytest

from wheelrailwear import compiled, cosim, line
from wheelrailwear import irregularity as irr
from wheelrailwear.vehicle import N_WS, VehicleModel, VehicleParams

pytestmark = pytest.mark.skipif(not cosim.fmu_available(), reason="needs target/fmu/WheelRailWear.fmu")


def _track(dist, cfg, params, irregular=True):
    ramp_start = cfg.x_start + float(VehicleModel(params).ws_x.max()) + 1.0
    if irregular:
        return irr.generate_german(cfg.x_start + dist + 15.0, seed=1, ramp=20.0, ramp_start=ramp_start)
    x = np.arange(0.0, cfg.x_start + dist + 15.0, 0.05)
    return irr.TrackIrregularity(x, np.zeros((len(x), 4)), source="perfect track")


def _both(track, cfg, params):
    pars = cosim.default_fmu_parameters("curved")
    host, _ = compiled.run_compiled(track, cfg, pars, params=params, log=lambda m: None)
    units, _, clean = cosim.make_contacts("fmu", cosim.DEFAULT_FMU, pars, lambda m: None)
    try:
        py = cosim.CoSimulation(units, track, cfg, params, log=lambda m: None).run()
    finally:
        clean()
    return host, py


def _max_rel(a, b):
    n = min(len(a.data), len(b.data))
    assert abs(len(a.data) - len(b.data)) == 0
    scale = np.maximum(np.abs(a.data[:n]).max(axis=0), 1e-12)
    rel = np.abs(a.data[:n] - b.data[:n]).max(axis=0) / scale
    k = int(np.argmax(rel))
    return rel[k], a.columns[k]


def test_the_compiled_host_is_the_python_cosimulation_on_straight_track():
    params = VehicleParams()
    cfg = cosim.RunConfig(distance=100.0, step=1e-3, integrator="rk4", record_every=1)
    host, py = _both(_track(100.0, cfg, params), cfg, params)
    assert host.columns == py.columns
    # rounding (the matrix products' order: numpy's BLAS against plain sums), and where a rounding
    # difference of the inputs flips whether an FMU's load solve accepts its pose at the first
    # geometry or after a second (the warm start that follows the lateral input), the solve's
    # tolerance: F_z within 2e-6 of the load (loadTolerance); measured 1.2e-6 in F_z at 71 of 1200
    # rows of one wheelset, ≤ 1e-7 in every other column, 4e-8 in the wear
    fz = [k for k, c in enumerate(host.columns) if ".Fz." in c]
    rest = [k for k in range(len(host.columns)) if k not in fz]
    n = len(py.data)
    assert len(host.data) == n
    scale = np.maximum(np.abs(host.data).max(axis=0), 1e-12)
    rel = np.abs(host.data - py.data).max(axis=0) / scale
    k = fz[int(np.argmax(rel[fz]))]
    assert rel[k] < 2e-6, f"{host.columns[k]}: {rel[k]}"
    k = rest[int(np.argmax(rel[rest]))]
    assert rel[k] < 1e-6, f"{host.columns[k]}: {rel[k]}"
    dw = np.abs(host.info["wear_depth"] - py.info["wear_depth"]).max() / np.abs(py.info["wear_depth"]).max()
    assert dw < 1e-6, dw


def test_the_compiled_host_is_the_python_cosimulation_on_a_curve_and_balances_it():
    params = VehicleParams()
    dist, radius = 500.0, 7000.0
    cfg = cosim.RunConfig(distance=dist, step=1e-3, integrator="rk4", record_every=1)
    track = _track(dist, cfg, params, irregular=False)
    track.curve = line.curve_case(radius, +1, start=cfg.x_start + 40.0)
    host, py = _both(track, cfg, params)
    rel, col = _max_rel(host, py)
    assert rel < 1e-4, f"{col}: {rel}"
    t = host.col("t")
    w = t * cfg.speed > dist - 100.0
    fy = sum(host.col(f"ws{j}.Fy.{s}")[w].mean() for j in range(1, N_WS + 1) for s in ("left", "right"))
    mass = 8 * params.static_wheel_load / 9.81
    want = mass * line.design(radius)["lateral_acceleration"]
    # the car still settles a little in the last 100 m: 2 %
    assert abs(fy / want - 1.0) < 0.02, (fy, want)
    # the wheelsets run toward the outer (right) rail and load it
    for j in range(1, N_WS + 1):
        assert host.col(f"ws{j}.yrel")[w].mean() < -1e-3
        assert host.col(f"ws{j}.load.right")[w].mean() > host.col(f"ws{j}.load.left")[w].mean()


def test_the_compiled_host_ends_with_the_process_that_started_it(tmp_path):
    """A campaign's worker killed in the middle of a case takes its host with it (the host arms
    Linux's parent-death signal): the host of a 3 km run, whose parent is killed with SIGKILL as
    soon as the host is running, is gone within 5 s, not at the end of its run (≈ 30 s)."""
    import os
    import signal
    import subprocess
    import sys
    import time

    script = tmp_path / "parent.py"
    script.write_text(
        "from wheelrailwear import compiled, cosim\n"
        "from wheelrailwear import irregularity as irr\n"
        "cfg = cosim.RunConfig(distance=3000.0, step=1e-3, integrator='rk4', record_every=100)\n"
        "track = irr.generate_german(cfg.x_start + 3020.0, seed=1, ramp=20.0, ramp_start=cfg.x_start + 20.0)\n"
        "compiled.run_compiled(track, cfg, cosim.default_fmu_parameters('curved'), log=lambda m: None)\n")
    parent = subprocess.Popen([sys.executable, str(script)])
    host = None

    def children():
        for p in os.listdir("/proc"):
            try:
                stat = open(f"/proc/{p}/stat").read()
            except (OSError, ValueError):
                continue
            name, rest = stat[stat.index("(") + 1:stat.rindex(")")], stat[stat.rindex(")") + 2:].split()
            if int(rest[1]) == parent.pid and name == "wrw_vehicle":
                yield int(p)

    try:
        deadline = time.monotonic() + 120.0
        while host is None and time.monotonic() < deadline and parent.poll() is None:
            host = next(children(), None)
            time.sleep(0.05)
        assert host is not None, "the parent never started the compiled host"
        time.sleep(0.5)
        assert os.path.exists(f"/proc/{host}"), "the host ended before its parent was killed"
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        deadline = time.monotonic() + 5.0
        while os.path.exists(f"/proc/{host}") and time.monotonic() < deadline:
            time.sleep(0.05)
        # a zombie reaped by init also counts as gone; read its state when it is still listed
        gone = not os.path.exists(f"/proc/{host}") or open(f"/proc/{host}/stat").read().split(")")[1].split()[0] == "Z"
        assert gone, "the compiled host outlived its parent by more than 5 s"
    finally:
        if parent.poll() is None:
            parent.kill()
        if host is not None and os.path.exists(f"/proc/{host}"):
            os.kill(host, signal.SIGKILL)


def test_an_fmu_is_read_and_extracted_once_per_file_version(tmp_path):
    """`compiled.extracted_fmu` reads the model description and unzips the FMU once per file
    version (path, time, size) and process; a changed file, or a folder that has lost its library,
    is extracted again; and a run's SPEC.json names the library of that one extraction."""
    import os
    import shutil

    fmu = tmp_path / "copy.fmu"
    shutil.copy(cosim.DEFAULT_FMU, fmu)
    folders = []
    try:
        md, folder = compiled.extracted_fmu(fmu)
        folders.append(folder)
        lib = folder / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
        assert lib.is_file() and (folder / "modelDescription.xml").is_file()
        again = compiled.extracted_fmu(fmu)
        assert again[0] is md and again[1] == folder, "the same file was read or extracted twice"
        cfg = cosim.RunConfig(distance=50.0, step=1e-3, integrator="rk4")
        params = VehicleParams()
        spec = compiled.compiled_spec(VehicleModel(params), _track(50.0, cfg, params), cfg, fmu,
                                      cosim.default_fmu_parameters("curved"), None, tmp_path)
        assert spec["fmu"]["library"] == str(lib), "the run's spec did not use the cached extraction"
        lib.unlink()                                        # lost under the cache: extracted anew
        md1, folder1 = compiled.extracted_fmu(fmu)
        folders.append(folder1)
        assert md1 is md and (folder1 / lib.relative_to(folder)).is_file()
        st = fmu.stat()
        os.utime(fmu, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000_000))   # a new version
        md2, folder2 = compiled.extracted_fmu(fmu)
        folders.append(folder2)
        assert folder2 != folder1 and md2 is not md and (folder2 / "modelDescription.xml").is_file()
    finally:
        for f in folders:
            shutil.rmtree(f, ignore_errors=True)
