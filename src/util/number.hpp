// SPDX-License-Identifier: MIT
// Locale-independent number scanning and formatting shared by every text reader and writer
// (spec 7.6). Never use strtod/atof/pugixml as_double: they depend on the locale.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace vac::detail {

enum class NumberStatus : std::uint8_t { Ok, Bad, NonFinite };

/// Scans one number at p (no leading whitespace) following the grammar
///   ["-"] digit+ ["." digit+] [("e" | "E") ["+" | "-"] digit+]
/// and converts it to the nearest double (underflow gives a signed zero). On success p is
/// moved past the number.
NumberStatus scanNumber(const char*& p, const char* end, double& value);

/// Scans an unsigned decimal integer no larger than maxValue.
bool scanUnsigned(const char*& p, const char* end, std::uint64_t maxValue, std::uint64_t& value);

/// Shortest representation that reads back bit for bit (std::to_chars).
void appendNumber(std::string& out, double value);
void appendUnsigned(std::string& out, std::uint64_t value);
/// `value` rounded to `decimals` (0..12) places, trailing zeros and a bare point dropped, "-0"
/// as "0" (the compact numbers of SVG and the player). False, writing nothing, when the value
/// is not finite or too long for fixed notation; the caller chooses what to write instead.
bool appendFixed(std::string& out, double value, int decimals);

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
inline void skipSpace(const char*& p, const char* end) {
    while (p < end && isSpace(*p)) ++p;
}

/// Appends s as the content of a double-quoted XML attribute: & < > " escaped, and TAB, LF,
/// CR as character references so that attribute-value normalisation keeps them (spec 7.9).
void appendXmlAttribute(std::string& out, std::string_view s);

/// Checks UTF-8 well-formedness and that every character is one XML 1.0 can carry.
bool isValidXmlString(const char* p, std::size_t n);

}  // namespace vac::detail
