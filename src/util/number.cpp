// SPDX-License-Identifier: MIT
#include "util/number.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace vac::detail {

static inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

// The general case of scanNumber: exponents, long mantissas (q is where the fast path
// stopped, after the digits and the fraction).
NumberStatus scanNumberSlow(const char*& p, const char* q, const char* end, const char* intStart, const char* intEnd,
                            bool negative, double& value) {
    bool hasExponent = q < end && (*q == 'e' || *q == 'E');
    long exponent = 0;
    if (hasExponent) {
        ++q;
        bool eneg = false;
        if (q < end && (*q == '+' || *q == '-')) eneg = *q++ == '-';
        const char* e = q;
        while (q < end && isDigit(*q)) {
            if (exponent < 100000) exponent = exponent * 10 + (*q - '0');
            ++q;
        }
        if (q == e) return NumberStatus::Bad;
        if (eneg) exponent = -exponent;
    }
    auto r = std::from_chars(p, q, value);
    if (r.ec == std::errc::result_out_of_range) {
        // Overflow is non-finite; underflow rounds to a signed zero (nearest double).
        const char* s = intStart;
        while (s < intEnd && *s == '0') ++s;
        long magnitude = static_cast<long>(intEnd - s) + exponent;
        if (magnitude > 0) return NumberStatus::NonFinite;
        value = negative ? -0.0 : 0.0;
    } else if (r.ec != std::errc() || r.ptr != q) {
        return NumberStatus::Bad;
    }
    p = q;
    return NumberStatus::Ok;
}

bool scanUnsigned(const char*& p, const char* end, std::uint64_t maxValue, std::uint64_t& value) {
    const char* q = p;
    std::uint64_t v = 0;
    while (q < end && isDigit(*q)) {
        v = v * 10 + static_cast<std::uint64_t>(*q - '0');
        if (v > maxValue) return false;
        ++q;
    }
    if (q == p) return false;
    value = v;
    p = q;
    return true;
}

// Fast path of appendNumber for values with at most three decimals (what most files hold):
// formats the integer round(value * 1000) and places the point. Writes what std::to_chars
// writes, or returns 0 to leave the value to it. Why it is the same: for |value| < 10^12 a
// double's rounding interval is narrower than 0.0005, so the decimal n/1000 that reads back
// as value is the only decimal of at most three decimals that does, and every other one has
// more significant digits; fixed notation is never longer than scientific for such a
// non-integer, nor for an integer below 10^5 (tests/number_fast_test.cpp compares both).
static std::size_t formatThousandths(double value, char* buf) {
    if (!(value > -1e12 && value < 1e12)) return 0;  // NaN fails too
    double r = std::nearbyint(value * 1000.0);
    if (r / 1000.0 != value || (value == 0.0 && std::signbit(value))) return 0;
    std::int64_t n = static_cast<std::int64_t>(r);
    bool negative = n < 0;
    std::uint64_t u = negative ? static_cast<std::uint64_t>(-n) : static_cast<std::uint64_t>(n);
    std::uint64_t whole = u / 1000, frac = u % 1000;
    if (frac == 0 && whole >= 100000) return 0;  // to_chars may choose 1e+05 and the like
    char* p = buf;
    if (negative) *p++ = '-';
    p = std::to_chars(p, buf + 24, whole).ptr;
    if (frac) {
        *p++ = '.';
        p[0] = static_cast<char>('0' + frac / 100);
        p[1] = static_cast<char>('0' + frac / 10 % 10);
        p[2] = static_cast<char>('0' + frac % 10);
        int len = 3;
        while (p[len - 1] == '0') --len;
        p += len;
    }
    return static_cast<std::size_t>(p - buf);
}

void appendNumber(std::string& out, double value) {
    char buf[32];
    if (std::size_t n = formatThousandths(value, buf)) {
        out.append(buf, n);
        return;
    }
    auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

bool appendFixed(std::string& out, double value, int decimals) {
    if (!std::isfinite(value)) return false;
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, std::clamp(decimals, 0, 12));
    if (r.ec != std::errc()) return false;
    char* e = r.ptr;
    if (std::find(buf, e, '.') != e) {
        while (e[-1] == '0') --e;
        if (e[-1] == '.') --e;
    }
    std::string_view s(buf, static_cast<std::size_t>(e - buf));
    out.append(s == "-0" ? std::string_view("0") : s);
    return true;
}

void appendUnsigned(std::string& out, std::uint64_t value) {
    char buf[24];
    auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

void appendXmlAttribute(std::string& out, std::string_view s) {
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\t': out += "&#9;"; break;
            case '\n': out += "&#10;"; break;
            case '\r': out += "&#13;"; break;
            default: out += c;
        }
    }
}

bool isValidXmlString(const char* p, std::size_t n) {
    const auto* s = reinterpret_cast<const unsigned char*>(p);
    const auto* e = s + n;
    while (s < e) {
        unsigned c = *s;
        if (c < 0x80) {
            if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') return false;
            ++s;
            continue;
        }
        int len;
        std::uint32_t cp;
        if ((c & 0xE0) == 0xC0) {
            len = 2;
            cp = c & 0x1F;
        } else if ((c & 0xF0) == 0xE0) {
            len = 3;
            cp = c & 0x0F;
        } else if ((c & 0xF8) == 0xF0) {
            len = 4;
            cp = c & 0x07;
        } else {
            return false;
        }
        if (e - s < len) return false;
        for (int i = 1; i < len; ++i) {
            if ((s[i] & 0xC0) != 0x80) return false;
            cp = (cp << 6) | (s[i] & 0x3F);
        }
        // Overlong forms, surrogates, beyond U+10FFFF, and the two non-characters XML forbids.
        if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
            (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF || cp == 0xFFFE || cp == 0xFFFF)
            return false;
        s += len;
    }
    return true;
}

}  // namespace vac::detail
