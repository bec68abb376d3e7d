//! The contact locus of one wheel, the gap function along it and its local minima (the contact
//! points), and the undeformed distance along lateral strips. See the module docs of
//! [`crate::geometry`] for the equations.

use super::{Assembly, Pose, RailDisplacement, Side};
use crate::profile::Profile;
use crate::roots::{Illinois, illinois_increasing};

/// Most contact points kept per wheel (tread, gauge corner, flange, and one spare).
pub const MAX_PATCHES: usize = 4;

/// Rigid contact geometry at one contact point (one local minimum of the gap).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PatchGeometry {
    /// Wheel profile coordinate y_p of the contact point (mm).
    pub y_wheel: f64,
    /// Wheel profile height z_p there (mm).
    pub z_wheel: f64,
    /// Rail profile coordinate y_p of the contact point (mm, uncanted rail frame).
    pub y_rail: f64,
    /// Rail profile height z_p there (mm).
    pub z_rail: f64,
    /// Contact point on the rail, side frame (x, y_s, z) in mm; x is the longitudinal lead of the
    /// wheel's contact locus (nonzero with yaw).
    pub pos: [f64; 3],
    /// The wheel's point of the contact pair, on its contact locus (side frame, mm): at the distance
    /// `rolling_radius` from the axle, where the rail point lies `gap` away along the normal. The
    /// kinematics (creepages, moments about the axle) use this point.
    pub wheel_pos: [f64; 3],
    /// Contact angle δ (rad): angle of the contact normal from the vertical, positive when the normal
    /// force on the wheel points toward the track centre.
    pub angle: f64,
    /// Unit contact normal from the rail into the wheel, side frame: (0, −sin δ, cos δ).
    pub normal: [f64; 3],
    /// Rolling radius (mm): distance of the wheel's contact point from the axle.
    pub rolling_radius: f64,
    /// Undeformed distance along the normal (mm); negative = interpenetration.
    pub gap: f64,
    /// The same gap measured vertically (mm).
    pub gap_vertical: f64,
    /// Gap curvature along the rolling direction, h ≈ A x² + B s² (1/mm).
    pub a_curv: f64,
    /// Gap curvature across (1/mm); ≤ 0 means conformal contact (no Hertz solution).
    pub b_curv: f64,
    /// Signed lateral curvature of the wheel profile at the point (1/mm, > 0 hollow).
    pub kappa_wheel: f64,
    /// Signed lateral curvature of the rail profile at the point (1/mm, < 0 convex).
    pub kappa_rail: f64,
    /// Angle of the contact point on the wheel circle from the lowest point (rad, positive ahead).
    pub theta: f64,
    /// Lateral distance (side frame, mm) of the contact point from the wheelset centre.
    pub arm: f64,
}

impl PatchGeometry {
    /// The extra vertical approach (mm, along the track vertical; negative lifts the wheel) at
    /// which this contact point's normal gap closes, to first order: `gap / n_z`. The load solve's
    /// approach of the point is δ = (d − touch_approach)·n_z at extra vertical approach d.
    pub fn touch_approach(&self) -> f64 {
        if self.normal[2] > 1e-9 {
            self.gap / self.normal[2]
        } else {
            0.0
        }
    }
}

/// A point of the wheel's contact locus, side frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocusPoint {
    /// Position (mm).
    pub p: [f64; 3],
    /// Derivative of the position with respect to the wheel profile coordinate.
    pub dp: [f64; 3],
    /// Wheel radius at the point (mm).
    pub radius: f64,
    /// Wheel profile slope dz_p/dy_p.
    pub slope: f64,
    /// Sine of the angle θ of the point on the wheel circle (θ = 0 at the lowest point).
    pub sin_theta: f64,
    /// Cosine of θ.
    pub cos_theta: f64,
}

/// Undeformed distance on one lateral strip of a patch's contact plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripGap {
    /// Distance from rail to wheel along the patch normal (mm); +∞ where a profile ends.
    pub h: f64,
    /// Longitudinal position of the wheel's contact locus on the strip (mm, the trace x_d(s)).
    pub x: f64,
    /// Gap curvature along the rolling direction on the strip (1/mm).
    pub a_curv: f64,
    /// Wheel profile coordinate at the strip (mm).
    pub y_wheel: f64,
    /// Rail profile coordinate at the strip (mm).
    pub y_rail: f64,
    /// Wheel radius at the strip (mm).
    pub radius: f64,
    /// Normal coordinate of the rail point on the strip relative to the contact plane (mm, along
    /// the patch normal from the rail into the wheel; 0 at the contact point). The wheel point lies
    /// at `rail_n + h`, the mean surface of the two at `rail_n + h/2`.
    pub rail_n: f64,
    /// Local contact angle at the strip (rad, same convention as [`PatchGeometry::angle`]): the
    /// angle of the rail's outward normal at the strip's rail point from the track vertical.
    pub angle: f64,
}

/// The strip solve's Newton steps stop after a step shorter than this (mm): they converge
/// quadratically, so the point is then within ≈ (f''/2f') 1e-8 mm of its root (about 1e-9 mm with
/// the profiles' curvatures), where one more step only confirmed it.
const STRIP_STEP_MM: f64 = 1e-4;

/// Warm start of the strip solve (the wheel and rail profile coordinates of the last strip).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StripWarm {
    /// Wheel profile coordinate (mm).
    pub y_wheel: f64,
    /// Rail profile coordinate (mm).
    pub y_rail: f64,
}

impl StripWarm {
    /// Start at a contact point.
    pub fn at(p: &PatchGeometry) -> Self {
        StripWarm {
            y_wheel: p.y_wheel,
            y_rail: p.y_rail,
        }
    }
}

/// Pose-dependent placement of one wheel and its rail in the side frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Placement {
    c: [f64; 3],
    r: [[f64; 3]; 3],
    rho: f64,
    cos_beta: f64,
    sin_beta: f64,
    lat: f64,
    r0: f64,
    rail_o: [f64; 2],
    rail_c: f64,
    rail_s: f64,
}

/// One sample of the contact search (see [`refine_near`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct SampleGap {
    /// The sampled gap (mm; +∞ outside the rail).
    g: f64,
    /// 1 + |z_rail'| at the sample's rail point: a motion of the wheel point by D changes g by at
    /// most about f·D.
    f: f64,
}

/// Where a geometry was searched: the pose, rail displacement and axle height.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SearchKey {
    pose: Pose,
    rail: RailDisplacement,
    h: f64,
}

/// The contact geometry of one wheel: its contact points, ordered from the field side (largest
/// wheel y_p first). Reused between calls without allocation.
#[derive(Debug, Clone, Default)]
pub struct WheelGeometry {
    side: Option<Side>,
    n: usize,
    patches: [PatchGeometry; MAX_PATCHES],
    place: Placement,
    /// The last full search's samples (over `window` of the side's samples) and where the
    /// geometry was made, for [`refine_near`]: the sampled minima (indices into `window`), the
    /// pairs of neighbours (j, j + 1) whose order a motion below [`NEAR_MOTION_MM`] could change,
    /// with the motion it takes, and a bound of the wheel's motion since that search; `now` is
    /// scratch (the samples recomputed by a near search).
    trace: Vec<SampleGap>,
    window: (usize, usize),
    minima: Vec<usize>,
    fragile: Vec<(usize, f64)>,
    moved: f64,
    key: Option<SearchKey>,
    now: Vec<f64>,
    /// The sampled gap had its smallest value at an end of the overlapping profile range (the wheel
    /// is beyond its rail or the rail beyond its wheel): contact there is not resolved.
    pub at_profile_end: bool,
}

impl WheelGeometry {
    /// An empty geometry.
    pub fn new() -> Self {
        Self::default()
    }

    /// The side this geometry was computed for.
    pub fn side(&self) -> Option<Side> {
        self.side
    }

    /// All contact points found (local minima of the gap), field side first, whether or not they
    /// are in contact.
    pub fn candidates(&self) -> &[PatchGeometry] {
        &self.patches[..self.n]
    }

    /// The candidate with the smallest vertical gap (the one a vertical approach closes first).
    pub fn lowest(&self) -> Option<&PatchGeometry> {
        self.candidates()
            .iter()
            .min_by(|a, b| a.gap_vertical.total_cmp(&b.gap_vertical))
    }

    /// Smallest vertical gap over the candidates (mm).
    pub fn min_vertical_gap(&self) -> Option<f64> {
        self.lowest().map(|p| p.gap_vertical)
    }

    /// Lateral arm (mm) of the lowest candidate from the wheelset centre.
    pub fn lowest_arm(&self) -> f64 {
        self.lowest().map(|p| p.arm).unwrap_or(750.0)
    }

    /// Undeformed distance normal to the contact plane of candidate `k`, on strips at lateral
    /// positions `s` (mm, along the contact plane from the contact point, positive toward the field
    /// side), written into `out` (cleared first; no allocation once it has the capacity).
    pub fn strip_gap(&self, asm: &Assembly, k: usize, s: &[f64], out: &mut Vec<StripGap>) {
        self.strip_gap_at(asm, k, s, 0.0, out);
    }

    /// [`Self::strip_gap`] with the wheel lowered by `approach` (see [`Self::strip_gap_one_at`]).
    pub fn strip_gap_at(
        &self,
        asm: &Assembly,
        k: usize,
        s: &[f64],
        approach: f64,
        out: &mut Vec<StripGap>,
    ) {
        out.clear();
        if self.side.is_none() {
            return;
        }
        let pc = &self.patches[k];
        // Start from the contact point and march outward in both directions (warm starts).
        let center = s.iter().position(|&v| v >= 0.0).unwrap_or(s.len());
        out.resize(
            s.len(),
            StripGap {
                h: f64::INFINITY,
                x: 0.0,
                a_curv: 0.0,
                y_wheel: f64::NAN,
                y_rail: f64::NAN,
                radius: f64::NAN,
                rail_n: f64::NAN,
                angle: f64::NAN,
            },
        );
        let mut warm = StripWarm::at(pc);
        for j in center..s.len() {
            match self.strip_gap_one_at(asm, k, s[j], approach, &mut warm) {
                Some(g) => out[j] = g,
                None => break,
            }
        }
        let mut warm = StripWarm::at(pc);
        for j in (0..center).rev() {
            match self.strip_gap_one_at(asm, k, s[j], approach, &mut warm) {
                Some(g) => out[j] = g,
                None => break,
            }
        }
    }

    /// The strip at lateral position `s` of candidate `k` (see [`Self::strip_gap`]), solved from the
    /// warm start `warm` (updated to this strip's profile coordinates). `None` where a profile
    /// ends or the strip line does not meet a profile.
    pub fn strip_gap_one(
        &self,
        asm: &Assembly,
        k: usize,
        s: f64,
        warm: &mut StripWarm,
    ) -> Option<StripGap> {
        self.strip_gap_one_at(asm, k, s, 0.0, warm)
    }

    /// [`Self::strip_gap_one`] with the wheel moved down along the track vertical (side-frame z)
    /// by `approach` (mm; the extra vertical approach of the load solve, negative lifts the wheel)
    /// from the pose of this geometry; the contact plane (origin, normal) stays that of candidate
    /// `k`. With `approach` = [`PatchGeometry::touch_approach`] the strips describe the
    /// candidate's touching configuration, where its gap closes (see [`crate::geometry::scan`]).
    pub fn strip_gap_one_at(
        &self,
        asm: &Assembly,
        k: usize,
        s: f64,
        approach: f64,
        warm: &mut StripWarm,
    ) -> Option<StripGap> {
        let side = self.side?;
        let setup = asm.side(side);
        let (wheel, rail) = (&*setup.wheel, &*setup.rail);
        let pl = &self.place;
        let pc = &self.patches[k];
        let o = [pc.pos[1], pc.pos[2]];
        let n2 = [pc.normal[1], pc.normal[2]];
        let t2 = [n2[1], -n2[0]];
        let (wr0, wr1) = wheel.y_range();
        let (rr0, rr1) = rail.y_range();
        let (u, yr) = (&mut warm.y_wheel, &mut warm.y_rail);
        // rail point with (Q − O)·t = s
        for _ in 0..20 {
            let e = rail.eval(*yr);
            let q = rail_point(pl, *yr, e.z);
            let f = (q[0] - o[0]) * t2[0] + (q[1] - o[1]) * t2[1] - s;
            let dq = [pl.rail_c - pl.rail_s * e.dz, pl.rail_s + pl.rail_c * e.dz];
            let df = dq[0] * t2[0] + dq[1] * t2[1];
            if df.abs() < 1e-12 {
                return None;
            }
            let step = f / df;
            *yr = (*yr - step).clamp(rr0 - 1.0, rr1 + 1.0);
            // converged: Newton's error after a step σ is ≈ (f''/2f') σ² (about 1e-9 mm)
            if step.abs() < STRIP_STEP_MM {
                break;
            }
        }
        if !(*yr >= rr0 && *yr <= rr1) {
            return None;
        }
        let er = rail.eval(*yr);
        let q = rail_point(pl, *yr, er.z);
        let nr = (q[0] - o[0]) * n2[0] + (q[1] - o[1]) * n2[1];
        // local rail normal (rail frame, then side frame) and its angle from the vertical
        let kr = (1.0 + er.dz * er.dz).sqrt();
        let nrf = [-er.dz / kr, 1.0 / kr];
        let ny = pl.rail_c * nrf[0] - pl.rail_s * nrf[1];
        let nz = pl.rail_s * nrf[0] + pl.rail_c * nrf[1];
        // wheel locus point with (P − O)·t = s, the wheel lowered by `approach`
        let o = [o[0], o[1] + approach];
        let mut lp = locus(pl, wheel, *u);
        for _ in 0..20 {
            let f = (lp.p[1] - o[0]) * t2[0] + (lp.p[2] - o[1]) * t2[1] - s;
            let df = lp.dp[1] * t2[0] + lp.dp[2] * t2[1];
            if df.abs() < 1e-12 {
                return None;
            }
            let step = f / df;
            *u = (*u - step).clamp(wr0, wr1);
            lp = locus(pl, wheel, *u);
            if step.abs() < STRIP_STEP_MM {
                break;
            }
        }
        if !(*u > wr0 && *u < wr1) {
            return None;
        }
        let nw = (lp.p[1] - o[0]) * n2[0] + (lp.p[2] - o[1]) * n2[1];
        Some(StripGap {
            h: nw - nr,
            x: lp.p[0],
            a_curv: 1.0 / (2.0 * lp.radius * (1.0 + lp.slope * lp.slope).sqrt()),
            y_wheel: *u,
            y_rail: *yr,
            radius: lp.radius,
            rail_n: nr,
            angle: (-ny).atan2(nz),
        })
    }
}

#[inline]
fn rail_point(pl: &Placement, y: f64, z: f64) -> [f64; 2] {
    [
        pl.rail_o[0] + pl.rail_c * y - pl.rail_s * z,
        pl.rail_o[1] + pl.rail_s * y + pl.rail_c * z,
    ]
}

/// Locus point at wheel profile coordinate u.
#[inline]
fn locus(pl: &Placement, wheel: &Profile, u: f64) -> LocusPoint {
    let e = wheel.eval(u);
    let radius = pl.r0 + e.z;
    let r = &pl.r;
    // θ = asin(arg) − β; its sine and cosine follow without trigonometric calls
    let arg = (r[0][1] * e.dz / pl.rho).clamp(-1.0, 1.0);
    let ca = (1.0 - arg * arg).sqrt();
    let st = arg * pl.cos_beta - ca * pl.sin_beta;
    let ct = ca * pl.cos_beta + arg * pl.sin_beta;
    let cb = ca.max(1e-12);
    let dtheta = r[0][1] * e.d2z / (pl.rho * cb);
    let pw = [radius * st, pl.lat + u, -radius * ct];
    let dpw = [
        e.dz * st + radius * ct * dtheta,
        1.0,
        -e.dz * ct + radius * st * dtheta,
    ];
    let mut p = [0.0; 3];
    let mut dp = [0.0; 3];
    for i in 0..3 {
        p[i] = pl.c[i] + r[i][0] * pw[0] + r[i][1] * pw[1] + r[i][2] * pw[2];
        dp[i] = r[i][0] * dpw[0] + r[i][1] * dpw[1] + r[i][2] * dpw[2];
    }
    LocusPoint {
        p,
        dp,
        radius,
        slope: e.dz,
        sin_theta: st,
        cos_theta: ct,
    }
}

/// The rail-frame point (y, z) of the wheel's point at coordinate u (no derivatives: the
/// sampling pass), or `None` outside the rail's range.
#[inline(always)]
fn rail_frame_point(
    pl: &Placement,
    wheel: &Profile,
    rail_range: (f64, f64),
    u: f64,
) -> Option<(f64, f64)> {
    let e = wheel.eval(u);
    let radius = pl.r0 + e.z;
    let r = &pl.r;
    let arg = (r[0][1] * e.dz / pl.rho).clamp(-1.0, 1.0);
    let ca = (1.0 - arg * arg).sqrt();
    let st = arg * pl.cos_beta - ca * pl.sin_beta;
    let ct = ca * pl.cos_beta + arg * pl.sin_beta;
    let pw = [radius * st, pl.lat + u, -radius * ct];
    let py = pl.c[1] + r[1][0] * pw[0] + r[1][1] * pw[1] + r[1][2] * pw[2];
    let pz = pl.c[2] + r[2][0] * pw[0] + r[2][1] * pw[1] + r[2][2] * pw[2];
    let dy = py - pl.rail_o[0];
    let dz = pz - pl.rail_o[1];
    let yrf = pl.rail_c * dy + pl.rail_s * dz;
    if yrf < rail_range.0 || yrf > rail_range.1 {
        return None;
    }
    Some((yrf, -pl.rail_s * dy + pl.rail_c * dz))
}

/// Gap along the rail's z axis at wheel coordinate u (no derivatives: the sampling pass);
/// +∞ outside the rail.
#[inline]
fn gap_value(
    pl: &Placement,
    wheel: &Profile,
    rail: &Profile,
    rail_range: (f64, f64),
    u: f64,
) -> f64 {
    match rail_frame_point(pl, wheel, rail_range, u) {
        Some((yrf, zrf)) => zrf - rail.z(yrf),
        None => f64::INFINITY,
    }
}

/// [`gap_value`] (the same value bit for bit) with what [`refine_near`] needs to bound its change.
#[inline]
fn gap_sample(
    pl: &Placement,
    wheel: &Profile,
    rail: &Profile,
    rail_range: (f64, f64),
    u: f64,
) -> SampleGap {
    match rail_frame_point(pl, wheel, rail_range, u) {
        Some((yrf, zrf)) => {
            let er = rail.eval(yrf);
            SampleGap {
                g: zrf - er.z,
                f: 1.0 + er.dz.abs(),
            }
        }
        None => SampleGap {
            g: f64::INFINITY,
            f: 1.0,
        },
    }
}

/// Gap along the rail's z axis at wheel coordinate u, and its derivative; +∞ outside the rail.
#[inline]
fn gap(
    pl: &Placement,
    wheel: &Profile,
    rail: &Profile,
    rail_range: (f64, f64),
    u: f64,
) -> (f64, f64, f64, LocusPoint) {
    let lp = locus(pl, wheel, u);
    let dy = lp.p[1] - pl.rail_o[0];
    let dz = lp.p[2] - pl.rail_o[1];
    let yrf = pl.rail_c * dy + pl.rail_s * dz;
    if yrf < rail_range.0 || yrf > rail_range.1 {
        return (f64::INFINITY, 0.0, yrf, lp);
    }
    let zrf = -pl.rail_s * dy + pl.rail_c * dz;
    let dyrf = pl.rail_c * lp.dp[1] + pl.rail_s * lp.dp[2];
    let dzrf = -pl.rail_s * lp.dp[1] + pl.rail_c * lp.dp[2];
    let e = rail.eval(yrf);
    (zrf - e.z, dzrf - e.dz * dyrf, yrf, lp)
}

/// The placement of one wheel and its rail with the axle centre at height `h` (side frame), and
/// the window of the side's search samples over the rail.
fn placement(
    asm: &Assembly,
    side: Side,
    pose: &Pose,
    rail_d: &RailDisplacement,
    h: f64,
) -> (Placement, (usize, usize)) {
    let s = side.sign();
    let setup = asm.side(side);
    let (wheel, rail) = (&*setup.wheel, &*setup.rail);
    let roll = s * pose.roll;
    let yaw = s * pose.yaw;
    let (sf, cf) = roll.sin_cos();
    let (sp, cp) = yaw.sin_cos();
    let r = [
        [cp, -sp * cf, sp * sf],
        [sp, cp * cf, -cp * sf],
        [0.0, sf, cf],
    ];
    let rho = r[0][0].hypot(r[0][2]);
    let rail_angle = setup.rail_angle + s * rail_d.roll;
    let (rs, rc) = rail_angle.sin_cos();
    let pl = Placement {
        c: [0.0, s * pose.y, h],
        r,
        rho,
        cos_beta: r[0][0] / rho,
        sin_beta: -r[0][2] / rho,
        lat: 0.5 * asm.wheelset.flange_back + asm.wheelset.back_to_origin,
        r0: asm.wheelset.r0,
        rail_o: [
            setup.rail_origin[0] + s * rail_d.y,
            setup.rail_origin[1] + rail_d.z,
        ],
        rail_c: rc,
        rail_s: rs,
    };
    let (mut w0, mut w1) = wheel.y_range();
    let rr = rail.y_range();
    // Only the part of the wheel above its rail: the rail's lateral extent in the side frame,
    // widened by what roll can move the wheel sideways.
    let ya = pl.rail_o[0] + rc * rr.0 - rs * rail.z(rr.0);
    let yb = pl.rail_o[0] + rc * rr.1 - rs * rail.z(rr.1);
    let margin = 2.0 + asm.wheelset.r0 * sf.abs() * 1.1;
    let base = pl.c[1] + pl.lat;
    w0 = w0.max(ya.min(yb) - base - margin);
    w1 = w1.min(ya.max(yb) - base + margin);
    if w1 <= w0 {
        return (pl, (0, 0));
    }
    let samples = &setup.samples;
    let i0 = samples.partition_point(|&u| u < w0).saturating_sub(1);
    let i1 = (samples.partition_point(|&u| u <= w1) + 1).min(samples.len());
    (pl, (i0, i1))
}

/// Evaluate one wheel's contact geometry with the axle centre at height `h` (side frame); with
/// `traced`, keep the samples for [`refine_near`].
pub(super) fn evaluate(
    asm: &Assembly,
    side: Side,
    pose: &Pose,
    rail_d: &RailDisplacement,
    h: f64,
    out: &mut WheelGeometry,
    traced: bool,
) {
    let setup = asm.side(side);
    let (wheel, rail) = (&*setup.wheel, &*setup.rail);
    let (pl, (i0, i1)) = placement(asm, side, pose, rail_d, h);
    let rr = rail.y_range();
    out.side = Some(side);
    out.place = pl;
    out.n = 0;
    out.at_profile_end = false;
    out.window = (i0, i1);
    out.moved = 0.0;
    if !traced {
        out.key = None;
        let gs = setup.samples[i0..i1]
            .iter()
            .map(|&u| gap_value(&pl, wheel, rail, rr, u));
        find_minima(asm, side, &pl, (i0, i1), gs, out);
        return;
    }
    out.key = Some(SearchKey {
        pose: *pose,
        rail: *rail_d,
        h,
    });
    // one pass: the samples, their minima (refined after, in order: the same calls as the
    // streaming search's) and the pairs a small motion can reorder (what a near search needs)
    let (mut trace, mut minima, mut fragile) = (
        std::mem::take(&mut out.trace),
        std::mem::take(&mut out.minima),
        std::mem::take(&mut out.fragile),
    );
    trace.clear();
    minima.clear();
    fragile.clear();
    // room for every sample at once: a later window never reallocates
    let cap = setup.samples.len();
    trace.reserve(cap);
    minima.reserve(cap);
    fragile.reserve(cap);
    let samples = &setup.samples[i0..i1];
    for (j, &u) in samples.iter().enumerate() {
        let b = gap_sample(&pl, wheel, rail, rr, u);
        if j >= 1 {
            let a = trace[j - 1];
            // |Δ(g_a − g_b)| ≤ 1.05 (f_a + f_b) D + 2e-6 for a motion D; where the profiles'
            // overlap ends (one of them infinite) any motion may move it across a sample
            let (gap, speed) = ((a.g - b.g).abs() - 2e-6, 1.05 * (a.f + b.f));
            if gap <= speed * NEAR_MOTION_MM {
                fragile.push((j - 1, gap.max(0.0) / speed));
            } else if a.g.is_finite() != b.g.is_finite() {
                fragile.push((j - 1, 0.0));
            }
            if j >= 2 {
                let (g2, g1) = (trace[j - 2].g, a.g);
                if g1.is_finite() && g1 <= g2 && g1 < b.g {
                    minima.push(j - 1);
                }
            }
        }
        trace.push(b);
    }
    let g_at = |u: f64| gap_value(&pl, wheel, rail, rr, u);
    let (mut best, mut best_at_end) = (f64::INFINITY, false);
    for &m in &minima {
        refine_minimum(
            &pl,
            wheel,
            rail,
            rr,
            &g_at,
            [
                (samples[m - 1], trace[m - 1].g),
                (samples[m], trace[m].g),
                (samples[m + 1], trace[m + 1].g),
            ],
            out,
            (&mut best, &mut best_at_end),
        );
    }
    let n = trace.len();
    let g_of = |j: Option<usize>| j.map_or(f64::INFINITY, |j| trace[j].g);
    finish_minima(
        g_of(n.checked_sub(1)),
        g_of(n.checked_sub(2)),
        best,
        best_at_end,
        out,
    );
    out.minima = minima;
    out.fragile = fragile;
    out.trace = trace;
}

/// Largest displacement (mm) of the wheel since its last full search for which [`refine_near`]
/// bounds the change of the sampled gaps.
const NEAR_MOTION_MM: f64 = 1e-3;
/// A bound (mm) of the distance of any wheel point of the search window from the wheelset centre:
/// a roll dφ moves it by at most this × |dφ|.
const NEAR_REACH_MM: f64 = 1500.0;

/// [`evaluate`] for a pose barely moved from the one of `out`'s last search (z and roll only, by
/// less than [`NEAR_MOTION_MM`] at the wheel since the last full search): the same sampled
/// pattern and the same refinements, so the same geometry bit for bit, with only the samples
/// recomputed whose comparisons with a neighbour could have changed — a motion D of the wheel
/// changes a sampled gap by at most ≈ (1 + |z_rail'|) D, so a pair of samples further apart than
/// their two bounds keeps its order (and a sample further than D from a rail end its finiteness);
/// the others keep their last values. Returns false (nothing changed) where the last search was
/// not of this side, rail, lateral position and yaw, moved too far, or used another window: the
/// caller then runs [`evaluate`].
pub(super) fn refine_near(
    asm: &Assembly,
    side: Side,
    pose: &Pose,
    rail_d: &RailDisplacement,
    h: f64,
    out: &mut WheelGeometry,
) -> bool {
    let Some(key) = out.key else {
        return false;
    };
    if out.side != Some(side)
        || key.rail != *rail_d
        || key.pose.y != pose.y
        || key.pose.yaw != pose.yaw
    {
        return false;
    }
    let d = (h - key.h).abs() + NEAR_REACH_MM * (pose.roll - key.pose.roll).abs();
    let (pl, window) = placement(asm, side, pose, rail_d, h);
    let n = window.1 - window.0;
    let moved = out.moved + d;
    if !(moved <= NEAR_MOTION_MM && window == out.window && out.trace.len() == n && n >= 2) {
        return false;
    }
    if n < 4 || out.fragile.len() > NEAR_FRAGILE {
        return false;
    }
    let setup = asm.side(side);
    let (wheel, rail) = (&*setup.wheel, &*setup.rail);
    let rr = rail.y_range();
    let samples = &setup.samples[window.0..window.1];
    // the samples whose order with a neighbour the motion may have changed, recomputed; the
    // window's two first (a rail end the motion crosses there has no neighbour in it) and two
    // last (the test of a minimum at the end compares them with the refined points)
    let mut now = std::mem::take(&mut out.now);
    now.clear();
    now.reserve(setup.samples.len());
    now.resize(n, f64::NAN);
    let at = |j: usize, now: &mut Vec<f64>| {
        if now[j].is_nan() {
            now[j] = gap_sample(&pl, wheel, rail, rr, samples[j]).g;
        }
    };
    for j in [0, 1, n - 2, n - 1] {
        at(j, &mut now);
    }
    // the minima to test: the last search's and those the recomputed samples may make
    let mut test = [0usize; NEAR_FRAGILE * 4 + 2 * MAX_PATCHES + 8];
    let mut n_test = 0;
    for &(j, motion) in &out.fragile {
        if motion <= moved {
            at(j, &mut now);
            at(j + 1, &mut now);
            for m in j.saturating_sub(1)..=(j + 2) {
                test[n_test] = m;
                n_test += 1;
            }
        }
    }
    for m in [1, 2, n - 3, n - 2] {
        test[n_test] = m;
        n_test += 1;
    }
    if out.minima.len() + n_test > test.len() {
        out.now = now;
        return false;
    }
    for &m in &out.minima {
        test[n_test] = m;
        n_test += 1;
    }
    let test = &mut test[..n_test];
    test.sort_unstable();
    let trace = std::mem::take(&mut out.trace);
    let g = |j: usize| if now[j].is_nan() { trace[j].g } else { now[j] };
    out.place = pl;
    out.n = 0;
    out.at_profile_end = false;
    out.moved = moved;
    out.key = Some(SearchKey {
        pose: *pose,
        rail: *rail_d,
        h,
    });
    let g_at = |u: f64| gap_value(&pl, wheel, rail, rr, u);
    let (mut best, mut best_at_end) = (f64::INFINITY, false);
    let mut last = usize::MAX;
    for &m in test.iter() {
        if m == last || m == 0 || m + 1 >= n {
            continue;
        }
        last = m;
        let (g2, g1, g0) = (g(m - 1), g(m), g(m + 1));
        if g1.is_finite() && g1 <= g2 && g1 < g0 {
            refine_minimum(
                &pl,
                wheel,
                rail,
                rr,
                &g_at,
                [(samples[m - 1], g2), (samples[m], g1), (samples[m + 1], g0)],
                out,
                (&mut best, &mut best_at_end),
            );
        }
    }
    finish_minima(g(n - 1), g(n - 2), best, best_at_end, out);
    out.trace = trace;
    out.now = now;
    true
}

/// Most pairs of samples a near search re-examines ([`refine_near`]).
const NEAR_FRAGILE: usize = 16;

/// Refines the sampled minimum at the middle of `three` ((u, g) of three neighbouring samples,
/// the middle one the smallest) into `out`, keeping the smallest vertical gap in `best` and
/// whether it lies at a profile end.
#[allow(clippy::too_many_arguments)]
fn refine_minimum(
    pl: &Placement,
    wheel: &Profile,
    rail: &Profile,
    rr: (f64, f64),
    g_at: &impl Fn(f64) -> f64,
    [(u2, g2), (u1, _), (u, g)]: [(f64, f64); 3],
    out: &mut WheelGeometry,
    (best, best_at_end): (&mut f64, &mut bool),
) {
    // bracket [lo, hi] around the sampled minimum; an infinite neighbour is replaced by the point
    // where the overlap of the profiles ends
    let lo = if g2.is_finite() {
        u2
    } else {
        finite_end(g_at, u2, u1)
    };
    let hi = if g.is_finite() {
        u
    } else {
        finite_end(g_at, u, u1)
    };
    match refine(
        pl,
        wheel,
        rail,
        rr,
        (lo, !g2.is_finite()),
        (hi, !g.is_finite()),
        out,
    ) {
        Refined::Interior(gv) => *best = best.min(gv),
        Refined::AtEnd(gv) => {
            if gv < *best {
                *best = gv;
                *best_at_end = true;
            }
        }
        Refined::Full => {}
    }
}

/// The search's end: a minimum at the last sample (`g_last`, after `g_before`: the gap falls to
/// the end of the wheel's range) below the refined points is a contact at the profile's end;
/// the points ordered field side first.
fn finish_minima(
    g_last: f64,
    g_before: f64,
    best: f64,
    mut best_at_end: bool,
    out: &mut WheelGeometry,
) {
    if g_last.is_finite() && g_last <= g_before && g_last < best {
        best_at_end = true;
    }
    out.at_profile_end = best_at_end
        && out
            .candidates()
            .iter()
            .all(|c| c.gap_vertical > best + 1e-9);
    // order field side first (largest wheel coordinate first)
    let n = out.n;
    out.patches[..n].sort_by(|a, b| b.y_wheel.total_cmp(&a.y_wheel));
}

/// The search's second half: each sampled minimum of the gaps `gs` at the side's samples
/// `window` refined into `out`, the profile-end test, the order.
fn find_minima(
    asm: &Assembly,
    side: Side,
    pl: &Placement,
    (i0, i1): (usize, usize),
    gs: impl Iterator<Item = f64>,
    out: &mut WheelGeometry,
) {
    let setup = asm.side(side);
    let (wheel, rail) = (&*setup.wheel, &*setup.rail);
    let rr = rail.y_range();
    let samples = &setup.samples;
    if i1 <= i0 {
        return;
    }
    // Sample g(u) keeping a three-point window; refine each local minimum.
    let g_at = |u: f64| gap_value(pl, wheel, rail, rr, u);
    let mut prev: [(f64, f64); 2] = [(f64::NAN, f64::INFINITY); 2]; // (u, g) at i-2, i-1
    let mut best = f64::INFINITY;
    let mut best_at_end = false;
    for (idx, (&u, g)) in samples[i0..i1].iter().zip(gs).enumerate() {
        if idx >= 2 {
            let (u2, g2) = prev[0];
            let (u1, g1) = prev[1];
            if g1.is_finite() && g1 <= g2 && g1 < g {
                refine_minimum(
                    pl,
                    wheel,
                    rail,
                    rr,
                    &g_at,
                    [(u2, g2), (u1, g1), (u, g)],
                    out,
                    (&mut best, &mut best_at_end),
                );
            }
        }
        prev = [prev[1], (u, g)];
    }
    finish_minima(prev[1].1, prev[0].1, best, best_at_end, out);
}

/// The point between `outside` (g infinite) and `inside` (g finite) where g becomes finite
/// (bisection to 1e-9 mm), on the finite side.
fn finite_end(g: &impl Fn(f64) -> f64, outside: f64, inside: f64) -> f64 {
    let (mut o, mut i) = (outside, inside);
    for _ in 0..60 {
        if (o - i).abs() < 1e-9 {
            break;
        }
        let m = 0.5 * (o + i);
        if g(m).is_finite() {
            i = m;
        } else {
            o = m;
        }
    }
    i
}

enum Refined {
    /// A contact point inside the profiles was added (its vertical gap).
    Interior(f64),
    /// The minimum lies at the end of the overlap (its vertical gap, approximately).
    AtEnd(f64),
    /// No room for another candidate, or a duplicate.
    Full,
}

/// Refine the sampled minimum bracketed by `lo` and `hi`; each comes with a flag saying whether
/// it is where the overlap of the profiles ends (rather than a sample).
fn refine(
    pl: &Placement,
    wheel: &Profile,
    rail: &Profile,
    rr: (f64, f64),
    (lo, lo_is_end): (f64, bool),
    (hi, hi_is_end): (f64, bool),
    out: &mut WheelGeometry,
) -> Refined {
    // Bracketed root of g'(u) (Illinois false position with bisection fallback).
    let (mut a, mut b) = (lo, hi);
    let (ga, fa, _, _) = gap(pl, wheel, rail, rr, a);
    let (gb, fb, _, _) = gap(pl, wheel, rail, rr, b);
    // at an end of the overlap with the gap still falling toward it: the minimum is the end
    if lo_is_end && fa >= 0.0 && ga.is_finite() && ga <= gb {
        return Refined::AtEnd(ga);
    }
    if hi_is_end && fb <= 0.0 && gb.is_finite() && gb < ga {
        return Refined::AtEnd(gb);
    }
    // otherwise a bracket whose slopes do not change sign (g wiggles inside it, e.g. at a junction
    // of a conformal and a non-conformal arc) goes to the golden-section search below
    let u;
    if fa < 0.0 && fb > 0.0 {
        let closed = illinois_increasing(
            (a, fa),
            (b, fb),
            60,
            |u| Some(gap(pl, wheel, rail, rr, u).1),
            |_, fu, a, b| fu.abs() < 1e-14 || (b - a) < 1e-11,
        );
        u = match closed {
            Some(Illinois::Converged { x, .. } | Illinois::Exhausted { x, .. }) => x,
            None => unreachable!("the slope is always evaluated"),
        };
    } else {
        // golden section on g itself
        let gr = 0.5 * (5f64.sqrt() - 1.0);
        let mut c = b - gr * (b - a);
        let mut d = a + gr * (b - a);
        let mut gc = gap(pl, wheel, rail, rr, c).0;
        let mut gd = gap(pl, wheel, rail, rr, d).0;
        for _ in 0..80 {
            if (b - a) < 1e-10 {
                break;
            }
            if gc < gd {
                b = d;
                d = c;
                gd = gc;
                c = b - gr * (b - a);
                gc = gap(pl, wheel, rail, rr, c).0;
            } else {
                a = c;
                c = d;
                gc = gd;
                d = a + gr * (b - a);
                gd = gap(pl, wheel, rail, rr, d).0;
            }
        }
        u = 0.5 * (a + b);
    }
    let (g, _, yrf, lp) = gap(pl, wheel, rail, rr, u);
    if !g.is_finite() {
        return Refined::Full;
    }
    // avoid duplicates (two brackets converging to one minimum)
    if out.patches[..out.n]
        .iter()
        .any(|p| (p.y_wheel - u).abs() < 1e-6)
    {
        return Refined::Full;
    }
    let er = rail.eval(yrf);
    let ew = wheel.eval(u);
    // rail normal in the rail frame, then side frame
    let k = (1.0 + er.dz * er.dz).sqrt();
    let nrf = [-er.dz / k, 1.0 / k];
    let ny = pl.rail_c * nrf[0] - pl.rail_s * nrf[1];
    let nz = pl.rail_s * nrf[0] + pl.rail_c * nrf[1];
    let angle = (-ny).atan2(nz);
    let gn = g / k; // cos α = 1/√(1+z_r'²)
    let gv = gn / nz;
    let q = rail_point(pl, yrf, er.z);
    let kw = ew.curvature();
    let kr = er.curvature();
    // a full list keeps the candidates closest to contact: the new one replaces the one with the
    // largest gap if it is closer (a rippled, measured or updated profile can have many minima)
    let slot = if out.n < MAX_PATCHES {
        out.n
    } else {
        let (worst, worst_gap) =
            out.patches
                .iter()
                .enumerate()
                .fold((0, f64::NEG_INFINITY), |b, (i, p)| {
                    if p.gap_vertical > b.1 {
                        (i, p.gap_vertical)
                    } else {
                        b
                    }
                });
        if gv >= worst_gap {
            return Refined::Full;
        }
        worst
    };
    out.patches[slot] = PatchGeometry {
        y_wheel: u,
        z_wheel: ew.z,
        y_rail: yrf,
        z_rail: er.z,
        pos: [lp.p[0], q[0], q[1]],
        wheel_pos: lp.p,
        angle,
        normal: [0.0, ny, nz],
        rolling_radius: lp.radius,
        gap: gn,
        gap_vertical: gv,
        a_curv: 1.0 / (2.0 * lp.radius * (1.0 + ew.dz * ew.dz).sqrt()),
        b_curv: -0.5 * (kw + kr),
        kappa_wheel: kw,
        kappa_rail: kr,
        theta: lp.sin_theta.atan2(lp.cos_theta),
        arm: q[0] - pl.c[1],
    };
    if slot == out.n {
        out.n += 1;
    }
    Refined::Interior(gv)
}
