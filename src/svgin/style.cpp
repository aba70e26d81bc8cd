// SPDX-License-Identifier: MIT
// Colours (CSS Color 3 syntax and names), paints and lengths as SVG presentation attributes
// and `style` declarations write them.
#include "svgin/style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "util/number.hpp"

namespace vac::svgin {

namespace {

struct Named {
    const char* name;
    unsigned rgb;
};

// The CSS colour keywords (CSS Color 3, 4.3).
constexpr Named kNames[] = {
    {"aliceblue", 0xF0F8FF},
    {"antiquewhite", 0xFAEBD7},
    {"aqua", 0x00FFFF},
    {"aquamarine", 0x7FFFD4},
    {"azure", 0xF0FFFF},
    {"beige", 0xF5F5DC},
    {"bisque", 0xFFE4C4},
    {"black", 0x000000},
    {"blanchedalmond", 0xFFEBCD},
    {"blue", 0x0000FF},
    {"blueviolet", 0x8A2BE2},
    {"brown", 0xA52A2A},
    {"burlywood", 0xDEB887},
    {"cadetblue", 0x5F9EA0},
    {"chartreuse", 0x7FFF00},
    {"chocolate", 0xD2691E},
    {"coral", 0xFF7F50},
    {"cornflowerblue", 0x6495ED},
    {"cornsilk", 0xFFF8DC},
    {"crimson", 0xDC143C},
    {"cyan", 0x00FFFF},
    {"darkblue", 0x00008B},
    {"darkcyan", 0x008B8B},
    {"darkgoldenrod", 0xB8860B},
    {"darkgray", 0xA9A9A9},
    {"darkgreen", 0x006400},
    {"darkgrey", 0xA9A9A9},
    {"darkkhaki", 0xBDB76B},
    {"darkmagenta", 0x8B008B},
    {"darkolivegreen", 0x556B2F},
    {"darkorange", 0xFF8C00},
    {"darkorchid", 0x9932CC},
    {"darkred", 0x8B0000},
    {"darksalmon", 0xE9967A},
    {"darkseagreen", 0x8FBC8F},
    {"darkslateblue", 0x483D8B},
    {"darkslategray", 0x2F4F4F},
    {"darkslategrey", 0x2F4F4F},
    {"darkturquoise", 0x00CED1},
    {"darkviolet", 0x9400D3},
    {"deeppink", 0xFF1493},
    {"deepskyblue", 0x00BFFF},
    {"dimgray", 0x696969},
    {"dimgrey", 0x696969},
    {"dodgerblue", 0x1E90FF},
    {"firebrick", 0xB22222},
    {"floralwhite", 0xFFFAF0},
    {"forestgreen", 0x228B22},
    {"fuchsia", 0xFF00FF},
    {"gainsboro", 0xDCDCDC},
    {"ghostwhite", 0xF8F8FF},
    {"gold", 0xFFD700},
    {"goldenrod", 0xDAA520},
    {"gray", 0x808080},
    {"green", 0x008000},
    {"greenyellow", 0xADFF2F},
    {"grey", 0x808080},
    {"honeydew", 0xF0FFF0},
    {"hotpink", 0xFF69B4},
    {"indianred", 0xCD5C5C},
    {"indigo", 0x4B0082},
    {"ivory", 0xFFFFF0},
    {"khaki", 0xF0E68C},
    {"lavender", 0xE6E6FA},
    {"lavenderblush", 0xFFF0F5},
    {"lawngreen", 0x7CFC00},
    {"lemonchiffon", 0xFFFACD},
    {"lightblue", 0xADD8E6},
    {"lightcoral", 0xF08080},
    {"lightcyan", 0xE0FFFF},
    {"lightgoldenrodyellow", 0xFAFAD2},
    {"lightgray", 0xD3D3D3},
    {"lightgreen", 0x90EE90},
    {"lightgrey", 0xD3D3D3},
    {"lightpink", 0xFFB6C1},
    {"lightsalmon", 0xFFA07A},
    {"lightseagreen", 0x20B2AA},
    {"lightskyblue", 0x87CEFA},
    {"lightslategray", 0x778899},
    {"lightslategrey", 0x778899},
    {"lightsteelblue", 0xB0C4DE},
    {"lightyellow", 0xFFFFE0},
    {"lime", 0x00FF00},
    {"limegreen", 0x32CD32},
    {"linen", 0xFAF0E6},
    {"magenta", 0xFF00FF},
    {"maroon", 0x800000},
    {"mediumaquamarine", 0x66CDAA},
    {"mediumblue", 0x0000CD},
    {"mediumorchid", 0xBA55D3},
    {"mediumpurple", 0x9370DB},
    {"mediumseagreen", 0x3CB371},
    {"mediumslateblue", 0x7B68EE},
    {"mediumspringgreen", 0x00FA9A},
    {"mediumturquoise", 0x48D1CC},
    {"mediumvioletred", 0xC71585},
    {"midnightblue", 0x191970},
    {"mintcream", 0xF5FFFA},
    {"mistyrose", 0xFFE4E1},
    {"moccasin", 0xFFE4B5},
    {"navajowhite", 0xFFDEAD},
    {"navy", 0x000080},
    {"oldlace", 0xFDF5E6},
    {"olive", 0x808000},
    {"olivedrab", 0x6B8E23},
    {"orange", 0xFFA500},
    {"orangered", 0xFF4500},
    {"orchid", 0xDA70D6},
    {"palegoldenrod", 0xEEE8AA},
    {"palegreen", 0x98FB98},
    {"paleturquoise", 0xAFEEEE},
    {"palevioletred", 0xDB7093},
    {"papayawhip", 0xFFEFD5},
    {"peachpuff", 0xFFDAB9},
    {"peru", 0xCD853F},
    {"pink", 0xFFC0CB},
    {"plum", 0xDDA0DD},
    {"powderblue", 0xB0E0E6},
    {"purple", 0x800080},
    {"red", 0xFF0000},
    {"rosybrown", 0xBC8F8F},
    {"royalblue", 0x4169E1},
    {"saddlebrown", 0x8B4513},
    {"salmon", 0xFA8072},
    {"sandybrown", 0xF4A460},
    {"seagreen", 0x2E8B57},
    {"seashell", 0xFFF5EE},
    {"sienna", 0xA0522D},
    {"silver", 0xC0C0C0},
    {"skyblue", 0x87CEEB},
    {"slateblue", 0x6A5ACD},
    {"slategray", 0x708090},
    {"slategrey", 0x708090},
    {"snow", 0xFFFAFA},
    {"springgreen", 0x00FF7F},
    {"steelblue", 0x4682B4},
    {"tan", 0xD2B48C},
    {"teal", 0x008080},
    {"thistle", 0xD8BFD8},
    {"tomato", 0xFF6347},
    {"turquoise", 0x40E0D0},
    {"violet", 0xEE82EE},
    {"wheat", 0xF5DEB3},
    {"white", 0xFFFFFF},
    {"whitesmoke", 0xF5F5F5},
    {"yellow", 0xFFFF00},
    {"yellowgreen", 0x9ACD32},
};

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// One channel of rgb(): a number (0-255) or a percentage.
bool channel(std::string_view s, double& v) {
    s = trim(s);
    bool percent = !s.empty() && s.back() == '%';
    if (percent) s.remove_suffix(1);
    if (s.empty() || scanNumber(s, v) != s.size()) return false;
    if (percent) v = v * 255 / 100;
    v = std::clamp(v, 0.0, 255.0);
    return true;
}

}  // namespace

std::size_t scanNumber(std::string_view s, double& v) {
    auto digits = [&](std::size_t& j) {
        const std::size_t from = j;
        while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j;
        return j - from;
    };
    std::size_t j = 0;
    const bool negative = j < s.size() && s[j] == '-';
    if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
    const std::size_t intFrom = j, intDigits = digits(j);
    std::size_t fracFrom = j, fracDigits = 0;
    if (j < s.size() && s[j] == '.') {
        fracFrom = ++j;
        fracDigits = digits(j);
    }
    if (intDigits + fracDigits == 0) return 0;
    std::size_t expFrom = j, expEnd = j;
    if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
        if (digits(k) > 0) expFrom = j + 1, expEnd = j = k;
    }
    // The same number in the grammar of spec 7.6, which the library's scanner converts.
    std::string t;
    t.reserve(j + 3);
    if (negative) t += '-';
    if (intDigits) t.append(s.substr(intFrom, intDigits));
    else t += '0';
    if (fracDigits) t.append(".").append(s.substr(fracFrom, fracDigits));
    if (expEnd > expFrom) {
        t += 'e';
        const std::string_view e = s.substr(expFrom, expEnd - expFrom);
        t.append(e[0] == '+' ? e.substr(1) : e);
    }
    const char* p = t.data();
    double value = 0;
    if (detail::scanNumber(p, t.data() + t.size(), value) != detail::NumberStatus::Ok) return 0;
    v = value;
    return j;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

bool parseColor(std::string_view text, Color& out) {
    std::string_view s = trim(text);
    if (!s.empty() && s[0] == '#') {
        s.remove_prefix(1);
        int d[6];
        for (std::size_t i = 0; i < s.size() && i < 6; ++i) d[i] = hexDigit(s[i]);
        if (s.size() == 3 && d[0] >= 0 && d[1] >= 0 && d[2] >= 0) {
            out = Color{d[0] * 17.0, d[1] * 17.0, d[2] * 17.0, 1};
            return true;
        }
        if (s.size() == 6 && std::all_of(d, d + 6, [](int x) { return x >= 0; })) {
            out = Color{d[0] * 16.0 + d[1], d[2] * 16.0 + d[3], d[4] * 16.0 + d[5], 1};
            return true;
        }
        return false;
    }
    std::string l = lower(s);
    if (l.rfind("rgb(", 0) == 0 || l.rfind("rgba(", 0) == 0) {
        std::size_t open = l.find('('), close = l.rfind(')');
        if (close == std::string::npos || close != l.size() - 1) return false;
        std::string_view args(l);
        args = args.substr(open + 1, close - open - 1);
        std::vector<std::string_view> parts;
        std::size_t at = 0;
        while (true) {
            std::size_t c = args.find(',', at);
            parts.push_back(args.substr(at, c == std::string_view::npos ? std::string_view::npos : c - at));
            if (c == std::string_view::npos) break;
            at = c + 1;
        }
        if (parts.size() != 3 && parts.size() != 4) return false;
        Color c;
        if (!channel(parts[0], c.r) || !channel(parts[1], c.g) || !channel(parts[2], c.b)) return false;
        if (parts.size() == 4) {
            double a = 0;
            if (!channel(parts[3], a)) return false;
            std::string_view p = trim(parts[3]);
            double alpha = 0;
            scanNumber(p, alpha);  // channel() read it whole
            c.a = p.back() == '%' ? a / 255 : std::clamp(alpha, 0.0, 1.0);
        }
        out = c;
        return true;
    }
    for (const Named& n : kNames)
        if (l == n.name) {
            out = Color{static_cast<double>(n.rgb >> 16), static_cast<double>((n.rgb >> 8) & 0xFF),
                        static_cast<double>(n.rgb & 0xFF), 1};
            return true;
        }
    return false;
}

bool parsePaint(std::string_view text, Paint& out) {
    std::string_view s = trim(text);
    std::string l = lower(s);
    out = Paint{};
    if (l == "none" || l == "transparent") return true;
    if (l == "currentcolor") {
        out.kind = Paint::Current;
        return true;
    }
    if (l.rfind("url(", 0) == 0) {
        out.kind = Paint::Url;
        std::size_t close = s.find(')');
        if (close == std::string_view::npos) return false;
        std::string_view rest = trim(s.substr(close + 1));
        if (!rest.empty()) {
            if (lower(rest) == "none") return true;
            out.hasFallback = parseColor(rest, out.color);
            return out.hasFallback;
        }
        return true;
    }
    out.kind = Paint::Rgb;
    return parseColor(s, out.color);
}

bool parseLength(std::string_view text, double& out) {
    const std::string_view t = trim(text);
    double v = 0;
    const std::size_t used = scanNumber(t, v);
    if (used == 0) return false;
    std::string unit = lower(trim(t.substr(used)));
    double f = 0;
    if (unit.empty() || unit == "px") f = 1;
    else if (unit == "mm") f = 96 / 25.4;
    else if (unit == "cm") f = 96 / 2.54;
    else if (unit == "in") f = 96;
    else if (unit == "pt") f = 96.0 / 72;
    else if (unit == "pc") f = 16;
    else return false;
    out = v * f;
    return true;
}

}  // namespace vac::svgin
