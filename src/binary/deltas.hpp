// SPDX-License-Identifier: MIT
// The hot loop of the reader: delta-coded zigzag varints of a decimal sequence (spec 10.4.2),
// taken from the layer's curve_deltas, into every `stride`-th double of the model's samples.
#pragma once

#include <cstddef>
#include <cstdint>

#include "binary/decimal.hpp"

namespace vac::binary {

/// Decoding state of one sequence.
struct DeltaDecoder {
    double* out = nullptr;  ///< the next value goes to out[0], then out[stride], ...
    std::size_t stride = 1;
    std::size_t index = 0;  ///< of the next value
    double divisor = 1.0;   ///< 10^scale
    unsigned order = 0;     ///< 0: first differences, 1: second, 2: third
    std::int64_t value = 0, d1 = 0, d2 = 0;

    /// Decodes the next n varints of [p, e) (the caller knows that they are there) and
    /// returns the position after them; nullptr when a value leaves |n| < 2^53 or a
    /// difference its bound (then `index` is the value at fault).
    const unsigned char* run(const unsigned char* p, const unsigned char* e, std::size_t n);
    /// n more values from deltas of 0 (spec 10.4.2, `count`).
    bool zeros(std::size_t n);
};

/// The position after the next n varints of [p, e) (whole varints: checked by the first pass).
const unsigned char* skipVarints(const unsigned char* p, const unsigned char* e, std::size_t n);

}  // namespace vac::binary
