//! Pipeline step 4: each wheel's force and moment on the wheelset (track frame) from its patches.

use super::WheelsetModel;
use super::result::PatchResult;
use crate::geometry::Side;
use crate::vec3::cross;

impl WheelsetModel {
    /// Track-frame forces and moments of every patch and wheel.
    pub(super) fn finish_wheels(&mut self) {
        let pose = self.result.pose;
        for i in 0..2 {
            let s = Side::BOTH[i].sign();
            let c = [0.0, s * pose.y, self.asm.h0 + pose.z + self.wheel_z[i]];
            let w = &mut self.result.wheels[i];
            let mut force = [0.0; 3];
            let mut moment = [0.0; 3];
            for p in w.patches[..w.n].iter_mut() {
                let f = side_force(p);
                let m = patch_moment(p, c);
                // side frame → track frame: vectors (x, s·y, z), pseudo-vectors (s·x, y, s·z)
                p.force = [f[0], s * f[1], f[2]];
                p.pos_track = [p.geo.pos[0], s * p.geo.pos[1], p.geo.pos[2]];
                for k in 0..3 {
                    force[k] += p.force[k];
                }
                moment[0] += s * m[0];
                moment[1] += m[1];
                moment[2] += s * m[2];
            }
            w.force = force;
            w.moment = moment;
        }
    }
}

/// Force of the rail on the wheel at a patch, side frame: T_long x̂ + T_lat ŷ_c + N n̂, with n̂
/// the patch's force-resolution normal (`normal_dir`) and ŷ_c = n̂ × x̂.
#[inline]
pub(super) fn side_force(p: &PatchResult) -> [f64; 3] {
    let n = p.normal_dir;
    let ey = [0.0, n[2], -n[1]];
    [
        p.t_long,
        p.t_lat * ey[1] + p.normal * n[1],
        p.t_lat * ey[2] + p.normal * n[2],
    ]
}

/// Moment (side frame, N·mm) about the point `c` of the rail's forces on the wheel at a patch:
/// the normal force N n̂ acts at the patch's point of application (`centre`: the pressure centre
/// for RNHM, the contact point otherwise), the creep forces T_long x̂ + T_lat ŷ_c and the spin
/// moment M_spin n̂ at the contact point O (`geo.pos`), about which FASTSIM solved them.
#[inline]
pub(super) fn patch_moment(p: &PatchResult, c: [f64; 3]) -> [f64; 3] {
    let n = p.normal_dir;
    let ey = [0.0, n[2], -n[1]];
    let fn_ = [p.normal * n[0], p.normal * n[1], p.normal * n[2]];
    let ft = [p.t_long, p.t_lat * ey[1], p.t_lat * ey[2]];
    let rc = [p.centre[0] - c[0], p.centre[1] - c[1], p.centre[2] - c[2]];
    let o = p.geo.pos;
    let ro = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
    let (mn, mt) = (cross(rc, fn_), cross(ro, ft));
    [
        mn[0] + mt[0] + p.m_spin * n[0],
        mn[1] + mt[1] + p.m_spin * n[1],
        mn[2] + mt[2] + p.m_spin * n[2],
    ]
}
