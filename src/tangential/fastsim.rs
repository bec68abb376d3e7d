//! FASTSIM: Kalker's fast algorithm for the simplified theory of rolling contact, on a strip
//! grid that carries elliptic (Hertz) and non-elliptic (Kik–Piotrowski, RNHM) patches alike.
//!
//! References: J.J. Kalker, "A fast algorithm for the simplified theory of rolling contact",
//! Vehicle System Dynamics 11 (1982) 1–13; J.J. Kalker, *Three-dimensional elastic bodies in
//! rolling contact*, Kluwer 1990, Ch. 3 and App. E; F.W. Carter, "On the action of a locomotive
//! driving wheel", Proc. R. Soc. Lond. A 112 (1926) 151–157 (the 2-D check);
//! E.A.H. Vollebregt, S.D. Iwnicki, G. Xie, P. Shackleton, "Assessing the accuracy of different
//! simplified frictional rolling contact algorithms", Vehicle System Dynamics 50 (2012) 1–17 (the
//! 3220-case test table).
//!
//! # Simplified theory
//!
//! The elastic displacement difference is proportional to the local traction, u = L p. With the
//! material flowing through the patch against the rolling direction (rolling toward +x, material
//! enters at the leading edge x_lead(y) and leaves at x_trail(y)), the steady-state slip is
//!
//! ```text
//!   s = w − ∂u/∂x,        w = (ξ + w_x,extra(y) − (y − y_c) φ,   η + (x − x_c) φ)
//! ```
//!
//! with w the rigid slip (the relative velocity of wheel to rail over V, seed Eq. 4; `wx_extra`
//! is a per-strip longitudinal rigid slip, used by the curved-surface rigid slip of a later issue)
//! and s, w, p those of the wheel: p is the traction **of the rail on the wheel**. Adhesion
//! (s = 0) integrates to `p(x) = −(1/L) ∫_x^{x_lead} w dx′`; the Coulomb bound `|p| ≤ μ p_n`
//! holds everywhere and in the slip zone p is on the bound, opposite to s.
//!
//! FASTSIM uses three flexibilities, fitted so that in the linear limit the forces equal Kalker's
//! linear theory on the ellipse (see [`Flexibilities`]):
//!
//! ```text
//!   ∂p_x/∂x = (ξ + w_x,extra)/L1 − (y − y_c) φ / L3,      ∂p_y/∂x = η/L2 + (x − x_c) φ / L3
//! ```
//!
//! (the classic form of Kalker 1982: the spin enters **both** directions through L3; using L1 in
//! the x-term is a known slip, which the spin case of `examples/fastsim` exposes: +2.7 % in Fy).
//!
//! # Discretisation (second order)
//!
//! Each strip j has n_j elements of length dx_j = (x_lead − x_trail)/n_j, width dy_j, area
//! dx_j dy_j; the traction is evaluated at the element centres x_k = x_lead − (k + ½) dx. The march
//! runs from the leading edge (p = 0) to the trailing edge; the step from the previous point to x_k
//! (h = dx/2 for the first element, dx after) integrates the traction gradient at the step's
//! midpoint, which is exact for the linear-in-x rigid slip. The trial ("tangential traction that
//! would be") is
//!
//! ```text
//!   p_trial,k = p_{k−1} − h · ∂p/∂x |_(midpoint),
//! ```
//!
//! and where `|p_trial| > μ p_n,k` the traction is scaled back onto the bound, keeping the
//! direction of p_trial (Kalker's rule). The forces are the midpoint sums `Σ p_k dx dy`: for an
//! adhering strip (p linear in x) this is exact, so the linear limit has no discretisation error
//! in x (the first-order march that takes the traction at each element's downstream end and sums
//! it × dx overshoots by (n+1)/n).
//!
//! # Local slip
//!
//! From u = L p and s = w − ∂u/∂x, discretised over the same step h:
//! `s_k = w′ − L (p_{k−1} − p_k)/h = L (p_k − p_trial,k)/h` (componentwise with L1, L2), where w′
//! is the rigid slip weighted as FASTSIM weights it (spin part × L1/L3 in x, × L2/L3 in y). So s is
//! exactly zero where the element adheres, grows continuously from the onset of slip, points
//! opposite to the traction (when L1 = L2), and tends to w′ at full sliding. Its magnitude is
//! `|s| = L (|p_trial| − μ p_n)/h` for L1 = L2. s is the slip velocity over V (dimensionless).
//! Caveat: at full sliding the spin part of s is that of w′, i.e. off from the true rigid slip by
//! L1/L3 − 1 (about +22 % for a/b = 2, ν = 0.28), a property of the three-flexibility model. The
//! true rigid slip w is stored per element as well.
//!
//! Tγ = Σ |p| |s| dA (N) is the frictional power over V, the input of the Tγ/A wear laws.
//!
//! # Rolling direction
//!
//! [`fastsim`] rolls toward +x (material enters at `x_lead`). For reverse running
//! ([`fastsim_directed`] with [`RollingDirection::Reverse`]) the material enters at `x_trail`
//! and the march runs the other way (s = w + ∂u/∂x); the creepages must then be those divided by
//! |V|, as `tangential::creepage` gives them.
//!
//! # Relation to CONTACT's FASTSIM
//!
//! CONTACT (Vollebregt, `m_solvpt.f90`/`m_sdis.f90`) marches on its rectangular grid with a full
//! step dq = dx from the exterior cell in front of each row (first order: its result for
//! `examples/fastsim` still moves 4 % from 40² to 200² elements), evaluates the spin part of
//! w_y at x + dq/6, and blends L1, L2, L3 toward a single flexibility as the creepage grows. With
//! that discretisation emulated on this grid (and CONTACT's printed flexibilities), this kernel
//! reproduces CONTACT's four printed FASTSIM results to their last digit
//! (`tests/hertz_fastsim.rs`, `fastsim_contact_discretisation_emulated`).
//!
//! # Performance and default grid
//!
//! The grid and the result own their buffers; once they have the capacity for a grid size, filling
//! and solving allocate nothing. Strips are marched two at a time (independent recursions), which
//! hides the latency of the square root and division on the slip path. The default grid
//! ([`DEFAULT_STRIPS`] × [`DEFAULT_ELEMENTS`] = 20 × 20) is the coarsest at which the
//! `examples/fastsim` spin case is within 1 % of its converged value and the 3220-case table
//! statistics are within 0.005 of converged; one solve then costs 1.2 µs (full adhesion) to 3.3 µs
//! (full sliding) on the development machine (2.6 GHz Xeon).

use super::Creepages;
use super::kalker::{CreepCoefficients, creep_coefficients};
pub use super::{ElementState, TangentialResult};
use std::f64::consts::PI;

pub use crate::patch_grid::{DEFAULT_ELEMENTS, DEFAULT_STRIPS, PatchGrid, Strip, TractionBound};

/// Direction in which the contact rolls over the bodies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RollingDirection {
    /// Rolling toward +x: material enters at `x_lead`.
    #[default]
    Forward,
    /// Rolling toward −x (reverse running): material enters at `x_trail`.
    Reverse,
}

impl RollingDirection {
    /// From the sign of the speed: ≥ 0 forward, < 0 reverse.
    pub fn from_sign(direction: f64) -> Self {
        if direction < 0.0 {
            Self::Reverse
        } else {
            Self::Forward
        }
    }
}

/// FASTSIM flexibilities (mm³/N, i.e. mm per MPa).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flexibilities {
    /// Longitudinal L1.
    pub l1: f64,
    /// Lateral L2.
    pub l2: f64,
    /// Spin L3.
    pub l3: f64,
}

impl Flexibilities {
    /// Kalker's flexibilities of the ellipse a × b (mm, a along x) for shear modulus `g_mod` (MPa)
    /// and the creep coefficients `c`:
    /// `L1 = 8a/(3 C11 G)`, `L2 = 8a/(3 C22 G)`, `L3 = π a √(a/b)/(4 C23 G)`.
    pub fn from_coefficients(a: f64, b: f64, g_mod: f64, c: &CreepCoefficients) -> Self {
        Self {
            l1: 8.0 * a / (3.0 * c.c11 * g_mod),
            l2: 8.0 * a / (3.0 * c.c22 * g_mod),
            l3: PI * a * (a / b).sqrt() / (4.0 * c.c23 * g_mod),
        }
    }

    /// Kalker's flexibilities with the coefficients interpolated for a/b and ν.
    pub fn kalker(a: f64, b: f64, g_mod: f64, nu: f64) -> Self {
        Self::from_coefficients(a, b, g_mod, &creep_coefficients(a / b, nu))
    }

    /// The creep-force reduction: `factor` multiplies Kalker's coefficients, i.e. divides every L.
    pub fn with_creep_reduction(self, factor: f64) -> Self {
        Self {
            l1: self.l1 / factor,
            l2: self.l2 / factor,
            l3: self.l3 / factor,
        }
    }
}

/// FASTSIM for rolling toward +x (see the module docs). `mu` is the friction coefficient; the
/// traction bound is μ·p with p the grid's pressure. Allocates only if `out` lacks capacity.
pub fn fastsim(
    grid: &PatchGrid,
    creep: &Creepages,
    flex: &Flexibilities,
    mu: f64,
    out: &mut TangentialResult,
) {
    fastsim_directed(grid, creep, flex, mu, RollingDirection::Forward, out);
}

#[inline]
fn sane_flexibility(l: f64) -> f64 {
    if l.is_nan() || l <= 1e-30 {
        1e-30
    } else if l > 1e30 {
        1e30
    } else {
        l
    }
}

/// FASTSIM with an explicit rolling direction.
pub fn fastsim_directed(
    grid: &PatchGrid,
    creep: &Creepages,
    flex: &Flexibilities,
    mu: f64,
    direction: RollingDirection,
    out: &mut TangentialResult,
) {
    fastsim_spin_about(grid, creep, flex, mu, direction, grid.y_c, out);
}

/// FASTSIM with the spin's longitudinal rigid slip taken about the lateral position `y_ref`
/// instead of the grid's spin reference y_c: the creepage ξ (given at y_c) is moved to `y_ref`
/// (ξ − (y_ref − y_c) φ) and the moment reported about (x_c, y_c) as [`fastsim_directed`]'s. The
/// true rigid slip is the same; what changes is the point about which FASTSIM weights the spin by
/// L1/L3 (with y_ref the strips' centroid, a patch whose contact point O moves in a flat gap keeps
/// its solution: [`super::solve`]).
pub fn fastsim_spin_about(
    grid: &PatchGrid,
    creep: &Creepages,
    flex: &Flexibilities,
    mu: f64,
    direction: RollingDirection,
    y_ref: f64,
    out: &mut TangentialResult,
) {
    let shift = y_ref - grid.y_c;
    let creep = &Creepages::new(creep.xi - shift * creep.phi, creep.eta, creep.phi);
    let y_c = y_ref;
    // Every field of every element is overwritten below, so the buffer is only resized.
    out.elements
        .resize(grid.n_elements(), ElementState::default());
    let mu = if mu > 0.0 && mu.is_finite() { mu } else { 0.0 };
    let (l1, l2, l3) = (
        sane_flexibility(flex.l1),
        sane_flexibility(flex.l2),
        sane_flexibility(flex.l3),
    );
    let common = Common {
        inv1: 1.0 / l1,
        inv3: 1.0 / l3,
        // Lateral traction gradient: eta/L2 + (x − xc) φ/L3 = gy0 + gyx·x.
        gy0: creep.eta / l2 - grid.x_c * creep.phi / l3,
        gyx: creep.phi / l3,
        xi: creep.xi,
        eta: creep.eta,
        phi: creep.phi,
        xc: grid.x_c,
        yc: y_c,
        mu,
        l1,
        l2,
        reverse: direction == RollingDirection::Reverse,
    };

    let mut tot = Totals::default();
    // Strips are marched two at a time: their recursions are independent, and interleaving them
    // hides the latency of the square root and division on the slip path (about 2× faster).
    let strips = grid.strips();
    let mut rest: &mut [ElementState] = &mut out.elements[..];
    let mut j = 0;
    while j < strips.len() {
        let sa = &strips[j];
        let (ea, tail) = std::mem::take(&mut rest).split_at_mut(sa.n);
        rest = tail;
        let pa = &grid.pressure()[sa.range()];
        if j + 1 < strips.len() {
            let sb = &strips[j + 1];
            let (eb, tail) = std::mem::take(&mut rest).split_at_mut(sb.n);
            rest = tail;
            let pb = &grid.pressure()[sb.range()];
            let mut ma = Marcher::new(sa, &common);
            let mut mb = Marcher::new(sb, &common);
            if common.reverse {
                march_pair(
                    ea.iter_mut().zip(pa.iter()).rev(),
                    eb.iter_mut().zip(pb.iter()).rev(),
                    &mut ma,
                    &mut mb,
                    &common,
                );
            } else {
                march_pair(
                    ea.iter_mut().zip(pa.iter()),
                    eb.iter_mut().zip(pb.iter()),
                    &mut ma,
                    &mut mb,
                    &common,
                );
            }
            ma.add_to(&mut tot);
            mb.add_to(&mut tot);
            j += 2;
        } else {
            let mut ma = Marcher::new(sa, &common);
            if common.reverse {
                for (el, &p) in ea.iter_mut().zip(pa.iter()).rev() {
                    ma.step(el, p, &common);
                }
            } else {
                for (el, &p) in ea.iter_mut().zip(pa.iter()) {
                    ma.step(el, p, &common);
                }
            }
            ma.add_to(&mut tot);
            j += 1;
        }
    }
    out.fx = tot.fx;
    out.fy = tot.fy;
    out.mz = tot.mz - shift * tot.fx;
    out.area = tot.area;
    out.adhesion_fraction = if tot.area > 0.0 {
        tot.adh_area / tot.area
    } else {
        1.0
    };
    out.t_gamma = tot.t_gamma;
    out.t_gamma_local = tot.t_gamma;
    out.energy_balance = tot.energy;
    out.frictional_scale = 1.0;
    out.blend = 1.0;
    out.strips.clear();
}

/// Data common to all strips of one solve.
struct Common {
    inv1: f64,
    inv3: f64,
    gy0: f64,
    gyx: f64,
    xi: f64,
    eta: f64,
    phi: f64,
    xc: f64,
    yc: f64,
    mu: f64,
    l1: f64,
    l2: f64,
    reverse: bool,
}

#[derive(Default)]
struct Totals {
    fx: f64,
    fy: f64,
    mz: f64,
    area: f64,
    adh_area: f64,
    t_gamma: f64,
    energy: f64,
}

/// The march along one strip: the traction of the previous point and the running sums.
struct Marcher {
    qx: f64,
    qy: f64,
    x_prev: f64,
    x: f64,
    step: f64,
    h: f64,
    inv_h: f64,
    dx: f64,
    inv_dx: f64,
    gx: f64,
    wx: f64,
    yr: f64,
    da: f64,
    n: usize,
    // sums over the strip
    spx: f64,
    spy: f64,
    sxpy: f64,
    spg: f64,
    swork: f64,
    n_adh: usize,
}

impl Marcher {
    #[inline(always)]
    fn new(s: &Strip, c: &Common) -> Self {
        let dx = s.dx();
        let yr = s.y - c.yc;
        // March from the edge where the material enters, in signed steps between centres.
        let (edge, step) = if c.reverse {
            (s.x_trail, dx)
        } else {
            (s.x_lead, -dx)
        };
        let inv_dx = if dx > 0.0 { 1.0 / dx } else { 0.0 };
        Self {
            qx: 0.0,
            qy: 0.0,
            x_prev: edge,
            x: edge + 0.5 * step,
            step,
            h: 0.5 * dx,
            inv_h: 2.0 * inv_dx,
            dx,
            inv_dx,
            gx: (c.xi + s.wx_extra) * c.inv1 - yr * c.phi * c.inv3,
            wx: c.xi + s.wx_extra - yr * c.phi,
            yr,
            da: dx * s.dy,
            n: s.n,
            spx: 0.0,
            spy: 0.0,
            sxpy: 0.0,
            spg: 0.0,
            swork: 0.0,
            n_adh: 0,
        }
    }

    /// One element: trial traction from the previous point, projection onto the bound.
    #[inline(always)]
    fn step(&mut self, el: &mut ElementState, p: f64, c: &Common) {
        let x = self.x;
        let xm = 0.5 * (x + self.x_prev);
        let tx = self.qx - self.h * self.gx;
        let ty = self.qy - self.h * (c.gy0 + c.gyx * xm);
        let bound = c.mu * p.max(0.0);
        let t2 = tx * tx + ty * ty;
        let (px, py);
        if t2 > bound * bound {
            let scale = bound / t2.sqrt();
            px = tx * scale;
            py = ty * scale;
            // s = L (p − p_trial)/h = −L t (1 − scale)/h
            let f = (1.0 - scale) * self.inv_h;
            let sx = -c.l1 * tx * f;
            let sy = -c.l2 * ty * f;
            el.sx = sx;
            el.sy = sy;
            el.adhesion = false;
            self.spg += bound * (sx * sx + sy * sy).sqrt();
        } else {
            px = tx;
            py = ty;
            el.sx = 0.0;
            el.sy = 0.0;
            el.adhesion = true;
            self.n_adh += 1;
        }
        el.px = px;
        el.py = py;
        el.wx = self.wx;
        el.wy = c.eta + (x - c.xc) * c.phi;
        self.swork += px * el.wx + py * el.wy;
        self.spx += px;
        self.spy += py;
        self.sxpy += (x - c.xc) * py;
        self.qx = px;
        self.qy = py;
        self.x_prev = x;
        self.x = x + self.step;
        self.h = self.dx;
        self.inv_h = self.inv_dx;
    }

    fn add_to(&self, t: &mut Totals) {
        t.fx += self.spx * self.da;
        t.fy += self.spy * self.da;
        t.mz += (self.sxpy - self.yr * self.spx) * self.da;
        t.area += self.n as f64 * self.da;
        t.adh_area += self.n_adh as f64 * self.da;
        t.t_gamma += self.spg * self.da;
        t.energy -= self.swork * self.da;
    }
}

/// Marches two strips side by side (independent recursions, interleaved for latency hiding).
#[inline(always)]
fn march_pair<'a, 'b, I, J>(mut ia: I, mut ib: J, ma: &mut Marcher, mb: &mut Marcher, c: &Common)
where
    I: Iterator<Item = (&'a mut ElementState, &'a f64)>,
    J: Iterator<Item = (&'b mut ElementState, &'b f64)>,
{
    loop {
        match (ia.next(), ib.next()) {
            (Some((ea, &pa)), Some((eb, &pb))) => {
                ma.step(ea, pa, c);
                mb.step(eb, pb, c);
            }
            (Some((ea, &pa)), None) => ma.step(ea, pa, c),
            (None, Some((eb, &pb))) => mb.step(eb, pb, c),
            (None, None) => break,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_limit_is_exact_in_x() {
        // One adhering strip with constant xi: Fx = -xi/L1 * 2 a^2 * dy exactly for any n.
        let mut g = PatchGrid::new();
        for n in [1, 2, 5, 13] {
            g.clear();
            g.push_strip(0.0, 1.0, 2.0, -2.0, n).fill(1000.0);
            let flex = Flexibilities {
                l1: 1e-4,
                l2: 1e-4,
                l3: 1e-4,
            };
            let mut r = TangentialResult::new();
            fastsim(&g, &Creepages::new(1e-7, 0.0, 0.0), &flex, 0.3, &mut r);
            let exact = -1e-7 / 1e-4 * 2.0 * 4.0;
            assert!(
                (r.fx / exact - 1.0).abs() < 1e-12,
                "n {n}: {} vs {exact}",
                r.fx
            );
            assert_eq!(r.adhesion_fraction, 1.0);
        }
    }

    #[test]
    fn reverse_mirrors_forward() {
        // Rolling toward -x with (xi, eta, phi) equals rolling forward in the frame rotated by 180°
        // about n: x -> -x, y -> -y, (xi, eta) -> -(xi, eta), phi -> phi, forces -> -forces.
        let (a, b, n) = (6.0, 4.0, 5e4);
        let flex = Flexibilities::kalker(a, b, 82000.0, 0.28);
        let c = Creepages::new(3e-4, -5e-4, 2e-4);
        let mut g = PatchGrid::new();
        g.fill_ellipse(a, b, n, 16, 16, TractionBound::Parabolic);
        let mut r1 = TangentialResult::new();
        let mut r2 = TangentialResult::new();
        fastsim_directed(&g, &c, &flex, 0.3, RollingDirection::Reverse, &mut r1);
        fastsim(
            &g,
            &Creepages::new(-c.xi, -c.eta, c.phi),
            &flex,
            0.3,
            &mut r2,
        );
        assert!(
            (r1.fx + r2.fx).abs() < 1e-9 * n && (r1.fy + r2.fy).abs() < 1e-9 * n,
            "{r1:?} {r2:?}"
        );
        assert!((r1.mz - r2.mz).abs() < 1e-9 * n * a);
    }
}
