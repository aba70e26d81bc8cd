// SPDX-License-Identifier: MIT
// Decimal coding of doubles (spec 10.4.1, 10.4.2): a double that is exactly n / 10^k, with
// |n| < 2^53 and k <= 22, is stored as integers; everything else as raw IEEE-754 bits.
// Both operands of n / 10^k are then exact doubles, and IEEE division is correctly rounded,
// so decoding gives back the very same double on every conforming platform.
#pragma once

#include <cstdint>
#include <cstddef>
#include <vector>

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
/// The same code, looked for first at scale `guess` (values of one field mostly have the same
/// decimals), which is set to the scale found when that guess fails.
bool encodeScalar(double v, std::uint64_t& code, unsigned& guess);
/// False when k > 22 or |n| >= 2^53.
bool decodeScalar(std::uint64_t code, double& v);

/// A curve has at most this many samples per delta and raw value present, plus this many
/// (spec 10.4.2): so a payload cannot make the model more than a small multiple of its own
/// size (spec 8.3).
inline constexpr std::uint64_t kCountRatio = 4;

/// The highest `order` of a sequence: third differences (spec 10.4.2).
inline constexpr unsigned kMaxOrder = 2;

/// How many of `zeros` trailing zero deltas the writer leaves out: all of them when that is
/// shorter than the `zeros` field it costs, else none.
std::size_t zerosLeftOut(std::size_t zeros);

/// Of the trailing zeros each of a curve's three sequences (x, y, width) would leave out,
/// keeps some back where needed so that samples <= 4 (present + 1) (spec 10.4.2): from x
/// first, then y, then width.
void keepZerosBack(std::size_t samples, std::size_t zeros[3]);

/// The decimal coding of one sequence (spec 10.4.2), as libvac's writer chooses it.
struct SequenceCode {
    unsigned scale = 0;
    unsigned order = 0;            ///< 0: first differences, 1: second, 2: third
    std::vector<std::int64_t> ns;  ///< the integers n_i at `scale`: the first `count` (a buffer that only grows)
    std::size_t count = 0;         ///< values in the sequence
    std::size_t zeros = 0;         ///< trailing zero deltas to leave out (zerosLeftOut)
    std::vector<std::uint64_t> exceptionIndex, exceptionValue;  ///< gaps, decimal codes
};

/// Calls f with each of the first `count` deltas of c: its n_i differenced order + 1 times
/// (spec 10.4.2), computed as they are written.
template <class F>
void forEachDelta(const SequenceCode& c, std::size_t count, F f) {
    const std::int64_t* n = c.ns.data();
    std::int64_t p0 = 0, p1 = 0, p2 = 0;
    if (c.order == 0)
        for (std::size_t i = 0; i < count; ++i) f(n[i] - (i ? n[i - 1] : 0));
    else if (c.order == 1)
        for (std::size_t i = 0; i < count; ++i) {
            const std::int64_t d1 = n[i] - p0;
            f(d1 - p1);
            p0 = n[i];
            p1 = d1;
        }
    else
        for (std::size_t i = 0; i < count; ++i) {
            const std::int64_t d1 = n[i] - p0, d2 = d1 - p1;
            f(d2 - p2);
            p0 = n[i];
            p1 = d1;
            p2 = d2;
        }
}

/// The smallest coding of a sequence among the scales at which at most a few values are
/// exceptions, and the orders 0-2; false (use raw doubles) when some value has no decimal
/// code at all. `scratch` is reused between calls.
bool encodeSequence(const double* values, std::size_t count, std::size_t stride, SequenceCode& out,
                    std::vector<std::int64_t>& scratch);

/// The same coding found by the search over every candidate scale alone, without the
/// one-pass path that encodeSequence takes first in the common case (for tests: both must
/// agree on every sequence).
bool encodeSequenceBySearch(const double* values, std::size_t count, std::size_t stride, SequenceCode& out,
                            std::vector<std::int64_t>& scratch);

}  // namespace vac::binary
