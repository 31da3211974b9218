// SPDX-License-Identifier: GPL-3.0-or-later
// A compensated sum (Neumaier's, with the error of each step by TwoSum), so that the cumulative injected and dissipated
// energies stay exact to round-off over 10^9 terms.
#pragma once

#include <cmath>

namespace gg {

class CompensatedSum {
public:
    // The rounding error of each addition by Knuth's TwoSum, exact for
    // either order of magnitudes, so the same as Neumaier's test of which
    // term is larger, without the branch: in a kick's sum of gains of
    // either sign that test is a coin flip.
    void add(double x) {
        const double t = sum_ + x;
        const double z = t - sum_;
        comp_ += (sum_ - (t - z)) + (x - z);
        sum_ = t;
    }
    double value() const { return sum_ + comp_; }
    void reset() { sum_ = comp_ = 0.0; }
    // Both parts, as a checkpoint keeps them (engine/saved_state.hpp).
    struct Parts {
        double sum, compensation;
    };
    Parts parts() const { return Parts{sum_, comp_}; }
    void set_parts(const Parts& p) {
        sum_ = p.sum;
        comp_ = p.compensation;
    }
private:
    double sum_ = 0.0;
    double comp_ = 0.0;
};

}  // namespace gg
