"""The vehicle run: a CRH2-type car at 300 km/h on straight track over track irregularities, one
WheelRailWear FMU per wheelset (or the Python stand-in while the FMU does not exist).

    .venv/bin/python examples/vehicle/run.py                      # short run (300 m), results/vehicle/
    .venv/bin/python examples/vehicle/run.py --distance 5000      # a longer run, progress lines
    .venv/bin/python examples/vehicle/run.py --step-study         # h, h/2 and h/4 compared
    .venv/bin/python examples/vehicle/run.py --contact standin    # force the stand-in
    .venv/bin/python examples/vehicle/run.py --full               # THE FULL STUDY: stability and the
                                                                  # wear of Fig. 5 (wear_study.py)

Writes to --out: timeseries.csv, summary.json, summary.txt, and PNGs (wheel loads, lateral motion,
lateral forces, irregularity PSD, the stability check); prints the wheel loads (their mean against
the static 73.5 kN), the lateral motion with the hunting verdict, and the run time split between
the contact units (FMUs) and the vehicle model.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np


from . import cosim
from . import irregularity as irr
from .vehicle import N_WS, VehicleModel, VehicleParams


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--distance", type=float, default=300.0, help="metres run (default 300)")
    ap.add_argument("--speed", type=float, default=300.0, help="km/h (default 300)")
    ap.add_argument("--step", type=float, default=1e-3, help="communication step, s (default 1e-3)")
    ap.add_argument("--contact", choices=("auto", "fmu", "standin"), default="auto",
                    help="contact units: the FMU, the stand-in, or the FMU if it exists (default)")
    ap.add_argument("--fmu", default=str(cosim.DEFAULT_FMU), help="path of WheelRailWear.fmu")
    ap.add_argument("--rigid-slip", choices=("plane", "curved"), default="plane")
    ap.add_argument("--contact-model", default=None, help="FMU contactModel item (default: FMU's)")
    ap.add_argument("--normal-mode", choices=("prescribedLoad", "prescribedLoadPerWheel"),
                    default="prescribedLoad", help="FMU normalMode (default prescribedLoad)")
    ap.add_argument("--coupling", choices=("jacobian", "zoh", "jacobian-v"), default="jacobian",
                    help="held forces + the linear-creep Jacobian inside each step (default), held "
                    "forces only (zoh), or the Jacobian's velocity terms only")
    ap.add_argument("--omega-mode", choices=("input", "freeRolling"), default="input",
                    help="FMU omegaMode: ω a state of the car (input, default) or solved by the FMU")
    ap.add_argument("--fmu-param", action="append", default=[], metavar="NAME=VALUE",
                    help="extra FMU parameter (repeatable), e.g. gauge=1.433 or creepReduction=0.6")
    ap.add_argument("--host", choices=("auto", "compiled", "python"), default="auto",
                    help="the loop's host: the compiled one (target/release/wrw_vehicle, built when "
                    "missing; RK4 integrator) or the Python co-simulation (scipy); auto = compiled "
                    "with the FMU, Python with the stand-in")
    ap.add_argument("--friction", type=float, default=0.35)
    ap.add_argument("--seed", type=int, default=1, help="seed of the irregularity phases")
    ap.add_argument("--level", choices=("low", "high"), default="low", help="German spectrum level")
    ap.add_argument("--band", default="1:150", help="wavelength band MIN:MAX in m (default 1:150)")
    ap.add_argument("--psd-convention", choices=("one-sided", "two-sided"), default="one-sided")
    ap.add_argument("--irregularity-file", default=None,
                    help="measured irregularity CSV (s, yL, yR, zL, zR in m) instead of the spectrum")
    ap.add_argument("--no-irregularity", action="store_true", help="perfect track")
    ap.add_argument("--ramp", type=float, default=20.0, help="m over which the irregularity fades in")
    ap.add_argument("--settle", type=float, default=50.0,
                    help="m run before the statistics start (default 50: past the ramp)")
    ap.add_argument("--ws-y0", type=float, default=0.0, help="initial lateral shift of the wheelsets, m")
    ap.add_argument("--stability-distance", type=float, default=150.0,
                    help="m of the perturbation test on perfect track (0: skip; default 150)")
    ap.add_argument("--stability-y0", type=float, default=0.003, help="its initial shift, m")
    ap.add_argument("--integrator", default="RK45", help="solve_ivp method or 'rk4' (default RK45)")
    ap.add_argument("--step-study", action="store_true", help="also run h/2 and h/4 and compare")
    ap.add_argument("--flange-substeps", type=int, default=cosim.RunConfig.flange_substeps,
                    help="substeps h/N while a wheel touches its flange (default %(default)s; 1: none)")
    ap.add_argument("--flange-angle", type=float, default=cosim.RunConfig.flange_angle,
                    help="rad: a patch steeper than this is a flange contact (default %(default)s)")
    ap.add_argument("--record-every", type=int, default=0,
                    help="record every n-th step (default: about 20 000 rows at most)")
    ap.add_argument("--progress", type=float, default=None,
                    help="seconds of wall time between progress lines (default 10 for runs > 1 km)")
    ap.add_argument("--out", default=str(cosim.ROOT / "results" / "vehicle"))
    ap.add_argument("--no-plots", action="store_true")
    return ap.parse_args(argv)


# ------------------------------------------------------------------------------------ the track
def build_track(args, length: float, ramp_start: float):
    """The irregularity of the run over [0, length] m, faded in from `ramp_start` (just ahead of
    the leading wheelset's start)."""
    if args.irregularity_file:
        return irr.read_measured(args.irregularity_file, ramp=args.ramp, ramp_start=ramp_start)
    if args.no_irregularity:
        return flat_track(length)
    lo, hi = (float(v) for v in args.band.split(":"))
    return irr.generate_german(length, seed=args.seed, level=args.level, wl_min=lo, wl_max=hi,
                               ramp=args.ramp, psd_convention=args.psd_convention,
                               ramp_start=ramp_start)


def flat_track(length: float):
    x = np.arange(0.0, length + 1.0, 1.0)
    return irr.TrackIrregularity(x, np.zeros((x.size, 4)), source="perfect track")


def track_length(cfg: cosim.RunConfig) -> float:
    return cfg.x_start + cfg.distance + 15.0


# ------------------------------------------------------------------------------------ one run
def simulate(args, track, distance, step, ws_y0=0.0, record_every=1, progress=0.0, log=print):
    """One co-simulation run with fresh contact units; returns (RunResult, contact description)."""
    cfg = cosim.RunConfig(speed=args.speed / 3.6, distance=distance, step=step,
                          friction=args.friction, ws_y0=ws_y0, integrator=args.integrator,
                          record_every=record_every, progress_every=progress,
                          omega_mode=args.omega_mode, coupling=args.coupling,
                          flange_substeps=args.flange_substeps,
                          flange_angle=args.flange_angle)
    pars = cosim.default_fmu_parameters(args.rigid_slip, args.contact_model, args.normal_mode,
                                        args.omega_mode)
    cosim.apply_fmu_params(pars, args.fmu_param)
    host = getattr(args, "host", "python")
    use_fmu = args.contact == "fmu" or (args.contact == "auto" and cosim.fmu_available(args.fmu))
    if host == "auto":
        host = "compiled" if use_fmu else "python"
    if host == "compiled":
        if not use_fmu:
            raise SystemExit("the compiled host drives the FMU: --contact standin needs --host python")
        from . import compiled

        cfg.integrator = "rk4"
        res, _ = compiled.run_compiled(track, cfg, pars, fmu_path=args.fmu, log=log)
        desc = f"WheelRailWear FMU {args.fmu} on the compiled host (target/release/wrw_vehicle, RK4)"
        res.info["contact"] = desc
        return res, desc
    units, desc, cleanup = cosim.make_contacts(args.contact, args.fmu, pars, log)
    try:
        res = cosim.CoSimulation(units, track, cfg, log=log).run()
    finally:
        cleanup()
    res.info["contact"] = desc
    return res, desc


# ------------------------------------------------------------------------------------ statistics
def window(res, speed_ms, settle_m):
    """Boolean mask of the rows after the settling distance."""
    s = res.col("t") * speed_ms
    return s >= settle_m


def summarize(res, speed_ms, settle_m, static_load) -> dict:
    """Key numbers of a run (after the settling distance)."""
    w = window(res, speed_ms, settle_m)
    if w.sum() < 10:
        raise ValueError("the run is too short for its settling distance")
    loads = {f"ws{j}.{s}": float(res.col(f"ws{j}.load.{s}")[w].mean())
             for j in range(1, N_WS + 1) for s in ("left", "right")}
    fz = np.concatenate([res.col(f"ws{j}.Fz.{s}")[w] for j in range(1, N_WS + 1)
                         for s in ("left", "right")])
    dyn = np.concatenate([res.col(f"ws{j}.load.{s}")[w] - static_load
                          for j in range(1, N_WS + 1) for s in ("left", "right")])
    out = {"distance_m": float(res.col("t")[-1] * speed_ms), "window_from_m": settle_m,
           "wheel_load_mean_N": loads, "wheel_load_mean_all_N": float(np.mean(list(loads.values()))),
           "wheel_Fz_mean_all_N": float(fz.mean()),
           "wheel_load_dynamic_rms_N": float(np.sqrt(np.mean(dyn ** 2))),
           "wheel_load_min_N": float(static_load + dyn.min()),
           "wheel_load_max_N": float(static_load + dyn.max())}
    lat = {}
    for j in range(1, N_WS + 1):
        yrel = res.col(f"ws{j}.yrel")[w]
        fy = res.col(f"ws{j}.Fy.left")[w] + res.col(f"ws{j}.Fy.right")[w]
        lat[f"ws{j}"] = {"yrel_rms_mm": 1e3 * float(np.std(yrel)),
                         "yrel_max_mm": 1e3 * float(np.abs(yrel).max()),
                         "Fy_rms_N": float(np.sqrt(np.mean(fy ** 2))),
                         "yaw_rms_mrad": 1e3 * float(np.std(res.col(f"ws{j}.yaw")[w]))}
    out["lateral"] = lat
    out["dominant_frequency_ws1_Hz"] = dominant_frequency(res.col("t")[w], res.col("ws1.yrel")[w])
    out["car_ay_rms"] = float(np.std(res.col("car.ay")[w]))
    tg = {f"ws{j}.{s}": float(np.nanmean(res.col(f"ws{j}.Tgamma.{s}")[w]))
          for j in range(1, N_WS + 1) for s in ("left", "right")}
    out["Tgamma_mean_N"] = tg
    out["Tgamma_mean_all_N"] = float(np.nanmean(list(tg.values())))
    return out


def dominant_frequency(t, y) -> float:
    """Frequency (Hz) of the largest peak of y's spectrum (0.2–20 Hz)."""
    if t.size < 64:
        return float("nan")
    dt = t[1] - t[0]
    yy = (y - y.mean()) * np.hanning(y.size)
    spec = np.abs(np.fft.rfft(yy))
    f = np.fft.rfftfreq(y.size, dt)
    sel = (f > 0.2) & (f < 20)
    return float(f[sel][np.argmax(spec[sel])]) if sel.any() else float("nan")


def decay_ratio(res, speed_ms) -> dict:
    """Perturbation test: peak |y| of the leading wheelset in the last 0.5 s over the initial
    shift. < 1: the motion decays (no hunting); ≈ 1 or more: a limit cycle or growth."""
    t = res.col("t")
    y = res.col("ws1.y")
    y0 = abs(y[0])
    last = t >= t[-1] - 0.5
    ratio = float(np.abs(y[last]).max() / y0)
    return {"initial_mm": 1e3 * y0, "last_0.5s_peak_mm": 1e3 * float(np.abs(y[last]).max()),
            "ratio": ratio, "distance_m": float(t[-1] * speed_ms),
            "frequency_Hz": dominant_frequency(t, y), "verdict": hunting_verdict(ratio)}


def hunting_verdict(ratio: float) -> str:
    if ratio < 0.5:
        return "no hunting: the perturbation decays"
    if ratio < 1.0:
        return "weakly damped: decays slowly (no hunting yet)"
    return "HUNTING: the perturbation does not decay"


# ------------------------------------------------------------------------------------ output
def write_csv(res, path: Path):
    header = ",".join(res.columns)
    np.savetxt(path, res.data, delimiter=",", header=header, comments="", fmt="%.7g")


def print_summary(s: dict, static_load: float, contact: str, timing: dict, stability=None):
    print(f"contact units: {contact}")
    print(f"distance {s['distance_m']:.0f} m (statistics from {s['window_from_m']:.0f} m)")
    m = s["wheel_load_mean_all_N"]
    print(f"wheel loads: mean of all 8 wheels {m / 1e3:.3f} kN (static {static_load / 1e3:.3f} kN, "
          f"{100 * (m / static_load - 1):+.3f} %); FMU Fz mean {s['wheel_Fz_mean_all_N'] / 1e3:.3f} kN; "
          f"dynamic RMS {s['wheel_load_dynamic_rms_N'] / 1e3:.2f} kN, "
          f"range {s['wheel_load_min_N'] / 1e3:.1f} … {s['wheel_load_max_N'] / 1e3:.1f} kN")
    for k, v in s["wheel_load_mean_N"].items():
        print(f"    {k:12s} {v / 1e3:8.3f} kN")
    print("lateral motion of the wheelsets relative to the track centre line:")
    for k, v in s["lateral"].items():
        print(f"    {k}: RMS {v['yrel_rms_mm']:.3f} mm, max {v['yrel_max_mm']:.3f} mm, "
              f"yaw RMS {v['yaw_rms_mrad']:.3f} mrad, lateral force RMS {v['Fy_rms_N'] / 1e3:.2f} kN")
    print(f"    dominant frequency of ws1: {s['dominant_frequency_ws1_Hz']:.2f} Hz; "
          f"car-body lateral acceleration RMS {s['car_ay_rms']:.3f} m/s²")
    if stability:
        print(f"stability (perfect track, every wheelset shifted {stability['initial_mm']:.1f} mm): "
              f"after {stability['distance_m']:.0f} m peak {stability['last_0.5s_peak_mm']:.3f} mm "
              f"(ratio {stability['ratio']:.3f}, {stability['frequency_Hz']:.2f} Hz) — {stability['verdict']}")
    print(f"Tγ (wear number, energy per metre rolled) mean per wheel {s['Tgamma_mean_all_N']:.2f} N "
          f"= {s['Tgamma_mean_all_N']:.2f} kJ/km")
    tot = timing["wall_s"]
    print(f"run time {tot:.2f} s for {timing['steps']} steps: contact units {timing['contact_s']:.2f} s "
          f"({100 * timing['contact_s'] / tot:.0f} %), vehicle ODE {timing['vehicle_ode_s']:.2f} s "
          f"({100 * timing['vehicle_ode_s'] / tot:.0f} %), coupling/bookkeeping {timing['other_s']:.2f} s "
          f"({100 * timing['other_s'] / tot:.0f} %); {timing['rhs_evaluations']} ODE right-hand sides")
    simulated = timing["steps"] * timing.get("step_s", 0.0)
    if simulated > 0:
        print(f"real-time factor: {simulated / tot:.3f} (simulated seconds per wall second, "
              f"{timing.get('host', 'python')} host)")


def plot_run(res, stab, track, args, out: Path, static_load: float):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    s = res.col("x_car")
    fig, ax = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for j in range(1, N_WS + 1):
        ax[0].plot(s, res.col(f"ws{j}.load.left") / 1e3, lw=0.6, label=f"ws{j} left")
    ax[0].axhline(static_load / 1e3, color="k", ls="--", lw=0.8, label="static")
    ax[0].set_ylabel("vertical wheel load (kN)")
    ax[0].legend(ncol=5, fontsize=7)
    for j in range(1, N_WS + 1):
        ax[1].plot(s, (res.col(f"ws{j}.Fy.left") + res.col(f"ws{j}.Fy.right")) / 1e3, lw=0.6,
                   label=f"ws{j}")
    ax[1].set_ylabel("lateral force on wheelset (kN)")
    ax[1].set_xlabel("car position x (m)")
    ax[1].legend(ncol=4, fontsize=7)
    fig.suptitle(f"CRH2-type car, {args.speed:.0f} km/h — {res.info['contact'].split(' (GUID')[0]}",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "loads_forces.png", dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(2, 1, figsize=(10, 6))
    for j in range(1, N_WS + 1):
        ax[0].plot(s, 1e3 * res.col(f"ws{j}.yrel"), lw=0.6, label=f"ws{j}")
    ax[0].set_ylabel("wheelset y − track centre (mm)")
    ax[0].set_xlabel("car position x (m)")
    ax[0].legend(ncol=4, fontsize=7)
    if stab is not None:
        for j in range(1, N_WS + 1):
            ax[1].plot(stab.col("x_car"), 1e3 * stab.col(f"ws{j}.y"), lw=0.7, label=f"ws{j}")
        ax[1].set_title("stability check: perfect track, wheelsets shifted at start", fontsize=9)
        ax[1].set_ylabel("wheelset y (mm)")
        ax[1].set_xlabel("car position x (m)")
        ax[1].legend(ncol=4, fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "lateral_motion.png", dpi=120)
    plt.close(fig)

    if track.source == "German spectrum":
        spec = irr.GermanSpectrum(args.level)
        ch = track.channels()
        dx = track.x[1] - track.x[0]
        fig, ax = plt.subplots(figsize=(7, 5))
        for name, key, scale in (("vertical", "vertical", 1.0), ("alignment", "alignment", 1.0),
                                 ("gauge", "gauge", 1.0),
                                 ("cross_level", "cross_level_height", (2 * spec.b) ** 2)):
            seg = min(400.0, 0.5 * (track.x[-1] - track.x[0]))
            om, p = irr.welch_psd(ch[key], dx, seg)
            lo, hi = track.info["wavelength_band_m"]
            sel = (om >= 2 * np.pi / hi) & (om <= 2 * np.pi / lo)
            line, = ax.loglog(om[sel], p[sel], lw=0.7, label=f"{name} (Welch)")
            ax.loglog(om[sel], scale * spec.channel(name, om[sel]), color=line.get_color(), ls="--")
        ax.set_xlabel("Ω (rad/m)")
        ax.set_ylabel("one-sided PSD (m²/(rad/m))")
        ax.set_title(f"track irregularity vs German {args.level}-interference spectrum (dashed)",
                     fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(out / "irregularity_psd.png", dpi=120)
        plt.close(fig)


# ------------------------------------------------------------------------------------ step study
STUDY_KEYS = ("wheel_load_mean_all_N", "wheel_load_dynamic_rms_N", "Tgamma_mean_all_N")


def study_metrics(s: dict) -> dict:
    m = {k: s[k] for k in STUDY_KEYS}
    for j in range(1, N_WS + 1):
        m[f"ws{j}.Fy_rms_N"] = s["lateral"][f"ws{j}"]["Fy_rms_N"]
        m[f"ws{j}.yrel_rms_mm"] = s["lateral"][f"ws{j}"]["yrel_rms_mm"]
    return m


def step_study(args, track, static_load, out: Path, log=print) -> dict:
    """Runs at h, h/2, h/4 on the same track; relative change of each metric from h to h/2, h/2 to h/4."""
    steps = [args.step, args.step / 2, args.step / 4]
    rows = []
    for h in steps:
        tic = time.perf_counter()
        res, _ = simulate(args, track, args.distance, h, record_every=1)
        if res.info["failure"]:
            raise RuntimeError(f"step study: the run with h = {h} s stopped: {res.info['failure']}")
        s = summarize(res, args.speed / 3.6, args.settle, static_load)
        rows.append(study_metrics(s))
        log(f"  step {h * 1e3:.3f} ms: {time.perf_counter() - tic:.1f} s")
    keys = list(rows[0])
    table = {"steps_s": steps, "metrics": {k: [r[k] for r in rows] for k in keys}}
    change = {}
    for k in keys:
        v = [r[k] for r in rows]
        change[k] = [abs(v[1] / v[0] - 1) if v[0] else 0.0, abs(v[2] / v[1] - 1) if v[1] else 0.0]
    table["relative_change"] = change
    worst = max(c[0] for c in change.values())
    table["worst_change_h_to_h2"] = worst
    table["passes_2pct"] = bool(worst < 0.02)
    with (out / "step_study.csv").open("w") as fh:
        fh.write("metric," + ",".join(f"h={h * 1e3:g}ms" for h in steps) +
                 ",change_h_to_h/2,change_h/2_to_h/4\n")
        for k in keys:
            fh.write(k + "," + ",".join(f"{v:.7g}" for v in table["metrics"][k]) +
                     f",{change[k][0]:.3e},{change[k][1]:.3e}\n")
    return table


# ------------------------------------------------------------------------------------ main
class Tee:
    """Write to stdout and keep a copy (for summary.txt)."""

    def __init__(self, stream):
        self.stream, self.parts = stream, []

    def write(self, text):
        self.parts.append(text)
        return self.stream.write(text)

    def flush(self):
        self.stream.flush()


def full_study(argv) -> int:
    """`--full`: the linear stability analysis (hunting.py) and the wear study (wear_study.py: the
    paper's Fig. 5, four results, 10 000 km) with the PNGs written to docs/img/vehicle as well;
    the remaining options go to wear_study.py (its --help lists them)."""
    from . import hunting
    from . import wear_study

    img = str(cosim.ROOT / "docs" / "img" / "vehicle")
    if "--img" in argv:
        img = argv[argv.index("--img") + 1]
    else:
        argv = argv + ["--img", img]
    fmu = argv[argv.index("--fmu") + 1] if "--fmu" in argv else str(cosim.DEFAULT_FMU)
    if not cosim.fmu_available(fmu):
        print(f"error: no FMU at {fmu} (bash fmu_build/build.sh)", file=sys.stderr)
        return 2
    print("== linear stability (hunting.py)", flush=True)
    hunting.main(["--fmu", fmu, "--img", img])
    print("== the wear study (wear_study.py)", flush=True)
    return wear_study.main(argv)


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if "--full" in argv:
        argv.remove("--full")
        return full_study(argv)
    args = parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    tee = Tee(sys.stdout)
    old, sys.stdout = sys.stdout, tee
    try:
        code = _main(args, out)
    finally:
        sys.stdout = old
    (out / "summary.txt").write_text("".join(tee.parts))
    return code


def _main(args, out: Path) -> int:
    speed = args.speed / 3.6
    params = VehicleParams()
    static = params.static_wheel_load
    cfg = cosim.RunConfig(speed=speed, distance=args.distance, step=args.step)
    ramp_start = cfg.x_start + float(VehicleModel(params).ws_x.max()) + 1.0
    track = build_track(args, track_length(cfg), ramp_start)
    if args.contact != "standin" and not cosim.fmu_available(args.fmu):
        if args.contact == "fmu":
            print(f"error: no FMU at {args.fmu} (build it first)", file=sys.stderr)
            return 2
        print(f"note: no FMU at {args.fmu}: running with the Python STAND-IN contact model",
              file=sys.stderr)
    n_steps = int(round(args.distance / speed / args.step))
    every = args.record_every or max(1, n_steps // 20000)
    progress = args.progress if args.progress is not None else (10.0 if args.distance > 1000 else 0.0)
    print(f"== vehicle run: {args.distance:.0f} m at {args.speed:.0f} km/h, step {args.step * 1e3:g} ms, "
          f"track: {track.source} {json.dumps(track.info)}")
    res, desc = simulate(args, track, args.distance, args.step, args.ws_y0, every, progress)
    failed = res.info["failure"]
    if failed:
        print(f"RUN STOPPED EARLY: {failed}")
        with (out / "failed_step_inputs.json").open("w") as fh:
            json.dump(res.info["failed_inputs"], fh, indent=1, default=float)
    summary = summarize(res, speed, min(args.settle, 0.5 * res.col("t")[-1] * speed), static)
    stab = None
    stability = None
    if args.stability_distance > 0:
        stab, _ = simulate(args, flat_track(cfg.x_start + args.stability_distance + 15.0),
                           args.stability_distance, args.step, args.stability_y0, 1)
        stability = decay_ratio(stab, speed)
        if stab.info["failure"]:
            stability["verdict"] += f" (run stopped early: {stab.info['failure']})"
    print_summary(summary, static, desc, res.timing, stability)
    if res.info["status_or"]:
        print(f"FMU status bits seen during the run (OR of all steps, docs/fmu.md): {res.info['status_or']}")
    model = VehicleModel(params)
    from .standin import StandInParams

    sp = StandInParams()
    windows = model.critical_speed(sp.conicity, sp.f11, sp.f22, sp.rolling_radius,
                                   2 * sp.reference_load * sp.contact_angle_slope)
    lin = [(round(a * 3.6), None if b is None else round(b * 3.6), round(f, 2)) for a, b, f in windows]
    print(f"linear analysis (stand-in creep coefficients, conicity {sp.conicity}): unstable speed "
          f"windows (km/h from, to, Hz) {lin}")
    result = {"summary": summary, "stability": stability, "timing": res.timing, "failure": failed,
              "contact": desc, "track": {"source": track.source, **track.info},
              "args": vars(args), "linear_unstable_windows_kmh": lin,
              "fmu_status_or": res.info["status_or"], "static_wheel_load_N": static,
              "car_mass_kg": params.car_mass}
    if res.info.get("wear_depth") is not None:
        d = res.info["wear_depth"]
        result["wear_depth_max_mm"] = {f"ws{j + 1}.{s}": 1e3 * float(d[j, c].max())
                                       for j in range(N_WS) for c, s in enumerate(("left", "right"))}
    if args.step_study:
        print("== step study")
        table = step_study(args, track, static, out)
        result["step_study"] = table
        for k, c in table["relative_change"].items():
            print(f"    {k:28s} h→h/2 {100 * c[0]:7.3f} %   h/2→h/4 {100 * c[1]:7.3f} %")
        print(f"    worst change h→h/2: {100 * table['worst_change_h_to_h2']:.3f} % "
              f"({'< 2 %: converged' if table['passes_2pct'] else 'NOT below 2 %'})")
    write_csv(res, out / "timeseries.csv")
    with (out / "summary.json").open("w") as fh:
        json.dump(result, fh, indent=1, default=float)
    if not args.no_plots:
        plot_run(res, stab, track, args, out, static)
    print(f"wrote {out}/timeseries.csv, summary.json" + ("" if args.no_plots else ", *.png"))
    return 3 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
