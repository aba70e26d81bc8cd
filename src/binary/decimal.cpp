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

std::size_t zerosLeftOut(std::size_t zeros) {
    std::size_t field = 2;  // the tag of `zeros` and its varint
    for (std::uint64_t v = zeros; v >= 0x80; v >>= 7) ++field;
    return zeros > field ? zeros : 0;
}

namespace {

std::size_t codeSize(std::uint64_t z) {
    std::size_t n = 1;
    while (z >= 128) {
        z >>= 7;
        ++n;
    }
    return n;
}

// Differences of n of order `order` + 1, in place.
void difference(std::int64_t* d, std::size_t count, unsigned order) {
    for (unsigned o = 0; o <= order; ++o)
        for (std::size_t i = count; i-- > 1;) d[i] -= d[i - 1];
}

// Bytes of the deltas present plus the `zeros` field when trailing zeros are left out.
std::size_t deltaBytes(const std::int64_t* d, std::size_t count, std::size_t& leftOut) {
    std::size_t bytes = 0, zeros = 0;
    for (std::size_t i = 0; i < count; ++i) {
        bytes += varintSize(d[i]);
        zeros = d[i] == 0 ? zeros + 1 : 0;
    }
    leftOut = zerosLeftOut(zeros < count ? zeros : count - 1);  // at least one delta is kept
    if (leftOut == 0) return bytes;
    return bytes - leftOut + 2 + (leftOut >= 0x80) + (leftOut >= 0x4000) + (leftOut >= 0x200000);
}

}  // namespace

bool encodeSequence(const double* values, std::size_t count, std::size_t stride, SequenceCode& out,
                    std::vector<std::int64_t>& scratch) {
    out.zeros = 0;
    out.scale = 0;
    out.order = 0;
    out.deltas.clear();
    out.exceptionIndex.clear();
    out.exceptionValue.clear();
    // Each value's own smallest scale; a value without a decimal code makes it raw.
    unsigned own[kMaxScale + 2] = {};  // how many values have each smallest scale
    std::uint64_t code = 0;
    std::int64_t n = 0;
    unsigned top = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const double v = values[i * stride];
        unsigned k = 0;
        while (k <= kMaxScale && !exactAt(v, k, n)) ++k;
        if (k > kMaxScale) return false;
        ++own[k];
        top = k > top ? k : top;
    }
    // Candidate scales: those at which at most a quarter of the values are exceptions (the
    // largest has none). A value exact at k is exact at every larger k while |n| < 2^53.
    std::size_t best = ~std::size_t{0};
    std::size_t above = 0;
    for (unsigned k = top + 1; k-- > 0;) {
        if (k < top) above += own[k + 1];
        if (above * 4 > count) break;
        if (k < top && own[k] == 0) continue;
        scratch.resize(2 * count);
        std::int64_t* base = scratch.data();
        bool fits = true;
        std::size_t exceptionBytes = 0, exceptions = 0, last = 0;
        for (std::size_t i = 0; i < count && fits; ++i) {
            const double v = values[i * stride];
            if (exactAt(v, k, n)) {
                base[i] = n;
                continue;
            }
            // An exception: the nearest n feeds the differences; the value has its own code.
            const double scaled = v * kPow10[k];
            fits = std::fabs(scaled) < 9007199254740992.0;
            if (!fits) break;
            base[i] = std::llround(scaled);
            fits = base[i] <= kMaxMantissa && base[i] >= -kMaxMantissa && encodeScalar(v, code);
            exceptionBytes += codeSize(i - (exceptions ? last + 1 : 0)) + codeSize(code);
            last = i;
            ++exceptions;
        }
        if (!fits) continue;
        if (exceptions) exceptionBytes += 4;  // two tags and lengths
        for (unsigned order = 0; order <= kMaxOrder; ++order) {
            std::int64_t* d = base + count;
            std::copy(base, base + count, d);
            difference(d, count, order);
            std::size_t leftOut = 0;
            const std::size_t bytes = deltaBytes(d, count, leftOut) + exceptionBytes + (k ? 2 : 0) + (order ? 2 : 0);
            if (bytes >= best) continue;
            best = bytes;
            out.scale = k;
            out.order = order;
            out.deltas.assign(d, d + count);
            out.zeros = leftOut;
            out.exceptionIndex.clear();
            out.exceptionValue.clear();
            std::size_t previous = 0;
            for (std::size_t i = 0; i < count; ++i)
                if (!exactAt(values[i * stride], k, n)) {
                    encodeScalar(values[i * stride], code);
                    out.exceptionIndex.push_back(out.exceptionIndex.empty() ? i : i - previous - 1);
                    out.exceptionValue.push_back(code);
                    previous = i;
                }
        }
    }
    return best != ~std::size_t{0};
}

}  // namespace vac::binary
