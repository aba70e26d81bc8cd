// SPDX-License-Identifier: MIT
#include "binary/deltas.hpp"

namespace vac::binary {

namespace {

// |difference of order j| < 2^(53 + j) (spec 10.4.2): each bound keeps the next sum from
// overflowing; the values must stay below 2^53.
constexpr std::int64_t kBound1 = (std::int64_t{1} << 54) - 1;
constexpr std::int64_t kBound2 = (std::int64_t{1} << 55) - 1;
constexpr std::int64_t kBound3 = (std::int64_t{1} << 56) - 1;

inline std::int64_t unzigzag(std::uint64_t z) {
    return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
}
inline bool within(std::int64_t v, std::int64_t bound) { return v <= bound && v >= -bound; }

template <unsigned Order>
inline bool step(std::int64_t delta, std::int64_t& d1, std::int64_t& d2, std::int64_t& value) {
    if (Order == 2) {
        if (!within(delta, kBound3)) return false;
        delta = (d2 += delta);
    }
    if (Order >= 1) {
        if (!within(delta, kBound2)) return false;
        delta = (d1 += delta);
    }
    if (!within(delta, kBound1)) return false;
    value += delta;
    return within(value, kMaxMantissa);
}

template <unsigned Order>
const unsigned char* decode(DeltaDecoder& d, const unsigned char* p, const unsigned char* e, std::size_t n) {
    std::int64_t value = d.value, d1 = d.d1, d2 = d.d2;
    double* out = d.out;
    const std::size_t stride = d.stride;
    const double divisor = d.divisor;
    std::size_t i = 0;
    bool ok = true;
    // Short varints are the rule (consecutive samples are close): 1 and 2 bytes inline.
    for (; i < n; ++i) {
        if (p >= e) {
            ok = false;
            break;
        }
        std::uint64_t z;
        // One or two bytes without a branch on which (their mix is not predictable).
        const std::uint64_t b0 = p[0], b1 = e - p >= 2 ? p[1] : 0x80;
        const std::uint64_t two = b0 >> 7;
        if (!(two & (b1 >> 7))) {
            z = (b0 & 0x7F) | ((b1 << 7) & (0 - two));
            p += 1 + two;
        } else {
            z = 0;
            for (int shift = 0;; shift += 7) {
                if (p >= e || shift >= 64) return nullptr;
                const unsigned char b = *p++;
                z |= static_cast<std::uint64_t>(b & 0x7F) << shift;
                if (b < 0x80) break;
            }
        }
        if (!step<Order>(unzigzag(z), d1, d2, value)) {
            ok = false;
            break;
        }
        out[i * stride] = static_cast<double>(value) / divisor;
    }
    d.value = value;
    d.d1 = d1;
    d.d2 = d2;
    d.out += i * stride;
    d.index += i;
    return ok ? p : nullptr;
}

}  // namespace

const unsigned char* DeltaDecoder::run(const unsigned char* p, const unsigned char* e, std::size_t n) {
    switch (order) {
        case 0: return decode<0>(*this, p, e, n);
        case 1: return decode<1>(*this, p, e, n);
        default: return decode<2>(*this, p, e, n);
    }
}

bool DeltaDecoder::zeros(std::size_t n) {
    if (n == 0) return true;
    if (order == 0) {
        // The last value repeats (it was checked when it was decoded).
        const double v = static_cast<double>(value) / divisor;
        for (; n > 0; --n, ++index, out += stride) *out = v;
        return true;
    }
    for (; n > 0; --n, ++index, out += stride) {
        const bool ok = order == 1 ? step<1>(0, d1, d2, value) : step<2>(0, d1, d2, value);
        if (!ok) return false;
        *out = static_cast<double>(value) / divisor;
    }
    return true;
}

const unsigned char* skipVarints(const unsigned char* p, const unsigned char* e, std::size_t n) {
    for (; n > 0 && p < e; ++p)
        if (*p < 0x80) --n;
    return p;
}

}  // namespace vac::binary
