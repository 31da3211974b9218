// SPDX-License-Identifier: GPL-3.0-or-later
// The neighbour block of a cell in a Lees-Edwards box (engine_shear.cpp,
// docs/shear.md): included by engine.cpp, whose crossings search it next to
// the sliding boundary, and by engine_shear.cpp.
#pragma once

#include <algorithm>

#include "engine/engine.hpp"

namespace gg {

// Calls f(j, shift, image_vx) for every disk j (and image) of the block of
// cell c at time t. Rows within the box are the periodic block's. A row
// w boxes up (w = +-1 for one layer of cells) holds images shifted by
// (w delta(t), w L) and moving at w gamma_dot L along x; as delta grows
// through the current cell interval [q cs, (q + 1) cs] (until shear_.next_shift)
// the images of a column c' lie in columns c' + w q .. c' + w (q + 1), so
// the columns whose images can neighbour c's block over the whole interval
// are visited, one more on each side for the round-off of delta(t). The set
// is fixed between shift events, which re-predict the disks next to the
// boundary (process_shift), so a pair is never missed by an image sliding
// into the block unseen.
template <class F>
void Engine::for_each_sheared_neighbour(const CellGrid::Coord& c, double t, F&& f) const {
    const int32_t m = grid_.cells_per_side(), k = grid_.layers();
    const double L = params_.box_length, delta = shear_delta(t);
    for (int32_t oy = -k; oy <= k; ++oy) {
        const int32_t cy = c[1] + oy;
        const int32_t w = cy >= 0 ? cy / m : -((m - 1 - cy) / m);  // floor(cy / m)
        Vec shift;
        shift[0] = w * delta;
        shift[1] = w * L;
        const double image_vx = w * shear_.speed;
        int32_t x0 = c[0] - k, x1 = c[0] + k;
        if (w != 0) {
            const int32_t a = w * shear_.q, b = w * (shear_.q + 1);
            x0 -= std::max(a, b) + 1;
            x1 -= std::min(a, b) - 1;
        }
        grid_.for_each_in_row(cy - w * m, x0, x1, shift, [&](int32_t j, const Vec& s) { f(j, s, image_vx); });
    }
}

}  // namespace gg
