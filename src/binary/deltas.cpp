#include "binary/deltas.hpp"

namespace vac::binary {

namespace {

constexpr std::int64_t kMaxDelta = (kMaxMantissa << 1) + 2;  // |n_i - n_(i-1)| < 2^54

inline std::int64_t unzigzag(std::uint64_t z) {
    return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
}

// Each bound keeps the next sum from overflowing; the values must stay below 2^53.
template <bool Second>
inline bool step(std::int64_t delta, std::int64_t& first, std::int64_t& value) {
    if (Second) {
        if (delta > 2 * kMaxDelta || delta < -2 * kMaxDelta) return false;
        delta = (first += delta);
    }
    if (delta > kMaxDelta || delta < -kMaxDelta) return false;
    value += delta;
    return value <= kMaxMantissa && value >= -kMaxMantissa;
}

template <bool Second>
bool run(DeltaDecoder& d, const unsigned char* p, const unsigned char* e) {
    std::int64_t value = d.value, first = d.first;
    double* out = d.out;
    const std::size_t stride = d.stride;
    const double divisor = d.divisor;
    std::size_t i = 0;
    bool ok = true;
    // Short varints are the rule (consecutive samples are close): 1 and 2 bytes inline.
    while (p < e && i < d.left) {
        std::uint64_t z = p[0];
        if (z < 0x80) {
            p += 1;
        } else if (e - p >= 2 && p[1] < 0x80) {
            z = (z & 0x7F) | (static_cast<std::uint64_t>(p[1]) << 7);
            p += 2;
        } else {
            z = 0;
            int shift = 0;
            for (;; shift += 7) {
                if (p >= e || shift >= 64) return false;
                const unsigned char b = *p++;
                z |= static_cast<std::uint64_t>(b & 0x7F) << shift;
                if (b < 0x80) break;
            }
        }
        if (!step<Second>(unzigzag(z), first, value)) {
            ok = false;
            break;
        }
        out[i * stride] = static_cast<double>(value) / divisor;
        ++i;
    }
    d.value = value;
    d.first = first;
    d.out += i * stride;
    d.left -= i;
    d.index += i;
    return ok;
}

}  // namespace

bool DeltaDecoder::chunk(const unsigned char* b, const unsigned char* e) {
    return second ? run<true>(*this, b, e) : run<false>(*this, b, e);
}

bool DeltaDecoder::one(std::uint64_t zigzag) {
    if (left == 0) return true;
    const bool ok = second ? step<true>(unzigzag(zigzag), first, value) : step<false>(unzigzag(zigzag), first, value);
    if (!ok) return false;
    *out = static_cast<double>(value) / divisor;
    out += stride;
    --left;
    ++index;
    return true;
}

bool DeltaDecoder::zeros() {
    if (left == 0) return true;
    if (!second) {
        // The last value repeats (it was checked when it was decoded).
        const double v = static_cast<double>(value) / divisor;
        for (; left > 0; --left, ++index, out += stride) *out = v;
        return true;
    }
    for (; left > 0; --left, ++index, out += stride) {
        if (!step<true>(0, first, value)) return false;
        *out = static_cast<double>(value) / divisor;
    }
    return true;
}

}  // namespace vac::binary
