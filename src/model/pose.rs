//! Pipeline step 1: the contact geometry at a pose (penetration and rigid-wheelset modes) or with
//! each wheel touching its rail (per-wheel mode), and the start of each contact point's lateral
//! scan for the non-Hertzian models.

use super::WheelsetModel;
use super::settings::Inputs;
use crate::geometry::{MAX_PATCHES, PatchGeometry, Pose, Side};
use crate::normal::HertzShape;

/// The lateral scans sample at once the region h̃ < SCAN_AHEAD × the expected approach.
const SCAN_AHEAD: f64 = 0.7;
/// A pose whose wheels moved by less than this (mm: |Δz| + [`NEAR_ARM`]·|Δroll|) from the last
/// geometry's, at the same lateral position, yaw and rails, where a contact point lies within
/// [`NEAR_POINT_MM`] of where it was, samples the scan of that point from the last one's samples
/// ([`crate::geometry::scan::LateralScan::reset_near`]: the same roots from closer starts).
const NEAR_POSE_MM: f64 = 1e-3;
/// See [`NEAR_POSE_MM`] (mm of wheel profile coordinate).
const NEAR_POINT_MM: f64 = 0.1;
/// A lever (mm) longer than a wheel's lateral distance from the wheelset centre.
const NEAR_ARM: f64 = 1000.0;

impl WheelsetModel {
    pub(super) fn geometry_at(&mut self, pose: &Pose, inp: &Inputs) {
        let key = (*pose, inp.rails);
        if self.geo_valid && self.geo_key == key {
            return;
        }
        self.wheel_z = [0.0; 2];
        // a load solve's next pose, barely moved from the last one (z and roll by less than
        // NEAR_POSE_MM at the wheels): a contact point found where it was keeps its scan's
        // samples as the warm starts of the new one's
        let (p0, rails0) = self.geo_key;
        let near = self.geo_valid
            && rails0 == inp.rails
            && p0.y == pose.y
            && p0.yaw == pose.yaw
            && (pose.z - p0.z).abs() + NEAR_ARM * (pose.roll - p0.roll).abs() < NEAR_POSE_MM;
        for side in Side::BOTH {
            let i = side.index();
            let before: [Option<f64>; MAX_PATCHES] =
                std::array::from_fn(|k| self.geo[i].candidates().get(k).map(|c| c.y_wheel));
            if near {
                self.asm
                    .wheel_geometry_near(side, pose, &inp.rails[i], &mut self.geo[i]);
            } else if self.est_load[i] > 0.0 {
                // a load solve: its next pose may be near
                self.asm
                    .wheel_geometry_traced(side, pose, &inp.rails[i], &mut self.geo[i]);
            } else {
                self.asm
                    .wheel_geometry(side, pose, &inp.rails[i], &mut self.geo[i]);
            }
            // a candidate where it was: its scan (if started) is the last pose's
            let cands = self.geo[i].candidates();
            self.scan_near[i] = std::array::from_fn(|k| {
                near && self.scan_ready[i][k]
                    && matches!((before[k], cands.get(k)), (Some(y), Some(c)) if (c.y_wheel - y).abs() < NEAR_POINT_MM)
            });
            for (k, c) in self.geo[i].candidates().iter().enumerate() {
                self.shapes[i][k] = HertzShape::from_curvatures(c.a_curv, floored_b(c));
            }
            self.scan_ready[i] = [false; MAX_PATCHES];
            self.nh_last[i] = None;
        }
        self.geo_key = key;
        self.geo_valid = true;
    }

    /// The per-wheel load mode's geometry: each wheel moved vertically (from the pose, its y, roll
    /// and yaw kept) to where it just touches its rail, so that pressing it down by its approach
    /// does not depend on the pose's z (a pose inside the rail would otherwise put the contact point
    /// where the rail's cant makes the deepest interpenetration: 5 mm aside at 0.1 m deep).
    pub(super) fn geometry_touching(&mut self, pose: &Pose, inp: &Inputs) {
        self.geometry_at(pose, inp);
        // the wheels are moved below: the geometry is not the pose's
        self.geo_valid = false;
        for side in Side::BOTH {
            let i = side.index();
            let mut z = 0.0;
            for _ in 0..4 {
                let d0 = self.geo[i]
                    .candidates()
                    .iter()
                    .filter(|c| c.normal[2] > 1e-6)
                    .map(|c| c.gap / c.normal[2])
                    .fold(f64::INFINITY, f64::min);
                if !d0.is_finite() || d0.abs() < 1e-9 {
                    break;
                }
                z -= d0;
                let p = Pose {
                    z: pose.z + z,
                    ..*pose
                };
                self.asm
                    .wheel_geometry(side, &p, &inp.rails[i], &mut self.geo[i]);
            }
            self.wheel_z[i] = z;
            for (k, c) in self.geo[i].candidates().iter().enumerate() {
                self.shapes[i][k] = HertzShape::from_curvatures(c.a_curv, floored_b(c));
            }
            self.scan_near[i] = [false; MAX_PATCHES];
            self.scan_ready[i] = [false; MAX_PATCHES];
            self.nh_last[i] = None;
        }
    }

    /// Starts (once per geometry) the lateral scan of candidate k of wheel i. Its sample step is
    /// a twelfth of the half-width √(δ_e/B) of the full interpenetration region of the quadratic
    /// gap, δ_e the Hertz approach under the wheel's load (load modes) or the candidate's
    /// penetration (penetration mode): a function of the geometry and the load only.
    pub(super) fn scan_start(&mut self, i: usize, k: usize) {
        if self.scan_ready[i][k] {
            return;
        }
        let c = &self.geo[i].candidates()[k];
        let e_star = self.settings.elastic.e_star();
        let load = self.est_load[i];
        let d_est = match (&self.shapes[i][k], load > 0.0) {
            (Some(sh), true) => sh.with_force(load, e_star).approach,
            _ => -c.gap,
        };
        let d_est = if d_est > 1e-6 { d_est } else { 1e-3 };
        let b = floored_b(c).max(1e-9);
        let ds = ((d_est / b).sqrt() / 12.0).clamp(0.01, 2.0);
        let started = if self.scan_near[i][k] {
            self.scans[i][k].reset_near(&self.geo[i], &self.asm, k, ds, d_est)
        } else {
            self.scans[i][k].reset_at(&self.geo[i], &self.asm, k, ds, d_est)
        };
        if started {
            // sample the expected region at once, so that the scan's step (which doubles when a
            // wide, conformal patch needs more room) follows from the geometry, not from the
            // order of the load iteration
            self.scans[i][k].ensure(&self.geo[i], &self.asm, SCAN_AHEAD * d_est);
        }
        self.scan_ready[i][k] = true;
    }
}

fn floored_b(c: &PatchGeometry) -> f64 {
    c.b_curv.max(c.a_curv / 50.0)
}
