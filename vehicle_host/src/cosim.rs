//! The coupling loop of `examples/vehicle/cosim.py` (`CoSimulation.run`), compiled: the same
//! explicit parallel (Jacobi) scheme with the interface Jacobian, the flexible rails, the flange
//! substeps, the rollback of refused steps through fmi2Get/SetFMUstate, the shadow FMUs and the
//! checkpoints (docs/vehicle-run.md §4); the car integrated by RK4 (cosim's `rk4`).

use crate::fmi2::{FmuState, Instance, Library};
use crate::spec::{Param, Spec};
use crate::track::Track;
use crate::vehicle::{G, Jacobian, Mat, Model, N_WS, ND, NP, Rk4Work, Step};
use std::time::Instant;

/// The real outputs the loop reads, in this order (`cosim.COMPILED_OUTPUTS`).
pub const OUTPUTS: [&str; 31] = [
    "left.Fx",
    "left.Fy",
    "left.Fz",
    "left.Mx",
    "left.My",
    "left.Mz",
    "right.Fx",
    "right.Fy",
    "right.Fz",
    "right.Mx",
    "right.My",
    "right.Mz",
    "solved.z",
    "solved.roll",
    "solved.omega",
    "left.N",
    "right.N",
    "left.Tgamma",
    "right.Tgamma",
    "left.p1.yTrack",
    "left.p2.yTrack",
    "left.p1.N",
    "left.p2.N",
    "right.p1.yTrack",
    "right.p2.yTrack",
    "right.p1.N",
    "right.p2.N",
    "left.p1.contactAngle",
    "right.p1.contactAngle",
    "left.p2.contactAngle",
    "right.p2.contactAngle",
];
const FX: [usize; 2] = [0, 6];
const FY: [usize; 2] = [1, 7];
const FZ: [usize; 2] = [2, 8];
const MY: [usize; 2] = [4, 10];
const MZ: [usize; 2] = [5, 11];
const SOLVED_Z: usize = 12;
const SOLVED_ROLL: usize = 13;
const SOLVED_OMEGA: usize = 14;
const NN: [usize; 2] = [15, 16];
const TGAMMA: [usize; 2] = [17, 18];
const P_Y: [[usize; 2]; 2] = [[19, 20], [23, 24]];
const P_N: [[usize; 2]; 2] = [[21, 22], [25, 26]];
const P_ANGLE: [[usize; 2]; 2] = [[27, 29], [28, 30]];

/// One wheelset's outputs of a step.
#[derive(Debug, Clone, Copy)]
pub struct Out {
    pub r: [f64; OUTPUTS.len()],
    pub i: [i32; 3],
}

/// Columns of the recorded rows (`CoSimulation._columns`).
pub fn columns() -> Vec<String> {
    let mut c = vec!["t".to_string(), "x_car".to_string()];
    for j in 1..=N_WS {
        for q in [
            "y",
            "yrel",
            "yaw",
            "omega",
            "z",
            "roll",
            "load.left",
            "load.right",
            "Fy.left",
            "Fy.right",
            "Fx.left",
            "Fx.right",
            "Fz.left",
            "Fz.right",
            "Mz",
            "Tgamma.left",
            "Tgamma.right",
            "rail.left.y",
            "rail.left.z",
            "railDy.left",
            "railDy.right",
        ] {
            c.push(format!("ws{j}.{q}"));
        }
    }
    for b in ["car", "bogie1", "bogie2"] {
        for s in ["y", "z", "roll", "pitch", "yaw"] {
            c.push(format!("{b}.{s}"));
        }
    }
    c.push("car.ay".to_string());
    c
}

/// A checkpoint: the wear of every FMU and the Tγ·h sums.
pub struct Checkpoint {
    pub run_m: f64,
    pub settle: bool,
    pub drive: Vec<f64>,
    pub shadow: Vec<f64>,
    pub tgamma: [[f64; 2]; N_WS],
    pub tgamma_shadow: [[f64; 2]; N_WS],
}

/// A refinement after a refused step.
pub struct Refinement {
    pub t: f64,
    pub x_m: f64,
    pub back_to_t: f64,
    pub substeps: usize,
    pub reason: String,
}

/// What a run returns.
pub struct RunOutput {
    pub rows: Vec<Vec<f64>>,
    pub checkpoints: Vec<Checkpoint>,
    /// The wear depth at the end; after a failure, of the state before the refused step.
    pub final_wear: Option<Vec<f64>>,
    pub wear_grid: Vec<f64>,
    pub failure: Option<String>,
    pub failed_inputs: Option<Vec<f64>>,
    pub distance_m: f64,
    pub refinements: Vec<Refinement>,
    pub flange_episodes: usize,
    pub substeps: usize,
    pub status_or: i32,
    pub timing: Timing,
}

/// Where the time went.
#[derive(Default, Clone)]
pub struct Timing {
    pub wall_s: f64,
    pub contact_s: f64,
    pub shadow_s: f64,
    pub vehicle_ode_s: f64,
    pub checkpoint_s: f64,
    pub steps: usize,
    pub steps_planned: usize,
    pub rhs_evaluations: usize,
    pub contact_calls: usize,
    pub shadow_calls: usize,
}

/// Rails at the four wheelsets: displacements, rates, accelerations (per wheelset the channels
/// left.y, right.y, left.z, right.z) and the wheelsets' track positions.
type Rails = (
    [[f64; 4]; N_WS],
    [[f64; 4]; N_WS],
    [[f64; 4]; N_WS],
    [f64; N_WS],
);

/// The run's state at a step, for a rollback. Snapshots the run no longer needs go to a pool and
/// are overwritten in place by the next ones (the FMUs' states too): a step allocates nothing.
#[derive(Default)]
struct Snapshot {
    n: usize,
    x: Vec<f64>,
    fy: [f64; N_WS],
    arms: [[f64; 2]; N_WS],
    oz: [f64; N_WS],
    or: [f64; N_WS],
    tg: [[f64; 2]; N_WS],
    tgs: [[f64; 2]; N_WS],
    udot: [[f64; 2]; N_WS],
    rows: usize,
    fmu: Vec<FmuState>,
}

/// The car, its track and its FMUs.
pub struct CoSim<'a> {
    spec: &'a Spec,
    model: Model,
    track: Track,
    units: Vec<Instance<'a>>,
    shadows: Vec<Instance<'a>>,
    arms: [[f64; 2]; N_WS],
    fy_prev: [f64; N_WS],
    offset_z: [f64; N_WS],
    offset_roll: [f64; N_WS],
    rail_udot: [[f64; 2]; N_WS],
    tgamma_sum: [[f64; 2]; N_WS],
    tgamma_sum_shadow: [[f64; 2]; N_WS],
    status_or: i32,
    rows: Vec<Vec<f64>>,
    last_inputs: Vec<f64>,
    last_x: f64,
    last_outs: [Out; N_WS],
    work: Rk4Work,
    t_fmu: f64,
    t_shadow: f64,
    t_ode: f64,
    nfev: usize,
    calls: usize,
    shadow_calls: usize,
    vr_out: Vec<u32>,
    vr_int: Vec<u32>,
    /// The last step's interface Jacobian: its buffers serve the next one.
    jac_spare: Option<Jacobian>,
}

fn set_parameters(inst: &Instance, pars: &[Param]) -> Result<(), String> {
    for p in pars {
        match p.kind.as_str() {
            "Real" => inst.set_real(&[p.vr], &[p.real])?,
            "Integer" => inst.set_integer(&[p.vr], &[p.int])?,
            "String" => inst.set_string(p.vr, &p.string)?,
            k => return Err(format!("parameter {}: unknown kind {k}", p.vr)),
        }
    }
    Ok(())
}

fn instances<'a>(lib: &'a Library, pars: &[Param], tag: &str) -> Result<Vec<Instance<'a>>, String> {
    (0..N_WS)
        .map(|j| {
            let inst = Instance::new(lib, &format!("ws{}{tag}", j + 1))?;
            set_parameters(&inst, pars)?;
            inst.initialise()?;
            Ok(inst)
        })
        .collect()
}

impl<'a> CoSim<'a> {
    pub fn new(spec: &'a Spec, lib: &'a Library) -> Result<CoSim<'a>, String> {
        let model = Model::new(&spec.model)?;
        let track = Track::new(&spec.track)?;
        let units = instances(lib, &spec.drive_parameters, "")?;
        let shadows = match &spec.shadow_parameters {
            Some(p) => instances(lib, p, "s")?,
            None => Vec::new(),
        };
        if spec.vr.inputs.len() != 26
            || spec.vr.outputs.len() != OUTPUTS.len()
            || spec.vr.int_outputs.len() != 3
        {
            return Err("the value references do not match the host's lists".into());
        }
        let n = model.n_state();
        let nf = model.nf;
        let a = model.a;
        let blank = Out {
            r: [0.0; OUTPUTS.len()],
            i: [0; 3],
        };
        Ok(CoSim {
            spec,
            model,
            track,
            units,
            shadows,
            arms: [[a; 2]; N_WS],
            fy_prev: [0.0; N_WS],
            offset_z: [0.0; N_WS],
            offset_roll: [0.0; N_WS],
            rail_udot: [[0.0; 2]; N_WS],
            tgamma_sum: [[0.0; 2]; N_WS],
            tgamma_sum_shadow: [[0.0; 2]; N_WS],
            status_or: 0,
            rows: Vec::new(),
            last_inputs: Vec::new(),
            last_x: 0.0,
            last_outs: [blank; N_WS],
            work: Rk4Work::new(n, nf),
            t_fmu: 0.0,
            t_shadow: 0.0,
            t_ode: 0.0,
            nfev: 0,
            calls: 0,
            shadow_calls: 0,
            vr_out: spec.vr.outputs.clone(),
            vr_int: spec.vr.int_outputs.clone(),
            jac_spare: None,
        })
    }

    /// The wear depth (m) of a set of units, [unit][side][point] flattened.
    fn wear_depth(&self, shadows: bool) -> Result<Vec<f64>, String> {
        let set = if shadows { &self.shadows } else { &self.units };
        let vr = &self.spec.vr.wear_depth;
        let mut out = Vec::with_capacity(set.len() * vr.len());
        let mut buf = vec![0.0; vr.len()];
        for u in set {
            u.get_real(vr, &mut buf)?;
            out.extend_from_slice(&buf);
        }
        Ok(out)
    }

    /// Rails at the four wheelsets at t: (r0, r1, r2, x) per wheelset.
    fn rails_at(&self, t: f64) -> Result<Rails, String> {
        let v = self.spec.config.speed;
        let mut r0 = [[0.0; 4]; N_WS];
        let mut r1 = [[0.0; 4]; N_WS];
        let mut r2 = [[0.0; 4]; N_WS];
        let mut xs = [0.0; N_WS];
        for j in 0..N_WS {
            let x = self.spec.config.x_start + v * t + self.model.ws_x[j];
            xs[j] = x;
            r0[j] = self.track.at(x, 0)?;
            let d1 = self.track.at(x, 1)?;
            let d2 = self.track.at(x, 2)?;
            for c in 0..4 {
                r1[j][c] = v * d1[c];
                r2[j][c] = v * v * d2[c];
            }
        }
        Ok((r0, r1, r2, xs))
    }

    /// Wheelset z and roll following the rails (+ the FMU's last offsets): pos, vel, acc.
    fn prescribed(
        &self,
        r0: &[[f64; 4]; N_WS],
        r1: &[[f64; 4]; N_WS],
        r2: &[[f64; 4]; N_WS],
    ) -> [[f64; NP]; 3] {
        let a2 = 2.0 * self.model.a;
        let mut out = [[0.0; NP]; 3];
        for (k, r) in [r0, r1, r2].iter().enumerate() {
            for j in 0..N_WS {
                out[k][2 * j] = 0.5 * (r[j][2] + r[j][3]);
                out[k][2 * j + 1] = (r[j][2] - r[j][3]) / a2;
            }
        }
        for j in 0..N_WS {
            out[0][2 * j] += self.offset_z[j];
            out[0][2 * j + 1] += self.offset_roll[j];
        }
        out
    }

    /// The constant curve terms over a step at t (None on straight track).
    fn curve_terms(&self, t: f64) -> (Option<Vec<f64>>, [f64; ND], [f64; N_WS], [f64; N_WS]) {
        let mut cos_cant = [1.0; N_WS];
        let mut kappa_ws = [0.0; N_WS];
        let Some(cm) = &self.model.curve else {
            return (None, [0.0; ND], cos_cant, kappa_ws);
        };
        if !self.track.is_curved() {
            return (None, [0.0; ND], cos_cant, kappa_ws);
        }
        let v = self.spec.config.speed;
        let x_car = self.spec.config.x_start + v * t;
        let nf = self.model.nf;
        let mut f = vec![0.0; nf];
        for i in 0..nf {
            let x = x_car + cm.body_x[i];
            if cm.lateral_mass[i] != 0.0 {
                let (k, _) = self.track.curvature(x);
                let phi = self.track.cant(x);
                f[i] -= cm.lateral_mass[i] * (v * v * k - G * phi);
            }
            if cm.vertical_mass[i] != 0.0 {
                let phi = self.track.cant(x);
                f[i] -= cm.vertical_mass[i] * G * (1.0 - phi.cos());
            }
        }
        for (e, x_e) in cm.element_x.iter().enumerate() {
            let (k, dk) = self.track.curvature(x_car + x_e);
            for i in 0..nf {
                f[i] += k * cm.element_k[e][i] + v * dk * cm.element_c[e][i];
            }
        }
        let mut yaw = [0.0; ND];
        for k in 0..ND {
            yaw[k] = self.track.curvature(x_car + cm.yaw_damper_x[k]).0 * cm.yaw_damper_offset[k];
        }
        for j in 0..N_WS {
            let x = x_car + self.model.ws_x[j];
            cos_cant[j] = self.track.cant(x).cos();
            kappa_ws[j] = self.track.curvature(x).0;
        }
        (Some(f), yaw, cos_cant, kappa_ws)
    }

    /// One communication step [t, t + h] (`CoSimulation._comm_step`).
    fn comm_step(
        &mut self,
        t: f64,
        h: f64,
        x: &mut [f64],
        shadow_h: f64,
        record: bool,
    ) -> Result<(), String> {
        let cfg = &self.spec.config;
        let nf = self.model.nf;
        let (r0, r1, r2, xs) = self.rails_at(t)?;
        let [pos, vel, acc] = self.prescribed(&r0, &r1, &r2);
        let mut ctx = Step::zero(nf);
        ctx.t0 = t;
        ctx.pos_p = pos;
        ctx.vel_p = vel;
        ctx.acc_p = acc;
        let (f_curve, yaw_offset, cos_cant, kappa_ws) = self.curve_terms(t);
        ctx.f_curve = f_curve;
        ctx.yaw_offset = yaw_offset;
        let loads = self
            .model
            .wheel_loads(x, &ctx, &self.fy_prev, &self.arms, &cos_cant);
        // the inputs of every wheelset (cosim.INPUT_NAMES)
        let u_rail = self.model.rail_deflection(x);
        let mut ins = [[0.0f64; 26]; N_WS];
        for j in 0..N_WS {
            let iy = self.model.i_ws_y[j];
            let ip = self.model.i_ws_yaw[j];
            ins[j] = [
                cfg.speed,
                x[iy],
                ctx.pos_p[2 * j],
                ctx.pos_p[2 * j + 1],
                x[ip],
                x[nf + iy],
                ctx.vel_p[2 * j],
                ctx.vel_p[2 * j + 1],
                x[nf + ip],
                x[self.model.i_omega() + j],
                kappa_ws[j],
                cfg.friction,
                loads[j][0],
                loads[j][1],
                r0[j][0] + u_rail[j][0],
                r0[j][2],
                0.0,
                self.rail_udot[j][0],
                r1[j][2],
                0.0,
                r0[j][1] + u_rail[j][1],
                r0[j][3],
                0.0,
                self.rail_udot[j][1],
                r1[j][3],
                0.0,
            ];
        }
        self.last_inputs = ins.iter().flatten().copied().collect();
        self.last_x = xs[0];
        let tic = Instant::now();
        let mut outs = [Out {
            r: [0.0; OUTPUTS.len()],
            i: [0; 3],
        }; N_WS];
        for j in 0..N_WS {
            let u = &self.units[j];
            u.set_real(&self.spec.vr.inputs, &ins[j])?;
            u.do_step(t, h)?;
            u.get_real(&self.vr_out, &mut outs[j].r)?;
            u.get_integer(&self.vr_int, &mut outs[j].i)?;
        }
        let toc = Instant::now();
        if shadow_h > 0.0 {
            let mut o = Out {
                r: [0.0; OUTPUTS.len()],
                i: [0; 3],
            };
            for j in 0..self.shadows.len() {
                let u = &self.shadows[j];
                u.set_real(&self.spec.vr.inputs, &ins[j])?;
                u.do_step(t, shadow_h)?;
                u.get_real(&self.vr_out, &mut o.r)?;
                u.get_integer(&self.vr_int, &mut o.i)?;
                self.status_or |= o.i[2];
                for s in 0..2 {
                    self.tgamma_sum_shadow[j][s] += shadow_h * o.r[TGAMMA[s]];
                }
            }
        }
        self.t_fmu += (toc - tic).as_secs_f64();
        self.t_shadow += toc.elapsed().as_secs_f64();
        self.calls += N_WS;
        if shadow_h > 0.0 {
            self.shadow_calls += self.shadows.len();
        }
        for (j, o) in outs.iter().enumerate() {
            self.status_or |= o.i[2];
            for s in 0..2 {
                self.tgamma_sum[j][s] += h * o.r[TGAMMA[s]];
            }
        }
        if cfg.omega_mode == "freeRolling" {
            for j in 0..N_WS {
                x[self.model.i_omega() + j] = outs[j].r[SOLVED_OMEGA];
            }
        }
        // absorb_outputs
        let a2 = 2.0 * self.model.a;
        let mut f = vec![0.0; nf];
        let mut torque = [0.0; N_WS];
        for (j, o) in outs.iter().enumerate() {
            f[self.model.i_ws_y[j]] = o.r[FY[0]] + o.r[FY[1]];
            f[self.model.i_ws_yaw[j]] = o.r[MZ[0]] + o.r[MZ[1]];
            torque[j] = o.r[MY[0]] + o.r[MY[1]];
            self.fy_prev[j] = o.r[FY[0]] + o.r[FY[1]];
            self.offset_z[j] = o.r[SOLVED_Z] - 0.5 * (r0[j][2] + r0[j][3]);
            self.offset_roll[j] = o.r[SOLVED_ROLL] - (r0[j][2] - r0[j][3]) / a2;
        }
        // update_arms
        for (j, o) in outs.iter().enumerate() {
            let y = x[self.model.i_ws_y[j]];
            for c in 0..2 {
                let (n1, n2) = (o.r[P_N[c][0]], o.r[P_N[c][1]]);
                if n1 + n2 <= 0.0 {
                    continue;
                }
                let yc = (n1 * o.r[P_Y[c][0]] + n2 * o.r[P_Y[c][1]]) / (n1 + n2);
                let arm = (yc - y).abs();
                if 0.5 < arm && arm < 1.0 {
                    self.arms[j][c] = arm;
                }
            }
        }
        ctx.f_contact = f;
        ctx.spin_torque = torque;
        let sp = &self.spec.standin;
        let speed = cfg.speed.abs();
        match cfg.coupling.as_str() {
            "jacobian" | "jacobian-v" => {
                let a = self.model.a;
                let r = sp.rolling_radius;
                // the last step's buffers, refilled (a step allocates nothing)
                let spare = self.jac_spare.take();
                let (mut damping, mut v0, mut spare_k) = match spare {
                    Some(j) => (j.damping, j.v0, j.stiffness),
                    None => (Vec::new(), Vec::new(), None),
                };
                damping.clear();
                damping.resize(nf, 0.0);
                let mut spin = [0.0; N_WS];
                for (j, o) in outs.iter().enumerate() {
                    let mut scale = 0.0;
                    for s in 0..2 {
                        scale += o.r[NN[s]].max(0.0).powf(2.0 / 3.0);
                    }
                    scale /= sp.reference_load.powf(2.0 / 3.0);
                    damping[self.model.i_ws_y[j]] = -sp.f22 * scale / speed;
                    damping[self.model.i_ws_yaw[j]] = -sp.f11 * scale * a * a / speed;
                    spin[j] = -sp.f11 * scale * r * r / speed;
                }
                if cfg.omega_mode == "freeRolling" {
                    spin = [0.0; N_WS];
                }
                let mut rr = [0.0; N_WS];
                for j in 0..N_WS {
                    rr[j] = damping[self.model.i_ws_y[j]] * r;
                }
                let stiffness = (cfg.coupling == "jacobian").then(|| {
                    let (mut k, mut q0) = match spare_k.take() {
                        Some((k, q0, _)) => (k, q0),
                        None => (Mat::zeros(nf, nf), Vec::new()),
                    };
                    k.a.fill(0.0);
                    let k_grav = 2.0 * sp.reference_load * sp.contact_angle_slope;
                    for j in 0..N_WS {
                        let (iy, ip) = (self.model.i_ws_y[j], self.model.i_ws_yaw[j]);
                        let scale = -damping[iy] * speed / sp.f22;
                        k.a[iy * nf + ip] = sp.f22 * scale;
                        k.a[iy * nf + iy] = -k_grav;
                        k.a[ip * nf + iy] = -sp.f11 * scale * a * sp.conicity / r;
                    }
                    let mut rail_rate = [0.0; N_WS];
                    for j in 0..N_WS {
                        rail_rate[j] = 0.5 * (r1[j][0] + r1[j][1]);
                    }
                    q0.clear();
                    q0.extend_from_slice(&x[..nf]);
                    (k, q0, rail_rate)
                });
                let mut omega0 = [0.0; N_WS];
                omega0.copy_from_slice(&x[self.model.i_omega()..self.model.i_omega() + N_WS]);
                v0.clear();
                v0.extend_from_slice(&x[nf..2 * nf]);
                ctx.jac = Some(Jacobian {
                    damping,
                    v0,
                    spin_damping: spin,
                    omega0,
                    roll_rate_gain: rr,
                    stiffness,
                });
            }
            "zoh" => {}
            c => return Err(format!("unknown coupling {c:?}")),
        }
        // attach_rails
        let mut cd = [[0.0; 2]; N_WS];
        for (j, o) in outs.iter().enumerate() {
            ctx.fy_wheel[j] = [o.r[FY[0]], o.r[FY[1]]];
            for s in 0..2 {
                cd[j][s] =
                    sp.f22 * (o.r[NN[s]].max(0.0) / sp.reference_load).powf(2.0 / 3.0) / speed;
            }
        }
        ctx.rail_creep_damping = Some(cd);
        ctx.rail_udot0 = self.rail_udot;
        ctx.rail_u0 = self.model.rail_deflection(x);
        if record {
            let row = self.row(t, xs[0], x, &ins, &outs, &loads);
            self.rows.push(row);
        }
        let tic = Instant::now();
        self.nfev += self.model.rk4(x, &ctx, t, h, &mut self.work);
        self.rail_udot = self.model.rail_velocity(x, &ctx);
        self.t_ode += tic.elapsed().as_secs_f64();
        if !x.iter().all(|v| v.is_finite()) {
            return Err(format!("the state became non-finite at t = {t:.4} s"));
        }
        self.last_outs = outs;
        self.jac_spare = ctx.jac.take();
        Ok(())
    }

    /// A recorded row (`CoSimulation._row`).
    fn row(
        &self,
        t: f64,
        x_car: f64,
        x: &[f64],
        ins: &[[f64; 26]; N_WS],
        outs: &[Out; N_WS],
        loads: &[[f64; 2]; N_WS],
    ) -> Vec<f64> {
        let u_rail = self.model.rail_deflection(x);
        let mut row = vec![t, x_car];
        for j in 0..N_WS {
            let u = &ins[j];
            let o = &outs[j].r;
            let yrel = u[1] - 0.5 * (u[14] + u[20]);
            row.extend_from_slice(&[
                u[1],
                yrel,
                u[4],
                o[SOLVED_OMEGA],
                o[SOLVED_Z],
                o[SOLVED_ROLL],
                loads[j][0],
                loads[j][1],
                o[FY[0]],
                o[FY[1]],
                o[FX[0]],
                o[FX[1]],
                o[FZ[0]],
                o[FZ[1]],
                o[MZ[0]] + o[MZ[1]],
                o[TGAMMA[0]],
                o[TGAMMA[1]],
                u[14],
                u[15],
                u_rail[j][0],
                u_rail[j][1],
            ]);
        }
        for b in 0..3 {
            for s in 0..5 {
                row.push(x[self.model.body_dofs[b][s]]);
            }
        }
        // the car body's lateral acceleration from the suspension alone (cosim._car_lateral_acc)
        let zero = Step::zero(self.model.nf);
        let mut dx = vec![0.0; x.len()];
        let mut force = vec![0.0; self.model.nf];
        self.model.rhs(0.0, x, &zero, &mut dx, &mut force);
        row.push(dx[self.model.nf + self.model.body_dofs[0][0]]);
        row
    }

    /// A wheel touches its flange: a patch steeper than the flange angle (`cosim.flange_contact`;
    /// a second patch alone, as on a hollow-worn tread, does not count).
    fn flange_contact(&self) -> bool {
        let lim = self.spec.config.flange_angle;
        self.last_outs
            .iter()
            .any(|o| (0..2).any(|s| P_ANGLE[s].iter().any(|&k| o.r[k].abs() > lim)))
    }

    /// The state at step `n`, written over a snapshot of `pool` where it holds one.
    fn snapshot(&self, n: usize, x: &[f64], pool: &mut Vec<Snapshot>) -> Result<Snapshot, String> {
        let mut s = match pool.pop() {
            Some(mut s) => {
                for (u, st) in self.units.iter().chain(&self.shadows).zip(&mut s.fmu) {
                    u.get_state_into(st)?;
                }
                s.x.copy_from_slice(x);
                s
            }
            None => {
                let mut fmu = Vec::with_capacity(self.units.len() + self.shadows.len());
                for u in self.units.iter().chain(&self.shadows) {
                    fmu.push(u.get_state()?);
                }
                Snapshot {
                    x: x.to_vec(),
                    fmu,
                    ..Snapshot::default()
                }
            }
        };
        s.n = n;
        s.fy = self.fy_prev;
        s.arms = self.arms;
        s.oz = self.offset_z;
        s.or = self.offset_roll;
        s.tg = self.tgamma_sum;
        s.tgs = self.tgamma_sum_shadow;
        s.udot = self.rail_udot;
        s.rows = self.rows.len();
        Ok(s)
    }

    fn restore(&mut self, s: &Snapshot) -> Result<Vec<f64>, String> {
        for (u, st) in self.units.iter().chain(&self.shadows).zip(&s.fmu) {
            u.set_state(st)?;
        }
        self.fy_prev = s.fy;
        self.arms = s.arms;
        self.offset_z = s.oz;
        self.offset_roll = s.or;
        self.tgamma_sum = s.tg;
        self.tgamma_sum_shadow = s.tgs;
        self.rail_udot = s.udot;
        self.rows.truncate(s.rows);
        Ok(s.x.clone())
    }

    fn free(&self, s: Snapshot) {
        for (u, st) in self.units.iter().chain(&self.shadows).zip(s.fmu) {
            u.free_state(st);
        }
    }

    fn checkpoint(&self, run_m: f64, settle: bool) -> Result<Checkpoint, String> {
        Ok(Checkpoint {
            run_m,
            settle,
            drive: self.wear_depth(false)?,
            shadow: if self.shadows.is_empty() {
                Vec::new()
            } else {
                self.wear_depth(true)?
            },
            tgamma: self.tgamma_sum,
            tgamma_shadow: self.tgamma_sum_shadow,
        })
    }

    /// The run (`CoSimulation.run`), with the wear study's checkpoints.
    pub fn run(&mut self, log: &mut dyn FnMut(&str)) -> Result<RunOutput, String> {
        let cfg = self.spec.config.clone();
        let mut x = self.model.initial_state(cfg.omega0, cfg.ws_y0);
        let k_sh = cfg.shadow_every.max(1);
        let h = cfg.step;
        let mut n_steps = (cfg.distance / cfg.speed / h).round() as usize;
        if !self.shadows.is_empty() {
            n_steps = k_sh * (n_steps / k_sh).max(1);
        }
        let name = if cfg.name.is_empty() {
            String::new()
        } else {
            format!("[{}] ", cfg.name)
        };
        let wall0 = Instant::now();
        let mut last_progress = wall0;
        let mut t_check = 0.0;
        let mut failure: Option<String> = None;
        let mut failed_inputs = None;
        let mut recovered = false;
        let mut next_check = if cfg.checkpoint_every_m > 0.0 {
            cfg.checkpoint_every_m
        } else {
            f64::INFINITY
        };
        if cfg.checkpoint_first_m > 0.0 && cfg.checkpoint_every_m > 0.0 {
            next_check = cfg.checkpoint_first_m;
        }
        let mut checkpoints: Vec<Checkpoint> = Vec::new();
        let can_refine = cfg.refine > 1;
        let mut ring: Vec<Snapshot> = Vec::new();
        let mut pool: Vec<Snapshot> = Vec::new();
        let (mut refine_until, mut level) = (0usize, 1usize);
        let mut refine_active = false;
        let can_flange = cfg.flange_substeps > 1;
        let flange_sub = cfg.flange_substeps.max(1);
        let mut flange_until: Option<usize> = None;
        let (mut substeps, mut flange_episodes) = (0usize, 0usize);
        let mut refinements = Vec::new();
        let mut n = 0usize;
        while n < n_steps {
            if can_refine {
                let snap = self.snapshot(n, &x, &mut pool)?;
                ring.push(snap);
                if ring.len() > cfg.rollback_steps.max(1) + 1 {
                    pool.push(ring.remove(0));
                }
            }
            if !refine_active || n >= refine_until {
                level = 1;
                refine_active = false;
            }
            let in_flange = flange_until.is_some_and(|u| n < u);
            let sub = level.max(if in_flange { flange_sub } else { 1 });
            let shadow_h = if !self.shadows.is_empty() && n % k_sh == 0 {
                k_sh as f64 * h
            } else {
                0.0
            };
            let t = n as f64 * h;
            let result = if sub == 1 {
                self.comm_step(t, h, &mut x, shadow_h, n % cfg.record_every.max(1) == 0)
            } else {
                let mut r = Ok(());
                for i in 0..sub {
                    r = self.comm_step(
                        t + i as f64 * h / sub as f64,
                        h / sub as f64,
                        &mut x,
                        if i == 0 { shadow_h } else { 0.0 },
                        i == 0 && n % cfg.record_every.max(1) == 0,
                    );
                    if r.is_err() {
                        break;
                    }
                }
                if r.is_ok() {
                    substeps += sub;
                }
                r
            };
            match result {
                Ok(()) => {
                    if can_flange && self.flange_contact() {
                        if flange_until.is_none_or(|u| n + 1 >= u) {
                            flange_episodes += 1;
                        }
                        flange_until = Some(n + 1 + cfg.flange_hold_steps);
                    }
                }
                Err(e) => {
                    let t_fail = n as f64 * h;
                    if can_refine && !ring.is_empty() && sub.max(1) * cfg.refine <= cfg.refine_max {
                        level = sub.max(1) * cfg.refine;
                        let snap = ring.remove(0);
                        pool.append(&mut ring);
                        x = self.restore(&snap)?;
                        refine_until = snap.n + 2 * cfg.rollback_steps.max(1);
                        refine_active = true;
                        let reason: String =
                            e.lines().next().unwrap_or("").chars().take(160).collect();
                        log(&format!(
                            "  {name}step refused at t = {t_fail:.4} s ({reason}); back to t = {:.4} s, substeps h/{level}",
                            snap.n as f64 * h
                        ));
                        refinements.push(Refinement {
                            t: t_fail,
                            x_m: cfg.x_start + cfg.speed * t_fail,
                            back_to_t: snap.n as f64 * h,
                            substeps: level,
                            reason,
                        });
                        n = snap.n;
                        ring.push(snap);
                        continue;
                    }
                    let msg = format!(
                        "contact unit failed at t = {t_fail:.4} s (x = {:.2} m): {e}",
                        self.last_x
                    );
                    log(&format!("error: {msg}"));
                    failure = Some(msg);
                    failed_inputs = Some(self.last_inputs.clone());
                    // back to the state before the refused step, so that the run's wear up to
                    // the failure can be read (a derailed case of a wear campaign still rolled)
                    if let Some(snap) = ring.pop() {
                        self.restore(&snap)?;
                        n = snap.n;
                        self.free(snap);
                        recovered = true;
                    }
                    break;
                }
            }
            n += 1;
            let run_m = n as f64 * h * cfg.speed;
            if cfg.checkpoint_every_m > 0.0
                && run_m >= next_check - 1e-9
                && n % k_sh == 0
                && (!refine_active || n >= refine_until)
            {
                let tic = Instant::now();
                let settle = checkpoints.is_empty();
                checkpoints.push(self.checkpoint(run_m, settle)?);
                t_check += tic.elapsed().as_secs_f64();
                next_check += cfg.checkpoint_every_m;
                pool.append(&mut ring);
            }
            let now = Instant::now();
            if cfg.progress_every > 0.0 && (now - last_progress).as_secs_f64() > cfg.progress_every
            {
                last_progress = now;
                let wall = (now - wall0).as_secs_f64();
                let rate = run_m / wall;
                log(&format!(
                    "  {name}{:5.1} %  {run_m:8.1} m  wall {wall:7.1} s  ({:.2} km/h of wall time, {:.1} min left)",
                    100.0 * n as f64 / n_steps as f64,
                    3.6 * rate,
                    (n_steps - n) as f64 * h * cfg.speed / rate.max(1e-9) / 60.0
                ));
            }
        }
        for s in ring.drain(..).chain(pool.drain(..)) {
            self.free(s);
        }
        let distance_m = n as f64 * h * cfg.speed;
        let mut final_wear = None;
        if failure.is_none() || recovered {
            if cfg.checkpoint_every_m > 0.0
                && checkpoints
                    .last()
                    .is_none_or(|c| c.run_m < distance_m - 1.0)
            {
                checkpoints.push(self.checkpoint(distance_m, false)?);
            }
            final_wear = Some(self.wear_depth(false)?);
        }
        let mut wear_grid = vec![0.0; self.spec.vr.wear_grid.len()];
        self.units[0].get_real(&self.spec.vr.wear_grid, &mut wear_grid)?;
        let timing = Timing {
            wall_s: wall0.elapsed().as_secs_f64(),
            contact_s: self.t_fmu,
            shadow_s: self.t_shadow,
            vehicle_ode_s: self.t_ode,
            checkpoint_s: t_check,
            steps: n,
            steps_planned: n_steps,
            rhs_evaluations: self.nfev,
            contact_calls: self.calls,
            shadow_calls: self.shadow_calls,
        };
        Ok(RunOutput {
            rows: std::mem::take(&mut self.rows),
            checkpoints,
            final_wear,
            wear_grid,
            failure,
            failed_inputs,
            distance_m,
            refinements,
            flange_episodes,
            substeps,
            status_or: self.status_or,
            timing,
        })
    }
}
