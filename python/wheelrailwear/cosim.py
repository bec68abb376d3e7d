"""Co-simulation of the CRH2-type car (vehicle.py) with one contact unit per wheelset: the
WheelRailWear FMU (FMI 2.0 co-simulation, through fmpy) or, while the FMU does not exist, the
Python stand-in (standin.py). The loop drives the FMU the way a multibody host would.

Coupling (docs/vehicle-run.md §4 gives the reasons, §5 the step study):
- `normalMode = prescribedLoad`: the FMU solves each wheelset's z and roll quasi-statically so that
  each wheel carries the load the vehicle model asks for; the wheel loads come from the wheelset's
  vertical and roll equilibrium (VehicleModel.wheel_loads). The stiff (≈1e9 N/m) normal contact is
  thereby not integrated explicitly — held forces on an undamped stiff spring grow at any step.
- `omegaMode = input` (default): the wheelset spin ω is a state of the vehicle model, coupled like
  the other DOFs; `freeRolling`: the FMU solves ω quasi-statically (the car follows solved.omega).
- Explicit parallel (Jacobi) scheme, step h (1 ms by default): at t_n all four units get the
  vehicle state at t_n; their forces are held over [t_n, t_n + h] while scipy integrates the car —
  stable while h·(creep damping rates 2 f22/(m V), 2 f11 a²/(I V), f11 r²/(I_y V) ≈ 120–300 1/s) is
  well below 2. By default (`coupling = "jacobian"`) the held forces get, inside the step only, the
  linear-creep variation F_n + J·(s(t) − s_n) with J from linear Kalker theory (creep damping of ẏ,
  ψ̇, ω and of the prescribed roll rate, the creep coupling ψ → F_y, the conicity moment y → M_z and
  the gravitational stiffness, relative to the rails' motion): at every communication point the force
  is the unit's own, so J only changes the error constant (≈ 10× smaller on the lateral forces).
- Track irregularities enter as RAIL DISPLACEMENTS (`rail.S.y`, `rail.S.z`), the wheelset pose
  staying absolute: a gauge change moves the two rails apart, which no wheelset pose can express.
  The rail velocity inputs are the velocities of the rail MATERIAL (creepages are relative
  velocities of material points): laterally the flexible rail's deflection rate u̇ (zero for a rigid
  track) — with the absolute yaw ψ the lateral creepage is then (ẏ − u̇)/V − ψ, right to first
  order, whereas the convected rate V·y' of the irregularity would add a spurious −y' — and
  vertically the convected rate V·z', which replaces the longitudinal slope of the rail that the
  FMU's cross-section geometry ignores (the wheel's contact point then has no velocity normal to
  the rail, as on the real sloped rail).
- The rails are laterally flexible (VehicleModel.rail_velocity: a massless rail on a spring–damper
  under each wheel, its deflection added to `rail.S.y`): on a rigid track the flange is a ≈ 3e9 N/m
  wall and a rigid wheelset arriving at 0.2 m/s climbs it (docs/vehicle-run.md §4.3). While a wheel
  touches its flange the loop takes substeps (RunConfig.flange_substeps); a step an FMU refuses is
  repeated from a few steps back with finer substeps (RunConfig.refine, fmi2Get/SetFMUstate).
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from . import fmu as wrw_fmu
from .vehicle import G, N_WS, StepInputs, VehicleModel, VehicleParams

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_FMU = ROOT / "target" / "fmu" / "WheelRailWear.fmu"

INPUT_NAMES = (
    "speed", "ws.y", "ws.z", "ws.roll", "ws.yaw", "ws.vy", "ws.vz", "ws.rollRate", "ws.yawRate",
    "ws.omega", "track.curvature", "friction", "load.left", "load.right",
    "rail.left.y", "rail.left.z", "rail.left.roll", "rail.left.vy", "rail.left.vz",
    "rail.left.rollRate", "rail.right.y", "rail.right.z", "rail.right.roll", "rail.right.vy",
    "rail.right.vz", "rail.right.rollRate",
)

#: Outputs the coupling needs (an FMU without one of them cannot be coupled).
REQUIRED_OUTPUTS = tuple(f"{s}.{q}" for s in ("left", "right")
                         for q in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")) + ("solved.z", "solved.roll")
#: Outputs read when they exist (recorded, or used for the contact arms).
OPTIONAL_OUTPUTS = tuple(f"{s}.{q}" for s in ("left", "right")
                         for q in ("N", "Tgamma", "p1.yTrack", "p2.yTrack", "p1.N", "p2.N",
                                   "p1.rollingRadius", "p1.creepLong", "p1.creepLat",
                                   "p1.contactAngle", "p2.contactAngle")) + ("solved.omega", "distance")
INT_OUTPUTS = ("left.patches", "right.patches", "status")
#: Wear outputs read every step when they exist (the arrays are read on demand, FmuContact.wear_depth).
WEAR_SCALARS = ("left.wearDepthMax", "right.wearDepthMax")


# ------------------------------------------------------------------------------------------ FMU
class FmuContact:
    """One instance of the WheelRailWear FMU (one wheelset): a `fmu.Instance` with the coupling's
    value references."""

    kind = "WheelRailWear FMU"

    def __init__(self, name: str, fmu_: "wrw_fmu.Fmu", parameters: dict, log=None):
        self.name, self.md = name, fmu_.md
        self.vars = fmu_.var
        missing = [n for n in INPUT_NAMES + REQUIRED_OUTPUTS if n not in self.vars]
        if missing:
            raise RuntimeError(f"{fmu_.path}: the FMU lacks variables the coupling needs: {missing}")
        self.inst = wrw_fmu.Instance(fmu_, name, parameters, strict=False)
        self.fmu = self.inst.s   # fmpy's FMU2Slave: the FMU states of the rollback
        self.ignored_parameters = self.inst.ignored
        if self.ignored_parameters and log:
            log(f"{self.name}: the FMU has no parameter(s) {self.ignored_parameters}: left at the FMU's defaults")
        self.vr_in = [self.vars[n].valueReference for n in INPUT_NAMES]
        # every step: the forces, the patch data and the wheel totals (36 values); the wear arrays
        # (4 × 201 values, a quarter of the getReal cost of a step with them) only on demand
        self.out_real = [n for n in REQUIRED_OUTPUTS + OPTIONAL_OUTPUTS + WEAR_SCALARS
                         if n in self.vars]
        self.vr_out = [self.vars[n].valueReference for n in self.out_real]
        self.out_int = [n for n in INT_OUTPUTS if n in self.vars]
        self.vr_int = [self.vars[n].valueReference for n in self.out_int]
        self.has_wear = all(f"{s}.wearDepth[1]" in self.vars for s in ("left", "right"))
        if self.has_wear:
            self.n_wear = sum(1 for n in self.vars if n.startswith("left.wearDepth["))
            self.vr_depth = [self.vars[f"{s}.wearDepth[{i}]"].valueReference
                             for s in ("left", "right") for i in range(1, self.n_wear + 1)]
            grid_names = [f"wearGrid[{i}]" for i in range(1, self.n_wear + 1)]
            right = [f"wearGridRight[{i}]" for i in range(1, self.n_wear + 1)]
            if not all(n in self.vars for n in right):
                right = grid_names
            self.wear_grid = np.array(self.fmu.getReal(
                [self.vars[n].valueReference for n in grid_names + right])).reshape(2, -1)

    def wear_depth(self) -> np.ndarray:
        """Accumulated wear depth since the start, (2, n) [left, right] in m, on `wear_grid`."""
        return np.array(self.fmu.getReal(self.vr_depth)).reshape(2, -1)

    def output_names(self) -> list:
        return self.out_real + self.out_int

    def step(self, t: float, h: float, u: dict) -> dict:
        """Set the inputs at t, do one step of h, return the outputs by name."""
        self.fmu.setReal(self.vr_in, [u[n] for n in INPUT_NAMES])
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        out = dict(zip(self.out_real, self.fmu.getReal(self.vr_out)))
        if self.vr_int:
            out.update(zip(self.out_int, self.fmu.getInteger(self.vr_int)))
        return out

    def terminate(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


def fmu_available(path: str | Path = DEFAULT_FMU) -> bool:
    """True when the FMU file exists (it still has to load and couple to be usable)."""
    return Path(path).is_file()


def default_fmu_parameters(rigid_slip: str = "plane", contact_model: str | None = None,
                           normal_mode: str = "prescribedLoad", omega_mode: str = "input") -> dict:
    """The FMU parameters of the vehicle run (the paper's case: LMA on CHN60, r0 = 0.43 m).

    normal_mode: 'prescribedLoad' (the FMU solves the rigid wheelset's z and roll) or
    'prescribedLoadPerWheel' (the roll is given — the rails' cross-level — and each wheel is pressed
    onto its rail until it carries its load). omega_mode: 'input' (ω is a state of the vehicle model)
    or 'freeRolling' (the FMU solves ω quasi-statically for zero torque about the axle; the vehicle
    model then follows solved.omega)."""
    if normal_mode not in ("prescribedLoad", "prescribedLoadPerWheel"):
        raise ValueError("the coupling needs a prescribed-load normal mode (docs/vehicle-run.md §4)")
    pars = {"wheelProfile": "LMA", "railProfile": "CHN60", "nominalRadius": 0.43,
            "normalMode": normal_mode, "omegaMode": omega_mode, "rigidSlip": rigid_slip}
    if contact_model:
        pars["contactModel"] = contact_model
    return pars


PROFILE_PARAMETERS = ("wheelProfile", "railProfile", "wheelProfileRight", "railProfileRight")


def apply_fmu_params(pars: dict, items) -> dict:
    """Apply NAME=VALUE overrides (a command line's --fmu-param) to pars and return it: a value that
    reads as a number becomes one; a profile parameter that names an existing file becomes its
    absolute path (the FMU looks a relative path up in its resources folder only, docs/fmu.md)."""
    for item in items:
        name, _, value = item.partition("=")
        name, value = name.strip(), value.strip()
        try:
            pars[name] = float(value)
        except ValueError:
            pars[name] = os.path.abspath(value) if name in PROFILE_PARAMETERS and os.path.isfile(value) else value
    return pars


def make_contacts(kind: str, fmu_path=DEFAULT_FMU, parameters: dict | None = None, log=print,
                  standin_params=None):
    """Four contact units, one per wheelset: kind 'fmu', 'standin' or 'auto' (the FMU if its file
    exists, else the stand-in). Returns (units, description, cleanup)."""
    from .standin import StandInContact

    parameters = parameters or default_fmu_parameters()
    if kind == "auto":
        kind = "fmu" if fmu_available(fmu_path) else "standin"
    if kind == "standin":
        units = [StandInContact(f"ws{j + 1}", standin_params, parameters) for j in range(N_WS)]
        return units, StandInContact.kind, lambda: None
    fmu_path = Path(fmu_path)
    fmu_ = wrw_fmu.Fmu(fmu_path)
    units = [FmuContact(f"ws{j + 1}", fmu_, parameters, log) for j in range(N_WS)]
    md = fmu_.md

    def cleanup():
        for unit in units:
            try:
                unit.terminate()
            except Exception:  # an instance in the Error state refuses fmi2Terminate
                pass
        fmu_.close()

    desc = f"{FmuContact.kind} {fmu_path} (GUID {md.guid}, generated {md.generationDateAndTime})"
    return units, desc, cleanup


# ------------------------------------------------------------------------------------ the loop
@dataclass
class RunConfig:
    """What a run needs besides the vehicle and the track."""

    speed: float = 300 / 3.6        # m/s
    distance: float = 300.0         # m run by the car
    step: float = 1e-3              # s, communication step (the step study: docs/vehicle-run.md §5)
    friction: float = 0.35
    x_start: float = 20.0           # m, car centre at t = 0 (the rear wheelset at x_start − 10 m)
    ws_y0: float = 0.0              # m, initial lateral shift of every wheelset
    omega0: float | None = None     # rad/s; None: V / stand-in rolling radius
    integrator: str = "RK45"        # a solve_ivp method, or "rk4" (fixed step, see integrate_step)
    omega_mode: str = "input"       # FMU omegaMode: "freeRolling" makes ω follow solved.omega
    coupling: str = "jacobian"      # "zoh": forces held; "jacobian": + linear-creep correction;
    #                                 "jacobian-v": the velocity (creep damping) terms only
    rtol: float = 1e-6
    record_every: int = 1
    progress_every: float = 0.0     # s of wall time between progress lines (0: none)
    shadow_every: int = 1           # shadow units are stepped every n-th step (with n·h)
    checkpoint_every_m: float = 0.0  # m between on_checkpoint calls (0: none)
    checkpoint_first_m: float = 0.0  # m of the first on_checkpoint call (0: checkpoint_every_m)
    refine: int = 4                 # > 1: a refused step is repeated from rollback_steps back with h/refine
    refine_max: int = 64            # the finest substep is h/refine_max
    flange_substeps: int = 16       # > 1: while a wheel touches its flange, substeps h/flange_substeps
    flange_hold_steps: int = 20     # base steps the flange substeps last after the last flange contact
    flange_angle: float = 0.5       # rad: a patch steeper than this counts as a flange contact (the
                                    # flange wall; a worn tread's grooves reach 0.45 rad: §4.2 of docs/vehicle-run.md)
    rollback_steps: int = 10        # base steps kept (FMU states) for the rollback


@dataclass
class RunResult:
    """Time histories (one row per recorded step) and the run's bookkeeping."""

    columns: list
    data: np.ndarray
    timing: dict
    info: dict = field(default_factory=dict)

    def col(self, name: str) -> np.ndarray:
        return self.data[:, self.columns.index(name)]


class CoSimulation:
    """The car, its track and four contact units, stepped together."""

    def __init__(self, units, track, cfg: RunConfig, params: VehicleParams | None = None,
                 log=print, shadows=None, on_checkpoint=None, name: str = ""):
        """`shadows`: optional second set of contact units (one per wheelset) that get the same
        inputs as `units` every `cfg.shadow_every` steps (a step of shadow_every·h) but do not act
        on the car — the paper's local contact analysis with another rigid slip on the same global
        kinematics. `on_checkpoint(cosim, distance_m)` is called every cfg.checkpoint_every_m."""
        self.units, self.track, self.cfg, self.log = units, track, cfg, log
        self.shadows = list(shadows or [])
        self.on_checkpoint = on_checkpoint
        self.name = f"[{name}] " if name else ""
        self.model = VehicleModel(params or VehicleParams())
        self.p = self.model.p
        a = self.p.contact_half_distance
        self.arms = np.full((N_WS, 2), a)
        self.fy_prev = np.zeros(N_WS)
        self.offset_z = np.zeros(N_WS)
        self.offset_roll = np.zeros(N_WS)
        self.rail_udot = np.zeros((N_WS, 2))   # u̇ of the flexible rails at the current step
        self.curve = getattr(track, "curve", None)
        self.curve_model = self.model.curve_terms() if self.curve is not None else None

    # -- rails and prescribed wheelset motion
    def rails_at(self, t: float):
        """Rail displacements, rates and accelerations at the four wheelsets, each (4 ws, 4 ch)."""
        v = self.cfg.speed
        x = self.cfg.x_start + v * t + self.model.ws_x
        return self.track.at(x, 0), v * self.track.at(x, 1), v * v * self.track.at(x, 2), x

    def prescribed(self, r0, r1, r2):
        """Wheelset z and roll following the rails (+ the FMU's last offsets): pos, vel, acc."""
        a2 = 2 * self.p.contact_half_distance
        out = []
        for r in (r0, r1, r2):
            z = 0.5 * (r[:, 2] + r[:, 3])
            roll = (r[:, 2] - r[:, 3]) / a2
            out.append(np.column_stack([z, roll]).ravel())
        out[0] = out[0] + np.column_stack([self.offset_z, self.offset_roll]).ravel()
        return out

    def curve_terms(self, t: float):
        """The curved track's constant terms over the step at t (vehicle_host's `curve_terms`):
        f_curve (or None on straight track), the yaw dampers' stroke offsets, cos φ and κ at the
        wheelsets."""
        cos_cant, kappa_ws = np.ones(N_WS), np.zeros(N_WS)
        if self.curve is None or not self.curve.any():  # a line.Curve
            return None, np.zeros(4), cos_cant, kappa_ws
        cm, c, v = self.curve_model, self.curve, self.cfg.speed
        x_car = self.cfg.x_start + v * t
        f = np.zeros(self.model.nf)
        for i in range(self.model.nf):
            x = x_car + cm["body_x"][i]
            if cm["lateral_mass"][i] != 0.0:
                k, _ = c.curvature(x)
                f[i] -= cm["lateral_mass"][i] * (v * v * k - G * c.cant(x))
            if cm["vertical_mass"][i] != 0.0:
                f[i] -= cm["vertical_mass"][i] * G * (1.0 - np.cos(c.cant(x)))
        for e, x_e in enumerate(cm["element_x"]):
            k, dk = c.curvature(x_car + x_e)
            f += k * np.asarray(cm["element_k"][e]) + v * dk * np.asarray(cm["element_c"][e])
        yaw = np.array([c.curvature(x_car + xd)[0] * off
                        for xd, off in zip(cm["yaw_damper_x"], cm["yaw_damper_offset"])])
        for j in range(N_WS):
            x = x_car + self.model.ws_x[j]
            cos_cant[j] = np.cos(c.cant(x))
            kappa_ws[j] = c.curvature(x)[0]
        return f, yaw, cos_cant, kappa_ws

    # -- one communication step
    def contact_inputs(self, x, ctx, loads, rails0, rails1, kappa=None) -> list:
        q, v, omega, _ = self.model.split(x)
        m = self.model
        u_rail = m.rail_deflection(x)
        ins = []
        for j in range(N_WS):
            u = {"speed": self.cfg.speed, "ws.y": q[m.i_ws_y[j]], "ws.z": ctx.pos_p[2 * j],
                 "ws.roll": ctx.pos_p[2 * j + 1], "ws.yaw": q[m.i_ws_yaw[j]],
                 "ws.vy": v[m.i_ws_y[j]], "ws.vz": ctx.vel_p[2 * j],
                 "ws.rollRate": ctx.vel_p[2 * j + 1], "ws.yawRate": v[m.i_ws_yaw[j]],
                 "ws.omega": omega[j], "track.curvature": 0.0 if kappa is None else kappa[j],
                 "friction": self.cfg.friction,
                 "load.left": loads[j, 0], "load.right": loads[j, 1]}
            for c, side in ((0, "left"), (1, "right")):
                u[f"rail.{side}.y"] = rails0[j, c] + u_rail[j, c]
                u[f"rail.{side}.z"] = rails0[j, 2 + c]
                # laterally the rail MATERIAL's velocity: the irregularity is fixed in space (its
                # convected rate V·y' is not a material velocity: η = ẏ/V − ψ with the absolute yaw
                # is exact to first order), the flexible rail's deflection rate u̇ is; vertically
                # the convected rate V·z' stands in for the longitudinal rail slope that the FMU's
                # cross-section geometry does not see, so that a wheel following its rail has no
                # normal velocity
                u[f"rail.{side}.vy"] = self.rail_udot[j, c]
                u[f"rail.{side}.vz"] = rails1[j, 2 + c]
                u[f"rail.{side}.roll"] = 0.0
                u[f"rail.{side}.rollRate"] = 0.0
            ins.append(u)
        return ins

    def absorb_outputs(self, outs, rails0):
        """Generalised contact forces on the free DOFs and spin torques; update arms/offsets."""
        m = self.model
        f = np.zeros(m.nf)
        torque = np.zeros(N_WS)
        a2 = 2 * self.p.contact_half_distance
        for j, o in enumerate(outs):
            f[m.i_ws_y[j]] = o["left.Fy"] + o["right.Fy"]
            f[m.i_ws_yaw[j]] = o["left.Mz"] + o["right.Mz"]
            torque[j] = o["left.My"] + o["right.My"]
            self.fy_prev[j] = o["left.Fy"] + o["right.Fy"]
            self.offset_z[j] = o["solved.z"] - 0.5 * (rails0[j, 2] + rails0[j, 3])
            self.offset_roll[j] = o["solved.roll"] - (rails0[j, 2] - rails0[j, 3]) / a2
        return f, torque

    def attach_jacobian(self, ctx, x, outs, rails1=None, with_positions=True):
        """Approximate ∂F/∂v of the contact forces for the step (linear Kalker theory): the creep
        damping −2·f22/V on each wheelset's lateral velocity, −2·f11·a²/V on its yaw rate and
        −Σ f11·r²/V on its spin, f11 and f22 those of the stand-in (the contact core's values at
        73.5 kN) scaled with (N/N0)^(2/3) by each wheel's normal force. It only shapes the force
        inside the step: at every communication point the force is the contact unit's own."""
        from .standin import StandInParams

        sp = StandInParams()
        m = self.model
        q, v, omega, _ = m.split(x)
        damping = np.zeros(m.nf)
        spin = np.zeros(N_WS)
        speed = abs(self.cfg.speed)
        a = self.p.contact_half_distance
        r = sp.rolling_radius
        for j, o in enumerate(outs):
            scale = sum(max(o.get(f"{s}.N", o[f"{s}.Fz"]), 0.0) ** (2 / 3) for s in ("left", "right"))
            scale /= sp.reference_load ** (2 / 3)
            damping[m.i_ws_y[j]] = -sp.f22 * scale / speed
            damping[m.i_ws_yaw[j]] = -sp.f11 * scale * a * a / speed
            spin[j] = -sp.f11 * scale * r * r / speed
        if self.cfg.omega_mode == "freeRolling":
            spin[:] = 0.0
        ctx.damping, ctx.v0 = damping, v.copy()
        ctx.spin_damping, ctx.omega0 = spin, omega.copy()
        ctx.roll_rate_gain = damping[m.i_ws_y] * r
        if with_positions:
            k = np.zeros((m.nf, m.nf))
            k_grav = 2 * sp.reference_load * sp.contact_angle_slope
            for j, o in enumerate(outs):
                iy, ip = m.i_ws_y[j], m.i_ws_yaw[j]
                scale = -damping[iy] * speed / sp.f22
                k[iy, ip] = sp.f22 * scale                      # ∂Fy/∂ψ = 2·f22
                k[iy, iy] = -k_grav                             # gravitational stiffness
                k[ip, iy] = -sp.f11 * scale * a * sp.conicity / r   # ∂Mz/∂y = −2·f11·a·λ/r
            ctx.stiffness, ctx.q0 = k, q.copy()
            ctx.rail_rate = 0.5 * (rails1[:, 0] + rails1[:, 1])

    def attach_rails(self, ctx, x, outs):
        """The flexible rails' share of the step: the held lateral force of each wheel, its creep
        damping D = f22·(N/N0)^(2/3)/V on the rail's lateral velocity (always used: the massless
        rail needs it, `VehicleModel.rail_velocity`), the rails' state at t0."""
        from .standin import StandInParams

        sp = StandInParams()
        m = self.model
        ctx.fy_wheel = np.array([[o["left.Fy"], o["right.Fy"]] for o in outs])
        n = np.array([[max(o.get(f"{s}.N", o[f"{s}.Fz"]), 0.0) for s in ("left", "right")] for o in outs])
        ctx.rail_creep_damping = sp.f22 * (n / sp.reference_load) ** (2 / 3) / abs(self.cfg.speed)
        ctx.rail_udot0 = self.rail_udot.copy()
        ctx.rail_u0 = m.rail_deflection(x).copy()
        if ctx.v0 is None:
            ctx.v0 = m.split(x)[1].copy()

    def update_arms(self, outs, x):
        """Lateral distances of the contact points from the wheelset centres (N-weighted patches)."""
        q = self.model.split(x)[0]
        for j, o in enumerate(outs):
            y = q[self.model.i_ws_y[j]]
            for c, side in ((0, "left"), (1, "right")):
                n1, n2 = o.get(f"{side}.p1.N", 0.0), o.get(f"{side}.p2.N", 0.0)
                if f"{side}.p1.yTrack" not in o or n1 + n2 <= 0:
                    continue
                yc = (n1 * o[f"{side}.p1.yTrack"] + n2 * o.get(f"{side}.p2.yTrack", 0.0)) / (n1 + n2)
                arm = abs(yc - y)
                if 0.5 < arm < 1.0:
                    self.arms[j, c] = arm

    def integrate_step(self, x, ctx, t0, h):
        """Advance the car over [t0, t0 + h] with the step's held forces."""
        cfg = self.cfg
        fun = lambda t, y: self.model.rhs(t, y, ctx)  # noqa: E731
        if cfg.integrator == "rk4":
            n_sub = max(1, int(np.ceil(h / 2.5e-4)))
            dt, y, t = h / n_sub, x.copy(), t0
            for _ in range(n_sub):
                k1 = fun(t, y)
                k2 = fun(t + dt / 2, y + dt / 2 * k1)
                k3 = fun(t + dt / 2, y + dt / 2 * k2)
                k4 = fun(t + dt, y + dt * k3)
                y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
                t += dt
            return y, 4 * n_sub
        sol = solve_ivp(fun, (t0, t0 + h), x, method=cfg.integrator, rtol=cfg.rtol,
                        atol=self.atol, first_step=0.5 * h)
        if not sol.success:
            raise RuntimeError(f"ODE solver failed at t = {t0:.4f} s: {sol.message}")
        return sol.y[:, -1], sol.nfev

    @property
    def atol(self) -> np.ndarray:
        """Absolute tolerances per state: 1e-9 m/rad, 1e-7 m/s, 1e-6 rad/s, 1e-9 m strokes and
        rail deflections."""
        m = self.model
        return np.concatenate([np.full(m.nf, 1e-9), np.full(m.nf, 1e-7), np.full(N_WS, 1e-6),
                               np.full(m.d_yaw.shape[0], 1e-9), np.full(2 * N_WS, 1e-9)])

    # -- the run
    def _comm_step(self, t: float, h: float, x: np.ndarray, shadow_h: float, record: bool):
        """One communication step [t, t + h] from the car's state x: inputs at t, every drive unit
        stepped by h (the shadows by shadow_h if it is > 0), the car integrated with the held forces
        and the interface Jacobian. Returns the new state; raises when a unit refuses the step."""
        cfg, m = self.cfg, self.model
        r0, r1, r2, xs = self.rails_at(t)
        pos, vel, acc = self.prescribed(r0, r1, r2)
        ctx = StepInputs(t, np.zeros(m.nf), np.zeros(N_WS), pos, vel, acc)
        ctx.f_curve, ctx.yaw_offset, cos_cant, kappa = self.curve_terms(t)
        loads = m.wheel_loads(x, ctx, self.fy_prev, self.arms, cos_cant)
        ins = self.contact_inputs(x, ctx, loads, r0, r1, kappa)
        self._last_inputs, self._last_x = ins, xs[0]
        tic = time.perf_counter()
        outs = [unit.step(t, h, u) for unit, u in zip(self.units, ins)]
        toc = time.perf_counter()
        if shadow_h > 0:
            for j, (unit, u) in enumerate(zip(self.shadows, ins)):
                o = unit.step(t, shadow_h, u)
                self.status_or |= int(o.get("status", 0))
                self.tgamma_sum_shadow[j] += [shadow_h * o.get(f"{s}.Tgamma", 0.0) for s in ("left", "right")]
        self.t_fmu += toc - tic
        self.t_shadow += time.perf_counter() - toc
        self.calls += len(self.units)
        self.shadow_calls += len(self.shadows) if shadow_h > 0 else 0
        for j, o in enumerate(outs):
            self.status_or |= int(o.get("status", 0))
            self.tgamma_sum[j] += [h * o.get(f"{s}.Tgamma", 0.0) for s in ("left", "right")]
        if cfg.omega_mode == "freeRolling":  # ω quasi-static, solved by the contact units
            x = x.copy()
            x[2 * m.nf:2 * m.nf + N_WS] = [o["solved.omega"] for o in outs]
        x_prev = x
        f, torque = self.absorb_outputs(outs, r0)
        self.update_arms(outs, x_prev)
        ctx.f_contact, ctx.spin_torque = f, torque
        if cfg.coupling in ("jacobian", "jacobian-v"):
            self.attach_jacobian(ctx, x, outs, r1, with_positions=cfg.coupling == "jacobian")
        elif cfg.coupling != "zoh":
            raise ValueError(f"unknown coupling {cfg.coupling!r}")
        self.attach_rails(ctx, x, outs)
        if record:
            self.rows.append(self._row(t, xs[0], x_prev, ins, outs, loads))
        tic = time.perf_counter()
        x, nf_ = self.integrate_step(x, ctx, t, h)
        self.rail_udot = m.rail_velocity(t + h, x, ctx)
        self.t_ode += time.perf_counter() - tic
        self.nfev += nf_
        if not np.all(np.isfinite(x)):
            raise RuntimeError(f"the state became non-finite at t = {t:.4f} s")
        self._last_outs = outs
        return x

    def flange_contact(self, outs) -> bool:
        """True when a wheel touches its flange: a patch whose contact angle exceeds
        cfg.flange_angle (the LMA tread's angles stay below ≈ 0.06 rad, a worn tread's grooves below
        ≈ 0.45 rad, the flange wall is steeper than 0.6 rad). A second patch alone does
        not count: a hollow-worn tread carries two patches at tread angles (the campaign's worn
        wheels), and those need no substeps."""
        lim = self.cfg.flange_angle
        for o in outs:
            for sd in ("left", "right"):
                for p in ("p1", "p2"):
                    if abs(o.get(f"{sd}.{p}.contactAngle", 0.0)) > lim:
                        return True
        return False

    def _snapshot(self, n: int, x: np.ndarray) -> dict:
        """Everything a continuation from base step n needs (the FMU states by fmi2GetFMUstate)."""
        return {"n": n, "x": x.copy(), "fy": self.fy_prev.copy(), "arms": self.arms.copy(),
                "oz": self.offset_z.copy(), "or": self.offset_roll.copy(),
                "tg": self.tgamma_sum.copy(), "tgs": self.tgamma_sum_shadow.copy(),
                "udot": self.rail_udot.copy(), "rows": len(self.rows),
                "fmu": [u.fmu.getFMUstate() for u in self.units + self.shadows]}

    def _restore(self, snap: dict) -> np.ndarray:
        for u, s in zip(self.units + self.shadows, snap["fmu"]):
            u.fmu.setFMUstate(s)
        self.fy_prev[:], self.arms[:] = snap["fy"], snap["arms"]
        self.offset_z[:], self.offset_roll[:] = snap["oz"], snap["or"]
        self.tgamma_sum[:], self.tgamma_sum_shadow[:] = snap["tg"], snap["tgs"]
        self.rail_udot[:] = snap["udot"]
        del self.rows[snap["rows"]:]
        return snap["x"].copy()

    def save_state(self, x: np.ndarray) -> dict:
        """Debugging aid: a picklable state of the run at the current base step (call it between
        base steps, e.g. from a subclass's _comm_step): the car, the coupling memory and the
        serialized FMU states (fmi2SerializeFMUstate). `sim.resume = state` before `run()`
        continues from it."""
        n, flange_until = self._loop
        fmus = []
        for u in self.units + self.shadows:
            st = u.fmu.getFMUstate()
            fmus.append(bytes(u.fmu.serializeFMUstate(st)))
            u.fmu.freeFMUstate(st)
        return {"n": n, "flange_until": flange_until, "x": x.copy(), "fy": self.fy_prev.copy(),
                "arms": self.arms.copy(), "oz": self.offset_z.copy(), "or": self.offset_roll.copy(),
                "tg": self.tgamma_sum.copy(), "tgs": self.tgamma_sum_shadow.copy(),
                "udot": self.rail_udot.copy(), "fmu": fmus}

    def load_state(self, st: dict):
        for u, b in zip(self.units + self.shadows, st["fmu"]):
            s = u.fmu.deSerializeFMUstate(b)
            u.fmu.setFMUstate(s)
            u.fmu.freeFMUstate(s)
        self.fy_prev[:], self.arms[:] = st["fy"], st["arms"]
        self.offset_z[:], self.offset_roll[:] = st["oz"], st["or"]
        self.tgamma_sum[:], self.tgamma_sum_shadow[:] = st["tg"], st["tgs"]
        self.rail_udot[:] = st["udot"]
        return st["x"].copy(), st["n"], st["flange_until"]

    def _free(self, snap: dict):
        for u, s in zip(self.units + self.shadows, snap["fmu"]):
            u.fmu.freeFMUstate(s)

    def run(self) -> RunResult:
        """The run. With cfg.refine > 1 (FMU units only) a step a unit refuses is not the end:
        every unit and the car go back to the oldest of the last cfg.rollback_steps base steps and
        repeat 2·rollback_steps base steps with substeps h/refine (then h/refine², …, up to
        cfg.refine_max), the shadows stepped with the same substeps — a hard flange contact is then
        followed more closely. A step that fails at the finest substep ends the run."""
        cfg, m = self.cfg, self.model
        omega0 = cfg.omega0 or cfg.speed / _standin_radius()
        x = m.initial_state(omega0, cfg.ws_y0)
        k_sh = max(1, int(cfg.shadow_every))
        h = cfg.step
        n_steps = int(round(cfg.distance / cfg.speed / h))
        if self.shadows:  # whole shadow steps: every unit covers the same distance
            n_steps = k_sh * max(1, n_steps // k_sh)   # whole shadow steps within the track
        columns = self._columns()
        self.rows = []
        self.t_fmu = self.t_ode = self.t_shadow = 0.0
        self.calls = self.shadow_calls = self.nfev = 0
        self.status_or = 0
        t_check = 0.0
        wall0 = time.perf_counter()
        last_progress = wall0
        failure = failed_inputs = None
        next_check = cfg.checkpoint_every_m if cfg.checkpoint_every_m > 0 else np.inf
        if cfg.checkpoint_first_m > 0 and cfg.checkpoint_every_m > 0:
            next_check = cfg.checkpoint_first_m
        self.tgamma_sum = np.zeros((N_WS, 2))          # Σ Tγ·h per wheel, drive units
        self.tgamma_sum_shadow = np.zeros((N_WS, 2))   # the same for the shadows
        can_refine = cfg.refine > 1 and all(hasattr(u, "fmu") for u in self.units + self.shadows)
        ring: list = []
        refine_until, level = -1, 1
        can_flange = cfg.flange_substeps > 1
        flange_sub, flange_until = max(1, int(cfg.flange_substeps)), -1
        self.substeps = self.flange_episodes = 0
        self.refinements = []
        n = 0
        if getattr(self, "resume", None) is not None:  # debugging: continue from save_state()
            x, n, flange_until = self.load_state(self.resume)
        while n < n_steps:
            self._loop = (n, flange_until)
            # a snapshot at every base step, whatever the shadows' rhythm: a shadow's state at n
            # already includes its step of k_sh·h taken at the last multiple of k_sh (with the same
            # inputs a repetition from n would give it), so any base step is a valid restart. (Only
            # at n % k_sh == 0, a large --shadow-every left the ring empty after the first
            # checkpoint and a refused step ended the run without any retry.)
            if can_refine:
                ring.append(self._snapshot(n, x))
                if len(ring) > max(1, cfg.rollback_steps + 1):
                    self._free(ring.pop(0))
            if n >= refine_until:
                level = 1
            sub = max(level, flange_sub if n < flange_until else 1)
            shadow_h = k_sh * h if (self.shadows and n % k_sh == 0) else 0.0
            try:
                if sub == 1:
                    x = self._comm_step(n * h, h, x, shadow_h, n % cfg.record_every == 0)
                else:
                    # substeps h/sub; the shadows keep their base rhythm (a step of k_sh·h with the
                    # inputs at the start of the base step: the wear sampling is unchanged)
                    for i in range(sub):
                        x = self._comm_step(n * h + i * h / sub, h / sub, x, shadow_h if i == 0 else 0.0,
                                            i == 0 and n % cfg.record_every == 0)
                    self.substeps += sub
                if can_flange and self.flange_contact(self._last_outs):
                    if n + 1 >= flange_until:
                        self.flange_episodes += 1
                    flange_until = n + 1 + cfg.flange_hold_steps
            except Exception as exc:  # noqa: BLE001 — a unit refused (or the ODE failed)
                t_fail = n * h
                if can_refine and ring and sub * cfg.refine <= cfg.refine_max:
                    level = max(sub, 1) * cfg.refine
                    snap = ring[0]
                    x = self._restore(snap)
                    for s in ring[1:]:
                        self._free(s)
                    ring = [snap]
                    refine_until = snap["n"] + 2 * max(cfg.rollback_steps, 1)
                    self.refinements.append({"t": t_fail, "x_m": cfg.x_start + cfg.speed * t_fail,
                                             "back_to_t": snap["n"] * h, "substeps": level,
                                             "reason": str(exc).splitlines()[0][:160]})
                    self.log(f"  {self.name}step refused at t = {t_fail:.4f} s ({exc}); back to "
                             f"t = {snap['n'] * h:.4f} s, substeps h/{level}")
                    n = snap["n"]
                    continue
                failure = f"contact unit failed at t = {t_fail:.4f} s (x = {self._last_x:.2f} m): {exc}"
                failed_inputs = self._last_inputs
                self.log("error: " + failure)
                break
            n += 1
            run_m = n * h * cfg.speed
            if self.on_checkpoint and (run_m >= next_check - 1e-9) and n % k_sh == 0 and n >= refine_until:
                tic = time.perf_counter()
                self.on_checkpoint(self, run_m)
                t_check += time.perf_counter() - tic
                next_check += cfg.checkpoint_every_m
                for snap in ring:   # a checkpoint is a barrier: no rollback behind it
                    self._free(snap)
                ring = []
            now = time.perf_counter()
            if cfg.progress_every and now - last_progress > cfg.progress_every:
                last_progress = now
                rate = run_m / (now - wall0)
                self.log(f"  {self.name}{100 * n / n_steps:5.1f} %  {run_m:8.1f} m"
                         f"  wall {now - wall0:7.1f} s  ({3.6 * rate:.2f} km/h of wall time, "
                         f"{(n_steps - n) * h * cfg.speed / max(rate, 1e-9) / 60:.1f} min left)")
        for s in ring:
            self._free(s)
        wall = time.perf_counter() - wall0
        timing = {"wall_s": wall, "contact_s": self.t_fmu, "shadow_s": self.t_shadow,
                  "vehicle_ode_s": self.t_ode, "checkpoint_s": t_check,
                  "other_s": wall - self.t_fmu - self.t_shadow - self.t_ode - t_check, "steps": n,
                  "steps_planned": n_steps, "rhs_evaluations": self.nfev,
                  "contact_calls": self.calls, "shadow_calls": self.shadow_calls,
                  "step_s": h, "host": "python"}
        info = {"status_or": self.status_or, "omega0": omega0, "failure": failure,
                "failed_inputs": failed_inputs, "distance_m": n * h * cfg.speed,
                "refinements": self.refinements, "flange_episodes": self.flange_episodes,
                "substeps": self.substeps}
        if self.units and all(getattr(u, "has_wear", False) for u in self.units) and failure is None:
            info["wear_depth"] = np.array([u.wear_depth() for u in self.units])
            info["wear_grid"] = self.units[0].wear_grid
        return RunResult(columns, np.array(self.rows), timing, info)

    def _columns(self) -> list:
        cols = ["t", "x_car"]
        for j in range(1, N_WS + 1):
            cols += [f"ws{j}.{q}" for q in ("y", "yrel", "yaw", "omega", "z", "roll", "load.left",
                                            "load.right", "Fy.left", "Fy.right", "Fx.left",
                                            "Fx.right", "Fz.left", "Fz.right", "Mz", "Tgamma.left",
                                            "Tgamma.right", "rail.left.y", "rail.left.z",
                                            "railDy.left", "railDy.right")]
        for b in ("car", "bogie1", "bogie2"):
            cols += [f"{b}.{s}" for s in ("y", "z", "roll", "pitch", "yaw")]
        cols += ["car.ay"]
        return cols

    def _row(self, t, x_car, x, ins, outs, loads) -> list:
        m = self.model
        q, v, omega, _ = m.split(x)
        u_rail = m.rail_deflection(x)
        row = [t, x_car]
        for j, (u, o) in enumerate(zip(ins, outs)):
            yrel = u["ws.y"] - 0.5 * (u["rail.left.y"] + u["rail.right.y"])
            row += [u["ws.y"], yrel, u["ws.yaw"], o.get("solved.omega", u["ws.omega"]),
                    o["solved.z"], o["solved.roll"],
                    loads[j, 0], loads[j, 1], o["left.Fy"], o["right.Fy"], o["left.Fx"],
                    o["right.Fx"], o["left.Fz"], o["right.Fz"], o["left.Mz"] + o["right.Mz"],
                    o.get("left.Tgamma", np.nan), o.get("right.Tgamma", np.nan),
                    u["rail.left.y"], u["rail.left.z"], u_rail[j, 0], u_rail[j, 1]]
        for b in range(3):
            row += [q[m.free_index[m.dof(b, s)]] for s in ("y", "z", "roll", "pitch", "yaw")]
        row.append(self._car_lateral_acc(x))
        return row

    def _car_lateral_acc(self, x) -> float:
        """Lateral acceleration of the car body's CG (m/s²) from the ODE right-hand side at rest
        forces (suspension only: the car carries no contact force)."""
        m = self.model
        zero = StepInputs(0.0, np.zeros(m.nf), np.zeros(N_WS), np.zeros(2 * N_WS),
                          np.zeros(2 * N_WS), np.zeros(2 * N_WS))
        dx = m.rhs(0.0, x, zero)
        return dx[m.nf + m.free_index[m.dof(0, "y")]]


def _standin_radius() -> float:
    from .standin import StandInParams

    return StandInParams().rolling_radius
