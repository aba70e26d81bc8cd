// SPDX-License-Identifier: MIT
#include "binary/decimal.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vac::binary {

const double kPow10[kMaxScale + 1] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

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
    // NaN fails both comparisons; the bound keeps the conversion defined and n below 2^53.
    if (!(std::fabs(scaled) < 9007199254740992.0)) return false;
    // The nearest integer, ties away from zero. (Adding one half can round up a value just
    // below a half-integer; such a value is never exact at k, whichever n is tried.)
    n = static_cast<std::int64_t>(scaled < 0 ? scaled - 0.5 : scaled + 0.5);
    if (n > kMaxMantissa || n < -kMaxMantissa) return false;
    return sameBits(decodeDecimal(n, k), v);
}

namespace {

// Below this bound on |n| no two integers at one scale give the same double (the spacing of
// doubles near v is at most 2^-52 |v|), and the rounding of v 10^k finds that integer: a value's
// n at a scale is the same however it is found.
constexpr double kUniqueBound = 2251799813685248.0;     // 2^51
constexpr double kRoundToInteger = 6755399441055744.0;  // 1.5 2^52

std::uint64_t scalarCode(std::int64_t n, unsigned k) {
    const std::uint64_t zz = (static_cast<std::uint64_t>(n) << 1) ^ static_cast<std::uint64_t>(n >> 63);
    return (zz << 5) | k;
}

}  // namespace

bool encodeScalar(double v, std::uint64_t& code) {
    unsigned guess = 0;  // no guess: the search from scale 0
    return encodeScalar(v, code, guess);
}

bool encodeScalar(double v, std::uint64_t& code, unsigned& guess) {
    // Exact at the guess with |n| < 2^51: exact at guess - 1 exactly when n is a multiple of
    // 10 (with n / 10), and then at no scale below unless again so; the smallest scale is
    // the search's.
    std::int64_t n = 0;
    unsigned k = guess;
    if (k > 0 && k <= kMaxScale && exactAt(v, k, n) && std::fabs(static_cast<double>(n)) < kUniqueBound) {
        while (k > 0 && n % 10 == 0) n /= 10, --k;
        code = scalarCode(n, k);
        return true;
    }
    for (k = 0; k <= kMaxScale; ++k)
        if (exactAt(v, k, n)) {
            code = scalarCode(n, k);
            guess = k;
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

std::uint64_t zigzag(std::int64_t v) {
    return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
// Varint bytes by the index of the highest bit set: a load instead of a division by 7 in the
// loops that weigh every candidate coding (63 ^ clz is that index, one instruction on x86).
struct VarintBytesByTopBit {
    unsigned char v[64] = {};
    constexpr VarintBytesByTopBit() {
        for (int b = 0; b < 64; ++b) v[b] = static_cast<unsigned char>(b / 7 + 1);
    }
};
constexpr VarintBytesByTopBit kVarintBytesByTopBit;
std::size_t codeSize(std::uint64_t z) { return kVarintBytesByTopBit.v[63 ^ __builtin_clzll(z | 1)]; }
std::size_t varintSize(std::int64_t v) { return codeSize(zigzag(v)); }

}  // namespace

std::size_t zerosLeftOut(std::size_t zeros) {
    std::size_t field = 2;  // about what the `kept` field costs: its tag and varint
    for (std::uint64_t v = zeros; v >= 0x80; v >>= 7) ++field;
    return zeros > field ? zeros : 0;
}

void keepZerosBack(std::size_t n, std::size_t zeros[3]) {
    std::size_t present = 3 * n - zeros[0] - zeros[1] - zeros[2];
    const std::size_t need = (n + kCountRatio - 1) / kCountRatio - 1;
    for (int j = 0; j < 3 && present < need; ++j) {
        const std::size_t back = std::min(zeros[j], need - present);
        zeros[j] -= back;
        present += back;
    }
}

namespace {

// The `kept` field the writer pays for leaving `leftOut` zeros out (about: tag and varint).
std::size_t zerosFieldBytes(std::size_t leftOut) {
    return leftOut == 0 ? 0 : 2 + (leftOut >= 0x80) + (leftOut >= 0x4000) + (leftOut >= 0x200000);
}

constexpr std::int64_t kPow10Int[kMaxScale + 1] = {1,
                                                   10,
                                                   100,
                                                   1000,
                                                   10000,
                                                   100000,
                                                   1000000,
                                                   10000000,
                                                   100000000,
                                                   1000000000,
                                                   10000000000,
                                                   100000000000,
                                                   1000000000000,
                                                   10000000000000,
                                                   100000000000000,
                                                   1000000000000000,
                                                   10000000000000000,
                                                   0,
                                                   0,
                                                   0,
                                                   0,
                                                   0,
                                                   0};  // beyond 2^53: never a factor

// The largest |n| that times 10^j stays within the mantissa bound (0 where 10^j is no factor).
struct MaxScaled {
    std::int64_t v[kMaxScale + 1] = {};
    constexpr MaxScaled() {
        for (unsigned j = 0; j <= kMaxScale; ++j) v[j] = kPow10Int[j] ? kMaxMantissa / kPow10Int[j] : 0;
    }
};
constexpr MaxScaled kMaxScaled;

// How many of the last differences of each order (first, second, third) of n are zero.
void trailingZeros(const std::int64_t* n, std::size_t count, std::size_t zeros[kMaxOrder + 1]) {
    auto at = [&](std::size_t i, std::size_t back) { return i >= back ? n[i - back] : 0; };
    for (unsigned o = 0; o <= kMaxOrder; ++o) {
        std::size_t z = 0;
        for (std::size_t i = count; i-- > 0; ++z) {
            const std::int64_t a = at(i, 0), b = at(i, 1), c = at(i, 2), d = at(i, 3);
            const std::int64_t diff = o == 0   ? a - b
                                      : o == 1 ? (a - b) - (b - c)
                                               : ((a - b) - (b - c)) - ((b - c) - (c - d));
            if (diff != 0) break;
        }
        zeros[o] = z;
    }
}

// Each value's own smallest scale (ownK) and n there (ownN), and how many values have each
// scale (own); false when a value has no decimal code (the sequence is then raw).
bool ownScales(const double* values, std::size_t count, std::size_t stride, std::int64_t* ownN, std::int64_t* ownK,
               unsigned* own, unsigned& top) {
    unsigned guess = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const double v = values[i * stride];
        // Neighbours mostly have the same number of decimals: from the scale at which the
        // previous value was first found exact, down while exact (exact at k - 1 implies
        // exact at k), else up from 0. (Not from the previous value's own scale: a value with
        // a trailing zero decimal would make the next one miss.)
        unsigned k = guess;
        if (exactAt(v, k, ownN[i])) {
            // Exact at k - 1 exactly when n is a multiple of 10: n / 10^k and (n / 10) /
            // 10^(k-1) are the same quotient of exact operands, and exact at k - 1 with m
            // means exact at k with 10 m, the one nearest n.
            while (k > 0 && ownN[i] % 10 == 0) ownN[i] /= 10, --k;
        } else {
            k = 0;
            while (k <= kMaxScale && !exactAt(v, k, ownN[i])) ++k;
            if (k > kMaxScale) return false;
            guess = k;
        }
        ownK[i] = k;
        ++own[k];
        top = k > top ? k : top;
    }
    return true;
}

// What coding the sequence at scale k costs before its zeros are left out: the n of each
// value (ns), the varint bytes of the differences of each order, and the bytes of the
// exceptions (values whose own scale is above k). False when a value does not fit at k.
struct ScaleCost {
    std::size_t bytes[kMaxOrder + 1] = {};
    std::size_t exceptionBytes = 0;
};
bool costAt(unsigned k, const double* values, std::size_t count, std::size_t stride, const std::int64_t* ownN,
            const std::int64_t* ownK, std::int64_t* ns, ScaleCost& cost) {
    std::size_t exceptions = 0, last = 0;
    std::int64_t p0 = 0, p1 = 0, p2 = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const unsigned ki = static_cast<unsigned>(ownK[i]);
        std::int64_t n;
        if (ki <= k) {
            // A value exact at ki with n is exact at k with n 10^(k - ki) while that stays
            // below 2^53: the real quotient is the same, both operands still exact doubles.
            const std::int64_t f = kPow10Int[k - ki];
            const std::int64_t bound = kMaxScaled.v[k - ki];
            if (!(ownN[i] == 0 || (f != 0 && ownN[i] <= bound && ownN[i] >= -bound))) return false;
            n = ownN[i] * f;
        } else {
            // An exception: the nearest n feeds the differences; the value has its own code.
            const double scaled = values[i * stride] * kPow10[k];
            if (!(std::fabs(scaled) < 9007199254740992.0)) return false;
            n = std::llround(scaled);
            if (!(n <= kMaxMantissa && n >= -kMaxMantissa)) return false;
            const std::uint64_t code = scalarCode(ownN[i], ki);
            cost.exceptionBytes += codeSize(i - (exceptions ? last + 1 : 0)) + codeSize(code);
            last = i;
            ++exceptions;
        }
        ns[i] = n;
        const std::int64_t d1 = n - p0, d2 = d1 - p1, d3 = d2 - p2;
        p0 = n;
        p1 = d1;
        p2 = d2;
        cost.bytes[0] += varintSize(d1);
        cost.bytes[1] += varintSize(d2);
        cost.bytes[2] += varintSize(d3);
    }
    if (exceptions) cost.exceptionBytes += 4;  // two tags and lengths
    return true;
}

// The exceptions of the chosen scale: gaps between their indices, and their own codes.
void exceptionsOf(const std::int64_t* ownN, const std::int64_t* ownK, std::size_t count, SequenceCode& out) {
    for (std::size_t i = 0, previous = 0; i < count; ++i)
        if (static_cast<unsigned>(ownK[i]) > out.scale) {
            out.exceptionIndex.push_back(out.exceptionIndex.empty() ? i : i - previous - 1);
            out.exceptionValue.push_back(scalarCode(ownN[i], static_cast<unsigned>(ownK[i])));
            previous = i;
        }
}

// The orders' costs of a sequence at scale k (`bytes`: before its zeros are left out), and the
// choice among them (spec 10.4.2, libvac's writer): the fewest bytes, on a tie the smaller
// order; a scale tried earlier (a larger one) keeps a tie. True when `best` improved.
bool chooseOrder(unsigned k, const std::size_t bytes[kMaxOrder + 1], std::size_t exceptionBytes, const std::int64_t* ns,
                 std::size_t count, std::size_t& best, SequenceCode& out) {
    std::size_t zeros[kMaxOrder + 1];
    trailingZeros(ns, count, zeros);
    bool improved = false;
    for (unsigned order = 0; order <= kMaxOrder; ++order) {
        const std::size_t leftOut = zerosLeftOut(zeros[order] < count ? zeros[order] : count - 1);
        const std::size_t total =
            bytes[order] - leftOut + zerosFieldBytes(leftOut) + exceptionBytes + (k ? 2 : 0) + (order ? 2 : 0);
        if (total >= best) continue;
        best = total;
        out.scale = k;
        out.order = order;
        out.zeros = leftOut;
        improved = true;
    }
    return improved;
}

// The common case in one pass, without each value's own scale: every value exact at one
// scale k with |n| < 2^51, and more than a quarter of them not exact at k - 1 (n not a
// multiple of 10). Then k is the largest own scale and the only candidate (at k - 1 more than
// a quarter of the values would be exceptions), there are no exceptions, and each n is the
// one the search derives: the search's coding, found with a fraction of its work. False when
// the sequence is not such a case, or has a value with no decimal code: the search decides.
// The varint bytes of the differences of each order of n (orderBytes): one pass over 64-bit
// integers, or, when every |n_i| < 2^28 (then every difference fits in 32 bits), over their
// low halves, a loop the compiler vectorises (no value is carried from one step to the next).
void orderBytes(const std::int64_t* n, std::size_t count, std::int64_t magnitude, std::size_t bytes[kMaxOrder + 1]) {
    std::size_t i = 0;
    std::int64_t p0 = 0, p1 = 0, p2 = 0;
    auto step = [&](std::int64_t x) {
        const std::int64_t d1 = x - p0, d2 = d1 - p1, d3 = d2 - p2;
        p0 = x;
        p1 = d1;
        p2 = d2;
        bytes[0] += varintSize(d1);
        bytes[1] += varintSize(d2);
        bytes[2] += varintSize(d3);
    };
    if (magnitude >= (std::int64_t{1} << 28)) {
        for (; i < count; ++i) step(n[i]);
        return;
    }
    for (; i < count && i < 3; ++i) step(n[i]);
    std::uint32_t b0 = 0, b1 = 0, b2 = 0;
    auto size = [](std::uint32_t d) {
        const std::uint32_t z = (d << 1) ^ static_cast<std::uint32_t>(static_cast<std::int32_t>(d) >> 31);
        return 1u + (z > 0x7fu) + (z > 0x3fffu) + (z > 0x1fffffu) + (z > 0xfffffffu);
    };
    for (; i < count; ++i) {
        const std::uint32_t x0 = static_cast<std::uint32_t>(n[i]), x1 = static_cast<std::uint32_t>(n[i - 1]),
                            x2 = static_cast<std::uint32_t>(n[i - 2]), x3 = static_cast<std::uint32_t>(n[i - 3]);
        b0 += size(x0 - x1);
        b1 += size(x0 - 2 * x1 + x2);
        b2 += size(x0 - 3 * x1 + 3 * x2 - x3);
    }
    bytes[0] += b0;
    bytes[1] += b1;
    bytes[2] += b2;
}

// The common case in one pass, without each value's own scale: every value exact at one
// scale k with |n| < 2^51, and more than a quarter of them not exact at k - 1 (n not a
// multiple of 10). Then k is the largest own scale and the only candidate (at k - 1 more than
// a quarter of the values would be exceptions), there are no exceptions, and each n is the
// one the search derives: the search's coding, found with a fraction of its work. False when
// the sequence is not such a case, or has a value with no decimal code: the search decides.
bool singleScale(const double* values, std::size_t count, std::size_t stride, SequenceCode& out, std::int64_t* ns) {
    unsigned k = 0;
    for (;;) {  // from the start again at a larger k when a value needs one: at most 22 times
        const double p = kPow10[k];
        std::size_t own = 0, i = 0;
        std::int64_t magnitude = 0;  // at least the largest |n|
        for (; i < count; ++i) {
            const double v = values[i * stride];
            const double scaled = v * p;
            if (!(std::fabs(scaled) < kUniqueBound)) return false;
            // The nearest integer, as a double: adding 1.5 2^52 leaves no fraction bits. (Its
            // ties go to even where exactAt's go away from zero: a tie is never exact.)
            const double r = (scaled + kRoundToInteger) - kRoundToInteger;
            if (!sameBits(r / p, v)) break;  // p is 1 at k = 0: r / 1 is r
            const std::int64_t n = static_cast<std::int64_t>(r);
            own += n % 10 != 0;
            magnitude |= n < 0 ? -n : n;
            ns[i] = n;
        }
        if (i == count) {
            if (k > 0 && own * 4 <= count) return false;  // smaller scales are candidates too
            std::size_t bytes[kMaxOrder + 1] = {0, 0, 0}, best = ~std::size_t{0};
            orderBytes(ns, count, magnitude, bytes);
            chooseOrder(k, bytes, 0, ns, count, best, out);
            return true;
        }
        // Not exact at k, so at no smaller scale either (|n| < 2^51): its scale is above k.
        std::int64_t n = 0;
        do ++k;
        while (k <= kMaxScale && !exactAt(values[i * stride], k, n));
        if (k > kMaxScale) return false;
    }
}

void reset(SequenceCode& out) {
    out.zeros = 0;
    out.scale = 0;
    out.order = 0;
    out.exceptionIndex.clear();
    out.exceptionValue.clear();
}

}  // namespace

bool encodeSequenceBySearch(const double* values, std::size_t count, std::size_t stride, SequenceCode& out,
                            std::vector<std::int64_t>& scratch) {
    reset(out);
    out.count = count;
    // scratch: [0, count) own n, [count, 2 count) own scale, [2 count, 3 count) the n of a
    // candidate scale. (Grown only: a vector's resize writes every new element.)
    if (scratch.size() < 3 * count) scratch.resize(3 * count);
    std::int64_t* ownN = scratch.data();
    std::int64_t* ownK = ownN + count;
    std::int64_t* ns = ownK + count;
    unsigned own[kMaxScale + 2] = {};  // how many values have each smallest scale
    unsigned top = 0;
    if (!ownScales(values, count, stride, ownN, ownK, own, top)) return false;
    // Candidate scales: those at which at most a quarter of the values are exceptions (the
    // largest has none). Each candidate is costed at every order; the smallest total wins.
    std::size_t best = ~std::size_t{0};
    std::size_t above = 0;
    for (unsigned k = top + 1; k-- > 0;) {
        if (k < top) above += own[k + 1];
        if (above * 4 > count) break;
        if (k < top && own[k] == 0) continue;
        ScaleCost cost;
        if (!costAt(k, values, count, stride, ownN, ownK, ns, cost)) continue;
        if (chooseOrder(k, cost.bytes, cost.exceptionBytes, ns, count, best, out))
            out.ns.assign(ns, ns + count);  // a smaller scale may still win
    }
    if (best == ~std::size_t{0}) return false;
    exceptionsOf(ownN, ownK, count, out);
    return true;
}

bool encodeSequence(const double* values, std::size_t count, std::size_t stride, SequenceCode& out,
                    std::vector<std::int64_t>& scratch) {
    reset(out);
    out.count = count;
    if (out.ns.size() < count) out.ns.resize(count);
    if (singleScale(values, count, stride, out, out.ns.data())) return true;
    return encodeSequenceBySearch(values, count, stride, out, scratch);
}

}  // namespace vac::binary
