//! The lateral scan of one contact point: the undeformed distance on lateral strips of its contact
//! plane, sampled outward from the initial contact point until it exceeds a threshold, and its
//! smooth interpolation. The input of the non-Hertzian normal models ([`crate::normal::kp`],
//! [`crate::normal::rnhm`]) and of the curved rigid slip ([`crate::tangential::rigid_slip`]).
//!
//! # What is sampled
//!
//! For lateral positions s = i·ds (mm, in the tangent plane at the initial contact point O,
//! positive toward the field side; i = 0 is O) [`crate::geometry::WheelGeometry::strip_gap_one_at`]
//! gives the distance h(s) from the rail to the wheel along the patch normal n, the longitudinal
//! position x_d(s) of the wheel's contact locus (the contact trace), the longitudinal gap curvature
//! A(s), and the rail point's normal coordinate n_r(s). Stored relative to O:
//!
//! ```text
//!   h̃(s)  = h(s) − h(0)                    (≥ 0 near O: O is a minimum of the gap)
//!   x̃(s)  = x_d(s) − x_d(0)
//!   Δz(s) = n_r(s) + h(s)/2 − h(0)/2        (seed Eq. 6: the mean of the wheel and rail surfaces
//!                                            minus its value at O, measured along n)
//! ```
//!
//! # Which configuration
//!
//! The samples are taken with the wheel lowered by `lift` (mm, along the track vertical) from the
//! pose of the geometry: [`LateralScan::reset`] samples the pose itself (lift 0),
//! [`LateralScan::reset_at`] the configuration where the candidate's approach is the expected one
//! δ_e, lift = (gap + δ_e)/n_z (the pose itself when δ_e = −gap, as in penetration mode). The
//! load solve moves the wheel along the track vertical, by an extra
//! vertical approach d, so the candidate's approach is δ = d n_z − gap: at d = lift + Δ the wheel
//! has moved by Δ from the sampled configuration, by Δ n_z along n **and by τ = Δ n_y along the
//! contact plane**. [`LateralScan::set_approach`] (called by the models with their δ) applies that
//! rigid translation to the sampled wheel section, exactly for the 2-D section of the prismatic
//! rail: every lateral quantity is then evaluated at the approach δ,
//!
//! ```text
//!   h̃_δ(s) = w̃(s − τ) − r̃(s) − [w̃(−τ) − r̃(0)],   w̃ = n_r + h̃ (wheel), r̃ = n_r (rail),
//!   x̃, A, y_wheel, radius at s − τ (wheel);  angle, y_rail, n_r at s (rail),
//! ```
//!
//! and the undeformed distance of the patch is `g(x, s) = h̃_δ(s) + A(s − τ)·(x − x̃(s − τ))² − δ`
//! (negative = interpenetration): h̃_δ is the distance relative to its value at O in the loaded
//! configuration itself, so the patch does not depend on where the scan was sampled (to the
//! interpolation), and a scan sampled in the loaded pose (τ = 0) is the scan of that pose. On a tread
//! τ is negligible, but a flange (n_y/n_z = tan δ ≈ 2) slides τ ≈ 2 Δ along its rail: sampled in
//! a pose 4.8 mm too low (the A-2.2 flange with the axle at the nominal height) and approached
//! along n alone, the strip through O paired a wheel point 1.6 mm away and h̃ had a spurious
//! 0.15-mm-deep minimum beside O — a virtual-penetration patch 10× too large
//! (docs/validation.md §8).
//!
//! # Sampling and interpolation
//!
//! The samples are uniform in s (step `ds`, chosen by the caller from the expected patch width)
//! and grow outward on demand ([`LateralScan::ensure`]) until h̃ exceeds the largest threshold a
//! model asks for (and by the slide τ beyond), a profile ends, or [`SCAN_SIDE`] samples per side
//! are used ([`LateralScan::truncated`]). Between the samples every quantity is interpolated by a
//! uniform Catmull-Rom cubic (C¹, exact for quadratics), so the patch edges — the roots of
//! h̃_δ(s) = ε δ — move smoothly with δ and with the pose. A scan allocates nothing after
//! construction.

use super::{Assembly, StripGap, StripWarm, WheelGeometry};

/// Most samples on each side of the initial contact point.
pub const SCAN_SIDE: usize = 96;

/// One lateral sample (relative to the initial contact point, see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ScanPoint {
    /// Lateral position s (mm).
    pub s: f64,
    /// h̃(s) = h(s) − h(0) (mm).
    pub h: f64,
    /// x̃(s): longitudinal position of the contact trace relative to the initial point (mm).
    pub x: f64,
    /// Longitudinal gap curvature A(s) (1/mm).
    pub a_curv: f64,
    /// Δz(s): normal offset of the mean surface from the tangent plane at O (mm, along n).
    pub dz: f64,
    /// Local contact angle (rad).
    pub angle: f64,
    /// Wheel profile coordinate (mm).
    pub y_wheel: f64,
    /// Rail profile coordinate (mm).
    pub y_rail: f64,
    /// Wheel radius at the strip (mm).
    pub radius: f64,
    /// n_r(s): normal coordinate of the rail point relative to the tangent plane at O (mm).
    pub rail_n: f64,
}

impl ScanPoint {
    fn from_strip(s: f64, g: &StripGap, h0: f64, x0: f64) -> Self {
        ScanPoint {
            s,
            h: g.h - h0,
            x: g.x - x0,
            a_curv: g.a_curv,
            dz: g.rail_n + 0.5 * (g.h - h0),
            angle: g.angle,
            y_wheel: g.y_wheel,
            y_rail: g.y_rail,
            radius: g.radius,
            rail_n: g.rail_n,
        }
    }

    #[inline]
    fn combine(w: [f64; 4], p: [&ScanPoint; 4]) -> ScanPoint {
        let f = |g: fn(&ScanPoint) -> f64| {
            w[0] * g(p[0]) + w[1] * g(p[1]) + w[2] * g(p[2]) + w[3] * g(p[3])
        };
        ScanPoint {
            s: f(|q| q.s),
            h: f(|q| q.h),
            x: f(|q| q.x),
            a_curv: f(|q| q.a_curv),
            dz: f(|q| q.dz),
            angle: f(|q| q.angle),
            y_wheel: f(|q| q.y_wheel),
            y_rail: f(|q| q.y_rail),
            radius: f(|q| q.radius),
            rail_n: f(|q| q.rail_n),
        }
    }
}

/// Four samples and their interpolation weights at one position ([`LateralScan::stencil`]).
struct Stencil<'a> {
    w: [f64; 4],
    p: [&'a ScanPoint; 4],
    /// A scan of one sample: its values as they are.
    single: bool,
}

impl Stencil<'_> {
    /// One field interpolated: [`ScanPoint::combine`]'s arithmetic, bit for bit.
    #[inline(always)]
    fn field(&self, g: fn(&ScanPoint) -> f64) -> f64 {
        if self.single {
            return g(self.p[0]);
        }
        let (w, p) = (&self.w, &self.p);
        w[0] * g(p[0]) + w[1] * g(p[1]) + w[2] * g(p[2]) + w[3] * g(p[3])
    }
}

/// An edge of a run of the scan (see [`LateralScan::edge`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// Lateral position (mm).
    pub s: f64,
    /// The run reached the end of the scan (a profile end or the sample limit) before the threshold.
    pub open: bool,
}

/// A remembered edge: (revision, slide bits, threshold bits, the edge).
type EdgeMemo = (u64, u64, u64, Edge);

/// The lateral scan of one contact point (see the module docs).
#[derive(Debug, Clone)]
pub struct LateralScan {
    pts: Vec<ScanPoint>,
    lo: usize,
    hi: usize,
    ds: f64,
    k: usize,
    h0: f64,
    x0: f64,
    lift: f64,
    gap: f64,
    normal: [f64; 2],
    tau: f64,
    /// w̃(−τ) − r̃(0) and n_r(0) at the current slide (see [`Self::at`]).
    origin_h: f64,
    origin_rn: f64,
    /// Largest threshold for which a side may coarsen (∞ after [`Self::reset`]).
    reach: f64,
    /// A side stopped short of a threshold beyond `reach`.
    limited: bool,
    /// The last patch built on this scan reached an end of the samples.
    run_open: bool,
    warm: [StripWarm; 2],
    ended: [bool; 2],
    capped: bool,
    coarsened: usize,
    /// The sample range of the scan before [`Self::reset_near`], whose samples (still in the
    /// buffer until the new scan overwrites them) warm-start the new ones.
    prior: Option<(usize, usize)>,
    valid: bool,
    /// Counts the changes of the samples (a new scan, samples added, the step coarsened): the key
    /// of `edges`.
    revision: u64,
    /// The last edge found on each side (left, right) with its key (revision, slide, threshold):
    /// the models ask for the same run several times per evaluation.
    edges: std::cell::Cell<[Option<EdgeMemo>; 2]>,
    /// h̃ at the sample positions at the current slide, as the edge searches walk them (NaN where
    /// not yet computed), with its key (revision, slide bits): the preliminary and the final run
    /// of a model walk the same samples.
    nodes: std::cell::RefCell<(u64, u64, Vec<f64>)>,
}

/// The range of reduction factors ε the models use with a threshold ε δ (KP 0.55, RNHM's ε_H in
/// 0.3…0.7, the preliminary 0.5, the look-ahead 0.7): [`LateralScan::ensure`] covers the slide of
/// the wheel's section over the approaches threshold/ε.
pub const EPS_RANGE: (f64, f64) = (0.25, 0.75);

/// After [`LateralScan::reset_at`] with the expected approach δ_e, a side coarsens its samples
/// only for thresholds up to `SCAN_REACH` δ_e (the patches of the test suite's sweeps need up to
/// 2.4 δ_e). A load solve's probe far beyond — its first guess in a pose millimetres deep — gets
/// the samples there are (its run ends open there) instead of coarsening the scan for good: the
/// resolution of the final patch then does not depend on the path of the solve.
pub const SCAN_REACH: f64 = 6.0;

/// Most doublings of the sample step of one scan.
pub const MAX_COARSEN: usize = 3;

impl Default for LateralScan {
    fn default() -> Self {
        Self::new()
    }
}

impl LateralScan {
    /// An empty scan with room for [`SCAN_SIDE`] samples per side.
    pub fn new() -> Self {
        LateralScan {
            pts: vec![ScanPoint::default(); 2 * SCAN_SIDE + 1],
            lo: SCAN_SIDE,
            hi: SCAN_SIDE,
            ds: 1.0,
            k: 0,
            h0: 0.0,
            x0: 0.0,
            lift: 0.0,
            gap: 0.0,
            normal: [0.0, 1.0],
            tau: 0.0,
            origin_h: 0.0,
            origin_rn: 0.0,
            reach: f64::INFINITY,
            limited: false,
            run_open: false,
            warm: [StripWarm {
                y_wheel: 0.0,
                y_rail: 0.0,
            }; 2],
            ended: [true; 2],
            capped: false,
            coarsened: 0,
            prior: None,
            valid: false,
            revision: 0,
            edges: std::cell::Cell::new([None; 2]),
            nodes: std::cell::RefCell::new((u64::MAX, 0, vec![f64::NAN; 2 * SCAN_SIDE + 1])),
        }
    }

    /// Starts the scan of candidate `k` of `geo` with the sample step `ds` (mm) in the pose of
    /// `geo` itself: only the initial contact point is sampled. Returns false (and leaves an
    /// invalid scan) if the strip through the contact point cannot be solved.
    pub fn reset(&mut self, geo: &WheelGeometry, asm: &Assembly, k: usize, ds: f64) -> bool {
        self.start(geo, asm, k, ds, 0.0)
    }

    /// [`Self::reset`] in the configuration where candidate `k`'s approach is `approach` (mm, the
    /// expected approach of the solve): the wheel lowered along the track vertical from the pose of
    /// `geo` by `lift` = (gap + approach)/n_z (see the module docs). `approach` = −gap is the pose
    /// itself (penetration mode); with a load prescribed the pose's height is arbitrary —
    /// millimetres deep in or above the rail — and the samples then still lie where the wheel
    /// will be. Either way [`Self::set_approach`] evaluates the strips at the actual δ.
    pub fn reset_at(
        &mut self,
        geo: &WheelGeometry,
        asm: &Assembly,
        k: usize,
        ds: f64,
        approach: f64,
    ) -> bool {
        let lift = match geo.candidates().get(k) {
            Some(p) if approach.is_finite() && p.normal[2] > 1e-9 => {
                p.touch_approach() + approach / p.normal[2]
            }
            _ => 0.0,
        };
        let ok = self.start(geo, asm, k, ds, lift);
        if approach.is_finite() && approach > 0.0 {
            self.reach = SCAN_REACH * approach;
        }
        ok
    }

    /// [`Self::reset_at`] on a geometry barely moved from the one of this scan's last start (a
    /// load solve's next pose), for the same candidate: each strip's solve starts from the
    /// solution of the same sample of the last scan, not from the neighbouring strip's (the same
    /// roots, in fewer Newton steps).
    pub fn reset_near(
        &mut self,
        geo: &WheelGeometry,
        asm: &Assembly,
        k: usize,
        ds: f64,
        approach: f64,
    ) -> bool {
        let prior =
            (self.valid && self.k == k && self.coarsened == 0 && (self.ds / ds - 1.0).abs() < 1e-2)
                .then_some((self.lo, self.hi));
        let ok = self.reset_at(geo, asm, k, ds, approach);
        self.prior = if ok { prior } else { None };
        ok
    }

    /// The warm start of the strip at sample index `j` on side `side`: the last scan's sample
    /// there ([`Self::reset_near`]) or the running one (the neighbouring strip's solution).
    #[inline]
    fn warm_for(&mut self, side: usize, j: usize) {
        if let Some((lo, hi)) = self.prior
            && j >= lo
            && j <= hi
        {
            let p = &self.pts[j];
            self.warm[side] = StripWarm {
                y_wheel: p.y_wheel,
                y_rail: p.y_rail,
            };
        }
    }

    fn start(&mut self, geo: &WheelGeometry, asm: &Assembly, k: usize, ds: f64, lift: f64) -> bool {
        self.revision += 1;
        self.prior = None;
        self.valid = false;
        self.lo = SCAN_SIDE;
        self.hi = SCAN_SIDE;
        self.capped = false;
        self.coarsened = 0;
        self.ended = [true; 2];
        self.k = k;
        self.ds = if ds.is_finite() && ds > 0.0 { ds } else { 0.5 };
        self.tau = 0.0;
        self.origin_h = 0.0;
        self.origin_rn = 0.0;
        self.reach = f64::INFINITY;
        self.limited = false;
        self.run_open = false;
        let Some(p) = geo.candidates().get(k) else {
            return false;
        };
        self.lift = if lift.is_finite() { lift } else { 0.0 };
        self.gap = p.gap;
        self.normal = [p.normal[1], p.normal[2]];
        let mut warm = StripWarm::at(p);
        let Some(g) = geo.strip_gap_one_at(asm, k, 0.0, self.lift, &mut warm) else {
            return false;
        };
        if !g.h.is_finite() {
            return false;
        }
        self.h0 = g.h;
        self.x0 = g.x;
        self.pts[SCAN_SIDE] = ScanPoint::from_strip(0.0, &g, self.h0, self.x0);
        self.warm = [warm; 2];
        self.ended = [false; 2];
        self.valid = true;
        true
    }

    /// Extends the scan on both sides until two samples exceed `threshold` (mm) — and the samples
    /// above it reach as far as the wheel's section slides at the approaches threshold/ε — a
    /// profile ends, or the sample limit is reached.
    pub fn ensure(&mut self, geo: &WheelGeometry, asm: &Assembly, threshold: f64) {
        if !self.valid {
            return;
        }
        let before = (self.lo, self.hi, self.ds.to_bits());
        self.extend_to(geo, asm, threshold);
        if (self.lo, self.hi, self.ds.to_bits()) != before {
            self.revision += 1;
        }
    }

    /// The body of [`Self::ensure`].
    fn extend_to(&mut self, geo: &WheelGeometry, asm: &Assembly, threshold: f64) {
        // the wheel's section slides by τ at the approaches that use this threshold (ε between
        // EPS_RANGE.0 and EPS_RANGE.1): cover that much beyond the threshold too
        let margin = self
            .slide(threshold / EPS_RANGE.1)
            .abs()
            .max(self.slide(threshold / EPS_RANGE.0).abs());
        // right (s > 0)
        // one sample beyond the first above the threshold: the interpolation of the interval
        // that holds the edge then never changes when the scan grows further
        while !self.ended[1]
            && (self.pts[self.hi].h <= threshold
                || self.hi == SCAN_SIDE
                || self.pts[self.hi - 1].h <= threshold
                || self.short_of(1, threshold, margin))
        {
            if self.hi + 1 >= self.pts.len() {
                if threshold > self.reach {
                    self.limited = true;
                    break;
                }
                if !self.coarsen() {
                    self.ended[1] = true;
                    self.capped = true;
                    break;
                }
                continue;
            }
            let s = (self.hi + 1 - SCAN_SIDE) as f64 * self.ds;
            self.warm_for(1, self.hi + 1);
            match geo.strip_gap_one_at(asm, self.k, s, self.lift, &mut self.warm[1]) {
                Some(g) if g.h.is_finite() => {
                    self.hi += 1;
                    self.pts[self.hi] = ScanPoint::from_strip(s, &g, self.h0, self.x0);
                }
                _ => self.ended[1] = true,
            }
        }
        // left (s < 0)
        while !self.ended[0]
            && (self.pts[self.lo].h <= threshold
                || self.lo == SCAN_SIDE
                || self.pts[self.lo + 1].h <= threshold
                || self.short_of(0, threshold, margin))
        {
            if self.lo == 0 {
                if threshold > self.reach {
                    self.limited = true;
                    break;
                }
                if !self.coarsen() {
                    self.ended[0] = true;
                    self.capped = true;
                    break;
                }
                continue;
            }
            let s = -((SCAN_SIDE - (self.lo - 1)) as f64) * self.ds;
            self.warm_for(0, self.lo - 1);
            match geo.strip_gap_one_at(asm, self.k, s, self.lift, &mut self.warm[0]) {
                Some(g) if g.h.is_finite() => {
                    self.lo -= 1;
                    self.pts[self.lo] = ScanPoint::from_strip(s, &g, self.h0, self.x0);
                }
                _ => self.ended[0] = true,
            }
        }
        self.refresh_origin();
    }

    /// True when side `side` (0 left, 1 right) holds less than `margin` (mm) of samples above
    /// `threshold` at its end.
    fn short_of(&self, side: usize, threshold: f64, margin: f64) -> bool {
        if margin.is_nan() || margin <= 0.0 {
            return false;
        }
        let end = if side == 1 { self.hi } else { self.lo };
        let s_end = self.pts[end].s;
        let mut j = end;
        loop {
            if self.pts[j].h <= threshold {
                return true;
            }
            if (s_end - self.pts[j].s).abs() >= margin || j == SCAN_SIDE {
                return j == SCAN_SIDE;
            }
            j = if side == 1 { j - 1 } else { j + 1 };
        }
    }

    /// The slide τ (mm, along the contact plane) of the wheel's section at approach `delta` (see
    /// the module docs): τ = Δ n_y with Δ = (δ + gap)/n_z − lift.
    pub fn slide(&self, delta: f64) -> f64 {
        let [ny, nz] = self.normal;
        if !(nz > 1e-9 && delta.is_finite()) {
            return 0.0;
        }
        let t = ((delta + self.gap) / nz - self.lift) * ny;
        if t.is_finite() { t } else { 0.0 }
    }

    /// Evaluates the scan at the approach `delta` (mm) of its candidate from now on: the sampled
    /// wheel section slid by [`Self::slide`] (see the module docs). The models call it with their
    /// δ; [`Self::reset`] clears it (the sampled configuration).
    pub fn set_approach(&mut self, delta: f64) {
        self.tau = if self.valid { self.slide(delta) } else { 0.0 };
        self.refresh_origin();
    }

    /// Recomputes the values at O at the current slide (after a change of the slide or of the
    /// samples).
    fn refresh_origin(&mut self) {
        if self.tau != 0.0 {
            let w0 = self.sampled_at(-self.tau);
            let r0 = self.sampled_at(0.0);
            self.origin_rn = r0.rail_n;
            self.origin_h = w0.rail_n + w0.h - r0.rail_n;
        }
    }

    /// The current slide τ of the wheel's section (mm; 0 = the sampled configuration).
    pub fn shift(&self) -> f64 {
        self.tau
    }

    /// Doubles the sample step, keeping every other sample (the scan stays uniform), when a side
    /// runs out of room; at most [`MAX_COARSEN`] times per scan. Returns false when no more.
    fn coarsen(&mut self) -> bool {
        if self.coarsened >= MAX_COARSEN {
            return false;
        }
        self.coarsened += 1;
        self.prior = None;
        let c = SCAN_SIDE;
        // right side: new index c + i ← old c + 2i
        let n_r = (self.hi - c) / 2;
        for i in 1..=n_r {
            self.pts[c + i] = self.pts[c + 2 * i];
        }
        let n_l = (c - self.lo) / 2;
        for i in 1..=n_l {
            self.pts[c - i] = self.pts[c - 2 * i];
        }
        // a side whose last sample was dropped (odd count) marches on from its last kept sample;
        // the warm start (profile coordinates) stays close enough for Newton
        if (self.hi - c) % 2 == 1 {
            self.ended[1] = false;
        }
        if (c - self.lo) % 2 == 1 {
            self.ended[0] = false;
        }
        self.hi = c + n_r;
        self.lo = c - n_l;
        self.ds *= 2.0;
        true
    }

    /// Capacity and address of the sample buffer (for allocation checks).
    pub fn buffer_id(&self) -> (usize, usize) {
        (self.pts.capacity(), self.pts.as_ptr() as usize)
    }

    /// True when the scan holds at least the initial contact point.
    pub fn is_valid(&self) -> bool {
        self.valid
    }

    /// True when the sample limit stopped the scan on a side, or when the last patch built on it
    /// ([`Self::note_run_open`]) reached the end of a side that stopped at [`SCAN_REACH`].
    pub fn truncated(&self) -> bool {
        self.capped || (self.limited && self.run_open)
    }

    /// Records whether the run of the last patch built on this scan reached an end of the samples
    /// (see [`Self::truncated`]).
    pub fn note_run_open(&mut self, open: bool) {
        self.run_open = open;
    }

    /// The sample step (mm).
    pub fn ds(&self) -> f64 {
        self.ds
    }

    /// The candidate index this scan belongs to.
    pub fn candidate(&self) -> usize {
        self.k
    }

    /// h(0) (mm): the normal distance at the initial contact point in the sampled configuration.
    pub fn h0(&self) -> f64 {
        self.h0
    }

    /// The extra vertical approach (mm, wheel lowered from the geometry's pose) of the
    /// configuration the strips are sampled in (0 after [`Self::reset`]).
    pub fn lift(&self) -> f64 {
        self.lift
    }

    /// The samples, from the left end to the right end, in the sampled configuration (lift, no
    /// slide).
    pub fn points(&self) -> &[ScanPoint] {
        &self.pts[self.lo..=self.hi]
    }

    /// The sample at the initial contact point (sampled configuration).
    pub fn origin(&self) -> &ScanPoint {
        &self.pts[SCAN_SIDE]
    }

    /// Interpolated values at lateral position `s` at the current approach
    /// ([`Self::set_approach`]; the rail's quantities at s, the wheel's at s − τ; clamped to the
    /// sampled range).
    pub fn at(&self, s: f64) -> ScanPoint {
        let tau = self.tau;
        if tau == 0.0 {
            return self.sampled_at(s);
        }
        let r = self.sampled_at(s);
        let w = self.sampled_at(s - tau);
        // wheel normal coordinate minus the rail's, relative to its value at O
        let h = w.rail_n + w.h - r.rail_n - self.origin_h;
        ScanPoint {
            s,
            h,
            x: w.x,
            a_curv: w.a_curv,
            dz: r.rail_n - self.origin_rn + 0.5 * h,
            angle: r.angle,
            y_wheel: w.y_wheel,
            y_rail: r.y_rail,
            radius: w.radius,
            rail_n: r.rail_n,
        }
    }

    /// Interpolated values at lateral position `s` in the sampled configuration (clamped to the
    /// sampled range).
    pub fn sampled_at(&self, s: f64) -> ScanPoint {
        if self.hi == self.lo {
            let mut p = self.pts[self.lo];
            p.s = s;
            return p;
        }
        let (w, [i0, i1, i2, i3]) = self.weights(s);
        let mut q = ScanPoint::combine(
            w,
            [&self.pts[i0], &self.pts[i1], &self.pts[i2], &self.pts[i3]],
        );
        q.s = s;
        q
    }

    /// The Catmull-Rom cell of `s` (more than one sample): the position u clamped to the sampled
    /// range, whether it was inside it, the interval's index i and parameter t, the neighbours'
    /// indices and the tangents' one-sided factors at the ends.
    #[inline(always)]
    fn cell(&self, s: f64) -> Cell {
        let u0 = s / self.ds + SCAN_SIDE as f64;
        let u = u0.max(self.lo as f64).min(self.hi as f64);
        // u ≥ 0 and below the buffer's length: a signed conversion truncates the same way, in
        // fewer instructions (NaN gives 0)
        let mut i = u as i32 as usize;
        if i >= self.hi {
            i = self.hi - 1;
        }
        Cell {
            inside: u == u0,
            i,
            t: u - i as f64,
            i0: if i > self.lo { i - 1 } else { i },
            i3: if i + 2 <= self.hi { i + 2 } else { i + 1 },
            // tangents m1 = c1 (p2 − p0), m2 = c2 (p3 − p1); one-sided at the ends
            c1: if i > self.lo { 0.5 } else { 1.0 },
            c2: if i + 2 <= self.hi { 0.5 } else { 1.0 },
        }
    }

    /// The Catmull-Rom weights and sample indices of [`Self::sampled_at`] at `s` (more than one
    /// sample).
    #[inline]
    fn weights(&self, s: f64) -> ([f64; 4], [usize; 4]) {
        Self::weights_in(self.cell(s))
    }

    /// The weights and indices of the cell `c`.
    #[inline(always)]
    fn weights_in(c: Cell) -> ([f64; 4], [usize; 4]) {
        let Cell {
            i,
            t,
            i0,
            i3,
            c1,
            c2,
            ..
        } = c;
        let (t2, t3) = (t * t, t * t * t);
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        // value = h00 p1 + h10 c1 (p2 − p0) + h01 p2 + h11 c2 (p3 − p1); at the ends p0 = p1 and
        // p3 = p2 make the tangents one-sided.
        (
            [-h10 * c1, h00 - h11 * c2, h01 + h10 * c1, h11 * c2],
            [i0, i, i + 1, i3],
        )
    }

    /// [`Self::weights`] and the weights of the interpolant's slope d/ds (0 outside the sampled
    /// range, where the interpolant is held constant).
    #[inline]
    fn weights_slope(&self, s: f64) -> ([f64; 4], [f64; 4], [usize; 4]) {
        let c = self.cell(s);
        let (w, idx) = Self::weights_in(c);
        let t = c.t;
        let t2 = t * t;
        let k = if c.inside { 1.0 / self.ds } else { 0.0 };
        let d00 = (6.0 * t2 - 6.0 * t) * k;
        let d10 = (3.0 * t2 - 4.0 * t + 1.0) * k;
        let d01 = (-6.0 * t2 + 6.0 * t) * k;
        let d11 = (3.0 * t2 - 2.0 * t) * k;
        (
            w,
            [-d10 * c.c1, d00 - d11 * c.c2, d01 + d10 * c.c1, d11 * c.c2],
            idx,
        )
    }

    /// h̃ at `s` (as [`Self::h_at`], to rounding) and its slope dh̃/ds.
    fn h_slope_at(&self, s: f64) -> (f64, f64) {
        if self.hi == self.lo {
            return (self.h_at(s), 0.0);
        }
        let p = &self.pts;
        let comb = |w: &[f64; 4], i: &[usize; 4], g: fn(&ScanPoint) -> f64| {
            w[0] * g(&p[i[0]]) + w[1] * g(&p[i[1]]) + w[2] * g(&p[i[2]]) + w[3] * g(&p[i[3]])
        };
        if self.tau == 0.0 {
            let (w, dw, i) = self.weights_slope(s);
            return (comb(&w, &i, |q| q.h), comb(&dw, &i, |q| q.h));
        }
        let (w, dw, i) = self.weights_slope(s);
        let (r, dr) = (comb(&w, &i, |q| q.rail_n), comb(&dw, &i, |q| q.rail_n));
        let (w, dw, i) = self.weights_slope(s - self.tau);
        let wheel = |q: &ScanPoint| q.rail_n + q.h;
        let (wv, dwv) = (
            comb(&w, &i, |q| q.rail_n) + comb(&w, &i, |q| q.h),
            comb(&dw, &i, wheel),
        );
        (wv - r - self.origin_h, dwv - dr)
    }

    /// One field of [`Self::sampled_at`] (the same arithmetic, so the same value bit for bit).
    #[inline]
    fn sampled_field(&self, s: f64, g: fn(&ScanPoint) -> f64) -> f64 {
        self.stencil(s).field(g)
    }

    /// The samples and weights [`Self::sampled_at`] combines at `s`, for reading several of its
    /// fields with the weights computed once.
    #[inline]
    fn stencil(&self, s: f64) -> Stencil<'_> {
        if self.hi == self.lo {
            let p = &self.pts[self.lo];
            return Stencil {
                w: [0.0, 1.0, 0.0, 0.0],
                p: [p; 4],
                single: true,
            };
        }
        let (w, [i0, i1, i2, i3]) = self.weights(s);
        let p = &self.pts;
        Stencil {
            w,
            p: [&p[i0], &p[i1], &p[i2], &p[i3]],
            single: false,
        }
    }

    /// [`Self::at`]`(s)`'s (h, x, a_curv) — the strip of a KP patch — from the fields they need.
    pub fn strip_at(&self, s: f64) -> (f64, f64, f64) {
        if self.tau == 0.0 {
            let q = self.stencil(s);
            return (q.field(|q| q.h), q.field(|q| q.x), q.field(|q| q.a_curv));
        }
        let r_n = self.sampled_field(s, |q| q.rail_n);
        let w = self.stencil(s - self.tau);
        let (w_n, w_h) = (w.field(|q| q.rail_n), w.field(|q| q.h));
        (
            w_n + w_h - r_n - self.origin_h,
            w.field(|q| q.x),
            w.field(|q| q.a_curv),
        )
    }

    /// [`Self::at`]`(s).y_wheel`: the wheel profile coordinate of the strip at `s`.
    pub fn y_wheel_at(&self, s: f64) -> f64 {
        self.sampled_field(s - self.tau, |q| q.y_wheel)
    }

    /// [`Self::at`]`(s).a_curv`: the longitudinal gap curvature of the strip at `s`.
    pub fn a_curv_at(&self, s: f64) -> f64 {
        self.sampled_field(s - self.tau, |q| q.a_curv)
    }

    /// [`Self::at`]`(s)`'s (dz, h): the mean surface's offset and the undeformed distance of the
    /// strip at `s`.
    pub fn dz_h_at(&self, s: f64) -> (f64, f64) {
        if self.tau == 0.0 {
            let q = self.stencil(s);
            return (q.field(|q| q.dz), q.field(|q| q.h));
        }
        let r_n = self.sampled_field(s, |q| q.rail_n);
        let w = self.stencil(s - self.tau);
        let (w_n, w_h) = (w.field(|q| q.rail_n), w.field(|q| q.h));
        let h = w_n + w_h - r_n - self.origin_h;
        (r_n - self.origin_rn + 0.5 * h, h)
    }

    /// [`Self::at`]`(s).angle`: the local contact angle of the rail at `s`.
    pub fn angle_at(&self, s: f64) -> f64 {
        self.sampled_field(s, |q| q.angle)
    }

    /// h̃ interpolated at `s`: [`Self::at`]`(s).h` from the three fields it needs.
    pub fn h_at(&self, s: f64) -> f64 {
        if self.tau == 0.0 {
            return self.sampled_field(s, |q| q.h);
        }
        let r_n = self.sampled_field(s, |q| q.rail_n);
        let w = self.stencil(s - self.tau);
        w.field(|q| q.rail_n) + w.field(|q| q.h) - r_n - self.origin_h
    }

    /// The edge of the run of h̃ < `threshold` (at the current approach) that contains the initial
    /// contact point, on the side `dir` (+1 right, −1 left): the root of h̃(s) = threshold between
    /// the last sample position below and the first above it, or the end of the scan.
    pub fn edge(&self, threshold: f64, dir: i32) -> Edge {
        let slot = usize::from(dir > 0);
        let key = (self.revision, self.tau.to_bits(), threshold.to_bits());
        let mut cache = self.edges.get();
        if let Some((r, t, th, e)) = cache[slot]
            && (r, t, th) == key
        {
            return e;
        }
        let e = self.find_edge(threshold, dir);
        cache[slot] = Some((key.0, key.1, key.2, e));
        self.edges.set(cache);
        e
    }

    /// The search of [`Self::edge`].
    fn find_edge(&self, threshold: f64, dir: i32) -> Edge {
        let mut nodes = self.nodes.borrow_mut();
        let key = (self.revision, self.tau.to_bits());
        if (nodes.0, nodes.1) != key {
            nodes.0 = key.0;
            nodes.1 = key.1;
            nodes.2.iter_mut().for_each(|v| *v = f64::NAN);
        }
        let mut h_of = |j: usize| {
            if self.tau == 0.0 {
                return self.pts[j].h;
            }
            let v = nodes.2[j];
            if v.is_nan() {
                let v = self.h_at(self.pts[j].s);
                nodes.2[j] = v;
                v
            } else {
                v
            }
        };
        let c = SCAN_SIDE;
        let mut prev = c;
        loop {
            let next = if dir > 0 {
                if prev >= self.hi {
                    break;
                }
                prev + 1
            } else {
                if prev <= self.lo {
                    break;
                }
                prev - 1
            };
            let h_next = h_of(next);
            if h_next > threshold {
                // root between prev and next: Newton on the interpolant with its exact slope,
                // from the secant, kept inside the bracket (bisection where a step leaves it)
                let (mut a, mut b) = (self.pts[prev].s, self.pts[next].s);
                let (mut fa, fb) = (h_of(prev) - threshold, h_next - threshold);
                let mut m = if fb != fa {
                    (a * fb - b * fa) / (fb - fa)
                } else {
                    0.5 * (a + b)
                };
                for _ in 0..40 {
                    let (h, dh) = self.h_slope_at(m);
                    let fm = h - threshold;
                    if fm.abs() < 1e-13 {
                        return Edge { s: m, open: false };
                    }
                    if (fm < 0.0) == (fa < 0.0) {
                        a = m;
                        fa = fm;
                    } else {
                        b = m;
                    }
                    if (b - a).abs() < 1e-12 * self.ds {
                        return Edge { s: m, open: false };
                    }
                    let next = m - fm / dh;
                    m = if next.is_finite() && next > a.min(b) && next < a.max(b) {
                        next
                    } else {
                        0.5 * (a + b)
                    };
                }
                return Edge {
                    s: 0.5 * (a + b),
                    open: false,
                };
            }
            prev = next;
        }
        Edge {
            s: self.pts[prev].s,
            open: true,
        }
    }
}
/// A Catmull-Rom cell of the scan's samples ([`LateralScan::cell`]).
#[derive(Clone, Copy)]
struct Cell {
    inside: bool,
    i: usize,
    t: f64,
    i0: usize,
    i3: usize,
    c1: f64,
    c2: f64,
}
