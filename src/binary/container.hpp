// SPDX-License-Identifier: MIT
// The container around the payload (spec 10.2, 10.3): fixed 40-byte little-endian header,
// CRC-32 of the stored bytes, optional zlib.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "vac/read.hpp"

namespace vac::binary {

inline constexpr char kMagic[8] = {'\x89', 'V', 'A', 'C', '\r', '\n', '\x1a', '\n'};
inline constexpr std::size_t kHeaderSize = 40;
inline constexpr std::uint32_t kKnownFlags = 0;  // format 1.0 defines no feature flag

enum class Compression : std::uint32_t { None = 0, Zlib = 1 };

struct Header {
    std::uint16_t versionMajor = 1;
    std::uint16_t versionMinor = 0;
    std::uint32_t flags = 0;
    std::uint32_t compression = 0;
    std::uint32_t crc = 0;            ///< CRC-32 of the stored payload bytes
    std::uint64_t storedLength = 0;   ///< bytes after the header
    std::uint64_t payloadLength = 0;  ///< bytes of the (uncompressed) Protobuf message
};

// Byte offsets of the header fields (spec 10.2, table 10.1).
inline constexpr std::size_t kOffVersionMajor = 8;
inline constexpr std::size_t kOffVersionMinor = 10;
inline constexpr std::size_t kOffFlags = 12;
inline constexpr std::size_t kOffCompression = 16;
inline constexpr std::size_t kOffCrc = 20;
inline constexpr std::size_t kOffStoredLength = 24;
inline constexpr std::size_t kOffPayloadLength = 32;

/// Decodes the fixed fields (no checks); `bytes` has at least kHeaderSize bytes.
Header decodeHeader(const char* bytes);
void encodeHeader(const Header& h, char* out);

/// The container checks of spec 10.2.6 in their order (steps 1-12; step 10, the CRC-32, only
/// when `checkCrc`): Ok with `h` decoded, else the status of the first failure, reported into
/// `diags` (binary.cpp).
ReadStatus checkContainer(std::string_view bytes, const Limits& limits, bool checkCrc, Diagnostics& diags, Header& h);

/// zlib-compresses `in` (level 0-9), appended to `out`. False with a message on failure.
bool deflateBytes(std::string_view in, int level, std::string& out, std::string& error);

enum class InflateStatus {
    Ok,
    Corrupt,    ///< zlib data error, or stored bytes after the stream's end
    Cut,        ///< the stored bytes end before the stream does
    EndsEarly,  ///< a complete stream shorter than declared
    TooLong,    ///< the stream has more than the declared bytes to give
};
/// Inflates into exactly `expected` bytes at `out` (already allocated): never writes more,
/// and says what is wrong with the stream otherwise.
InflateStatus inflateBytes(std::string_view in, char* out, std::size_t expected, std::string& message);

}  // namespace vac::binary
