// SPDX-License-Identifier: MIT
// Text of reports: every diagnostic message and path is valid UTF-8 whatever the input
// held (spec 9.6).
#pragma once

#include <string>
#include <string_view>

namespace vac::detail {

/// Length of the well-formed UTF-8 sequence at p (1-4), or 0 when the byte at p does not
/// start one (a stray continuation byte, an overlong form, a surrogate, a value above
/// U+10FFFF, or a sequence cut short).
std::size_t utf8SequenceLength(const unsigned char* p, const unsigned char* end);

/// True when `s` needs no escaping: well-formed UTF-8 without C0 controls or DEL.
bool isReportText(std::string_view s);

/// Report text of `s` (spec 9.6): each byte that is not part of a well-formed UTF-8
/// sequence, and each C0 control character or DEL, becomes the four characters `\xNN`
/// (two upper-case hexadecimal digits); everything else is copied.
std::string reportText(std::string_view s);

/// reportText applied in place, only when needed (the common case copies nothing).
void makeReportText(std::string& s);

/// Appends text quoted inside a location path step (spec 9.2.1): '/', '[' and ']' are
/// written \x2F, \x5B, \x5D so that they cannot be read as the path's own punctuation.
void appendPathText(std::string& path, std::string_view text);

}  // namespace vac::detail
