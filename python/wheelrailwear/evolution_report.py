"""The wear-evolution report's figures, tables and the 83 000 km wheel (docs/wear-evolution.md), from
the campaigns' outputs in docs/evolution/ (python -m wheelrailwear.campaign writes them).

The measures, fixed before the campaigns ran (docs/wear-evolution.md §4):

- **wear rate**: the vertical depth at the tape circle (y = 0, where the measurements of Hou, Liu,
  Hu 2022 read the tread wear) and the largest (normal) depth, each divided by the distance, per
  10 000 km — over the whole campaign and per update step;
- **wear band**: where the vertical depth is at least 10 % of its largest value: its ends, width and
  depth-weighted centroid (mm, profile frame: y = 0 the tape circle, y > 0 toward the field side),
  against the measured −25 … +25 mm about the rolling circle (Tao et al. 2017, CRH3 S1002CN,
  Wuhan–Guangzhou);
- **conicity** (EN 15302, 3 mm and 2 mm amplitude) and the flange measures against distance;
- **conicity conditioning** (fixed before it was computed, stop 21): at each 25 000 km milestone,
  the largest relative change of the 3 mm conicity when the profile is changed by a bump
  ±ε·exp(−(y − y_c)²/(2 s²)) with ε = 5 µm — the sampling scatter of one update step's depth, 5 %
  of 0.1 mm (§6b: two seed sets differ by 1–6 %) — s = 5 mm and y_c = −15, −10, …, +20 mm; and the
  conicity function γ_e(ŷ), ŷ = 0.5 … 6 mm. A change above 10 % means the convergence criterion on
  that conicity asks the profile to agree better than one step's sampling scatter;
- **convergence**: at 250 000 km — or, where a variant did not get there, at every distance where
  it and the base both made an update step — the largest depth and the 3 mm conicity of each
  variant against the base campaign, relative, against the 10 % criterion; beside it (ours, not the
  criterion) the RMS of the two profiles' vertical difference over y = −20 … +25 mm, its mean
  removed (the tread shape difference).

Usage: python -m wheelrailwear.evolution_report [--docs DIR]
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from . import cosim

ROOT = cosim.ROOT
BAND_FRACTION = 0.10
#: Lateral range (mm) of the depth curves: the tread and the flange flank (the flange back, a
#: vertical face at −70 mm, is not a graph one can difference vertically).
Y_RANGE = (-62.0, 62.0)
MEASURED_RATE = {"Hou, Liu, Hu 2022: Beijing–Shanghai, Wuhan–Guangzhou, Guiyang–Guangzhou": (0.030, 0.035),
                 "Hou, Liu, Hu 2022: Harbin–Dalian, Lanzhou–Xinjiang, Dandong–Dalian": (0.050, 0.060)}
MEASURED_BAND = (-25.0, 25.0)


# ------------------------------------------------------------------------------------ reading
def read_summary(path: Path) -> list[dict]:
    with path.open() as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def read_points(path: Path) -> np.ndarray:
    return np.loadtxt(path, delimiter=",", skiprows=1)


class Run:
    """One campaign's outputs (docs/evolution/<name>/)."""

    def __init__(self, path: Path):
        self.path = path
        self.name = path.name
        self.rows = read_summary(path / "summary.csv")
        self.rows_right = read_summary(path / "summary_right.csv")
        self.steps = json.loads((path / "steps.json").read_text()) if (path / "steps.json").is_file() else []
        self.profiles = {s: sorted((path / "profiles").glob(f"*_{s}.csv"),
                                   key=lambda p: int(p.name.split("_")[0])) for s in ("left", "right")}
        cfg = path / "config.json"
        self.config = json.loads(cfg.read_text()) if cfg.is_file() else None

    def km(self) -> np.ndarray:
        return np.array([r["distance_km"] for r in self.rows])

    def column(self, name: str, right: bool = False) -> np.ndarray:
        return np.array([r[name] for r in (self.rows_right if right else self.rows)])

    def at(self, name: str, km: float, right: bool = False) -> float:
        """A summary column interpolated linearly in distance."""
        return float(np.interp(km, self.km(), self.column(name, right)))

    def profile_at(self, km: float, side: str = "left") -> np.ndarray:
        """The profile at `km`: z interpolated linearly in distance between the two update steps
        around it, on the unworn profile's lateral points."""
        files = self.profiles[side]
        kms = self.km()
        unworn = read_points(files[0])
        y = unworn[:, 0]
        k = int(np.clip(np.searchsorted(kms, km), 1, len(kms) - 1))
        a, b = read_points(files[k - 1]), read_points(files[k])
        za, zb = np.interp(y, a[:, 0], a[:, 1]), np.interp(y, b[:, 0], b[:, 1])
        f = float(np.clip((km - kms[k - 1]) / max(kms[k] - kms[k - 1], 1e-12), 0.0, 1.0))
        return np.column_stack([y, za + f * (zb - za)])


# ------------------------------------------------------------------------------------ measures
def depth_curve(unworn: np.ndarray, worn: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Vertical depth (mm) of the worn profile below the unworn one at the lateral points y."""
    return np.interp(y, unworn[:, 0], unworn[:, 1]) - np.interp(y, worn[:, 0], worn[:, 1])


def band(y: np.ndarray, d: np.ndarray, fraction: float = BAND_FRACTION):
    """(lo, hi, width, centroid) of the region where d ≥ fraction · max d (mm)."""
    if d.max() <= 0:
        return (np.nan,) * 4
    sel = d >= fraction * d.max()
    lo, hi = float(y[sel].min()), float(y[sel].max())
    w = np.clip(d, 0.0, None)
    return lo, hi, hi - lo, float(np.sum(y * w) / np.sum(w))


def measures(run: Run, side: str = "left") -> list[dict]:
    """Per step: distance, depth at y = 0, largest depth, band, conicity."""
    files = run.profiles[side]
    rows = run.rows if side == "left" else run.rows_right
    unworn = read_points(files[0])
    y = np.arange(Y_RANGE[0], Y_RANGE[1] + 1e-9, 0.05)
    out = []
    for f, r in zip(files, rows):
        d = depth_curve(unworn, read_points(f), y)
        lo, hi, width, cen = band(y, d)
        out.append({"km": r["distance_km"], "depth_y0": float(np.interp(0.0, y, d)),
                    "max_depth": r["max_depth_mm"], "band_lo": lo, "band_hi": hi, "band_width": width,
                    "band_centroid": cen, "conicity_3mm": r["conicity_3mm"],
                    "conicity_2mm": r["conicity_2mm"], "sd": r["flange_thickness_mm"], "qr": r["qR_mm"],
                    "area": r["worn_area_mm2"]})
    return out


def rate_per_10k(m: list[dict], key: str) -> tuple[float, list[float]]:
    """The campaign's mean rate (mm per 10 000 km) and the rate of each step."""
    kms = np.array([x["km"] for x in m])
    v = np.array([x[key] for x in m])
    mean = float(v[-1] / kms[-1] * 1e4) if kms[-1] > 0 else float("nan")
    steps = list(np.diff(v) / np.maximum(np.diff(kms), 1e-12) * 1e4)
    return mean, steps


# ------------------------------------------------------------------------------------ figures
def figures(run: Run, out: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = run.profiles["left"]
    unworn = read_points(files[0])
    y = np.arange(Y_RANGE[0], Y_RANGE[1] + 1e-9, 0.05)
    kms = run.km()
    cmap = plt.get_cmap("viridis")
    fig, ax = plt.subplots(2, 1, figsize=(9, 8), sharex=True)
    for k, f in enumerate(files):
        p = read_points(f)
        c = cmap(kms[k] / max(kms[-1], 1.0))
        sel = (p[:, 0] >= Y_RANGE[0]) & (p[:, 0] <= Y_RANGE[1])
        ax[0].plot(p[sel, 0], p[sel, 1], color=c, lw=0.8)
        ax[1].plot(y, depth_curve(unworn, p, y), color=c, lw=0.9,
                   label=f"{kms[k]:.0f} km" if k % max(1, len(files) // 8) == 0 or k == len(files) - 1 else None)
    ax[0].set_ylabel("z (mm), profile frame")
    ax[0].set_ylim(-6, 30)
    ax[0].set_title(f"{run.name}: left wheel profile at each update step (colour: distance)")
    ax[1].axvspan(*MEASURED_BAND, color="0.9", zorder=0, label="measured wear band (Tao et al. 2017)")
    ax[1].set_xlabel("y (mm): tape circle 0, flange < 0, field side > 0")
    ax[1].set_ylabel("depth below the new profile (mm, vertical)")
    ax[1].legend(fontsize=7, ncol=2)
    ax[1].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "profiles.png", dpi=110)
    plt.close(fig)

    ml, mr = measures(run, "left"), measures(run, "right")
    fig, ax = plt.subplots(2, 2, figsize=(11, 7.5))
    for m, side, ls in ((ml, "left", "-"), (mr, "right", "--")):
        km = [x["km"] for x in m]
        ax[0, 0].plot(km, [x["max_depth"] for x in m], "C0" + ls, label=f"largest depth, {side}")
        ax[0, 0].plot(km, [x["depth_y0"] for x in m], "C1" + ls, label=f"depth at the tape circle, {side}")
        ax[0, 1].plot(km, [x["conicity_3mm"] for x in m], "C2" + ls, label=f"3 mm, {side}")
        ax[0, 1].plot(km, [x["conicity_2mm"] for x in m], "C3" + ls, label=f"2 mm, {side}")
        ax[1, 0].plot(km, [x["sd"] for x in m], "C4" + ls, label=f"Sd, {side}")
        ax[1, 0].plot(km, [x["qr"] for x in m], "C5" + ls, label=f"qR, {side}")
        ax[1, 1].plot(km, [x["band_lo"] for x in m], "C6" + ls, label=f"band ends, {side}")
        ax[1, 1].plot(km, [x["band_hi"] for x in m], "C6" + ls)
        ax[1, 1].plot(km, [x["band_centroid"] for x in m], "C7" + ls, label=f"centroid, {side}")
    xs = np.array([0.0, max(kms[-1], 1.0)])
    for (label, (lo, hi)), col in zip(MEASURED_RATE.items(), ("0.6", "0.8")):
        ax[0, 0].fill_between(xs, lo * xs / 1e4, hi * xs / 1e4, color=col, alpha=0.5,
                              label=f"measured tread wear {lo}–{hi} mm/10⁴ km")
    ax[1, 1].axhspan(*MEASURED_BAND, color="0.9", zorder=0, label="measured band")
    titles = ("wear depth (mm)", "equivalent conicity (EN 15302, on CHN60)",
              "flange measures (mm)", "wear band (10 % of the largest depth), y (mm)")
    for a, t in zip(ax.flat, titles):
        a.set_title(t, fontsize=10)
        a.set_xlabel("distance (km)")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle(f"{run.name}: wear evolution (ours: WheelRailWear campaign)")
    fig.tight_layout()
    fig.savefig(out / "measures.png", dpi=110)
    plt.close(fig)


# ------------------------------------------------------------------------------------ tables
def fmt(x, n=3):
    return "—" if x is None or (isinstance(x, float) and not np.isfinite(x)) else f"{x:.{n}f}"


def evolution_table(run: Run) -> list[str]:
    ml, mr = measures(run, "left"), measures(run, "right")
    L = ["| step | distance (km) | largest depth L / R (mm) | depth at y = 0 L / R (mm) | band L (mm) | "
         "centroid L (mm) | conicity 3 mm L / R | conicity 2 mm L | Sd L (mm) | qR L (mm) |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for k, (a, b) in enumerate(zip(ml, mr)):
        L.append(f"| {k} | {a['km']:.0f} | {fmt(a['max_depth'])} / {fmt(b['max_depth'])} | "
                 f"{fmt(a['depth_y0'])} / {fmt(b['depth_y0'])} | {fmt(a['band_lo'], 1)} … {fmt(a['band_hi'], 1)} | "
                 f"{fmt(a['band_centroid'], 1)} | {fmt(a['conicity_3mm'], 4)} / {fmt(b['conicity_3mm'], 4)} | "
                 f"{fmt(a['conicity_2mm'], 4)} | {fmt(a['sd'], 2)} | {fmt(a['qr'], 2)} |")
    return L


def rates(run: Run) -> dict:
    m = measures(run, "left")
    mean_y0, steps_y0 = rate_per_10k(m, "depth_y0")
    mean_max, steps_max = rate_per_10k(m, "max_depth")
    last = m[-1]
    return {"km": last["km"], "rate_y0": mean_y0, "rate_max": mean_max,
            "rate_y0_first": steps_y0[0] if steps_y0 else float("nan"),
            "rate_y0_last": steps_y0[-1] if steps_y0 else float("nan"),
            "rate_max_first": steps_max[0] if steps_max else float("nan"),
            "rate_max_last": steps_max[-1] if steps_max else float("nan"),
            "band": (last["band_lo"], last["band_hi"], last["band_width"], last["band_centroid"]),
            "conicity": (m[0]["conicity_3mm"], last["conicity_3mm"])}


#: Where the tread shape difference is taken (mm): the contact points' range for shifts of ±6 mm.
SHAPE_RANGE = (-20.0, 25.0)


def shape_difference(a: np.ndarray, b: np.ndarray) -> float:
    """RMS (mm) of the vertical difference of two profiles over SHAPE_RANGE, its mean removed: how
    far their shapes differ, whatever their depths (ours; not the criterion)."""
    y = np.arange(SHAPE_RANGE[0], SHAPE_RANGE[1] + 1e-9, 0.25)
    d = depth_curve(a, b, y)
    return float(np.std(d))


def convergence_table(base: Run, variants: list[tuple[str, Run]]) -> list[str]:
    """Each variant against the base at every distance where both made an update step (no
    interpolation between steps: a profile between two steps is not a result of either); both
    wheels, the criterion on all four changes."""
    L = ["| variant | at (km) | largest depth L / R: base; variant (mm) | change L / R | "
         "conicity 3 mm L / R: base; variant | change L / R | within 10 % | tread shape difference "
         "L / R (µm, ours) |",
         "|---|---|---|---|---|---|---|---|"]
    for label, v in variants:
        for km in v.km()[1:]:
            if not np.any(np.abs(base.km() - km) < 1.0):
                continue
            cells, ok = [], True
            for col, n in (("max_depth_mm", 3), ("conicity_3mm", 4)):
                b = [base.at(col, km, right) for right in (False, True)]
                w = [v.at(col, km, right) for right in (False, True)]
                ch = [(wi - bi) / bi for wi, bi in zip(w, b)]
                ok &= all(abs(c) <= 0.10 for c in ch)
                cells += [f"{b[0]:.{n}f} / {b[1]:.{n}f}; {w[0]:.{n}f} / {w[1]:.{n}f}",
                          f"{100 * ch[0]:+.1f} / {100 * ch[1]:+.1f} %"]
            k_b = int(np.argmin(np.abs(base.km() - km)))
            k_v = int(np.argmin(np.abs(v.km() - km)))
            shape = [shape_difference(read_points(base.profiles[s][k_b]), read_points(v.profiles[s][k_v]))
                     for s in ("left", "right")]
            L.append(f"| {label} | {km:.0f} | " + " | ".join(cells) + f" | {'yes' if ok else '**no**'} | "
                     f"{1e3 * shape[0]:.0f} / {1e3 * shape[1]:.0f} |")
    return L


def convergence_figure(base: Run, variants: list[tuple[str, Run]], out: Path):
    """Largest depth and 3 mm conicity (left wheel) against distance: the base and its variants."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for i, (label, r) in enumerate([(f"base ({setup_label(base)})", base)] + variants):
        ax[0].plot(r.km() * 1e-3, r.column("max_depth_mm"), f"C{i}-", lw=1.2, label=label)
        ax[1].plot(r.km() * 1e-3, r.column("conicity_3mm"), f"C{i}-", lw=1.0, marker=".", ms=3, label=label)
    ax[0].set_ylabel("largest depth, left wheel (mm)")
    ax[1].set_ylabel("equivalent conicity at 3 mm, left wheel")
    for a in ax:
        a.set_xlabel("distance (1000 km)")
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def refinements(runs: list[Run]) -> list[tuple[Run, Run, str]]:
    """Triples (u, v, what) of the convergence runs in which v refines u in one way only: half the
    update step on the same cases ("Halving the step again"), or twice the distance of every case
    at the same step ("Doubling the distance again"); the refinements beyond the base's own."""
    pairs = []
    for u in runs:
        for v in runs:
            a, b = u.config, v.config
            same_names = [c["name"] for c in a["cases"]] == [c["name"] for c in b["cases"]]
            if (a.get("step_depth_mm") and b.get("step_depth_mm")
                    and abs(b["step_depth_mm"] - 0.5 * a["step_depth_mm"]) < 1e-12
                    and a["cases"] == b["cases"]):
                pairs.append((u, v, "Halving the step again"))
            elif (a.get("step_depth_mm") == b.get("step_depth_mm") and a.get("step_km") == b.get("step_km")
                  and same_names and all(abs(cb["distance"] - 2.0 * ca["distance"]) < 1e-9
                                         for ca, cb in zip(a["cases"], b["cases"]))):
                pairs.append((u, v, "Doubling the distance again"))
    return pairs


def setup_label(run: Run) -> str:
    """A campaign's update step and distance per case, from its config.json."""
    c = run.config
    step = f"{c['step_depth_mm']} mm" if c.get("step_depth_mm") else f"{c['step_km']:.0f} km"
    return f"{step}, {c['cases'][0]['distance']:.0f} m per case"


def variant_label(base: Run, v: Run) -> str:
    """What a convergence variant changes against the base campaign, from their config.json."""
    a, b = base.config, v.config
    said = []
    if a.get("step_depth_mm") != b.get("step_depth_mm") or a.get("step_km") != b.get("step_km"):
        said.append(f"update step {b['step_depth_mm']} mm" if b.get("step_depth_mm")
                    else f"update step {b['step_km']:.0f} km")
    da = [c["distance"] for c in a["cases"]]
    db = [c["distance"] for c in b["cases"]]
    if da != db:
        said.append(f"{db[0]:.0f} m per case")
    if len(a["cases"]) != len(b["cases"]):
        said.append(f"{len(b['cases'])} cases")
    return ", ".join(said) or v.name


def derailments(run: Run) -> list[str]:
    """The cases that derailed (the campaign records them, docs/wear-evolution.md §1)."""
    rows = [(st["step"], st["distance_km"] - st["step_km"], c) for st in run.steps for c in st["cases"]
            if c.get("derailed")]
    if not rows:
        return [f"No case derailed in {len(run.steps)} steps.", ""]
    L = [f"Derailed cases ({len(rows)} of {sum(len(st['cases']) for st in run.steps)}; the profiles "
         "they ran on are those at the start of the step):", "",
         "| step | profiles of (km) | case | seed | x of the car centre (m) | wear counted over (m) |",
         "|---|---|---|---|---|---|"]
    for k, km, c in rows:
        L.append(f"| {k} | {km:.0f} | {c['case']} | {c.get('seed', '—')} | {c['derailed']['x_m']:.1f} | "
                 f"{c['rolled_m']:.0f} |")
    return L + [""]


#: The conditioning bump (mm): amplitude ε, width s, centres y_c (module docstring).
BUMP_EPS, BUMP_WIDTH, BUMP_CENTRES = 0.005, 5.0, tuple(np.arange(-15.0, 20.0 + 1e-9, 5.0))
AMPLITUDES = tuple(np.arange(0.5, 6.0 + 1e-9, 0.25))


def milestones(run: Run, every_km: float = 25_000.0) -> list[int]:
    """Indices of the update steps that end on a multiple of `every_km` (and step 0)."""
    km = run.km()
    return [k for k in range(len(km)) if abs(km[k] / every_km - round(km[k] / every_km)) * every_km < 1.0]


def conicity_conditioning(run: Run, tmp: Path, side: str = "left") -> list[dict]:
    """Per milestone: the 3 mm conicity, its largest relative change under the ±ε bumps (and where
    that bump sat) and the conicity function γ_e(ŷ) at AMPLITUDES (module docstring)."""
    from . import profile_metrics as pm

    out = []
    for k in milestones(run):
        pts = read_points(run.profiles[side][k])
        f = tmp / "conditioning.txt"
        write_profile(f, pts)
        curve = [pm.equivalent_conicity(str(f), "CHN60", a) for a in AMPLITUDES]
        g0 = curve[AMPLITUDES.index(3.0)]
        worst, at = 0.0, None
        for yc in BUMP_CENTRES:
            for sign in (1.0, -1.0):
                bump = sign * BUMP_EPS * np.exp(-0.5 * ((pts[:, 0] - yc) / BUMP_WIDTH) ** 2)
                write_profile(f, np.column_stack([pts[:, 0], pts[:, 1] + bump]))
                ch = (pm.equivalent_conicity(str(f), "CHN60", 3.0) - g0) / g0
                if abs(ch) > abs(worst):
                    worst, at = ch, (yc, sign)
        out.append({"km": float(run.km()[k]), "conicity_3mm": g0, "worst": worst, "at": at, "curve": curve})
    return out


def conditioning_table(cond: list[dict]) -> list[str]:
    L = [f"Conicity conditioning (left wheel): the largest change of the 3 mm conicity under a bump of "
         f"±{1e3 * BUMP_EPS:.0f} µm, σ = {BUMP_WIDTH:.0f} mm, centred at {BUMP_CENTRES[0]:+.0f} … "
         f"{BUMP_CENTRES[-1]:+.0f} mm; and the conicity at 2, 4 and 6 mm amplitude.", "",
         "| distance (km) | conicity 3 mm | largest change | at y_c (mm), sign | 2 mm | 4 mm | 6 mm |",
         "|---|---|---|---|---|---|---|"]
    amp = list(AMPLITUDES)
    for c in cond:
        yc, sg = c["at"] if c["at"] else (float("nan"), 0.0)
        L.append(f"| {c['km']:.0f} | {c['conicity_3mm']:.4f} | {100 * c['worst']:+.1f} % | {yc:+.0f}, "
                 f"{'+' if sg > 0 else '−'} | {c['curve'][amp.index(2.0)]:.4f} | "
                 f"{c['curve'][amp.index(4.0)]:.4f} | {c['curve'][amp.index(6.0)]:.4f} |")
    return L


def conditioning_figure(cond: list[dict], out: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    cmap = plt.get_cmap("viridis")
    for i, c in enumerate(cond):
        ax.plot(AMPLITUDES, c["curve"], color=cmap(i / max(len(cond) - 1, 1)), label=f"{c['km']:.0f} km")
    ax.axvline(3.0, color="0.6", lw=0.8)
    ax.set_xlabel("amplitude ŷ (mm)")
    ax.set_ylabel("equivalent conicity γ_e (on CHN60)")
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def write_profile(path: Path, pts: np.ndarray):
    with path.open("w") as f:
        f.write("y_mm,z_mm\n")
        for y, z in pts:
            f.write(f"{y:.9g},{z:.9g}\n")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--docs", default=str(ROOT / "docs" / "evolution"))
    a = ap.parse_args(argv)
    docs = Path(a.docs)
    lines = ["<!-- written by python -m wheelrailwear.evolution_report: do not edit -->", ""]
    runs = {}
    for name in ("LMA", "S1002"):
        if (docs / name / "summary.csv").is_file():
            runs[name] = Run(docs / name)
    for name, run in runs.items():
        figures(run, run.path)
        r = rates(run)
        lines += [f"## {name}", "",
                  f"To {r['km']:.0f} km. Wear rate at the tape circle {r['rate_y0']:.4f} mm per 10 000 km "
                  f"(first step {r['rate_y0_first']:.4f}, last {r['rate_y0_last']:.4f}); largest depth "
                  f"{r['rate_max']:.4f} mm per 10 000 km (first step {r['rate_max_first']:.4f}, last "
                  f"{r['rate_max_last']:.4f}). Wear band at the end {r['band'][0]:.1f} … {r['band'][1]:.1f} mm "
                  f"(width {r['band'][2]:.1f} mm, centroid {r['band'][3]:+.1f} mm). Conicity (3 mm) "
                  f"{r['conicity'][0]:.4f} → {r['conicity'][1]:.4f}.", ""]
        lines += evolution_table(run) + [""]
        lines += derailments(run)
        with tempfile.TemporaryDirectory() as tmp:
            cond = conicity_conditioning(run, Path(tmp))
        conditioning_figure(cond, run.path / "conicity_function.png")
        lines += conditioning_table(cond) + ["", f"The conicity function at the milestones: "
                                              f"{name}/conicity_function.png.", ""]
        print(f"{name}: {r}")
    if "LMA" in runs:
        base = runs["LMA"]
        conv = docs / "convergence"
        dirs = sorted(d for d in conv.glob("*") if (d / "summary.csv").is_file()) if conv.is_dir() else []
        variants = [(variant_label(base, v), v) for v in map(Run, dirs)
                    if v.config is not None and base.config is not None]
        if variants:
            lines += ["## Convergence (LMA)", ""] + convergence_table(base, variants) + [""]
            convergence_figure(base, variants, conv / "convergence.png")
            lines += ["The largest depth and the 3 mm conicity of the base and its variants against "
                      "distance: convergence/convergence.png.", ""]
            for u, v, what in refinements([r for _, r in variants]):
                lines += [f"## {what}: {v.name} against {u.name}", ""]
                lines += convergence_table(u, [(variant_label(u, v), v)]) + [""]
        if base.km()[-1] >= 83_000:
            p = base.profile_at(83_000.0, "left")
            from . import profile_metrics as pm

            path83 = docs / "LMA" / "LMA_83000km.txt"
            write_profile(path83, p)
            k83 = pm.equivalent_conicity(str(path83), "CHN60", 3.0)
            u = read_points(base.profiles["left"][0])
            y = np.arange(Y_RANGE[0], Y_RANGE[1] + 1e-9, 0.05)
            d = depth_curve(u, p, y)
            lo, hi, width, cen = band(y, d)
            lines += ["## The 83 000 km wheel (the paper study's worn LMA)", "",
                      f"docs/evolution/LMA/LMA_83000km.txt: the left wheel interpolated between its update "
                      f"steps; largest vertical depth {d.max():.3f} mm at y = {y[np.argmax(d)]:+.1f} mm, "
                      f"depth at the tape circle {np.interp(0.0, y, d):.3f} mm, band {lo:.1f} … {hi:.1f} mm, "
                      f"conicity (3 mm, of this profile) {k83:.4f}.", ""]
    (docs / "report.md").write_text("\n".join(lines) + "\n")
    print(f"wrote {docs / 'report.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
