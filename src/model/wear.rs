//! Pipeline step 5: the wear depth per revolution of every patch's strips on the wheels' wear
//! grids, and the rigid-slip trace.

use super::WheelsetModel;
use super::result::STATUS_WEAR_OFF_GRID;
use super::settings::Inputs;
use crate::profile::Profile;
use crate::tangential::creepage::regularised_speed;
use crate::wear::{ProfileWearGrid, strip_depth_per_revolution};

impl WheelsetModel {
    /// Put the wear grids on reference profiles (left, right) instead of the assembly's wheels:
    /// after a profile update the model is rebuilt on the worn profiles while the grid stays on the
    /// unworn ones (a strip deposits at the reference's arc position of its wheel point's lateral
    /// coordinate).
    pub fn set_wear_reference(&mut self, reference: [std::sync::Arc<Profile>; 2]) {
        let spec = self.settings.wear_grid;
        let r0 = self.asm.wheelset.r0;
        for (i, w) in reference.into_iter().enumerate() {
            self.wear_grid[i] = ProfileWearGrid::new(w, spec.y_from, spec.y_to, spec.n, r0);
        }
    }

    /// The fixed wear grid along wheel `side`'s profile (0 left, 1 right).
    pub fn wear_grid(&self, side: usize) -> &ProfileWearGrid {
        &self.wear_grid[side]
    }

    /// Wear depth per wheel revolution (mm, normal to the profile) on wheel `side`'s wear grid,
    /// from the last solve (see [`crate::wear`]).
    pub fn wear_per_revolution(&self, side: usize) -> &[f64] {
        &self.wear_rev[side]
    }

    /// Depth per revolution of every patch's strips, mapped onto the wear grids. A strip lies on
    /// the wheel profile where its lateral position in the contact plane says: for a Hertz patch at
    /// arc position s_c + y from the initial contact point (the plane is tangent there), for a
    /// KP/RNHM patch at the wheel point the lateral scan found on that strip.
    pub(super) fn wear_all(&mut self, inp: &Inputs) {
        let speed = regularised_speed(inp.kin.speed);
        let hertz = !self.settings.normal_model().lateral_scan;
        for i in 0..2 {
            let grid_ref = self.wear_grid[i].reference().clone();
            let rev = &mut self.wear_rev[i];
            let trace = &mut self.trace_slip[i];
            rev.iter_mut().for_each(|d| *d = 0.0);
            trace.iter_mut().for_each(|d| *d = 0.0);
            for n in 0..self.result.wheels[i].n {
                let k = self.slots[i][n];
                let p = &mut self.result.wheels[i].patches[n];
                let (grid, fs) = (&self.grids[i][k], &self.fs[i][k]);
                let ns = grid.n_strips().min(self.wear_strip.len());
                let strips = &mut self.wear_strip[..ns];
                if self.settings.wear_enabled {
                    let blend = (fs.blend > 0.0).then_some(&self.fs_blend[i][k]);
                    strip_depth_per_revolution(grid, fs, blend, speed, &self.settings.wear, strips);
                } else {
                    strips.iter_mut().for_each(|d| *d = 0.0);
                }
                let s_c = grid_ref.s_at(p.geo.y_wheel);
                let scan = &self.scans[i][k];
                let (mut s_lo, mut s_hi) = (f64::INFINITY, f64::NEG_INFINITY);
                let pts = &mut self.trace_pts;
                pts.clear();
                let mut last_edge: Option<(f64, f64)> = None;
                for (st, &d) in grid.strips()[..ns].iter().zip(strips.iter()) {
                    if st.n == 0 {
                        continue;
                    }
                    let (sw, w) = if hertz || !scan.is_valid() {
                        (s_c + st.y, st.dy)
                    } else {
                        // a strip's lower edge is usually its neighbour's upper one
                        let (lo, hi) = (st.y - 0.5 * st.dy, st.y + 0.5 * st.dy);
                        let a = match last_edge {
                            Some((y, s)) if y.to_bits() == lo.to_bits() => s,
                            _ => grid_ref.s_at(scan.y_wheel_at(lo)),
                        };
                        let b = grid_ref.s_at(scan.y_wheel_at(hi));
                        last_edge = Some((hi, b));
                        (0.5 * (a + b), (b - a).abs())
                    };
                    s_lo = s_lo.min(sw - 0.5 * w);
                    s_hi = s_hi.max(sw + 0.5 * w);
                    if pts.len() < pts.capacity() {
                        pts.push([sw, st.y, st.wx_extra, w, d]);
                    }
                }
                // Deposit each strip's depth with a linear variation across it (slopes from its
                // neighbours, minmod-limited and kept ≥ 0 at its edges; its mean stays its depth):
                // the worn profile is then second-order in the strip width, not a staircase.
                for j in 0..pts.len() {
                    let [sw, _, _, w, d] = pts[j];
                    if d.is_nan() || d <= 0.0 {
                        continue;
                    }
                    let diff = |a: usize, b: usize| {
                        let ds = pts[b][0] - pts[a][0];
                        if ds.abs() > 1e-12 {
                            (pts[b][4] - pts[a][4]) / ds
                        } else {
                            0.0
                        }
                    };
                    let left = if j > 0 { Some(diff(j - 1, j)) } else { None };
                    let right = if j + 1 < pts.len() {
                        Some(diff(j, j + 1))
                    } else {
                        None
                    };
                    let slope = match (left, right) {
                        (Some(l), Some(r)) if l * r > 0.0 => {
                            if l.abs() < r.abs() {
                                l
                            } else {
                                r
                            }
                        }
                        (Some(_), Some(_)) => 0.0,
                        (Some(o), None) | (None, Some(o)) => o,
                        (None, None) => 0.0,
                    };
                    let slope = if w > 0.0 {
                        slope.clamp(-2.0 * d / w, 2.0 * d / w)
                    } else {
                        0.0
                    };
                    let lost = self.wear_grid[i].deposit_linear(sw, w, d, slope, rev);
                    if lost > 1e-6 * d * w {
                        self.result.status |= STATUS_WEAR_OFF_GRID;
                    }
                }
                // The longitudinal rigid slip on the contact trace at each grid point inside the
                // patch: the plane part ξ − (y − y_c)φ at the point's own lateral position y, plus
                // the curved surface's ω cos δ Δz / V interpolated between the strip centres.
                let g = &self.wear_grid[i];
                if pts.len() >= 2 && s_lo <= s_hi {
                    let i_lo = (((s_lo - g.arc(0)) / g.spacing()).ceil().max(0.0)) as usize;
                    let i_hi = ((s_hi - g.arc(0)) / g.spacing()).floor();
                    let mut j = 0;
                    if i_hi >= 0.0 {
                        for gi in i_lo..=(i_hi as usize).min(g.len() - 1) {
                            let a = g.arc(gi);
                            while j + 2 < pts.len() && pts[j + 1][0] < a {
                                j += 1;
                            }
                            let (p0, p1) = (pts[j], pts[j + 1]);
                            let da = p1[0] - p0[0];
                            let t = if da.abs() > 1e-12 {
                                (a - p0[0]) / da
                            } else {
                                0.0
                            };
                            let y = p0[1] + t * (p1[1] - p0[1]);
                            let extra = p0[2] + t.clamp(0.0, 1.0) * (p1[2] - p0[2]);
                            trace[gi] = p.creep.xi + extra - (y - grid.y_c) * p.creep.phi;
                        }
                    }
                }
                p.y_wheel_range = if s_lo <= s_hi {
                    [grid_ref.point_at(s_lo)[0], grid_ref.point_at(s_hi)[0]]
                } else {
                    [p.geo.y_wheel; 2]
                };
            }
        }
    }

    /// Longitudinal rigid slip (—) on the contact trace of the last solve, on wheel `side`'s wear
    /// grid: at each grid point inside a patch, the plane part ξ − (y − y_c) φ at the point's own
    /// lateral position in the contact plane, plus (curved rigid slip) the strips' ω cos δ Δz / V
    /// interpolated between the strip centres (seed Eq. 4–5); 0 outside the patches.
    pub fn rigid_slip_trace(&self, side: usize) -> &[f64] {
        &self.trace_slip[side]
    }
}
