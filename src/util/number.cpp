#include "util/number.hpp"

#include <charconv>
#include <cmath>

namespace vac::detail {

static inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

NumberStatus scanNumber(const char*& p, const char* end, double& value) {
    const char* q = p;
    bool negative = false;
    if (q < end && *q == '-') {
        negative = true;
        ++q;
    }
    const char* intStart = q;
    while (q < end && isDigit(*q)) ++q;
    if (q == intStart) return NumberStatus::Bad;
    const char* intEnd = q;
    if (q < end && *q == '.') {
        ++q;
        const char* f = q;
        while (q < end && isDigit(*q)) ++q;
        if (q == f) return NumberStatus::Bad;
    }
    long exponent = 0;
    if (q < end && (*q == 'e' || *q == 'E')) {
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

void appendNumber(std::string& out, double value) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

void appendUnsigned(std::string& out, std::uint64_t value) {
    char buf[24];
    auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, static_cast<std::size_t>(r.ptr - buf));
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
