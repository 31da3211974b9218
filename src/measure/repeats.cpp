// SPDX-License-Identifier: GPL-3.0-or-later
// Immediate same-pair repeats (measure/repeat_filter.hpp has the
// definition): how many, how much of the dissipation they carry, the
// collision rate with and without them, how they chain, and the histogram
// of same-pair recollision times that separates them from genuine
// recollisions. Samples only time the rates: the rates cover the first to
// the last sample.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "measure/kinds.hpp"
#include "measure/repeat_filter.hpp"

namespace gg::measure {
namespace {

constexpr int64_t kMaxChain = 64;         // chains of kMaxChain repeats or more share the last bin
constexpr int kLowestLog10 = -16;         // recollision times, one bin per decade from 1e-16
constexpr int kDecades = 22;              // ... to 1e5 and beyond

class Repeats final : public Measurement {
public:
    Repeats(const gg_measure_def& d, const SimInfo& s)
        : Measurement(d, s), detector_(s.n, d.repeat_window), chains_(kMaxChain + 1, 0), recollisions_(kDecades, 0) {}

    Streams streams() const override { return Streams{true, false, true}; }
    std::vector<std::string> names() const override {
        return {"collisions", "repeats", "repeat_fraction", "repeat_dissipated_fraction", "rate",
                "rate_without_repeats", "chain_lengths", "recollision_log10_dt", "recollision_counts"};
    }

    void on_collisions(const gg_collision_event* ev, int64_t count) override {
        for (int64_t k = 0; k < count; ++k) {
            const RepeatDetector::Verdict v = detector_.classify(ev[k]);
            ++collisions_;
            dissipated_ += ev[k].energy_dissipated;
            if (v.same_pair && !v.repeat && v.dt > 0) {
                const int b = static_cast<int>(std::floor(std::log10(v.dt))) - kLowestLog10;
                ++recollisions_[static_cast<size_t>(std::clamp(b, 0, kDecades - 1))];
            }
            if (v.repeat) {
                ++repeats_;
                repeat_dissipated_ += ev[k].energy_dissipated;
                ++chain_;
                continue;
            }
            // A new collision closes the chain of the one before it.
            if (chain_ > 0 || open_) ++chains_[static_cast<size_t>(std::min(chain_, kMaxChain))];
            chain_ = 0;
            open_ = true;
        }
    }

    void on_sample(double time, const double*, const double*) override {
        if (samples_ == 0) first_time_ = time;
        ++samples_;
        last_time_ = time;
        at_last_ = collisions_;
        repeats_at_last_ = repeats_;
    }

    void reset() override {
        collisions_ = repeats_ = chain_ = samples_ = at_last_ = repeats_at_last_ = 0;
        open_ = false;
        dissipated_ = repeat_dissipated_ = 0;
        std::fill(chains_.begin(), chains_.end(), 0);
        std::fill(recollisions_.begin(), recollisions_.end(), 0);
    }

    void compute(ResultSet& out) const override {
        out.scalar("collisions", static_cast<double>(collisions_));
        out.scalar("repeats", static_cast<double>(repeats_));
        if (collisions_ > 0)
            out.scalar("repeat_fraction", static_cast<double>(repeats_) / static_cast<double>(collisions_));
        else
            out.unavailable("repeat_fraction", GG_ERR_NOT_ENOUGH_DATA, "no collision yet");
        if (dissipated_ > 0)
            out.scalar("repeat_dissipated_fraction", repeat_dissipated_ / dissipated_);
        else
            out.unavailable("repeat_dissipated_fraction", GG_ERR_NOT_ENOUGH_DATA, "no energy dissipated yet");
        const double span = last_time_ - first_time_;
        if (samples_ >= 2 && span > 0) {
            out.scalar("rate", static_cast<double>(at_last_) / span);
            out.scalar("rate_without_repeats", static_cast<double>(at_last_ - repeats_at_last_) / span);
        } else {
            const std::string why = std::to_string(samples_) + " samples: the rates need two";
            out.unavailable("rate", GG_ERR_NOT_ENOUGH_DATA, why);
            out.unavailable("rate_without_repeats", GG_ERR_NOT_ENOUGH_DATA, why);
        }
        std::vector<double> chains(chains_.begin(), chains_.end());
        if (open_) chains[static_cast<size_t>(std::min(chain_, kMaxChain))] += 1;  // the last collision's chain
        out.set("chain_lengths", chains);
        std::vector<double> edges, counts(recollisions_.begin(), recollisions_.end());
        for (int b = 0; b < kDecades; ++b) edges.push_back(kLowestLog10 + b);
        out.set("recollision_log10_dt", edges);
        out.set("recollision_counts", counts);
    }

private:
    RepeatDetector detector_;
    int64_t collisions_ = 0, repeats_ = 0;
    double dissipated_ = 0, repeat_dissipated_ = 0;
    int64_t chain_ = 0;  // repeats since the last collision that was not one
    bool open_ = false;  // a collision that was not a repeat has been seen
    std::vector<int64_t> chains_, recollisions_;
    int64_t samples_ = 0, at_last_ = 0, repeats_at_last_ = 0;
    double first_time_ = 0, last_time_ = 0;
};

void defaults(gg_measure_def& d) {
    d.interval = 1.0;
    d.repeat_window = 1e-9;
}

Failure make(const gg_measure_def& d, const SimInfo& s, std::unique_ptr<Measurement>& out) {
    if (Failure f = require_positive(d.repeat_window, "repeat_window"); f.failed()) return f;
    out = std::make_unique<Repeats>(d, s);
    return ok();
}

}  // namespace

const KindEntry kRepeatsKind{GG_MEASURE_REPEATS, "repeats", defaults, make};

}  // namespace gg::measure
