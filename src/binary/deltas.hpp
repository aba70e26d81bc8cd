// The hot loop of the reader: delta-coded zigzag varints of a decimal sequence (spec 10.4.2)
// into every `stride`-th double of the model's samples.
#pragma once

#include <cstddef>
#include <cstdint>

#include "binary/decimal.hpp"

namespace vac::binary {

/// Decoding state of one sequence, carried over when its deltas come in several chunks.
struct DeltaDecoder {
    double* out = nullptr;     ///< the next value goes to out[0], then out[stride], ...
    std::size_t stride = 1;
    std::size_t left = 0;      ///< values still expected
    std::size_t index = 0;     ///< of the next value
    double divisor = 1.0;      ///< 10^scale
    bool second = false;       ///< deltas of deltas
    std::int64_t value = 0, first = 0;

    /// Decodes the packed varints [b, e). False when a value leaves |n| < 2^53 (then `index`
    /// is the value at fault) or a varint is malformed.
    bool chunk(const unsigned char* b, const unsigned char* e);
    /// One unpacked element.
    bool one(std::uint64_t zigzag);
    /// The values still expected, from deltas of 0 (spec 10.4.2, `count`).
    bool zeros();
};

}  // namespace vac::binary
