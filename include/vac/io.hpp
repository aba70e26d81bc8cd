// SPDX-License-Identifier: MIT
// One entry point for every encoding: the format is detected from the content, never from
// the file name (spec 7.1, 10.1). Writing is atomic: a failure never leaves a partial file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vac/read.hpp"
#include "vac/write.hpp"

VAC_API_BEGIN
namespace vac {

/// Looks at the first bytes (spec 7.1.1): the binary signature, its first four bytes (a
/// damaged signature) or a non-empty input cut inside them (Binary), or an XML document whose
/// root element is <vac> (Xml) or <vec> (VPaint). Anything else is Unknown.
/// Thread-safe.
Format detectFormat(const char* data, std::size_t size);

/// Reads any supported encoding. An Unknown format is Fatal (spec 7.1.1): NOT_VAC for input
/// that is not a .vac at all (empty, only whitespace, not starting with '<' such as a PNG or
/// plain text, or XML whose root element is another one such as <svg>), else the XML reader's
/// diagnostic (XML_SYNTAX for malformed XML). Diagnostics go to `diags`; the status says
/// whether a document was read. Thread-safe for distinct `diags`.
ReadResult readDocument(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags,
                        Format* detected = nullptr);
/// Same, from bytes the caller keeps (a memory-mapped file, data embedded in a program): only
/// read during the call, never kept. Binary input is read where it lies; XML and .vec input is
/// copied once, as their parsers work in place.
ReadResult readDocument(std::string_view bytes, const ReadOptions& options, Diagnostics& diags,
                        Format* detected = nullptr);
ReadResult readDocumentFile(const std::string& path, const ReadOptions& options, Diagnostics& diags,
                            Format* detected = nullptr);

/// Encodes a document into `out` (replacing its content) in options.format. Refuses, writing
/// nothing, a document the encoding cannot hold so that its reader reads it back equal
/// (spec 7.11, UNWRITABLE_* codes naming the layer, cell and value; for .vec without `lossy`:
/// anything it would lose), and an encoding not built into this library (UNSUPPORTED_FORMAT).
/// When `lost` is given it receives one line per kind of content that was approximated or
/// dropped (only a lossy .vec export has any). Thread-safe for distinct outputs; `doc` is
/// only read.
WriteResult encodeDocument(const Document& doc, const WriteOptions& options, std::string& out,
                           std::vector<std::string>* lost = nullptr);

/// Encodes and writes atomically: a temporary file beside `path`, flushed, then renamed over
/// it. On failure `path` is untouched; a file that cannot be written is IO_ERROR. `lost` as
/// for encodeDocument.
WriteResult writeDocumentFile(const Document& doc, const std::string& path, const WriteOptions& options,
                              std::vector<std::string>* lost = nullptr);
/// Writes bytes atomically (same guarantees): Ok, or IoError with an IO_ERROR diagnostic.
WriteResult writeFileAtomic(const std::string& path, const std::string& bytes);

}  // namespace vac
VAC_API_END
