// SPDX-License-Identifier: GPL-3.0-or-later
// Whether a kick's passes run split over the pool or on the calling thread,
// chosen by timing both (engine/engine_threads.cpp). Both give the same bits,
// so the choice is free to change from kick to kick; on a machine whose
// cores are shared (the second thread waiting for one) or whose caches the
// split thrashes, the serial passes can be the faster, and two threads must
// never run slower than one. Every kEvery kicks a trial runs kSamples kicks
// of each mode, alternating (serial first); the medians of their periods'
// wall times (kick to kick: the passes and the window's events, by groups
// where the passes split) choose the mode of the kicks up to the next
// trial: split only if strictly faster. A trial kick that also builds a
// near list weighs little in the median of its mode.
#pragma once

#include <algorithm>
#include <cstdint>

namespace gg {

class SplitTuner {
public:
    static constexpr int kEvery = 256;
    static constexpr int kSamples = 4;

    // The mode of the coming kick.
    bool split() const { return split_; }
    // The period of the kick made in the mode split() took `seconds`.
    void record(double seconds) {
        const int phase = static_cast<int>(count_ % kEvery);
        if (phase < 2 * kSamples) samples_[phase % 2][phase / 2] = seconds;
        ++count_;
        const int next = static_cast<int>(count_ % kEvery);
        if (next < 2 * kSamples)
            split_ = next % 2 == 1;
        else if (next == 2 * kSamples) {
            split_ = median(samples_[1]) < median(samples_[0]);
            chosen_ += split_ ? 1 : 0;
            ++trials_;
        }
    }
    // Trials so far, and how many of them chose the split.
    int64_t trials() const { return trials_; }
    int64_t chosen() const { return chosen_; }

private:
    static double median(const double (&s)[kSamples]) {
        double v[kSamples];
        std::copy(s, s + kSamples, v);
        std::sort(v, v + kSamples);
        return 0.5 * (v[kSamples / 2 - 1] + v[kSamples / 2]);
    }
    int64_t count_ = 0;
    bool split_ = false;
    double samples_[2][kSamples] = {};
    int64_t trials_ = 0, chosen_ = 0;
};

}  // namespace gg
