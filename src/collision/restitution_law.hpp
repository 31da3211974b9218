// SPDX-License-Identifier: GPL-3.0-or-later
// The restitution of viscoelastic spheres as a function of the normal impact
// speed g (N. V. Brilliantov and T. Poeschel; R. Ramirez, T. Poeschel,
// N. V. Brilliantov and T. Schwager, PRE 60, 4465 (1999)), to second order
// in delta g^(1/5):
//
//   eps(g) = 1 - C1 delta g^(1/5) + C2 delta^2 g^(2/5),
//   C1 = Gamma(3/5) sqrt(pi) / (2^(1/5) 5^(2/5) Gamma(21/10)) = 1.15344,
//   C2 = (3/5) C1^2 = 0.79826,
//
// delta = A kappa^(2/5) (the dissipative constant A and the elastic
// constant kappa of the material and the pair's size and mass; given by the
// caller, in (velocity)^(-1/5)). The coefficients are from memory of those
// papers, not checked against their text here (docs/kinetic_theory.md says
// so); test_restitution_law checks C1 against the Gamma-function formula
// and the elastic limit. The series holds for small delta g^(1/5): its
// minimum, eps = 1 - C1^2 / (4 C2) = 7/12, lies at x* = delta g^(1/5) =
// C1 / (2 C2); beyond, the truncated series would rise again, and the law
// keeps its minimum instead (documented in docs/mixtures.md).
#pragma once

#include <cmath>

namespace gg {

inline const double kViscoC1 =
    std::tgamma(0.6) * std::sqrt(3.14159265358979323846) /
    (std::pow(2.0, 0.2) * std::pow(5.0, 0.4) * std::tgamma(2.1));
inline const double kViscoC2 = 0.6 * kViscoC1 * kViscoC1;

// eps(g) for g >= 0 and delta >= 0; in [7/12, 1].
inline double viscoelastic_restitution(double g, double delta) {
    const double x = delta * std::pow(g, 0.2);
    const double x_min = kViscoC1 / (2.0 * kViscoC2);
    const double y = x < x_min ? x : x_min;
    return 1.0 - kViscoC1 * y + kViscoC2 * y * y;
}

}  // namespace gg
