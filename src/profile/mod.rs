//! Wheel and rail profiles: a smooth, curvature-continuous representation of a measured or
//! standard cross-section, the built-in standard profiles and the file readers.
//!
//! # Frame
//! Each profile lives in its own frame (DESIGN §2): `y` lateral, positive toward the field side
//! (away from the track centre); `z` positive radially outward for a wheel (so z(y) = r(y) − r₀, the
//! flange at negative y and high z), upward for a rail. Units inside the core are mm.
//!
//! # Representation
//! The points are joined by a parametric cubic smoothing spline (y(s), z(s)) in the chord length s
//! (Reinsch 1967, [`spline`]): the curve may be any simple curve, vertical flanks included, and is
//! twice differentiable, so the contact geometry can take curvatures from it. With a smoothing
//! length L the penalty is α = L⁴ (the spline's equivalent kernel bandwidth ≈ L); L = 0 interpolates.
//!
//! For the contact search the part of the curve that can carry contact — the longest run whose
//! slope stays below [`MAX_SLOPE_DEG`] — is also tabulated as an explicit function z(y) on a uniform
//! grid of at most [`TABLE_STEP_MM`] with z, dz/dy, d²z/dy² at each node. Between nodes z is the cubic
//! Hermite interpolant of (z, dz/dy) and d²z/dy² is interpolated linearly: an O(1), allocation-free
//! lookup, accurate to ~h⁴·z''''/384 (≪ 1e-6 mm for the standard profiles).
//!
//! The signed curvature in the (y, z) plane is κ = z''/(1 + z'²)^{3/2}: positive where the
//! profile is concave seen from +z (a wheel's hollow tread and flange root seen from its rail),
//! negative where it is convex (a rail head, a wheel's flange tip).

pub mod builtin;
pub mod readers;
pub mod spline;

use spline::CubicSpline;

/// Largest slope (degrees from the profile's y axis) at which the explicit z(y) table still extends.
/// Wheel–rail contact angles stay below ~75°; the flank beyond is left to the parametric curve.
pub const MAX_SLOPE_DEG: f64 = 85.0;

/// Largest node spacing (mm) of the explicit z(y) table.
pub const TABLE_STEP_MM: f64 = 0.05;

/// A profile refused, or a profile file that could not be read: what was wrong, and where.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{origin}{}: {message}", line.map(|l| format!(":{l}")).unwrap_or_default())]
pub struct ProfileError {
    /// File name, or `built-in NAME`, or `points` for a profile built from an array.
    pub origin: String,
    /// 1-based line in the file (or point number), when the fault is at one place.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl ProfileError {
    /// An error at a line (or point) of `origin`.
    pub fn at(origin: &str, line: usize, message: impl Into<String>) -> Self {
        ProfileError {
            origin: origin.to_string(),
            line: Some(line),
            message: message.into(),
        }
    }
    /// An error of the whole of `origin`.
    pub fn whole(origin: &str, message: impl Into<String>) -> Self {
        ProfileError {
            origin: origin.to_string(),
            line: None,
            message: message.into(),
        }
    }
}

/// Wheel or rail: decides the meaning of +z and the checks applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ProfileKind {
    /// z radially outward, flange at negative y.
    Wheel,
    /// z upward, y toward the field side.
    Rail,
}

/// Value, slope and second derivative of z(y) at one lateral position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfilePoint {
    /// z (mm).
    pub z: f64,
    /// dz/dy.
    pub dz: f64,
    /// d²z/dy² (1/mm).
    pub d2z: f64,
}

impl ProfilePoint {
    /// Signed curvature κ = z''/(1 + z'²)^{3/2} (1/mm), positive where concave seen from +z.
    #[inline]
    pub fn curvature(&self) -> f64 {
        self.d2z / (1.0 + self.dz * self.dz).powf(1.5)
    }
}

/// A smooth profile: the parametric spline through the points and the explicit z(y) table.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    name: String,
    kind: ProfileKind,
    points: Vec<[f64; 2]>,
    sy: CubicSpline,
    sz: CubicSpline,
    // explicit z(y) table on [y0, y0 + (n-1) h]
    y0: f64,
    h: f64,
    inv_h: f64,
    tz: Vec<f64>,
    tdz: Vec<f64>,
    td2z: Vec<f64>,
    ts: Vec<f64>,
    /// Per table interval: the cubic z(t) = c0 + c1 t + c2 t² + c3 t³ (t ∈ [0, 1]) of the Hermite
    /// interpolation of (z, dz·h) at its ends, and d²z at its start and its change over it.
    tc: Vec<[f64; 6]>,
}

impl Profile {
    /// Build a profile from points (mm, in the profile frame), with 1-based point numbers as the
    /// "line" of any error. See [`Profile::from_points_with_lines`].
    pub fn from_points(
        name: &str,
        kind: ProfileKind,
        points: &[[f64; 2]],
        smoothing_mm: f64,
    ) -> Result<Profile, ProfileError> {
        let lines: Vec<usize> = (1..=points.len()).collect();
        Profile::from_points_with_lines(name, kind, points, &lines, smoothing_mm)
    }

    /// Build a profile from points (mm, profile frame) read from `name`, `lines[i]` being the file
    /// line of point i (named in errors), with smoothing length `smoothing_mm` (0 interpolates).
    ///
    /// Refused: fewer than 5 distinct points, a non-finite coordinate, a curve that reverses on
    /// itself or crosses itself, a wheel whose flange (highest z) is not at negative y.
    /// Consecutive duplicate points are dropped; points are reordered to run toward +y.
    pub fn from_points_with_lines(
        name: &str,
        kind: ProfileKind,
        points: &[[f64; 2]],
        lines: &[usize],
        smoothing_mm: f64,
    ) -> Result<Profile, ProfileError> {
        assert_eq!(points.len(), lines.len(), "one line number per point");
        if !(smoothing_mm.is_finite() && smoothing_mm >= 0.0) {
            return Err(ProfileError::whole(
                name,
                format!("smoothing length {smoothing_mm} mm is not a finite non-negative number"),
            ));
        }
        for (p, &l) in points.iter().zip(lines) {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(ProfileError::at(
                    name,
                    l,
                    format!("coordinate is not a finite number ({}, {})", p[0], p[1]),
                ));
            }
            if p[0].abs() > 1e4 || p[1].abs() > 1e4 {
                return Err(ProfileError::at(
                    name,
                    l,
                    format!(
                        "coordinate ({}, {}) is beyond 10 m: not a profile in mm",
                        p[0], p[1]
                    ),
                ));
            }
        }
        // drop consecutive duplicates
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(points.len());
        let mut lns: Vec<usize> = Vec::with_capacity(points.len());
        for (p, &l) in points.iter().zip(lines) {
            if let Some(q) = pts.last() {
                if (p[0] - q[0]).hypot(p[1] - q[1]) < 1e-9 {
                    continue;
                }
            }
            pts.push(*p);
            lns.push(l);
        }
        if pts.len() < 5 {
            return Err(ProfileError::whole(
                name,
                format!(
                    "{} distinct point(s): a profile needs at least 5",
                    pts.len()
                ),
            ));
        }
        if pts[0][0] > pts[pts.len() - 1][0] {
            pts.reverse();
            lns.reverse();
        }
        check_simple(name, &pts, &lns)?;
        if kind == ProfileKind::Wheel {
            let (imax, _) =
                pts.iter()
                    .enumerate()
                    .fold((0, f64::NEG_INFINITY), |(bi, bz), (i, p)| {
                        if p[1] > bz { (i, p[1]) } else { (bi, bz) }
                    });
            let ymid = 0.5 * (pts[0][0] + pts[pts.len() - 1][0]);
            if pts[imax][0] > ymid {
                return Err(ProfileError::whole(
                    name,
                    format!(
                        "the wheel's flange (highest point, y = {:.3} mm) is on the field side: in the profile frame the flange is at negative y (mirror the profile)",
                        pts[imax][0]
                    ),
                ));
            }
        }
        // chord-length parametrisation and the two splines
        let n = pts.len();
        let mut s = vec![0.0; n];
        for i in 1..n {
            s[i] = s[i - 1] + (pts[i][0] - pts[i - 1][0]).hypot(pts[i][1] - pts[i - 1][1]);
        }
        let w: Vec<f64> = (0..n)
            .map(|i| {
                let a = if i > 0 { s[i] - s[i - 1] } else { 0.0 };
                let b = if i + 1 < n { s[i + 1] - s[i] } else { 0.0 };
                0.5 * (a + b)
            })
            .collect();
        let alpha = smoothing_mm.powi(4);
        let ys: Vec<f64> = pts.iter().map(|p| p[0]).collect();
        let zs: Vec<f64> = pts.iter().map(|p| p[1]).collect();
        let sy = CubicSpline::fit(&s, &ys, &w, alpha);
        let sz = CubicSpline::fit(&s, &zs, &w, alpha);
        let mut prof = Profile {
            name: name.to_string(),
            kind,
            points: pts,
            sy,
            sz,
            y0: 0.0,
            h: 1.0,
            inv_h: 1.0,
            tz: Vec::new(),
            tdz: Vec::new(),
            td2z: Vec::new(),
            tc: Vec::new(),
            ts: Vec::new(),
        };
        prof.build_table()?;
        Ok(prof)
    }

    fn build_table(&mut self) -> Result<(), ProfileError> {
        let s = self.sy.knots().to_vec();
        let n = s.len();
        let cos_lim = MAX_SLOPE_DEG.to_radians().cos();
        // Sample the curve's direction finely; find the longest run with y' / |r'| > cos_lim.
        let sub = 8;
        let mut best: Option<(f64, f64)> = None;
        let mut run_start: Option<f64> = None;
        let mut last_ok = 0.0;
        let total = s[n - 1];
        let consider = |a: f64, b: f64, best: &mut Option<(f64, f64)>| {
            if best.is_none_or(|(ba, bb)| b - a > bb - ba) {
                *best = Some((a, b));
            }
        };
        for i in 0..n - 1 {
            for k in 0..sub {
                let t = s[i] + (s[i + 1] - s[i]) * k as f64 / sub as f64;
                let ok = self.direction_ok(i, t, cos_lim);
                if ok {
                    if run_start.is_none() {
                        run_start = Some(t);
                    }
                    last_ok = t;
                } else if let Some(a) = run_start.take() {
                    consider(a, last_ok, &mut best);
                }
            }
        }
        let tend = total;
        if self.direction_ok(n - 2, tend, cos_lim) {
            last_ok = tend;
        }
        if let Some(a) = run_start.take() {
            consider(a, last_ok, &mut best);
        }
        let (sa, sb) = best.ok_or_else(|| {
            ProfileError::whole(
                &self.name,
                "no part of the profile is flatter than 85°: it cannot carry wheel–rail contact",
            )
        })?;
        let ya = self.sy.eval(sa)[0];
        let yb = self.sy.eval(sb)[0];
        if yb - ya < 1.0 {
            return Err(ProfileError::whole(
                &self.name,
                format!(
                    "the part of the profile that can carry contact is only {:.3} mm wide",
                    yb - ya
                ),
            ));
        }
        let m = ((yb - ya) / TABLE_STEP_MM).ceil() as usize + 1;
        let h = (yb - ya) / (m - 1) as f64;
        self.y0 = ya;
        self.h = h;
        self.inv_h = 1.0 / h;
        self.tz = Vec::with_capacity(m);
        self.tdz = Vec::with_capacity(m);
        self.td2z = Vec::with_capacity(m);
        self.ts = Vec::with_capacity(m);
        let mut seg = self.sy.interval(sa);
        let mut tguess = sa;
        for k in 0..m {
            let y = if k + 1 == m { yb } else { ya + h * k as f64 };
            // advance to the interval whose y-range holds y
            while seg + 2 < n && self.sy.eval_in(seg, s[seg + 1])[0] < y {
                seg += 1;
            }
            let t = self.solve_s(seg, y, tguess.clamp(s[seg], s[seg + 1]));
            tguess = t;
            let [_, y1, y2] = self.sy.eval_in(seg, t);
            let [z, z1, z2] = self.sz.eval_in(seg, t);
            let dz = z1 / y1;
            let d2z = (z2 * y1 - z1 * y2) / (y1 * y1 * y1);
            self.tz.push(z);
            self.tdz.push(dz);
            self.td2z.push(d2z);
            self.ts.push(t);
        }
        self.tc = (0..m - 1)
            .map(|i| {
                let (z0, z1) = (self.tz[i], self.tz[i + 1]);
                let (d0, d1) = (self.tdz[i] * h, self.tdz[i + 1] * h);
                [
                    z0,
                    d0,
                    -3.0 * z0 - 2.0 * d0 + 3.0 * z1 - d1,
                    2.0 * z0 + d0 - 2.0 * z1 + d1,
                    self.td2z[i],
                    self.td2z[i + 1] - self.td2z[i],
                ]
            })
            .collect();
        Ok(())
    }

    fn direction_ok(&self, i: usize, t: f64, cos_lim: f64) -> bool {
        let dy = self.sy.eval_in(i, t)[1];
        let dz = self.sz.eval_in(i, t)[1];
        dy > cos_lim * dy.hypot(dz)
    }

    // Solve y(s) = y on interval `seg` (y monotone increasing there), Newton with bisection guard.
    fn solve_s(&self, seg: usize, y: f64, guess: f64) -> f64 {
        let k = self.sy.knots();
        let (mut lo, mut hi) = (k[seg], k[seg + 1]);
        let mut t = guess;
        for _ in 0..60 {
            let [v, d, _] = self.sy.eval_in(seg, t);
            let f = v - y;
            if f.abs() < 1e-12 {
                break;
            }
            if f > 0.0 {
                hi = t;
            } else {
                lo = t;
            }
            let mut tn = t - f / d;
            if !(tn > lo && tn < hi) || d <= 0.0 {
                tn = 0.5 * (lo + hi);
            }
            if (tn - t).abs() < 1e-14 {
                t = tn;
                break;
            }
            t = tn;
        }
        t
    }

    /// The profile's name (built-in name or file name).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Wheel or rail.
    pub fn kind(&self) -> ProfileKind {
        self.kind
    }

    /// The points the profile was made from (after dropping duplicates, ordered toward +y).
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }

    /// Lateral range (mm) of the explicit z(y) table, the part that can carry contact.
    #[inline]
    pub fn y_range(&self) -> (f64, f64) {
        (self.y0, self.y0 + self.h * (self.tz.len() - 1) as f64)
    }

    /// z, dz/dy, d²z/dy² at `y` (mm). Outside [`Profile::y_range`] the end node's cubic is
    /// continued (callers restrict themselves to the range).
    #[inline]
    pub fn eval(&self, y: f64) -> ProfilePoint {
        let n = self.tc.len();
        let u = (y - self.y0) * self.inv_h;
        // `as` truncates toward zero and saturates (NaN → 0): floor for u ≥ 0 without a libm call
        // (x86-64's baseline has no rounding instruction); through i32, whose conversion is one
        // instruction and a saturation check (a table has far fewer than 2³¹ intervals)
        let i = (u.max(0.0) as i32 as usize).min(n - 1);
        let t = u - i as f64;
        let [c0, c1, c2, c3, e0, e1] = self.tc[i];
        let z = ((c3 * t + c2) * t + c1) * t + c0;
        let dz = ((3.0 * c3 * t + 2.0 * c2) * t + c1) * self.inv_h;
        let d2z = e0 + e1 * t;
        ProfilePoint { z, dz, d2z }
    }

    /// z at `y` (mm).
    #[inline]
    pub fn z(&self, y: f64) -> f64 {
        self.eval(y).z
    }

    /// Length (mm) of the whole parametric curve (chord-length parameter).
    pub fn length(&self) -> f64 {
        *self.sy.knots().last().expect("a profile has knots")
    }

    /// Point (y, z) at curve parameter `s` ∈ [0, length] (mm).
    pub fn point_at(&self, s: f64) -> [f64; 2] {
        [self.sy.eval(s)[0], self.sz.eval(s)[0]]
    }

    /// Curve parameter s (mm along the profile from its −y end) of the point at lateral `y` on the
    /// tabulated part.
    pub fn s_at(&self, y: f64) -> f64 {
        let n = self.ts.len();
        let u = ((y - self.y0) * self.inv_h).clamp(0.0, (n - 1) as f64);
        let i = (u as i32 as usize).min(n - 2);
        let t = u - i as f64;
        self.ts[i] + (self.ts[i + 1] - self.ts[i]) * t
    }

    /// Points along the whole curve every `step` mm of curve parameter (both ends included).
    pub fn sample(&self, step: f64) -> Vec<[f64; 2]> {
        let len = self.length();
        let n = ((len / step.max(1e-3)).ceil() as usize).max(1);
        (0..=n)
            .map(|k| self.point_at(len * k as f64 / n as f64))
            .collect()
    }
}

/// Refuse a polyline that reverses on itself or crosses itself.
fn check_simple(name: &str, p: &[[f64; 2]], lines: &[usize]) -> Result<(), ProfileError> {
    let n = p.len();
    for i in 1..n - 1 {
        let a = [p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1]];
        let b = [p[i + 1][0] - p[i][0], p[i + 1][1] - p[i][1]];
        let cosang = (a[0] * b[0] + a[1] * b[1]) / (a[0].hypot(a[1]) * b[0].hypot(b[1]));
        if cosang < -0.98 {
            return Err(ProfileError::at(
                name,
                lines[i],
                "the profile turns back on itself here (points out of order?)",
            ));
        }
    }
    // Segment–segment intersection of non-adjacent segments, with bounding-box rejection over a
    // y-sorted order so that typical profiles cost ~n log n.
    let mut order: Vec<usize> = (0..n - 1).collect();
    let ymin = |i: usize| p[i][0].min(p[i + 1][0]);
    let ymax = |i: usize| p[i][0].max(p[i + 1][0]);
    order.sort_by(|&a, &b| ymin(a).total_cmp(&ymin(b)));
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if ymin(j) > ymax(i) {
                break;
            }
            if i.abs_diff(j) <= 1 {
                continue;
            }
            if segments_cross(p[i], p[i + 1], p[j], p[j + 1]) {
                let l = lines[i.max(j)];
                return Err(ProfileError::at(
                    name,
                    l,
                    "the profile crosses itself here: not a simple curve",
                ));
            }
        }
    }
    Ok(())
}

fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let orient = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let d1 = orient(c, d, a);
    let d2 = orient(c, d, b);
    let d3 = orient(a, b, c);
    let d4 = orient(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle_points(r: f64, n: usize) -> Vec<[f64; 2]> {
        // lower arc of a circle centred at (0, r): concave seen from +z, z(y) = r − √(r² − y²)
        (0..=n)
            .map(|k| {
                let y = -20.0 + 40.0 * k as f64 / n as f64;
                [y, r - (r * r - y * y).sqrt()]
            })
            .collect()
    }

    #[test]
    fn table_reproduces_a_circle_and_its_curvature() {
        let r = 80.0;
        let p =
            Profile::from_points("circle", ProfileKind::Rail, &circle_points(r, 200), 0.0).unwrap();
        for y in [-15.0, -3.3, 0.0, 7.77, 15.0] {
            let e = p.eval(y);
            let z = r - (r * r - y * y).sqrt();
            let dz = y / (r * r - y * y).sqrt();
            assert!((e.z - z).abs() < 1e-7, "z at {y}: {} vs {z}", e.z);
            assert!((e.dz - dz).abs() < 1e-6);
            assert!(
                (e.curvature() - 1.0 / r).abs() < 1e-5,
                "κ {}",
                e.curvature()
            );
        }
    }

    #[test]
    fn bad_point_sets_are_refused_with_their_line() {
        let mut pts = circle_points(80.0, 50);
        pts[7][1] = f64::NAN;
        let e = Profile::from_points("x.txt", ProfileKind::Rail, &pts, 0.0).unwrap_err();
        assert_eq!(e.line, Some(8));
        assert!(e.to_string().starts_with("x.txt:8:"), "{e}");
        let e = Profile::from_points("x.txt", ProfileKind::Rail, &[[0.0, 0.0]], 0.0).unwrap_err();
        assert!(e.message.contains("at least 5"), "{e}");
        // a zig-zag that crosses itself
        let pts = vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.5, -1.0],
            [3.0, 0.0],
            [4.0, 0.0],
        ];
        let e = Profile::from_points("x.txt", ProfileKind::Rail, &pts, 0.0).unwrap_err();
        assert!(
            e.message.contains("crosses itself") || e.message.contains("turns back"),
            "{e}"
        );
    }

    #[test]
    fn wheel_with_flange_on_the_field_side_is_refused() {
        let pts: Vec<[f64; 2]> = (0..50)
            .map(|k| k as f64 - 25.0)
            .map(|y| {
                [
                    y,
                    if y > 10.0 {
                        (y - 10.0) * 2.0
                    } else {
                        -0.025 * y
                    },
                ]
            })
            .collect();
        let e = Profile::from_points("w", ProfileKind::Wheel, &pts, 0.0).unwrap_err();
        assert!(e.message.contains("flange"), "{e}");
    }

    #[test]
    fn reversed_points_give_the_same_profile() {
        let pts = circle_points(50.0, 60);
        let mut rev = pts.clone();
        rev.reverse();
        let a = Profile::from_points("a", ProfileKind::Rail, &pts, 0.0).unwrap();
        let b = Profile::from_points("b", ProfileKind::Rail, &rev, 0.0).unwrap();
        assert!((a.z(3.0) - b.z(3.0)).abs() < 1e-12);
    }
}
