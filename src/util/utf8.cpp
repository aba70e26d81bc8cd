// SPDX-License-Identifier: MIT
#include "util/utf8.hpp"

namespace vac::detail {

std::size_t utf8SequenceLength(const unsigned char* p, const unsigned char* end) {
    unsigned char c = *p;
    if (c < 0x80) return 1;
    std::size_t n;
    unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte (RFC 3629)
    if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c == 0xE0) n = 3, lo = 0xA0;
    else if (c == 0xED) n = 3, hi = 0x9F;  // no surrogates
    else if (c >= 0xE1 && c <= 0xEF) n = 3;
    else if (c == 0xF0) n = 4, lo = 0x90;
    else if (c == 0xF4) n = 4, hi = 0x8F;  // nothing above U+10FFFF
    else if (c >= 0xF1 && c <= 0xF3) n = 4;
    else return 0;
    if (static_cast<std::size_t>(end - p) < n) return 0;
    if (p[1] < lo || p[1] > hi) return 0;
    for (std::size_t i = 2; i < n; ++i)
        if (p[i] < 0x80 || p[i] > 0xBF) return 0;
    return n;
}

namespace {

bool isControl(unsigned char c) { return c < 0x20 || c == 0x7F; }

}  // namespace

bool isReportText(std::string_view s) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    const auto* end = p + s.size();
    while (p < end) {
        if (*p < 0x80) {
            if (isControl(*p)) return false;
            ++p;
            continue;
        }
        std::size_t n = utf8SequenceLength(p, end);
        if (n == 0) return false;
        p += n;
    }
    return true;
}

std::string reportText(std::string_view s) {
    static const char hex[] = "0123456789ABCDEF";
    std::string out;
    out.reserve(s.size());
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    const auto* end = p + s.size();
    while (p < end) {
        std::size_t n = *p < 0x80 ? (isControl(*p) ? 0 : 1) : utf8SequenceLength(p, end);
        if (n == 0) {
            out += "\\x";
            out += hex[*p >> 4];
            out += hex[*p & 15];
            ++p;
        } else {
            out.append(reinterpret_cast<const char*>(p), n);
            p += n;
        }
    }
    return out;
}

void appendPathText(std::string& path, std::string_view text) {
    for (char c : text) {
        if (c == '/') path += "\\x2F";
        else if (c == '[') path += "\\x5B";
        else if (c == ']') path += "\\x5D";
        else path += c;
    }
}

void makeReportText(std::string& s) {
    if (!isReportText(s)) s = reportText(s);
}

}  // namespace vac::detail
