#!/usr/bin/env python3
"""The paper's quasi-static study through the FMU (the README's main job).

Sun, Shi et al., "A Wheel Wear Prediction Model Based on the Wheel-Rail Rigid Slip Considering Curve
Contact Area": LMA and a worn LMA on CHN60, 73.5 kN per wheel, 300 km/h, straight track, lateral
shifts -6...6 mm (the paper's 2-mm steps and a 0.25-mm sweep), plane vs curved rigid slip:

  Fig. 1-2  the longitudinal rigid slip along the contact trace (standard / worn LMA)
  Fig. 3-4  the wear depth per wheel revolution against the wheel's lateral coordinate

Everything runs through target/fmu/WheelRailWear.fmu with fmpy. The worn LMA measured by the paper
(83 000 km) is not public: unless --worn-profile names a measured profile file, it is SIMULATED here
with the FMU itself (Gaussian lateral wander, profile updated every 10 000 km, 83 000 km), so the
worn-wheel findings are partly circular. The same run gives the tread wear per 10 000 km of a fixed
scenario against the measured 0.03-0.06 mm of Chinese high-speed wheels (Hou, Liu, Hu 2022).

Writes CSV files to --out (default results/paper), PNG files to --docs/img/paper, and
--docs/paper-study.md with the key numbers.

Usage: python examples/paper_study.py [--fmu PATH] [--out DIR] [--docs DIR] [--worn-profile FILE] [--quick]
"""
import argparse
import csv
import math
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

V = 300.0 / 3.6          # m/s
LOAD = 73_500.0          # N per wheel
R0 = 0.43                # m
MU = 0.3
#: The wear-evolution campaign's LMA at 83 000 km (python -m wheelrailwear.evolution_report), the
#: study's worn wheel unless --worn-profile or --worn-simulated says otherwise.
CAMPAIGN_WORN = os.path.join(ROOT, "docs", "evolution", "LMA", "LMA_83000km.txt")
SIGMA_WANDER = 0.002     # m, Gaussian lateral wander of the worn-wheel and measurement runs
MEASURED = (0.03, 0.06)  # mm per 10 000 km, Hou, Liu, Hu 2022


def need(module):
    try:
        return __import__(module)
    except ImportError:
        sys.exit(f"python package '{module}' is missing: run the README's main command (bash scripts/main.sh), which installs it in .venv")


np = need("numpy")
fmpy = need("fmpy")
need("wheelrailwear")  # the project's package (scripts/venv.sh puts it on the venv's path)
from wheelrailwear.fmu import Fmu as _Fmu  # noqa: E402  (the one fmpy wrapper of the studies)


def Fmu(path):
    """The extracted FMU (`wheelrailwear.fmu.Fmu`), or a clear exit when it is missing."""
    try:
        return _Fmu(path)
    except FileNotFoundError as e:
        sys.exit(str(e))


def base_params(wheel, rigid_slip, omega_mode, **extra):
    p = dict(wheelProfile=wheel, railProfile="CHN60", contactModel="RNHM", rigidSlip=rigid_slip, normalMode="prescribedLoad", omegaMode=omega_mode)
    p.update(extra)
    return p


def common_inputs():
    return {"speed": V, "ws.omega": V / R0, "friction": MU, "load.left": LOAD, "load.right": LOAD}


def gaussian_wander(step_mm=0.25, span_mm=8.0):
    ys = np.arange(-span_mm, span_mm + 1e-9, step_mm) * 1e-3
    w = np.exp(-0.5 * (ys / SIGMA_WANDER) ** 2)
    return ys, w / w.sum()


def run_wander(inst, distance_m, blocks, ys, w, side="left"):
    """Run `distance_m` in `blocks` equal parts, each a pass over the wander distribution: the step
    of shift y_k lasts w_k·block/V, so the FMU accumulates the wear of that distance at y_k."""
    block = distance_m / blocks
    for b in range(blocks):
        for y, wk in zip(ys, w):
            st = inst.step(wk * block / V, **{"ws.y": float(y)}, **common_inputs())
            if st != 0:
                sys.exit(f"FMU doStep failed at shift {y * 1e3:.2f} mm (status {st})")
    return inst.array(f"{side}.wearDepth") * 1e3  # mm


def smooth(v, ds, sigma):
    """Gaussian smoothing with the truncated kernel renormalised at the ends (as src/wear/update.rs)."""
    half = max(1, int(math.ceil(3 * sigma / ds)))
    k = np.exp(-0.5 * (np.arange(-half, half + 1) * ds / sigma) ** 2)
    num = np.convolve(v, k, mode="same")
    den = np.convolve(np.ones_like(v), k, mode="same")
    return num / den


def write_worn_profile(path, fmu_inst, depth_mm, grid_y_mm, unworn):
    """The simulated worn LMA: the unworn profile with the smoothed total depth removed along the
    normal on the wear grid, the unworn points elsewhere."""
    ux, uz = unworn
    # grid geometry: arc spacing and normals from the unworn profile at the grid's lateral points
    gz = np.interp(grid_y_mm, ux, uz)
    ds = np.hypot(np.diff(grid_y_mm), np.diff(gz)).mean()
    d = smooth(depth_mm, ds, 2.0)
    fade = max(1, int(math.ceil(3 * 2.0 / ds)))
    ramp = np.ones_like(d)
    ramp[:fade] = np.arange(fade) / fade
    ramp[-fade:] = np.arange(fade)[::-1] / fade
    d = d * ramp
    dz = np.gradient(gz, grid_y_mm)
    k = np.sqrt(1 + dz ** 2)
    wy = grid_y_mm + d * dz / k
    wz = gz - d / k
    lo, hi = grid_y_mm[0], grid_y_mm[-1]
    pts = [(y, z) for y, z in zip(ux, uz) if y < lo - 0.05] + list(zip(wy, wz)) + [(y, z) for y, z in zip(ux, uz) if y > hi + 0.05]
    with open(path, "w") as f:
        f.write("# LMA worn profile, SIMULATED with WheelRailWear (not measured): 83 000 km, Gaussian lateral wander\n")
        f.write(f"# sigma {SIGMA_WANDER * 1e3:.1f} mm, RNHM + curved rigid slip, Yang wear law, free rolling, 73.5 kN, 300 km/h,\n")
        f.write("# profile updated every 10 000 km (smoothing 2 mm); y, z in mm in the wheel profile frame\n")
        f.write("y_mm,z_mm\n")
        for y, z in pts:
            f.write(f"{y:.6f},{z:.6f}\n")
    return float(d.max())


def unworn_lma(wrw):
    import subprocess
    out = subprocess.run([wrw, "profile", "LMA", "--step", "0.1"], capture_output=True, text=True, check=True).stdout
    rows = [tuple(map(float, l.split(","))) for l in out.strip().splitlines()[1:]]
    # the curve runs from the flange back: keep the y-monotone part (past the flange top)
    ys = np.array([r[0] for r in rows])
    zs = np.array([r[1] for r in rows])
    i0 = int(np.argmin(ys))
    ys, zs = ys[i0:], zs[i0:]
    keep = np.concatenate([[True], np.diff(ys) > 1e-9])
    return ys[keep], zs[keep]


def sweep(fmu, wheel, shifts_mm, h=1e-3):
    """Plane (free rolling) and curved (at the plane's ω) at each shift: rigid slip on the trace,
    wear per revolution, patch extents and the initial contact point, left wheel."""
    plane = fmu.instance("plane", **base_params(wheel, "plane", "freeRolling"))
    curved = fmu.instance("curved", **base_params(wheel, "curved", "input"))
    grid = plane.array("wearGrid") * 1e3
    rows = []
    for y in shifts_mm:
        st = plane.step(h, **{"ws.y": y * 1e-3}, **common_inputs())
        if st != 0:
            sys.exit(f"FMU doStep failed at shift {y} mm (plane)")
        omega = plane.get("solved.omega")
        inputs = common_inputs()
        inputs["ws.omega"] = omega
        st = curved.step(h, **{"ws.y": y * 1e-3}, **inputs)
        if st != 0:
            sys.exit(f"FMU doStep failed at shift {y} mm (curved)")
        rev = 2 * math.pi / (abs(omega) * h) * 1e3  # increment (m) → depth per revolution (mm)
        rec = {"shift_mm": y, "omega": omega}
        for name, inst in (("plane", plane), ("curved", curved)):
            rec[f"slip_{name}"] = inst.array("left.rigidSlipLong")
            rec[f"wear_{name}"] = inst.array("left.wearIncrement") * rev
            rec[f"icp_{name}"] = inst.get("left.p1.yWheel") * 1e3
            rec[f"patches_{name}"] = inst.get("left.patches")
            rec[f"extent_{name}"] = [(inst.get(f"left.p{k}.yWheelMin") * 1e3, inst.get(f"left.p{k}.yWheelMax") * 1e3) for k in (1, 2)]
        rows.append(rec)
    plane.close()
    curved.close()
    return grid, rows


def save_sweep_csv(path, grid, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["shift_mm", "y_wheel_mm", "rigid_slip_plane", "rigid_slip_curved", "wear_per_rev_plane_mm", "wear_per_rev_curved_mm"])
        for r in rows:
            for i, y in enumerate(grid):
                w.writerow([f"{r['shift_mm']:.2f}", f"{y:.4f}", f"{r['slip_plane'][i]:.8e}", f"{r['slip_curved'][i]:.8e}", f"{r['wear_plane'][i]:.8e}", f"{r['wear_curved'][i]:.8e}"])


def findings(grid, rows, y_centre):
    """The paper's findings on one wheel (the same logic as tests/paper_findings.rs)."""
    out = {"icp": [], "lower": [], "position": [], "band": [], "rel": [], "abs_diff": 0.0, "total": 0.0}
    for r in rows:
        p, c = r["slip_plane"], r["slip_curved"]
        icp = r["icp_plane"]
        ic = int(np.argmin(np.abs(grid - icp)))
        scale = max(np.abs(p).max(), 1e-12)
        out["icp"].append((r["shift_mm"], p[ic], c[ic], abs(p[ic] - c[ic]) / scale))
        both = (p != 0) & (c != 0) & (np.abs(grid - icp) > 1.0)
        above = np.where(both & (c > p + 1e-9 * scale))[0]
        out["lower"].append((r["shift_mm"], len(above), int(both.sum())))
        wp, wc = r["wear_plane"], r["wear_curved"]
        tp, tc = wp.sum(), wc.sum()
        if tp <= 0:
            continue
        cen = float((wp * grid).sum() / tp)
        out["rel"].append(float(np.abs(wp - wc).sum() / tp))
        out["abs_diff"] += float(np.abs(wp - wc).sum())
        out["total"] += float(tp)
        if abs(r["shift_mm"]) >= 4 - 1e-9:
            out["position"].append((r["shift_mm"], cen, tc / tp, (cen < y_centre) == (tc > tp)))
        elif abs(r["shift_mm"]) <= 2 + 1e-9:
            near = float((wc - wp)[grid < cen].sum())
            far = float((wc - wp)[grid >= cen].sum())
            out["band"].append((r["shift_mm"], near, far, near > 0 and far < 0))
    return out


def plot_slip(path, grid, rows, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.8))
    cmap = plt.get_cmap("viridis")
    two = [r for r in rows if abs(r["shift_mm"] / 2 - round(r["shift_mm"] / 2)) < 1e-9]
    for k, r in enumerate(two):
        col = cmap(k / max(1, len(two) - 1))
        for name, ls in (("plane", "--"), ("curved", "-")):
            v = r[f"slip_{name}"]
            m = v != 0
            for a in ax:
                a.plot(grid[m], v[m] * 1e3, ls, color=col, lw=1.2, label=f"{r['shift_mm']:+.0f} mm {name}" if a is ax[0] else None)
        ic = int(np.argmin(np.abs(grid - r["icp_plane"])))
        ax[1].plot([grid[ic]], [r["slip_plane"][ic] * 1e3], "o", color=col, ms=4)
    for a in ax:
        a.set_xlabel("lateral coordinate on the wheel y_p (mm; flange at negative y_p)")
        a.set_ylabel("longitudinal rigid slip w_x (‰)")
        a.grid(alpha=0.3)
    ax[0].set_title("(a) global: solid curved, dashed plane")
    mid = [r for r in two if abs(r["shift_mm"]) < 1e-9] or two[len(two) // 2:len(two) // 2 + 1]
    if mid:
        r = mid[0]
        m = r["slip_plane"] != 0
        if m.any():
            ax[1].set_xlim(grid[m].min() - 0.5, grid[m].max() + 0.5)
            lo = min(r["slip_plane"][m].min(), r["slip_curved"][m].min()) * 1e3
            hi = max(r["slip_plane"][m].max(), r["slip_curved"][m].max()) * 1e3
            pad = 0.1 * (hi - lo + 1e-9)
            ax[1].set_ylim(lo - pad, hi + pad)
    ax[1].set_title(f"(b) enlarged at shift {mid[0]['shift_mm']:+.0f} mm (dot: initial contact point)" if mid else "(b)")
    ax[0].legend(fontsize=6, ncol=2)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_wear(path, grid, rows, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.8))
    cmap = plt.get_cmap("plasma")
    two = [r for r in rows if abs(r["shift_mm"] / 2 - round(r["shift_mm"] / 2)) < 1e-9]
    for k, r in enumerate(two):
        col = cmap(k / max(1, len(two) - 1))
        for name, ls in (("plane", "--"), ("curved", "-")):
            ax[0].plot(grid, r[f"wear_{name}"] * 1e6, ls, color=col, lw=1.2, label=f"{r['shift_mm']:+.0f} mm {name}")
            if abs(r["shift_mm"]) <= 2 + 1e-9:
                ax[1].plot(grid, r[f"wear_{name}"] * 1e6, ls, color=col, lw=1.2)
    for a in ax:
        a.set_xlabel("lateral coordinate on the wheel y_p (mm; flange at negative y_p)")
        a.set_ylabel("wear depth per revolution (nm)")
        a.grid(alpha=0.3)
    ax[0].set_xlim(-30, 40)
    ax[1].set_xlim(-30, 40)
    ax[0].set_title("(a) global: solid curved, dashed plane")
    ax[1].set_title("(b) enlarged: shifts −2…2 mm")
    small = [r for r in two if abs(r["shift_mm"]) <= 2 + 1e-9]
    if all(r["wear_plane"].max() <= 0 and r["wear_curved"].max() <= 0 for r in small):
        ax[1].text(0.5, 0.5, "no wear at |shift| ≤ 2 mm:\nthe patches adhere (free rolling)", transform=ax[1].transAxes, ha="center", va="center")
    ax[0].legend(fontsize=6, ncol=2)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def measurement_comparison(fmu, quick):
    """Tread wear per 10 000 km in the fixed scenario of tests/wear.rs, through the FMU, for both
    distance readings."""
    ys, w = gaussian_wander(0.25 if quick else 0.1)
    res = {}
    for reading in ("rolled", "slid"):
        inst = fmu.instance(f"measure_{reading}", **base_params("LMA", "curved", "freeRolling", wearDistance=reading))
        depth = run_wander(inst, 1e7, 1, ys, w)
        grid = inst.array("wearGrid") * 1e3
        inst.close()
        tread = grid > -20
        res[reading] = (float(depth[tread].max()), float(grid[tread][np.argmax(depth[tread])]))
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=os.path.join(ROOT, "target", "fmu", "WheelRailWear.fmu"))
    ap.add_argument("--wrw", default=os.path.join(ROOT, "target", "release", "wrw"))
    ap.add_argument("--out", default=os.path.join(ROOT, "results", "paper"))
    ap.add_argument("--docs", default=os.path.join(ROOT, "docs"))
    ap.add_argument("--worn-profile", help="a measured worn LMA profile file (y, z in mm, our wheel profile frame) instead of the campaign's")
    ap.add_argument("--worn-simulated", action="store_true",
                    help="the worn LMA from the quasi-static wander simulation (the study's earlier worn wheel) instead of the campaign's")
    ap.add_argument("--quick", action="store_true", help="coarser sweeps (for the tests)")
    a = ap.parse_args()
    # The FMU resolves a relative profile path against its own resources folder only (docs/fmu.md,
    # "Profile files"): every path handed to it, or built from one, is made absolute here.
    for k in ("fmu", "wrw", "out", "docs", "worn_profile"):
        if getattr(a, k):
            setattr(a, k, os.path.abspath(getattr(a, k)))
    t0 = time.time()
    os.makedirs(a.out, exist_ok=True)
    img = os.path.join(a.docs, "img", "paper")
    os.makedirs(img, exist_ok=True)
    fmu = Fmu(a.fmu)
    try:
        # --- the worn LMA
        worn_note = None
        if a.worn_profile:
            worn_path, worn_label, worn_depth = a.worn_profile, "worn LMA (measured file)", None
        elif os.path.isfile(CAMPAIGN_WORN) and not a.worn_simulated:
            from wheelrailwear import profile_metrics as pm

            worn_path = CAMPAIGN_WORN
            worn_depth = pm.max_depth_mm("LMA", worn_path)
            worn_label = "worn LMA (the wear-evolution campaign's, 83 000 km)"
            worn_note = ("The paper's measured worn LMA (83 000 km) is not public; this one is the model's own: the left wheel "
                         "of the wear-evolution campaign (docs/wear-evolution.md: the car co-simulated over straight track and "
                         "R 7000-12 000 m curves with irregularities, both wheels' profiles updated at every 0.1 mm of "
                         "smoothed depth, new irregularity seeds at every step, "
                         "interpolated to 83 000 km: docs/evolution/LMA/LMA_83000km.txt); largest depth {:.3f} mm. The worn-wheel "
                         "findings are therefore partly circular: the worn shape is what this model wears into the wheel. A measured "
                         "profile can be given with `--worn-profile FILE`; `--worn-simulated` gives the earlier quasi-static "
                         "wander wheel.").format(worn_depth)
        else:
            print("== simulating the worn LMA: 83 000 km with lateral wander (profile updates every 10 000 km)", flush=True)
            ys, w = gaussian_wander(0.5 if a.quick else 0.25)
            inst = fmu.instance("worn", **base_params("LMA", "curved", "freeRolling", profileUpdate="distance", profileUpdateDistance=1e7, wearSmoothing=0.002))
            distance, depth = 0.0, None
            for k, block in enumerate([1e7] * 8 + [3e6]):
                depth = run_wander(inst, block, 1, ys, w)
                distance += block
                print(f"   {distance / 1e3:8.0f} km: max depth {depth.max():.4f} mm", flush=True)
            grid = inst.array("wearGrid") * 1e3
            inst.close()
            worn_path = os.path.join(a.out, "LMA_worn_83000km_simulated.txt")
            worn_depth = write_worn_profile(worn_path, None, depth, grid, unworn_lma(a.wrw))
            worn_label = "worn LMA (simulated, 83 000 km)"
            worn_note = " The paper's measured worn LMA (83 000 km) is not public; this one is the model's own: Gaussian lateral wander σ = 2 mm, profile updated every 10 000 km (FMU `profileUpdate = distance`, smoothing 2 mm), 83 000 km; largest depth {:.3f} mm. The worn-wheel findings are therefore partly circular: the worn shape is what this model wears into the wheel. A measured profile can be given with `--worn-profile FILE`.".format(worn_depth)
        # --- the sweeps
        shifts = list(np.round(np.arange(-6.0, 6.0 + 1e-9, 1.0 if a.quick else 0.25), 4))
        results = {}
        for key, wheel, label in (("standard", "LMA", "standard LMA"), ("worn", worn_path, worn_label)):
            print(f"== sweep, {label}", flush=True)
            grid, rows = sweep(fmu, wheel, shifts)
            save_sweep_csv(os.path.join(a.out, f"sweep_{key}.csv"), grid, rows)
            centre = [r for r in rows if abs(r["shift_mm"]) < 1e-9][0]["icp_plane"]
            results[key] = (label, grid, rows, findings(grid, rows, centre))
        plot_slip(os.path.join(img, "fig1_rigid_slip_standard.png"), results["standard"][1], results["standard"][2], "Fig. 1: longitudinal rigid slip on the contact trace, standard LMA on CHN60 (left wheel)")
        plot_slip(os.path.join(img, "fig2_rigid_slip_worn.png"), results["worn"][1], results["worn"][2], f"Fig. 2: longitudinal rigid slip on the contact trace, {worn_label} on CHN60")
        plot_wear(os.path.join(img, "fig3_wear_standard.png"), results["standard"][1], results["standard"][2], "Fig. 3: wear depth per wheel revolution, standard LMA on CHN60 (left wheel)")
        plot_wear(os.path.join(img, "fig4_wear_worn.png"), results["worn"][1], results["worn"][2], f"Fig. 4: wear depth per wheel revolution, {worn_label} on CHN60")
        print("== measurement comparison (σ = 2 mm wander, 10 000 km, free rolling)", flush=True)
        meas = measurement_comparison(fmu, a.quick)
    finally:
        fmu.close()
    page = os.path.join(a.docs, "paper-study.md")
    write_page(page, results, meas, worn_label, worn_depth, worn_note, a, time.time() - t0)
    print_summary(a, img, page, results, meas, worn_path, worn_label, worn_depth, time.time() - t0)


def print_summary(a, img, page, results, meas, worn_path, worn_label, worn_depth, seconds):
    """The closing summary on the console: what was written where, and the study's headline numbers."""
    fs, fw = results["standard"][3], results["worn"][3]
    ag = lambda f: f["abs_diff"] / f["total"] if f["total"] > 0 else float("nan")
    pos = fs["position"] + fw["position"]
    L = ["", f"== the paper's study: done in {seconds:.0f} s" + (" (quick mode)" if a.quick else "")]
    written = os.path.dirname(worn_path) == a.out   # the simulated wheel is written there
    L.append(f"   CSV      {a.out}/sweep_standard.csv, sweep_worn.csv" + (f", {os.path.basename(worn_path)}" if written else ""))
    L.append(f"   worn LMA {worn_path}")
    L.append(f"   figures  {img}/fig1_rigid_slip_standard.png … fig4_wear_worn.png")
    L.append(f"   report   {page}")
    if worn_depth is not None:
        L.append(f"   {worn_label}: largest depth {worn_depth:.4f} mm")
    for key in ("standard", "worn"):
        rows = results[key][2]
        tp = sum(r["wear_plane"].sum() for r in rows)
        tc = sum(r["wear_curved"].sum() for r in rows)
        mx = max(r["wear_curved"].max() for r in rows)
        L.append(f"   {results[key][0]}: largest wear per revolution (curved) {mx * 1e6:.3f} nm, "
                 f"Σ curved / Σ plane over the sweep {tc / tp:.4f}" if tp > 0 else f"   {results[key][0]}: no wear")
    L.append("   plane–curved difference Σ|w_C − w_P| / Σ w_P: standard {:.3f}, worn {:.3f}".format(ag(fs), ag(fw)))
    L.append("   flange-side finding (|y| ≥ 4 mm, curved deeper toward the flange): {} of {} cases".format(sum(1 for *_, v in pos if v), len(pos)))
    for reading in ("rolled", "slid"):
        d, y = meas[reading]
        L.append(f"   tread wear per 10 000 km ({reading} reading): {d:.4g} mm at y_p = {y:.1f} mm (measured 0.03–0.06 mm)")
    print("\n".join(L), flush=True)


def write_page(path, results, meas, worn_label, worn_depth, worn_note, a, seconds):
    rel = lambda p: os.path.relpath(p, os.path.dirname(path))
    img = os.path.join(a.docs, "img", "paper")
    L = []
    L.append("# The paper's study, through the FMU")
    L.append("")
    L.append("Generated by `examples/paper_study.py` (the README's main command), run time {:.0f} s{}. Every number comes".format(seconds, " (quick mode)" if a.quick else ""))
    L.append("from `target/fmu/WheelRailWear.fmu` driven with fmpy; CSV files in `results/paper/`.")
    L.append("")
    L.append("**Set-up given by the paper**: LMA (standard, and a worn one measured after 83 000 km) on CHN60, a wheelset")
    L.append("on a straight line at constant speed with only its rolling velocity (no vertical, lateral, yaw or roll")
    L.append("motion), fixed rails, a constant normal force of 73.5 kN, lateral shifts −6…6 mm (2-mm steps in its")
    L.append("figures), the Yang et al. wear law (Eq. 2), the curved rigid slip of Eqs. 5–6; 300 km/h is the speed of")
    L.append("its vehicle run (the quasi-static study's speed is not stated).")
    L.append("")
    L.append("**Ours** (values the paper does not give): μ = 0.3; rail cant 1:40; gauge 1435 mm measured 16 mm below")
    L.append("the rail top; flange-back spacing 1353 mm; r₀ = 430 mm; E = 210 GPa, ν = 0.3, density 7800 kg/m³; 300 km/h")
    L.append("here too; the normal model RNHM (our reading, docs/models.md) with the tangential strip theory on 24 × 20")
    L.append("strips × elements (docs/models.md: the frictional work and the wear do not depend on it); a quasi-static")
    L.append("rigid wheelset (`normalMode = prescribedLoad`: z and roll solved for 73.5 kN per wheel); the rolled-distance")
    L.append("reading of Eq. 1; the mean-surface reading of Eq. 6 (`rigidSlip = curved`). **ω**: free rolling solved with")
    L.append("the plane rigid slip, and the curved run at that same ω (`omegaMode = input`): in the paper both local")
    L.append("contact analyses take the same global kinematics, so only the rigid-slip distribution differs. Free rolling")
    L.append("rather than ω = V/r₀: a wheelset without traction rolls freely; with ω = V/r₀ both wheels would carry the")
    L.append("common creepage (r̄ − r₀)/r₀ (4.6e-4 at the centre for LMA, whose contact sits at r = 429.80 mm), which")
    L.append("dominates the tread wear (about 6× in `tests/wear.rs`). Shown: the left wheel (its flange approaches for")
    L.append("positive shifts); the right wheel mirrors it.")
    L.append("")
    L.append(f"The worn wheel: **{worn_label}**." + ("" if worn_note is None else " " + worn_note.strip()))
    L.append("")
    for n, (key, fig) in enumerate([("standard", "fig1_rigid_slip_standard.png"), ("worn", "fig2_rigid_slip_worn.png")], 1):
        L.append(f"## Fig. {n}: longitudinal rigid slip on the contact trace, {results[key][0]}")
        L.append("")
        L.append(f"![Fig. {n}]({rel(os.path.join(img, fig))})")
        L.append("")
        f = results[key][3]
        L.append("| shift (mm) | plane at the initial contact point | curved there | difference / max\\|plane\\| | grid points where curved > plane (of those in both patches, > 1 mm from the point) |")
        L.append("|---|---|---|---|---|")
        lower = {s: (k, m) for s, k, m in f["lower"]}
        for s, p, c, d in f["icp"]:
            if abs(s / 2 - round(s / 2)) < 1e-9:
                k, m = lower[s]
                L.append(f"| {s:+.0f} | {p:.4e} | {c:.4e} | {d:.2e} | {k} of {m} |")
        tot_above = sum(k for _, k, _ in f["lower"])
        L.append("")
        L.append("Finding (paper): equal at the initial contact point, curved lower elsewhere — **{}** over all {} shifts of the sweep ({} grid points with curved above plane).".format("reproduced" if tot_above == 0 and max(d for *_, d in f["icp"]) < 0.02 else "not reproduced everywhere", len(f["icp"]), tot_above))
        L.append("")
    for n, (key, fig) in enumerate([("standard", "fig3_wear_standard.png"), ("worn", "fig4_wear_worn.png")], 3):
        L.append(f"## Fig. {n}: wear depth per wheel revolution, {results[key][0]}")
        L.append("")
        L.append(f"![Fig. {n}]({rel(os.path.join(img, fig))})")
        L.append("")
        rows = [r for r in results[key][2] if abs(r["shift_mm"] / 2 - round(r["shift_mm"] / 2)) < 1e-9]
        L.append("| shift (mm) | max depth plane (nm/rev) | max depth curved (nm/rev) | Σ curved / Σ plane |")
        L.append("|---|---|---|---|")
        for r in rows:
            tp, tc = r["wear_plane"].sum(), r["wear_curved"].sum()
            L.append("| {:+.0f} | {:.3f} | {:.3f} | {} |".format(r["shift_mm"], r["wear_plane"].max() * 1e6, r["wear_curved"].max() * 1e6, f"{tc / tp:.4f}" if tp > 0 else "no slip, no wear"))
        L.append("")
    fs, fw = results["standard"][3], results["worn"][3]
    pos = fs["position"] + fw["position"]
    ok2 = sum(1 for *_, v in pos if v)
    L.append("## The paper's findings")
    L.append("")
    L.append("| finding (paper) | ours | verdict |")
    L.append("|---|---|---|")
    L.append("| rigid slip: equal at the initial contact point, curved lower elsewhere | see Fig. 1–2 tables | {} |".format("reproduced" if all(k == 0 for _, k, _ in fs["lower"]) else "not everywhere on the standard LMA"))
    L.append("| curved wear deeper where the wear lies closer to the flange, shallower where it lies farther from it (\\|y\\| = 4, 6 mm: the paper's curved > plane for +4, +6, < for −6, −4) | {} of {} shifts with \\|y\\| ≥ 4 mm on both wheels: Σ curved / Σ plane {} | {} |".format(ok2, len(pos), ", ".join(f"{s:+.2f}: {q:.3f}" for s, _, q, _ in pos), "reproduced" if ok2 == len(pos) else "not in every case"))
    band = fs["band"] + fw["band"]
    L.append("| near the centre (\\|y\\| ≤ 2 mm): within the wear band, curved deeper on its flange side, shallower on its field side | {} | {} |".format("; ".join(f"{s:+.2f} mm: flange side {n:+.2e}, field side {f_:+.2e} mm/rev" for s, n, f_, _ in band) or "no wear near the centre (the patches adhere)", "as the paper in {} of {} shifts".format(sum(1 for *_, v in band if v), len(band)) if band else "—"))
    ag = lambda f: f["abs_diff"] / f["total"] if f["total"] > 0 else float("nan")
    ms, mw = np.mean(fs["rel"]) if fs["rel"] else float("nan"), np.mean(fw["rel"]) if fw["rel"] else float("nan")
    L.append("| the worn wheel's plane–curved difference larger than the standard wheel's | Σ over all shifts of Σ\\|w_C − w_P\\| / Σ w_P: standard {:.3f}, worn {:.3f} (the per-shift mean of the same ratio, {:.3f} vs {:.3f}, is dominated by the shifts with almost no wear and not used) | {} |".format(ag(fs), ag(fw), ms, mw, "reproduced (partly circular: simulated worn wheel)" if ag(fw) > ag(fs) else "not reproduced"))
    L.append("")
    L.append("## Tread wear against measurement")
    L.append("")
    L.append("Fixed before looking at the result: straight track, 300 km/h, free rolling, no yaw, Gaussian lateral")
    L.append("wander σ = 2 mm, LMA on CHN60, 73.5 kN, RNHM + curved rigid slip, 10 000 km. Measured on Chinese")
    L.append("high-speed wheels: 0.03–0.06 mm per 10 000 km (Hou, Liu, Hu, Railway Sciences 2022, 384 wheels).")
    L.append("")
    L.append("| distance reading in Eq. 1 | tread wear per 10 000 km (mm) | at y_p (mm) | ratio to 0.06 … 0.03 mm |")
    L.append("|---|---|---|---|")
    for reading in ("rolled", "slid"):
        d, y = meas[reading]
        L.append(f"| {reading} | {d:.4g} | {y:.1f} | {d / MEASURED[1]:.3g} … {d / MEASURED[0]:.3g} |")
    L.append("")
    r_lo, r_hi = meas["rolled"][0] / MEASURED[1], meas["rolled"][0] / MEASURED[0]
    where = "within" if r_lo <= 1.0 <= r_hi else ("above" if r_lo > 1.0 else "below")
    L.append("The rolled reading (k is per metre rolled) lands {} the measured range (ratio {:.2f} … {:.2f}); the slid".format(where, r_lo, r_hi))
    L.append("reading is smaller by about the slip (≈ 1e-3) and far below the measurements. The scenario is quasi-static:")
    L.append("no curves or braking, but also no yaw — a wheelset held at a lateral offset without the yaw of its kinematic")
    L.append("oscillation carries the full ±Δr/(2r) creepage of the offset, more than the dynamic wander does; the vehicle")
    L.append("run (docs/vehicle-run.md) adds the dynamics.")
    L.append("")
    # --- what the converged wear changed (values of the previous model: FASTSIM on 20 x 20, run of 2026-12-12)
    fb = results["standard"][3]["band"] + results["worn"][3]["band"]
    L.append("## What the converged wear changed")
    L.append("")
    L.append("The previous model (FASTSIM on its default 20 × 20, the run of 2026-12-12) found almost no slip at the small")
    L.append("creepages of the tread (its slip zone is a trailing band thinner than an element, docs/models.md); the strip")
    L.append("theory's frictional work and wear do not depend on the grid and match exact CONTACT (docs/validation.md §8b).")
    L.append("The findings' metrics are those of the previous run, unchanged.")
    L.append("")
    L.append("| quantity | before (FASTSIM 20 × 20) | now | verdict changed? |")
    L.append("|---|---|---|---|")
    L.append("| tread wear per 10 000 km, rolled reading (measured 0.03–0.06 mm) | 0.0279 mm at y_p −3.1 mm (ratio 0.47–0.93) | {:.4f} mm at y_p {:.1f} mm (ratio {:.2f}–{:.2f}) | {} |".format(meas["rolled"][0], meas["rolled"][1], r_lo, r_hi, "yes: now above the measured range — the small-creepage slip FASTSIM missed wears the tread, and the quasi-static wander without yaw overstates the creepage" if r_lo > 1.0 else "no"))
    if worn_depth is not None:
        L.append("| the worn LMA after 83 000 km ({}), largest depth | 0.056 mm (quasi-static wander) | {:.3f} mm | (an input of the worn-wheel findings, not a finding) |".format(worn_label, worn_depth))
    L.append("| curved deeper toward the flange, shallower away (\|y\| ≥ 4 mm) | 36 of 36 | {} of {} | {} |".format(ok2, len(pos), "no" if ok2 == len(pos) else "yes"))
    L.append("| near the centre, the paper's within-band pattern | as the paper in 0 of 12 shifts (no slip at most) | as the paper in {} of {} shifts | yes: the centred patches now slip (FASTSIM found no slip at most of them); the per-shift detail is in the table above |".format(sum(1 for *_, v in fb if v), len(fb)))
    L.append("| the worn wheel's plane–curved difference larger (Σ\|w_C − w_P\|/Σ w_P) | 0.141 vs 0.718: reproduced | {:.3f} vs {:.3f}: {} | {} |".format(ag(fs), ag(fw), "reproduced" if ag(fw) > ag(fs) else "not reproduced", "no" if ag(fw) > ag(fs) else "yes"))
    L.append("")
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


if __name__ == "__main__":
    main()
