//! Pipeline step 3: the creepages from the kinematics, the rigid slip and the tangential solution
//! of every patch, and the free-rolling ω.

use super::WheelsetModel;
use super::forces::patch_moment;
use super::settings::Inputs;
use crate::geometry::{PatchGeometry, Pose, Side};
use crate::roots::{Illinois, illinois};
use crate::tangential::creepage::{PatchKinematics, patch_kinematics};
use crate::tangential::fastsim::RollingDirection;
use crate::tangential::{PatchElastic, rigid_slip};
use crate::vec3::dot;

impl WheelsetModel {
    pub(super) fn kinematics(
        &self,
        i: usize,
        pose: &Pose,
        inp: &Inputs,
        omega: f64,
        p: &PatchGeometry,
    ) -> PatchKinematics {
        let side = Side::BOTH[i];
        let mut kin = inp.kin;
        kin.omega = omega;
        let h = self.asm.h0 + pose.z + self.wheel_z[i];
        patch_kinematics(
            &kin,
            side,
            pose,
            h,
            &inp.rails[i],
            self.asm.side(side).rail_origin,
            &inp.rail_velocities[i],
            p,
        )
    }

    /// FASTSIM on patch (i, k) with ω: fills its creep forces.
    pub(super) fn tangential_patch(
        &mut self,
        i: usize,
        n: usize,
        pose: &Pose,
        inp: &Inputs,
        omega: f64,
    ) {
        let pr = self.result.wheels[i].patches[n];
        let k = self.slots[i][n];
        let pk = self.kinematics(i, pose, inp, omega, &pr.geo);
        let s = self.settings;
        let nm = s.normal_model();
        let grid = &mut self.grids[i][k];
        if !nm.lateral_scan {
            grid.fill_ellipse(pr.a, pr.b, pr.normal, s.strips, s.elements, s.bound);
        }
        match (s.rigid_slip.surface(), nm.lateral_scan) {
            (None, _) => rigid_slip::set_plane(grid),
            (Some(surface), false) => rigid_slip::set_curved_quadratic(
                grid,
                surface,
                pr.geo.kappa_wheel,
                pr.geo.kappa_rail,
                pk.omega_lateral,
                pk.speed,
            ),
            (Some(surface), true) => rigid_slip::set_curved_from_scan(
                grid,
                &self.scans[i][k],
                surface,
                pk.omega_lateral,
                pk.speed,
            ),
        }
        // The patch frame (KP, RNHM with its patch angle): the lateral creepage and the spin along
        // the pressure-weighted normal n̄, continuous where the initial contact point O jumps
        // between two nearly equal minima of a flat gap; ξ stays O's, and the spin's share of the
        // longitudinal rigid slip stays O's too (folded into the strips' extra term), so that
        // w_x(y) keeps its exact form: w_x = ξ_O − (y − y_c) φ̄ + [w_x,extra + (φ̄ − φ_O)(y − y_c)].
        let mut creep = pk.creep;
        if nm.patch_frame {
            let mut g = pr.geo;
            g.normal = pr.normal_dir;
            g.angle = pr.angle;
            let pb = self.kinematics(i, pose, inp, omega, &g);
            creep.eta = pb.creep.eta;
            creep.phi = pb.creep.phi;
            let dphi = creep.phi - pk.creep.phi;
            let grid = &mut self.grids[i][k];
            if dphi != 0.0 {
                for j in 0..grid.n_strips() {
                    let st = grid.strip(j);
                    grid.set_wx_extra(j, st.wx_extra + dphi * (st.y - grid.y_c));
                }
            }
        }
        let grid = &mut self.grids[i][k];
        let elastic = PatchElastic {
            a: pr.a,
            b: pr.b,
            g_mod: s.elastic.shear_modulus(),
            nu: s.elastic.nu,
            creep_reduction: s.creep_reduction,
            elements: s.element_states,
        };
        let fs = &mut self.fs[i][k];
        crate::tangential::solve(
            s.tangential,
            grid,
            &creep,
            &elastic,
            inp.friction,
            RollingDirection::from_sign(pk.direction),
            fs,
            &mut self.fs_blend[i][k],
        );
        let p = &mut self.result.wheels[i].patches[n];
        p.creep = creep;
        p.creep_point = pk.creep;
        p.t_long = fs.fx;
        p.t_lat = fs.fy;
        p.m_spin = fs.mz;
        p.t_gamma = fs.t_gamma;
        p.t_gamma_local = fs.t_gamma_local;
        p.energy_balance = fs.energy_balance;
        p.fastsim_weight = fs.blend;
        p.adhesion = fs.adhesion_fraction;
    }

    pub(super) fn tangential_all(&mut self, pose: &Pose, inp: &Inputs, omega: f64) {
        for i in 0..2 {
            for k in 0..self.result.wheels[i].n {
                self.tangential_patch(i, k, pose, inp, omega);
            }
        }
    }

    /// Torque of the creep forces about the axle (N·mm, about +ŷ of the wheelset).
    pub(super) fn axle_torque(&self, pose: &Pose) -> f64 {
        let mut t = 0.0;
        for i in 0..2 {
            for p in self.result.wheels[i].patches() {
                // in the side frame the axle is ≈ +y_s for both wheels: the patch's moment about
                // the wheelset centre C, projected on the axle â
                let s = Side::BOTH[i].sign();
                let (sf, cf) = (s * pose.roll).sin_cos();
                let (sp, cp) = (s * pose.yaw).sin_cos();
                let axle = [-sp * cf, cp * cf, sf];
                let c = [0.0, s * pose.y, self.asm.h0 + pose.z + self.wheel_z[i]];
                t += dot(patch_moment(p, c), axle);
            }
        }
        t
    }

    /// ω for zero creep torque about the axle, from the starting value ω₀. The torque falls
    /// monotonically as ω rises (more ω, more backward slip at the contacts, more forward traction
    /// on the wheels), so a bracket is grown from ω₀ in steps that double, then closed by Illinois
    /// false position.
    pub(super) fn free_rolling_omega(&mut self, pose: &Pose, inp: &Inputs, w0: f64) -> Option<f64> {
        if self.result.wheels.iter().all(|w| w.n == 0) {
            return Some(w0);
        }
        let f = |m: &mut Self, w: f64| {
            m.tangential_all(pose, inp, w);
            m.axle_torque(pose)
        };
        let scale = w0.abs().max(1e-3);
        // torque tolerance: 1e-9 of μ N r over the wheels (≈ 0.01 N·mm at 73.5 kN)
        let n_sum: f64 = self.result.wheels.iter().map(|w| w.normal_sum()).sum();
        let t_tol = 1e-9 * inp.friction.abs().max(0.1) * n_sum * self.asm.wheelset.r0;
        let mut a = w0;
        let mut fa = f(self, a);
        if !fa.is_finite() {
            return None;
        }
        if fa.abs() <= t_tol {
            return Some(a);
        }
        // torque > 0 → ω too small: search upward (for V < 0 the same holds with ω < 0)
        let dir = fa.signum();
        let mut step = 1e-4 * scale;
        let mut b = a + dir * step;
        let mut fb = f(self, b);
        let mut guard = 0;
        while fa * fb > 0.0 {
            guard += 1;
            if guard > 40 {
                return None;
            }
            a = b;
            fa = fb;
            step *= 2.0;
            b = a + dir * step;
            fb = f(self, b);
            if !fb.is_finite() {
                return None;
            }
        }
        let closed = illinois(
            (a, fa),
            (b, fb),
            100,
            |m| Some(f(self, m)).filter(|fm| fm.is_finite()),
            // the last evaluation is at the returned ω: the patches hold its solution
            |_, fm, a, b| fm.abs() <= t_tol || (b - a).abs() < 1e-12 * scale,
        )?;
        let (a, b) = match closed {
            Illinois::Converged { x, .. } => return Some(x),
            Illinois::Exhausted { a, b, .. } => (a, b),
        };
        let m = 0.5 * (a + b);
        f(self, m);
        Some(m)
    }
}
