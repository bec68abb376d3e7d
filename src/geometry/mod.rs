//! Wheelset on track: placement of the rails and wheels, and the rigid contact geometry of each
//! wheel — its contact points, contact angles, rolling radii, curvatures and the undeformed
//! distance along lateral strips.
//!
//! # Frames (DESIGN §2)
//! Track frame: x along the track in the direction of travel, y to the left, z up. Each wheel is
//! computed in its own **side frame**, the track frame for the left wheel and its mirror image
//! (y → −y) for the right one, so that y_s points toward that wheel's field side on both sides and
//! one code path serves both (left/right mirror symmetry is then exact). In a side frame the
//! wheelset pose is (s·y, z, s·roll, s·yaw) with s = +1 left, −1 right; rail displacements and
//! roll likewise.
//!
//! # Placement
//! * Rail: the profile (uncanted, origin at the crown centre, y_p toward the field side) is rotated
//!   by the inclination θ = atan(cant) (its top tilting toward the track centre), plus the rail's
//!   roll input, about its origin. Its highest point is put at z = 0 and its gauge point — the point
//!   of the head nearest the track centre at `gauge_depth` below that highest point — at
//!   y_s = gauge/2. Rail displacement inputs are added on top in the track frame.
//! * Wheel: profile point (y_p, z_p) lies at axle coordinate
//!   y_w = flange_back/2 + `back_to_origin` + y_p (the profile origin is `back_to_origin` = 70 mm
//!   from the wheel's back face) and at radius r₀ + z_p. The wheelset is rotated R = R_z(ψ)·R_x(φ) (yaw on top of roll) about its centre,
//!   which sits at height H₀ + z: H₀ makes the wheels just touch at y = 0, roll = 0, z = 0.
//!
//! # Contact locus and contact points
//! With yaw, the point of a wheel circle that can touch the (straight, prismatic) rail is not the
//! lowest point but the one whose surface normal has no x component in the track frame. On the circle
//! at profile coordinate u with radius R(u), the wheelset-frame point (R sinθ, y_w, −R cosθ) has the
//! normal ∝ (sinθ, −R'(u), −cosθ); the condition n·x̂ = 0 reads
//! R₀₀ sinθ − R₀₂ cosθ = R₀₁ R'(u), solved in closed form for the branch near θ = 0. The points
//! P(u) form the contact locus (the "contact line" of a yawed wheel, leading on the flange by about
//! R·tanψ·|R'|). In the rail's own frame the gap along the rail's z axis is
//! g(u) = z_rf(P(u)) − z_rail(y_rf(P(u))); where g'(u) = 0 the locus tangent is parallel to the rail
//! profile, so both normals are collinear: every interior local minimum of g is a candidate contact
//! point (tread, gauge corner, flange). g is sampled at points [`SEARCH_STEP_MM`] apart along the
//! wheel profile's arc length (so steep flanks are sampled as finely as the tread) and each sampled
//! minimum refined by a bracketed root search of g'(u). A minimum next to where the rail (or wheel)
//! profile ends is bracketed against that end; if it lies at the end itself, it is not a contact
//! point the profiles resolve and the geometry says so ([`WheelGeometry::at_profile_end`]).
//!
//! # Per contact point
//! Contact angle δ: angle of the rail's outward normal from the track vertical (side frame), positive
//! when the normal force on the wheel points toward the track centre (tread ≈ cant, flange ≈ 60–70°).
//! Rolling radius r = r₀ + z_p(u) (axle to the contact point). Normal gap g_n = g·cos(δ − θ_r).
//! Curvatures of the gap h ≈ A x² + B s² in the contact plane (s lateral):
//! A = cos δ_w / (2 r) with tan δ_w = |z_p'| (the wheel's normal curvature along the rolling
//! direction; the rail is straight), B = −(κ_w + κ_r)/2 with the signed profile curvatures of
//! [`crate::profile::ProfilePoint::curvature`] (a convex rail head has κ_r < 0, a hollow tread κ_w > 0).
//!
//! # Strips
//! [`WheelGeometry::strip_gap`] gives, for lateral positions s along the contact plane of a patch,
//! the undeformed distance normal to that plane between the rail and the wheel locus, and the
//! longitudinal position x of the locus (the contact trace x_d(s)): the input of the non-Hertzian
//! normal models. Each strip solves two 1-D Newton problems (rail and wheel point on the line
//! s = const).

pub mod conicity;
pub mod scan;
mod search;

use crate::profile::Profile;
use crate::roots::{Illinois, illinois};
use std::sync::Arc;

pub use search::{LocusPoint, MAX_PATCHES, PatchGeometry, StripGap, StripWarm, WheelGeometry};

/// Track parameters (mm; `cant` is the tangent of the rail inclination, 0.025 = 1:40).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Track {
    /// Track gauge (mm), between the gauge points of the two rails.
    pub gauge: f64,
    /// Depth below the top of the rail at which the gauge is measured (mm): 16 China, 14 Europe.
    pub gauge_depth: f64,
    /// Rail inclination as a tangent (0.025 = 1:40).
    pub cant: f64,
}

impl Default for Track {
    /// The CRH2 case: 1435 mm measured 16 mm below the top, 1:40.
    fn default() -> Self {
        Track {
            gauge: 1435.0,
            gauge_depth: 16.0,
            cant: 1.0 / 40.0,
        }
    }
}

/// Wheelset parameters (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheelset {
    /// Distance between the back faces of the two wheels (mm).
    pub flange_back: f64,
    /// Nominal rolling radius r₀ (mm), at the wheel profile's origin.
    pub r0: f64,
    /// Lateral distance from the wheel's back face to the profile origin (the nominal rolling
    /// circle), mm: 70 for LMA and S1002.
    pub back_to_origin: f64,
}

impl Default for Wheelset {
    /// The CRH2 case: flange-back spacing 1353 mm, r₀ = 430 mm (860 mm new wheels), 70 mm.
    fn default() -> Self {
        Wheelset {
            flange_back: 1353.0,
            r0: 430.0,
            back_to_origin: 70.0,
        }
    }
}

/// Wheelset pose relative to the track (track frame): lateral shift y (mm, to the left), vertical z
/// (mm, up; 0 = both wheels just touch at y = 0, roll = 0), roll φ about x (rad, left side up), yaw ψ
/// about z (rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// Lateral shift (mm), positive to the left.
    pub y: f64,
    /// Vertical position (mm), positive up.
    pub z: f64,
    /// Roll about x (rad), positive lifts the left wheel.
    pub roll: f64,
    /// Yaw about z (rad).
    pub yaw: f64,
}

/// Displacement of one rail from its nominal place (track frame): lateral y (mm), vertical z (mm),
/// roll about the rail profile origin (rad, about +x).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailDisplacement {
    /// Lateral (mm), positive to the left.
    pub y: f64,
    /// Vertical (mm), positive up.
    pub z: f64,
    /// Roll about +x (rad).
    pub roll: f64,
}

/// Left or right wheel/rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// The wheel at +y.
    Left,
    /// The wheel at −y.
    Right,
}

impl Side {
    /// +1 for left, −1 for right: the factor that maps track-frame lateral quantities into the side
    /// frame.
    #[inline]
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
    /// Both sides, left first.
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];
    /// 0 for left, 1 for right.
    #[inline]
    pub fn index(self) -> usize {
        match self {
            Side::Left => 0,
            Side::Right => 1,
        }
    }
    /// `left` / `right`.
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
}

/// Error in assembling the wheelset on track.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A parameter is outside its valid range.
    #[error("{name} = {value} is invalid: {why}")]
    Parameter {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why it is refused.
        why: &'static str,
    },
    /// The rail profile does not reach down to the gauge measuring depth.
    #[error(
        "rail profile {0}: its gauge face does not reach the gauge measuring depth of {1} mm below the top"
    )]
    NoGaugePoint(String, f64),
    /// The wheels do not come above the rails at the nominal pose.
    #[error(
        "wheel profile {wheel} does not meet rail profile {rail} at the nominal pose (check the gauge, flange-back spacing and profile origins)"
    )]
    NoNominalContact {
        /// Wheel profile name.
        wheel: String,
        /// Rail profile name.
        rail: String,
    },
}

/// One side's profiles and nominal placement, in its side frame.
#[derive(Debug, Clone)]
pub struct SideSetup {
    /// Wheel profile.
    pub wheel: Arc<Profile>,
    /// Rail profile (uncanted).
    pub rail: Arc<Profile>,
    /// Nominal rail profile origin in the side frame (mm).
    pub rail_origin: [f64; 2],
    /// Nominal rail inclination angle (rad), the top tilting toward the track centre.
    pub rail_angle: f64,
    /// Wheel profile coordinates at which the gap is sampled in the contact search.
    pub samples: Vec<f64>,
}

/// Arc-length spacing (mm) of the gap samples of the contact search.
pub const SEARCH_STEP_MM: f64 = 0.5;

/// The wheelset on the track: both sides' profiles and placements and the nominal height H₀.
#[derive(Debug, Clone)]
pub struct Assembly {
    /// Track parameters.
    pub track: Track,
    /// Wheelset parameters.
    pub wheelset: Wheelset,
    /// Left and right side.
    pub sides: [SideSetup; 2],
    /// Height of the axle centre (side frame, mm) at which the wheels just touch at the nominal pose.
    pub h0: f64,
}

impl Assembly {
    /// Place the rails and the wheelset. `right_wheel` / `right_rail` = `None` mirror the left.
    pub fn new(
        track: Track,
        wheelset: Wheelset,
        wheel: Arc<Profile>,
        rail: Arc<Profile>,
        right_wheel: Option<Arc<Profile>>,
        right_rail: Option<Arc<Profile>>,
    ) -> Result<Assembly, GeometryError> {
        let check = |name: &'static str, v: f64, lo: f64, hi: f64, why: &'static str| {
            if v.is_finite() && v >= lo && v <= hi {
                Ok(())
            } else {
                Err(GeometryError::Parameter {
                    name,
                    value: v,
                    why,
                })
            }
        };
        check(
            "gauge",
            track.gauge,
            500.0,
            2500.0,
            "must lie in 500…2500 mm",
        )?;
        check(
            "gauge_depth",
            track.gauge_depth,
            0.0,
            40.0,
            "must lie in 0…40 mm",
        )?;
        check(
            "cant",
            track.cant,
            -0.2,
            0.2,
            "must lie in −0.2…0.2 (a tangent)",
        )?;
        check(
            "flange_back",
            wheelset.flange_back,
            400.0,
            2400.0,
            "must lie in 400…2400 mm",
        )?;
        check("r0", wheelset.r0, 100.0, 1000.0, "must lie in 100…1000 mm")?;
        check(
            "back_to_origin",
            wheelset.back_to_origin,
            0.0,
            200.0,
            "must lie in 0…200 mm",
        )?;
        if wheelset.flange_back + 2.0 * wheelset.back_to_origin >= track.gauge + 200.0
            || wheelset.flange_back >= track.gauge
        {
            return Err(GeometryError::Parameter {
                name: "flange_back",
                value: wheelset.flange_back,
                why: "the wheels do not fit between the rails",
            });
        }
        let rw = right_wheel.unwrap_or_else(|| wheel.clone());
        let rr = right_rail.unwrap_or_else(|| rail.clone());
        let left = place_rail(&track, wheel, rail)?;
        let right = place_rail(&track, rw, rr)?;
        let mut asm = Assembly {
            track,
            wheelset,
            sides: [left, right],
            h0: 0.0,
        };
        asm.h0 = asm.nominal_height()?;
        Ok(asm)
    }

    /// The side's setup.
    pub fn side(&self, side: Side) -> &SideSetup {
        &self.sides[side.index()]
    }

    fn nominal_height(&self) -> Result<f64, GeometryError> {
        // Put the axle at H = r0 (wheels well above the rails since rails top at z = 0 and the
        // tread at z_p ≈ 0 is then at height 0 ± profile heights), measure both gaps, and lift/lower.
        let mut best = f64::NEG_INFINITY;
        for side in Side::BOTH {
            let s = self.side(side);
            let mut g = WheelGeometry::new();
            let h = self.wheelset.r0 + 50.0;
            search::evaluate(
                self,
                side,
                &Pose::default(),
                &RailDisplacement::default(),
                h,
                &mut g,
                false,
            );
            let gmin = g.min_vertical_gap();
            match gmin {
                Some(gv) => best = best.max(h - gv),
                None => {
                    return Err(GeometryError::NoNominalContact {
                        wheel: s.wheel.name().to_string(),
                        rail: s.rail.name().to_string(),
                    });
                }
            }
        }
        Ok(best)
    }

    /// Contact geometry of one wheel at `pose` with its rail displaced by `rail` (both track frame),
    /// written into `out` (no allocation once `out` has been used).
    pub fn wheel_geometry(
        &self,
        side: Side,
        pose: &Pose,
        rail: &RailDisplacement,
        out: &mut WheelGeometry,
    ) {
        search::evaluate(self, side, pose, rail, self.h0 + pose.z, out, false);
    }

    /// [`Self::wheel_geometry`], keeping the contact search's samples for
    /// [`Self::wheel_geometry_near`].
    pub fn wheel_geometry_traced(
        &self,
        side: Side,
        pose: &Pose,
        rail: &RailDisplacement,
        out: &mut WheelGeometry,
    ) {
        search::evaluate(self, side, pose, rail, self.h0 + pose.z, out, true);
    }

    /// [`Self::wheel_geometry`] for a pose that differs from the one of `out`'s last search only
    /// in z and roll, by little (a load solve's next pose): the same geometry, bit for bit, from
    /// the samples of the contact search whose order could have changed (see
    /// `search::refine_near`), or the whole search where that is not assured.
    pub fn wheel_geometry_near(
        &self,
        side: Side,
        pose: &Pose,
        rail: &RailDisplacement,
        out: &mut WheelGeometry,
    ) {
        if !search::refine_near(self, side, pose, rail, self.h0 + pose.z, out) {
            search::evaluate(self, side, pose, rail, self.h0 + pose.z, out, true);
        }
    }

    /// Both wheels' geometry for a pose with rigid rails.
    pub fn geometry(&self, pose: &Pose, out: &mut [WheelGeometry; 2]) {
        for side in Side::BOTH {
            self.wheel_geometry(
                side,
                pose,
                &RailDisplacement::default(),
                &mut out[side.index()],
            );
        }
    }

    /// Solve the rigid wheelset's z and roll so that both wheels just touch their rails (the
    /// smallest vertical gap of each wheel is zero) at the given lateral shift and yaw. Returns the
    /// pose and leaves its geometry in `out`; `None` if no such pose exists (a wheel beyond its rail).
    ///
    /// Newton on (z, roll) with the contacts' lateral arms as the Jacobian; where the contact
    /// point jumps (two-point contact) that can cycle, and a bracketed search on the roll takes over:
    /// for each roll, z is set so that the left wheel touches, and the right wheel's gap, which
    /// falls monotonically with the roll, is driven to zero (Illinois false position).
    pub fn touching_pose(&self, y: f64, yaw: f64, out: &mut [WheelGeometry; 2]) -> Option<Pose> {
        // start lifted clear of the rails: the minima of the vertical gap do not move under a
        // vertical translation, while a wheelset placed at z = 0 far off-centre pushes its flange
        // into the rail
        let mut pose = Pose {
            y,
            z: 1.0 + 0.25 * y.abs(),
            roll: 0.0,
            yaw,
        };
        let tol = 1e-10;
        for _ in 0..12 {
            self.geometry(&pose, out);
            let (gl, gr) = (out[0].min_vertical_gap()?, out[1].min_vertical_gap()?);
            if gl.abs() < tol && gr.abs() < tol {
                return Some(pose);
            }
            let (al, ar) = (out[0].lowest_arm(), out[1].lowest_arm());
            // g_L ≈ g + dz + dφ·a_L, g_R ≈ g + dz − dφ·a_R
            let dphi = (gr - gl) / (al + ar);
            pose.z += -gl - dphi * al;
            pose.roll += dphi;
        }
        // Bracketed search on the roll.
        let right_gap =
            |roll: f64, z_guess: &mut f64, out: &mut [WheelGeometry; 2]| -> Option<f64> {
                let mut p = Pose {
                    y,
                    z: *z_guess,
                    roll,
                    yaw,
                };
                for _ in 0..4 {
                    self.wheel_geometry(Side::Left, &p, &RailDisplacement::default(), &mut out[0]);
                    let gl = out[0].min_vertical_gap()?;
                    p.z -= gl;
                    if gl.abs() < tol {
                        break;
                    }
                }
                *z_guess = p.z;
                self.geometry(&p, out);
                out[1].min_vertical_gap()
            };
        let mut z = pose.z;
        let (mut a, mut b) = (pose.roll - 1e-3, pose.roll + 1e-3);
        let mut fa = right_gap(a, &mut z, out)?;
        let mut fb = right_gap(b, &mut z, out)?;
        let mut grow = 0;
        while fa * fb > 0.0 {
            grow += 1;
            if grow > 30 {
                return None;
            }
            let w = b - a;
            if fa > 0.0 {
                // right wheel still above: more roll lowers it
                a = b;
                fa = fb;
                b += 2.0 * w;
                fb = right_gap(b, &mut z, out)?;
            } else {
                b = a;
                fb = fa;
                a -= 2.0 * w;
                fa = right_gap(a, &mut z, out)?;
            }
        }
        let closed = illinois(
            (a, fa),
            (b, fb),
            200,
            |m| right_gap(m, &mut z, out),
            |_, fm, a, b| fm.abs() < tol || (b - a).abs() < 1e-13,
        )?;
        let m = match closed {
            Illinois::Converged { x, .. } => x,
            Illinois::Exhausted { a, b, .. } => {
                // a jump in the gap function: the two-point pose is the limit of the bracket
                let m = 0.5 * (a + b);
                right_gap(m, &mut z, out)?;
                m
            }
        };
        Some(Pose { y, z, roll: m, yaw })
    }
}

/// Place one rail in its side frame: cant, highest point at z = 0, gauge point at gauge/2.
fn place_rail(
    track: &Track,
    wheel: Arc<Profile>,
    rail: Arc<Profile>,
) -> Result<SideSetup, GeometryError> {
    let th = track.cant.atan();
    let (st, ct) = th.sin_cos();
    // The rail curve, canted about its origin, sampled finely along its whole parametric length.
    let pts = rail.sample(0.05);
    let canted: Vec<[f64; 2]> = pts
        .iter()
        .map(|p| [p[0] * ct - p[1] * st, p[0] * st + p[1] * ct])
        .collect();
    let ztop = canted
        .iter()
        .map(|p| p[1])
        .fold(f64::NEG_INFINITY, f64::max);
    let zg = ztop - track.gauge_depth;
    // Gauge point: the smallest y where the curve crosses z = zg (the gauge face), linear
    // interpolation between the fine samples (5e-2 mm apart, error ≪ 1e-3 mm).
    let mut ygauge = f64::INFINITY;
    for w in canted.windows(2) {
        let (a, b) = (w[0], w[1]);
        if (a[1] - zg) * (b[1] - zg) <= 0.0 && a[1] != b[1] {
            let t = (zg - a[1]) / (b[1] - a[1]);
            ygauge = ygauge.min(a[0] + t * (b[0] - a[0]));
        }
    }
    if !ygauge.is_finite() {
        return Err(GeometryError::NoGaugePoint(
            rail.name().to_string(),
            track.gauge_depth,
        ));
    }
    let origin = [0.5 * track.gauge - ygauge, -ztop];
    let samples = search_samples(&wheel, SEARCH_STEP_MM);
    Ok(SideSetup {
        wheel,
        rail,
        rail_origin: origin,
        rail_angle: th,
        samples,
    })
}

/// Wheel coordinates `step` mm apart along the wheel profile's arc length, over its table range.
fn search_samples(wheel: &Profile, step: f64) -> Vec<f64> {
    let (w0, w1) = wheel.y_range();
    let mut u = w0;
    let mut v = vec![u];
    while u < w1 {
        let e = wheel.eval(u);
        u += step / (1.0 + e.dz * e.dz).sqrt();
        v.push(u.min(w1));
    }
    v
}
