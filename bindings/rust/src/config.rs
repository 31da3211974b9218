// SPDX-License-Identifier: GPL-3.0-or-later
// The C enums and the configuration structs in Rust's idiom.

use crate::error::size_of_u32;
use crate::sys;

// ---------------------------------------------------------------------------
// Configuration

macro_rules! c_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $variant:ident = $value:expr),+ $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name { $($(#[$vm])* $variant = $value),+ }
        impl $name {
            /// The C value.
            pub fn raw(self) -> i32 { self as i32 }
            /// The variant of a C value, if this version knows it.
            pub fn from_raw(v: i32) -> Option<Self> {
                match v { $(x if x == $value => Some($name::$variant),)+ _ => None }
            }
        }
    };
}

c_enum!(
    /// `gg_rotation_policy`: what the Deltour-Barrat rotation does when the
    /// rotated relative velocity would make the pair approach again.
    RotationPolicy { RotateAnyway = 0, Resample = 1, Skip = 2 }
);
c_enum!(
    /// `gg_rotation_draws`: where the rotation angles come from: one stream in the order
    /// collisions are processed, or keyed by the pair's ids and the collision time
    /// (a different trajectory, statistically the same gas).
    RotationDraws { Stream = 0, Keyed = 1 }
);
c_enum!(
    /// `gg_drive_kind`: when energy is injected.
    Drive { None = 0, Periodic = 1, Poisson = 2, Thermostat = 3 }
);
c_enum!(
    /// `gg_kick_distribution`: the random velocity increment of a kick.
    KickDistribution { Uniform = 0, Gaussian = 1 }
);
c_enum!(
    /// `gg_com_policy`: what happens to the centre-of-mass velocity.
    ComPolicy { Subtract = 0, Free = 1 }
);
c_enum!(
    /// `gg_init_positions`.
    InitPositions { Random = 0, SquareLattice = 1, HexLattice = 2, Compressed = 3 }
);
c_enum!(
    /// `gg_restitution_law`: where a collision's normal restitution comes from.
    RestitutionLaw { Constant = 0, Viscoelastic = 1, Host = 2 }
);
c_enum!(
    /// `gg_init_velocities`.
    InitVelocities { Maxwell = 0, AtRest = 1 }
);
c_enum!(
    /// `gg_boundary`: what bounds the box along one axis (docs/walls.md).
    Boundary { Periodic = 0, Walls = 1 }
);
c_enum!(
    /// `gg_wall`: which wall vibrates.
    Wall { None = 0, XLow = 1, XHigh = 2, YLow = 3, YHigh = 4 }
);
c_enum!(
    /// `gg_vibration_path`: the vibrating wall's path, inward by A (1 + f(phase + omega t)):
    /// the sine, or the sawtooth (inward at A omega / pi, then back at once).
    VibrationPath { Sine = 0, Sawtooth = 1 }
);
c_enum!(
    /// `gg_frame`: the frame velocities are reported in.
    Frame { Lab = 0, Com = 1 }
);
c_enum!(
    /// `gg_window`: window of spectra.
    Window { Hann = 0, Rectangular = 1 }
);
c_enum!(
    /// `gg_measure_kind`: the built-in measurements, one per figure of the paper.
    Kind {
        Energy = 1,
        CollisionRate = 2,
        Snapshots = 3,
        DissipationPlaces = 4,
        Velocity = 5,
        Correlations = 6,
        Structure = 7,
        DissipatedEnergy = 8,
        Tracers = 9,
        Repeats = 10,
        PlaceWindows = 11,
        Species = 12,
        Profile = 13,
    }
);

/// A configuration, built from the library's defaults (the paper's Fig. 1
/// system with m = 1) by chained setters:
///
/// ```
/// use granulargas::{Config, RotationPolicy};
/// let cfg = Config::default().particles(256).mass(2.0).rotation_policy(RotationPolicy::Resample);
/// assert_eq!(cfg.get_particles(), 256);
/// ```
///
/// The library checks the values when a [`Sim`](crate::Sim) is created.
#[derive(Clone, Copy, Debug)]
pub struct Config {
    pub(crate) raw: sys::gg_config,
}

impl Default for Config {
    fn default() -> Self {
        // SAFETY: gg_config is plain data; gg_config_default fills it.
        let mut raw: sys::gg_config = unsafe { std::mem::zeroed() };
        let st = unsafe { sys::gg_config_default(&mut raw, size_of_u32::<sys::gg_config>()) };
        // Cannot fail for our own size, which every 0.x library knows.
        debug_assert_eq!(st, sys::GG_OK);
        Config { raw }
    }
}

macro_rules! setters {
    ($($(#[$m:meta])* $set:ident, $get:ident, $field:ident: $t:ty;)+) => {
        $(
            $(#[$m])*
            pub fn $set(mut self, value: $t) -> Self { self.raw.$field = value; self }
            #[doc = concat!("The `", stringify!($field), "` field.")]
            pub fn $get(&self) -> $t { self.raw.$field }
        )+
    };
}
macro_rules! enum_setters {
    ($($(#[$m:meta])* $set:ident, $get:ident, $field:ident: $t:ident;)+) => {
        $(
            $(#[$m])*
            pub fn $set(mut self, value: $t) -> Self { self.raw.$field = value.raw(); self }
            #[doc = concat!("The `", stringify!($field), "` field (None for a value this version does not know).")]
            pub fn $get(&self) -> Option<$t> { $t::from_raw(self.raw.$field) }
        )+
    };
}

impl Config {
    setters! {
        /// N >= 1.
        particles, get_particles, n_particles: i64;
        /// L > 0, side of the periodic box.
        box_length, get_box_length, box_length: f64;
        /// m > 0, the mass of every disk (the paper's is 2).
        mass, get_mass, mass: f64;
        /// R in [0, 1].
        restitution, get_restitution, restitution: f64;
        /// theta_max in radians, in [0, pi]; 0 turns the rotation off.
        rotation_max, get_rotation_max, rotation_max: f64;
        /// T > 0, the kick period.
        kick_period, get_kick_period, kick_period: f64;
        /// dV >= 0, the kick amplitude.
        kick_amplitude, get_kick_amplitude, kick_amplitude: f64;
        /// kT >= 0 of the initial Maxwellian.
        init_kt, get_init_kt, init_kT: f64;
        /// Seed of all random streams.
        seed, get_seed, seed: u64;
        /// Threads the kicks run on, in [1, GG_MAX_THREADS]: the same trajectory for every count.
        threads, get_threads, threads: i32;
        /// TC model time (0 = off).
        tc_time, get_tc_time, tc_time: f64;
        /// beta in [-1, 1] of rough disks: -1 smooth (no spin), +1 perfectly rough.
        tangential_restitution, get_tangential_restitution, tangential_restitution: f64;
        /// delta >= 0 of the viscoelastic law, in velocity^(-1/5).
        viscoelastic_delta, get_viscoelastic_delta, viscoelastic_delta: f64;
        /// q = I / (m r^2) in (0, 1] of every disk (rough disks).
        inertia, get_inertia, inertia: f64;
        /// e_w in [0, 1], the walls' normal restitution (docs/walls.md).
        wall_restitution, get_wall_restitution, wall_restitution: f64;
        /// u_e >= 0 (velocity): impacts on a wall slower than u_e are elastic; 0 = off.
        wall_elastic_speed, get_wall_elastic_speed, wall_elastic_speed: f64;
        /// g_x (length / time^2), nonzero only along a walled axis.
        gravity_x, get_gravity_x, gravity_x: f64;
        /// g_y (length / time^2), nonzero only along a walled axis.
        gravity_y, get_gravity_y, gravity_y: f64;
        /// A >= 0 (length) of the vibrating wall.
        vibration_amplitude, get_vibration_amplitude, vibration_amplitude: f64;
        /// omega >= 0 (radians / time) of the vibrating wall.
        vibration_frequency, get_vibration_frequency, vibration_frequency: f64;
        /// The vibrating wall's phase at t = 0 (radians).
        vibration_phase, get_vibration_phase, vibration_phase: f64;
        /// gamma_dot >= 0 (1 / time) of Lees-Edwards shear (docs/shear.md); 0 = the periodic box.
        shear_rate, get_shear_rate, shear_rate: f64;
        /// beta_w in [-1, 1], the walls' tangential restitution (docs/walls.md, "Rough walls"):
        /// -1 smooth walls (the default), +1 perfectly rough; other values keep the spins.
        wall_tangential_restitution, get_wall_tangential_restitution, wall_tangential_restitution: f64;
    }
    enum_setters! {
        /// The rotation policy.
        rotation_policy, get_rotation_policy, rotation_policy: RotationPolicy;
        /// The drive.
        drive, get_drive, drive: Drive;
        /// The kick distribution.
        kick_distribution, get_kick_distribution, kick_distribution: KickDistribution;
        /// The centre-of-mass policy.
        com_policy, get_com_policy, com_policy: ComPolicy;
        /// How the disks are placed initially.
        init_positions, get_init_positions, init_positions: InitPositions;
        /// The initial velocities.
        init_velocities, get_init_velocities, init_velocities: InitVelocities;
        /// The restitution law (Host needs a law set on the C handle).
        restitution_law, get_restitution_law, restitution_law: RestitutionLaw;
        /// What bounds the box along x.
        boundary_x, get_boundary_x, boundary_x: Boundary;
        /// What bounds the box along y.
        boundary_y, get_boundary_y, boundary_y: Boundary;
        /// The wall that vibrates (on a walled axis).
        vibrating_wall, get_vibrating_wall, vibrating_wall: Wall;
        /// The vibrating wall's path (default the sine).
        vibration_path, get_vibration_path, vibration_path: VibrationPath;
        /// Where the rotation angles come from (default the stream; fixed at creation).
        rotation_draws, get_rotation_draws, rotation_draws: RotationDraws;
    }

    /// The disk diameter sigma > 0 (the area fraction is then derived).
    pub fn diameter(mut self, sigma: f64) -> Self {
        self.raw.diameter = sigma;
        self.raw.area_fraction = 0.0;
        self
    }

    /// The area fraction phi (the diameter is then derived).
    pub fn area_fraction(mut self, phi: f64) -> Self {
        self.raw.area_fraction = phi;
        self.raw.diameter = 0.0;
        self
    }

    /// The diameter (0 if it is to be derived from the area fraction).
    pub fn get_diameter(&self) -> f64 {
        self.raw.diameter
    }

    /// The area fraction (0 if it is to be derived from the diameter).
    pub fn get_area_fraction(&self) -> f64 {
        self.raw.area_fraction
    }

    /// The C struct, for the [`sys`] layer.
    pub fn as_raw(&self) -> &sys::gg_config {
        &self.raw
    }
}

/// The collision rule of a live simulation ([`Sim::collision_model`](crate::Sim::collision_model),
/// [`Sim::set_collision_model`](crate::Sim::set_collision_model)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionModel {
    pub restitution: f64,
    pub rotation_max: f64,
    /// None for a policy this version does not know.
    pub rotation_policy: Option<RotationPolicy>,
    pub tc_time: f64,
    /// beta in [-1, 1] (rough disks).
    pub tangential_restitution: f64,
    /// None for a law this version does not know.
    pub restitution_law: Option<RestitutionLaw>,
    pub viscoelastic_delta: f64,
}

impl Default for CollisionModel {
    fn default() -> Self {
        // SAFETY: plain data filled by the library.
        let mut raw: sys::gg_collision_model = unsafe { std::mem::zeroed() };
        let st = unsafe { sys::gg_collision_model_default(&mut raw, size_of_u32::<sys::gg_collision_model>()) };
        debug_assert_eq!(st, sys::GG_OK);
        CollisionModel::from_raw(&raw)
    }
}

impl CollisionModel {
    pub(crate) fn from_raw(raw: &sys::gg_collision_model) -> Self {
        CollisionModel {
            restitution: raw.restitution,
            rotation_max: raw.rotation_max,
            rotation_policy: RotationPolicy::from_raw(raw.rotation_policy),
            tc_time: raw.tc_time,
            tangential_restitution: raw.tangential_restitution,
            restitution_law: RestitutionLaw::from_raw(raw.restitution_law),
            viscoelastic_delta: raw.viscoelastic_delta,
        }
    }
}

impl sys::gg_collision_detail {
    /// `flags` bit: an immediate repeat of the pair's previous collision
    /// (docs/model.md; counted in `Stats::repeat_collisions`).
    pub const REPEAT: u32 = sys::GG_COLLISION_REPEAT;
    /// `flags` bit: the collision left the pair touching and approaching.
    pub const LEAVES_APPROACHING: u32 = sys::GG_COLLISION_LEAVES_APPROACHING;
    /// `flags` bit: the TC model made the collision elastic.
    pub const TC_ELASTIC: u32 = sys::GG_COLLISION_TC_ELASTIC;
    /// `flags` bit: the first rotation angle drawn was replaced by the policy.
    pub const ANGLE_REDRAWN: u32 = sys::GG_COLLISION_ANGLE_REDRAWN;

    /// Whether `flag` (one of the constants above, or several or-ed) is set:
    ///
    /// ```
    /// # use granulargas::CollisionDetail;
    /// # let mut d: CollisionDetail = unsafe { std::mem::zeroed() };
    /// d.flags = CollisionDetail::REPEAT | CollisionDetail::TC_ELASTIC;
    /// assert!(d.has(CollisionDetail::REPEAT) && !d.has(CollisionDetail::ANGLE_REDRAWN));
    /// ```
    pub fn has(&self, flag: u32) -> bool {
        self.flags & flag == flag
    }
}
