// SPDX-License-Identifier: GPL-3.0-or-later
// Every scalar result of a run summarised over its replicas: mean, the
// error over replicas (or a single replica's own block error), and the
// "value ± error" text the program prints.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "replica/results.hpp"
#include "scene/scene.hpp"

namespace ggp {

// Summary of one scalar over replicas.
struct Estimate {
    double mean = 0;
    double error = 0;          // standard error of the mean over replicas, or the
                               // measurement's own error with one replica; NaN if none
    int64_t n = 0;             // replicas with a finite value
    std::string error_from;    // "replicas", "blocks within one replica", "none"
    std::string unit;
    std::string note;          // no replica has it: the library's reason
};

// Mean and error of every scalar result over the finished replicas, in
// scene order.
std::vector<std::pair<std::string, Estimate>> summarise(const Scene& scene, const std::vector<ReplicaResult>& reps);

// The scalar keys ("measure.result") of the replicas, in scene order of
// measurements and library order of results.
std::vector<std::string> scalar_keys(const Scene& scene, const std::vector<ReplicaResult>& reps);

// "1.1984(44)e-03"-style text is hard to read; this gives "1.1984e-03 ± 4.4e-06".
std::string plus_minus(double value, double error);

}  // namespace ggp
