// SPDX-License-Identifier: GPL-3.0-or-later
// Fits over sets of runs.

use crate::error::{check, error, len_i64, size_of_u32, Result, Status};
use crate::sys;

// ---------------------------------------------------------------------------
// Fits

/// Parameters with standard errors, from a fit over runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    pub params: Vec<f64>,
    pub errors: Vec<f64>,
    pub chi2_dof: f64,
    pub dof: i64,
}

pub(crate) fn fit_with(
    x: &[f64],
    y: &[f64],
    y_err: Option<&[f64]>,
    call: unsafe extern "C" fn(*const f64, *const f64, *const f64, i64, *mut sys::gg_fit) -> sys::gg_status,
) -> Result<Fit> {
    if x.len() != y.len() {
        return Err(error(Status::ArrayLength, format!("{} abscissae but {} ordinates", x.len(), y.len())));
    }
    if let Some(e) = y_err {
        if e.len() != y.len() {
            return Err(error(Status::ArrayLength, format!("{} errors for {} points", e.len(), y.len())));
        }
    }
    // SAFETY: plain data, set up by gg_fit_init.
    let mut raw: sys::gg_fit = unsafe { std::mem::zeroed() };
    check(unsafe { sys::gg_fit_init(&mut raw, size_of_u32::<sys::gg_fit>()) })?;
    let e = y_err.map_or(std::ptr::null(), |e| e.as_ptr());
    check(unsafe { call(x.as_ptr(), y.as_ptr(), e, len_i64(x.len()), &mut raw) })?;
    let n = (raw.n_params.clamp(0, 4)) as usize;
    Ok(Fit { params: raw.params[..n].to_vec(), errors: raw.errors[..n].to_vec(), chi2_dof: raw.chi2_dof, dof: raw.dof })
}

/// y = c0 x^lambda (the paper's T_g against zeta): params [c0, lambda].
/// All slices must have the same length.
pub fn fit_power_law(x: &[f64], y: &[f64], y_err: Option<&[f64]>) -> Result<Fit> {
    fit_with(x, y, y_err, sys::gg_fit_power_law)
}

/// gamma(eps) = gamma0 + gamma1 / (1 - eps)^c (the paper's eq. 8):
/// params [gamma0, gamma1, c]. All slices must have the same length.
pub fn fit_collision_rate(eps: &[f64], gamma: &[f64], gamma_err: Option<&[f64]>) -> Result<Fit> {
    fit_with(eps, gamma, gamma_err, sys::gg_fit_collision_rate)
}
