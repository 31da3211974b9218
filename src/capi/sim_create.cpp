// SPDX-License-Identifier: GPL-3.0-or-later
// A new simulation from a configuration (and a mixture): the checks, the
// initial positions, velocities and spins. gg_sim_create and
// gg_sim_create_mixture differ only in the mixture.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "capi/sim_create.hpp"
#include "config/mixture.hpp"
#include "init/compress.hpp"
#include "init/initial_state.hpp"

namespace gg {

namespace {

// The initial positions of `init`, or why there are none.
bool place(const EngineParams& p, int32_t how, Xoshiro256pp& rng, std::vector<Vec>& r, std::string& why) {
    const bool mixed = !p.mixture.empty();
    const auto diameters = [&] {
        return mixed ? p.mixture.by_disk([](const Species& s) { return s.diameter; })
                     : std::vector<double>(static_cast<size_t>(p.n), p.diameter);
    };
    const WallBand walled = wall_band(p.boundary, 0.0);
    switch (how) {
        case GG_INIT_SQUARE_LATTICE:
            return place_square_lattice(p.box_length, p.diameter, p.n, r, why);
        case GG_INIT_HEX_LATTICE:
            return place_hex_lattice(p.box_length, p.diameter, p.n, r, why);
        case GG_INIT_COMPRESSED:
            return place_compressed(p.box_length, diameters(), rng, r, why);
        default:
            return mixed ? place_random_sized(p.box_length, diameters(), rng, r, why, walled)
                         : place_random(p.box_length, p.diameter, p.n, rng, r, why, walled);
    }
}

// The lattices and the compression know no walls: a start that puts a disk
// into one is refused.
bool clear_of_walls(const EngineParams& p, int32_t how, const std::vector<Vec>& r, std::string& why) {
    if (!p.boundary.any_wall()) return true;
    const std::vector<double> d = !p.mixture.empty() ? p.mixture.by_disk([](const Species& s) { return s.diameter; })
                                                     : std::vector<double>(static_cast<size_t>(p.n), p.diameter);
    const int32_t k = find_wall_overlap(p.box_length, d, r, wall_band(p.boundary, 0.0), 0.0);
    if (k < 0) return true;
    why = "init_positions = " + std::to_string(how) + " puts disk " + std::to_string(k) +
          " into a wall (only GG_INIT_RANDOM places disks clear of walls)";
    return false;
}

}  // namespace

Failure build_sim(const gg_config& c, const gg_mixture* mixture, std::unique_ptr<gg_sim>& out) {
    EngineParams p;
    InitSpec init;
    MixtureShape shape;
    if (mixture) {
        Failure f = check_mixture(c, *mixture, shape);
        if (f.failed()) return f;
    }
    Failure f = translate_config(c, p, init, mixture ? &shape : nullptr);
    if (f.failed()) return f;
    if (mixture) apply_mixture(c, *mixture, p);
    auto sim = std::make_unique<gg_sim>(p, init);
    RandomStreams& streams = sim->engine.streams();
    std::vector<Vec> r;
    std::string why;
    if (!place(p, init.positions, streams.placement, r, why) || !clear_of_walls(p, init.positions, r, why))
        return fail(GG_ERR_PLACEMENT_FAILED, "gg_sim_create: " + why);
    const bool maxwell = init.velocities == GG_INIT_MAXWELL;
    std::vector<Vec> v(static_cast<size_t>(p.n));
    if (maxwell && !mixture) v = maxwell_velocities(p.n, init.kT, p.mass, streams.velocities);
    if (maxwell && mixture)
        v = maxwell_velocities_mixed(p.mixture.by_disk([](const Species& s) { return s.mass; }), init.kT,
                                     streams.velocities);
    sim->engine.set_state(r, v);
    if (maxwell && keeps_spins(p) && p.n > 1) {
        std::vector<double> inertia(static_cast<size_t>(p.n));
        for (int32_t i = 0; i < p.n; ++i) {
            const DiskKinds::Kind& k = sim->engine.kinds().kind(sim->engine.species(i));
            inertia[static_cast<size_t>(i)] = k.inertia * k.mass * k.radius * k.radius;
        }
        sim->engine.set_spins(maxwell_spins(inertia, init.kT, streams.velocities));
    }
    const Engine::Check check = sim->engine.check();
    if (!check.finite || !std::isfinite(sim->engine.kinetic_energy() + sim->engine.rotational_energy()))
        return fail(GG_ERR_OUT_OF_RANGE, "gg_sim_create: init_kT / mass = " + std::to_string(init.kT / p.mass) +
                                             " gives velocities or energies that overflow double precision");
    sim->engine.set_threads(c.threads);
    out = std::move(sim);
    return ok();
}

}  // namespace gg
