// SPDX-License-Identifier: MIT
// The XML encoding of .vac (spec/vac-format.md, chapter 7).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vac/number.hpp"  // formatNumber, declared here before
#include "vac/read.hpp"
#include "vac/write.hpp"

VAC_API_BEGIN
namespace vac {

/// Reads a .vac XML document. Never throws for bad input: syntax errors are a Fatal
/// XML_SYNTAX diagnostic with line:column; every semantic problem is a diagnostic with
/// line:column, and reading goes on. Unknown content is kept in Extras (options.keepExtras).
ReadResult readXml(std::string_view bytes, const ReadOptions& options, Diagnostics& diags);
/// Same, parsing in place in `buffer` (no copy); the buffer is consumed.
ReadResult readXml(std::vector<char>&& buffer, const ReadOptions& options, Diagnostics& diags);
ReadResult readXmlFile(const std::string& path, const ReadOptions& options, Diagnostics& diags);

/// Writes the canonical XML form (spec 7.10) and appends it to `out`: the same document
/// always gives the same bytes, and readXml() of the result gives back an identical document
/// (every double bit for bit). A document XML cannot hold so (spec 7.11: a number that is not
/// finite, an id beyond 2147483647, a string XML cannot carry, a depth order that does not
/// list every cell once) is refused: nothing is appended and the result names each problem
/// (UNWRITABLE_VALUE, UNWRITABLE_DEPTH_ORDER). Thread-safe for distinct outputs.
WriteResult writeXml(const Document& doc, std::string& out);

}  // namespace vac
VAC_API_END
