"""The wear evolution of a wheel profile over a service life, as a campaign on Dask
(docs/wear-evolution.md).

The loop of the reference studies (Jendel 2002; Li et al., VSD 2019): vehicle runs over a set of
track cases that describe the line → the wear of every wheel → a smoothed profile update → again.
Here:

- each **step** k runs every `Case` (straight track with its irregularity seed, or a curve of the
  line with its design cant and transitions, both hands = both running directions) as one Dask
  task: the CRH2-type car on four FMUs through the compiled host (`compiled.run_compiled`), with the
  step's left and right wheel profiles; a task returns the depth its four wheelsets accumulated
  after the settling distance and the distance they rolled;
- the **wear rate** of each wheel side (m of depth per m rolled, on its wear grid) is the mean over
  the four wheelsets of a case, and the line's rate the mileage-weighted mean over the cases
  (`Case.weight`, summed in the cases' order: the result does not depend on which worker ran
  which task);
- the **update**: the step's depth (rate × the step's distance) is moved from the current profile's
  grid onto the unworn profile's grid along the profile normal (`to_unworn_grid`: each grid point
  to its nearest point of the unworn profile) and added to the total;
  the next profile is the unworn one with the total depth removed along its normal after the
  Gaussian smoothing of the FMU's own profile update (σ = `smoothing_mm`, `wrw worn`: one
  implementation, src/wear/update.rs) — the total is smoothed, not each increment, so smoothing
  does not compound;
- the **step size**: a fixed distance (`step_km`), or the distance at which the largest depth
  increment of either wheel reaches `step_depth_mm` after the update's smoothing
  (`depth_step_m`; the reference studies' criterion, Jendel 2002: about 0.1 mm);
- **checkpoint** after every step: `out`/checkpoint.json (the total depth and every row, the
  profiles by name) beside the outputs, so a campaign continues from its committed outputs alone;
  `resume=True` continues from the last step (a step interrupted in the middle is rerun whole; its
  cases' compiled hosts end with their worker; the current profiles are made again from the total
  where the work folder lacks them).

Outputs in `out` (docs/evolution/<WHEEL>/): summary.csv (one row per step: distance_km,
max_depth_mm, worn_area_mm2, conicity_3mm, conicity_2mm, flange_thickness_mm, qR_mm — left wheel;
summary_right.csv the same for the right wheel), profiles/<KKK>_<km>km_{left,right}.csv, the
per-case rates of each step in steps.json, and the checkpoint (checkpoint.json).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from . import cosim
from . import irregularity as irr
from . import line
from .vehicle import N_WS, VehicleModel, VehicleParams

ROOT = cosim.ROOT
WRW = ROOT / "target" / "release" / "wrw"
SPEED_KMH = 300.0
#: How the FMU's refusal of a flange that has climbed its rail reads (src/boundary/config.rs).
DERAILED = "is derailed (not a wheel-on-rail contact state)"
SUMMARY_COLUMNS = ("distance_km", "max_depth_mm", "worn_area_mm2", "conicity_3mm", "conicity_2mm",
                   "flange_thickness_mm", "qR_mm")


@dataclass
class Case:
    """One vehicle run of a step: straight track (`radius` None) or a curve to the left (`hand`
    +1) or the right (−1) — the two running directions through it — over `distance` m with the
    irregularity `seed`; `weight` its share of the line's mileage; `cant_mm` the curve's cant
    (None: its design, `line.design`)."""

    name: str
    radius: float | None
    hand: int
    seed: int
    distance: float
    weight: float
    cant_mm: float | None = None

    def describe(self) -> str:
        if self.radius is None:
            return f"{self.name}: straight, seed {self.seed}, {self.distance:.0f} m, weight {self.weight:.3f}"
        d = line.design(self.radius, SPEED_KMH, self.cant_mm)
        side = "left" if self.hand > 0 else "right"
        return (f"{self.name}: R = {self.radius:.0f} m to the {side}, cant {d['cant_mm']:.1f} mm, "
                f"transition {d['transition_m']:.0f} m, seed {self.seed}, {self.distance:.0f} m, "
                f"weight {self.weight:.3f}")


#: The line (ours, docs/wear-evolution.md §2): 60 % straight; curves of 7000, 9000 and 12 000 m
#: (10, 15, 15 % of the mileage), each in both hands.
LINE_SHARES = {None: 0.60, 7000.0: 0.10, 9000.0: 0.15, 12000.0: 0.15}


def line_cases(distance: float = 1500.0, seeds_per_case: int = 1, seed0: int = 1) -> list[Case]:
    """The default case set: the straight share over 2·`seeds_per_case` seeds, each curve radius in
    both hands with `seeds_per_case` seeds each; weights split evenly within a share."""
    cases, seed = [], seed0
    n_straight = 2 * seeds_per_case
    for k in range(n_straight):
        cases.append(Case(f"straight-{k + 1}", None, 1, seed, distance, LINE_SHARES[None] / n_straight))
        seed += 1
    for radius, share in LINE_SHARES.items():
        if radius is None:
            continue
        for hand in (+1, -1):
            for k in range(seeds_per_case):
                tag = "L" if hand > 0 else "R"
                cases.append(Case(f"R{radius:.0f}{tag}-{k + 1}", radius, hand, seed, distance,
                                  share / (2 * seeds_per_case)))
                seed += 1
    return cases


@dataclass
class Config:
    """A campaign."""

    wheel: str = "LMA"                 # unworn wheel profile (built-in name or file)
    rail: str = "CHN60"
    total_km: float = 250_000.0
    step_km: float | None = 25_000.0   # fixed update step, or None with step_depth_mm
    step_depth_mm: float | None = None  # update when the smoothed depth increment reaches this
    milestone_km: float = 25_000.0     # depth-controlled steps also end on every multiple of this
    resample_seeds: bool = False       # new irregularity seeds at every step (`step_case`)
    cases: list = field(default_factory=line_cases)
    settle_m: float = 100.0            # m of each run before its wear counts
    smoothing_mm: float = 2.0          # σ of the profile update (the FMU's wearSmoothing)
    time_step: float = 1e-3            # s, the vehicle run's communication step
    fmu: str = str(cosim.DEFAULT_FMU)
    out: str = ""                      # docs/evolution/<WHEEL>/ by default
    work: str = ""                     # results/evolution/<WHEEL>/ by default (current profiles)

    def resolved(self) -> "Config":
        name = Path(self.wheel).stem if os.path.sep in self.wheel else self.wheel
        c = Config(**{**asdict(self), "cases": list(self.cases)})
        c.cases = [x if isinstance(x, Case) else Case(**x) for x in self.cases]
        # absolute: the profiles made here are handed to the FMU, which resolves a relative path
        # against its resources folder only (docs/fmu.md, "Profile files")
        c.out = str(Path(self.out).resolve()) if self.out else str(ROOT / "docs" / "evolution" / name)
        c.work = str(Path(self.work).resolve()) if self.work else str(ROOT / "results" / "evolution" / name)
        c.fmu = str(Path(self.fmu).resolve())
        if (self.step_km is None) == (self.step_depth_mm is None):
            raise ValueError("give exactly one of step_km and step_depth_mm")
        return c


def step_case(case: Case, step: int, n_cases: int, resample: bool) -> Case:
    """The case as step `step` (1, 2, …) runs it: with `resample`, its irregularity seed moves on
    by the number of cases at every step, so that each step samples new stretches of the line
    rather than the same 500 m again (with fixed seeds one stretch's rare event — a large
    alignment defect that throws the wheelset onto its flange — recurs at every step with its
    case's whole share of the mileage, and the wear it causes feeds back on itself)."""
    if not resample:
        return case
    return Case(**{**asdict(case), "seed": case.seed + (step - 1) * n_cases})


# ------------------------------------------------------------------------------------ profiles
def wrw(*args: str) -> str:
    """Run target/release/wrw (built if absent); its stdout."""
    if not WRW.is_file():
        subprocess.run(["cargo", "build", "--release", "-q", "--bin", "wrw"], cwd=ROOT, check=True)
    r = subprocess.run([str(WRW), *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"wrw {' '.join(args)}: {r.stderr.strip()}")
    return r.stdout


def unworn_points(wheel: str) -> np.ndarray:
    """(n, 2) points of the unworn wheel profile (mm, its own frame)."""
    from . import profile_metrics as pm

    y, z = pm.read_profile(wheel)
    return np.column_stack([y, z])


def worn_profile(unworn: str, depth_mm: np.ndarray, smoothing_mm: float, path: Path) -> Path:
    """The unworn profile with the total depth (mm, on its FMU grid) removed (`wrw worn`)."""
    with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
        f.write("\n".join(f"{d:.9e}" for d in depth_mm))
        name = f.name
    try:
        text = wrw("worn", "--wheel", unworn, "--depth", name, "--smoothing", f"{smoothing_mm}")
    finally:
        os.unlink(name)
    path.write_text(text)
    return path


def grid_arcs(profile: str, grid_y_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The FMU's wear grid on `profile` (201 points uniform in arc length between the grid's end
    points, docs/fmu.md): the points (n, 2) in mm, their arc coordinates along the profile
    polyline (mm), and that polyline's vertices (M, 2), mm."""
    from . import profile_metrics as pm

    y, z = pm.read_profile(profile)
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    ends = np.interp(1e3 * np.asarray(grid_y_m)[[0, -1]], y, arc)
    s = np.linspace(ends[0], ends[1], len(grid_y_m))
    pts = np.column_stack([np.interp(s, arc, y), np.interp(s, arc, z)])
    return pts, s, np.column_stack([y, z])


def project_arc(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """The arc coordinate (mm) along the polyline `poly` (vertices (M, 2), mm) of each point's
    nearest point on it."""
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(poly, axis=0).T))])
    a, d = poly[:-1], np.diff(poly, axis=0)
    len2 = np.maximum((d * d).sum(axis=1), 1e-30)
    out = np.empty(len(points))
    for k in range(0, len(points), 64):
        q = points[k:k + 64, None, :]
        t = np.clip(((q - a) * d).sum(axis=2) / len2, 0.0, 1.0)
        dist2 = ((a + t[..., None] * d - q) ** 2).sum(axis=2)
        j = dist2.argmin(axis=1)
        out[k:k + 64] = arc[j] + t[np.arange(len(j)), j] * np.sqrt(len2[j])
    return out


def to_unworn_grid(unworn: str, profile: str, grid_y_m: np.ndarray, values: np.ndarray) -> np.ndarray:
    """`values` on the wear grid of the current `profile` (its lateral coordinates `grid_y_m`, m),
    moved onto the unworn profile's grid: each current grid point is taken to its nearest point of
    the unworn profile — along the normal there, the direction in which the update removed the
    material (src/wear/update.rs) — and the values interpolated in that profile's arc length;
    0 beyond. (By the lateral coordinate instead, a flange face worn by δ would put its wear
    δ / cos γ away along the face: 2 mm for 0.5 mm at 75°.) On the unworn profile itself the
    identity."""
    if profile == unworn:
        return np.asarray(values, dtype=float)
    _, s0, poly0 = grid_arcs(unworn, grid_y_m)
    pts, _, _ = grid_arcs(profile, grid_y_m)
    sigma = project_arc(pts, poly0)
    order = np.argsort(sigma, kind="stable")
    return np.interp(s0, sigma[order], np.asarray(values)[order], left=0.0, right=0.0)


def depth_step_m(unworn: str, profiles: list, grid: np.ndarray, rate: np.ndarray,
                 depth_mm: float, smoothing_mm: float, scratch: Path) -> float:
    """The distance (m) over which `rate` (m per m rolled, (2, n) on the grids `grid` of the
    current `profiles`) removes `depth_mm` at the deepest point of either wheel's increment after
    the profile update's smoothing: each wheel's rate over the distance L at which its raw peak
    reaches `depth_mm` is moved onto the unworn grid (`to_unworn_grid`), removed from the unworn profile with the
    update's smoothing (`worn_profile`) and its largest normal depth measured
    (`profile_metrics.max_depth_mm`); the smoothing is linear, so the increment's smoothed depth
    is that of the total's increment, and the depth ∝ L for depths small against the profile's
    radii. Infinite where nothing wears."""
    from . import profile_metrics as pm

    per_m = []
    for s in range(2):
        peak = float(rate[s].max())
        if not peak > 0.0:
            continue
        length = depth_mm * 1e-3 / peak
        inc = to_unworn_grid(unworn, profiles[s], grid[s], rate[s] * length)
        probe = worn_profile(unworn, 1e3 * inc, smoothing_mm, scratch / f"depth_probe_{s}.txt")
        per_m.append(pm.max_depth_mm(unworn, str(probe)) / length)
    best = max(per_m, default=0.0)
    return depth_mm / best if best > 0.0 else float("inf")


# ------------------------------------------------------------------------------------ one task
def run_case(task: dict) -> dict:
    """One case with the step's profiles (a Dask task: plain dicts in and out). Returns the depth
    its wheelsets accumulated between the settling distance and the end (4, 2, n) m, the distance
    rolled in between, the wear grids (2, n) of the profiles it ran on, and run statistics."""
    from . import compiled

    case = Case(**task["case"])
    speed = SPEED_KMH / 3.6
    params = VehicleParams()
    dist = case.distance
    cfg = cosim.RunConfig(speed=speed, distance=dist, step=task["time_step"], progress_every=0.0,
                          checkpoint_first_m=task["settle_m"],
                          checkpoint_every_m=dist - task["settle_m"],
                          record_every=max(1, int(round(dist / speed / task["time_step"] / 2000))))
    ramp_start = cfg.x_start + float(VehicleModel(params).ws_x.max()) + 1.0
    track = irr.generate_german(cfg.x_start + dist + 15.0, seed=case.seed, ramp=20.0,
                                ramp_start=ramp_start)
    if case.radius is not None:
        # the curve begins where the irregularity has faded in and the car has settled a little
        track.curve = line.curve_case(case.radius, case.hand, start=ramp_start + 30.0,
                                      speed_kmh=SPEED_KMH, cant_mm=case.cant_mm)
    pars = cosim.default_fmu_parameters("curved")
    pars.update({"wheelProfile": task["profiles"][0], "wheelProfileRight": task["profiles"][1],
                 "railProfile": task["rail"], "railProfileRight": task["rail"]})
    tic = time.perf_counter()
    res, history = compiled.run_compiled(track, cfg, pars, fmu_path=task["fmu"], params=params,
                                         log=lambda m: None, name=case.name)
    wall = time.perf_counter() - tic
    failure = res.info["failure"]
    derailed = None
    if failure:
        if DERAILED not in failure:
            raise RuntimeError(f"case {case.name}: {failure}")
        # a derailment is a result of the profile, not an error of the run: the case counts with
        # the wear it accrued up to the state before the refused step (the host restores it);
        # x_m is the car centre's position there
        why = next(x for x in failure.splitlines() if DERAILED in x)
        derailed = {"x_m": cfg.x_start + res.info["distance_m"], "message": why.strip()[:400]}
    settled = [h for h in history if h["settle"]]
    last = history[-1] if history else None
    n = len(res.info["wear_grid"][0])
    if settled and last is not None and last["run_m"] > settled[0]["run_m"]:
        depth, rolled = last["drive"] - settled[0]["drive"], last["run_m"] - settled[0]["run_m"]
    else:
        # derailed before its wear began to count: no wear sample
        depth, rolled = np.zeros((N_WS, 2, n)), 0.0
    t = res.col("t")
    w = t * speed >= task["settle_m"]
    yrel = np.array([res.col(f"ws{j}.yrel")[w] for j in range(1, N_WS + 1)])
    return {"case": case.name, "seed": case.seed,
            "depth": depth.tolist(),
            "rolled_m": float(rolled),
            "grid": res.info["wear_grid"].tolist(),
            "flange_episodes": res.info["flange_episodes"],
            "yrel_rms_mm": float(1e3 * yrel.std()) if yrel.size else float("nan"),
            "derailed": derailed,
            "wall_s": wall, "real_time_factor": res.info["distance_m"] / speed / wall}


# ------------------------------------------------------------------------------------ the loop
class _Runner:
    """Runs a step's tasks, results in the tasks' order: serially (workers 0), on a LocalCluster
    of `workers` processes, or on the Dask scheduler at `scheduler`. One cluster (or client) for the
    whole campaign: its workers start once, not at every step (≈ 2.5 s a step on the 2-core VM),
    and keep the FMU they extracted (`compiled.extracted_fmu`); a client that has lost its
    scheduler is replaced at the next step. A context manager: leaving it closes the client and
    the cluster."""

    def __init__(self, scheduler: str | None, workers: int, log):
        self.scheduler, self.workers, self.log = scheduler, workers, log
        self.client, self.cluster = None, None

    def map(self, tasks: list) -> list:
        if self.workers == 0 and not self.scheduler:
            return [run_case(t) for t in tasks]
        from dask.distributed import Client, LocalCluster, as_completed

        if self.client is not None and self.client.status != "running":
            self.close()                           # lost (a scheduler restarted): connect anew
        if self.client is None:                    # at the first step, not before
            if self.scheduler:
                self.client = Client(self.scheduler)
            else:
                self.cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1,
                                            processes=True, dashboard_address=None)
                self.client = Client(self.cluster)
        futures = self.client.map(run_case, tasks, pure=False)
        done, tic = 0, time.perf_counter()
        for _ in as_completed(futures):
            done += 1
            el = time.perf_counter() - tic
            self.log(f"    cases {done}/{len(tasks)} done, {el:.0f} s, ETA {el / done * (len(tasks) - done):.0f} s")
        return self.client.gather(futures)

    def __enter__(self):
        return self

    def close(self):
        client, cluster, self.client, self.cluster = self.client, self.cluster, None, None
        try:
            if client is not None:
                client.close()
        finally:
            if cluster is not None:
                cluster.close()

    def __exit__(self, *exc):
        self.close()


#: The checkpoint, in the output folder beside the results it continues: the state without its
#: steps (those are steps.json) and with the profiles by file name, so a campaign resumes from its
#: committed outputs alone, in another clone or on another machine.
CHECKPOINT = "checkpoint.json"


def _load_state(cfg: Config, work: Path, out: Path) -> dict | None:
    """The checkpoint to resume from: out/checkpoint.json, else an older campaign's
    work/state.json, else None. The current profiles are the unworn one or files of work/profiles;
    one that is not there (another work folder, a fresh clone) is made again from the total depth,
    as the step that wrote it made it (`worn_profile`), so the campaign continues bit for bit."""
    if (out / CHECKPOINT).is_file():
        state = json.loads((out / CHECKPOINT).read_text())
        steps = json.loads((out / "steps.json").read_text()) if (out / "steps.json").is_file() else []
        state["steps"] = [s for s in steps if s["step"] <= state["step"]]  # steps.json is written first
    elif (work / "state.json").is_file():
        state = json.loads((work / "state.json").read_text())
    else:
        return None
    profiles = []
    for s, p in enumerate(state["profiles"]):
        if p == cfg.wheel:
            profiles.append(p)                                    # the unworn profile
            continue
        path = work / "profiles" / Path(p).name
        if not path.is_file():
            worn_profile(cfg.wheel, 1e3 * np.array(state["total"][s]), cfg.smoothing_mm, path)
        profiles.append(str(path))
    state["profiles"] = profiles
    return state


def run(cfg: Config, scheduler: str | None = None, workers: int = 2, resume: bool = True,
        log=print, max_steps: int | None = None) -> dict:
    """The campaign; returns the final state. `max_steps` stops after that many steps (a
    checkpoint: `resume` continues)."""
    from . import profile_metrics as pm

    cfg = cfg.resolved()
    work, out = Path(cfg.work), Path(cfg.out)
    (work / "profiles").mkdir(parents=True, exist_ok=True)
    (out / "profiles").mkdir(parents=True, exist_ok=True)
    unworn = cfg.wheel
    unworn_pts = unworn_points(unworn)
    state = _load_state(cfg, work, out) if resume else None
    if state is not None:
        if not _same_campaign(state["config"], _config_key(cfg)):
            raise RuntimeError(f"the checkpoint in {out} (or {work}) belongs to another campaign "
                               "configuration; remove it or run with --no-resume")
        state["config"] = _config_key(cfg)
        log(f"resuming {cfg.wheel} at step {state['step']} ({state['distance_km']:.0f} km)")
    else:
        n = None
        state = {"config": _config_key(cfg), "step": 0, "distance_km": 0.0, "total": None,
                 "profiles": [unworn, unworn], "rows": [], "rows_right": [], "steps": []}
        rows = _measures(pm, unworn, unworn, unworn_pts, 0.0, cfg.rail)
        state["rows"].append(rows)
        state["rows_right"].append(rows)
        _write_profile_csv(out / "profiles" / "000_0km_left.csv", unworn_pts)
        _write_profile_csv(out / "profiles" / "000_0km_right.csv", unworn_pts)
        del n
    done_steps = 0
    with _Runner(scheduler, workers, log) as runner:
        while state["distance_km"] < cfg.total_km - 1e-6:
            if max_steps is not None and done_steps >= max_steps:
                break
            k = state["step"] + 1
            tic = time.perf_counter()
            tasks = [{"case": asdict(step_case(c, k, len(cfg.cases), cfg.resample_seeds)),
                      "profiles": state["profiles"], "rail": cfg.rail, "fmu": cfg.fmu,
                      "settle_m": cfg.settle_m, "time_step": cfg.time_step} for c in cfg.cases]
            log(f"step {k}: {len(tasks)} cases from {state['distance_km']:.0f} km")
            results = runner.map(tasks)
            # the line's rate per wheel side (m per m rolled) on the current profiles' grids
            grid = np.array(results[0]["grid"])                      # (2, n), mm? (FMU: m)
            rate = np.zeros_like(grid)
            wsum = 0.0
            for c, r in zip(cfg.cases, results):
                if r["derailed"]:
                    log(f"    case {c.name} derailed at x = {r['derailed']['x_m']:.1f} m "
                        f"({r['rolled_m']:.0f} m of wear counted)")
                if r["rolled_m"] <= 0.0:
                    continue                                          # no wear sample: not weighted
                d = np.array(r["depth"])                              # (4, 2, n) m
                rate += c.weight * d.mean(axis=0) / r["rolled_m"]
                wsum += c.weight
            if wsum <= 0.0:
                raise RuntimeError(f"step {k}: no case rolled past its settling distance")
            rate /= wsum
            # the step's distance
            if cfg.step_km is not None:
                step_m = min(cfg.step_km, cfg.total_km - state["distance_km"]) * 1e3
            else:
                step_m = depth_step_m(unworn, state["profiles"], grid, rate, cfg.step_depth_mm,
                                      cfg.smoothing_mm, work / "profiles")
                # ... and ends on the next milestone (variants of a campaign then share those distances)
                km0 = state["distance_km"]
                next_km = (np.floor(km0 / cfg.milestone_km + 1e-9) + 1.0) * cfg.milestone_km
                step_m = min(step_m, (min(next_km, cfg.total_km) - km0) * 1e3)
            inc = rate * step_m                                       # (2, n) m on the current grids
            if state["total"] is None:
                total = np.zeros_like(grid)
            else:
                total = np.array(state["total"])
            for s in range(2):
                # from the current profile's grid to the unworn one's, along the profile normal
                total[s] += to_unworn_grid(unworn, state["profiles"][s], grid[s], inc[s])
            state["total"] = total.tolist()
            state["distance_km"] += step_m * 1e-3
            state["step"] = k
            km = state["distance_km"]
            new = []
            for s, tag in enumerate(("left", "right")):
                p = work / "profiles" / f"{k:03d}_{km:.0f}km_{tag}.txt"
                worn_profile(unworn, 1e3 * total[s], cfg.smoothing_mm, p)
                new.append(str(p))
                pts = np.loadtxt(p, delimiter=",", skiprows=1)
                _write_profile_csv(out / "profiles" / f"{k:03d}_{km:.0f}km_{tag}.csv", pts)
            state["profiles"] = new
            state["rows"].append(_measures(pm, unworn, new[0], unworn_pts, km, cfg.rail))
            state["rows_right"].append(_measures(pm, unworn, new[1], unworn_pts, km, cfg.rail))
            state["steps"].append({"step": k, "distance_km": km, "step_km": step_m * 1e-3,
                                   "max_increment_mm": float(1e3 * inc.max()),
                                   "cases": [{k2: v for k2, v in r.items() if k2 not in ("depth", "grid")}
                                             for r in results],
                                   "wall_s": time.perf_counter() - tic})
            _save(state, work, out)
            row = state["rows"][-1]
            log(f"step {k} done: {km:.0f} km, max depth {row['max_depth_mm']:.3f} mm, conicity (3 mm) "
                f"{row['conicity_3mm']:.4f}, {time.perf_counter() - tic:.0f} s")
            done_steps += 1
    _save(state, work, out)
    return state


def _same_campaign(a: dict, b: dict) -> bool:
    """Whether two configurations are one campaign: equal but for the total distance (a campaign
    resumed with a larger --total-km is extended; a field added since a checkpoint was written
    takes its default) and for where the FMU is (older checkpoints hold its path)."""
    defaults = _config_key(Config())

    def strip(d):
        d = {k: v for k, v in {**defaults, **d}.items() if k not in ("total_km", "fmu")}
        d["cases"] = [asdict(Case(**c)) for c in d.get("cases", [])]
        return d

    return strip(a) == strip(b)


def _config_key(cfg: Config) -> dict:
    d = asdict(cfg)
    d["cases"] = [asdict(c) for c in cfg.cases]
    for where in ("out", "work", "fmu"):      # where things are, not what the campaign is
        d.pop(where, None)
    return json.loads(json.dumps(d))


def _measures(pm, unworn: str, profile: str, unworn_pts: np.ndarray, km: float, rail: str) -> dict:
    """One summary row of a profile."""
    m = pm.flange_measures(profile)
    same = profile == unworn
    return {"distance_km": km,
            "max_depth_mm": 0.0 if same else pm.max_depth_mm(unworn, profile),
            "worn_area_mm2": 0.0 if same else pm.worn_area_mm2(unworn, profile),
            "conicity_3mm": pm.equivalent_conicity(profile, rail, 3.0),
            "conicity_2mm": pm.equivalent_conicity(profile, rail, 2.0),
            "flange_thickness_mm": m.sd, "qR_mm": m.qr, "flange_height_mm": m.sh}


def _write_profile_csv(path: Path, pts: np.ndarray):
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["y_mm", "z_mm"])
        for y, z in pts:
            w.writerow([f"{y:.6f}", f"{z:.6f}"])


def _save(state: dict, work: Path, out: Path):
    for rows, name in ((state["rows"], "summary.csv"), (state["rows_right"], "summary_right.csv")):
        with (out / name).open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(SUMMARY_COLUMNS)
            for r in rows:
                w.writerow([f"{r[c]:.6g}" if isinstance(r[c], float) else r[c] for c in SUMMARY_COLUMNS])
    _write_whole(out / "steps.json", json.dumps(state["steps"], indent=1))
    _write_whole(out / "config.json", json.dumps(state["config"], indent=1))
    # the checkpoint last (a step counts once it is here; JSON keeps every digit)
    check = {k: v for k, v in state.items() if k != "steps"}
    check["profiles"] = [Path(p).name if Path(p).parent == work / "profiles" else p
                         for p in state["profiles"]]
    _write_whole(out / CHECKPOINT, json.dumps(check))


def _write_whole(path: Path, text: str):
    """Write a file so that a stopped campaign leaves it old or new, never cut."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)


# ------------------------------------------------------------------------------------ CLI
def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--wheel", default="LMA", help="unworn wheel profile (LMA, S1002 or a file)")
    ap.add_argument("--rail", default="CHN60")
    ap.add_argument("--total-km", type=float, default=250_000.0)
    ap.add_argument("--step-km", type=float, default=None, help="fixed update step (km)")
    ap.add_argument("--step-depth-mm", type=float, default=None,
                    help="update when the largest depth increment, smoothed as the update smooths it, reaches this (mm)")
    ap.add_argument("--resample-seeds", action="store_true",
                    help="new irregularity seeds at every step (each step samples new stretches of the line)")
    ap.add_argument("--milestone-km", type=float, default=25_000.0,
                    help="depth-controlled steps also end on every multiple of this (km)")
    ap.add_argument("--distance", type=float, default=600.0, help="m per case run (the settling distance included)")
    ap.add_argument("--seeds", type=int, default=1, help="irregularity seeds per case")
    ap.add_argument("--seed0", type=int, default=1,
                    help="the first case's irregularity seed (the others count on from it)")
    ap.add_argument("--settle", type=float, default=100.0)
    ap.add_argument("--smoothing", type=float, default=2.0, help="σ of the profile update (mm)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (0: serial, no Dask)")
    ap.add_argument("--scheduler", default=None, help="address of a Dask scheduler (a real cluster)")
    ap.add_argument("--out", default="")
    ap.add_argument("--work", default="")
    ap.add_argument("--no-resume", action="store_true")
    ap.add_argument("--max-steps", type=int, default=None)
    return ap.parse_args(argv)


def main(argv=None) -> int:
    a = parse_args(argv)
    step_km = a.step_km if (a.step_km is not None or a.step_depth_mm is not None) else 25_000.0
    cfg = Config(wheel=a.wheel, rail=a.rail, total_km=a.total_km,
                 step_km=None if a.step_depth_mm is not None else step_km,
                 step_depth_mm=a.step_depth_mm, milestone_km=a.milestone_km,
                 resample_seeds=a.resample_seeds, cases=line_cases(a.distance, a.seeds, a.seed0),
                 settle_m=a.settle, smoothing_mm=a.smoothing * 1.0, out=a.out, work=a.work)
    for c in cfg.cases:
        print("  " + c.describe())
    tic = time.perf_counter()
    state = run(cfg, scheduler=a.scheduler, workers=a.workers, resume=not a.no_resume,
                max_steps=a.max_steps, log=lambda m: print(m, flush=True))
    print(f"campaign {cfg.wheel}: {state['distance_km']:.0f} km in {state['step']} steps, "
          f"{time.perf_counter() - tic:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
