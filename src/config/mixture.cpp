// SPDX-License-Identifier: GPL-3.0-or-later
#include "config/mixture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/number_text.hpp"

namespace gg {

void fill_default_mixture(gg_mixture& m) {
    m = gg_mixture{};
    m.struct_size = sizeof(gg_mixture);
    m.species_count = 1;
}

namespace {

std::string at(const char* name, int64_t k) { return std::string("mixture->") + name + "[" + std::to_string(k) + "]"; }

// Each of the S values of an optional array: finite and inside [lo, hi]
// (lo excluded when `open_lo`).
Failure check_values(const double* a, int32_t s, double lo, double hi, bool open_lo, const char* name,
                     const char* range) {
    if (!a) return ok();
    for (int32_t k = 0; k < s; ++k) {
        if (!std::isfinite(a[k])) return fail(GG_ERR_NOT_FINITE, at(name, k) + " is not finite", name);
        if (!((open_lo ? a[k] > lo : a[k] >= lo) && a[k] <= hi))
            return fail(GG_ERR_OUT_OF_RANGE, at(name, k) + " = " + number_text(a[k]) + " is outside " + range, name);
    }
    return ok();
}

// The disks of each species, from counts or from the per-disk array.
Failure count_species(const gg_config& c, const gg_mixture& m, std::vector<int64_t>& count) {
    const int32_t s = m.species_count;
    count.assign(static_cast<size_t>(s), 0);
    if (!m.counts && !m.species)
        return fail(GG_ERR_NULL_POINTER, "mixture->counts and mixture->species are both NULL; give one of them",
                    "counts");
    if (m.counts && m.species)
        return fail(GG_ERR_INVALID_ARGUMENT,
                    "mixture->counts and mixture->species are both given; give one of them", "species");
    if (m.species) {
        for (int64_t i = 0; i < c.n_particles; ++i) {
            if (m.species[i] < 0 || m.species[i] >= s)
                return fail(GG_ERR_OUT_OF_RANGE,
                            at("species", i) + " = " + std::to_string(m.species[i]) + " is not a species in [0, " +
                                std::to_string(s) + ")",
                            "species");
            ++count[static_cast<size_t>(m.species[i])];
        }
        return ok();
    }
    int64_t total = 0;
    for (int32_t k = 0; k < s; ++k) {
        if (m.counts[k] < 0 || m.counts[k] > c.n_particles)
            return fail(GG_ERR_OUT_OF_RANGE, at("counts", k) + " = " + std::to_string(m.counts[k]) + " is outside [0, N]",
                        "counts");
        count[static_cast<size_t>(k)] = m.counts[k];
        total += m.counts[k];
    }
    if (total != c.n_particles)
        return fail(GG_ERR_INVALID_ARGUMENT,
                    "mixture->counts add up to " + std::to_string(total) + ", not config.n_particles = " +
                        std::to_string(c.n_particles),
                    "counts");
    return ok();
}

Failure check_restitution(const gg_mixture& m) {
    const int32_t s = m.species_count;
    if (!m.restitution) return ok();
    for (int32_t a = 0; a < s; ++a)
        for (int32_t b = 0; b < s; ++b) {
            const double r = m.restitution[a * s + b], q = m.restitution[b * s + a];
            if (std::isnan(r) != std::isnan(q) || (!std::isnan(r) && r != q))
                return fail(GG_ERR_INVALID_ARGUMENT,
                            at("restitution", a * s + b) + " and " + at("restitution", b * s + a) +
                                " differ; the table must be symmetric",
                            "restitution");
            if (std::isnan(r)) continue;
            if (!std::isfinite(r))
                return fail(GG_ERR_NOT_FINITE, at("restitution", a * s + b) + " is infinite", "restitution");
            if (!(r >= 0.0 && r <= 1.0))
                return fail(GG_ERR_OUT_OF_RANGE,
                            at("restitution", a * s + b) + " = " + number_text(r) +
                                " is outside [0, 1] (NaN: the configuration's)",
                            "restitution");
        }
    return ok();
}

double value_or(const double* a, int32_t k, double fallback) { return a ? a[k] : fallback; }

}  // namespace

Failure check_mixture(const gg_config& c, const gg_mixture& m, MixtureShape& shape) {
    if (m.species_count < 1 || m.species_count > GG_MAX_SPECIES)
        return fail(GG_ERR_OUT_OF_RANGE,
                    "mixture->species_count = " + std::to_string(m.species_count) + " is outside [1, GG_MAX_SPECIES = " +
                        std::to_string(GG_MAX_SPECIES) + "]",
                    "species_count");
    const int32_t s = m.species_count;
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<int64_t> count;
    Failure f = count_species(c, m, count);
    if (!f.failed()) f = check_values(m.diameters, s, 0.0, inf, true, "diameters", "(0, inf)");
    if (!f.failed())
        f = check_values(m.masses, s, 1.0 / GG_MAGNITUDE_LIMIT, GG_MAGNITUDE_LIMIT, false, "masses",
                         "[1 / GG_MAGNITUDE_LIMIT, GG_MAGNITUDE_LIMIT]");
    if (!f.failed()) f = check_values(m.inertia, s, 0.0, 1.0, true, "inertia", "(0, 1]");
    if (!f.failed()) f = check_values(m.kick_amplitudes, s, 0.0, inf, false, "kick_amplitudes", "[0, inf)");
    if (!f.failed()) f = check_restitution(m);
    if (f.failed()) return f;
    shape = MixtureShape{0.0, inf, 0.0, inf, 0.0, 0.0};
    for (int32_t k = 0; k < s; ++k) {
        const double d = value_or(m.diameters, k, 1.0), w = value_or(m.masses, k, 1.0);
        const double mass = c.mass * w;
        if (!(mass >= 1.0 / GG_MAGNITUDE_LIMIT && mass * static_cast<double>(c.n_particles) <= GG_MAGNITUDE_LIMIT))
            return fail(GG_ERR_OUT_OF_RANGE,
                        at("masses", k) + " x config.mass = " + number_text(mass) +
                            " is outside [1 / GG_MAGNITUDE_LIMIT, GG_MAGNITUDE_LIMIT / N] (energies would overflow)",
                        "masses");
        const double q = value_or(m.inertia, k, c.inertia);
        if (!(q * mass >= 1.0 / GG_MAGNITUDE_LIMIT))
            return fail(GG_ERR_OUT_OF_RANGE,
                        at("inertia", k) + " x its mass = " + number_text(q * mass) +
                            " is below 1 / GG_MAGNITUDE_LIMIT (the spins' impulses would overflow)",
                        "inertia");
        const double amplitude = value_or(m.kick_amplitudes, k, c.kick_amplitude);
        if (c.drive != GG_DRIVE_NONE && !(amplitude <= speed_limit(mass, c.n_particles, c.box_length)))
            return fail(GG_ERR_OUT_OF_RANGE,
                        at("kick_amplitudes", k) + " = " + number_text(amplitude) +
                            " exceeds the largest speed for which m N v^2 and (v L)^2 stay below GG_MAGNITUDE_LIMIT",
                        "kick_amplitudes");
        shape.sum_d2 += static_cast<double>(count[static_cast<size_t>(k)]) * d * d;
        shape.d_min = std::min(shape.d_min, d);
        shape.d_max = std::max(shape.d_max, d);
        shape.m_min = std::min(shape.m_min, w);
        shape.m_max = std::max(shape.m_max, w);
        if (c.drive != GG_DRIVE_NONE) shape.amplitude_max = std::max(shape.amplitude_max, amplitude);
    }
    return ok();
}

void apply_mixture(const gg_config& c, const gg_mixture& m, EngineParams& p) {
    const int32_t s = m.species_count;
    SpeciesTable& t = p.mixture;
    t.diameter_unit = p.diameter;
    t.mass_unit = c.mass;
    t.species.resize(static_cast<size_t>(s));
    for (int32_t k = 0; k < s; ++k) {
        Species& sp = t.species[static_cast<size_t>(k)];
        sp.diameter = p.diameter * value_or(m.diameters, k, 1.0);
        sp.mass = c.mass * value_or(m.masses, k, 1.0);
        sp.inertia = value_or(m.inertia, k, c.inertia);
        sp.kick_amplitude = c.drive == GG_DRIVE_NONE ? 0.0 : value_or(m.kick_amplitudes, k, c.kick_amplitude);
        sp.relative_diameter = value_or(m.diameters, k, 1.0);
        sp.relative_mass = value_or(m.masses, k, 1.0);
    }
    t.restitution.assign(static_cast<size_t>(s) * static_cast<size_t>(s), std::numeric_limits<double>::quiet_NaN());
    if (m.restitution)
        for (size_t k = 0; k < t.restitution.size(); ++k) t.restitution[k] = m.restitution[k];
    t.of_disk.resize(static_cast<size_t>(c.n_particles));
    if (m.species) {
        for (int64_t i = 0; i < c.n_particles; ++i) t.of_disk[static_cast<size_t>(i)] = m.species[i];
    } else {
        int64_t i = 0;
        for (int32_t k = 0; k < s; ++k)
            for (int64_t q = 0; q < m.counts[k]; ++q) t.of_disk[static_cast<size_t>(i++)] = k;
    }
    p.diameter = t.largest_diameter();
    p.mass = c.mass;
}

}  // namespace gg
