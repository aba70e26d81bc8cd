// SPDX-License-Identifier: MIT
// Arclength parameterisation of concatenated polylines and uniform sampling of paths and
// cycles (spec/evaluation.md 6.2-6.4). Private to the evaluator.
#pragma once

#include <cstddef>
#include <vector>

#include "vac/types.hpp"

namespace vac::detail {

/// One key edge curve traversed forward or backward.
struct Piece {
    const std::vector<Sample>* curve = nullptr;
    bool forward = true;
};

/// The concatenation of pieces with the cumulative arclength at every point. Junctions add
/// no length: a point where one piece ends and the next starts has two entries with the
/// same arclength (6.3).
struct Chain {
    std::vector<Sample> points;
    std::vector<double> acc;
    double length() const { return acc.empty() ? 0.0 : acc.back(); }
};

void buildChain(const std::vector<Piece>& pieces, Chain& out);

/// Point at arclength s (clamped to [0, length]): linear interpolation of x, y and width on
/// the first segment of non-zero length whose end arclength is >= s (6.2).
Sample pointAt(const Chain& chain, double s);

/// N samples at arclengths i * L / (N - 1); the first and last are the chain's ends (6.3).
void sampleOpen(const Chain& chain, std::size_t n, std::vector<Sample>& out);

/// N samples of a closed chain at normalised arclengths frac(s0 + i / (N - 1)), the last
/// sample repeating the first (6.3).
void sampleClosed(const Chain& chain, double s0, std::size_t n, std::vector<Sample>& out);
/// Sample i of N of sampleClosed (i < N - 1).
Sample closedSample(const Chain& chain, double s0, std::size_t i, std::size_t n);

/// The sampling rule (6.4): max(nMin, floor(lMax / ds) + 2), capped at maxSamples.
std::size_t sampleCountFor(double lMax, double ds, std::size_t nMin, std::size_t maxSamples);

}  // namespace vac::detail
