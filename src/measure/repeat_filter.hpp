// SPDX-License-Identifier: GPL-3.0-or-later
// Immediate same-pair repeats as a measurement sees them in its own
// collision stream: a collision of disks i and j whose previous collisions
// (since the measurement began) were with each other, at most `window`
// earlier. Under GG_ROTATION_ROTATE_ANYWAY a rotation can leave a pair
// touching and approaching, and the pair collides again at once (docs/model.md);
// contact times computed as a tiny positive root instead of 0 put such a
// repeat 1e-16 to 1e-10 time units after its collision, while a genuine
// recollision of the same pair comes 1e-7 or more later (the histogram
// GG_MEASURE_REPEATS gives shows the empty gap), so any window in between
// separates the two; the default of the repeats kind is 1e-9. The engine's
// own flag (GG_COLLISION_REPEAT of a collision detail) agrees except for a
// pair's first collision after the measurement began, whose predecessor
// the measurement did not see (at R = 0.1, 1 of 40607 repeats in 50 time
// units). Working on plain gg_collision_event records, it applies to fed
// data as well.
#pragma once

#include <cstdint>
#include <vector>

#include "granulargas/granulargas.h"

namespace gg::measure {

class RepeatDetector {
public:
    // n disks; window > 0 (time).
    RepeatDetector(int64_t n, double window);

    struct Verdict {
        bool same_pair = false;  // both disks' previous collision was with each other
        bool repeat = false;     // ... and at most `window` ago
        double dt = 0;           // time since that collision (same_pair only)
    };
    // Classifies e and records it as both disks' last collision. Events
    // naming a disk outside [0, n) (fed data) are never repeats and leave
    // the state alone.
    Verdict classify(const gg_collision_event& e);

    // The events of ev[0, count) that are not repeats, in order, into out
    // (cleared first).
    void keep_non_repeats(const gg_collision_event* ev, int64_t count, std::vector<gg_collision_event>& out);

private:
    double window_;
    std::vector<int64_t> partner_;  // each disk's last partner, -1 for none
    std::vector<double> last_;      // and that collision's time
};

}  // namespace gg::measure
