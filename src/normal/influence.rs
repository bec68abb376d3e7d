//! Normal surface displacement of an elastic half-space under a pressure on the strip grid: the
//! half-space compatibility used by the Kik–Piotrowski model to fix its pressure level.
//!
//! # Boussinesq
//!
//! A pressure p(x, y) on the surface of two equal elastic half-spaces moves their surfaces
//! together, at the point (x₀, y₀), by (Johnson, *Contact Mechanics*, 1985, Eq. 3.20)
//!
//! ```text
//!   u(x₀, y₀) = 1/(π E*) ∫∫ p(x, y) / r dx dy,    r = √((x − x₀)² + (y − y₀)²),
//! ```
//!
//! E* the combined modulus of [`super::Elastic::e_star`]. On the grid the pressure is constant on
//! each element (its value at the element centre) and
//! `∫∫ p/r ≈ Σ_e p_e K_e` with `K_e = ∫∫_e dA / r`:
//!
//! - near the point (element centre closer than [`NEAR_FACTOR`] element sizes) the exact integral
//!   over the rectangle, from the antiderivative of 1/r,
//!   `G(x, y) = x asinh(y/|x|) + y asinh(x/|y|)`, `K_e = G(x₂,y₂) − G(x₁,y₂) − G(x₂,y₁) + G(x₁,y₁)`;
//! - elsewhere the midpoint value with its second-order correction (the mean of a smooth f over a
//!   dx × dy rectangle is f + dx² f_xx/24 + dy² f_yy/24):
//!   `K_e = dA [1/r + (dx² (2X² − Y²) + dy² (2Y² − X²)) / (24 r⁵)]`.
//!
//! The error of K_e is then below 1e-3 of its value everywhere, so the quadrature error is that
//! of the piecewise constant pressure. This is the influence coefficient CONTACT uses for its
//! piecewise constant elements (Vollebregt, `m_inflcf.f90`), restricted to one point.

use crate::patch_grid::PatchGrid;

/// Elements whose centre lies closer than this many element sizes use the exact rectangle
/// integral.
pub const NEAR_FACTOR: f64 = 2.0;

/// The antiderivative G(x, y) of 1/r (see the module docs); odd in x and in y.
#[inline]
fn g_anti(x: f64, y: f64) -> f64 {
    // x asinh(y/|x|) + y asinh(x/|y|) with one square root: asinh(b/a) = ln((b + r)/a) for
    // a, b ≥ 0, r = √(a² + b²), written as ln_1p((b + b²/(r + a))/a) (no cancellation)
    let (ax, ay) = (x.abs(), y.abs());
    let r = (x * x + y * y).sqrt();
    let mut v = 0.0;
    if ax > 0.0 {
        v += ax * ((ay + ay * ay / (r + ax)) / ax).ln_1p();
    }
    if ay > 0.0 {
        v += ay * ((ax + ax * ax / (r + ay)) / ay).ln_1p();
    }
    if (x < 0.0) != (y < 0.0) { -v } else { v }
}

/// ∫∫ dA / r over the rectangle [x1, x2] × [y1, y2] (coordinates relative to the point).
#[inline]
pub fn rectangle_kernel(x1: f64, x2: f64, y1: f64, y2: f64) -> f64 {
    g_anti(x2, y2) - g_anti(x1, y2) - g_anti(x2, y1) + g_anti(x1, y1)
}

/// Σ_e p_e K_e at the point (x0, y0) of the grid's frame (N/mm, i.e. π E* × the displacement):
/// the grid's pressures are used as they are.
pub fn pressure_integral(grid: &PatchGrid, x0: f64, y0: f64) -> f64 {
    let mut total = 0.0;
    for (j, st) in grid.strips().iter().enumerate() {
        if st.n == 0 {
            continue;
        }
        let p = grid.strip_pressure(j);
        let dx = st.dx();
        let dy = st.dy;
        let y = st.y - y0;
        let y2 = y * y;
        let near = NEAR_FACTOR * dx.max(dy);
        let near2 = near * near;
        let da = dx * dy;
        let (cx, cy) = (dx * dx / 24.0, dy * dy / 24.0);
        let mut sum = 0.0;
        if y2 >= near2 {
            // the whole strip is far: midpoint rule with the second-order correction, two
            // elements at a time (two partial sums: the pairs vectorise)
            let far = |k: usize, pk: f64| {
                let x = st.x_lead - (k as f64 + 0.5) * dx - x0;
                let x2 = x * x;
                let r2 = x2 + y2;
                let inv_r = 1.0 / r2.sqrt();
                let inv_r2 = inv_r * inv_r;
                let corr = (cx * (2.0 * x2 - y2) + cy * (2.0 * y2 - x2)) * inv_r2 * inv_r2;
                pk * inv_r * (1.0 + corr)
            };
            let pairs = p.chunks_exact(2);
            let rest = pairs.remainder();
            let mut lanes = [0.0f64; 2];
            for (m, pk) in pairs.enumerate() {
                lanes[0] += far(2 * m, pk[0]);
                lanes[1] += far(2 * m + 1, pk[1]);
            }
            sum = lanes[0] + lanes[1];
            if let [pk] = rest {
                sum += far(p.len() - 1, *pk);
            }
            total += sum * da;
        } else {
            // adjacent near elements share their corners: element k spans the corners k + 1 and
            // k (x decreasing with k), so G at corner k + 1 serves element k + 1 too
            let (ya, yb) = (y - 0.5 * dy, y + 0.5 * dy);
            let corner = |j: usize| st.x_lead - j as f64 * dx - x0;
            let mut shared: Option<(usize, f64, f64)> = None; // (corner, G(x, yb), G(x, ya))
            for (k, &pk) in p.iter().enumerate() {
                let x = st.x(k) - x0;
                let x2 = x * x;
                let r2 = x2 + y2;
                if r2 < near2 {
                    let (g2b, g2a) = match shared {
                        Some((j, gb, ga)) if j == k => (gb, ga),
                        _ => {
                            let c = corner(k);
                            (g_anti(c, yb), g_anti(c, ya))
                        }
                    };
                    let c = corner(k + 1);
                    let (g1b, g1a) = (g_anti(c, yb), g_anti(c, ya));
                    shared = Some((k + 1, g1b, g1a));
                    // = rectangle_kernel(corner(k + 1), corner(k), ya, yb)
                    let kk = g2b - g1b - g2a + g1a;
                    sum += pk * kk / da;
                } else {
                    shared = None;
                    let inv_r = 1.0 / r2.sqrt();
                    let inv_r2 = inv_r * inv_r;
                    let corr = (cx * (2.0 * x2 - y2) + cy * (2.0 * y2 - x2)) * inv_r2 * inv_r2;
                    sum += pk * inv_r * (1.0 + corr);
                }
            }
            total += sum * da;
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn square_kernel_closed_form() {
        // ∫∫ over [−a, a]² of 1/r at the centre = 8 a asinh(1)
        let a = 0.7;
        let k = rectangle_kernel(-a, a, -a, a);
        assert!((k - 8.0 * a * 1f64.asinh()).abs() < 1e-13, "{k}");
        // a corner point: a quarter of the square of side 2a
        let k = rectangle_kernel(0.0, 2.0 * a, 0.0, 2.0 * a);
        assert!((k - 2.0 * 2.0 * a * 1f64.asinh()).abs() < 1e-13, "{k}");
    }

    #[test]
    fn hertz_pressure_gives_hertz_displacement() {
        // Circular Hertz pressure p0 √(1 − r²/a²): u(0) = π a p0 / (2 E*), i.e. the integral is
        // π² a p0 / 2.
        let (a, p0) = (3.0, 1.0);
        for n in [20usize, 40, 80] {
            let mut g = PatchGrid::new();
            let dy = 2.0 * a / n as f64;
            for j in 0..n {
                let y = -a + (j as f64 + 0.5) * dy;
                let half = (a * a - y * y).sqrt();
                let ps = g.push_strip(y, dy, half, -half, n);
                let dx = 2.0 * half / n as f64;
                for (k, p) in ps.iter_mut().enumerate() {
                    let x = half - (k as f64 + 0.5) * dx;
                    *p = p0 * (1.0 - (x * x + y * y) / (a * a)).max(0.0).sqrt();
                }
            }
            let i = pressure_integral(&g, 0.0, 0.0);
            let exact = PI * PI * a * p0 / 2.0;
            println!("n {n}: {i} vs {exact}: {:+.2e}", i / exact - 1.0);
            assert!((i / exact - 1.0).abs() < 2e-2, "{i} vs {exact}");
        }
    }
}
