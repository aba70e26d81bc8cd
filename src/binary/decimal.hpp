// Decimal coding of doubles (spec 10.4.1, 10.4.2): a double that is exactly n / 10^k, with
// |n| < 2^53 and k <= 22, is stored as integers; everything else as raw IEEE-754 bits.
// Both operands of n / 10^k are then exact doubles, and IEEE division is correctly rounded,
// so decoding gives back the very same double on every conforming platform.
#pragma once

#include <cstdint>
#include <cstddef>

namespace vac::binary {

inline constexpr unsigned kMaxScale = 22;
inline constexpr std::int64_t kMaxMantissa = (std::int64_t{1} << 53) - 1;  // |n| <= this

/// 10^k for k = 0..22, each exact in a double.
extern const double kPow10[kMaxScale + 1];

inline double decodeDecimal(std::int64_t n, unsigned k) {
    return k == 0 ? static_cast<double>(n) : static_cast<double>(n) / kPow10[k];
}

/// True when v == n / 10^k bit for bit for the n nearest to v * 10^k; sets n.
bool exactAt(double v, unsigned k, std::int64_t& n);

/// A single scalar: code = zigzag(n) * 32 + k (spec 10.4.1).
bool encodeScalar(double v, std::uint64_t& code);
/// False when k > 22 or |n| >= 2^53.
bool decodeScalar(std::uint64_t code, double& v);

/// A decimal sequence with `count` has at most this many values per delta present, plus
/// this many (spec 10.4.2): so a payload cannot make the model more than a small multiple
/// of its own size (spec 8.3).
inline constexpr std::uint64_t kCountRatio = 4;

/// How many of a sequence's `zeros` trailing zero deltas the writer leaves out, writing
/// `count` instead: as many as kCountRatio allows when that is shorter, else none (spec 10.4.2).
std::size_t trailingZerosLeftOut(std::size_t zeros, std::size_t count);

/// A sequence (spec 10.4.2): the smallest k at which every value is exact, and the
/// delta-coded n. False (use raw doubles) when there is no such k.
/// `deltas` has room for `count` values; `secondOrder` says they are second differences.
bool encodeSequence(const double* values, std::size_t count, std::size_t stride, unsigned& scale,
                    std::int64_t* deltas, bool& secondOrder);

}  // namespace vac::binary
