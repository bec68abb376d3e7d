//! Pipeline step 2 in the load modes: the approaches that carry the wheel loads (per wheel) and
//! the rigid wheelset's pose (z and roll) that carries them (Newton, with a bracketed fallback).

use super::WheelsetModel;
use super::settings::Inputs;
use crate::geometry::{Pose, Side};
use crate::normal::kp;
use crate::roots::{Illinois, illinois};

/// Newton iterations of the rigid wheelset's pose before the bracketed roll search takes over.
const RIGID_NEWTON_ITERATIONS: usize = 25;
/// The largest correction of a wheel's effective arm the pose Newton measures or carries over,
/// relative to the arm ([`WheelsetModel::rigid_newton_step`]).
const ARM_CORRECTION: f64 = 0.02;

impl WheelsetModel {
    /// Extra vertical approach (mm) that gives wheel i the vertical normal force `load`.
    pub(super) fn wheel_approach(&mut self, i: usize, load: f64) -> Option<f64> {
        let cands = self.geo[i].candidates();
        if cands.is_empty() {
            return if load <= 0.0 { Some(0.0) } else { None };
        }
        // first contact at d0 = min g/cos δ
        // (a vertical flank, n_z → 0, cannot be approached vertically)
        let d0 = cands
            .iter()
            .filter(|c| c.normal[2] > 1e-6)
            .map(|c| c.gap / c.normal[2])
            .fold(f64::INFINITY, f64::min);
        if !d0.is_finite() {
            return if load <= 0.0 { Some(0.0) } else { None };
        }
        self.approach_from(i, load, d0)
    }

    /// The root of wheel i's vertical force = `load` above its first contact at d0.
    pub(super) fn approach_from(&mut self, i: usize, load: f64, d0: f64) -> Option<f64> {
        let tol = self.settings.solve.load;
        if self.settings.normal_model().lateral_scan {
            // KP/RNHM: N(d) is continuous and increasing but not ∝ δ^{3/2} on conformal gaps
            // Start at d = 0 when the wheel already interpenetrates (d0 < 0): in the rigid-wheelset
            // iteration (and in a warm-started solve) the pose carries the load up to a small
            // correction, so the root lies near 0; else 0.05 mm past first contact.
            let guess = if d0 < -1e-6 {
                (d0 + 0.2).min(0.0)
            } else {
                d0 + 0.05
            };
            // warm: from the last evaluation on this geometry (free), else from d = 0 (the pose)
            let x0 = self.nh_last[i].map_or(0.0, |(d, _, _)| d);
            let gain = self.root_gain[i];
            if d0 < -1e-6
                && let Some(r) =
                    kp::warm_root(|d| self.wheel_vertical(i, d), load, d0, x0, gain, tol)
            {
                // (bounded: a step across a patch's birth measures a slope that is no gain)
                if let Some(g) = r.gain {
                    self.root_gain[i] = g.clamp(0.5, 2.0);
                }
                return Some(r.x);
            }
            return kp::monotone_root(|d| self.wheel_vertical(i, d).0, load, d0, guess, tol);
        }
        if load <= 0.0 {
            return Some(d0);
        }
        // bracket [lo, hi]
        let mut lo = d0;
        let mut hi = d0 + 0.05;
        let mut guard = 0;
        while self.wheel_vertical(i, hi).0 < load {
            lo = hi;
            hi = d0 + 2.0 * (hi - d0);
            guard += 1;
            if guard > 40 {
                return None;
            }
        }
        // safeguarded Newton
        let mut d = hi;
        for _ in 0..100 {
            let (f, df) = self.wheel_vertical(i, d);
            let r = f - load;
            if r.abs() <= tol * load {
                return Some(d);
            }
            if r > 0.0 {
                hi = d;
            } else {
                lo = d;
            }
            let mut dn = if df > 0.0 { d - r / df } else { f64::NAN };
            if !(dn > lo && dn < hi) {
                dn = 0.5 * (lo + hi);
            }
            if (hi - lo) < 1e-14 {
                return Some(dn);
            }
            d = dn;
        }
        None
    }

    /// Rigid wheelset: solve z and roll so that each wheel's vertical force (normal parts) equals
    /// its load minus `creep_vertical`.
    ///
    /// Newton on (z, roll), the Jacobian from each wheel's effective arm ([`Self::effective_arm`]);
    /// it converges quadratically while the contact points move smoothly. Where a contact point
    /// jumps (gauge corner, flange) Newton can cycle between the two sides of the jump; then a
    /// bracketed search on the roll takes over: at each roll the left wheel's needed approach d_L
    /// and the right's d_R follow from one geometry, a vertical translation by −d_L loads the left
    /// wheel, and the residual d_R − d_L falls monotonically with the roll (lifting the left side
    /// while keeping its load presses the right wheel down). Its root is the equilibrium — at a
    /// jump, the two-point contact where both contact points share the load.
    ///
    /// Returns the pose, whether it converged, and each wheel's remaining vertical approach at it
    /// (below the solve's tolerance when converged): the normal solve applies it, so the loads are
    /// met to the load tolerance rather than to the pose tolerance.
    pub(super) fn rigid_pose(
        &mut self,
        start: Pose,
        inp: &Inputs,
        creep_vertical: &[f64; 2],
    ) -> (Pose, bool, [f64; 2]) {
        let loads = [
            inp.loads[0] - creep_vertical[0],
            inp.loads[1] - creep_vertical[1],
        ];
        if let Some((p, d)) = self.rigid_pose_newton(start, inp, &loads, RIGID_NEWTON_ITERATIONS) {
            return (p, true, d);
        }
        let (p, ok) = self.rigid_pose_bracketed(start, inp, &loads);
        let d = [
            self.wheel_approach(0, loads[0]).unwrap_or(0.0),
            self.wheel_approach(1, loads[1]).unwrap_or(0.0),
        ];
        // not ok: the residual jumps across zero; the bracket's best pose is kept (flagged)
        (p, ok, if ok { d } else { [0.0; 2] })
    }

    /// One Newton step of [`Self::rigid_pose`] from `pose`: the geometry there and each wheel's
    /// approach d to its load; returns d, whether `pose` is accepted (both |d| within the pose
    /// tolerance), the wheels' effective arms (mm) for the step to the next pose and whether d are
    /// the roots (the normal solution at d is then each wheel's last evaluation). `None` where a
    /// wheel's approach is not found or the arms do not separate the wheels.
    ///
    /// KP/RNHM: each wheel is evaluated once, at the last evaluated approach on this geometry (0 on
    /// a new one), and its approach estimated from there by the root's first Newton step
    /// ([`Self::approach_estimate`]); only an accepted pose completes the roots. A pose that moves
    /// on costs one evaluation per wheel, not a root. The effective arms carry a correction
    /// measured from the approaches a roll step leaves (a secant update of the pose Newton's
    /// Jacobian: a roll also slides the wheel's section across its rail, which a vertical
    /// approach does not), started from the previous step's ([`Inputs::arms`]), so that the next
    /// pose carries the loads to the load tolerance at its first evaluation.
    pub(super) fn rigid_newton_step(
        &mut self,
        pose: Pose,
        inp: &Inputs,
        loads: &[f64; 2],
    ) -> Option<([f64; 2], bool, [f64; 2], bool)> {
        self.geometry_at(&pose, inp);
        let tol = self.pose_tolerance();
        let roll_step = self.last_roll_step.take();
        if !self.settings.normal_model().lateral_scan {
            let dl = self.wheel_approach(0, loads[0])?;
            let dr = self.wheel_approach(1, loads[1])?;
            let (al, ar) = (
                self.effective_arm(0, &pose, dl),
                self.effective_arm(1, &pose, dr),
            );
            if (al + ar).abs() < 100.0 || !(al + ar).is_finite() {
                return None;
            }
            return Some(([dl, dr], dl.abs() < tol && dr.abs() < tol, [al, ar], true));
        }
        let (mut d, roots) = match (
            self.approach_estimate(0, loads[0]),
            self.approach_estimate(1, loads[1]),
        ) {
            (Some((dl, cl)), Some((dr, cr))) => ([dl, dr], [cl, cr]),
            _ => (
                [
                    self.wheel_approach(0, loads[0])?,
                    self.wheel_approach(1, loads[1])?,
                ],
                [true; 2],
            ),
        };
        let geo_arms = [
            self.effective_arm(0, &pose, d[0]),
            self.effective_arm(1, &pose, d[1]),
        ];
        let bounded = |c: f64, a: f64| c.is_finite() && c.abs() <= ARM_CORRECTION * a.abs();
        if !self.arm_corr_init {
            self.arm_corr_init = true;
            for i in 0..2 {
                let c = inp.arms[i] - geo_arms[i];
                self.arm_corr[i] = if bounded(c, geo_arms[i]) { c } else { 0.0 };
            }
        } else if let Some(dphi) = roll_step
            && dphi.abs() > 1e-12
        {
            // the approaches left after the roll step dφ: d_L = dφ (a_L − a_L,used),
            // d_R = −dφ (a_R − a_R,used)
            let sign = [1.0, -1.0];
            for i in 0..2 {
                let c = self.arm_corr[i] + sign[i] * d[i] / dphi;
                if bounded(c, geo_arms[i]) {
                    self.arm_corr[i] = c;
                }
            }
        }
        let arms = [
            geo_arms[0] + self.arm_corr[0],
            geo_arms[1] + self.arm_corr[1],
        ];
        if (arms[0] + arms[1]).abs() < 100.0 || !(arms[0] + arms[1]).is_finite() {
            return None;
        }
        let accepted = d[0].abs() < tol && d[1].abs() < tol;
        if !accepted {
            return Some((d, false, arms, roots[0] && roots[1]));
        }
        for i in 0..2 {
            if !roots[i] {
                d[i] = self.wheel_approach(i, loads[i])?;
            }
        }
        Some((d, d[0].abs() < tol && d[1].abs() < tol, arms, true))
    }

    /// KP/RNHM: wheel i's vertical approach to `load` from one evaluation at the last evaluated
    /// approach on this geometry (0 on a new one): (d, true) when that evaluation meets the load
    /// (d is its approach), else (the first Newton step of [`kp::warm_root`] from it, false) — not
    /// evaluated. `None` where the wheel does not carry load there (the full root is needed).
    pub(super) fn approach_estimate(&mut self, i: usize, load: f64) -> Option<(f64, bool)> {
        let d0 = self.geo[i]
            .candidates()
            .iter()
            .filter(|c| c.normal[2] > 1e-6)
            .map(|c| c.gap / c.normal[2])
            .fold(f64::INFINITY, f64::min);
        if !(d0 < -1e-6 && load > 0.0) {
            return None;
        }
        let tol = self.settings.solve.load;
        let x0 = self.nh_last[i].map_or(0.0, |(d, _, _)| d);
        let (v0, dv0) = self.wheel_vertical(i, x0);
        if !(v0 > 0.0 && dv0 > 0.0 && v0.is_finite() && dv0.is_finite()) {
            return None;
        }
        if (v0 - load).abs() <= tol * load {
            return Some((x0, true));
        }
        let x = kp::warm_step(v0, dv0, load, x0, self.root_gain[i]);
        (x.is_finite() && x > d0).then_some((x, false))
    }

    /// Newton iterations of [`Self::rigid_pose`]; `None` if not converged in `iterations`.
    pub(super) fn rigid_pose_newton(
        &mut self,
        start: Pose,
        inp: &Inputs,
        loads: &[f64; 2],
        iterations: usize,
    ) -> Option<(Pose, [f64; 2])> {
        let mut pose = start;
        let tol = self.pose_tolerance();
        for _ in 0..iterations {
            self.geometry_at(&pose, inp);
            let dl = self.wheel_approach(0, loads[0])?;
            let dr = self.wheel_approach(1, loads[1])?;
            // converged when neither wheel needs to move: the geometry in place is the solution's
            if dl.abs() < tol && dr.abs() < tol {
                return Some((pose, [dl, dr]));
            }
            let (al, ar) = (
                self.effective_arm(0, &pose, dl),
                self.effective_arm(1, &pose, dr),
            );
            // move the wheels down by d: left by dz + dφ·a_L = −d_L, right by dz − dφ·a_R = −d_R
            // (a steep flange's negative arm can cancel the other wheel's: then the roll does not
            // separate the wheels and the bracketed search takes over)
            if (al + ar).abs() < 100.0 || !(al + ar).is_finite() {
                return None;
            }
            let dphi = (dr - dl) / (al + ar);
            let dz = -dl - dphi * al;
            pose.z += dz;
            pose.roll += dphi;
        }
        None
    }

    /// Tolerance (mm) on the wheels' vertical displacement in the rigid-wheelset solve
    /// ([`super::SolveTolerances::pose_mm`]).
    pub(super) fn pose_tolerance(&self) -> f64 {
        self.settings.solve.pose_mm
    }

    /// The bracketed roll search of [`Self::rigid_pose`]: for each roll, z is iterated
    /// (z ← z − d_L, a vertical translation) until the left wheel carries its load; the residual
    /// is then the right wheel's needed approach d_R, which falls monotonically with the roll.
    pub(super) fn rigid_pose_bracketed(
        &mut self,
        start: Pose,
        inp: &Inputs,
        loads: &[f64; 2],
    ) -> (Pose, bool) {
        let tol = self.pose_tolerance();
        let residual = |m: &mut Self, roll: f64, z: &mut f64| -> Option<f64> {
            for _ in 0..8 {
                let p = Pose {
                    roll,
                    z: *z,
                    ..start
                };
                m.geometry_at(&p, inp);
                let dl = m.wheel_approach(0, loads[0])?;
                *z -= dl;
                if dl.abs() < tol {
                    break;
                }
            }
            m.geometry_at(
                &Pose {
                    roll,
                    z: *z,
                    ..start
                },
                inp,
            );
            m.wheel_approach(1, loads[1])
        };
        let mut z = start.z;
        let mut a = start.roll;
        // the best pose seen (smallest |d_R| with the left wheel loaded), kept in case the residual
        // jumps across zero (a contact point that appears inside the interpenetration region: with
        // Hertz patches the load then cannot be matched exactly)
        let mut best = (f64::INFINITY, start);
        let track = |f: f64, roll: f64, z: f64, best: &mut (f64, Pose)| {
            if f.abs() < best.0 {
                *best = (f.abs(), Pose { roll, z, ..start });
            }
        };
        let Some(mut fa) = residual(self, a, &mut z) else {
            return (start, false);
        };
        track(fa, a, z, &mut best);
        // d_R > 0: the right wheel must come down, i.e. more roll: step toward the root, doubling
        let dir = fa.signum();
        let mut step = 2e-5;
        let mut b = a + dir * step;
        let Some(mut fb) = residual(self, b, &mut z) else {
            return (start, false);
        };
        let mut guard = 0;
        while fa * fb > 0.0 {
            guard += 1;
            if guard > 40 {
                return (start, false);
            }
            a = b;
            fa = fb;
            step *= 2.0;
            b = a + dir * step;
            match residual(self, b, &mut z) {
                Some(f) => fb = f,
                None => return (start, false),
            }
            track(fb, b, z, &mut best);
        }
        let closed = illinois(
            (a, fa),
            (b, fb),
            200,
            |m| {
                let fm = residual(self, m, &mut z)?;
                track(fm, m, z, &mut best);
                Some(fm)
            },
            |_, fm, a, b| fm.abs() < tol || (b - a).abs() < 1e-14,
        );
        let (m, fm) = match closed {
            Some(Illinois::Converged { x, fx } | Illinois::Exhausted { x, fx, .. }) => (x, fx),
            None => return (start, false),
        };
        if fm.abs() < 10.0 * tol {
            // the geometry of the last residual evaluation is that of (m, z)
            return (
                Pose {
                    roll: m,
                    z,
                    ..start
                },
                true,
            );
        }
        self.geometry_at(&best.1, inp);
        (best.1, false)
    }

    /// The lever with which a roll of the rigid wheelset moves wheel i onto its rail, in units of
    /// its vertical approach: a roll dφ (side frame) moves the wheel's contact point P by
    /// dφ x̂ × (P − C), which closes the normal gap of a patch by dφ (n_z (P−C)_y − n_y (P−C)_z), while
    /// a vertical approach dz closes it by n_z dz. Their ratio is the patch's effective arm
    /// (P−C)_y − (P−C)_z tan δ: the lateral arm on the tread, but of the opposite sign on a steep
    /// flange, where rolling mostly slides the wheel sideways into its rail. Patches in contact at
    /// the approach `d` are weighted with their contact stiffness.
    pub(super) fn effective_arm(&self, i: usize, pose: &Pose, d: f64) -> f64 {
        let s = Side::BOTH[i].sign();
        let c = [s * pose.y, self.asm.h0 + pose.z + self.wheel_z[i]];
        let (mut sw, mut swa) = (0.0, 0.0);
        let mut lowest: Option<(f64, f64)> = None;
        for c_k in self.geo[i].candidates() {
            let n = c_k.normal;
            if n[2] <= 1e-6 {
                continue;
            }
            let r = [c_k.wheel_pos[1] - c[0], c_k.wheel_pos[2] - c[1]];
            let arm = r[0] - r[1] * (n[1] / n[2]);
            let delta = d * n[2] - c_k.gap;
            if lowest.is_none_or(|(g, _)| c_k.gap_vertical < g) {
                lowest = Some((c_k.gap_vertical, arm));
            }
            if delta > 0.0 {
                // Hertz stiffness dN/dδ ∝ δ^{1/2} (also a fair weight for the other models)
                let w = delta.sqrt() * n[2] * n[2];
                sw += w;
                swa += w * arm;
            }
        }
        if sw > 0.0 {
            swa / sw
        } else {
            lowest.map(|(_, a)| a).unwrap_or(750.0)
        }
    }
}
