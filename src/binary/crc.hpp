// SPDX-License-Identifier: MIT
// CRC-32 of ISO 3309 / ITU-T V.42 (spec 10.2.4), as zlib's crc32() computes it. The reader
// checks it over the whole stored payload before anything else, so it is on the read path:
// on x86-64 with PCLMULQDQ the bulk is folded 64 bytes at a time with carry-less
// multiplication (Intel's "Fast CRC Computation for Generic Polynomials Using PCLMULQDQ"),
// several times faster than zlib's table code; everywhere else, and for the tail, zlib.
#pragma once

#include <cstdint>
#include <string_view>

namespace vac::binary {

/// CRC-32 of `bytes` (initial value and final XOR 0xFFFFFFFF).
std::uint32_t crc32Of(std::string_view bytes);

/// The same with zlib alone (for tests that compare both).
std::uint32_t crc32Zlib(std::string_view bytes);

}  // namespace vac::binary
