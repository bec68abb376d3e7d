"""The FMU as a force element (issue 14 item 4): one wheelset on its primary suspension in the
prescribed-penetration mode, integrated through the FMU's Model Exchange interface.

The model: the CRH2 wheelset (`vehicle.VehicleParams`: m = 1935 kg, I_x = I_z = 950 kg·m²) under a
bogie frame held still, on its two primary axle boxes (lateral 15 MN/m and 10 kN·s/m, vertical
1.1 MN/m and 20 kN·s/m, longitudinal 12 MN/m each, 1.0 m either side of the centre line), carrying
the static wheel load 73.5 kN per wheel, rolling at 300 km/h with ω = V/r0 on rigid rails. Its
states are q = (y, z, roll, yaw) and their rates; the contact forces and moments of both wheels come
from the FMU at every stage of the integrator:

    m ÿ  = Fy_L + Fy_R − k_y y − c_y ẏ
    m z̈  = Fz_L + Fz_R − W − k_z (z − z_eq) − c_z ż         (W = 2 × 73.5 kN)
    I_x φ̈ = Mx_L + Mx_R − k_φ φ − c_φ φ̇
    I_z ψ̈ = Mz_L + Mz_R − k_ψ ψ

with the static equilibrium z_eq (Fz_L + Fz_R = W at y = 0) found first. The run starts 2 mm off the
centre line with 1 mrad of yaw.

The integrators, all through the same ME instance (`MeContact`):
- `rk4(h)`: explicit RK4, the FMU at each stage: the reference at h = 10 µs;
- `held(h)`: the co-simulation way: the forces evaluated at the start of each step and held over
  it, the wheelset's own equations integrated exactly enough (RK4 in 10 substeps);
- `bdf2(h)`: implicit BDF2 with a Newton iteration on the FMU's Jacobian
  (fmi2GetDirectionalDerivative, 8 inputs × 8 outputs), one Jacobian per step;
- `radau_fixed(h)`: Radau IIA (3 stages, order 5, L-stable) at the fixed step, simplified Newton
  on the same Jacobian;
- `radau(max_step)`: scipy's Radau IIA (adaptive) with the same Jacobian.
Each accepted step ends with fmi2CompletedIntegratorStep at the accepted state (the wear and
distance accumulate there).

`python -m wheelrailwear.force_element [--model Hertz|RNHM] [--duration S] [--out DIR]` runs all four
and prints (and writes as JSON) the comparison with the reference; docs/fmu.md, "Model exchange:
the FMU as a force element", has the table.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from . import cosim
from .vehicle import VehicleParams

#: The kinematic inputs the wheelset sets, in the state's order (q then q̇).
INPUTS = ("ws.y", "ws.z", "ws.roll", "ws.yaw", "ws.vy", "ws.vz", "ws.rollRate", "ws.yawRate")
#: The outputs it reads: the generalised forces on (y, z, roll, yaw) are sums of pairs of them.
OUTPUTS = ("left.Fy", "right.Fy", "left.Fz", "right.Fz", "left.Mx", "right.Mx", "left.Mz", "right.Mz")


@dataclass
class Wheelset:
    """The wheelset on its primary suspension (SI)."""

    m: float
    ix: float
    iz: float
    k: np.ndarray           # (y, z, roll, yaw) stiffness
    c: np.ndarray           # (y, z, roll, yaw) damping
    load: float             # W, the two wheels' static load
    speed: float
    omega: float

    @staticmethod
    def crh2(speed: float = 300 / 3.6) -> "Wheelset":
        p = VehicleParams()
        kx, ky, kz = p.kp
        _, cy, cz = p.cp
        b = p.primary_half_span
        return Wheelset(
            m=p.wheelset_mass, ix=p.wheelset_inertia[0], iz=p.wheelset_inertia[2],
            k=np.array([2 * ky, 2 * kz, 2 * kz * b * b, 2 * kx * b * b]),
            c=np.array([2 * cy, 2 * cz, 2 * cz * b * b, 0.0]),
            load=2 * p.static_wheel_load, speed=speed, omega=speed / p.wheel_radius)

    @property
    def inertia(self) -> np.ndarray:
        return np.array([self.m, self.m, self.ix, self.iz])


class MeContact:
    """The FMU's Model Exchange interface (fmpy's FMU2Model) as the wheelset's contact: forces at
    (t, x), their Jacobian, completed steps. Counts the evaluations."""

    def __init__(self, fmu_path, model: str, ws: Wheelset):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model

        self.md = read_model_description(str(fmu_path))
        if self.md.modelExchange is None:
            raise RuntimeError(f"{fmu_path} has no Model Exchange interface")
        self.dir = extract(str(fmu_path))
        var = {v.name: v for v in self.md.modelVariables}
        enums = {t.name: {i.name: int(i.value) for i in t.items}
                 for t in self.md.typeDefinitions if getattr(t, "items", None)}
        self.m = FMU2Model(guid=self.md.guid, unzipDirectory=self.dir,
                           modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName="ws")
        self.m.instantiate()
        self.m.setupExperiment(startTime=0.0)
        ints = {"normalMode": enums["NormalMode"]["penetration"],
                "contactModel": enums["ContactModel"][model]}
        self.m.setInteger([var[n].valueReference for n in ints], list(ints.values()))
        self.m.setReal([var["speed"].valueReference, var["ws.omega"].valueReference], [ws.speed, ws.omega])
        self.m.enterInitializationMode()
        self.m.exitInitializationMode()
        info = self.m.newDiscreteStates()
        assert not info[0], "no discrete-state iteration"
        self.m.enterContinuousTimeMode()
        self.vin = [var[n].valueReference for n in INPUTS]
        self.vout = [var[n].valueReference for n in OUTPUTS]
        self.vdist = var["distance"].valueReference
        self.evaluations = 0
        self.jacobians = 0

    def generalised(self, t: float, x: np.ndarray) -> np.ndarray:
        """The contact's generalised forces on (y, z, roll, yaw) at (t, x)."""
        self.m.setTime(t)
        self.m.setReal(self.vin, list(map(float, x)))
        f = self.m.getReal(self.vout)
        self.evaluations += 1
        return np.array([f[0] + f[1], f[2] + f[3], f[4] + f[5], f[6] + f[7]])

    def jacobian(self, t: float, x: np.ndarray) -> np.ndarray:
        """∂(generalised forces)/∂x (4 × 8) from fmi2GetDirectionalDerivative, one input per call."""
        self.m.setTime(t)
        self.m.setReal(self.vin, list(map(float, x)))
        j = np.empty((4, 8))
        for k, vr in enumerate(self.vin):
            d = self.m.getDirectionalDerivative(self.vout, [vr], [1.0])
            j[:, k] = [d[0] + d[1], d[2] + d[3], d[4] + d[5], d[6] + d[7]]
        self.jacobians += 1
        return j

    def completed(self, t: float, x: np.ndarray) -> None:
        """fmi2CompletedIntegratorStep at the accepted (t, x)."""
        self.m.setTime(t)
        self.m.setReal(self.vin, list(map(float, x)))
        event, terminate = self.m.completedIntegratorStep()
        if event:  # a profile update (none in this run: wearScale 1, 0.3 s)
            self.m.enterEventMode()
            self.m.newDiscreteStates()
            self.m.enterContinuousTimeMode()

    def distance(self) -> float:
        return self.m.getReal([self.vdist])[0]

    def close(self):
        self.m.terminate()
        self.m.freeInstance()


class Problem:
    """ẋ = f(t, x) of the wheelset with the contact, and its Jacobian."""

    def __init__(self, ws: Wheelset, contact: MeContact):
        self.ws, self.c = ws, contact
        self.z_eq = 0.0
        self.z_eq = self.equilibrium_z()

    def suspension(self, x: np.ndarray) -> np.ndarray:
        q, v = x[:4], x[4:]
        dq = q - np.array([0.0, self.z_eq, 0.0, 0.0])
        # the weight of the wheelset and of what its axle boxes carry: W in all, down
        return -self.ws.k * dq - self.ws.c * v - np.array([0.0, self.ws.load, 0.0, 0.0])

    def rhs_with(self, x: np.ndarray, fc: np.ndarray) -> np.ndarray:
        """ẋ with the contact's generalised forces `fc` (held, or evaluated at x)."""
        acc = (fc + self.suspension(x)) / self.ws.inertia
        return np.concatenate([x[4:], acc])

    def f(self, t: float, x: np.ndarray) -> np.ndarray:
        return self.rhs_with(x, self.c.generalised(t, x))

    def jac(self, t: float, x: np.ndarray) -> np.ndarray:
        jc = self.c.jacobian(t, x)
        js = np.zeros((4, 8))
        js[:, :4] = -np.diag(self.ws.k)
        js[:, 4:] = -np.diag(self.ws.c)
        j = np.zeros((8, 8))
        j[:4, 4:] = np.eye(4)
        j[4:, :] = (jc + js) / self.ws.inertia[:, None]
        return j

    def equilibrium_z(self) -> float:
        """z at which the two wheels carry W at y = roll = yaw = 0, at rest (Newton on the FMU's
        ∂Fz/∂z)."""
        x = np.zeros(8)
        x[1] = -5e-5  # in contact: at z = 0 the Hertz stiffness is 0
        for _ in range(30):
            fz = self.c.generalised(0.0, x)[1]
            dz = self.c.jacobian(0.0, x)[1, 1]
            step = (self.ws.load - fz) / dz
            x[1] += step
            if abs(step) < 1e-13:
                break
        return x[1]

    def x0(self, y0: float = 2e-3, yaw0: float = 1e-3) -> np.ndarray:
        x = np.zeros(8)
        x[0], x[1], x[3] = y0, self.z_eq, yaw0
        return x


# ------------------------------------------------------------------------------------- integrators
def rk4(p: Problem, h: float, t_end: float, x0: np.ndarray):
    n = int(round(t_end / h))
    xs = np.empty((n + 1, 8))
    xs[0] = x = x0.copy()
    for i in range(n):
        t = i * h
        k1 = p.f(t, x)
        k2 = p.f(t + h / 2, x + h / 2 * k1)
        k3 = p.f(t + h / 2, x + h / 2 * k2)
        k4 = p.f(t + h, x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        p.c.completed(t + h, x)
        xs[i + 1] = x
    return np.arange(n + 1) * h, xs


def held(p: Problem, h: float, t_end: float, x0: np.ndarray, substeps: int = 10):
    """Co-simulation: the forces at the step's start held over it (the FMU sees the state at the
    communication points only). Stops when the state leaves the FMU's range (it reports an error)."""
    n = int(round(t_end / h))
    xs = np.full((n + 1, 8), np.nan)
    xs[0] = x = x0.copy()
    for i in range(n):
        t = i * h
        try:
            fc = p.c.generalised(t, x)
        except Exception:
            break
        s = h / substeps
        for _ in range(substeps):
            k1 = p.rhs_with(x, fc)
            k2 = p.rhs_with(x + s / 2 * k1, fc)
            k3 = p.rhs_with(x + s / 2 * k2, fc)
            k4 = p.rhs_with(x + s * k3, fc)
            x = x + s / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if not np.all(np.isfinite(x)) or abs(x[1] - p.z_eq) > 0.01:
            break
        try:
            p.c.completed(t + h, x)
        except Exception:
            break
        xs[i + 1] = x
    return np.arange(n + 1) * h, xs


def bdf2(p: Problem, h: float, t_end: float, x0: np.ndarray, tol: float = 1e-10, max_newton: int = 8):
    """BDF2 (the first step implicit Euler), Newton on r(x) = x − Σ a_j x_j − β h f(x), the
    Jacobian I − β h ∂f/∂x from the FMU once per step."""
    n = int(round(t_end / h))
    xs = np.empty((n + 1, 8))
    xs[0] = x0
    iters = []
    for i in range(n):
        t = (i + 1) * h
        if i == 0:
            base, beta = xs[0], 1.0
        else:
            base, beta = (4 * xs[i] - xs[i - 1]) / 3, 2.0 / 3.0
        x = xs[i] + (xs[i] - xs[i - 1] if i > 0 else 0.0)   # extrapolated start
        m = np.eye(8) - beta * h * p.jac(t, x)
        for k in range(max_newton):
            r = x - base - beta * h * p.f(t, x)
            dx = np.linalg.solve(m, -r)
            x = x + dx
            if np.max(np.abs(dx[:4])) < tol:
                break
        iters.append(k + 1)
        p.c.completed(t, x)
        xs[i + 1] = x
    return np.arange(n + 1) * h, xs, iters


S6 = np.sqrt(6.0)
#: Radau IIA, 3 stages (order 5, L-stable, stiffly accurate): nodes and coefficients.
RADAU_C = np.array([(4 - S6) / 10, (4 + S6) / 10, 1.0])
RADAU_A = np.array([
    [(88 - 7 * S6) / 360, (296 - 169 * S6) / 1800, (-2 + 3 * S6) / 225],
    [(296 + 169 * S6) / 1800, (88 + 7 * S6) / 360, (-2 - 3 * S6) / 225],
    [(16 - S6) / 36, (16 + S6) / 36, 1 / 9],
])


def radau_fixed(p: Problem, h: float, t_end: float, x0: np.ndarray, tol: float = 1e-12,
                max_newton: int = 10):
    """Radau IIA (3 stages) at the fixed step h: the stage increments Z solve
    Z = h (A ⊗ I) f(x_n + Z) by a simplified Newton iteration on I − h A ⊗ J, J the FMU's
    Jacobian at the step's start; x_{n+1} = x_n + Z_3."""
    n = int(round(t_end / h))
    xs = np.empty((n + 1, 8))
    xs[0] = x = x0.copy()
    iters = []
    for i in range(n):
        t = i * h
        m = np.eye(24) - h * np.kron(RADAU_A, p.jac(t, x))
        z = np.zeros((3, 8))
        for k in range(max_newton):
            f = np.array([p.f(t + RADAU_C[j] * h, x + z[j]) for j in range(3)])
            g = z - h * RADAU_A @ f
            dz = np.linalg.solve(m, -g.ravel()).reshape(3, 8)
            z += dz
            if np.max(np.abs(dz[:, :4])) < tol:
                break
        iters.append(k + 1)
        x = x + z[2]
        p.c.completed(t + h, x)
        xs[i + 1] = x
    return np.arange(n + 1) * h, xs, iters


def radau(p: Problem, t_end: float, x0: np.ndarray, max_step: float = 1e-3, rtol: float = 1e-6):
    """scipy's Radau IIA with the FMU's Jacobian; each accepted step completes an integrator step."""
    from scipy.integrate import Radau

    atol = np.array([1e-8, 1e-9, 1e-8, 1e-8, 1e-5, 1e-6, 1e-5, 1e-5])
    s = Radau(p.f, 0.0, x0, t_end, max_step=max_step, rtol=rtol, atol=atol, jac=p.jac)
    ts, xs = [0.0], [x0.copy()]
    while s.status == "running":
        s.step()
        p.c.completed(s.t, s.y)
        ts.append(s.t)
        xs.append(s.y.copy())
    if s.status != "finished":
        raise RuntimeError(f"Radau: {s.status}")
    return np.array(ts), np.array(xs), s.nfev, s.njev


# ------------------------------------------------------------------------------------- comparison
NAMES = ("y", "z", "roll", "yaw")


def deviation(t, xs, t_ref, x_ref) -> dict:
    """Per coordinate: the largest |x − x_ref| over the run (the reference interpolated at t),
    relative to the reference's largest excursion from its start (z: from z_eq)."""
    out = {}
    for k, name in enumerate(NAMES):
        ref = np.interp(t, t_ref, x_ref[:, k])
        span = np.max(np.abs(x_ref[:, k] - (x_ref[-1, k] if name == "z" else 0.0)))
        ok = np.isfinite(xs[:, k])
        err = np.max(np.abs(xs[ok, k] - ref[ok])) if ok.any() else np.inf
        out[name] = {"max_abs": float(err), "relative": float(err / span) if span > 0 else float("inf"),
                     "reached_s": float(t[ok][-1])}
    return out


def run(model: str = "Hertz", duration: float = 0.3, h: float = 1e-3, h_ref: float = 1e-5,
        fmu=None, log=print) -> dict:
    fmu = Path(fmu) if fmu else cosim.DEFAULT_FMU
    ws = Wheelset.crh2()
    res: dict = {"model": model, "duration_s": duration, "h_s": h, "h_reference_s": h_ref,
                 "wheelset": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in asdict(ws).items()}}

    def fresh():
        c = MeContact(fmu, model, ws)
        return c, Problem(ws, c)

    c, p = fresh()
    res["z_eq_m"] = p.z_eq
    jz = p.jac(0.0, p.x0(0.0, 0.0))
    res["vertical_stiffness_N_per_m"] = float(-jz[5, 1] * ws.m)
    res["vertical_frequency_Hz"] = float(np.sqrt(-jz[5, 1]) / (2 * np.pi))
    x0 = p.x0()
    tic = time.perf_counter()
    t_ref, x_ref = rk4(p, h_ref, duration, x0)
    res["reference"] = {"evaluations": c.evaluations, "wall_s": time.perf_counter() - tic,
                        "distance_m": c.distance()}
    log(f"reference RK4 at {h_ref * 1e6:.0f} µs: {c.evaluations} evaluations, {res['reference']['wall_s']:.1f} s")
    c.close()
    runs = {}
    for name in ("held", "rk4", "bdf2", "radau_fixed", "radau"):
        c, p = fresh()
        tic = time.perf_counter()
        extra = {}
        if name == "held":
            t, xs = held(p, h, duration, x0)
        elif name == "rk4":
            try:
                t, xs = rk4(p, h, duration, x0)
            except Exception as e:  # the FMU refuses a state beyond its range
                t, xs = np.arange(int(round(duration / h)) + 1) * h, np.full((int(round(duration / h)) + 1, 8), np.nan)
                extra["error"] = str(e).splitlines()[0]
        elif name in ("bdf2", "radau_fixed"):
            t, xs, iters = (bdf2 if name == "bdf2" else radau_fixed)(p, h, duration, x0)
            extra["newton_iterations_mean"] = float(np.mean(iters))
            extra["newton_iterations_max"] = int(np.max(iters))
        else:
            t, xs, nfev, njev = radau(p, duration, x0, max_step=h)
            extra["steps"] = len(t) - 1
        wall = time.perf_counter() - tic
        dev = deviation(t, xs, t_ref, x_ref)
        runs[name] = {"evaluations": c.evaluations, "jacobians": c.jacobians, "wall_s": wall,
                      "deviation": dev, **extra}
        span = {n: float(np.max(np.abs(x_ref[:, k] - (x_ref[-1, k] if n == "z" else 0.0)))) for k, n in enumerate(NAMES)}
        res["reference_span"] = span
        log(f"{name:6s}: " + ", ".join(f"{k} {v['relative']:.2e} ({v['max_abs']:.2e})" for k, v in dev.items())
            + f"; reached {dev['y']['reached_s']:.3f} s; {c.evaluations} evaluations, {c.jacobians} Jacobians, "
            + f"{extra.get('steps', int(round(duration / h)))} steps, {wall:.1f} s")
        c.close()
    res["runs"] = runs
    res["reference_trajectory"] = {"t": t_ref[::100].tolist(), **{n: x_ref[::100, k].tolist() for k, n in enumerate(NAMES)}}
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="Hertz", choices=["Hertz", "KP", "RNHM"])
    ap.add_argument("--duration", type=float, default=0.3)
    ap.add_argument("--h", type=float, default=1e-3)
    ap.add_argument("--fmu", default=None)
    ap.add_argument("--out", default="")
    a = ap.parse_args(argv)
    res = run(a.model, a.duration, a.h, fmu=a.fmu)
    if a.out:
        out = Path(a.out).resolve()
        out.mkdir(parents=True, exist_ok=True)
        (out / f"force_element_{a.model}.json").write_text(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
