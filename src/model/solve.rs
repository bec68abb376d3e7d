//! The step: one call from the inputs to the result ([`WheelsetModel::solve`]) — the load modes'
//! outer iteration over geometry, normal solve, creep forces and their vertical parts, then the
//! forces and the wear.

use super::WheelsetModel;
use super::result::{
    MIN_WHEEL_LOAD, STATUS_CONFORMAL, STATUS_FLAT_GAP, STATUS_NOT_CONVERGED,
    STATUS_PATCH_TRUNCATED, STATUS_PROFILE_END, STATUS_TWO_POINT, WheelsetResult,
};
use super::settings::{Inputs, LoadMode, OmegaMode};
use crate::geometry::Side;

/// The most passes of the load solve (its fixed point on the creep forces' vertical parts).
const MAX_OUTER: usize = 30;
/// Passes of the load solve that take one Newton step of the rigid wheelset's pose each; past them
/// (a pose Newton does not settle, e.g. where a contact point jumps) each pass solves the pose
/// fully, with the bracketed fallback.
const INTERLEAVED_PASSES: usize = 12;

impl WheelsetModel {
    /// Solve one state.
    pub fn solve(
        &mut self,
        inp: &Inputs,
        mode: LoadMode,
        omega_mode: OmegaMode,
    ) -> &WheelsetResult {
        // a load below what a patch can carry is no load: the wheel is lifted
        let inp = &Inputs {
            loads: inp
                .loads
                .map(|l| if l >= MIN_WHEEL_LOAD { l } else { l.min(0.0) }),
            ..*inp
        };
        // the caches of the geometry and of the normal evaluations live within one solve (a solve
        // is a function of its inputs alone: a restored FMU state continues bit for bit)
        self.geo_valid = false;
        self.root_gain = inp
            .root_gain
            .map(|g| if g.is_finite() && g > 0.0 { g } else { 1.0 });
        self.arm_corr = [0.0; 2];
        self.arm_corr_init = false;
        self.last_roll_step = None;
        let mut status = 0u32;
        let mut pose = inp.pose;
        if mode == LoadMode::RigidWheelset {
            // warm: move the start pose by the approaches the change of the loads needs
            if let Some((dz, droll)) =
                load_pose_shift(&inp.loads, &inp.prev_loads, &inp.stiffness, &inp.arms)
            {
                pose.z += dz;
                pose.roll += droll;
            }
        }
        let mut omega = inp.kin.omega;
        if omega_mode == OmegaMode::FreeRolling
            && !(omega.is_finite() && omega * inp.kin.speed > 0.0)
        {
            omega = inp.kin.speed / self.asm.wheelset.r0;
        }
        // creep-force vertical parts, per wheel, fed back into the load solve
        let mut creep_vertical = if inp.creep_vertical.iter().all(|v| v.is_finite()) {
            inp.creep_vertical
        } else {
            [0.0; 2]
        };
        let mut approach = [0.0f64; 2];
        let mut prev_fixed: [Option<(f64, f64)>; 2] = [None; 2];
        // whether this pass's pose was accepted, and the arms of its Newton step
        let mut pose_accepted = true;
        let mut newton_arms: Option<[f64; 2]> = None;
        // whether the pass's approaches are roots (the normal solution there is the last
        // evaluation); a KP/RNHM pose step is taken from estimates
        let mut solved = true;
        self.est_load = match mode {
            LoadMode::Penetration => [0.0; 2],
            _ => [inp.loads[0].max(0.0), inp.loads[1].max(0.0)],
        };
        for outer in 0..MAX_OUTER {
            match mode {
                LoadMode::Penetration => {
                    self.geometry_at(&pose, inp);
                }
                LoadMode::PerWheel => {
                    self.geometry_touching(&pose, inp);
                    for side in Side::BOTH {
                        let i = side.index();
                        match self.wheel_approach(i, inp.loads[i] - creep_vertical[i]) {
                            Some(d) => approach[i] = d,
                            None => status |= STATUS_NOT_CONVERGED,
                        }
                    }
                }
                LoadMode::RigidWheelset => {
                    let loads = [
                        inp.loads[0] - creep_vertical[0],
                        inp.loads[1] - creep_vertical[1],
                    ];
                    // one Newton step of the pose per pass (KP/RNHM: one evaluation per wheel
                    // while the pose moves), the creep forces' vertical parts updated at each
                    // accepted pose (a warm solve needs two passes); where Newton does not settle,
                    // the full solve with its bracketed fallback
                    let step = if outer < INTERLEAVED_PASSES {
                        self.rigid_newton_step(pose, inp, &loads)
                    } else {
                        None
                    };
                    match step {
                        Some((d, accepted, arms, roots)) => {
                            approach = d;
                            pose_accepted = accepted;
                            newton_arms = Some(arms);
                            solved = roots;
                        }
                        None => {
                            let (p, ok, d) = self.rigid_pose(pose, inp, &creep_vertical);
                            pose = p;
                            newton_arms = None;
                            pose_accepted = true;
                            solved = true;
                            if !ok {
                                status |= STATUS_NOT_CONVERGED;
                            }
                            approach = d;
                        }
                    }
                }
            }
            if let (false, Some([al, ar])) = (pose_accepted, newton_arms)
                && outer + 1 < MAX_OUTER
                && mode == LoadMode::RigidWheelset
            {
                // the pose moves on: its normal solution and creep forces are not needed (the
                // creep forces' vertical parts stay; they are updated at an accepted pose)
                let dphi = (approach[1] - approach[0]) / (al + ar);
                pose.z += -approach[0] - dphi * al;
                pose.roll += dphi;
                self.last_roll_step = Some(dphi);
                continue;
            }
            // (the last pass of a solve that does not settle: the normal solution where each wheel
            // was last evaluated)
            let evaluated = if solved {
                approach
            } else {
                [0, 1].map(|i| self.nh_last[i].map_or(approach[i], |(d, _, _)| d))
            };
            self.normal_all(&evaluated);
            if omega_mode == OmegaMode::FreeRolling {
                // on success the patches already hold the solution at the returned ω
                match self.free_rolling_omega(&pose, inp, omega) {
                    Some(w) => omega = w,
                    None => {
                        status |= STATUS_NOT_CONVERGED;
                        self.tangential_all(&pose, inp, omega);
                    }
                }
            } else {
                self.tangential_all(&pose, inp, omega);
            }
            // penetration mode needs no iteration; after a failed load solve, iterating on the
            // creep forces' vertical parts would start from a pose that is not an equilibrium
            if mode == LoadMode::Penetration || status & STATUS_NOT_CONVERGED != 0 {
                break;
            }
            // Vertical parts of the creep forces: a fixed point x = G(x) (the creep forces depend on
            // the loads the normal solve carries). At a flange G' ≈ −0.4, so plain iteration
            // converges slowly: secant steps on r(x) = G(x) − x per wheel after the first one.
            // (While the pose is still moving, G comes from a pose that is not the equilibrium:
            // plain iteration then, and secant steps only between accepted poses.)
            let mut change = 0.0f64;
            let old_creep = creep_vertical;
            for i in 0..2 {
                let g: f64 = self.result.wheels[i]
                    .patches()
                    .iter()
                    .map(|p| p.t_lat * p.angle.sin())
                    .sum();
                let x = creep_vertical[i];
                let r = g - x;
                change = change.max(r.abs() / inp.loads[i].abs().max(1.0));
                let next = match prev_fixed[i] {
                    Some((xp, rp))
                        if pose_accepted && (r - rp).abs() > 1e-300 && (x - xp).abs() > 0.0 =>
                    {
                        x - r * (x - xp) / (r - rp)
                    }
                    _ => g,
                };
                prev_fixed[i] = pose_accepted.then_some((x, r));
                creep_vertical[i] = next;
            }
            if pose_accepted && change < self.settings.solve.load {
                break;
            }
            if let Some([al, ar]) = newton_arms {
                // the next pass's pose: the Newton step to this pass's approaches, corrected for the
                // change of the creep forces' vertical parts (by each wheel's stiffness), so that
                // the next pass's geometry carries the next loads
                let mut d = approach;
                for (i, di) in d.iter_mut().enumerate() {
                    let k = self.nh_last[i].map_or(0.0, |(_, _, df)| df * self.root_gain[i]);
                    if k > 0.0 {
                        *di += (old_creep[i] - creep_vertical[i]) / k;
                    }
                }
                let tol = self.pose_tolerance();
                if d[0].abs() >= tol || d[1].abs() >= tol {
                    let dphi = (d[1] - d[0]) / (al + ar);
                    pose.z += -d[0] - dphi * al;
                    pose.roll += dphi;
                    self.last_roll_step = Some(dphi);
                }
            }
            if outer + 1 == MAX_OUTER {
                status |= STATUS_NOT_CONVERGED;
            }
        }
        for i in 0..2 {
            self.result.wheels[i].approach = approach[i];
            self.result.wheels[i].creep_vertical = creep_vertical[i];
            self.result.wheels[i].root_gain = self.root_gain[i];
            self.result.wheels[i].stiffness =
                self.nh_last[i].map_or(0.0, |(_, _, df)| df * self.root_gain[i]);
            self.result.wheels[i].arm = self.effective_arm(i, &pose, approach[i])
                + if self.settings.normal_model().lateral_scan && mode == LoadMode::RigidWheelset {
                    self.arm_corr[i]
                } else {
                    0.0
                };
            if self.result.wheels[i].n >= 2 {
                status |= STATUS_TWO_POINT;
            }
            if self.geo[i].at_profile_end {
                status |= STATUS_PROFILE_END;
            }
        }
        for i in 0..2 {
            for n in 0..self.result.wheels[i].n {
                let k = self.slots[i][n];
                if self.settings.normal_model().lateral_scan && self.scans[i][k].truncated() {
                    status |= STATUS_PATCH_TRUNCATED;
                }
            }
        }
        self.result.pose = pose;
        self.result.omega = omega;
        self.finish_wheels();
        if mode == LoadMode::PerWheel {
            // each wheel stood at its own height: report their mean at the loads
            self.result.pose.z =
                pose.z + 0.5 * (self.wheel_z[0] - approach[0] + self.wheel_z[1] - approach[1]);
        }
        status |= self.result.status & (STATUS_CONFORMAL | STATUS_FLAT_GAP);
        self.result.status = status;
        self.wear_all(inp);
        if mode == LoadMode::RigidWheelset && status & STATUS_NOT_CONVERGED == 0 {
            // the pose at the loads: the geometry's pose moved by the remaining approaches (each
            // below the pose tolerance), so that a warm start from it does not carry them along
            let (al, ar) = (
                self.effective_arm(0, &pose, approach[0]),
                self.effective_arm(1, &pose, approach[1]),
            );
            if (al + ar).abs() >= 100.0 && (al + ar).is_finite() {
                let dphi = (approach[1] - approach[0]) / (al + ar);
                self.result.pose.z += -approach[0] - dphi * al;
                self.result.pose.roll += dphi;
            }
        }
        &self.result
    }
}

/// The warm start's move of the rigid wheelset's pose for a change of the wheel loads from
/// `prev_loads` to `loads` (N): each wheel's approach d_i = ΔN_i / k_i (k its stiffness dF_z/dd at
/// the last solution, N/mm), carried out by [`pose_step`] with the effective arms `arms` (mm):
/// (dz in mm, droll in rad). `None` where the last solution gives no stiffness or arms, or the
/// change is not small (≥ 0.1 mm).
pub(crate) fn load_pose_shift(
    loads: &[f64; 2],
    prev_loads: &[f64; 2],
    stiffness: &[f64; 2],
    arms: &[f64; 2],
) -> Option<(f64, f64)> {
    if !stiffness.iter().all(|&k| k.is_finite() && k > 0.0) {
        return None;
    }
    let d = [
        (loads[0] - prev_loads[0]) / stiffness[0],
        (loads[1] - prev_loads[1]) / stiffness[1],
    ];
    if !d.iter().all(|v| v.is_finite() && v.abs() < 0.1) {
        return None;
    }
    pose_step(&d, arms)
}

/// The pose Newton's step: the move (dz in mm, droll in rad) of the rigid wheelset that moves the
/// left wheel down by d_L and the right by d_R (mm) — left by dz + dφ·a_L = −d_L, right by
/// dz − dφ·a_R = −d_R — with the wheels' effective arms a (mm,
/// [`WheelsetModel::effective_arm`]). `None` where the arms do not separate the wheels
/// (|a_L + a_R| < 100 mm, or not finite).
pub(crate) fn pose_step(d: &[f64; 2], arms: &[f64; 2]) -> Option<(f64, f64)> {
    let (al, ar) = (arms[0], arms[1]);
    if !((al + ar).is_finite() && (al + ar).abs() >= 100.0) {
        return None;
    }
    let dphi = (d[1] - d[0]) / (al + ar);
    Some((-d[0] - dphi * al, dphi))
}
