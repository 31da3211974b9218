// SPDX-License-Identifier: GPL-3.0-or-later
// The independent groups of one window (docs/parallel.md): a partition of
// the disks such that, over a window of length tau with no kick inside it,
// no disk of one group can touch a disk of another, whatever the collisions
// inside the groups do. The groups' events then commute: each group can be
// run on its own, in its own time order, and the union of the runs is the
// serial run (engine/engine_groups.cpp runs them on threads).
//
// The bound (docs/parallel.md, "The bound", proves it). For a set G of disks
// let M, V = P / M be its mass and centre-of-mass velocity, E_int its
// kinetic energy in its own centre-of-mass frame and E_lab in the lab frame
// (rotational energy included in both when |G| > 1). While G is closed (no
// contact with a disk outside it), P is conserved and E_int, E_lab cannot
// grow (restitution e <= 1, |beta| <= 1, the Deltour-Barrat rotation keeps
// |g|), so every disk i of G keeps
//
//   |v_i(t) - V| <= w_i = sqrt(2 E_int / m_i)      (0 if G = {i})
//   |v_i(t)|     <= s_i = min(|V| + w_i, sqrt(2 E_lab / m_i)).
//
// The separation of i in G and j in another group H then changes over the
// window by at most tau b_ij, b_ij = min(|V_G - V_H| + w_i + w_j, s_i + s_j).
// A partition is valid when every pair in different groups either is two
// lone disks that do not meet in free flight within the window (both keep
// their velocities until some contact between groups), or has a gap (its
// nearest-image distance less sigma_ij) larger than its reach
// tau (b_ij + eps (s_i + s_j)) + eps sigma_ij: then the first contact between
// two groups cannot happen within the window, because up to it every group
// is closed. eps = kReachSlack covers round-off in the engine's trajectory
// and in these sums (free flights are tested with sigma and tau enlarged by
// it). Forming the groups is a fixed point: start from single disks, join
// every pair that may touch, recompute the groups' bounds (joining raises
// them), and repeat until a pass joins nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/vec.hpp"

namespace gg::parallel {

// Relative and absolute slack of a reach (see above).
inline constexpr double kReachSlack = 1e-6;
// Beyond this many disks a candidate search that would have to test every
// pair (a reach of a third of the box or more) gives one group instead.
inline constexpr int32_t kAllPairsMaxDisks = 4096;

// The disks at the start of a window, by index 0 .. n-1. Positions inside
// [0, L)^2 (any image will do: distances are taken to the nearest image).
// Disk i's position and velocity are r[i stride] and v[i stride] (stride 2
// reads them from the engine's 32-byte records). Null arrays take the
// uniform value.
struct WindowDisks {
    int32_t n = 0;
    double box_length = 1.0;
    const Vec* r = nullptr;
    const Vec* v = nullptr;
    int32_t stride = 1;
    const double* mass = nullptr;
    double uniform_mass = 1.0;
    const double* radius = nullptr;
    double uniform_radius = 0.0;
    double largest_radius = 0.0;  // with `radius`: its largest value if known (else found, O(n))
    const double* rotational_energy = nullptr;  // (1/2) I w^2 per disk, rough disks
    const Vec& pos(int32_t i) const { return r[static_cast<ptrdiff_t>(i) * stride]; }
    const Vec& vel(int32_t i) const { return v[static_cast<ptrdiff_t>(i) * stride]; }
    double m(int32_t i) const { return mass ? mass[i] : uniform_mass; }
    double a(int32_t i) const { return radius ? radius[i] : uniform_radius; }
    double erot(int32_t i) const { return rotational_energy ? rotational_energy[i] : 0.0; }
};

// How the candidate pairs are found: a cell search (the default), or every
// pair (tests compare the two).
enum class PairSearch { Cells, AllPairs };

struct WindowGroups {
    std::vector<int32_t> group_of;    // each disk's group, groups numbered in order of their lowest disk
    std::vector<int32_t> group_size;  // disks per group
    int32_t passes = 0;               // passes over the candidate pairs (the last one joins nothing)
    int32_t searches = 0;             // candidate searches (a new one when the bounds outgrow the last)
    int64_t candidate_pairs = 0;      // pairs the last search found
    bool whole = false;               // one group by kAllPairsMaxDisks, not by the bound
    int32_t groups() const { return static_cast<int32_t>(group_size.size()); }
    int32_t largest() const;
};

// A disk's motion bounds over the window (above): w_i, s_i, its group's V,
// and whether it is alone in its group (then w = 0, s = |v|, V = v).
struct DiskBound {
    double w = 0.0, s = 0.0;
    Vec centre_velocity;
    bool alone = true;
};
// Disk i's bounds in a group of `count` disks with centre-of-mass velocity V
// and kinetic energies e_int (about V) and e_lab, rotation included.
DiskBound disk_bound(const WindowDisks& d, int32_t i, int32_t count, const Vec& V, double e_int, double e_lab);
// Every disk's bounds under a partition; group_of: any labelling
// 0 .. groups-1 (sums are taken in disk order).
std::vector<DiskBound> group_bounds(const WindowDisks& d, const std::vector<int32_t>& group_of, int32_t groups);
// The reach of i and j in different groups over a window tau.
double pair_reach(const DiskBound& bi, const DiskBound& bj, double sigma_ij, double tau);
// Nearest-image gap |r_i - r_j| - (a_i + a_j), and the difference r_j - r_i.
double pair_gap(const WindowDisks& d, int32_t i, int32_t j);
// Whether i and j, in different groups, may touch within tau (above): the
// partition is valid if no such pair is left.
bool may_touch(const WindowDisks& d, const DiskBound& bi, const DiskBound& bj, int32_t i, int32_t j, double gap,
               double tau);

inline Vec nearest_difference(const WindowDisks& d, int32_t i, int32_t j) {
    const double L = d.box_length, half = 0.5 * L;
    Vec dr = d.pos(j) - d.pos(i);
    for (int k = 0; k < kDim; ++k) {
        if (dr[k] > half) dr[k] -= L;
        else if (dr[k] < -half) dr[k] += L;
    }
    return dr;
}

// The valid partition the fixed point above reaches for a window tau >= 0.
WindowGroups form_window_groups(const WindowDisks& d, double tau, PairSearch search = PairSearch::Cells);

}  // namespace gg::parallel
