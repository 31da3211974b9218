// SPDX-License-Identifier: GPL-3.0-or-later
#include "analysis/block_accumulator.hpp"

#include <gsl/gsl_statistics_double.h>

#include <cmath>

#include "analysis/growth.hpp"

namespace gg::analysis {

BlockAccumulator::BlockAccumulator(size_t width, int64_t blocks)
    : width_(width), blocks_(blocks < 2 ? 2 : blocks), current_(width, 0.0), total_(width, 0.0) {}

void BlockAccumulator::clear() {
    chunk_len_ = 1;
    in_current_ = 0;
    samples_ = 0;
    chunks_.clear();
    current_.assign(width_, 0.0);
    total_.assign(width_, 0.0);
}

void BlockAccumulator::add(const double* sample) {
    // Room first: a sample is taken whole or not at all.
    if (in_current_ + 1 >= chunk_len_) make_room(chunks_, width_);
    for (size_t k = 0; k < width_; ++k) {
        current_[k] += sample[k];
        total_[k] += sample[k];
    }
    ++samples_;
    if (++in_current_ < chunk_len_) return;
    chunks_.insert(chunks_.end(), current_.begin(), current_.end());
    current_.assign(width_, 0.0);
    in_current_ = 0;
    const size_t max_chunks = static_cast<size_t>(64 * blocks_);
    if (chunks_.size() / width_ < max_chunks) return;
    // Merge neighbours: the memory stays bounded, the grouping stays in
    // time order (needed for block errors of correlated samples).
    const size_t half = max_chunks / 2;
    for (size_t c = 0; c < half; ++c)
        for (size_t k = 0; k < width_; ++k)
            chunks_[c * width_ + k] = chunks_[2 * c * width_ + k] + chunks_[(2 * c + 1) * width_ + k];
    chunks_.resize(half * width_);
    chunk_len_ *= 2;
}

bool BlockAccumulator::estimate(std::vector<double>& mean, std::vector<double>& error) const {
    const int64_t n = static_cast<int64_t>(chunks_.size() / (width_ ? width_ : 1));
    if (width_ == 0 || n < blocks_) return false;
    const int64_t per_block = n / blocks_;
    const int64_t skip = n - per_block * blocks_;
    const double samples_per_block = static_cast<double>(per_block * chunk_len_);
    mean.assign(width_, 0.0);
    error.assign(width_, 0.0);
    std::vector<double> means(static_cast<size_t>(blocks_));
    for (size_t k = 0; k < width_; ++k) {
        for (int64_t b = 0; b < blocks_; ++b) {
            double s = 0;
            for (int64_t c = skip + b * per_block; c < skip + (b + 1) * per_block; ++c)
                s += chunks_[static_cast<size_t>(c) * width_ + k];
            means[static_cast<size_t>(b)] = s / samples_per_block;
        }
        mean[k] = gsl_stats_mean(means.data(), 1, means.size());
        error[k] = gsl_stats_sd(means.data(), 1, means.size()) / std::sqrt(static_cast<double>(blocks_));
    }
    return true;
}

bool BlockAccumulator::mean_all(std::vector<double>& mean) const {
    if (samples_ == 0) return false;
    mean.resize(width_);
    for (size_t k = 0; k < width_; ++k) mean[k] = total_[k] / static_cast<double>(samples_);
    return true;
}

}  // namespace gg::analysis
