// SPDX-License-Identifier: GPL-3.0-or-later
// describe_run(): the lines printed after a run, one per headline result of
// each measurement, with where its error comes from.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "run/run.hpp"
#include "run/summary.hpp"

namespace ggp {

namespace {

class Lines {
public:
    Lines(const Scene& scene, const RunOutcome& out) : scene_(scene), summary_(summarise(scene, out.replicas)) {}

    void line(const std::string& label, const std::string& text) {
        s_ << "  " << label;
        for (size_t i = label.size(); i < 28; ++i) s_ << ' ';
        s_ << text << "\n";
    }
    const Estimate* get(const std::string& key) const {
        for (const auto& [k, e] : summary_)
            if (k == key) return &e;
        return nullptr;
    }
    // A finite summary of key, or nullptr.
    const Estimate* value(const std::string& key) const {
        const Estimate* e = get(key);
        return e && std::isfinite(e->mean) ? e : nullptr;
    }
    static std::string error_note(const Estimate& e) {
        if (e.error_from == "replicas") return "error from " + std::to_string(e.n) + " independent replicas";
        if (e.error_from == "blocks within one replica")
            return "error from blocks of one replica: too small unless blocks outlast the correlation time";
        return "no error estimate";
    }
    void measurement(const MeasureSpec& m, const gg_config& c);
    std::string text() const { return s_.str(); }
    const Scene& scene_;

private:
    void energy(const MeasureSpec& m, const gg_config& c);
    std::vector<std::pair<std::string, Estimate>> summary_;
    std::ostringstream s_;
};

void Lines::energy(const MeasureSpec& m, const gg_config& c) {
    const std::string p = m.name + ".";
    const Estimate* mean = value(p + "mean");
    if (m.during != During::burn_in && mean) {
        char b[64];
        std::snprintf(b, sizeof b, "%g", c.mass);
        // Without a drive an inelastic gas cools: its mean is over a changing energy.
        // A vibrating wall drives the gas as kicks do.
        const bool free = c.drive == GG_DRIVE_NONE &&
                          !(c.vibrating_wall != GG_WALL_NONE && c.vibration_amplitude > 0 && c.vibration_frequency > 0);
        line(free ? "mean energy per disk" : "steady energy per disk",
             "E = (1/2) m <v^2> = " + plus_minus(mean->mean, mean->error) + "  (" +
                 (free ? "no drive: steady only if elastic; " : "") + "m = " + b +
                                           "; " + error_note(*mean) + (scene_.builtin ? "; paper: 1.21e-03" : "") + ")");
    }
    if (m.during == During::run && mean) return;  // a steady window: its fit is no relaxation time
    const Estimate* tau = get(p + "tau");
    if (tau && std::isfinite(tau->mean))
        line("relaxation time", "tau = " + plus_minus(tau->mean, tau->error) + "  (fit E_inf + A exp(-t/tau) over \"" +
                                    m.name + "\"; " + error_note(*tau) + (scene_.builtin ? "; paper: 2.63" : "") + ")");
    else if (tau && !tau->note.empty())
        line("relaxation time", "none fitted over \"" + m.name + "\": " + tau->note);
}

void Lines::measurement(const MeasureSpec& m, const gg_config& c) {
    const std::string p = m.name + ".";
    auto pm = [](const Estimate* e) { return e ? plus_minus(e->mean, e->error) : std::string("?"); };
    if (m.kind == "energy") {
        energy(m, c);
    } else if (const Estimate* r = m.kind == "collision_rate" ? value(p + "rate") : nullptr) {
        line("collision rate", "gamma = " + pm(r) + " per unit time, whole system  (" + error_note(*r) + ")");
    } else if (const Estimate* t = m.kind == "velocity" ? value(p + "T_g") : nullptr) {
        const Estimate* a2 = get(p + "a2");
        line("granular temperature",
             "T_g = <v^2> = " + pm(t) + (a2 ? ", a2 = " + pm(a2) : std::string()) + "  (" + error_note(*t) + ")");
    } else if (const Estimate* a = m.kind == "dissipation_places" ? value(p + "alpha") : nullptr) {
        line("dissipation places", "P(f) ~ f^-alpha, alpha = " + pm(a));
    } else if (const Estimate* mu = m.kind == "dissipated_energy" ? value(p + "mu") : nullptr) {
        const Estimate* cut = value(p + "cutoff");
        line("dissipated energy", "P(dE) ~ dE^-mu, mu = " + pm(mu) + (cut ? ", Delta = " + pm(cut) : std::string()));
    } else if (const Estimate* b1 = m.kind == "structure" ? value(p + "beta1") : nullptr) {
        const Estimate* b2 = get(p + "beta2");
        line("structure factors", "beta1 = " + pm(b1) + (b2 ? ", beta2 = " + pm(b2) : std::string()));
    } else if (const Estimate* lo = m.kind == "tracers" ? value(p + "slope_low") : nullptr) {
        line("tracer spectrum", "slopes " + pm(lo) + " (low f), " + pm(get(p + "slope_high")) + " (high f)");
    } else if (const Estimate* f = m.kind == "repeats" ? value(p + "repeat_fraction") : nullptr) {
        line("immediate repeats", pm(f) + " of the collisions; rate " + pm(value(p + "rate")) + ", without them " +
                                      pm(value(p + "rate_without_repeats")));
    } else if (const Estimate* w = m.kind == "place_windows" ? value(p + "alpha") : nullptr) {
        line("places per window", "alpha = " + pm(w) + ", index of dispersion " + pm(value(p + "dispersion")) +
                                      " (the disks' " + pm(value(p + "disk_dispersion")) + ")");
    }
}

}  // namespace

std::string describe_run(const Scene& scene, const RunOutcome& out) {
    Lines s(scene, out);
    const gg_config& c = out.replicas.empty() ? scene.config : out.replicas[0].config;
    const int64_t n = scene.replicas;
    char head[512];
    std::snprintf(head, sizeof head,
                  "granulargas %s: scene \"%s\": N = %lld, phi = %.4g, R = %.4g, dV = %.4g, T = %.4g, m = %.4g; "
                  "%lld replica%s (seed %llu%s)\n",
                  program_version().c_str(), scene.name.c_str(), static_cast<long long>(c.n_particles), c.area_fraction,
                  c.restitution, c.kick_amplitude, c.kick_period, c.mass, static_cast<long long>(n), n == 1 ? "" : "s",
                  static_cast<unsigned long long>(out.replicas.empty() ? scene.seed : out.replicas[0].seed),
                  n > 1 ? (" to " + std::to_string(out.replicas.back().seed)).c_str() : "");
    std::string text = head;
    for (const MeasureSpec& m : scene.measures) s.measurement(m, c);
    double worst = 0, injected = 0;
    int64_t collisions = 0;
    bool rough = false, walls = false;
    int64_t wall_collisions = 0;
    double wall_lost = 0, wall_given = 0, potential = 0;
    for (const ReplicaResult& r : out.replicas) {
        rough = rough || r.counters.rotational_energy != 0;
        walls = walls || has_walls_or_gravity(r.config);
        wall_collisions += r.counters.wall_collisions;
        wall_lost += r.counters.energy_dissipated_walls;
        wall_given += r.counters.energy_injected_walls;
        potential += r.counters.potential_energy;
        worst = std::max(worst, std::fabs(r.counters.balance()));
        injected += r.counters.energy_injected;
        collisions += r.counters.collisions;
    }
    char b[256];
    const double per = 1.0 / static_cast<double>(std::max<size_t>(1, out.replicas.size()));
    std::snprintf(b, sizeof b, "E0 %s+ injected - dissipated - E%s%s = %.1e at worst (of %.3g injected per replica)",
                  walls ? "+ U0 " : "", rough ? " - E_rot" : "", walls ? " - U" : "", worst, injected * per);
    s.line("energy balance", b);
    if (walls) {
        std::snprintf(b, sizeof b,
                      "%.3g wall collisions per replica; at the walls %.4g dissipated, %.4g injected by the vibrating "
                      "wall; potential energy U = -sum m g.r %.4g (means per replica)",
                      static_cast<double>(wall_collisions) * per, wall_lost * per, wall_given * per, potential * per);
        s.line("walls", b);
    }
    std::snprintf(b, sizeof b, "%.3g collisions in %.1f s of wall time (%.3g per second)", static_cast<double>(collisions),
                  out.wall_seconds, static_cast<double>(collisions) / std::max(out.wall_seconds, 1e-9));
    s.line("run", b);
    s.line("files", out.dir + "/ (run.json, summary.csv, results.csv, one CSV per measurement)");
    if (!out.figures.empty()) {
        std::string f;
        for (const std::string& p : out.figures) f += (f.empty() ? "" : ", ") + p;
        s.line("figures", f);
    } else {
        s.line("figures", out.figures_note);
    }
    return text + s.text();
}

}  // namespace ggp
