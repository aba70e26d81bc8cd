// SPDX-License-Identifier: MIT
// The binary encoding of .vac (spec/binary.md, chapter 10): a framed container (signature,
// version, feature flags, compression, lengths, CRC-32) around a Protobuf payload
// (spec/vac.proto), read and written by the library itself; zlib stays private to it.
#pragma once

#include <string>
#include <string_view>

#include "vac/read.hpp"
#include "vac/write.hpp"

VAC_API_BEGIN
namespace vac {

/// Size of the fixed container header (spec 10.2).
inline constexpr std::size_t kBinaryHeaderSize = 40;

/// Reads a binary container. Never throws for bad input: every container or payload problem
/// is a diagnostic with its code, the byte offset and the field path
/// (e.g. "layers[0].key_edges[42].curve_x"). Checks every length against the bytes left and
/// the limits (options.limits) before allocating. Thread-safe for distinct `diags`.
ReadResult readBinary(std::string_view bytes, const ReadOptions& options, Diagnostics& diags);

/// Writes the document as a binary container into `out` (replacing its content), compressed
/// as options.compress and options.level say (the other fields are ignored).
/// Deterministic: the same document and options always give the same bytes, and readBinary()
/// of them gives back an identical document. A document the payload cannot hold so (spec
/// 7.11: a number that is not finite, an id beyond 2147483647, a string XML cannot carry, a
/// depth-order entry naming no cell, a payload over 2 GiB) is refused with each problem named
/// (UNWRITABLE_*); a zlib level outside 0-9 is UNSUPPORTED_FORMAT. On failure `out` is empty.
/// Thread-safe for distinct outputs; `doc` is only read.
WriteResult writeBinary(const Document& doc, const WriteOptions& options, std::string& out);

}  // namespace vac
VAC_API_END
