/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The rows of docs/kinetic_theory.md: our number with its error over seeds
 * beside the theory's, and the verdict by one rule (report.c). */
#ifndef GG_THEORY_REPORT_H
#define GG_THEORY_REPORT_H

#include <stdio.h>

#include "runs.h"

/* The scale of the experiments: seeds per point and disks (quick: the
 * smoke test that the generator runs, not numbers to quote). */
typedef struct scale {
    int seeds;
    int64_t n;
    double length;  /* multiplies run lengths */
    int quick;
} scale;

/* Verdict rule: "agrees" when |ours - theory| <= 3 errors; otherwise
 * "within the approximation" when the relative deviation is at most
 * `tolerance` (the accuracy the row states for the theory's approximation);
 * otherwise "disagrees". "marginal" marks a statistical agreement between
 * 2 and 3 errors, and a deviation above two thirds of the tolerance. */
const char* verdict(estimate ours, double theory, double tolerance, char* buf, size_t size);

/* One table row: quantity | ours +- error (seeds) | theory | tolerance | verdict. */
void row(FILE* out, const char* quantity, estimate ours, double theory, double tolerance, const char* note);
/* The same with an absolute tolerance (for a theory value near 0). */
void row_abs(FILE* out, const char* quantity, estimate ours, double theory, double tolerance, const char* note);
/* A row whose theory is an exact value checked to an absolute bound. */
void bound_row(FILE* out, const char* quantity, double worst, double bound, int seeds, const char* note);

void section_mixtures(FILE* out, const scale* sc);  /* experiments_mixture.c */
void section_driven(FILE* out, const scale* sc);
void section_cooling(FILE* out, const scale* sc);   /* experiments_cooling.c */
void section_rough(FILE* out, const scale* sc);         /* experiments_rough.c */
void section_viscoelastic(FILE* out, const scale* sc);
void section_conservation(FILE* out, const scale* sc);

#endif
