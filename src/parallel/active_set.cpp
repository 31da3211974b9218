// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/active_set.hpp"

#include <algorithm>
#include <cmath>

namespace gg::parallel {
namespace {

size_t at(int32_t i) { return static_cast<size_t>(i); }

}  // namespace

void ActiveSet::reset(int32_t n) {
    for (int32_t i : disks_) pos_[at(i)] = -1;
    disks_.clear();
    bound_.clear();
    pos_.resize(at(n), -1);
    slot_.resize(at(n), -1);
}

void ActiveSet::add(int32_t i) {
    if (pos_[at(i)] >= 0) return;
    pos_[at(i)] = static_cast<int32_t>(disks_.size());
    disks_.push_back(i);
}

DiskBound ActiveSet::of(const WindowDisks& d, int32_t i) const {
    const int32_t k = pos_[at(i)];
    if (k >= 0 && at(k) < bound_.size()) return bound_[at(k)];
    DiskBound b;
    b.s = std::sqrt(norm2(d.vel(i)));
    b.centre_velocity = d.vel(i);
    return b;
}

double ActiveSet::fastest() const {
    double s = 0.0;
    for (const DiskBound& b : bound_) s = std::max(s, b.s);
    return s;
}

void ActiveSet::update_bounds(const WindowDisks& d, UnionFind& uf) {
    std::sort(disks_.begin(), disks_.end());
    for (size_t k = 0; k < disks_.size(); ++k) pos_[at(disks_[k])] = static_cast<int32_t>(k);
    std::vector<int32_t> roots, count, group(disks_.size());
    std::vector<double> mass;
    std::vector<Vec> momentum;
    for (size_t k = 0; k < disks_.size(); ++k) {
        const int32_t i = disks_[k], r = uf.find(i);
        if (slot_[at(r)] < 0) {
            slot_[at(r)] = static_cast<int32_t>(roots.size());
            roots.push_back(r);
            mass.push_back(0.0);
            momentum.push_back(Vec{});
            count.push_back(0);
        }
        const size_t g = at(group[k] = slot_[at(r)]);
        mass[g] += d.m(i);
        momentum[g] += d.m(i) * d.vel(i);
        ++count[g];
    }
    for (int32_t r : roots) slot_[at(r)] = -1;
    std::vector<Vec> V(roots.size());
    for (size_t g = 0; g < roots.size(); ++g) V[g] = momentum[g] * (1.0 / mass[g]);
    std::vector<double> e_int(roots.size(), 0.0), e_lab(roots.size(), 0.0);
    for (size_t k = 0; k < disks_.size(); ++k) {
        const int32_t i = disks_[k];
        const size_t g = at(group[k]);
        const double rot = count[g] > 1 ? d.erot(i) : 0.0;
        e_int[g] += 0.5 * d.m(i) * norm2(d.vel(i) - V[g]) + rot;  // a sum of squares, never a difference
        e_lab[g] += 0.5 * d.m(i) * norm2(d.vel(i)) + rot;
    }
    bound_.resize(disks_.size());
    for (size_t k = 0; k < disks_.size(); ++k) {
        const size_t g = at(group[k]);
        bound_[k] = disk_bound(d, disks_[k], count[g], V[g], e_int[g], e_lab[g]);
    }
}

}  // namespace gg::parallel
