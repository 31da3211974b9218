/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "report.h"

#include <math.h>

const char* verdict(estimate ours, double theory, double tolerance, char* buf, size_t size) {
    const double dev = ours.mean - theory;
    const double rel = theory != 0.0 ? dev / fabs(theory) : dev;
    const double sigmas = isnan(ours.error) || ours.error == 0.0 ? INFINITY : fabs(dev) / ours.error;
    if (sigmas <= 3.0)
        snprintf(buf, size, "agrees (%+.1f %%, %.1f errors)%s", 100.0 * rel, sigmas, sigmas > 2.0 ? ", marginal" : "");
    else if (fabs(rel) <= tolerance)
        snprintf(buf, size, "within the approximation (%+.1f %%, %.0f errors; allowed %.0f %%)%s", 100.0 * rel,
                 sigmas, 100.0 * tolerance, fabs(rel) > tolerance / 1.5 ? ", marginal" : "");
    else
        snprintf(buf, size, "disagrees (%+.1f %%, %.0f errors; allowed %.0f %%)", 100.0 * rel, sigmas,
                 100.0 * tolerance);
    return buf;
}

void row(FILE* out, const char* quantity, estimate ours, double theory, double tolerance, const char* note) {
    char v[160];
    fprintf(out, "| %s | %.5g +- %.2g (%d) | %.5g | %.0f %% | %s%s%s |\n", quantity, ours.mean, ours.error, ours.n,
            theory, 100.0 * tolerance, verdict(ours, theory, tolerance, v, sizeof v), note && *note ? "; " : "",
            note ? note : "");
}

void bound_row(FILE* out, const char* quantity, double worst, double bound, int seeds, const char* note) {
    fprintf(out, "| %s | %.2g (worst of %d) | 0 | %.0g | %s%s%s |\n", quantity, worst, seeds, bound,
            worst <= bound ? "agrees (round-off)" : "disagrees", note && *note ? "; " : "", note ? note : "");
}

void row_abs(FILE* out, const char* quantity, estimate ours, double theory, double tolerance, const char* note) {
    char v[160];
    const double dev = ours.mean - theory;
    const double sigmas = isnan(ours.error) || ours.error == 0.0 ? INFINITY : fabs(dev) / ours.error;
    if (sigmas <= 3.0)
        snprintf(v, sizeof v, "agrees (%+.2g, %.1f errors)%s", dev, sigmas, sigmas > 2.0 ? ", marginal" : "");
    else if (fabs(dev) <= tolerance)
        snprintf(v, sizeof v, "within the approximation (%+.2g, %.0f errors)%s", dev, sigmas,
                 fabs(dev) > tolerance / 1.5 ? ", marginal" : "");
    else
        snprintf(v, sizeof v, "disagrees (%+.2g, %.0f errors)", dev, sigmas);
    fprintf(out, "| %s | %.4g +- %.2g (%d) | %.4g | %.2g | %s%s%s |\n", quantity, ours.mean, ours.error, ours.n,
            theory, tolerance, v, note && *note ? "; " : "", note ? note : "");
}
