// SPDX-License-Identifier: GPL-3.0-or-later
// A sheared gas (Config::shear_rate > 0, Lees-Edwards boundaries; see
// docs/shear.md): its stress and its velocity profile.

use crate::error::{check, error, len_i64, size_of_u32, Result, Status};
use crate::sim::Sim;
use crate::sys;

/// The stress of a sheared gas (`gg_shear_stress`): stresses in mass /
/// time^2, components in the order xx, xy, yx, yy (x the flow, y the
/// gradient); `kinetic` is the kinetic stress now, `collisional` the
/// collisional one averaged over `since`,
/// `time`; `temperature` the peculiar temperature now; `work` the
/// boundary's work so far.
pub use sys::gg_shear_stress as ShearStress;

impl sys::gg_shear_stress {
    /// The pressure tensor kinetic + collisional (xx, xy, yx, yy); its yx
    /// component is negative under shear.
    pub fn pressure(&self) -> [f64; 4] {
        std::array::from_fn(|a| self.kinetic[a] + self.collisional[a])
    }
}

impl Sim {
    /// The stress, temperature and boundary work now
    /// (`gg_sim_get_shear_stress`, O(N)); [`Status::InvalidArgument`] for a
    /// scene without shear.
    pub fn shear_stress(&self) -> Result<ShearStress> {
        let mut s = ShearStress::default();
        // SAFETY: plain data of the size given; self.raw is live.
        check(unsafe { sys::gg_shear_stress_init(&mut s, size_of_u32::<ShearStress>()) })?;
        check(unsafe { sys::gg_sim_get_shear_stress(self.raw, &mut s) })?;
        Ok(s)
    }

    /// Starts a new collisional average now (`ShearStress::since`).
    pub fn reset_shear_stress(&mut self) -> Result<()> {
        // SAFETY: self.raw is live; &mut self excludes a concurrent advance.
        check(unsafe { sys::gg_sim_reset_shear_stress(self.raw) })
    }

    /// The mean lab-frame velocity of the disks in each of `bins` equal
    /// slabs of y, from y = 0 up (`gg_sim_get_velocity_profile`): (u_x, u_y)
    /// per slab (NaN for an empty one) and the disks per slab. With shear,
    /// u_x is about shear_rate (y - L/2).
    pub fn velocity_profile(&self, bins: usize) -> Result<(Vec<f64>, Vec<i64>)> {
        let b = i32::try_from(bins).map_err(|_| error(Status::OutOfRange, "bins is beyond the int32 range"))?;
        let mut u = vec![0.0; 2 * bins];
        let mut counts = vec![0i64; bins];
        // SAFETY: u holds 2 bins doubles, counts bins integers, as passed.
        check(unsafe {
            sys::gg_sim_get_velocity_profile(self.raw, b, u.as_mut_ptr(), counts.as_mut_ptr(), len_i64(u.len()))
        })?;
        Ok((u, counts))
    }
}
