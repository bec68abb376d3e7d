//! Accumulated wear over time and the profile update: the core's depth per wheel revolution
//! summed over steps, the quantities derived from the accumulated depth, and the policy that
//! decides when the worn wheels replace the unworn ones. The FMU (`fmi::instance`) and the C API
//! (`wrw_model_wear_*`) both run on it.
//!
//! # Increment
//! Every evaluation leaves the depth per wheel revolution δ_rev(i) (mm, normal to the profile) on
//! each wheel's wear grid ([`crate::model::WheelsetModel::wear_per_revolution`]) and the ω it was
//! solved with. A step of length h turns the wheel |ω|·h/2π times (V·h/(2πr) at pure rolling on
//! radius r), so it adds δ_rev(i)·|ω|·h/2π·scale at each grid point (`scale` is the FMU's
//! `wearScale`: a distance multiplier for accelerated studies).
//!
//! # Profile update
//! Built always from the unworn profiles and the total depth (so that repeated updates do not
//! compound the smoothing): [`crate::wear::update::worn_profile`] smooths the depth with a
//! Gaussian of σ = `smoothing` and moves the grid points inward along the normal; the contact
//! model is then rebuilt on the worn wheels (same rails), the wear grid staying on the unworn
//! ones. [`ProfileUpdate`] says when: never, every `distance` rolled, or when the depth added
//! since the last update reaches `depth` somewhere.
//!
//! # State
//! [`WearState`] is what a continuation needs (the FMU state saves it): the accumulated depth,
//! the depth per revolution and ω of the last evaluation (a step after a restored state uses them
//! without evaluating again), the distance rolled, and at the last profile update the distance and
//! the depth (from which the worn profiles are rebuilt) and the number of updates.
#![deny(unsafe_code)]

use std::f64::consts::TAU;
use std::sync::Arc;

use super::ProfileWearGrid;
use super::update::worn_profile;
use crate::profile::Profile;

/// When the accumulated wear is applied to the wheel profiles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ProfileUpdate {
    /// Never: the contact stays on the unworn profiles.
    #[default]
    None,
    /// After every `distance` rolled.
    Distance,
    /// When the depth added since the last update reaches `depth` somewhere.
    Depth,
}

/// The accumulated wear of an instance (core units: mm, m, rad/s): part of its FMU state.
#[derive(Debug, PartialEq)]
pub struct WearState {
    /// Depth (mm) accumulated since the start at each grid point, left and right wheel.
    pub depth: [Vec<f64>; 2],
    /// Depth per wheel revolution (mm) of the last evaluation.
    pub rate: [Vec<f64>; 2],
    /// The ω (rad/s) of the last evaluation.
    pub omega: f64,
    /// Distance rolled since the start (m): the sum of |speed|·h.
    pub rolled: f64,
    /// `rolled` at the last profile update (0 before the first).
    pub rolled_at_update: f64,
    /// `depth` at the last profile update (zero before the first): the worn profiles are made from it.
    pub depth_at_update: [Vec<f64>; 2],
    /// Number of profile updates.
    pub updates: u32,
    /// Per wheel: the index range [a, b) of the grid points with a nonzero `rate` (the contact
    /// band of the last evaluation; a == b if none): a step changes the depth only there.
    pub rate_band: [(usize, usize); 2],
    /// Per wheel: the index range of the points with a nonzero `depth` (the worn band).
    pub depth_band: [(usize, usize); 2],
    /// The largest `rate` of each wheel (derived, like the bands).
    pub rate_max: [f64; 2],
    /// The largest `depth` of either wheel (derived, like the bands).
    pub depth_max: f64,
}

/// Field by field, so that `clone_from` reuses the target's buffers (a saved FMU state
/// overwritten in place allocates nothing).
impl Clone for WearState {
    fn clone(&self) -> Self {
        WearState {
            depth: self.depth.clone(),
            rate: self.rate.clone(),
            omega: self.omega,
            rolled: self.rolled,
            rolled_at_update: self.rolled_at_update,
            depth_at_update: self.depth_at_update.clone(),
            updates: self.updates,
            rate_band: self.rate_band,
            depth_band: self.depth_band,
            rate_max: self.rate_max,
            depth_max: self.depth_max,
        }
    }

    fn clone_from(&mut self, o: &Self) {
        // every field named: a new one is a compile error here until it is copied
        let WearState {
            depth,
            rate,
            omega,
            rolled,
            rolled_at_update,
            depth_at_update,
            updates,
            rate_band,
            depth_band,
            rate_max,
            depth_max,
        } = self;
        for s in 0..2 {
            depth[s].clone_from(&o.depth[s]);
            rate[s].clone_from(&o.rate[s]);
            depth_at_update[s].clone_from(&o.depth_at_update[s]);
        }
        *omega = o.omega;
        *rolled = o.rolled;
        *rolled_at_update = o.rolled_at_update;
        *updates = o.updates;
        *rate_band = o.rate_band;
        *depth_band = o.depth_band;
        *rate_max = o.rate_max;
        *depth_max = o.depth_max;
    }
}

/// The largest value of `v` (0 if empty or all below).
fn largest(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, &x| m.max(x))
}

/// The index range [a, b) of the nonzero values of `v` (a == b = 0 if none).
fn band(v: &[f64]) -> (usize, usize) {
    let mut a = 0;
    while a < v.len() && v[a] == 0.0 {
        a += 1;
    }
    if a == v.len() {
        return (0, 0);
    }
    let mut b = v.len();
    while v[b - 1] == 0.0 {
        b -= 1;
    }
    (a, b)
}

/// The union of two index ranges (an empty one adds nothing).
fn union(x: (usize, usize), y: (usize, usize)) -> (usize, usize) {
    match (x.0 < x.1, y.0 < y.1) {
        (false, _) => y,
        (_, false) => x,
        _ => (x.0.min(y.0), x.1.max(y.1)),
    }
}

impl WearState {
    /// No wear yet, on grids of `n` points.
    pub fn new(n: usize) -> Self {
        let z = || [vec![0.0; n], vec![0.0; n]];
        WearState {
            depth: z(),
            rate: z(),
            omega: 0.0,
            rolled: 0.0,
            rolled_at_update: 0.0,
            depth_at_update: z(),
            updates: 0,
            rate_band: [(0, 0); 2],
            depth_band: [(0, 0); 2],
            rate_max: [0.0; 2],
            depth_max: 0.0,
        }
    }

    /// The bands from the rate and the depth (after reading them from a serialised state).
    pub fn rebuild_bands(&mut self) {
        self.rate_band = [band(&self.rate[0]), band(&self.rate[1])];
        self.depth_band = [band(&self.depth[0]), band(&self.depth[1])];
        self.rate_max = [largest(&self.rate[0]), largest(&self.rate[1])];
        self.depth_max = largest(&self.depth[0]).max(largest(&self.depth[1]));
    }

    /// Back to no wear (keeps the buffers).
    pub fn clear(&mut self) {
        for v in self
            .depth
            .iter_mut()
            .chain(self.rate.iter_mut())
            .chain(self.depth_at_update.iter_mut())
        {
            v.iter_mut().for_each(|x| *x = 0.0);
        }
        self.omega = 0.0;
        self.rolled = 0.0;
        self.rolled_at_update = 0.0;
        self.updates = 0;
        self.rate_band = [(0, 0); 2];
        self.depth_band = [(0, 0); 2];
        self.rate_max = [0.0; 2];
        self.depth_max = 0.0;
    }

    /// Whether the contact of `other` runs on the same wheel profiles: the same number of updates
    /// and, bit for bit, the same depth at the last one.
    pub fn same_profiles(&self, other: &WearState) -> bool {
        let bits = |a: &[Vec<f64>; 2], b: &[Vec<f64>; 2]| {
            a.iter().zip(b).all(|(x, y)| {
                x.len() == y.len() && x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits())
            })
        };
        self.updates == other.updates
            && (self.updates == 0 || bits(&self.depth_at_update, &other.depth_at_update))
    }

    /// After an evaluation: each wheel's depth per revolution (mm) and the ω it was solved with.
    pub fn set_rate(&mut self, rate: [&[f64]; 2], omega: f64) {
        for (s, src) in rate.into_iter().enumerate() {
            self.rate[s].copy_from_slice(src);
            self.rate_band[s] = band(src);
            let (a, b) = self.rate_band[s];
            self.rate_max[s] = largest(&src[a..b]);
        }
        self.omega = omega;
    }

    /// The revolutions (× the wear scale) a step of `h` s turns: what [`Self::step`] multiplies the
    /// depth per revolution with.
    pub fn factor(&self, h: f64, scale: f64) -> f64 {
        self.omega.abs() * h / TAU * scale
    }

    /// The largest accumulated depth and the largest increment (mm) a step of factor `f`
    /// ([`Self::factor`]) would leave, without taking it: an upper bound (from the cached maxima,
    /// no loop) while that bound is at most `limit`, else the exact values.
    pub fn largest_after(&self, f: f64, limit: f64) -> (f64, f64) {
        let inc = self.rate_max[0].max(self.rate_max[1]) * f;
        let bound = self.depth_max + inc;
        if bound <= limit && inc <= limit {
            return (bound, inc);
        }
        let (mut depth, mut inc) = (self.depth_max, 0.0f64);
        for s in 0..2 {
            let (a, b) = self.rate_band[s];
            for (di, ri) in self.depth[s][a..b].iter().zip(&self.rate[s][a..b]) {
                depth = depth.max(di + ri * f);
                inc = inc.max(ri * f);
            }
        }
        (depth, inc)
    }

    /// One communication step of `h` s at `speed` m/s: adds `rate · f` to the depth, f =
    /// |ω|·h/2π · `scale` (the revolutions turned, scaled), and returns f: the increment of grid
    /// point i of wheel s is `rate[s][i] * f`, nonzero only in `rate_band[s]` (outside it the depth
    /// is left as it is, which is what adding 0 would give). Allocates nothing.
    pub fn step(&mut self, h: f64, speed: f64, scale: f64) -> f64 {
        let f = self.factor(h, scale);
        if f != 0.0 {
            for s in 0..2 {
                let (a, b) = self.rate_band[s];
                let mut m = self.depth_max;
                for (di, ri) in self.depth[s][a..b].iter_mut().zip(&self.rate[s][a..b]) {
                    *di += ri * f;
                    m = m.max(*di);
                }
                self.depth_max = m;
                self.depth_band[s] = union(self.depth_band[s], (a, b));
            }
        }
        self.rolled += speed.abs() * h;
        f
    }

    /// The largest depth (mm) added at any grid point of either wheel since the last update.
    pub fn added_since_update(&self) -> f64 {
        let mut m = 0.0f64;
        for (d, d0) in self.depth.iter().zip(&self.depth_at_update) {
            for (a, b) in d.iter().zip(d0) {
                m = m.max(a - b);
            }
        }
        m
    }

    /// Whether a profile update is due after a step: `distance` (m rolled since the last update)
    /// or `depth` (m added since the last update) reached, by the policy.
    pub fn update_due(&self, policy: ProfileUpdate, distance: f64, depth: f64) -> bool {
        match policy {
            ProfileUpdate::None => false,
            ProfileUpdate::Distance => self.rolled - self.rolled_at_update >= distance,
            ProfileUpdate::Depth => self.added_since_update() * 1e-3 >= depth,
        }
    }

    /// Record a profile update applied now.
    pub fn mark_update(&mut self) {
        for (a, d) in self.depth_at_update.iter_mut().zip(&self.depth) {
            a.copy_from_slice(d);
        }
        self.rolled_at_update = self.rolled;
        self.updates += 1;
    }
}

/// The label of profile update `k` made after `rolled` m, in the worn profiles' names.
pub fn update_label(k: u32, rolled: f64) -> String {
    format!("profile update {k} after {rolled} m")
}

/// A wheel's outputs derived from its accumulated depth (SI).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WearSummary {
    /// Largest depth (m).
    pub max_depth: f64,
    /// Worn cross-section ∫ δ ds (m²).
    pub worn_area: f64,
    /// Worn mass of the wheel ρ ∫ δ 2π r ds (kg).
    pub worn_mass: f64,
}

/// The wear grids of the unworn wheels (left, right) and their points' geometry: for the outputs
/// derived from the accumulated depth, and for the profile update. Built from the model's grids.
#[derive(Debug, Clone)]
pub struct WearGeometry {
    /// The model's grids (on the unworn wheels); their depth is a scratch copy of the state's.
    grids: [ProfileWearGrid; 2],
    /// Per wheel and grid point: y_p, z_p (mm) on the unworn profile and the displacement
    /// (dy, dz) per mm of depth, inward along the normal, as [`worn_profile`] moves it.
    points: [Vec<[f64; 4]>; 2],
}

impl WearGeometry {
    /// From the model's grids (left, right; they lie on the unworn wheels).
    pub fn new(grids: [&ProfileWearGrid; 2]) -> Self {
        let grids = [grids[0].clone(), grids[1].clone()];
        let points = std::array::from_fn(|s| {
            let g = &grids[s];
            let wheel = g.reference();
            (0..g.len())
                .map(|i| {
                    let p = wheel.point_at(g.arc(i));
                    let dz = wheel.eval(p[0]).dz;
                    let k = (1.0 + dz * dz).sqrt();
                    [p[0], p[1], dz / k, -1.0 / k]
                })
                .collect()
        });
        WearGeometry { grids, points }
    }

    /// Number of grid points per wheel.
    pub fn len(&self) -> usize {
        self.points[0].len()
    }

    /// Always false (a grid has at least two points).
    pub fn is_empty(&self) -> bool {
        self.points[0].is_empty()
    }

    /// Lateral profile coordinate y_p (mm) of wheel s's grid points.
    pub fn lateral(&self, s: usize) -> &[f64] {
        self.grids[s].lateral()
    }

    /// Grid point i of wheel s (mm) moved inward along the unworn profile's normal by `depth` mm.
    #[inline]
    pub fn worn_point(&self, s: usize, i: usize, depth: f64) -> [f64; 2] {
        let p = &self.points[s][i];
        [p[0] + depth * p[2], p[1] + depth * p[3]]
    }

    /// Largest depth, worn area and mass of wheel s for the depth `depth` (mm) at its grid points,
    /// nonzero only in the index range `band`, and the density (kg/m³): bit for bit the core's
    /// [`ProfileWearGrid::max_depth`], [`ProfileWearGrid::worn_area`] and
    /// [`ProfileWearGrid::worn_mass`] (the same trapezoid in the same order; the zeros outside
    /// the band add exactly nothing), at the cost of the band. Allocates nothing.
    pub fn summary(
        &self,
        s: usize,
        depth: &[f64],
        band: (usize, usize),
        density: f64,
    ) -> WearSummary {
        let g = &self.grids[s];
        let (n, r) = (g.len(), g.radius());
        let (mut max, mut area, mut ring) = (0.0f64, 0.0, 0.0);
        for (i, &d) in depth.iter().enumerate().take(band.1).skip(band.0) {
            let f = if i == 0 || i + 1 == n { 0.5 } else { 1.0 };
            max = max.max(d);
            area += f * d * 1.0;
            ring += f * d * (2.0 * std::f64::consts::PI * r[i]);
        }
        WearSummary {
            max_depth: max * 1e-3,
            worn_area: area * g.spacing() * 1e-6,
            worn_mass: ring * g.spacing() * density * 1e-9,
        }
    }

    /// The worn wheels (left, right): each unworn wheel with `depth` (mm, total since the start at
    /// its grid points) smoothed by `smoothing_mm` removed along the normal. `label` goes into the
    /// profiles' names. The message says which wheel could not be built.
    pub fn worn_wheels(
        &mut self,
        unworn: &[Arc<Profile>; 2],
        depth: &[Vec<f64>; 2],
        smoothing_mm: f64,
        label: &str,
    ) -> Result<[Arc<Profile>; 2], String> {
        let mut out: [Option<Arc<Profile>>; 2] = [None, None];
        for (s, slot) in out.iter_mut().enumerate() {
            let unworn = &unworn[s];
            let g = &mut self.grids[s];
            g.depth_mut().copy_from_slice(&depth[s]);
            let name = format!("{} worn ({label})", unworn.name());
            let p = worn_profile(unworn, g, smoothing_mm, &name).map_err(|e| {
                format!(
                    "the worn {} wheel profile cannot be built: {e}",
                    ["left", "right"][s]
                )
            })?;
            *slot = Some(Arc::new(p));
        }
        match out {
            [Some(l), Some(r)] => Ok([l, r]),
            _ => Err("the worn wheel profiles were not built".to_string()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The band-limited summary is the core's, bit for bit.
    #[test]
    fn the_summary_is_the_core_s() {
        let p = crate::boundary::config::Parameters::default();
        let ev = crate::boundary::config::Evaluator::new(&p, None).unwrap();
        let geo = WearGeometry::new([ev.model().wear_grid(0), ev.model().wear_grid(1)]);
        let n = geo.len();
        for (a, b) in [(0, 0), (0, 3), (40, 90), (150, n), (0, n)] {
            let depth: Vec<f64> = (0..n)
                .map(|i| {
                    if (a..b).contains(&i) {
                        1e-3 * (1.0 + (i as f64 * 0.37).sin())
                    } else {
                        0.0
                    }
                })
                .collect();
            let mut g = ev.model().wear_grid(1).clone();
            g.depth_mut().copy_from_slice(&depth);
            let s = geo.summary(1, &depth, band(&depth), 7800.0);
            assert_eq!(s.max_depth.to_bits(), (g.max_depth() * 1e-3).to_bits());
            assert_eq!(
                s.worn_area.to_bits(),
                (g.worn_area() * 1e-6).to_bits(),
                "{a} {b}"
            );
            assert_eq!(
                s.worn_mass.to_bits(),
                g.worn_mass(7800.0).to_bits(),
                "{a} {b}"
            );
        }
        assert_eq!(band(&[0.0, 1.0, 0.0, 2.0, 0.0]), (1, 4));
        assert_eq!(union((0, 0), (3, 5)), (3, 5));
        assert_eq!(union((1, 2), (3, 5)), (1, 5));
    }

    #[test]
    fn a_step_adds_rate_times_revolutions_and_the_update_criteria() {
        let mut w = WearState::new(3);
        w.set_rate([&[1.0, 2.0, 0.0], &[0.5, 0.0, 0.0]], -4.0 * TAU);
        assert_eq!(w.rate_band, [(0, 2), (0, 1)]);
        let f = w.step(0.5, -10.0, 3.0);
        assert_eq!(w.depth_band, [(0, 2), (0, 1)]);
        assert_eq!(f, 6.0); // |ω| h / 2π · scale = 4 · 0.5 · 3
        assert_eq!(w.depth, [vec![6.0, 12.0, 0.0], vec![3.0, 0.0, 0.0]]);
        assert_eq!(w.rolled, 5.0);
        assert!(w.update_due(ProfileUpdate::Distance, 5.0, 1.0));
        assert!(!w.update_due(ProfileUpdate::Distance, 5.5, 1.0));
        assert!(w.update_due(ProfileUpdate::Depth, 1e9, 0.012));
        assert!(!w.update_due(ProfileUpdate::Depth, 0.0, 0.0121));
        assert!(!w.update_due(ProfileUpdate::None, 0.0, 0.0));
        let before = w.clone();
        w.mark_update();
        assert!(!w.same_profiles(&before));
        assert_eq!(w.added_since_update(), 0.0);
        assert!(!w.update_due(ProfileUpdate::Distance, 1.0, 1.0));
        w.step(0.5, 10.0, 3.0);
        assert_eq!(w.added_since_update(), 12.0);
        let mut v = w.clone();
        v.rate_band = [(0, 0); 2];
        v.depth_band = [(0, 0); 2];
        v.rebuild_bands();
        assert_eq!(v, w);
        w.clear();
        assert_eq!(w, WearState::new(3));
        assert!(w.same_profiles(&WearState::new(3)));
    }
}
