// SPDX-License-Identifier: MIT
// Locale-independent number scanning and formatting shared by every text reader and writer
// (spec 7.6). Never use strtod/atof/pugixml as_double: they depend on the locale.
#pragma once

#include <cfloat>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace vac::detail {

enum class NumberStatus : std::uint8_t { Ok, Bad, NonFinite };

/// The general case of scanNumber (exponents, long mantissas), where its fast path stopped.
NumberStatus scanNumberSlow(const char*& p, const char* q, const char* end, const char* intStart, const char* intEnd,
                            bool negative, double& value);

// Appends the decimal digits at q to mantissa (wrapping past 19 digits); returns the end.
inline const char* accumulateDigits(const char* q, const char* end, std::uint64_t& mantissa) {
    for (; q < end; ++q) {
        unsigned d = static_cast<unsigned>(static_cast<unsigned char>(*q)) - '0';
        if (d > 9) break;
        mantissa = mantissa * 10 + d;
    }
    return q;
}

/// Scans one number at p (no leading whitespace) following the grammar
///   ["-"] digit+ ["." digit+] [("e" | "E") ["+" | "-"] digit+]
/// and converts it to the nearest double (underflow gives a signed zero). On success p is
/// moved past the number. Inline: the readers call it once per number, and nearly every
/// number takes the fast path.
inline NumberStatus scanNumber(const char*& p, const char* end, double& value) {
    // Powers of ten that are exact doubles (10^22 is the largest).
    static constexpr double kExactPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    const char* q = p;
    bool negative = false;
    if (q < end && *q == '-') {
        negative = true;
        ++q;
    }
    // One pass over the digits, accumulating them as an integer mantissa (it wraps when
    // there are more than 19 digits; the fast path below is then not taken).
    std::uint64_t mantissa = 0;
    const char* intStart = q;
    q = accumulateDigits(q, end, mantissa);
    if (q == intStart) return NumberStatus::Bad;
    const char* intEnd = q;
    int fraction = 0;
    if (q < end && *q == '.') {
        ++q;
        const char* f = q;
        q = accumulateDigits(q, end, mantissa);
        if (q == f) return NumberStatus::Bad;
        fraction = static_cast<int>(q - f);
    }
    const std::ptrdiff_t digits = (intEnd - intStart) + fraction;
    bool hasExponent = q < end && (*q == 'e' || *q == 'E');
    // Exact fast path (Clinger): the mantissa and 10^fraction are exact doubles, so one
    // correctly rounded division gives the nearest double, the same bits as from_chars.
    // (Only where doubles are evaluated in double precision: no x87 double rounding.)
    if (FLT_EVAL_METHOD == 0 && !hasExponent && digits <= 19 && mantissa <= (std::uint64_t(1) << 53) &&
        fraction <= 22) {
        double v = static_cast<double>(mantissa);
        if (fraction) v /= kExactPow10[fraction];
        value = negative ? -v : v;
        p = q;
        return NumberStatus::Ok;
    }
    return scanNumberSlow(p, q, end, intStart, intEnd, negative, value);
}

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
