// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace gg {

CellGrid::CellGrid(double L, double sigma, int64_t n, double min_cell) : length_(L) {
    // Cells at least one diameter (and at least min_cell) wide, so that one
    // layer of neighbours suffices.
    double m = std::floor(L / (std::max(sigma, min_cell) * (1.0 + 1e-12)));
    // At most about 8 cells per disk: tiny disks in a big box would
    // otherwise ask for gigabytes of empty cells (found by fuzz_config).
    m = std::min(m, std::floor(std::sqrt(8.0 * static_cast<double>(n))) + 1.0);
    if (m < 3.0) m = 3.0;  // keep offsets -1, 0, +1 distinct cells
    if (m > 46340.0) m = 46340.0;  // M^2 fits in int32 cell indices
    m_ = static_cast<int32_t>(m);
    cell_size_ = L / m_;
    inv_cell_size_ = m_ / L;
    k_ = std::max<int32_t>(1, static_cast<int32_t>(std::ceil(sigma * (1.0 + 1e-12) / cell_size_)));
    head_.assign(static_cast<size_t>(m_) * m_, -1);
    next_.assign(static_cast<size_t>(n), -1);
    coord_.assign(static_cast<size_t>(n), Coord{});
}

void CellGrid::insert(int32_t i, const Coord& c) {
    const int64_t f = flat(c);
    coord_[i] = c;
    next_[i] = head_[f];
    head_[f] = i;
}

void CellGrid::remove(int32_t i) {
    int32_t* link = &head_[flat(coord_[i])];
    while (*link != i) {
        if (*link < 0) return;  // not filed: nothing to unlink
        link = &next_[*link];
    }
    *link = next_[i];
    next_[i] = -1;
}

void CellGrid::clear_heads(int64_t c0, int64_t c1) { std::fill(head_.begin() + c0, head_.begin() + c1, -1); }

void CellGrid::file_sorted(int32_t k0, int32_t k1, const Coord* coords) {
    const int32_t n = static_cast<int32_t>(next_.size());
    for (int32_t k = k0; k < k1; ++k) {
        const int64_t f = flat(coords[k]);
        coord_[k] = coords[k];
        next_[k] = k > 0 && flat(coords[k - 1]) == f ? k - 1 : -1;
        if (k + 1 == n || flat(coords[k + 1]) != f) head_[f] = k;
    }
}

void CellGrid::clear() {
    std::fill(head_.begin(), head_.end(), -1);
    std::fill(next_.begin(), next_.end(), -1);
}

}  // namespace gg
