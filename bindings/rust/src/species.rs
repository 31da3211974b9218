// SPDX-License-Identifier: GPL-3.0-or-later
// Mixtures and rough disks: a simulation made from species, its species,
// pair restitutions and spins.

use crate::config::Config;
use crate::error::{check, error, len_i64, size_of_u32, Result, Status};
use crate::sim::Sim;
use crate::sys;

/// The species of a mixture ([`Sim::new_mixture`]), `gg_mixture` in Rust's
/// idiom: the disks by [`Mixture::counts`] (species in order of disk id) or
/// by [`Mixture::species`] (each disk's), and per species the optional
/// arrays (the library's default when not given):
///
/// ```
/// use granulargas::{Config, Mixture, Sim};
/// let mix = Mixture::counts(&[300, 100]).diameters(&[1.0, 2.0]).masses(&[1.0, 4.0]);
/// let sim = Sim::new_mixture(&Config::default().particles(400), &mix).unwrap();
/// assert_eq!(sim.species_count().unwrap(), 2);
/// assert_eq!(sim.species_info(1).unwrap().mass, 4.0);
/// ```
///
/// Every length is checked against the number of species (the length of
/// the counts, or the largest species id + 1) before the C call.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mixture {
    counts: Option<Vec<i64>>,
    species: Option<Vec<i32>>,
    diameters: Option<Vec<f64>>,
    masses: Option<Vec<f64>>,
    inertia: Option<Vec<f64>>,
    kick_amplitudes: Option<Vec<f64>>,
    restitution: Option<Vec<f64>>,
}

/// One species' properties, absolute (`gg_species_info`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeciesInfo {
    /// Disks of this species.
    pub count: i64,
    /// sigma_s, length units.
    pub diameter: f64,
    /// m_s.
    pub mass: f64,
    /// q_s = I_s / (m_s r_s^2).
    pub inertia: f64,
    /// dV_s (0 without a drive).
    pub kick_amplitude: f64,
}

// The builder methods that set one optional array.
macro_rules! arrays {
    ($($(#[$m:meta])* $field:ident;)+) => {
        $(
            $(#[$m])*
            pub fn $field(mut self, values: &[f64]) -> Mixture {
                self.$field = Some(values.to_vec());
                self
            }
        )+
    };
}

impl Mixture {
    /// counts[s] disks of species s, ids in order of species.
    pub fn counts(counts: &[i64]) -> Mixture {
        Mixture { counts: Some(counts.to_vec()), ..Mixture::default() }
    }
    /// The species of each disk (N values in [0, S)).
    pub fn species(species: &[i32]) -> Mixture {
        Mixture { species: Some(species.to_vec()), ..Mixture::default() }
    }
    arrays! {
        /// S diameters, in units of the configuration's diameter.
        diameters;
        /// S masses, in units of the configuration's mass.
        masses;
        /// S moments of inertia q = I / (m r^2) in (0, 1].
        inertia;
        /// S kick amplitudes (velocity).
        kick_amplitudes;
        /// S x S normal restitutions, row-major and symmetric; NaN for a pair
        /// that follows the configuration's restitution.
        restitution;
    }

    fn species_count(&self) -> Result<usize> {
        match (&self.counts, &self.species) {
            (Some(c), None) => Ok(c.len()),
            (None, Some(s)) => Ok(s.iter().copied().max().map_or(1, |m| m.max(0) as usize + 1)),
            _ => Err(error(Status::InvalidArgument, "a mixture needs exactly one of counts and species")),
        }
    }

    // The C struct pointing into self; valid while self lives.
    fn raw(&self) -> Result<sys::gg_mixture> {
        let s = self.species_count()?;
        let per = |name: &str, a: &Option<Vec<f64>>, len: usize| -> Result<*const f64> {
            match a {
                None => Ok(std::ptr::null()),
                Some(v) if v.len() == len => Ok(v.as_ptr()),
                Some(v) => Err(error(
                    Status::ArrayLength,
                    format!("{name} has {} values, {len} needed for {s} species", v.len()),
                )),
            }
        };
        let species_count =
            i32::try_from(s).map_err(|_| error(Status::OutOfRange, format!("{s} species is too many")))?;
        let mut m: sys::gg_mixture = unsafe { std::mem::zeroed() };
        check(unsafe { sys::gg_mixture_default(&mut m, size_of_u32::<sys::gg_mixture>()) })?;
        m.species_count = species_count;
        m.counts = self.counts.as_ref().map_or(std::ptr::null(), |c| c.as_ptr());
        m.species = self.species.as_ref().map_or(std::ptr::null(), |c| c.as_ptr());
        m.diameters = per("diameters", &self.diameters, s)?;
        m.masses = per("masses", &self.masses, s)?;
        m.inertia = per("inertia", &self.inertia, s)?;
        m.kick_amplitudes = per("kick_amplitudes", &self.kick_amplitudes, s)?;
        m.restitution = per("restitution", &self.restitution, s * s)?;
        Ok(m)
    }
}

impl Sim {
    /// Creates a simulation of a mixture (`gg_sim_create_mixture`); the
    /// library copies the arrays. Dense mixtures want
    /// `InitPositions::Compressed`.
    pub fn new_mixture(config: &Config, mixture: &Mixture) -> Result<Sim> {
        let m = mixture.raw()?;
        let mut raw = std::ptr::null_mut();
        check(unsafe { sys::gg_sim_create_mixture(&config.raw, &m, &mut raw) })?;
        Ok(Sim::wrap(raw))
    }

    /// S, the number of species (1 for [`Sim::new`]).
    pub fn species_count(&self) -> Result<usize> {
        let mut n = 0;
        check(unsafe { sys::gg_sim_get_species_count(self.raw, &mut n) })?;
        Ok(n as usize)
    }

    /// The species of every disk (N values).
    pub fn species(&self) -> Result<Vec<i32>> {
        let mut v = vec![0; crate::view::n_particles(self.raw)?];
        check(unsafe { sys::gg_sim_get_species(self.raw, v.as_mut_ptr(), len_i64(v.len())) })?;
        Ok(v)
    }

    /// Species `s`'s properties.
    pub fn species_info(&self, s: usize) -> Result<SpeciesInfo> {
        let s = i32::try_from(s).map_err(|_| error(Status::OutOfRange, format!("species {s} does not exist")))?;
        let mut info: sys::gg_species_info = unsafe { std::mem::zeroed() };
        check(unsafe { sys::gg_species_info_init(&mut info, size_of_u32::<sys::gg_species_info>()) })?;
        check(unsafe { sys::gg_sim_get_species_info(self.raw, s, &mut info) })?;
        Ok(SpeciesInfo {
            count: info.count,
            diameter: info.diameter,
            mass: info.mass,
            inertia: info.inertia,
            kick_amplitude: info.kick_amplitude,
        })
    }

    /// The normal restitution of collisions between species a and b.
    pub fn pair_restitution(&self, a: usize, b: usize) -> Result<f64> {
        let (a, b) = pair(a, b)?;
        let mut r = 0.0;
        check(unsafe { sys::gg_sim_get_pair_restitution(self.raw, a, b, &mut r) })?;
        Ok(r)
    }

    /// Sets the restitution of the pair (a, b) (and (b, a)); NaN makes the
    /// pair follow the collision model's.
    pub fn set_pair_restitution(&mut self, a: usize, b: usize, restitution: f64) -> Result<()> {
        let (a, b) = pair(a, b)?;
        check(unsafe { sys::gg_sim_set_pair_restitution(self.raw, a, b, restitution) })
    }

    /// Every disk's spin w (radians per time unit); 0 for smooth disks.
    pub fn angular_velocities(&self) -> Result<Vec<f64>> {
        let mut w = vec![0.0; crate::view::n_particles(self.raw)?];
        check(unsafe { sys::gg_sim_get_angular_velocities(self.raw, w.as_mut_ptr(), len_i64(w.len())) })?;
        Ok(w)
    }

    /// Replaces every disk's spin (N values); on an error nothing changes.
    pub fn set_angular_velocities(&mut self, w: &[f64]) -> Result<()> {
        check(unsafe { sys::gg_sim_set_angular_velocities(self.raw, w.as_ptr(), len_i64(w.len())) })
    }
}

fn pair(a: usize, b: usize) -> Result<(i32, i32)> {
    match (i32::try_from(a), i32::try_from(b)) {
        (Ok(a), Ok(b)) => Ok((a, b)),
        _ => Err(error(Status::OutOfRange, format!("species pair ({a}, {b}) does not exist"))),
    }
}
