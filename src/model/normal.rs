//! Pipeline step 2: the normal contact. [`ContactModel`] and its one dispatch,
//! [`ContactModel::normal_model`], which says per model what the pipeline does; the wheels'
//! vertical force at an approach (Hertz per contact point, KP/RNHM per patch from the lateral
//! scan) and the normal solution of every patch.

use super::result::{MIN_PATCH_LOAD, PatchResult, STATUS_CONFORMAL, STATUS_FLAT_GAP};
use super::{NhPatch, WheelsetModel};
use crate::geometry::{Assembly, MAX_PATCHES, WheelGeometry};
use crate::normal::kp;
use crate::normal::rnhm::{self, EPS_PRELIM, RnhmOptions};

/// The normal contact model (see the [`crate::model`] docs).
#[allow(clippy::upper_case_acronyms)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContactModel {
    /// Hertz ellipse per contact point (exact elliptic integrals).
    Hertz,
    /// Kik–Piotrowski virtual penetration (non-elliptic patches).
    KP,
    /// RNHM: KP with the four improvements of Sun et al. (2023).
    #[default]
    RNHM,
}

/// What a normal contact model does at each step of the pipeline: the one place that says it per
/// model ([`ContactModel::normal_model`]). A new model is one more arm there; the struct literal
/// makes it name every property.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct NormalModel {
    /// The patches come from each contact point's lateral scan of the undeformed distance and
    /// KP's virtual penetration (non-elliptic, on the patch grid), not from Hertz's ellipse at the
    /// point: the load roots on N(d) by the scan, the pose Newton's arm correction, the
    /// truncated-patch status, the strips' wheel points for wear and the curved rigid slip from
    /// the scan follow from it.
    pub lateral_scan: bool,
    /// RNHM's geometry-dependent reduction factor ε and force factor
    /// ([`rnhm::reduction_and_force_factor`]) instead of the fixed [`super::Settings::kp_epsilon`].
    pub reduction_factor: bool,
    /// The creep coefficients from RNHM's equivalent ellipse ([`rnhm::equivalent_ellipse`])
    /// instead of KP's own ellipse.
    pub equivalent_ellipse: bool,
    /// The patch has its own frame: the force along the pressure-weighted normal at the pressure
    /// centre, the lateral creepage and spin along that normal. Without it a flat gap's initial
    /// contact point, jumping between two nearly equal minima, makes the lateral force jump
    /// (docs/models.md).
    pub patch_frame: bool,
    /// The prescribed-load equations have one root that moves continuously with the inputs, so a
    /// quasi-static solve may start from the last solution (the FMU's warm start): the patches
    /// grow continuously with the approach. Not Hertz: its single contact point jumps where the
    /// gap is flat or a second point appears, and there the equations have two roots or none, so
    /// a warm start would make the result depend on the path (`Evaluator::evaluate`).
    pub warm_load_start: bool,
}

impl ContactModel {
    /// The normal model's properties under RNHM's switches `rnhm` (which only RNHM reads).
    pub(crate) const fn normal_model(self, rnhm: &RnhmOptions) -> NormalModel {
        match self {
            ContactModel::Hertz => NormalModel {
                lateral_scan: false,
                reduction_factor: false,
                equivalent_ellipse: false,
                patch_frame: false,
                warm_load_start: false,
            },
            ContactModel::KP => NormalModel {
                lateral_scan: true,
                reduction_factor: false,
                equivalent_ellipse: false,
                patch_frame: true,
                warm_load_start: true,
            },
            ContactModel::RNHM => NormalModel {
                lateral_scan: true,
                reduction_factor: rnhm.hertz_reduction,
                equivalent_ellipse: rnhm.equivalent_ellipse,
                patch_frame: rnhm.patch_angle,
                warm_load_start: true,
            },
        }
    }
}

impl WheelsetModel {
    /// The non-Hertzian patches of wheel i at the extra vertical approach d (KP/RNHM): fills the
    /// slots' grids and `nh`, returns the vertical normal force and an estimate of its derivative.
    pub(super) fn nonhertz_wheel(&mut self, i: usize, d: f64) -> (f64, f64) {
        if let Some((dl, f, df)) = self.nh_last[i]
            && dl.to_bits() == d.to_bits()
        {
            return (f, df);
        }
        let r = self.nonhertz_wheel_eval(i, d);
        self.nh_last[i] = Some((d, r.0, r.1));
        r
    }

    /// [`Self::nonhertz_wheel`] without its cache.
    pub(super) fn nonhertz_wheel_eval(&mut self, i: usize, d: f64) -> (f64, f64) {
        let n_c = self.geo[i].candidates().len();
        let mut order = [0usize; MAX_PATCHES];
        let mut deltas = [0.0f64; MAX_PATCHES];
        for k in 0..n_c {
            let c = &self.geo[i].candidates()[k];
            deltas[k] = d * c.normal[2] - c.gap;
            order[k] = k;
            self.nh[i][k].ok = false;
        }
        // deepest first (stable for equal depths: the field side first)
        for a in 1..n_c {
            let mut b = a;
            while b > 0 && deltas[order[b]] > deltas[order[b - 1]] {
                order.swap(b, b - 1);
                b -= 1;
            }
        }
        let st = self.settings;
        let nm = st.normal_model();
        let e_star = st.elastic.e_star();
        let mut taken = [(0.0f64, 0.0f64); MAX_PATCHES];
        let mut n_taken = 0;
        let (mut f, mut df) = (0.0, 0.0);
        for &k in &order[..n_c] {
            let delta = deltas[k];
            if delta.is_nan() || delta <= 0.0 {
                break;
            }
            self.scan_start(i, k);
            let geo = &self.geo[i];
            let scan = &mut self.scans[i][k];
            if !scan.is_valid() {
                continue;
            }
            let (eps, force_factor) = if nm.reduction_factor {
                scan.ensure(geo, &self.asm, EPS_PRELIM * delta);
                rnhm::reduction_and_force_factor(scan, delta)
            } else {
                (st.kp_epsilon, 1.0)
            };
            scan.ensure(geo, &self.asm, eps * delta);
            // one patch per run: a contact point inside (or a run overlapping) the run of a deeper
            // one belongs to that patch
            let (lo, hi, _) = kp::run_edges(scan, eps * delta);
            let (ya, yb) = (scan.y_wheel_at(lo), scan.y_wheel_at(hi));
            let iv = (ya.min(yb), ya.max(yb));
            let yk = geo.candidates()[k].y_wheel;
            if taken[..n_taken]
                .iter()
                .any(|t| (yk >= t.0 && yk <= t.1) || (iv.0 <= t.1 && iv.1 >= t.0))
            {
                continue;
            }
            let mut patch = kp::fill_patch(
                scan,
                delta,
                eps,
                st.strips,
                st.elements,
                e_star,
                &mut self.grids[i][k],
            );
            if force_factor != 1.0 {
                // RNHM: N(δ) of an elliptic gap equal to Hertz's (rnhm::hertz_force_factor)
                patch.n *= force_factor;
                patch.p0 *= force_factor;
                patch.pmax *= force_factor;
                self.grids[i][k].scale_pressure(force_factor);
            }
            if !patch.is_contact() || patch.n < MIN_PATCH_LOAD {
                continue;
            }
            taken[n_taken] = iv;
            n_taken += 1;
            let c = &geo.candidates()[k];
            let (angle, cs, cx) = if nm.patch_frame {
                let pc = rnhm::pressure_centre(&self.grids[i][k], scan);
                (pc.angle, pc.s, pc.x)
            } else {
                (c.angle, 0.0, 0.0)
            };
            let nz = angle.cos();
            f += patch.n * nz;
            df += 1.5 * patch.n / delta * c.normal[2] * nz;
            self.nh[i][k] = NhPatch {
                kp: patch,
                angle,
                centre_s: cs,
                centre_x: cx,
                ok: true,
            };
        }
        (f, df)
    }

    /// Normal force of patch candidate k of wheel i at patch approach δ (mm).
    #[inline]
    pub(super) fn patch_force(&self, i: usize, k: usize, delta: f64) -> f64 {
        match &self.shapes[i][k] {
            Some(s) if delta > 0.0 => s.with_approach(delta, self.settings.elastic.e_star()).n,
            _ => 0.0,
        }
    }

    /// Vertical normal force of wheel i at extra vertical approach d, and its derivative.
    pub(super) fn wheel_vertical(&mut self, i: usize, d: f64) -> (f64, f64) {
        if self.settings.normal_model().lateral_scan {
            return self.nonhertz_wheel(i, d);
        }
        let mut f = 0.0;
        let mut df = 0.0;
        for (k, c) in self.geo[i].candidates().iter().enumerate() {
            let cz = c.normal[2];
            let delta = d * cz - c.gap;
            if delta > 0.0 {
                let n = self.patch_force(i, k, delta);
                f += n * cz;
                df += 1.5 * n / delta * cz * cz;
            }
        }
        (f, df)
    }

    /// Normal solution of every candidate: approach, Hertz ellipse. Fills `result.wheels[i].patches`.
    pub(super) fn normal_all(&mut self, approach: &[f64; 2]) {
        if self.settings.normal_model().lateral_scan {
            self.normal_all_nonhertz(approach);
            return;
        }
        let e_star = self.settings.elastic.e_star();
        self.result.status &= !(STATUS_CONFORMAL | STATUS_FLAT_GAP);
        for i in 0..2 {
            let mut n = 0;
            let cands = self.geo[i].candidates();
            for (k, c) in cands.iter().enumerate() {
                let delta = approach[i] * c.normal[2] - c.gap;
                if delta <= 0.0 {
                    continue;
                }
                let Some(shape) = &self.shapes[i][k] else {
                    continue;
                };
                let h = shape.with_approach(delta, e_star);
                if !h.is_contact() || h.n < MIN_PATCH_LOAD {
                    continue;
                }
                if c.b_curv < c.a_curv / 50.0 {
                    self.result.status |= STATUS_CONFORMAL;
                }
                if flat_gap(&self.geo[i], &self.asm, k) {
                    self.result.status |= STATUS_FLAT_GAP;
                }
                self.result.wheels[i].patches[n] = PatchResult {
                    geo: *c,
                    approach: delta,
                    normal: h.n,
                    a: h.a,
                    b: h.b,
                    area: h.area(),
                    pmax: h.pmax,
                    angle: c.angle,
                    normal_dir: c.normal,
                    centre: c.pos,
                    ..PatchResult::default()
                };
                self.slots[i][n] = k;
                n += 1;
            }
            self.result.wheels[i].n = n;
        }
    }

    /// KP/RNHM: the patches of both wheels at the wheels' vertical approaches, in candidate order
    /// (field side first).
    pub(super) fn normal_all_nonhertz(&mut self, approach: &[f64; 2]) {
        self.result.status &= !(STATUS_CONFORMAL | STATUS_FLAT_GAP);
        let st = self.settings;
        for i in 0..2 {
            self.nonhertz_wheel(i, approach[i]);
            let mut n = 0;
            for (k, c) in self.geo[i].candidates().iter().enumerate() {
                let nh = self.nh[i][k];
                if !nh.ok {
                    continue;
                }
                let kp = nh.kp;
                let (a, b) = if st.normal_model().equivalent_ellipse {
                    rnhm::equivalent_ellipse(&self.grids[i][k])
                } else {
                    kp.kp_ellipse()
                };
                let (sa, ca) = nh.angle.sin_cos();
                // the pressure centre in the tangent plane of the initial contact point
                let t = [c.normal[2], -c.normal[1]];
                let centre = [
                    c.pos[0] + nh.centre_x,
                    c.pos[1] + nh.centre_s * t[0],
                    c.pos[2] + nh.centre_s * t[1],
                ];
                self.result.wheels[i].patches[n] = PatchResult {
                    geo: *c,
                    approach: kp.approach,
                    normal: kp.n,
                    a,
                    b,
                    area: kp.area,
                    pmax: kp.pmax,
                    angle: nh.angle,
                    normal_dir: [0.0, -sa, ca],
                    centre,
                    eps: kp.eps,
                    ..PatchResult::default()
                };
                self.slots[i][n] = k;
                n += 1;
            }
            self.result.wheels[i].n = n;
        }
    }
}

/// Whether the gap beside contact point `k` of `geo` (0.5 and 1 mm to either side in its tangent
/// plane) is flat where a quadratic valley would not be: it rises by less than a quarter of what
/// the point's own curvature B predicts (B s²), or falls again from 0.5 to 1 mm (a second well).
/// Such a point is ill-defined: it can jump between two nearly equal minima.
pub(super) fn flat_gap(geo: &WheelGeometry, asm: &Assembly, k: usize) -> bool {
    let Some(c) = geo.candidates().get(k) else {
        return false;
    };
    let b = c.b_curv.max(1e-9);
    let mut warm = crate::geometry::StripWarm::at(c);
    let Some(h0) = geo.strip_gap_one(asm, k, 0.0, &mut warm).map(|g| g.h) else {
        return false;
    };
    for side in [1.0, -1.0] {
        let mut warm = crate::geometry::StripWarm::at(c);
        let mut prev = 0.0;
        for s in [0.5, 1.0] {
            let Some(g) = geo.strip_gap_one(asm, k, side * s, &mut warm) else {
                break;
            };
            if !g.h.is_finite() {
                break;
            }
            let rise = g.h - h0;
            if rise < 0.25 * b * s * s || rise < prev {
                return true;
            }
            prev = rise;
        }
    }
    false
}
