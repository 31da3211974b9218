// SPDX-License-Identifier: GPL-3.0-or-later
#include "config/boundary_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/magnitude_limit.hpp"
#include "common/number_text.hpp"
#include "config/field_check.hpp"

namespace gg {

namespace {

// The vibrating wall: one of a walled axis, never reaching the middle of
// the box, never moving faster than a quarter of the speed limit, and, while
// it moves, with a period of at least GG_MIN_KICK_PERIOD_FRACTION of the
// time scale tau: a disk within the wall's reach needs a search step per
// period at least, so 1e98 periods per unit time (fuzz_config) would make
// an advance practically endless, as kicks that frequent would.
Failure check_vibration(const gg_config& c, const MixtureShape& shape, double sigma, double tau) {
    Failure f = ok();
    const FieldCheck check{"config.", f};
    if (check.bad_enum("vibrating_wall", c.vibrating_wall, 5) || check.bad_enum("vibration_path", c.vibration_path, 2) ||
        check.not_finite("vibration_amplitude", c.vibration_amplitude) ||
        check.not_finite("vibration_frequency", c.vibration_frequency) ||
        check.not_finite("vibration_phase", c.vibration_phase))
        return f;
    const double A = c.vibration_amplitude, L = c.box_length;
    const double vmax = speed_limit(c.mass * shape.m_max, c.n_particles, L);
    if (check.out_of_range("vibration_amplitude", A, A >= 0.0 && 2.0 * A + sigma * shape.d_max < 0.5 * L,
                           "[0, (L / 2 - the largest diameter) / 2)") ||
        check.out_of_range("vibration_frequency", c.vibration_frequency,
                           c.vibration_frequency >= 0.0 && A * c.vibration_frequency <= 0.25 * vmax,
                           "[0, inf) with A omega within a quarter of the speed limit " + number_text(vmax)))
        return f;
    const double omega_max = 2.0 * kPi / (GG_MIN_KICK_PERIOD_FRACTION * tau);
    if (check.out_of_range("vibration_frequency", c.vibration_frequency, A == 0.0 || c.vibration_frequency <= omega_max,
                           "[0, " + number_text(omega_max) +
                               "] while the wall moves: a period of at least GG_MIN_KICK_PERIOD_FRACTION of the "
                               "time scale sigma / u = " + number_text(tau) + " (as for the kick period)"))
        return f;
    if (c.vibrating_wall != GG_WALL_NONE) {
        const bool x = c.vibrating_wall == GG_WALL_X_LOW || c.vibrating_wall == GG_WALL_X_HIGH;
        if ((x ? c.boundary_x : c.boundary_y) != GG_BOUNDARY_WALLS)
            return fail(GG_ERR_INVALID_ARGUMENT,
                        std::string("config.vibrating_wall names a wall of the ") + (x ? "x" : "y") +
                            " axis, which is periodic; set " + (x ? "boundary_x" : "boundary_y") +
                            " = GG_BOUNDARY_WALLS",
                        "vibrating_wall");
    }
    return ok();
}

// Lees-Edwards shear (docs/shear.md): a periodic box without gravity, and the
// images' relative speed gamma_dot L within a quarter of the speed limit, so
// that the velocity a crossing of the sliding boundary adds stays far below it.
Failure check_shear(const gg_config& c, const MixtureShape& shape) {
    Failure f = ok();
    const FieldCheck check{"config.", f};
    const double gamma = c.shear_rate, L = c.box_length;
    const double vmax = speed_limit(c.mass * shape.m_max, c.n_particles, L);
    if (check.not_finite("shear_rate", gamma) ||
        check.out_of_range("shear_rate", gamma, gamma >= 0.0 && gamma * L <= 0.25 * vmax,
                           "[0, inf) with gamma_dot L within a quarter of the speed limit " + number_text(vmax) +
                               " (for the opposite sense, mirror x)"))
        return f;
    if (gamma == 0.0) return ok();
    const char* why = c.boundary_x != GG_BOUNDARY_PERIODIC || c.boundary_y != GG_BOUNDARY_PERIODIC
                          ? "needs both axes periodic (boundary_x = boundary_y = GG_BOUNDARY_PERIODIC)"
                      : c.gravity_x != 0.0 || c.gravity_y != 0.0 ? "needs gravity_x = gravity_y = 0"
                                                                 : nullptr;
    if (why)
        return fail(GG_ERR_INVALID_ARGUMENT, "config.shear_rate = " + number_text(gamma) + " (Lees-Edwards shear) " + why,
                    "shear_rate");
    return ok();
}

}  // namespace

// Walls and gravity (engine/boundary.hpp). The fall across the box, the
// most energy gravity can give, must stay within half the energy below
// which the speed limit needs no checks (engine/speed_guard.cpp).
Failure check_boundary(const gg_config& c, const MixtureShape& shape, double sigma, double tau) {
    Failure f = ok();
    const FieldCheck check{"config.", f};
    if (check.bad_enum("boundary_x", c.boundary_x, 2) || check.bad_enum("boundary_y", c.boundary_y, 2) ||
        check.not_finite("wall_restitution", c.wall_restitution) ||
        check.not_finite("wall_elastic_speed", c.wall_elastic_speed) || check.not_finite("gravity_x", c.gravity_x) ||
        check.not_finite("gravity_y", c.gravity_y))
        return f;
    if (check.out_of_range("wall_restitution", c.wall_restitution,
                           c.wall_restitution >= 0.0 && c.wall_restitution <= 1.0, "[0, 1]") ||
        check.out_of_range("wall_elastic_speed", c.wall_elastic_speed, c.wall_elastic_speed >= 0.0, "[0, inf)"))
        return f;
    if (check.not_finite("wall_tangential_restitution", c.wall_tangential_restitution) ||
        check.out_of_range("wall_tangential_restitution", c.wall_tangential_restitution,
                           c.wall_tangential_restitution >= -1.0 && c.wall_tangential_restitution <= 1.0,
                           "[-1, 1] (-1: smooth walls, +1: perfectly rough)"))
        return f;
    const double g[2] = {c.gravity_x, c.gravity_y};
    const int32_t kind[2] = {c.boundary_x, c.boundary_y};
    const char* names[2] = {"gravity_x", "gravity_y"};
    for (int k = 0; k < 2; ++k)
        if (g[k] != 0.0 && kind[k] != GG_BOUNDARY_WALLS)
            return fail(GG_ERR_INVALID_ARGUMENT,
                        std::string("config.") + names[k] + " = " + number_text(g[k]) +
                            " is along a periodic axis, where the disks would accelerate without bound; set " +
                            (k == 0 ? "boundary_x" : "boundary_y") + " = GG_BOUNDARY_WALLS or the component to 0",
                        names[k]);
    if (Failure v = check_vibration(c, shape, sigma, tau); v.failed()) return v;
    if (Failure v = check_shear(c, shape); v.failed()) return v;
    const double n = static_cast<double>(c.n_particles), L = c.box_length;
    // A driven scene's positions are kept from the epoch of the last kick,
    // r(e) = r - v (t - e) + g (t - e)^2 / 2: a drop over one period far
    // beyond the box would leave r(e) so far away that the positions lose
    // their bits (a fuzzed checkpoint with |g| T^2 = 1e264 L went non-finite).
    const double drop = (std::fabs(g[0]) + std::fabs(g[1])) * c.kick_period * c.kick_period;
    if (c.drive != GG_DRIVE_NONE && !(drop <= L))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "config.gravity_x, gravity_y: |g| T^2 = " + number_text(drop) + " exceeds the box length " +
                        number_text(L) + ": a disk would fall more than the box in one kick period",
                    g[0] != 0.0 ? "gravity_x" : "gravity_y");
    const double fall = n * c.mass * shape.m_max * (std::fabs(g[0]) + std::fabs(g[1])) * L;
    const double bound = 0.125 * GG_MAGNITUDE_LIMIT * std::min(0.5 / n, 0.5 * c.mass * shape.m_min / (L * L));
    if (!(fall <= bound))
        return fail(GG_ERR_OUT_OF_RANGE,
                    "config.gravity_x, gravity_y: N m |g| L = " + number_text(fall) + " exceeds " + number_text(bound) +
                        ", beyond which a fall across the box could take energies past GG_MAGNITUDE_LIMIT",
                    g[0] != 0.0 ? "gravity_x" : "gravity_y");
    return ok();
}

}  // namespace gg
