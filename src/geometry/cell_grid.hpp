// SPDX-License-Identifier: GPL-3.0-or-later
// Periodic cell grid: the box is cut into M^D equal cells of side L / M, and
// each cell keeps an intrusive singly linked list of the disks inside it.
// Singly: a removal walks its cell's list from the head (a cell holds about
// one disk), and a move then writes no other disk's links, where a doubly
// linked list would write two neighbours' back links at every cell crossing.
//
// A disk can only touch disks in the (2K+1)^D cells around its own, where K
// is the number of cell layers needed to cover one diameter. Each offset in
// that block names one periodic image (the shift of the neighbour's
// position), so even boxes only a few diameters wide (M < 3 diameters) are
// searched exactly: the same disk may then appear under several offsets,
// once per image.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/vec.hpp"

namespace gg {

class CellGrid {
public:
    using Coord = std::array<int32_t, kDim>;

    CellGrid() = default;
    // Builds an empty grid for n disks of diameter sigma in a box of side L,
    // with cells no smaller than min_cell (and never smaller than sigma).
    CellGrid(double L, double sigma, int64_t n, double min_cell = 0.0);

    int32_t cells_per_side() const { return m_; }
    double cell_size() const { return cell_size_; }
    int32_t layers() const { return k_; }

    // Cell coordinates of a position in [0, L) (clamped against round-off).
    Coord coord_of(const Vec& r) const {
        Coord c;
        for (int d = 0; d < kDim; ++d) {
            int32_t q = static_cast<int32_t>(r[d] * inv_cell_size_);
            if (q < 0) q = 0;
            if (q >= m_) q = m_ - 1;
            c[d] = q;
        }
        return c;
    }
    int64_t flat(const Coord& c) const {
        int64_t f = 0;
        for (int d = kDim - 1; d >= 0; --d) f = f * m_ + c[d];
        return f;
    }

    void insert(int32_t i, const Coord& c);
    void remove(int32_t i);
    void move(int32_t i, const Coord& c) {
        remove(i);
        insert(i, c);
    }
    const Coord& coord(int32_t i) const { return coord_[i]; }
    const Coord* coords() const { return coord_.data(); }
    void clear();
    // What clear() and then insert(k, coords[k]) for k = 0 .. n - 1 give,
    // where the disks are sorted by flat cell, in pieces that can run on
    // separate threads: the heads of the cells [c0, c1) emptied (all of
    // them before any file_sorted), then the disks [k0, k1) filed (each
    // list runs from high to low disk, as insert's).
    void clear_heads(int64_t c0, int64_t c1);
    void file_sorted(int32_t k0, int32_t k1, const Coord* coords);

    // Calls f(j, shift) for every disk j in the neighbour block of cell c,
    // where shift is the periodic image offset to add to j's position.
    template <class F>
    void for_each_neighbour(const Coord& c, F&& f) const {
        if (k_ == 1)
            for_each_in_cells<3, 3>(c, -1, -1, f);
        else
            for_each_in_block(c, -k_, k_, -k_, k_, f);
    }

    // The same over the layer of cells a disk newly borders when it has
    // entered cell c by a step (+1 or -1) along axis (0 or 1): the cells at
    // offset step K on that axis, across the whole block on the other.
    template <class F>
    void for_each_in_layer(const Coord& c, int axis, int32_t step, F&& f) const {
        if (k_ == 1) {
            if (axis == 0)
                for_each_in_cells<1, 3>(c, step, -1, f);
            else
                for_each_in_cells<3, 1>(c, -1, step, f);
            return;
        }
        const int32_t s = step * k_;
        if (axis == 0)
            for_each_in_block(c, s, s, -k_, k_, f);
        else
            for_each_in_block(c, -k_, k_, s, s, f);
    }

    // The same over the cells at offsets [x0, x1] x [y0, y1] from c (each
    // within [-K, K]). A disk that has just entered cell c by a step s along
    // one axis sees new neighbours only in the layer at offset s K on that
    // axis: the rest of its block was its block before.
    template <class F>
    void for_each_in_block(const Coord& c, int32_t x0, int32_t x1, int32_t y0, int32_t y1,
                           F&& f) const {
        static_assert(kDim == 2, "neighbour loop written for 2D");
        for (int32_t oy = y0; oy <= y1; ++oy) {
            int32_t cy = c[1] + oy;
            double sy = 0.0;
            if (!wrap(cy, sy, 1)) continue;
            const int32_t* row = head_.data() + static_cast<int64_t>(cy) * m_;
            const int32_t xa = c[0] + x0, xb = c[0] + x1;
            if (xa >= 0 && xb < m_) {
                // The usual case: the row does not wrap in x.
                Vec shift;
                shift[0] = 0.0;
                shift[1] = sy;
                for (int32_t cx = xa; cx <= xb; ++cx)
                    for (int32_t j = row[cx]; j >= 0; j = next_[j]) f(j, shift);
                continue;
            }
            for (int32_t ox = x0; ox <= x1; ++ox) {
                int32_t cx = c[0] + ox;
                double sx = 0.0;
                if (!wrap(cx, sx, 0)) continue;
                Vec shift;
                shift[0] = sx;
                shift[1] = sy;
                for (int32_t j = row[cx]; j >= 0; j = next_[j]) f(j, shift);
            }
        }
    }

    // The same visits in the same order as
    // for_each_in_block(c, x0, x0 + NX - 1, y0, y0 + NY - 1, f), with the
    // numbers of rows and cells known at compile time whenever the block
    // does not wrap. The engine alternates between full blocks (3 x 3) and
    // layers (1 x 3, 3 x 1), and loops with run-time counts would mispredict
    // their exits at every switch.
    template <int NX, int NY, class F>
    void for_each_in_cells(const Coord& c, int32_t x0, int32_t y0, F&& f) const {
        const int32_t xa = c[0] + x0, ya = c[1] + y0;
        if (xa < 0 || xa + NX > m_ || ya < 0 || ya + NY > m_) {
            for_each_in_block(c, x0, x0 + NX - 1, y0, y0 + NY - 1, f);
            return;
        }
        const Vec none{};
        const int32_t* row = head_.data() + static_cast<int64_t>(ya) * m_ + xa;
#pragma GCC unroll 4
        for (int oy = 0; oy < NY; ++oy, row += m_)
#pragma GCC unroll 4
            for (int ox = 0; ox < NX; ++ox)
                for (int32_t j = row[ox]; j >= 0; j = next_[j]) f(j, none);
    }


    // Calls f(i, j, shift) once for every pair of disks (and periodic image)
    // that can touch: the same cell with j after i, and half of the
    // neighbour offsets. Each unordered pair and image is visited once, so
    // predicting all disks this way computes every pair once instead of
    // twice. shift is the image offset to add to j's position.
    template <class F>
    void for_each_pair(F&& f) const {
        static_assert(kDim == 2, "pair loop written for 2D");
        const int32_t k = k_;
        const int32_t n = static_cast<int32_t>(next_.size());
        const Vec none{};
        for (int32_t i = 0; i < n; ++i) {
            const Coord& c = coord_[i];
            // Same cell: only the disks after i in the list.
            for (int32_t j = next_[i]; j >= 0; j = next_[j]) f(i, j, none);
            if (k == 1 && c[0] > 0 && c[0] < m_ - 1 && c[1] < m_ - 1) {
                // The usual case, one layer and no wrapping: the four cells
                // (+1, 0), (-1, +1), (0, +1), (+1, +1) in the order of the
                // general loop below, all distinct from i's own.
                const int32_t* here = head_.data() + static_cast<int64_t>(c[1]) * m_ + c[0];
                for (const int32_t* h : {here + 1, here + m_ - 1, here + m_, here + m_ + 1})
                    for (int32_t j = *h; j >= 0; j = next_[j]) f(i, j, none);
                continue;
            }
            for (int32_t oy = 0; oy <= k; ++oy) {
                for (int32_t ox = oy == 0 ? 1 : -k; ox <= k; ++ox) {
                    int32_t ny = c[1] + oy, nx = c[0] + ox;
                    double sy = 0.0, sx = 0.0;
                    if (!wrap(ny, sy, 1) || !wrap(nx, sx, 0)) continue;
                    Vec shift;
                    shift[0] = sx;
                    shift[1] = sy;
                    for (int32_t j = head_[static_cast<int64_t>(ny) * m_ + nx]; j >= 0; j = next_[j])
                        if (j != i) f(i, j, shift);
                }
            }
        }
    }

    // Calls f(j, shift) for every disk j in columns x0 .. x1 of row cy (in
    // [0, M)); the columns are any integers, wrapped periodically in x with
    // the image's +-L added to shift[0]. For the sliding images of a sheared
    // box (engine/engine_shear.cpp), whose rows are offset in x.
    template <class F>
    void for_each_in_row(int32_t cy, int32_t x0, int32_t x1, const Vec& shift, F&& f) const {
        const int32_t* row = head_.data() + static_cast<int64_t>(cy) * m_;
        for (int32_t cx = x0; cx <= x1; ++cx) {
            int32_t x = cx;
            Vec s = shift;
            while (x < 0) {
                x += m_;
                s[0] -= length_;
            }
            while (x >= m_) {
                x -= m_;
                s[0] += length_;
            }
            for (int32_t j = row[x]; j >= 0; j = next_[j]) f(j, s);
        }
    }

    // A walled axis (engine/boundary.hpp) has no periodic images: the walks
    // above skip the cells past its ends. Only the walks' wrapping paths
    // test it, so a periodic grid pays nothing in its usual case.
    void set_walls(bool x, bool y) {
        walled_[0] = x;
        walled_[1] = y;
    }

private:
    // Brings cell index c of `axis` into the grid, adding the image's offset
    // to shift; false for a cell past a wall.
    bool wrap(int32_t& c, double& shift, int axis) const {
        if ((c < 0 || c >= m_) && walled_[axis]) return false;
        while (c < 0) {
            c += m_;
            shift -= length_;
        }
        while (c >= m_) {
            c -= m_;
            shift += length_;
        }
        return true;
    }

    double length_ = 0.0;
    bool walled_[kDim] = {false, false};
    int32_t m_ = 1;
    int32_t k_ = 1;
    double cell_size_ = 0.0;
    double inv_cell_size_ = 0.0;
    std::vector<int32_t> head_;
    std::vector<int32_t> next_;
    std::vector<Coord> coord_;
};

}  // namespace gg
