//! The patch grid: the discretised contact patch as lateral strips, each with its own leading and
//! trailing edge, element count, normal pressure per element and extra longitudinal rigid slip —
//! filled by the normal models (Hertz's ellipse, Kik–Piotrowski and RNHM strip by strip,
//! `crate::normal`) and read by the tangential ones (the strip theory and FASTSIM,
//! `crate::tangential`). Its own module so that neither of those imports the other.
//!
//! Coordinates in the patch frame (mm, x along the rolling direction, y lateral), pressures in MPa.

use std::f64::consts::PI;

/// Default number of lateral strips of an elliptic patch.
pub const DEFAULT_STRIPS: usize = 24;
/// Default number of elements per strip.
pub const DEFAULT_ELEMENTS: usize = 20;

/// The normal-pressure shape used as traction bound μ·p on an elliptic patch.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TractionBound {
    /// Classic FASTSIM: p = 2N/(πab) (1 − x²/a² − y²/b²).
    #[default]
    Parabolic,
    /// Hertz: p = 3N/(2πab) √(1 − x²/a² − y²/b²).
    Elliptic,
}

/// One lateral strip of the patch grid.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Strip {
    /// Lateral centre y_j (mm).
    pub y: f64,
    /// Width dy_j (mm).
    pub dy: f64,
    /// Leading edge (the larger x; mm).
    pub x_lead: f64,
    /// Trailing edge (mm), < `x_lead` unless the strip is empty.
    pub x_trail: f64,
    /// Extra longitudinal rigid slip of this strip (—), added to ξ.
    pub wx_extra: f64,
    /// Peak of the strip's semi-elliptic normal pressure p(x) = p_peak √(1 − ((x − x_m)/a)²),
    /// x_m and a the strip's centre and half-length (MPa): what the strip theory
    /// ([`crate::tangential::strip`]) integrates in closed form. 0 when the filler did not give it.
    pub p_peak: f64,
    /// Index of the strip's first element in the flat element arrays.
    pub offset: usize,
    /// Number of elements (0 for an empty strip).
    pub n: usize,
}

impl Strip {
    /// Element length dx_j (mm).
    #[inline]
    pub fn dx(&self) -> f64 {
        if self.n == 0 {
            0.0
        } else {
            (self.x_lead - self.x_trail) / self.n as f64
        }
    }

    /// Centre x of element k (k = 0 at the leading edge; mm).
    #[inline]
    pub fn x(&self, k: usize) -> f64 {
        self.x_lead - (k as f64 + 0.5) * self.dx()
    }

    /// Area of one element (mm²).
    #[inline]
    pub fn element_area(&self) -> f64 {
        self.dx() * self.dy
    }

    /// The strip's range in the flat element arrays.
    #[inline]
    pub fn range(&self) -> std::ops::Range<usize> {
        self.offset..self.offset + self.n
    }
}

/// The discretised contact patch: lateral strips, each with its own leading and trailing edge,
/// element count and normal pressure per element, plus the spin reference point.
///
/// Coordinates are in the patch frame (mm), pressures in MPa. The pressure is the one FASTSIM
/// uses for the traction bound μ·p.
#[derive(Debug, Clone, Default)]
pub struct PatchGrid {
    strips: Vec<Strip>,
    p: Vec<f64>,
    /// Spin reference point x_c (mm) of the rigid slip.
    pub x_c: f64,
    /// Spin reference point y_c (mm).
    pub y_c: f64,
}

impl PatchGrid {
    /// An empty grid.
    pub fn new() -> Self {
        Self::default()
    }

    /// An empty grid with room for `strips` strips and `elements` elements in all.
    pub fn with_capacity(strips: usize, elements: usize) -> Self {
        Self {
            strips: Vec::with_capacity(strips),
            p: Vec::with_capacity(elements),
            x_c: 0.0,
            y_c: 0.0,
        }
    }

    /// Removes all strips (keeps the capacity) and resets the spin reference point to (0, 0).
    pub fn clear(&mut self) {
        self.strips.clear();
        self.p.clear();
        self.x_c = 0.0;
        self.y_c = 0.0;
    }

    /// Appends a strip and returns its pressure slice (zero-filled) to be filled by the caller.
    /// A strip with `x_lead ≤ x_trail`, `dy ≤ 0`, `n = 0` or non-finite data is kept (so strip
    /// indices stay aligned with the caller's) but has no elements.
    pub fn push_strip(
        &mut self,
        y: f64,
        dy: f64,
        x_lead: f64,
        x_trail: f64,
        n: usize,
    ) -> &mut [f64] {
        let ok = x_lead > x_trail
            && dy > 0.0
            && x_lead.is_finite()
            && x_trail.is_finite()
            && dy.is_finite();
        let n = if ok { n } else { 0 };
        let offset = self.p.len();
        self.strips.push(Strip {
            y,
            dy,
            x_lead,
            x_trail,
            wx_extra: 0.0,
            p_peak: 0.0,
            offset,
            n,
        });
        self.p.resize(offset + n, 0.0);
        &mut self.p[offset..]
    }

    /// Fills the grid with the Hertzian ellipse a × b (mm) carrying the normal force `n_force` (N):
    /// `ns` strips of equal width 2b/ns, strip j centred at y_j = −b + (j + ½) dy, reaching
    /// x = ±a √(1 − y_j²/b²), with `nx` elements each, and the pressure `bound` at the element
    /// centres, scaled so that Σ p dA = N exactly (the midpoint sums of the analytic shapes differ
    /// from N by O(n⁻²) for the parabola and O(n^-1.5) for the ellipse). Spin reference point
    /// (0, 0), no extra rigid slip. A non-positive or non-finite a, b, N, or ns = 0, nx = 0, gives
    /// an empty grid.
    pub fn fill_ellipse(
        &mut self,
        a: f64,
        b: f64,
        n_force: f64,
        ns: usize,
        nx: usize,
        bound: TractionBound,
    ) {
        self.clear();
        let ok = a > 0.0
            && b > 0.0
            && n_force > 0.0
            && a.is_finite()
            && b.is_finite()
            && n_force.is_finite();
        if !ok || ns == 0 || nx == 0 {
            return;
        }
        let dy = 2.0 * b / ns as f64;
        let inv_b = 1.0 / b;
        let inv_a = 1.0 / a;
        let nxf = nx as f64;
        match bound {
            TractionBound::Parabolic => {
                // p = p0 (t_j − x²/a²) with t_j = 1 − y_j²/b²; its midpoint sum over a strip is
                // t_j (2n² + 1)/(3n) (exactly), so the pressure is scaled in one pass.
                let mut total = 0.0;
                for j in 0..ns {
                    let yb = (-b + (j as f64 + 0.5) * dy) * inv_b;
                    let t = 1.0 - yb * yb;
                    total +=
                        t * (2.0 * nxf * nxf + 1.0) / (3.0 * nxf) * (2.0 * a * t.sqrt() / nxf) * dy;
                }
                let p0 = n_force / total;
                for j in 0..ns {
                    let y = -b + (j as f64 + 0.5) * dy;
                    let t = 1.0 - (y * inv_b) * (y * inv_b);
                    let aj = a * t.sqrt();
                    let dxa = 2.0 * aj / nxf * inv_a;
                    let x0a = aj * inv_a - 0.5 * dxa;
                    self.push_filled(y, dy, aj, nx, |k| {
                        let xa = x0a - k as f64 * dxa;
                        p0 * (t - xa * xa).max(0.0)
                    });
                }
            }
            TractionBound::Elliptic => {
                let mut total = 0.0;
                for j in 0..ns {
                    let y = -b + (j as f64 + 0.5) * dy;
                    let t = 1.0 - (y * inv_b) * (y * inv_b);
                    let aj = a * t.sqrt();
                    let dxa = 2.0 * aj / nxf * inv_a;
                    let x0a = aj * inv_a - 0.5 * dxa;
                    let ps = self.push_filled(y, dy, aj, nx, |k| {
                        let xa = x0a - k as f64 * dxa;
                        (t - xa * xa).max(0.0).sqrt()
                    });
                    let sum: f64 = ps.iter().sum();
                    total += sum * (dxa * a) * dy;
                }
                let scale = n_force / total;
                self.p.iter_mut().for_each(|p| *p *= scale);
            }
        }
        // the strip theory's pressure is Hertz's whatever the bound: 3N/(2πab) √(1 − y²/b²)
        let pmax = 1.5 * n_force / (PI * a * b);
        for s in self.strips.iter_mut() {
            s.p_peak = pmax * (1.0 - (s.y * inv_b) * (s.y * inv_b)).max(0.0).sqrt();
        }
    }

    /// Appends the symmetric strip [−x_half, x_half] of `n` elements with pressures `f(k)`
    /// (no zero-fill pass); returns the new pressures.
    #[inline]
    fn push_filled(
        &mut self,
        y: f64,
        dy: f64,
        x_half: f64,
        n: usize,
        f: impl FnMut(usize) -> f64,
    ) -> &[f64] {
        let offset = self.p.len();
        self.strips.push(Strip {
            y,
            dy,
            x_lead: x_half,
            x_trail: -x_half,
            wx_extra: 0.0,
            p_peak: 0.0,
            offset,
            n,
        });
        self.p.extend((0..n).map(f));
        &self.p[offset..]
    }

    /// Number of strips.
    pub fn n_strips(&self) -> usize {
        self.strips.len()
    }

    /// Number of elements.
    pub fn n_elements(&self) -> usize {
        self.p.len()
    }

    /// True when the grid has no elements.
    pub fn is_empty(&self) -> bool {
        self.p.is_empty()
    }

    /// The strips.
    pub fn strips(&self) -> &[Strip] {
        &self.strips
    }

    /// Strip j.
    pub fn strip(&self, j: usize) -> Strip {
        self.strips[j]
    }

    /// Sets the extra longitudinal rigid slip of strip j.
    pub fn set_wx_extra(&mut self, j: usize, wx_extra: f64) {
        self.strips[j].wx_extra = wx_extra;
    }

    /// All element pressures (MPa), strip after strip.
    pub fn pressure(&self) -> &[f64] {
        &self.p
    }

    /// All element pressures, mutable.
    pub fn pressure_mut(&mut self) -> &mut [f64] {
        &mut self.p
    }

    /// Multiplies every pressure (elements and the strips' peaks) by `f`.
    pub fn scale_pressure(&mut self, f: f64) {
        self.p.iter_mut().for_each(|p| *p *= f);
        self.strips.iter_mut().for_each(|s| s.p_peak *= f);
    }

    /// Sets the peak of strip j's semi-elliptic pressure (MPa, see [`Strip::p_peak`]).
    pub fn set_strip_peak(&mut self, j: usize, p_peak: f64) {
        self.strips[j].p_peak = p_peak;
    }

    /// Pressures of strip j.
    pub fn strip_pressure(&self, j: usize) -> &[f64] {
        &self.p[self.strips[j].range()]
    }

    /// Pressures of strip j, mutable.
    pub fn strip_pressure_mut(&mut self, j: usize) -> &mut [f64] {
        let r = self.strips[j].range();
        &mut self.p[r]
    }

    /// Σ p dA (N).
    pub fn normal_force(&self) -> f64 {
        self.strips
            .iter()
            .map(|s| self.p[s.range()].iter().sum::<f64>() * s.element_area())
            .sum()
    }

    /// Σ dA (mm²).
    pub fn area(&self) -> f64 {
        self.strips
            .iter()
            .map(|s| s.n as f64 * s.element_area())
            .sum()
    }

    /// Capacities of the internal buffers (strips, elements), for allocation checks.
    pub fn capacities(&self) -> (usize, usize) {
        (self.strips.capacity(), self.p.capacity())
    }
}
