"""The vehicle run's compiled host (`vehicle_host/`, the binary target/release/wrw_vehicle): the
same car, coupling and checkpoints as `cosim.CoSimulation`, the car integrated in Rust by RK4 (the
`rk4` integrator of cosim) and the four (and four shadow) FMUs driven through the FMI 2.0 C ABI,
without Python in the step loop (docs/vehicle-run.md §8, docs/performance.md).

`run_compiled(...)` writes the run's description (SPEC.json: the FMU binary and its value
references, the parameters, the car's matrices from `vehicle.VehicleModel`, the track's spline
pieces and curve, the configuration), runs the host, and reads back a `cosim.RunResult` and the
wear checkpoints in the form `wear_study` keeps them.
"""

from __future__ import annotations

import atexit
import json
import os
import shutil
import subprocess
import tempfile
import threading
from pathlib import Path

import numpy as np

from . import cosim
from .vehicle import N_WS, VehicleModel, VehicleParams

HOST = cosim.ROOT / "target" / "release" / "wrw_vehicle"

#: The real outputs the host reads, in its order (vehicle_host/src/cosim.rs, OUTPUTS).
COMPILED_OUTPUTS = (
    "left.Fx", "left.Fy", "left.Fz", "left.Mx", "left.My", "left.Mz", "right.Fx", "right.Fy",
    "right.Fz", "right.Mx", "right.My", "right.Mz", "solved.z", "solved.roll", "solved.omega",
    "left.N", "right.N", "left.Tgamma", "right.Tgamma", "left.p1.yTrack", "left.p2.yTrack",
    "left.p1.N", "left.p2.N", "right.p1.yTrack", "right.p2.yTrack", "right.p1.N", "right.p2.N",
    "left.p1.contactAngle", "right.p1.contactAngle", "left.p2.contactAngle", "right.p2.contactAngle",
)
COMPILED_INT_OUTPUTS = ("left.patches", "right.patches", "status")


def host_available() -> bool:
    """True when the compiled host has been built (`cargo build --release -p wrw_vehicle`)."""
    return HOST.is_file() and os.access(HOST, os.X_OK)


def build_host() -> None:
    """Build the compiled host (release)."""
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "wrw_vehicle"], cwd=cosim.ROOT,
                   check=True)


def _parameters(vars_: dict, pars: dict) -> list:
    """FMU parameters by name → the host's (vr, kind, value) list; unknown names are refused."""
    out = []
    for name, value in pars.items():
        var = vars_.get(name)
        if var is None:
            raise ValueError(f"the FMU has no parameter {name!r}")
        if var.type == "Enumeration":
            items = [it.name for it in var.declaredType.items]
            if value not in items:
                raise ValueError(f"FMU parameter {name}: {value!r} is not one of {items}")
            out.append({"vr": var.valueReference, "kind": "Integer", "int": items.index(value) + 1})
        elif var.type == "Integer":
            out.append({"vr": var.valueReference, "kind": "Integer", "int": int(value)})
        elif var.type == "String":
            out.append({"vr": var.valueReference, "kind": "String", "string": str(value)})
        else:
            out.append({"vr": var.valueReference, "kind": "Real", "real": float(value)})
    return out


def model_spec(model: VehicleModel) -> dict:
    """The car as the host needs it (matrices row-major)."""
    p = model.p
    m = {
        "nf": int(model.nf),
        "k_ff": model.k_ff.ravel().tolist(), "c_ff": model.c_ff.ravel().tolist(),
        "k_fp": model.k_fp.ravel().tolist(), "c_fp": model.c_fp.ravel().tolist(),
        "k_pf": model.k_pf.ravel().tolist(), "c_pf": model.c_pf.ravel().tolist(),
        "k_pp": model.k_pp.ravel().tolist(), "c_pp": model.c_pp.ravel().tolist(),
        "minv_f": model.minv_f.tolist(), "d_yaw": model.d_yaw.ravel().tolist(),
        "i_ws_y": [int(i) for i in model.i_ws_y], "i_ws_yaw": [int(i) for i in model.i_ws_yaw],
        "ws_x": [float(v) for v in model.ws_x],
        "body_dofs": [[int(model.free_index[model.dof(b, s)]) for s in ("y", "z", "roll", "pitch", "yaw")]
                      for b in range(3)],
        "yaw_damper": [float(v) for v in p.yaw_damper], "yaw_damper_series": p.yaw_damper_series,
        "rail_lateral_stiffness": p.rail_lateral_stiffness,
        "rail_lateral_damping": p.rail_lateral_damping,
        "wheelset_mass": p.wheelset_mass, "wheelset_roll_inertia": p.wheelset_inertia[0],
        "wheelset_spin_inertia": p.wheelset_inertia[1], "w_axle": model.w_axle,
        "wheel_radius": p.wheel_radius, "contact_half_distance": p.contact_half_distance,
    }
    curve = getattr(model, "curve_terms", None)
    if curve is not None:
        m["curve"] = curve()
    return m


def _track_spec(track, workdir: Path) -> dict:
    """The track's spline pieces (uniform grid) in a binary file, its curve as breakpoints."""
    sp = track._spline
    x = np.asarray(sp.x)
    dx = np.diff(x)
    if not np.allclose(dx, dx[0], rtol=0, atol=1e-9 * max(1.0, abs(x[-1]))):
        raise ValueError("the compiled host needs the irregularity on a uniform grid")
    c = np.ascontiguousarray(sp.c, dtype="<f8")   # (4, n_intervals, 4 channels)
    path = workdir / "track_coef.bin"
    c.tofile(path)
    spec = {"x0": float(x[0]), "dx": float(dx[0]), "n_intervals": int(c.shape[1]),
            "coef_file": str(path)}
    curve = getattr(track, "curve", None)   # a line.Curve
    if curve is not None:
        c = curve.spec()
        spec.update({"curve_x": c["x"], "curvature": c["curvature"], "cant": c["cant"]})
    return spec


#: The FMUs this process has read: {(path, mtime_ns, size): (model description, folder)}. A
#: campaign's worker runs hundreds of cases on one FMU; reading its model description (≈ 2 500
#: variables) and unzipping it cost ≈ 0.3 s a case, so each is done once per process and again
#: when the file changes or its folder has lost a file.
_EXTRACTED: dict = {}
_EXTRACTED_LOCK = threading.Lock()


def _remove_extracted():
    for _, folder in _EXTRACTED.values():
        shutil.rmtree(folder, ignore_errors=True)


atexit.register(_remove_extracted)


def extracted_fmu(fmu_path) -> tuple:
    """(model description, folder) of the FMU at `fmu_path`, cached (above). The folder is this
    process's own (a new temporary one, which the host only reads; removed when the process
    exits), so processes and users share nothing. A folder whose model description or library
    has gone is replaced by a fresh extraction."""
    import fmpy

    fmu_path = Path(fmu_path).resolve()
    st = fmu_path.stat()
    key = (str(fmu_path), st.st_mtime_ns, st.st_size)
    with _EXTRACTED_LOCK:
        hit = _EXTRACTED.get(key)
        if hit is not None:
            md, folder = hit
            lib = folder / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
            if (folder / "modelDescription.xml").is_file() and lib.is_file():
                return hit
            shutil.rmtree(folder, ignore_errors=True)
        md = hit[0] if hit is not None else fmpy.read_model_description(str(fmu_path))
        folder = Path(tempfile.mkdtemp(prefix="wrw_fmu_"))
        try:
            fmpy.extract(str(fmu_path), str(folder))
        except BaseException:
            shutil.rmtree(folder, ignore_errors=True)
            raise
        _EXTRACTED[key] = (md, folder)
        return md, folder


def compiled_spec(model: VehicleModel, track, cfg: "cosim.RunConfig", fmu_path, drive_parameters: dict,
                  shadow_parameters: dict | None, workdir: Path, name: str = "") -> dict:
    """SPEC.json of a run (the FMU as `extracted_fmu` extracted it)."""
    from .standin import StandInParams

    fmu_path = Path(fmu_path).resolve()
    md, unzip = extracted_fmu(fmu_path)
    mi = md.coSimulation.modelIdentifier
    lib = unzip / "binaries" / "linux64" / f"{mi}.so"
    vars_ = {v.name: v for v in md.modelVariables}
    missing = [n for n in cosim.INPUT_NAMES + COMPILED_OUTPUTS + COMPILED_INT_OUTPUTS if n not in vars_]
    if missing:
        raise RuntimeError(f"{fmu_path}: the FMU lacks variables the compiled host needs: {missing}")
    n_wear = sum(1 for n in vars_ if n.startswith("left.wearDepth["))
    depth = [vars_[f"{s}.wearDepth[{i}]"].valueReference for s in ("left", "right")
             for i in range(1, n_wear + 1)]
    right_grid = [f"wearGridRight[{i}]" for i in range(1, n_wear + 1)]
    if not all(n in vars_ for n in right_grid):
        right_grid = [f"wearGrid[{i}]" for i in range(1, n_wear + 1)]
    grid = [vars_[n].valueReference for n in [f"wearGrid[{i}]" for i in range(1, n_wear + 1)] + right_grid]
    sp = StandInParams()
    omega0 = cfg.omega0 or cfg.speed / sp.rolling_radius
    return {
        "fmu": {"library": str(lib), "guid": md.guid, "resources_uri": (unzip / "resources").as_uri()},
        "drive_parameters": _parameters(vars_, drive_parameters),
        "shadow_parameters": None if shadow_parameters is None else _parameters(vars_, shadow_parameters),
        "vr": {"inputs": [vars_[n].valueReference for n in cosim.INPUT_NAMES],
               "outputs": [vars_[n].valueReference for n in COMPILED_OUTPUTS],
               "int_outputs": [vars_[n].valueReference for n in COMPILED_INT_OUTPUTS],
               "wear_depth": depth, "wear_grid": grid},
        "model": model_spec(model),
        "standin": {"f11": sp.f11, "f22": sp.f22, "reference_load": sp.reference_load,
                    "rolling_radius": sp.rolling_radius, "conicity": sp.conicity,
                    "contact_angle_slope": sp.contact_angle_slope},
        "config": {"speed": cfg.speed, "distance": cfg.distance, "step": cfg.step,
                   "friction": cfg.friction, "x_start": cfg.x_start, "ws_y0": cfg.ws_y0,
                   "omega0": omega0, "coupling": cfg.coupling, "omega_mode": cfg.omega_mode,
                   "record_every": int(cfg.record_every), "progress_every": float(cfg.progress_every),
                   "shadow_every": int(cfg.shadow_every), "checkpoint_every_m": cfg.checkpoint_every_m,
                   "checkpoint_first_m": cfg.checkpoint_first_m, "refine": int(cfg.refine),
                   "refine_max": int(cfg.refine_max), "flange_substeps": int(cfg.flange_substeps),
                   "flange_hold_steps": int(cfg.flange_hold_steps), "flange_angle": cfg.flange_angle,
                   "rollback_steps": int(cfg.rollback_steps), "name": name},
        "track": _track_spec(track, workdir),
    }


def run_compiled(track, cfg: "cosim.RunConfig", drive_parameters: dict, shadow_parameters: dict | None = None,
                 fmu_path=cosim.DEFAULT_FMU, params: VehicleParams | None = None, log=print, name: str = "",
                 keep: str | None = None):
    """One run on the compiled host. Returns (RunResult, history): the result as
    `cosim.CoSimulation.run` returns it (its info with `wear_depth`, `wear_grid` and the timing of
    the host), and the checkpoints as `wear_study.run_case` keeps them ({run_m, settle, drive,
    shadow, tgamma_drive, tgamma_shadow}; drive/shadow (4, 2, n) depths in m)."""
    if not host_available():
        build_host()
    model = VehicleModel(params or VehicleParams())
    work = Path(keep) if keep else Path(tempfile.mkdtemp(prefix="wrw_vehicle_"))
    work.mkdir(parents=True, exist_ok=True)
    try:
        spec = compiled_spec(model, track, cfg, fmu_path, drive_parameters, shadow_parameters, work, name)
        (work / "spec.json").write_text(json.dumps(spec))
        out = work / "out"
        proc = subprocess.Popen([str(HOST), str(work / "spec.json"), str(out)], stderr=subprocess.PIPE,
                                text=True, bufsize=1)
        tail = []
        for line in proc.stderr:
            line = line.rstrip("\n")
            tail = (tail + [line])[-20:]
            if line.strip():
                log(line)
        rc = proc.wait()
        if rc not in (0, 3):
            raise RuntimeError(f"the compiled host failed (exit {rc}): " + "\n".join(tail))
        res = json.loads((out / "result.json").read_text())
        cols = res["columns"]
        rows = np.fromfile(out / "rows.bin", dtype="<f8").reshape(res["n_rows"], len(cols))
        n = res["wear_points"]
        n_sh = N_WS if shadow_parameters is not None else 0
        per = (N_WS + n_sh) * 2 * n
        ck = np.fromfile(out / "checkpoints.bin", dtype="<f8")
        history = []
        for k, c in enumerate(res["checkpoints"]):
            block = ck[k * per:(k + 1) * per]
            history.append({"run_m": c["run_m"], "settle": c["settle"],
                            "drive": block[:N_WS * 2 * n].reshape(N_WS, 2, n),
                            "shadow": block[N_WS * 2 * n:].reshape(n_sh, 2, n) if n_sh else None,
                            "tgamma_drive": np.array(c["tgamma"]),
                            "tgamma_shadow": np.array(c["tgamma_shadow"])})
        info = {"status_or": res["status_or"], "omega0": spec["config"]["omega0"],
                "failure": res["failure"], "failed_inputs": None, "distance_m": res["distance_m"],
                "refinements": res["refinements"], "flange_episodes": res["flange_episodes"],
                "substeps": res["substeps"], "host": "compiled"}
        if res["failed_inputs"] is not None:
            fi = np.array(res["failed_inputs"]).reshape(N_WS, len(cosim.INPUT_NAMES))
            info["failed_inputs"] = [dict(zip(cosim.INPUT_NAMES, r.tolist())) for r in fi]
        if res["has_final_wear"]:
            info["wear_depth"] = np.fromfile(out / "final_wear.bin", dtype="<f8").reshape(N_WS, 2, n)
            info["wear_grid"] = np.array(res["wear_grid"]).reshape(2, n)
        timing = res["timing"]
        timing["step_s"] = cfg.step
        return cosim.RunResult(cols, rows, timing, info), history
    finally:
        if not keep:
            shutil.rmtree(work, ignore_errors=True)
