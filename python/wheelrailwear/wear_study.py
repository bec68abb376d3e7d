"""The paper's Fig. 5 through the vehicle run: the CRH2-type car at 300 km/h on straight track over
German low-interference irregularities, four WheelRailWear FMUs carrying it, the wear of the
standard and the worn LMA after 10 000 km, plane (W_P) against curved (W_C) rigid slip.

    .venv/bin/python examples/vehicle/run.py --full            # the full study (this module)
    .venv/bin/python examples/vehicle/wear_study.py --distance 400 --out /tmp/w   # a short one

How the four results are made (docs/vehicle-run.md §7 gives the reasons):
- one co-simulation per wheel type (standard LMA; worn LMA — the wear-evolution campaign's
  83 000 km profile, docs/evolution/LMA/LMA_83000km.txt, unless --worn-profile names a measured
  file), the two in parallel processes;
- in each, four FMUs with the DRIVE rigid slip (curved by default) carry the car, and four SHADOW
  FMUs with the other rigid slip get exactly the same inputs (pose, velocities, loads, ω, rails)
  every `--shadow-every` steps but do not act on it: the paper's architecture — the vehicle
  dynamics gives the global kinematics, the local contact analysis is done with either rigid slip —
  so W_P and W_C differ only by the rigid slip, not by a different random trajectory;
- every FMU accumulates the wear depth on its 201-point grid (`S.wearDepth[i]`); it is read at
  checkpoints (for the convergence check: the wear per km after L/2 against L) and at the end;
- the depth of the eight wheels (4 wheelsets × left/right, which mirror each other on straight
  track) is averaged and scaled to 10 000 km by the distance each FMU has rolled.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np


from . import cosim
from . import irregularity as irr
from .vehicle import N_WS, VehicleModel, VehicleParams

ROOT = cosim.ROOT
#: The worn LMA: the wear-evolution campaign's at 83 000 km (docs/wear-evolution.md; committed), as
#: the paper study uses it.
CAMPAIGN_WORN = ROOT / "docs" / "evolution" / "LMA" / "LMA_83000km.txt"
TARGET_KM = 10_000.0
MEASURED_MM = (0.03, 0.06)   # Hou, Liu, Hu, Railway Sciences 2022: tread wear per 10 000 km
TREAD_FROM_MM = -20.0        # y_p above which the profile counts as tread (docs/wear.md)
SLIPS = ("plane", "curved")


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--distance", type=float, default=10000.0, help="m run per wheel type (default 10 000)")
    ap.add_argument("--step", type=float, default=1e-3, help="communication step, s (default 1e-3)")
    ap.add_argument("--shadow-every", type=int, default=1,
                    help="the shadow FMUs are stepped every n-th step with n·h (default 1)")
    ap.add_argument("--drive-slip", choices=SLIPS, default="curved",
                    help="rigid slip of the FMUs that carry the car (the other one is the shadow)")
    ap.add_argument("--cases", default="standard,worn", help="comma list of standard, worn")
    ap.add_argument("--worn-profile", default=None,
                    help="measured worn LMA profile (y, z mm, wheel profile frame) instead of the "
                         "simulated one of results/paper/")
    ap.add_argument("--host", choices=("auto", "compiled", "python"), default="auto",
                    help="the loop's host: the compiled one (target/release/wrw_vehicle, built when "
                         "missing; auto) or the Python loop (python)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--level", choices=("low", "high"), default="low")
    ap.add_argument("--band", default="1:150")
    ap.add_argument("--irregularity-file", default=None, help="measured irregularity CSV")
    ap.add_argument("--contact-model", default=None, help="FMU contactModel (default: the FMU's, RNHM)")
    ap.add_argument("--fmu", default=str(cosim.DEFAULT_FMU))
    ap.add_argument("--fmu-param", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--checkpoints", type=int, default=20, help="wear read-outs along the run")
    ap.add_argument("--flange-substeps", type=int, default=16,
                    help="while a wheel touches its flange (two patches, or a contact angle above "
                         "0.15 rad) and for 20 steps after, substeps h/n (default 16; 1: none)")
    ap.add_argument("--refine", type=int, default=4,
                    help="a step an FMU refuses (e.g. a hard flange contact) is repeated from 10 steps "
                         "back with h/refine, then h/refine², down to h/64 (1: no retry; default 4)")
    ap.add_argument("--settle", type=float, default=100.0, help="m before the wear and the statistics count (default 100)")
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                    help="parallel processes (one per wheel type; default 2)")
    ap.add_argument("--progress", type=float, default=30.0, help="s between progress lines")
    ap.add_argument("--out", default=str(ROOT / "results" / "vehicle" / "wear"))
    ap.add_argument("--img", default=None,
                    help="where the PNGs go as well (docs/img/vehicle for the documentation)")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--step-study", action="store_true",
                    help="instead: the first case at h, h/2 and h/4 (--distance each), forces and "
                         "wear per km compared (step_study_wear.csv)")
    ap.add_argument("--levels", type=int, default=3, choices=(2, 3),
                    help="step study: h and h/2 (2) or h, h/2 and h/4 (3, default)")
    ap.add_argument("--sampling-study", action="store_true",
                    help="instead: the shadow FMUs with the DRIVE's rigid slip, stepped every "
                         "--shadow-every steps, against the drive FMUs stepped every step")
    return ap.parse_args(argv)


# ------------------------------------------------------------------------------------ one case
def case_profiles(args) -> dict:
    """{key: (label, wheelProfile value)} of the wheel types to run."""
    # the FMU reads a relative profile path from its resources folder only: hand it an absolute one
    worn = os.path.abspath(args.worn_profile) if args.worn_profile else None
    if worn:
        worn_label = "worn LMA (measured file)"
    else:
        worn = str(CAMPAIGN_WORN)
        worn_label = "worn LMA (the campaign's, 83 000 km)"
    allc = {"standard": ("standard LMA", "LMA"), "worn": (worn_label, worn)}
    keys = [k.strip() for k in args.cases.split(",") if k.strip()]
    for k in keys:
        if k not in allc:
            raise SystemExit(f"unknown case {k!r} (standard, worn)")
    if "worn" in keys and not Path(allc["worn"][1]).is_file():
        raise SystemExit(f"no worn profile at {allc['worn'][1]}: run `.venv/bin/python "
                         "-m wheelrailwear.evolution_report` after a campaign, or give --worn-profile")
    return {k: allc[k] for k in keys}


def build_track(args, length: float, ramp_start: float):
    if args.irregularity_file:
        return irr.read_measured(args.irregularity_file, ramp=20.0, ramp_start=ramp_start)
    lo, hi = (float(v) for v in args.band.split(":"))
    return irr.generate_german(length, seed=args.seed, level=args.level, wl_min=lo, wl_max=hi,
                               ramp=20.0, ramp_start=ramp_start)


def fmu_parameters(args, wheel: str, slip: str) -> dict:
    pars = cosim.default_fmu_parameters(slip, args.contact_model)
    pars["wheelProfile"] = wheel
    return cosim.apply_fmu_params(pars, args.fmu_param)


def run_case(key: str, label: str, wheel: str, args) -> dict:
    """One wheel type: the co-simulation with drive and shadow FMUs; returns the histories and
    statistics (a plain dict, picklable)."""
    log = lambda msg: print(msg, flush=True)  # noqa: E731
    speed = 300 / 3.6
    params = VehicleParams()
    if args.distance <= 2 * args.settle:
        raise SystemExit(f"--distance must exceed twice the settling distance ({args.settle} m)")
    cfg = cosim.RunConfig(speed=speed, distance=args.distance, step=args.step,
                          shadow_every=args.shadow_every, checkpoint_first_m=args.settle,
                          refine=args.refine, flange_substeps=args.flange_substeps,
                          checkpoint_every_m=(args.distance - args.settle) / max(1, args.checkpoints),
                          progress_every=args.progress,
                          record_every=max(1, int(round(args.distance / speed / args.step / 20000))))
    ramp_start = cfg.x_start + float(VehicleModel(params).ws_x.max()) + 1.0
    track = build_track(args, cfg.x_start + args.distance + 15.0, ramp_start)
    same = getattr(args, "shadow_same_slip", False)
    shadow_slip = args.drive_slip if same else [s for s in SLIPS if s != args.drive_slip][0]
    name_d, name_s = ("drive", "shadow") if same else (args.drive_slip, shadow_slip)
    if getattr(args, "host", "python") in ("auto", "compiled"):
        return run_case_compiled(key, label, wheel, args, cfg, track, params, speed, shadow_slip, name_d, name_s, log)
    units, desc, clean_a = cosim.make_contacts("fmu", args.fmu, fmu_parameters(args, wheel, args.drive_slip), log)
    shadows, _, clean_b = cosim.make_contacts("fmu", args.fmu, fmu_parameters(args, wheel, shadow_slip), log)
    if not all(u.has_wear for u in units):
        raise RuntimeError(f"{args.fmu}: this FMU has no wear outputs (S.wearDepth[i])")
    history = []

    def checkpoint(sim, run_m, settle=False):
        history.append({"run_m": run_m, "settle": settle,
                        name_d: np.array([u.wear_depth() for u in sim.units]),
                        name_s: np.array([u.wear_depth() for u in sim.shadows]),
                        "tgamma_" + name_d: sim.tgamma_sum.copy(),
                        "tgamma_" + name_s: sim.tgamma_sum_shadow.copy()})

    log(f"[{key}] {label}: {args.distance:.0f} m, step {args.step * 1e3:g} ms, drive {args.drive_slip}, "
        f"shadow {shadow_slip} every {args.shadow_every} step(s); {track.source}")
    try:
        sim = cosim.CoSimulation(units, track, cfg, params, log=log, shadows=shadows,
                                 on_checkpoint=lambda sim_, m_: checkpoint(sim_, m_, not history),
                                 name=key)
        res = sim.run()
        if res.info["failure"] is None and (not history or history[-1]["run_m"] < res.info["distance_m"] - 1):
            checkpoint(sim, res.info["distance_m"])
        grid = units[0].wear_grid
    finally:
        clean_a()
        clean_b()
    return _case_result(key, label, wheel, args, res, history, grid, desc, track, speed, params, shadow_slip)


def _case_result(key, label, wheel, args, res, history, grid, desc, track, speed, params, shadow_slip):
    stats = run_statistics(res, speed, args.settle, params.static_wheel_load)
    return {"key": key, "label": label, "wheel": wheel, "grid": grid, "history": history,
            "timing": res.timing, "failure": res.info["failure"], "distance_m": res.info["distance_m"],
            "refinements": res.info["refinements"], "flange_episodes": res.info["flange_episodes"],
            "substeps": res.info["substeps"],
            "status_or": res.info["status_or"], "stats": stats, "contact": desc,
            "track": {"source": track.source, **track.info}, "drive_slip": args.drive_slip,
            "shadow_slip": shadow_slip, "step": args.step, "shadow_every": args.shadow_every}


def run_case_compiled(key, label, wheel, args, cfg, track, params, speed, shadow_slip, name_d, name_s, log) -> dict:
    """`run_case` on the compiled host (docs/vehicle-run.md §8): the same run, checkpoints renamed
    to the slips' names."""
    from . import compiled

    log(f"[{key}] {label}: {args.distance:.0f} m, step {args.step * 1e3:g} ms, drive {args.drive_slip}, "
        f"shadow {shadow_slip} every {args.shadow_every} step(s), compiled host; {track.source}")
    res, hist = compiled.run_compiled(track, cfg, fmu_parameters(args, wheel, args.drive_slip),
                                      fmu_parameters(args, wheel, shadow_slip), fmu_path=args.fmu,
                                      params=params, log=log, name=key)
    history = [{"run_m": h["run_m"], "settle": h["settle"], name_d: h["drive"], name_s: h["shadow"],
                "tgamma_" + name_d: h["tgamma_drive"], "tgamma_" + name_s: h["tgamma_shadow"]}
               for h in hist]
    grid = res.info.get("wear_grid")
    desc = f"WheelRailWear FMU {args.fmu} on the compiled host (target/release/wrw_vehicle, RK4)"
    return _case_result(key, label, wheel, args, res, history, grid, desc, track, speed, params, shadow_slip)


def run_statistics(res, speed, settle_m, static_load) -> dict:
    """Wheel loads, lateral motion relative to the track, flange proximity, Y/Q."""
    t = res.col("t")
    w = t * speed >= min(settle_m, 0.5 * t[-1] * speed)
    loads = np.array([res.col(f"ws{j}.load.{s}")[w] for j in range(1, N_WS + 1) for s in ("left", "right")])
    fz = np.array([res.col(f"ws{j}.Fz.{s}")[w] for j in range(1, N_WS + 1) for s in ("left", "right")])
    fy = np.array([res.col(f"ws{j}.Fy.{s}")[w] for j in range(1, N_WS + 1) for s in ("left", "right")])
    yrel = np.array([res.col(f"ws{j}.yrel")[w] for j in range(1, N_WS + 1)])
    rail = np.array([res.col(f"ws{j}.railDy.{s}")[w] for j in range(1, N_WS + 1) for s in ("left", "right")])
    return {"rail_deflection_rms_mm": float(1e3 * np.sqrt(np.mean(rail ** 2))),
            "rail_deflection_max_mm": float(1e3 * np.abs(rail).max()),"wheel_load_mean_N": float(loads.mean()),
            "wheel_load_mean_rel_static": float(loads.mean() / static_load - 1),
            "wheel_load_mean_per_wheel_N": loads.mean(axis=1).tolist(),
            "fmu_Fz_mean_N": float(fz.mean()),
            "wheel_load_dynamic_rms_N": float(np.sqrt(np.mean((loads - static_load) ** 2))),
            "yrel_rms_mm": (1e3 * yrel.std(axis=1)).tolist(),
            "yrel_max_mm": (1e3 * np.abs(yrel).max(axis=1)).tolist(),
            "time_beyond_7mm_percent": float(100 * np.mean(np.abs(yrel) > 0.007)),
            "YQ_max": float(np.max(np.abs(fy) / np.maximum(loads, 1.0))),
            "Fy_rms_N": [float(np.sqrt(np.mean((fy[2 * j] + fy[2 * j + 1]) ** 2))) for j in range(N_WS)],
            "car_ay_rms": float(np.std(res.col("car.ay")[w])),
            "rows": int(w.sum())}


# ------------------------------------------------------------------------------------ analysis
def wheel_mean(depth: np.ndarray) -> np.ndarray:
    """Mean over the 8 wheels of (4, 2, n) depths (left and right mirror each other)."""
    return depth.reshape(-1, depth.shape[-1]).mean(axis=0)


def per_km(h: dict, slip: str, base: dict | None = None) -> np.ndarray:
    """Mean wheel wear per km (m/km) between the checkpoint `base` (the end of the settling
    distance: the irregularity fades in over the first metres) and the checkpoint h."""
    if base is None:
        return wheel_mean(h[slip]) / (h["run_m"] / 1000.0)
    return wheel_mean(h[slip] - base[slip]) / ((h["run_m"] - base["run_m"]) / 1000.0)


def baseline(case: dict) -> dict | None:
    """The checkpoint at the end of the settling distance (the first one), if there is a later one."""
    hist = case["history"]
    return hist[0] if len(hist) > 1 and hist[0].get("settle") else None


def measured(case: dict) -> list:
    """The checkpoints after the settling one."""
    hist = case["history"]
    return hist[1:] if baseline(case) is not None else hist


def convergence(case: dict) -> dict:
    """The wear per km after L/2 against L (the checkpoint nearest L/2), for both slips: the largest
    difference over the grid relative to the peak, the change of the peak and of the worn area."""
    hist, b0 = measured(case), baseline(case)
    if len(hist) < 2:
        return {}
    last = hist[-1]
    x0 = b0["run_m"] if b0 else 0.0
    half = min(hist[:-1], key=lambda h: abs(h["run_m"] - x0 - 0.5 * (last["run_m"] - x0)))
    out = {"L_m": last["run_m"] - x0, "half_m": half["run_m"] - x0, "from_m": x0}
    for slip in SLIPS:
        a, b = per_km(half, slip, b0), per_km(last, slip, b0)
        peak = b.max()
        out[slip] = {"max_diff_rel_peak": float(np.abs(a - b).max() / peak) if peak > 0 else None,
                     "peak_change": float(a.max() / peak - 1) if peak > 0 else None,
                     "area_change": float(a.sum() / b.sum() - 1) if b.sum() > 0 else None}
    # the spread between the four wheelsets (each the mean of its two wheels)
    for slip in SLIPS:
        ws = (last[slip] - (b0[slip] if b0 else 0.0)).mean(axis=1)  # (4, n)
        peaks = ws.max(axis=1)
        out[slip]["wheelset_peak_spread"] = float((peaks.max() - peaks.min()) / peaks.mean()) if peaks.mean() > 0 else None
    return out


def fig5_numbers(case: dict) -> dict:
    """The 10 000 km wear of W_P and W_C and the paper's Fig. 5 comparisons."""
    last, b0 = measured(case)[-1], baseline(case)
    y = 1e3 * np.asarray(case["grid"][0])          # mm, y_p of the left wheel (= right, mirrored)
    km = (last["run_m"] - (b0["run_m"] if b0 else 0.0)) / 1000.0
    wp = per_km(last, "plane", b0) * TARGET_KM * 1e3    # m/km → mm at 10 000 km
    wc = per_km(last, "curved", b0) * TARGET_KM * 1e3
    tread = y > TREAD_FROM_MM
    tot = wp.sum()
    # the wear band: where W_P + W_C exceeds 5 % of its peak; split at its wear-weighted centre
    s = wp + wc
    band = s > 0.05 * s.max() if s.max() > 0 else np.zeros_like(s, bool)
    yc = float((y * s)[band].sum() / s[band].sum()) if band.any() else float("nan")
    flange_side = band & (y < yc)
    field_side = band & (y >= yc)
    d = wc - wp
    res = {"y_mm": y, "W_P_mm": wp, "W_C_mm": wc,
           "peak_W_P_mm": float(wp.max()), "peak_W_C_mm": float(wc.max()),
           "y_peak_W_P_mm": float(y[np.argmax(wp)]), "y_peak_W_C_mm": float(y[np.argmax(wc)]),
           "tread_max_W_P_mm": float(wp[tread].max()), "tread_max_W_C_mm": float(wc[tread].max()),
           "flange_region_max_W_C_mm": float(wc[~tread].max()) if (~tread).any() else 0.0,
           "area_ratio_C_over_P": float(wc.sum() / tot) if tot > 0 else float("nan"),
           "mean_abs_diff_rel": float(np.abs(d).sum() / tot) if tot > 0 else float("nan"),
           "band_mm": [float(y[band].min()), float(y[band].max())] if band.any() else None,
           "band_centre_mm": yc,
           "flange_side_diff_rel": float(d[flange_side].sum() / wp[flange_side].sum()) if flange_side.any() and wp[flange_side].sum() > 0 else float("nan"),
           "field_side_diff_rel": float(d[field_side].sum() / wp[field_side].sum()) if field_side.any() and wp[field_side].sum() > 0 else float("nan"),
           "distance_m": 1000.0 * km, "from_m": b0["run_m"] if b0 else 0.0,
           "scale_to_10000km": TARGET_KM / km}
    tm = res["tread_max_W_C_mm"]
    res["ratio_to_measured"] = [tm / MEASURED_MM[1], tm / MEASURED_MM[0]]
    return res


def findings(f: dict) -> list:
    """Verdicts on the paper's Fig. 5 statements (standard, worn: fig5_numbers of each)."""
    rows = []
    std, worn = f.get("standard"), f.get("worn")
    if std:
        close = std["mean_abs_diff_rel"] < 0.15
        rows.append(("standard LMA: W_P and W_C close",
                     f"Σ|W_C − W_P| / Σ W_P = {std['mean_abs_diff_rel']:.3f}; W_C/W_P worn area "
                     f"{std['area_ratio_C_over_P']:.3f}", "reproduced" if close else "not reproduced"))
        sides = std["flange_side_diff_rel"] > 0 and std["field_side_diff_rel"] < 0
        rows.append(("standard LMA: W_C deeper near the flange, shallower far from it",
                     f"in the wear band {std['band_mm'][0]:.1f} … {std['band_mm'][1]:.1f} mm split at "
                     f"{std['band_centre_mm']:.1f} mm: flange side {100 * std['flange_side_diff_rel']:+.1f} %, "
                     f"field side {100 * std['field_side_diff_rel']:+.1f} %",
                     "reproduced" if sides else "not reproduced"))
    if worn:
        sides = worn["flange_side_diff_rel"] > 0 and worn["field_side_diff_rel"] < 0
        rows.append(("worn LMA: the same character (W_C deeper on the flange side, shallower on the field side)",
                     f"band {worn['band_mm'][0]:.1f} … {worn['band_mm'][1]:.1f} mm split at {worn['band_centre_mm']:.1f} mm: "
                     f"flange side {100 * worn['flange_side_diff_rel']:+.1f} %, field side {100 * worn['field_side_diff_rel']:+.1f} %",
                     "reproduced" if sides else "not reproduced"))
    if std and worn:
        larger = worn["mean_abs_diff_rel"] > std["mean_abs_diff_rel"]
        rows.append(("worn LMA: the W_P–W_C difference larger than the standard wheel's",
                     f"Σ|W_C − W_P| / Σ W_P: standard {std['mean_abs_diff_rel']:.3f}, worn {worn['mean_abs_diff_rel']:.3f}",
                     "reproduced" if larger else "not reproduced"))
    return rows


# ------------------------------------------------------------------------------------ output
def write_outputs(cases: dict, args, wall: float) -> dict:
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    f5 = {k: fig5_numbers(c) for k, c in cases.items() if c["history"]}
    conv = {k: convergence(c) for k, c in cases.items()}
    # fig5_wear.csv: one row per grid point
    keys = list(f5)
    with (out / "fig5_wear.csv").open("w") as fh:
        fh.write("# wear depth (mm) after 10 000 km, mean of the 8 wheels, scaled from the simulated "
                 "distance; y_p: lateral profile coordinate of the wheel (mm, negative toward the flange)\n")
        fh.write(",".join(["y_p_mm"] + [f"{k}_{s}" for k in keys for s in ("W_P_mm", "W_C_mm")]) + "\n")
        y = f5[keys[0]]["y_mm"]
        for i in range(y.size):
            fh.write(",".join([f"{y[i]:.4f}"] + [f"{f5[k][s][i]:.6e}" for k in keys for s in ("W_P_mm", "W_C_mm")]) + "\n")
    # the per-wheel depths and the histories
    for k, c in cases.items():
        np.savez_compressed(out / f"history_{k}.npz", grid=c["grid"],
                            run_m=np.array([h["run_m"] for h in c["history"]]),
                            plane=np.array([h["plane"] for h in c["history"]]),
                            curved=np.array([h["curved"] for h in c["history"]]))
        with (out / f"convergence_{k}.csv").open("w") as fh:
            fh.write("# wear per km of the mean wheel from the end of the settling distance to run_m\n")
            fh.write("run_m," + ",".join(f"{s}_peak_per_km_mm,{s}_area_per_km_mm2" for s in SLIPS) + "\n")
            b0 = baseline(c)
            for h in measured(c):
                row = [f"{h['run_m']:.1f}"]
                for s in SLIPS:
                    p = per_km(h, s, b0) * 1e3
                    row += [f"{p.max():.6e}", f"{p.sum():.6e}"]
                fh.write(",".join(row) + "\n")
    summary = {"args": vars(args), "wall_s": wall, "cases": {}}
    for k, c in cases.items():
        t = c["timing"]
        summary["cases"][k] = {
            "label": c["label"], "wheel": c["wheel"], "distance_m": c["distance_m"],
            "failure": c["failure"], "status_or": c["status_or"], "timing": t, "stats": c["stats"],
            "refinements": c.get("refinements", []), "flange_episodes": c.get("flange_episodes"),
            "substeps": c.get("substeps"),
            "contact": c["contact"], "track": c["track"], "convergence": conv.get(k),
            "fig5": {kk: v for kk, v in f5.get(k, {}).items() if not isinstance(v, np.ndarray)}}
    summary["findings"] = [{"finding": a, "ours": b, "verdict": v} for a, b, v in findings(f5)]
    with (out / "summary.json").open("w") as fh:
        json.dump(summary, fh, indent=1, default=float)
    if not args.no_plots:
        plot_fig5(f5, cases, out, args)
        plot_convergence(cases, out, args)
    return summary


def _save(fig, name, out: Path, args):
    fig.savefig(out / name, dpi=130)
    if args.img:
        Path(args.img).mkdir(parents=True, exist_ok=True)
        fig.savefig(Path(args.img) / name, dpi=130)


def plot_fig5(f5: dict, cases: dict, out: Path, args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(f5), figsize=(6.2 * len(f5), 4.3), squeeze=False)
    for ax, (k, f) in zip(axes[0], f5.items()):
        y = f["y_mm"]
        ax.plot(y, f["W_P_mm"], "--", color="tab:blue", lw=1.4, label="W_P (plane contact area)")
        ax.plot(y, f["W_C_mm"], "-", color="tab:red", lw=1.4, label="W_C (curved contact area)")
        s = f["W_P_mm"] + f["W_C_mm"]
        sel = s > 0.01 * s.max()
        if sel.any():
            lo, hi = y[sel].min(), y[sel].max()
            ax.set_xlim(lo - 5, hi + 5)
        ax.set_xlabel("lateral coordinate of the wheel profile y_p (mm; flange at negative y_p)")
        ax.set_ylabel("wear depth after 10 000 km (mm)")
        ax.set_title(f"({'ab'[list(f5).index(k)]}) {cases[k]['label']}", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    d = next(iter(cases.values()))
    km = next(iter(f5.values()))["distance_m"] / 1000 if f5 else 0.0
    fig.suptitle(f"the paper's Fig. 5 through the vehicle run: CRH2-type car, 300 km/h, {d['track'].get('spectrum', d['track']['source'])} (seed {d['track'].get('seed', '—')})\n"
                 f"{km:.2f} km simulated per wheel type (after {d['history'][0]['run_m']:.0f} m of settling), "
                 f"scaled to 10 000 km; mean of the 8 wheels", fontsize=8)
    fig.tight_layout()
    _save(fig, "fig5_wear_10000km.png", out, args)
    plt.close(fig)


def plot_convergence(cases: dict, out: Path, args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(cases), figsize=(6.2 * len(cases), 4.0), squeeze=False)
    for ax, (k, c) in zip(axes[0], cases.items()):
        hist, b0 = measured(c), baseline(c)
        if len(hist) < 2:
            continue
        y = 1e3 * np.asarray(c["grid"][0])
        x0 = b0["run_m"] if b0 else 0.0
        last = hist[-1]
        half = min(hist[:-1], key=lambda h: abs(h["run_m"] - x0 - 0.5 * (last["run_m"] - x0)))
        quarter = min(hist[:-1], key=lambda h: abs(h["run_m"] - x0 - 0.25 * (last["run_m"] - x0)))
        peak = per_km(last, "curved", b0).max()
        for h, ls in ((quarter, ":"), (half, "--"), (last, "-")):
            for slip, col in (("plane", "tab:blue"), ("curved", "tab:red")):
                ax.plot(y, per_km(h, slip, b0) / peak, ls, color=col, lw=1.0,
                        label=f"W_{slip[0].upper()} after {(h['run_m'] - x0) / 1000:.2f} km")
        s = per_km(last, "curved", b0)
        sel = s > 0.01 * s.max()
        if sel.any():
            ax.set_xlim(y[sel].min() - 5, y[sel].max() + 5)
        ax.set_xlabel("y_p (mm)")
        ax.set_ylabel("wear per km / peak of W_C per km after L")
        ax.set_title(f"convergence: {c['label']}", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, "wear_convergence.png", out, args)
    plt.close(fig)


def print_summary(summary: dict):
    print("== wear study summary")
    for k, c in summary["cases"].items():
        st, t, f = c["stats"], c["timing"], c["fig5"]
        print(f"[{k}] {c['label']}: {c['distance_m']:.0f} m" + (f" — STOPPED: {c['failure']}" if c["failure"] else ""))
        if c.get("flange_episodes") is not None:
            print(f"    flange contacts: {c['flange_episodes']} episodes followed with substeps "
                  f"({c['substeps']} substeps in all)")
        for r in c.get("refinements", []):
            print(f"    refused step at x = {r['x_m']:.1f} m, repeated with h/{r['substeps']} from "
                  f"{r['back_to_t']:.3f} s: {r['reason']}")
        print(f"    wheel loads: mean {st['wheel_load_mean_N'] / 1e3:.3f} kN ({100 * st['wheel_load_mean_rel_static']:+.3f} % "
              f"of 73.5 kN), dynamic RMS {st['wheel_load_dynamic_rms_N'] / 1e3:.2f} kN")
        print(f"    lateral motion rel. to the track: RMS {', '.join(f'{v:.2f}' for v in st['yrel_rms_mm'])} mm, "
              f"max {max(st['yrel_max_mm']):.2f} mm, beyond 7 mm {st['time_beyond_7mm_percent']:.3f} % of the time, "
              f"Y/Q max {st['YQ_max']:.3f}")
        if "rail_deflection_max_mm" in st:
            print(f"    rail lateral deflection: RMS {st['rail_deflection_rms_mm']:.3f} mm, "
                  f"max {st['rail_deflection_max_mm']:.3f} mm")
        if f:
            print(f"    10 000 km: peak W_P {f['peak_W_P_mm']:.4f} mm at {f['y_peak_W_P_mm']:.1f} mm, "
                  f"W_C {f['peak_W_C_mm']:.4f} mm at {f['y_peak_W_C_mm']:.1f} mm; tread max W_C "
                  f"{f['tread_max_W_C_mm']:.4f} mm = {f['ratio_to_measured'][0]:.2f} … {f['ratio_to_measured'][1]:.2f} × measured")
        cv = c["convergence"] or {}
        if cv:
            print(f"    convergence (per km, {cv['half_m']:.0f} m vs {cv['L_m']:.0f} m): "
                  + "; ".join(f"{s}: max diff {100 * cv[s]['max_diff_rel_peak']:.1f} % of peak, peak {100 * cv[s]['peak_change']:+.1f} %, "
                              f"area {100 * cv[s]['area_change']:+.1f} %" for s in SLIPS))
        tot = t["wall_s"]
        print(f"    run time {tot:.0f} s: drive FMUs {t['contact_s']:.0f} s ({100 * t['contact_s'] / tot:.0f} %), "
              f"shadow FMUs {t['shadow_s']:.0f} s ({100 * t['shadow_s'] / tot:.0f} %), vehicle ODE "
              f"{t['vehicle_ode_s']:.0f} s ({100 * t['vehicle_ode_s'] / tot:.0f} %), rest {t['other_s'] + t['checkpoint_s']:.0f} s; "
              f"{1e3 * t['contact_s'] / max(1, t['contact_calls']):.2f} ms per drive FMU step, "
              f"{1e3 * t['shadow_s'] / max(1, t['shadow_calls']):.2f} ms per shadow step")
    for r in summary["findings"]:
        print(f"  {r['verdict'].upper():15s} {r['finding']}: {r['ours']}")
    print(f"total wall time {summary['wall_s']:.0f} s")


def step_metrics(case: dict) -> dict:
    """The step study's metrics of a run: forces, loads, Tγ and the wear per km of both slips."""
    st, f = case["stats"], fig5_numbers(case)
    m = {"wheel_load_mean_N": st["wheel_load_mean_N"], "wheel_load_dynamic_rms_N": st["wheel_load_dynamic_rms_N"]}
    for j, v in enumerate(st["Fy_rms_N"]):
        m[f"ws{j + 1}.Fy_rms_N"] = v
    for j, v in enumerate(st["yrel_rms_mm"]):
        m[f"ws{j + 1}.yrel_rms_mm"] = v
    last, b0 = measured(case)[-1], baseline(case)
    for slip in SLIPS:
        tg = last["tgamma_" + slip] - (b0["tgamma_" + slip] if b0 else 0.0)
        duration = (last["run_m"] - (b0["run_m"] if b0 else 0.0)) / (300 / 3.6)
        m[f"Tgamma_mean_{slip}_N"] = float(tg.mean() / duration)   # Σ Tγ·h over the time run
    for key, slip in (("W_P_mm", "plane"), ("W_C_mm", "curved")):
        m[f"wear_{slip}_peak_per_10000km_mm"] = float(f[key].max())
        m[f"wear_{slip}_area_per_10000km_mm2"] = float(np.sum(f[key]))
    return m, f


def step_study(args) -> int:
    key, (label, wheel) = next(iter(case_profiles(args).items()))
    steps = [args.step, args.step / 2, args.step / 4][:args.levels]
    jobs = []
    for h in steps:
        a = argparse.Namespace(**vars(args))
        a.step, a.progress = h, args.progress
        jobs.append((f"{key}@{h * 1e3:g}ms", label, wheel, a))
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as ex:
        results = list(ex.map(_run_case_job, jobs))
    rows, profiles = [], []
    for r in results:
        print(f"    {r['key']}: {r['distance_m']:.0f} m, {r.get('flange_episodes', 0)} flange-contact episodes, "
              f"{len(r.get('refinements', []))} refused steps repeated")
        if r["failure"]:
            print(f"step study: the run {r['key']} stopped: {r['failure']}")
            return 3
        m, f = step_metrics(r)
        rows.append(m)
        profiles.append(f)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    keys = list(rows[0])
    rel = lambda a, b: abs(b / a - 1) if a else 0.0  # noqa: E731
    change = {k: [rel(rows[i][k], rows[i + 1][k]) for i in range(len(rows) - 1)] + [float("nan")] * (3 - len(rows))
              for k in keys}
    for slip, col in (("plane", "W_P_mm"), ("curved", "W_C_mm")):
        p = [q[col] for q in profiles]
        change[f"wear_{slip}_profile_max_diff_rel_peak"] = (
            [float(np.abs(p[i] - p[i + 1]).max() / p[i + 1].max()) for i in range(len(p) - 1)]
            + [float("nan")] * (3 - len(p)))
    with (out / "step_study_wear.csv").open("w") as fh:
        fh.write("metric," + ",".join(f"h={h * 1e3:g}ms" for h in steps) + ",change_h_to_h/2,change_h/2_to_h/4\n")
        for k in change:
            vals = ",".join(f"{r[k]:.7g}" for r in rows) if k in rows[0] else "," * (len(rows) - 1)
            fh.write(f"{k},{vals},{change[k][0]:.3e},{change[k][1]:.3e}\n")
    worst = max(c[0] for c in change.values())
    print(f"== step study ({label}, {args.distance:.0f} m, h = {', '.join(f'{h * 1e3:g}' for h in steps)} ms; "
          f"{time.perf_counter() - t0:.0f} s)")
    for k, c in change.items():
        print(f"    {k:44s} h→h/2 {100 * c[0]:7.3f} %   h/2→h/4 {100 * c[1]:7.3f} %")
    print(f"    worst change h→h/2: {100 * worst:.3f} % ({'< 2 %: converged' if worst < 0.02 else 'NOT below 2 %'})")
    for r in results:
        t = r["timing"]
        print(f"    {r['key']}: {t['wall_s']:.0f} s, {1e3 * t['contact_s'] / max(1, t['contact_calls']):.2f} ms per FMU step")
    with (out / "step_study_wear.json").open("w") as fh:
        json.dump({"steps_s": steps, "metrics": rows, "relative_change": change, "worst_h_to_h2": worst,
                   "timing": [r["timing"] for r in results], "distance_m": args.distance}, fh, indent=1, default=float)
    return 0


def sampling_study(args) -> int:
    """The shadows with the drive's own rigid slip, every --shadow-every steps: the wear they
    accumulate against the drive's (every step) on the same kinematics."""
    key, (label, wheel) = next(iter(case_profiles(args).items()))
    a = argparse.Namespace(**vars(args))
    a.shadow_same_slip = True
    r = run_case(key, label, wheel, a)
    last, b0 = measured(r)[-1], baseline(r)
    drive = last["drive"] - b0["drive"]
    shadow = last["shadow"] - b0["shadow"]
    dm, sm = wheel_mean(drive), wheel_mean(shadow)
    res = {"distance_m": r["distance_m"], "shadow_every": args.shadow_every, "step": args.step,
           "peak_ratio": float(sm.max() / dm.max()), "area_ratio": float(sm.sum() / dm.sum()),
           "max_diff_rel_peak": float(np.abs(sm - dm).max() / dm.max()),
           "timing": r["timing"]}
    print(f"== sampling study ({label}, {r['distance_m']:.0f} m, h = {args.step * 1e3:g} ms): shadows "
          f"({args.drive_slip}) every {args.shadow_every} steps against the drive FMUs every step: "
          f"peak ratio {res['peak_ratio']:.4f}, area ratio {res['area_ratio']:.4f}, largest difference "
          f"{100 * res['max_diff_rel_peak']:.2f} % of the peak")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with (out / f"sampling_study_every{args.shadow_every}.json").open("w") as fh:
        json.dump(res, fh, indent=1, default=float)
    return 0


def _run_case_job(job):
    key, label, wheel, args = job
    return run_case(key, label, wheel, args)


def main(argv=None) -> int:
    args = parse_args(argv)
    if not cosim.fmu_available(args.fmu):
        print(f"error: no FMU at {args.fmu} (bash fmu_build/build.sh)", file=sys.stderr)
        return 2
    if args.step_study:
        return step_study(args)
    if args.sampling_study:
        return sampling_study(args)
    profiles = case_profiles(args)
    t0 = time.perf_counter()
    jobs = [(k, lab, wheel, args) for k, (lab, wheel) in profiles.items()]
    if args.jobs > 1 and len(jobs) > 1:
        with ProcessPoolExecutor(max_workers=min(args.jobs, len(jobs))) as ex:
            results = list(ex.map(_run_case_job, jobs))
    else:
        results = [_run_case_job(j) for j in jobs]
    cases = {r["key"]: r for r in results}
    summary = write_outputs(cases, args, time.perf_counter() - t0)
    print_summary(summary)
    print(f"wrote {args.out}/fig5_wear.csv, summary.json, convergence_*.csv, history_*.npz"
          + ("" if args.no_plots else ", fig5_wear_10000km.png, wear_convergence.png"))
    return 3 if any(c["failure"] for c in cases.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
