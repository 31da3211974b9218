// SPDX-License-Identifier: GPL-3.0-or-later
// The wall contact times (collision/wall_contact.hpp) against references
// that share nothing with them: long double roots for the fixed wall, and,
// for the vibrating wall, a dense scan of the gap, which the
// search must never pass (no contact before the one it reports, none at
// all when it reports none). Internal unit test: the functions are not part
// of the C API.
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
extern "C" {  // Debian's cmocka.h has no C++ guard
#include <cmocka.h>
}

#include <cmath>
#include <cstdio>
#include <limits>

#include "collision/wall_contact.hpp"
#include "geometry/vec.hpp"  // kPi
#include "rng/xoshiro256pp.hpp"

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double eps = std::numeric_limits<double>::epsilon();

double uniform(gg::Xoshiro256pp& rng, double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng.next() >> 11) * 0x1.0p-53;
}
double log_uniform(gg::Xoshiro256pp& rng, double lo, double hi) {
    return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}

void test_fixed_wall_cases(void** state) {
    (void)state;
    assert_true(gg::wall_contact_time(1.0, -2.0, 0.0) == 0.5);
    assert_true(gg::wall_contact_time(2.0, 0.0, -1.0) == 2.0);   // dropped from rest: sqrt(2 h / g)
    assert_true(gg::wall_contact_time(0.0, 1.0, -1.0) == 2.0);   // thrown up from the wall: 2 u / g
    assert_true(std::fabs(gg::wall_contact_time(-1e-17, 1.0, -1.0) - 2.0) < 4 * eps);
    assert_true(gg::wall_contact_time(0.0, 0.0, -1.0) == 0.0);   // resting, pressed onto the wall
    assert_true(gg::wall_contact_time(-1e-17, 0.0, -1.0) == 0.0);
    assert_true(gg::wall_contact_time(-1e-17, -1.0, 0.0) == 0.0);
    // Lifted by less than the round-off overlap: it turns back at u / g.
    assert_true(gg::wall_contact_time(-1e-17, 1e-9, -1.0) == 1e-9);
    assert_true(gg::wall_contact_time(1.0, 1.0, 0.0) == inf);    // leaving, nothing pulls it back
    assert_true(gg::wall_contact_time(1.0, 0.0, 0.0) == inf);
    assert_true(gg::wall_contact_time(1.0, -1.0, 1.0) == inf);   // pulled away before it arrives (u^2 < 2 a h)
    assert_true(gg::wall_contact_time(0.0, 0.0, 1.0) == inf);
    assert_true(gg::wall_contact_time(NAN, -1.0, 0.0) == inf);
}

// Closing root in long double, polished by Newton steps.
long double reference_root(long double h, long double u, long double a) {
    const long double disc = u * u - 2 * a * h;
    if (disc < 0) return INFINITY;
    long double t = a == 0 ? (u < 0 ? -h / u : INFINITY) : (-u - std::sqrt(disc)) / a;
    if (!(t >= 0) || std::isinf(t)) return INFINITY;
    for (int k = 0; k < 3; ++k) {
        const long double d = u + a * t;
        if (d == 0) break;
        t -= (h + u * t + a * t * t / 2) / d;
    }
    return t;
}

// Random gaps, rates and accelerations over 24 decades, and grazing
// contacts at the apex (the approach speed a fraction 1e-7..1 of its
// scale): the root agrees with long double within the condition of the
// problem, and its residual is round-off.
void test_fixed_wall_against_long_double(void** state) {
    (void)state;
    gg::Xoshiro256pp rng(20261224);
    int contacts = 0, grazing = 0;
    for (int k = 0; k < 50000; ++k) {
        double h = log_uniform(rng, 1e-12, 10.0);
        double a = (rng.next() & 1 ? -1 : 1) * log_uniform(rng, 1e-6, 1e3) * (k % 7 == 0 ? 0.0 : 1.0);
        double u = (rng.next() & 1 ? -1 : 1) * log_uniform(rng, 1e-8, 1e3);
        if (k % 3 == 0 && a > 0) {  // just reaching the wall at its apex
            u = -std::sqrt(2.0 * a * h) * (1.0 + log_uniform(rng, 1e-14, 1.0));
            ++grazing;
        }
        const double t = gg::wall_contact_time(h, u, a);
        const long double tr = reference_root(h, u, a);
        if (std::isinf(tr)) {
            assert_true(t == inf);
            continue;
        }
        ++contacts;
        assert_true(t >= 0 && t < inf);
        const long double speed = std::fabs(static_cast<long double>(u) + static_cast<long double>(a) * tr);
        const long double scale = std::fabs(h) + std::fabs(u) * tr + std::fabs(a) * tr * tr / 2;
        const long double allowed = 16 * eps * (tr + scale / speed);
        if (!(std::fabs(t - tr) <= allowed)) {
            std::printf("h %.17g u %.17g a %.17g: t %.17g, long double %.17Lg\n", h, u, a, t, tr);
            fail();
        }
    }
    std::printf("%d contacts (%d near the apex) agree with long double\n", contacts, grazing);
    assert_true(contacts > 20000);
}

// One vibrating-wall problem.
struct Moving {
    double z, u, a, r;
    gg::WallPath w;
    double horizon;
};

template <class T>
T gap_at(const Moving& p, T s) {
    return p.z + p.u * s + p.a * s * s / 2 - p.r - (p.w.c + p.w.A * std::sin(p.w.theta + p.w.omega * s));
}

// The search run to the end, as the engine will: each time it stops
// without a decision, again from where it stopped (state moved there).
// Returns the contact time, or +inf; counts the calls.
double search(const Moving& p, int& calls) {
    double t = 0;
    calls = 0;
    while (t < p.horizon && calls < 100000) {
        ++calls;
        gg::WallPath w = p.w;
        w.theta = std::fmod(p.w.theta + p.w.omega * t, 2 * gg::kPi);
        const gg::WallSearch f =
            gg::moving_wall_contact(p.z + t * (p.u + 0.5 * p.a * t), p.u + p.a * t, p.a, p.r, w, p.horizon - t);
        if (f.contact) return t + f.time;
        if (f.time == inf) return inf;
        t += f.time;
    }
    assert_true(calls < 100000);
    return inf;
}

constexpr int kProblems = 1500;

// Walls from 1 to 1e5 rad per time unit and amplitudes from 1e-6 to 0.1,
// disks above, inside the wall's band and at its crest, with and without
// gravity: the search's contact is a root at which the disk approaches,
// and a dense scan (200 points per period) finds the disk nowhere behind
// the wall before it, or anywhere when the search reports no contact.
void test_vibrating_wall_never_misses(void** state) {
    (void)state;
    gg::Xoshiro256pp rng(7);
    int contacts = 0, none = 0, calls_total = 0, most_calls = 0;
    for (int k = 0; k < kProblems; ++k) {
        Moving p;
        p.r = 0.05;
        p.w.c = uniform(rng, -1.0, 1.0);
        p.w.A = log_uniform(rng, 1e-6, 0.1);
        p.w.omega = log_uniform(rng, 1.0, 1e5);
        p.w.theta = uniform(rng, 0.0, 2 * gg::kPi);
        const double crest = p.w.c + p.w.A + p.r;
        switch (k % 4) {
            case 0: p.z = crest + log_uniform(rng, 1e-9, 1.0); break;             // above the band
            case 1: p.z = crest - uniform(rng, 0.0, 2.0) * p.w.A; break;          // inside it
            case 2: p.z = crest + (rng.next() & 1 ? 1 : -1) * 1e-12 * p.w.A; break;    // at the crest
            default: p.z = crest + uniform(rng, 0.0, 0.1); break;
        }
        const double now = p.w.c + p.w.A * std::sin(p.w.theta) + p.r;
        if (p.z <= now) p.z = now + 1e-3 * p.w.A;  // start clear of the wall
        p.u = k % 5 == 0 ? 0.0 : uniform(rng, -2.0, 2.0) * (k % 2 ? 1.0 : p.w.A * p.w.omega);
        p.a = k % 3 == 0 ? 0.0 : -log_uniform(rng, 0.1, 10.0);
        const double period = 2 * gg::kPi / p.w.omega;
        p.horizon = std::min(2.0, 100 * period);
        int calls = 0;
        const double t = search(p, calls);
        calls_total += calls;
        most_calls = std::max(most_calls, calls);
        const long double tol = 64 * eps * (std::fabs(p.z) + p.r + std::fabs(p.w.c) + p.w.A + std::fabs(p.u) * p.horizon +
                                            std::fabs(p.a) * p.horizon * p.horizon);
        if (t < inf) {
            ++contacts;
            assert_true(t >= 0 && t <= p.horizon);
            assert_true(gap_at<long double>(p, t) <= tol);
        } else {
            ++none;
        }
        // The scan: nothing below the wall (by more than round-off) before t.
        const double end = std::min(t, p.horizon);
        const int n = static_cast<int>(std::ceil(200 * end / period)) + 64;
        for (int i = 0; i <= n; ++i) {
            const double s = end * static_cast<double>(i) / n;
            if (gap_at<double>(p, s) < -tol) {
                std::printf("missed: z %.17g u %.17g a %.17g A %.3g omega %.3g: below the wall at %.17g, "
                            "search says %.17g\n", p.z, p.u, p.a, p.w.A, p.w.omega, s, t);
                fail();
            }
        }
    }
    std::printf("%d contacts, %d without; %.1f search calls per problem on average, %d at most\n", contacts, none,
                static_cast<double>(calls_total) / kProblems, most_calls);
    assert_true(contacts > kProblems / 2 && none > kProblems / 20);
}

// A = 0 (or omega = 0) is the fixed wall, bit for bit.
void test_still_wall_is_the_fixed_wall(void** state) {
    (void)state;
    gg::Xoshiro256pp rng(3);
    for (int k = 0; k < 100000; ++k) {
        gg::WallPath w;
        w.c = uniform(rng, -1.0, 1.0);
        w.omega = k % 2 ? 0.0 : log_uniform(rng, 1.0, 1e4);
        w.A = k % 2 ? log_uniform(rng, 1e-6, 0.1) : 0.0;
        w.theta = uniform(rng, 0.0, 6.0);
        const double r = 0.05, z = w.c + w.A * std::sin(w.theta) + r + log_uniform(rng, 1e-12, 1.0);
        const double u = uniform(rng, -2.0, 2.0), a = k % 3 ? -log_uniform(rng, 0.1, 10.0) : 0.0;
        const double fixed = gg::wall_contact_time(z - r - (w.c + w.A * std::sin(w.theta)), u, a);
        const gg::WallSearch m = gg::moving_wall_contact(z, u, a, r, w, inf);
        assert_true(m.contact == (fixed < inf));
        assert_true(m.contact ? m.time == fixed : m.time == inf);
    }
}

}  // namespace

int main(void) {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fixed_wall_cases),
        cmocka_unit_test(test_fixed_wall_against_long_double),
        cmocka_unit_test(test_vibrating_wall_never_misses),
        cmocka_unit_test(test_still_wall_is_the_fixed_wall),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
