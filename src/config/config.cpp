// SPDX-License-Identifier: GPL-3.0-or-later
#include "config/config.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/number_text.hpp"
#include "config/boundary_checks.hpp"
#include "config/field_check.hpp"

namespace gg {

void fill_default_config(gg_config& c) {
    c = gg_config{};
    c.struct_size = sizeof(gg_config);
    c.n_particles = 1024;
    c.box_length = 1.0;
    c.diameter = 0.0;
    c.area_fraction = 0.16;
    c.mass = 1.0;
    CollisionModel model;
    model.restitution = 0.8;
    model.rotation_max = 5.0 * kPi / 180.0;
    model.policy = RotationPolicy::RotateAnyway;
    model.tc_time = 0.0;
    model.tangential_restitution = -1.0;
    model.law = RestitutionLaw::Constant;
    model.viscoelastic_delta = 0.0;
    put_collision_model(model, c);
    c.inertia = 0.5;
    c.drive = GG_DRIVE_PERIODIC;
    c.kick_period = 0.002;
    c.kick_amplitude = 0.001;
    c.kick_distribution = GG_KICK_UNIFORM;
    c.com_policy = GG_COM_SUBTRACT;
    c.init_positions = GG_INIT_RANDOM;
    c.init_velocities = GG_INIT_MAXWELL;
    c.init_kT = 1e-3;
    c.seed = 1;
    c.boundary_x = GG_BOUNDARY_PERIODIC;
    c.boundary_y = GG_BOUNDARY_PERIODIC;
    c.wall_restitution = 1.0;
    c.wall_elastic_speed = 0.0;
    c.gravity_x = 0.0;
    c.gravity_y = 0.0;
    c.vibrating_wall = GG_WALL_NONE;
    c.vibration_amplitude = 0.0;
    c.vibration_frequency = 0.0;
    c.vibration_phase = 0.0;
    c.threads = 1;
    c.shear_rate = 0.0;
    c.wall_tangential_restitution = -1.0;
}

namespace {

template <class To, class From>
void assign(To& to, const From& from) {
    to = static_cast<To>(from);
}

// Numbers and finiteness: the count, and every double but the collision
// model's (check_collision_model).
Failure check_numbers(const gg_config& c) {
    Failure f = ok();
    const FieldCheck check{"config.", f};
    if (c.reserved0 != 0) return fail(GG_ERR_INVALID_ARGUMENT, "config.reserved0 must be 0", "reserved0");
    if (c.reserved1 != 0) return fail(GG_ERR_INVALID_ARGUMENT, "config.reserved1 must be 0", "reserved1");
    if (c.n_particles < 1 || c.n_particles > 100000000)
        return fail(GG_ERR_OUT_OF_RANGE, "config.n_particles = " + std::to_string(c.n_particles) + " is outside [1, 10^8]",
                    "n_particles");
    const struct {
        const char* name;
        double value;
    } doubles[] = {{"box_length", c.box_length},         {"diameter", c.diameter},
                   {"area_fraction", c.area_fraction},   {"mass", c.mass},
                   {"kick_period", c.kick_period},       {"kick_amplitude", c.kick_amplitude},
                   {"init_kT", c.init_kT},               {"inertia", c.inertia}};
    for (const auto& d : doubles)
        if (check.not_finite(d.name, d.value)) return f;
    if (check.out_of_range("inertia", c.inertia, c.inertia > 0.0 && c.inertia <= 1.0, "(0, 1]")) return f;
    if (check.out_of_range("box_length", c.box_length, c.box_length > 0.0, "(0, inf)")) return f;
    if (check.out_of_range("mass", c.mass, c.mass > 0.0, "(0, inf)")) return f;
    if (check.out_of_range("mass", c.mass,
                           c.mass >= 1.0 / GG_MAGNITUDE_LIMIT &&
                               c.mass * static_cast<double>(c.n_particles) <= GG_MAGNITUDE_LIMIT,
                           "[1 / GG_MAGNITUDE_LIMIT, GG_MAGNITUDE_LIMIT / N] (energies would overflow)"))
        return f;
    // The rough rule divides by q m as it divides by m (general_rule.cpp).
    if (check.out_of_range("inertia", c.inertia, c.inertia * c.mass >= 1.0 / GG_MAGNITUDE_LIMIT,
                           "(0, 1] with inertia x mass >= 1 / GG_MAGNITUDE_LIMIT (the spins' impulses would overflow)"))
        return f;
    return ok();
}

// The enumerations (the collision model's policy aside).
Failure check_enums(const gg_config& c) {
    Failure f = ok();
    const FieldCheck check{"config.", f};
    if (check.bad_enum("drive", c.drive, 4) || check.bad_enum("kick_distribution", c.kick_distribution, 2) ||
        check.bad_enum("com_policy", c.com_policy, 2) || check.bad_enum("init_positions", c.init_positions, 4) ||
        check.bad_enum("init_velocities", c.init_velocities, 2) || check.bad_enum("rotation_draws", c.rotation_draws, 2))
        return f;
    return ok();
}

// The diameter, given or derived from the area fraction, and what it must
// satisfy. A failure names the one of the two fields the caller set
// (area_fraction when both or neither).
Failure derive_diameter(const gg_config& c, const MixtureShape& shape, double& sigma) {
    Failure f = ok();
    const FieldCheck check{"config.", f};
    if (check.out_of_range("diameter", c.diameter, c.diameter >= 0.0, "[0, inf) (0 = derive it)")) return f;
    if (check.out_of_range("area_fraction", c.area_fraction, c.area_fraction >= 0.0,
                           "[0, pi/(2 sqrt 3)] (0 = derive it)"))
        return f;
    const char* given = c.diameter > 0.0 && c.area_fraction <= 0.0 ? "diameter" : "area_fraction";
    const double n = shape.sum_d2;  // N for one species
    const double L = c.box_length;
    sigma = c.diameter;
    if (c.diameter <= 0.0 && c.area_fraction <= 0.0)
        return fail(GG_ERR_INVALID_ARGUMENT,
                    "set config.diameter or config.area_fraction to a positive value (both are 0)", given);
    // 2 L sqrt(phi / (pi N)) where 4 phi L^2 would leave the normal range
    // and lose the diameter's bits (see area_fraction()).
    if (c.area_fraction > 0.0)
        sigma = 4.0 * c.area_fraction * L * L > 1e-290 ? std::sqrt(4.0 * c.area_fraction * L * L / (kPi * n))
                                                       : 2.0 * L * std::sqrt(c.area_fraction / (kPi * n));
    // Both given (as gg_sim_get_config returns them): they must agree. An
    // area fraction below the normal range (a diameter of 1e-160 L) keeps
    // too few bits to say the diameter: two such agree.
    const double phi_given = kPi * n * c.diameter * c.diameter / (4.0 * L * L);
    const bool subnormal = phi_given < 2.0 * std::numeric_limits<double>::min() &&
                           c.area_fraction < 2.0 * std::numeric_limits<double>::min();
    if (c.diameter > 0.0 && c.area_fraction > 0.0 && std::fabs(sigma - c.diameter) > 1e-9 * c.diameter && !subnormal)
        return fail(GG_ERR_INVALID_ARGUMENT,
                    "config.diameter = " + number_text(c.diameter) +
                        " and config.area_fraction = " + number_text(c.area_fraction) +
                        " disagree (phi = pi N sigma^2 / (4 L^2) gives sigma = " + number_text(sigma) +
                        "); set one of them to 0",
                    given);
    if (c.diameter > 0.0) sigma = c.diameter;
    const double phi = kPi * n * sigma * sigma / (4.0 * L * L);
    if (phi > kCloseFraction)
        return fail(GG_ERR_OUT_OF_RANGE,
                    "area fraction " + number_text(phi) + " exceeds close packing pi/(2 sqrt 3) = 0.9069", given);
    if (!(sigma * sigma > 0.0) || !std::isfinite(sigma * sigma))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "diameter " + number_text(sigma) +
                        " cannot be squared in double precision; scale the box or the area fraction",
                    given);
    const double smallest = sigma * shape.d_min;
    if (!(smallest * smallest > 0.0))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "the smallest species' diameter " + number_text(smallest) +
                        " cannot be squared in double precision; scale the mixture's diameters",
                    "diameters");
    if (!(sigma * shape.d_max < 0.5 * L))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "diameter " + number_text(sigma * shape.d_max) + " must be smaller than half the box length " +
                        number_text(L),
                    given);
    return ok();
}

// The system's time scale sigma / u for the bounds of
// GG_MIN_KICK_PERIOD_FRACTION: the smallest diameter over the speed scale
// u = max(dV, each species' dV, sqrt(2 kT / m) of Maxwell initial
// velocities), or 1 time unit when u = 0.
double time_scale(const gg_config& c, const MixtureShape& shape, double sigma) {
    const double thermal =
        c.init_velocities == GG_INIT_MAXWELL ? std::sqrt(2.0 * c.init_kT / (c.mass * shape.m_min)) : 0.0;
    const double u = std::max({c.drive != GG_DRIVE_NONE ? c.kick_amplitude : 0.0, shape.amplitude_max, thermal});
    return u > 0.0 ? sigma * shape.d_min / u : 1.0;
}

// The drive's period and amplitude, where there is a drive, and the
// initial temperature; tau is time_scale's.
Failure check_drive_and_start(const gg_config& c, const MixtureShape& shape, double tau) {
    Failure f = ok();
    const FieldCheck check{"config.", f};
    const double vmax = speed_limit(c.mass * shape.m_max, c.n_particles, c.box_length);
    if (c.drive != GG_DRIVE_NONE) {
        if (check.out_of_range("kick_period", c.kick_period, c.kick_period > 0.0, "(0, inf) while kicks are on"))
            return f;
        if (check.out_of_range("kick_amplitude", c.kick_amplitude, c.kick_amplitude >= 0.0, "[0, inf)")) return f;
        if (check.out_of_range("kick_amplitude", c.kick_amplitude, c.kick_amplitude <= vmax,
                               "[0, " + number_text(vmax) +
                                   "], the largest speed for which m N v^2 and (v L)^2 stay below GG_MAGNITUDE_LIMIT"))
            return f;
        // Each kick costs O(N): more than 1 / GG_MIN_KICK_PERIOD_FRACTION kicks
        // while a disk crosses its own diameter at the configuration's speed
        // scale u would make advancing one time unit practically endless.
        const double t_min = GG_MIN_KICK_PERIOD_FRACTION * tau;
        if (check.out_of_range("kick_period", c.kick_period, c.kick_period >= t_min,
                               "[" + number_text(t_min) +
                                   ", inf): GG_MIN_KICK_PERIOD_FRACTION of the time scale sigma / u = " +
                                   number_text(tau) +
                                   ", u = max(dV, sqrt(2 kT / m)) (kT only for Maxwell initial velocities; "
                                   "1 time unit when u = 0)"))
            return f;
    }
    if (check.out_of_range("init_kT", c.init_kT, c.init_kT >= 0.0, "[0, inf)")) return f;
    // The whole energy N kT in one disk must still be a speed within the limit.
    const double n = static_cast<double>(c.n_particles);
    const double m_min = c.mass * shape.m_min;
    // The thermostat's temperature is init_kT: positive, and as bounded.
    const bool thermostat = c.drive == GG_DRIVE_THERMOSTAT;
    if (check.out_of_range("init_kT", c.init_kT, !thermostat || c.init_kT > 0.0,
                           "(0, inf) with drive = GG_DRIVE_THERMOSTAT (its temperature)"))
        return f;
    if (check.out_of_range("init_kT", c.init_kT,
                           (c.init_velocities != GG_INIT_MAXWELL && !thermostat) ||
                               2.0 * n * c.init_kT <= m_min * vmax * vmax,
                           "[0, " + number_text(0.5 * m_min * vmax * vmax / n) +
                               "], for which no speed can exceed the limit of GG_MAGNITUDE_LIMIT"))
        return f;
    return ok();
}

}  // namespace

CollisionModel collision_model_of(const gg_config& c) {
    CollisionModel m;
    for_each_model_field([&](const char*, auto in_config, auto, auto in_model) { assign(m.*in_model, c.*in_config); });
    return m;
}

CollisionModel collision_model_of(const gg_collision_model& c) {
    CollisionModel m;
    for_each_model_field([&](const char*, auto, auto in_c, auto in_model) { assign(m.*in_model, c.*in_c); });
    return m;
}

void put_collision_model(const CollisionModel& m, gg_config& c) {
    for_each_model_field([&](const char*, auto in_config, auto, auto in_model) { assign(c.*in_config, m.*in_model); });
}

void put_collision_model(const CollisionModel& m, gg_collision_model& c) {
    for_each_model_field([&](const char*, auto, auto in_c, auto in_model) { assign(c.*in_c, m.*in_model); });
}

Failure check_collision_model(const CollisionModel& m, const char* prefix) {
    Failure f = ok();
    const FieldCheck check{prefix, f};
    if (check.not_finite("restitution", m.restitution) || check.not_finite("rotation_max", m.rotation_max) ||
        check.not_finite("tc_time", m.tc_time) || check.not_finite("tangential_restitution", m.tangential_restitution) ||
        check.not_finite("viscoelastic_delta", m.viscoelastic_delta))
        return f;
    if (check.out_of_range("restitution", m.restitution, m.restitution >= 0.0 && m.restitution <= 1.0, "[0, 1]") ||
        check.out_of_range("rotation_max", m.rotation_max, m.rotation_max >= 0.0 && m.rotation_max <= kPi,
                           "[0, pi] radians") ||
        check.bad_enum("rotation_policy", static_cast<int32_t>(m.policy), 3) ||
        check.out_of_range("tc_time", m.tc_time, m.tc_time >= 0.0, "[0, inf) (0 = off)") ||
        check.out_of_range("tangential_restitution", m.tangential_restitution,
                           m.tangential_restitution >= -1.0 && m.tangential_restitution <= 1.0,
                           "[-1, 1] (-1 = smooth, +1 = perfectly rough)") ||
        check.bad_enum("restitution_law", static_cast<int32_t>(m.law), 3) ||
        check.out_of_range("viscoelastic_delta", m.viscoelastic_delta, m.viscoelastic_delta >= 0.0, "[0, inf)"))
        return f;
    return ok();
}

double largest_mass(const EngineParams& p) {
    double m = p.mass;
    for (const Species& s : p.mixture.species) m = std::max(m, s.mass);
    return m;
}

Failure check_speeds(const EngineParams& p, const double* v, int64_t length, const std::string& fn) {
    for (int64_t k = 0; k < length; ++k)
        if (const double vmax = speed_limit(mass_of(p, k / 2), p.n, p.box_length); !(std::fabs(v[k]) <= vmax))
            return fail(GG_ERR_OUT_OF_RANGE, fn + "v[" + std::to_string(k) + "] (disk " + std::to_string(k / 2) +
                                                 ") = " + number_text(v[k]) + " exceeds " + number_text(vmax) +
                                                 ", the largest speed for which m N v^2 and (v L)^2 stay below "
                                                 "GG_MAGNITUDE_LIMIT (energies would overflow)");
    return ok();
}

Failure check_threads(int32_t threads, const std::string& what) {
    if (threads < 1 || threads > GG_MAX_THREADS)
        return fail(GG_ERR_OUT_OF_RANGE,
                    what + " = " + std::to_string(threads) + " is not in [1, GG_MAX_THREADS = " +
                        std::to_string(GG_MAX_THREADS) + "] (1 runs on the calling thread alone)",
                    "threads");
    return ok();
}

Failure translate_config(const gg_config& c, EngineParams& p, InitSpec& init, const MixtureShape* mixture) {
    if (c.struct_size != sizeof(gg_config))
        return fail(GG_ERR_INTERNAL, "translate_config: the configuration was not widened to this library's layout");
    const CollisionModel model = collision_model_of(c);
    MixtureShape shape;
    shape.sum_d2 = static_cast<double>(c.n_particles);
    if (mixture) shape = *mixture;
    double sigma = 0.0;
    Failure f = check_numbers(c);
    if (!f.failed()) f = check_collision_model(model, "config.");
    if (!f.failed()) f = check_enums(c);
    if (!f.failed()) f = derive_diameter(c, shape, sigma);
    const double tau = f.failed() ? 1.0 : time_scale(c, shape, sigma);
    if (!f.failed()) f = check_drive_and_start(c, shape, tau);
    if (!f.failed()) f = check_boundary(c, shape, sigma, tau);
    if (!f.failed()) f = check_threads(c.threads, "config.threads");
    if (f.failed()) return f;
    p.n = static_cast<int32_t>(c.n_particles);
    p.box_length = c.box_length;
    p.diameter = sigma;
    p.mass = c.mass;
    p.model = model;
    p.drive.kind = static_cast<DriveKind>(c.drive);
    p.drive.distribution = static_cast<KickDistribution>(c.kick_distribution);
    p.drive.period = c.drive == GG_DRIVE_NONE ? 0.0 : c.kick_period;
    p.drive.amplitude = c.drive == GG_DRIVE_NONE ? 0.0 : c.kick_amplitude;
    p.drive.temperature = c.drive == GG_DRIVE_THERMOSTAT ? c.init_kT : 0.0;
    p.com = static_cast<ComPolicy>(c.com_policy);
    p.seed = c.seed;
    p.inertia = c.inertia;
    p.boundary.kind[0] = static_cast<BoundaryKind>(c.boundary_x);
    p.boundary.kind[1] = static_cast<BoundaryKind>(c.boundary_y);
    p.boundary.wall_restitution = c.wall_restitution;
    p.boundary.elastic_speed = c.wall_elastic_speed;
    p.boundary.gravity[0] = c.gravity_x;
    p.boundary.gravity[1] = c.gravity_y;
    if (c.vibrating_wall != GG_WALL_NONE) {
        p.boundary.vibrating_axis = c.vibrating_wall <= GG_WALL_X_HIGH ? 0 : 1;
        p.boundary.vibrating_side = c.vibrating_wall == GG_WALL_X_LOW || c.vibrating_wall == GG_WALL_Y_LOW ? -1 : 1;
    }
    p.boundary.amplitude = c.vibration_amplitude;
    p.boundary.omega = c.vibration_frequency;
    p.boundary.phase = c.vibration_phase;
    p.boundary.sawtooth = c.vibration_path == GG_VIBRATION_SAWTOOTH;
    p.boundary.shear_rate = c.shear_rate;
    p.boundary.wall_tangential_restitution = c.wall_tangential_restitution;
    p.keyed_rotation = c.rotation_draws == GG_ROTATION_DRAWS_KEYED;
    init.positions = c.init_positions;
    init.velocities = c.init_velocities;
    init.kT = c.init_kT;
    return ok();
}

void describe_config(const EngineParams& p, const InitSpec& init, gg_config& out) {
    fill_default_config(out);
    out.n_particles = p.n;
    out.box_length = p.box_length;
    out.diameter = p.mixture.empty() ? p.diameter : p.mixture.diameter_unit;
    out.area_fraction = area_fraction(p);
    out.mass = p.mixture.empty() ? p.mass : p.mixture.mass_unit;
    out.inertia = p.inertia;
    put_collision_model(p.model, out);
    out.drive = static_cast<int32_t>(p.drive.kind);
    out.kick_period = p.drive.period;
    out.kick_amplitude = p.drive.amplitude;
    out.kick_distribution = static_cast<int32_t>(p.drive.distribution);
    out.com_policy = static_cast<int32_t>(p.com);
    out.init_positions = init.positions;
    out.init_velocities = init.velocities;
    out.init_kT = init.kT;
    out.seed = p.seed;
    out.boundary_x = static_cast<int32_t>(p.boundary.kind[0]);
    out.boundary_y = static_cast<int32_t>(p.boundary.kind[1]);
    out.wall_restitution = p.boundary.wall_restitution;
    out.wall_elastic_speed = p.boundary.elastic_speed;
    out.gravity_x = p.boundary.gravity[0];
    out.gravity_y = p.boundary.gravity[1];
    const Boundary& b = p.boundary;
    out.vibrating_wall = b.vibrating_axis < 0 ? GG_WALL_NONE
                                              : 1 + 2 * b.vibrating_axis + (b.vibrating_side > 0 ? 1 : 0);
    out.vibration_amplitude = b.amplitude;
    out.vibration_frequency = b.omega;
    out.vibration_phase = b.phase;
    out.vibration_path = b.sawtooth ? GG_VIBRATION_SAWTOOTH : GG_VIBRATION_SINE;
    out.shear_rate = b.shear_rate;
    out.wall_tangential_restitution = b.wall_tangential_restitution;
    out.rotation_draws = p.keyed_rotation ? GG_ROTATION_DRAWS_KEYED : GG_ROTATION_DRAWS_STREAM;
}

}  // namespace gg
