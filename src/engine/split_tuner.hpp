// SPDX-License-Identifier: GPL-3.0-or-later
// Whether a kick's passes run split over the pool or on the calling thread,
// chosen by timing both (engine/engine_threads.cpp). Both give the same bits,
// so the choice is free to change from kick to kick; on a machine whose
// cores are shared (the second thread waiting for one) or whose caches the
// split thrashes, the serial passes can be the faster, and two threads must
// never run slower than one. Every kEvery kicks a trial runs each mode
// (serial, split, split with the window's events by groups) in turn for
// kSettle + kSamples kicks: the first kSettle periods of a mode are not
// counted, as they pay for the change itself (the disks' records moving
// between the cores' caches, and, on a new pool, its first allocations);
// the medians of the others' wall times (kick to kick) choose the mode of
// the kicks up to the next trial: a later mode only if strictly faster. A
// trial kick that also builds a near list weighs little in the median of
// its mode.
#pragma once

#include <algorithm>
#include <cstdint>

namespace gg {

class SplitTuner {
public:
    static constexpr int kEvery = 256;
    static constexpr int kSettle = 1;
    static constexpr int kSamples = 5;
    // The modes: the passes serial; split; split, and the window's events
    // by groups where the scene allows (engine_groups.cpp), which can cost
    // more than they save where the groups are large.
    static constexpr int kModes = 3;
    // The kicks of one mode's run in a trial, and of a trial.
    static constexpr int kRun = kSettle + kSamples;
    static constexpr int kTrial = kModes * kRun;

    // The mode of the coming kick.
    bool split() const { return mode_ >= 1; }
    bool groups() const { return mode_ == 2; }
    // The period of the kick made in the present mode took `seconds`.
    void record(double seconds) {
        const int phase = static_cast<int>(count_ % kEvery);
        if (phase < kTrial) {
            const int k = phase % kRun;
            if (k >= kSettle) samples_[phase / kRun][k - kSettle] = seconds;
        }
        ++count_;
        const int next = static_cast<int>(count_ % kEvery);
        if (next < kTrial) {
            mode_ = next / kRun;
        } else if (next == kTrial) {
            int best = 0;  // a mode wins only if strictly faster than the ones before it
            for (int m = 1; m < kModes; ++m)
                if (median(samples_[m]) < median(samples_[best])) best = m;
            mode_ = best;
            chosen_ += best >= 1 ? 1 : 0;
            chosen_groups_ += best == 2 ? 1 : 0;
            ++trials_;
        }
    }
    // Trials so far, how many of them chose the split, and how many the
    // split with the groups.
    int64_t trials() const { return trials_; }
    int64_t chosen() const { return chosen_; }
    int64_t chosen_groups() const { return chosen_groups_; }

private:
    static double median(const double (&s)[kSamples]) {
        double v[kSamples];
        std::copy(s, s + kSamples, v);
        std::sort(v, v + kSamples);
        return kSamples % 2 ? v[kSamples / 2] : 0.5 * (v[kSamples / 2 - 1] + v[kSamples / 2]);
    }
    int64_t count_ = 0;
    int mode_ = 0;
    double samples_[kModes][kSamples] = {};
    int64_t trials_ = 0, chosen_ = 0, chosen_groups_ = 0;
};

}  // namespace gg
