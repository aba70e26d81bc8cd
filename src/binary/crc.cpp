// SPDX-License-Identifier: MIT
#include "binary/crc.hpp"

#include <zlib.h>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define VAC_CRC_PCLMUL 1
#endif

namespace vac::binary {

namespace {

// zlib's crc32 on any length (it takes uInt lengths).
std::uint32_t zlibCrc(std::uint32_t crc, const unsigned char* p, std::size_t n) {
    uLong c = crc;
    while (n > 0) {
        const uInt chunk = static_cast<uInt>(n > (1u << 30) ? (1u << 30) : n);
        c = crc32(c, p, chunk);
        p += chunk;
        n -= chunk;
    }
    return static_cast<std::uint32_t>(c);
}

#ifdef VAC_CRC_PCLMUL

// Folding constants of the bit-reflected polynomial 0xEDB88320: x^(4*128+32), x^(4*128-32)
// mod P (k1, k2), then for one 128-bit lane (k3, k4), 64 bits (k5), and Barrett's mu and P.
alignas(16) const std::uint64_t kK1K2[2] = {0x0154442bd4, 0x01c6e41596};
alignas(16) const std::uint64_t kK3K4[2] = {0x01751997d0, 0x00ccaa009e};
alignas(16) const std::uint64_t kK5[2] = {0x0163cd6124, 0x0000000000};
alignas(16) const std::uint64_t kPoly[2] = {0x01db710641, 0x01f7011641};

#define VAC_PCLMUL_TARGET __attribute__((target("pclmul,sse4.1")))

VAC_PCLMUL_TARGET inline __m128i load(const unsigned char* q) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(q));
}
// x times the two halves of k, added to the next 128 bits.
VAC_PCLMUL_TARGET inline __m128i fold(__m128i x, __m128i k, __m128i next) {
    const __m128i lo = _mm_clmulepi64_si128(x, k, 0x00);
    const __m128i hi = _mm_clmulepi64_si128(x, k, 0x11);
    return _mm_xor_si128(_mm_xor_si128(hi, lo), next);
}

// `crc` and the result are the internal (pre-inverted) register; n >= 64, a multiple of 16.
VAC_PCLMUL_TARGET std::uint32_t foldCrc(std::uint32_t crc, const unsigned char* p, std::size_t n) {
    __m128i x1 = load(p), x2 = load(p + 16), x3 = load(p + 32), x4 = load(p + 48);
    x1 = _mm_xor_si128(x1, _mm_cvtsi32_si128(static_cast<int>(crc)));
    __m128i k = _mm_load_si128(reinterpret_cast<const __m128i*>(kK1K2));
    p += 64;
    n -= 64;
    for (; n >= 64; p += 64, n -= 64) {
        x1 = fold(x1, k, load(p));
        x2 = fold(x2, k, load(p + 16));
        x3 = fold(x3, k, load(p + 32));
        x4 = fold(x4, k, load(p + 48));
    }
    // Four lanes into one, then the remaining 16-byte blocks.
    k = _mm_load_si128(reinterpret_cast<const __m128i*>(kK3K4));
    x1 = fold(x1, k, x2);
    x1 = fold(x1, k, x3);
    x1 = fold(x1, k, x4);
    for (; n >= 16; p += 16, n -= 16) x1 = fold(x1, k, load(p));
    // 128 bits to 64, then Barrett reduction to 32.
    const __m128i mask32 = _mm_setr_epi32(~0, 0, ~0, 0);
    x2 = _mm_clmulepi64_si128(x1, k, 0x10);
    x1 = _mm_xor_si128(_mm_srli_si128(x1, 8), x2);
    k = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(kK5));
    x2 = _mm_srli_si128(x1, 4);
    x1 = _mm_clmulepi64_si128(_mm_and_si128(x1, mask32), k, 0x00);
    x1 = _mm_xor_si128(x1, x2);
    k = _mm_load_si128(reinterpret_cast<const __m128i*>(kPoly));
    x2 = _mm_and_si128(x1, mask32);
    x2 = _mm_clmulepi64_si128(x2, k, 0x10);
    x2 = _mm_and_si128(x2, mask32);
    x2 = _mm_clmulepi64_si128(x2, k, 0x00);
    x1 = _mm_xor_si128(x1, x2);
    return static_cast<std::uint32_t>(_mm_extract_epi32(x1, 1));
}

bool hasPclmul() {
    static const bool yes = __builtin_cpu_supports("pclmul") && __builtin_cpu_supports("sse4.1");
    return yes;
}

#endif

}  // namespace

std::uint32_t crc32Zlib(std::string_view bytes) {
    return zlibCrc(0, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
}

std::uint32_t crc32Of(std::string_view bytes) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    std::size_t n = bytes.size();
    std::uint32_t crc = 0;
#ifdef VAC_CRC_PCLMUL
    if (n >= 64 && hasPclmul()) {
        const std::size_t bulk = n & ~std::size_t{15};
        crc = ~foldCrc(~crc, p, bulk);
        p += bulk;
        n -= bulk;
    }
#endif
    return zlibCrc(crc, p, n);
}

}  // namespace vac::binary
