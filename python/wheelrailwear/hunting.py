"""Linear stability (eigenvalue) analysis of the CRH2-type car against speed and conicity, with the
wheel–rail coefficients taken from the WheelRailWear FMU, and the linear lateral response to the
German low-interference alignment.

    .venv/bin/python examples/vehicle/hunting.py [--fmu PATH] [--out DIR] [--img DIR]

1. Contact coefficients from the FMU (prescribedLoad, 73.5 kN per wheel, 300 km/h, centred pose):
   Kalker's f11, f22 from the force change with ω and with the yaw angle, the gravitational
   stiffness from the lateral force change with y at zero creep, and the equivalent conicity from
   the rolling-radius difference, by harmonic linearisation (EN 15302 style) at amplitudes 0.5–8 mm,
   for the standard LMA and the worn LMA (simulated, results/paper/) on CHN60.
2. The linearised car (VehicleModel.eigen_speed: 23 DOFs, yaw dampers as linear Maxwell elements at
   their first-stage damping, linear creep, spin eliminated) for speeds 50–600 km/h: the least
   damping ratio, the critical speed (the lowest speed with an eigenvalue in the right half plane),
   at the study's conicities and over a conicity sweep — for the chosen parameters and for the
   groundwork's set (MPE2019 primary and yaw-damper values), which showed car-body hunting.
3. The linear random response: RMS of each wheelset's lateral displacement relative to the track
   for the German low-interference alignment (1–150 m) at 300 km/h, from the transfer function of
   the same linear model (the track enters through the conicity and gravitational terms).
Writes stability.json, stability_speed.csv, stability_conicity.csv, stability.png.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np


from . import cosim
from . import irregularity as irr
from .vehicle import N_WS, VehicleModel, VehicleParams

V300 = 300 / 3.6
SPEEDS_KMH = np.arange(50.0, 600.0 + 1e-9, 5.0)
CONICITIES = (0.02, 0.026, 0.03, 0.04, 0.05, 0.075, 0.1, 0.15, 0.2, 0.25, 0.3)


def groundwork_params() -> VehicleParams:
    """The groundwork's set: MPE2019's primary longitudinal stiffness and yaw dampers."""
    return dataclasses.replace(VehicleParams(), kp=(85e6, 15e6, 1.1e6), yaw_damper=(300e3, 20e3, 0.01),
                               yaw_damper_series=10e6)


# ------------------------------------------------------------------------------------ FMU coefficients
class Probe:
    """One FMU instance used as a function of the inputs (wearScale 0: nothing accumulates)."""

    def __init__(self, fmu: str, wheel: str):
        pars = cosim.default_fmu_parameters("curved")
        pars.update(wheelProfile=wheel, wearScale=0.0)
        units, self.desc, self.cleanup = cosim.make_contacts("fmu", fmu, pars, log=lambda *a: None)
        self.unit = units[0]
        self.t = 0.0
        self.r0 = 0.43

    def __call__(self, **kw) -> dict:
        u = {n: 0.0 for n in cosim.INPUT_NAMES}
        u.update({"speed": V300, "friction": 0.35, "load.left": 73.5e3, "load.right": 73.5e3})
        u["ws.omega"] = V300 / self.r0
        for k, v in kw.items():
            u[k.replace("__", ".")] = v
        out = self.unit.step(self.t, 1e-4, u)
        self.t += 1e-4
        return out


def _radius(o: dict, side: str) -> float:
    """N-weighted rolling radius of a wheel's patches."""
    n1, n2 = o.get(f"{side}.p1.N", 0.0), o.get(f"{side}.p2.N", 0.0)
    r1 = o.get(f"{side}.p1.rollingRadius", 0.0)
    return r1 if n2 <= 0 else r1  # p2 radius not read: the centred pose has one patch


def fmu_coefficients(fmu: str, wheel: str) -> dict:
    """f11, f22, gravitational stiffness, rolling radius and equivalent conicity of one wheel profile."""
    pr = Probe(fmu, wheel)
    try:
        # the centred rolling radius and the free-rolling ω
        o = pr()
        r_c = 0.5 * (o["left.p1.rollingRadius"] + o["right.p1.rollingRadius"])
        pr.r0 = r_c
        om = V300 / r_c
        # f11: dFx/dξ, ξ = (V − ω r)/V
        d = 1e-5 * om
        fa, fb = pr(ws__omega=om + d), pr(ws__omega=om - d)
        dxi = -2 * d * r_c / V300
        f11 = -((fa["left.Fx"] + fa["right.Fx"]) - (fb["left.Fx"] + fb["right.Fx"])) / dxi / 2
        # f22: dFy/dψ at zero lateral velocity: η = −ψ ⇒ ΣFy = 2 f22 ψ
        e = 2e-5
        fa, fb = pr(ws__omega=om, ws__yaw=e), pr(ws__omega=om, ws__yaw=-e)
        f22 = ((fa["left.Fy"] + fa["right.Fy"]) - (fb["left.Fy"] + fb["right.Fy"])) / (2 * e) / 2
        # gravitational stiffness and conicity from a lateral sweep at ω adjusted for free rolling
        amps = np.array([0.5, 1, 2, 3, 4, 5, 6, 7, 8]) * 1e-3
        ys = np.linspace(-9e-3, 9e-3, 73)
        dr = []
        kg_y, kg_f = [], []
        for y in ys:
            oo = pr(ws__omega=om, ws__y=y)
            dr.append(oo["left.p1.rollingRadius"] - oo["right.p1.rollingRadius"])
            if abs(y) <= 1.01e-3:
                kg_y.append(y)
                kg_f.append(oo["left.Fy"] + oo["right.Fy"])
        dr = np.array(dr)
        # the lateral force at zero lateral creep still carries the longitudinal-spin coupling;
        # at |y| ≤ 1 mm its slope is the gravitational stiffness (plus a small spin term)
        k_grav = -np.polyfit(kg_y, kg_f, 1)[0]
        lam_small = np.polyfit(ys[np.abs(ys) <= 1.01e-3], dr[np.abs(ys) <= 1.01e-3], 1)[0] / 2
        theta = np.linspace(0, 2 * np.pi, 721)[:-1]
        lam_eq = []
        for a in amps:
            yy = a * np.sin(theta)
            drr = np.interp(yy, ys, dr)
            lam_eq.append(float(np.mean(drr * np.sin(theta)) * 2 / a / 2))
        return {"wheel": wheel, "rolling_radius_m": float(r_c), "f11_N": float(f11), "f22_N": float(f22),
                "k_grav_N_per_m": float(k_grav), "conicity_small": float(lam_small),
                "amplitudes_mm": (amps * 1e3).tolist(), "conicity_equivalent": lam_eq,
                "contact": pr.desc}
    finally:
        pr.cleanup()


# ------------------------------------------------------------------------------------ linear analysis
def least_damped(model: VehicleModel, speed: float, lin: tuple) -> tuple:
    """(damping ratio, frequency Hz) of the least damped oscillatory mode, and the largest real part."""
    ev = model.eigen_speed(speed, *lin)
    osc = ev[np.abs(ev.imag) > 0.3]
    z = -osc.real / np.abs(osc)
    i = int(np.argmin(z))
    return float(z[i]), float(abs(osc[i].imag) / 2 / np.pi), float(ev.real.max())


def critical_speed(model: VehicleModel, lin: tuple, speeds=SPEEDS_KMH):
    """Lowest speed (km/h) with an unstable eigenvalue and the frequency there; None if stable."""
    for v in speeds:
        z, f, re = least_damped(model, v / 3.6, lin)
        if re > 1e-9:
            return float(v), f
    return None, None


def unstable_windows(model: VehicleModel, lin: tuple, speeds=SPEEDS_KMH) -> list:
    out, start = [], None
    for v in speeds:
        re = model.eigen_speed(v / 3.6, *lin).real.max()
        if re > 1e-9 and start is None:
            start = v
        elif re <= 1e-9 and start is not None:
            out.append([float(start), float(v)])
            start = None
    if start is not None:
        out.append([float(start), None])
    return out


def alignment_response(model: VehicleModel, speed: float, lin: tuple, level="low",
                       band=(1.0, 150.0), n=600) -> np.ndarray:
    """RMS (m) of each wheelset's lateral displacement relative to the track for the German
    alignment spectrum, from the linear model's transfer function (rail lateral displacement y_r
    enters as +k_grav·y_r on F_y and +2 f11 a λ/r0·y_r on M_z of each wheelset, delayed by its
    position)."""
    lam, f11, f22, r0, kg = lin
    p = model.p
    a = p.contact_half_distance
    nf = model.nf
    amat = state_matrix(model, speed, lin)
    b = np.zeros((amat.shape[0], N_WS))
    for j in range(N_WS):
        b[nf + model.i_ws_y[j], j] = kg / model.mass[model.free][model.i_ws_y[j]]
        b[nf + model.i_ws_yaw[j], j] = 2 * f11 * a * lam / r0 / model.mass[model.free][model.i_ws_yaw[j]]
    spec = irr.GermanSpectrum(level)
    om = np.geomspace(2 * np.pi / band[1], 2 * np.pi / band[0], n + 1)
    mid, dom = 0.5 * (om[1:] + om[:-1]), np.diff(om)
    s = spec.alignment(mid)
    eye = np.eye(amat.shape[0])
    var = np.zeros(N_WS)
    lag = (model.ws_x.max() - model.ws_x) / speed
    for o, d, sv in zip(mid, dom, s):
        w = speed * o
        u = np.exp(-1j * w * lag)
        x = np.linalg.solve(1j * w * eye - amat, b @ u)
        var += np.abs(x[model.i_ws_y] - u) ** 2 * sv * d
    return np.sqrt(var)


def state_matrix(model: VehicleModel, speed: float, lin: tuple) -> np.ndarray:
    """VehicleModel.state_matrix with lin = (conicity, f11, f22, r0, k_grav); [q, v, strokes]."""
    lam, f11, f22, r0, kg = lin
    return model.state_matrix(speed, lam, f11, f22, r0, kg)


def mode_table(model: VehicleModel, speed: float, lin: tuple, count=8) -> list:
    """The least damped oscillatory modes: frequency, damping ratio, the dominant coordinates."""
    amat = state_matrix(model, speed, lin)
    ev, vec = np.linalg.eig(amat)
    names = {}
    for b, bn in enumerate(("car", "bogie1", "bogie2")):
        for s in ("y", "z", "roll", "pitch", "yaw"):
            names[model.free_index[model.dof(b, s)]] = (bn, s)
    for j in range(N_WS):
        names[model.i_ws_y[j]] = (f"ws{j + 1}", "y")
        names[model.i_ws_yaw[j]] = (f"ws{j + 1}", "yaw")
    sel = [i for i in range(ev.size) if ev[i].imag > 0.3]
    sel.sort(key=lambda i: -ev[i].real / abs(ev[i]))
    rows = []
    for i in sel[:count]:
        x = vec[:model.nf, i]
        w = np.abs(x).copy()
        for idx, (bn, s) in names.items():   # rotations as displacements at a typical lever
            if s in ("yaw", "pitch"):
                w[idx] *= 8.75 if bn == "car" else 1.25
            elif s == "roll":
                w[idx] *= 1.5
        w /= w.max()
        top = sorted(((w[idx], f"{bn}.{s}") for idx, (bn, s) in names.items()), reverse=True)[:3]
        rows.append({"frequency_Hz": float(ev[i].imag / 2 / np.pi),
                     "damping_ratio": float(-ev[i].real / abs(ev[i])),
                     "dominant": [f"{n} {v:.2f}" for v, n in top]})
    return rows


# ------------------------------------------------------------------------------------ main
def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=str(cosim.DEFAULT_FMU))
    ap.add_argument("--worn-profile", default=str(cosim.ROOT / "docs" / "evolution" / "LMA" / "LMA_83000km.txt"))
    ap.add_argument("--out", default=str(cosim.ROOT / "results" / "vehicle" / "stability"))
    ap.add_argument("--img", default=None, help="where stability.png goes as well (docs/img/vehicle)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    wheels = {"standard LMA": "LMA"}
    if Path(args.worn_profile).is_file():
        wheels["worn LMA (simulated)"] = str(Path(args.worn_profile).resolve())
    coeff = {}
    for label, wheel in wheels.items():
        coeff[label] = fmu_coefficients(args.fmu, wheel)
        c = coeff[label]
        print(f"{label}: r = {1e3 * c['rolling_radius_m']:.3f} mm, f11 = {c['f11_N']:.4g} N, f22 = {c['f22_N']:.4g} N, "
              f"k_grav = {c['k_grav_N_per_m'] / 1e3:.1f} kN/m, conicity {c['conicity_small']:.4f} (small), "
              + ", ".join(f"{a:g} mm: {lam:.4f}" for a, lam in zip(c["amplitudes_mm"], c["conicity_equivalent"])))
    sets = {"chosen": VehicleParams(), "groundwork (MPE2019 primary/yaw damper)": groundwork_params()}
    result = {"coefficients": coeff, "sets": {}}
    std = coeff["standard LMA"]
    speed_rows = []
    for sname, p in sets.items():
        model = VehicleModel(p)
        entry = {"wheels": {}, "conicity_sweep": []}
        for label, c in coeff.items():
            for tag, lam in (("small amplitude", c["conicity_small"]), ("3 mm", c["conicity_equivalent"][3])):
                lin = (lam, c["f11_N"], c["f22_N"], c["rolling_radius_m"], c["k_grav_N_per_m"])
                z, f, _ = least_damped(model, V300, lin)
                vc, fc = critical_speed(model, lin)
                rms = alignment_response(model, V300, lin)
                entry["wheels"][f"{label}, {tag}"] = {
                    "conicity": lam, "zeta_300": z, "freq_300_Hz": f, "critical_speed_kmh": vc,
                    "critical_freq_Hz": fc, "unstable_windows_kmh": unstable_windows(model, lin),
                    "yrel_rms_lowinterference_mm": (1e3 * rms).tolist(),
                    "modes_300": mode_table(model, V300, lin)}
                for v in SPEEDS_KMH:
                    zz, ff, re = least_damped(model, v / 3.6, lin)
                    speed_rows.append((sname, f"{label}, {tag}", lam, v, zz, ff))
        for lam in CONICITIES:
            lin = (lam, std["f11_N"], std["f22_N"], std["rolling_radius_m"], std["k_grav_N_per_m"])
            vc, fc = critical_speed(model, lin)
            z, f, _ = least_damped(model, V300, lin)
            entry["conicity_sweep"].append({"conicity": lam, "critical_speed_kmh": vc, "critical_freq_Hz": fc,
                                            "unstable_windows_kmh": unstable_windows(model, lin),
                                            "zeta_300": z, "freq_300_Hz": f})
        result["sets"][sname] = entry
    # print
    for sname, e in result["sets"].items():
        print(f"== {sname}")
        for k, w in e["wheels"].items():
            print(f"  {k}: λ = {w['conicity']:.4f}: least damping at 300 km/h ζ = {w['zeta_300']:.3f} "
                  f"({w['freq_300_Hz']:.2f} Hz); unstable {w['unstable_windows_kmh'] or 'nowhere'} (50–600 km/h); "
                  f"linear y−y_track RMS on the low-interference alignment "
                  f"{', '.join(f'{v:.2f}' for v in w['yrel_rms_lowinterference_mm'])} mm")
        print("  conicity sweep (standard LMA's creep coefficients): "
              + "; ".join(f"{r['conicity']:g}: {r['unstable_windows_kmh'] or '—'} ζ300 {r['zeta_300']:.3f}"
                          for r in e["conicity_sweep"]))
    with (out / "stability.json").open("w") as fh:
        json.dump(result, fh, indent=1, default=float)
    with (out / "stability_speed.csv").open("w") as fh:
        fh.write("set,wheel,conicity,speed_kmh,least_damping_ratio,frequency_Hz\n")
        for r in speed_rows:
            fh.write(f"{r[0]},{r[1]},{r[2]:.5f},{r[3]:.0f},{r[4]:.5f},{r[5]:.4f}\n")
    with (out / "stability_conicity.csv").open("w") as fh:
        fh.write("set,conicity,critical_speed_kmh,critical_freq_Hz,zeta_300,freq_300_Hz\n")
        for sname, e in result["sets"].items():
            for r in e["conicity_sweep"]:
                fh.write(f"{sname},{r['conicity']},{r['critical_speed_kmh']},{r['critical_freq_Hz']},"
                         f"{r['zeta_300']:.5f},{r['freq_300_Hz']:.4f}\n")
    plot(result, speed_rows, out, args.img)
    return result


def plot(result, speed_rows, out: Path, img):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(12, 4.4))
    styles = {"chosen": "-", "groundwork (MPE2019 primary/yaw damper)": ":"}
    for sname in result["sets"]:
        for k in result["sets"][sname]["wheels"]:
            if not k.endswith("small amplitude"):
                continue
            rows = [r for r in speed_rows if r[0] == sname and r[1] == k]
            ax[0].plot([r[3] for r in rows], [r[4] for r in rows], styles[sname], lw=1.2,
                       label=f"{sname}: {k.replace(', small amplitude', '')} (λ = {rows[0][2]:.3f})")
    ax[0].axhline(0, color="k", lw=0.7)
    ax[0].axhline(0.05, color="grey", lw=0.7, ls="--")
    ax[0].axvline(300, color="grey", lw=0.7, ls="--")
    ax[0].set_xlabel("speed (km/h)")
    ax[0].set_ylabel("least damping ratio of the linearised car")
    ax[0].set_ylim(-0.1, 0.3)
    ax[0].legend(fontsize=7)
    ax[0].grid(alpha=0.3)
    for (sname, e), col in zip(result["sets"].items(), ("tab:blue", "tab:orange")):
        lam = np.array([r["conicity"] for r in e["conicity_sweep"]])
        vc = np.array([r["critical_speed_kmh"] if r["critical_speed_kmh"] is not None else np.nan
                       for r in e["conicity_sweep"]])
        ax[1].plot(lam, vc, styles[sname] + "o", ms=3, color=col, label=f"{sname}: lowest unstable speed")
        st = np.isnan(vc)
        if st.any():
            ax[1].plot(lam[st], np.full(st.sum(), 600.0), "^", color=col, ms=6,
                       label=f"{sname}: stable up to 600 km/h")
    ax[1].axhline(300, color="grey", lw=0.7, ls="--")
    ax[1].set_xlabel("equivalent conicity (creep coefficients of the standard LMA)")
    ax[1].set_ylabel("critical speed (km/h)")
    ax[1].set_ylim(0, 620)
    ax[1].legend(fontsize=7)
    ax[1].grid(alpha=0.3)
    fig.suptitle("linear stability of the CRH2-type car (creep coefficients and gravitational stiffness from the FMU)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(out / "stability.png", dpi=130)
    if img:
        Path(img).mkdir(parents=True, exist_ok=True)
        fig.savefig(Path(img) / "stability.png", dpi=130)
    plt.close(fig)


if __name__ == "__main__":
    main()
