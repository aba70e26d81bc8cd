#include "binary/decimal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vac::binary {

const double kPow10[kMaxScale + 1] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                      1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

namespace {

bool sameBits(double a, double b) {
    std::uint64_t x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
}

}  // namespace

bool exactAt(double v, unsigned k, std::int64_t& n) {
    double scaled = v * kPow10[k];
    // NaN fails both comparisons; the bound keeps llround defined and n below 2^53.
    if (!(std::fabs(scaled) < 9007199254740992.0)) return false;
    n = std::llround(scaled);
    if (n > kMaxMantissa || n < -kMaxMantissa) return false;
    return sameBits(decodeDecimal(n, k), v);
}

bool encodeScalar(double v, std::uint64_t& code) {
    std::int64_t n = 0;
    for (unsigned k = 0; k <= kMaxScale; ++k)
        if (exactAt(v, k, n)) {
            std::uint64_t zz = (static_cast<std::uint64_t>(n) << 1) ^ static_cast<std::uint64_t>(n >> 63);
            code = (zz << 5) | k;
            return true;
        }
    return false;
}

bool decodeScalar(std::uint64_t code, double& v) {
    unsigned k = static_cast<unsigned>(code & 31u);
    std::uint64_t zz = code >> 5;
    std::int64_t n = static_cast<std::int64_t>(zz >> 1) ^ -static_cast<std::int64_t>(zz & 1);
    if (k > kMaxScale || n > kMaxMantissa || n < -kMaxMantissa) return false;
    v = decodeDecimal(n, k);
    return true;
}

namespace {

std::size_t varintSize(std::int64_t v) {
    std::uint64_t z = (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
    std::size_t n = 1;
    while (z >= 128) {
        z >>= 7;
        ++n;
    }
    return n;
}

}  // namespace

std::size_t trailingZerosLeftOut(std::size_t zeros, std::size_t count) {
    // count <= kCountRatio * (deltas + 1) keeps the model within a multiple of the input.
    const std::size_t minKept = (count + kCountRatio - 1) / kCountRatio - 1;
    const std::size_t kept = std::max(count - zeros, minKept);
    std::size_t countBytes = 2;  // the tag of `count` and its varint
    for (std::uint64_t v = count; v >= 0x80; v >>= 7) ++countBytes;
    return count - kept > countBytes ? count - kept : 0;
}

bool encodeSequence(const double* values, std::size_t count, std::size_t stride, unsigned& scale,
                    std::int64_t* deltas, bool& secondOrder) {
    // A value exact at k is exact at every larger k (same real quotient, both operands still
    // exact), so the smallest common k is the largest of the values' own smallest k.
    unsigned k = 0;
    std::int64_t n = 0;
    for (std::size_t i = 0; i < count; ++i) {
        double v = values[i * stride];
        while (!exactAt(v, k, n))
            if (++k > kMaxScale) return false;
    }
    std::int64_t previous = 0;
    for (std::size_t i = 0; i < count; ++i) {
        // Verify at the final k (the mantissa bound may fail there).
        if (!exactAt(values[i * stride], k, n)) return false;
        deltas[i] = n - previous;
        previous = n;
    }
    scale = k;
    // Second differences when they are shorter: smooth strokes move at a nearly constant
    // speed, so consecutive first differences are close (spec 10.4.2). Trailing zeros that
    // the writer leaves out (trailingZerosLeftOut) do not count.
    std::size_t first = 0, second = 0, zeros1 = 0, zeros2 = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const std::int64_t d2 = i == 0 ? deltas[0] : deltas[i] - deltas[i - 1];
        first += varintSize(deltas[i]);
        second += varintSize(d2);
        zeros1 = deltas[i] == 0 ? zeros1 + 1 : 0;
        zeros2 = d2 == 0 ? zeros2 + 1 : 0;
    }
    first -= trailingZerosLeftOut(zeros1, count);
    second -= trailingZerosLeftOut(zeros2, count);
    secondOrder = second < first;
    if (secondOrder)
        for (std::size_t i = count; i-- > 1;) deltas[i] -= deltas[i - 1];
    return true;
}

}  // namespace vac::binary
