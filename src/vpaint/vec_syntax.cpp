// SPDX-License-Identifier: MIT
#include "vpaint/vec_syntax.hpp"

#include <algorithm>
#include <cmath>

#include "util/number.hpp"

namespace vac::vec {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::string quoted(std::string_view t) {
    std::string s = "'";
    s.append(t.substr(0, 40));
    if (t.size() > 40) s += "...";
    return s + "'";
}

std::string_view trim(std::string_view s, std::size_t& base) {
    std::size_t i = 0;
    while (i < s.size() && isWhite(s[i])) ++i;
    std::size_t j = s.size();
    while (j > i && isWhite(s[j - 1])) --j;
    base += i;
    return s.substr(i, j - i);
}

}  // namespace

IntStatus parseInt(std::string_view t, std::int64_t& v) {
    std::size_t i = 0;
    bool neg = false;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) neg = t[i++] == '-';
    std::size_t digits = i;
    std::int64_t x = 0;
    while (i < t.size() && isDigit(t[i])) {
        x = x * 10 + (t[i] - '0');
        if (x > 2147483648LL) return IntStatus::Bad;  // beyond 32 bits: Qt gives 0
        ++i;
    }
    if (i == digits || i != t.size()) {
        double d;
        if (parseReal(t, d) == RealStatus::Ok) return IntStatus::NotInteger;
        return IntStatus::Bad;
    }
    v = neg ? -x : x;
    if (v > 2147483647LL) return IntStatus::Bad;
    return IntStatus::Ok;
}

RealStatus parseReal(std::string_view t, double& v) {
    std::size_t i = 0;
    if (i < t.size() && t[i] == '+') ++i;
    {  // Numbers in our grammar (all that VPaint writes) need no rewriting.
        const char* p = t.data() + i;
        const char* end = t.data() + t.size();
        double x;
        if (p != end && detail::scanNumber(p, end, x) == detail::NumberStatus::Ok && p == end) {
            v = x;
            return RealStatus::Ok;
        }
    }
    // Qt also accepts a missing integer part (".5") and a missing fraction ("5."): rewrite
    // those into our grammar in a small buffer.
    std::string buf;
    bool rewrite = false;
    for (std::size_t k = i; k < t.size(); ++k)
        if (t[k] == '.' && (k == i || (k > i && t[k - 1] == '-') || k + 1 == t.size() || !isDigit(t[k + 1])))
            rewrite = true;
    std::string_view s = t.substr(i);
    if (rewrite) {
        for (std::size_t k = 0; k < s.size(); ++k) {
            bool startOfMantissa = k == 0 || s[k - 1] == '-';
            if (s[k] == '.' && startOfMantissa) buf += '0';
            buf += s[k];
            if (s[k] == '.' && (k + 1 == s.size() || !isDigit(s[k + 1]))) buf += '0';
        }
        s = buf;
    }
    if (s.empty()) return RealStatus::Bad;
    const char* p = s.data();
    const char* end = p + s.size();
    switch (detail::scanNumber(p, end, v)) {
        case detail::NumberStatus::Ok: return p == end ? RealStatus::Ok : RealStatus::Bad;
        case detail::NumberStatus::NonFinite: return RealStatus::NonFinite;
        case detail::NumberStatus::Bad: break;
    }
    return RealStatus::Bad;
}

bool parseIntValue(std::string_view s, const char* what, std::int64_t& v, Issues& is) {
    std::size_t base = 0;
    std::string_view t = trim(s, base);
    switch (parseInt(t, v)) {
        case IntStatus::Ok: return true;
        case IntStatus::NotInteger:
            v = 0;
            return is.fail(Code::VecNotInteger, base,
                           std::string(what) + " " + quoted(t) + " is not an integer (VPaint reads 0)");
        case IntStatus::Bad: break;
    }
    v = 0;
    return is.fail(Code::BadNumber, base, std::string(what) + " " + quoted(t) + " is not an integer (VPaint reads 0)");
}

bool parseIdToken(const Token& t, const char* what, Id& v, Issues& is) {
    std::int64_t x = 0;
    switch (parseInt(t.text, x)) {
        case IntStatus::Ok:
            if (x >= 0) {
                v = static_cast<Id>(x);
                return true;
            }
            v = 0;
            return is.fail(Code::BadId, t.offset, std::string(what) + " " + quoted(t.text) + " is negative");
        case IntStatus::NotInteger:
            v = 0;
            return is.fail(Code::VecNotInteger, t.offset,
                           std::string(what) + " " + quoted(t.text) + " is not an integer (VPaint reads 0)");
        case IntStatus::Bad: break;
    }
    v = 0;
    return is.fail(Code::BadId, t.offset, std::string(what) + " " + quoted(t.text) + " is not an id (VPaint reads 0)");
}

bool parseRealValue(std::string_view s, const char* what, double& v, Issues& is) {
    std::size_t base = 0;
    std::string_view t = trim(s, base);
    switch (parseReal(t, v)) {
        case RealStatus::Ok: return true;
        case RealStatus::NonFinite:
            return is.fail(Code::NonFiniteNumber, base, std::string(what) + " " + quoted(t) + " is not finite");
        case RealStatus::Bad: break;
    }
    return is.fail(Code::BadNumber, base, std::string(what) + " " + quoted(t) + " is not a number (VPaint reads 0)");
}

bool parsePair(std::string_view s, char vpaintSeparator, bool integers, const char* what, Vec2& out, Issues& is) {
    Token toks[2];
    std::size_t count = 0;
    char sep = 0;
    bool fragile = false;
    forEachToken(
        s, 0, [](char c) { return isWhite(c) || c == ','; },
        [&](const Token& t) {
            if (count < 2) toks[count] = t;
            ++count;
        });
    if (count != 2)
        return is.fail(Code::BadValue, 0,
                       std::string(what) + " must be two numbers, found " + std::to_string(count) + " items");
    // What VPaint reads: exactly "a<sep>b".
    std::size_t gap = toks[1].offset - (toks[0].offset + toks[0].text.size());
    if (gap == 1) sep = s[toks[0].offset + toks[0].text.size()];
    if (toks[0].offset != 0 || toks[1].offset + toks[1].text.size() != s.size() || sep != vpaintSeparator)
        fragile = true;
    if (fragile)
        is.add(Code::VecFragileSyntax, 0,
               std::string(what) + " is read here, but VPaint expects exactly one " +
                   (vpaintSeparator == ' ' ? "space" : "comma") + " between the two numbers");
    double v[2];
    for (int k = 0; k < 2; ++k) {
        if (integers) {
            std::int64_t x = 0;
            Issues sub;
            if (!parseIntValue(toks[k].text, what, x, sub)) {
                for (Issue& i : sub.list) is.add(i.code, toks[k].offset + i.offset, i.message);
                is.failed = true;
            }
            v[k] = static_cast<double>(x);
            continue;
        }
        switch (parseReal(toks[k].text, v[k])) {
            case RealStatus::Ok: break;
            case RealStatus::NonFinite:
                return is.fail(Code::NonFiniteNumber, toks[k].offset, std::string(what) + " holds a non-finite number");
            case RealStatus::Bad:
                return is.fail(Code::BadNumber, toks[k].offset,
                               std::string(what) + ": " + quoted(toks[k].text) + " is not a number");
        }
    }
    out.x = v[0];
    out.y = v[1];
    return !is.failed;
}

bool parseColor(std::string_view s, Color& out, Issues& is) {
    // VPaint removes all whitespace, then expects "rgba(" ... ")". Most values have none: they
    // are read in place.
    std::string c;
    std::vector<std::size_t> at;  // offset in s of each kept character (when some are removed)
    std::string_view kept = s;
    bool white = false;
    for (char ch : s) white |= isWhite(ch);
    if (white) {
        for (std::size_t i = 0; i < s.size(); ++i)
            if (!isWhite(s[i])) {
                c += s[i];
                at.push_back(i);
            }
        kept = c;
    }
    if (kept.size() < 6 || kept.compare(0, 5, "rgba(") != 0 || kept.back() != ')')
        return is.fail(Code::BadValue, 0, "colour " + quoted(s) + " is not rgba(r,g,b,a), the only form VPaint reads");
    std::string_view body(kept.data() + 5, kept.size() - 6);
    Token parts[4];
    std::size_t count = 0, start = 0;
    for (std::size_t i = 0; i <= body.size(); ++i)
        if (i == body.size() || body[i] == ',') {
            if (count < 4) parts[count] = Token{body.substr(start, i - start), start + 5};
            ++count;
            start = i + 1;
        }
    if (count != 4) return is.fail(Code::BadValue, 0, "colour " + quoted(s) + " must have 4 components");
    double ch[4];
    for (int k = 0; k < 4; ++k) {
        std::size_t off = !white ? parts[k].offset : parts[k].offset < at.size() ? at[parts[k].offset] : 0;
        if (k < 3) {
            std::int64_t x = 0;
            switch (parseInt(parts[k].text, x)) {
                case IntStatus::Ok: break;
                case IntStatus::NotInteger:
                    is.add(Code::VecNotInteger, off,
                           "colour channel " + quoted(parts[k].text) + " is not an integer (VPaint reads 0)");
                    is.failed = true;
                    x = 0;
                    break;
                case IntStatus::Bad:
                    return is.fail(Code::BadNumber, off,
                                   "colour channel " + quoted(parts[k].text) + " is not a number");
            }
            ch[k] = static_cast<double>(x);
            if (ch[k] < 0.0 || ch[k] > 255.0) {
                is.add(Code::ColorOutOfRange, off,
                       "colour channel " + quoted(parts[k].text) + " is outside [0, 255]; clamped");
                is.failed = true;
                ch[k] = ch[k] < 0.0 ? 0.0 : 255.0;
            }
        } else {
            switch (parseReal(parts[k].text, ch[k])) {
                case RealStatus::Ok: break;
                case RealStatus::NonFinite: return is.fail(Code::NonFiniteNumber, off, "colour alpha is not finite");
                case RealStatus::Bad:
                    return is.fail(Code::BadNumber, off, "colour alpha " + quoted(parts[k].text) + " is not a number");
            }
            if (ch[k] < 0.0 || ch[k] > 1.0) {
                is.add(Code::ColorOutOfRange, off,
                       "colour alpha " + quoted(parts[k].text) + " is outside [0, 1]; clamped");
                is.failed = true;
                ch[k] = ch[k] < 0.0 ? 0.0 : 1.0;
            }
        }
    }
    out = Color{ch[0], ch[1], ch[2], ch[3]};
    return !is.failed;
}

namespace {

// The numbers of a curve in the common case: every token a number of our grammar, whole
// samples, within the limit. False as soon as anything else is met; parseCurve then reads
// the list token by token, which reports the problem.
bool readPlainCurve(std::string_view data, const Limits& limits, std::vector<Sample>& out, double& ds) {
    const char* p = data.data();
    const char* end = p + data.size();
    // VPaint writes "x,y,w" samples: two commas each, so the count sizes the array once.
    auto commas = static_cast<std::uint64_t>(std::count(p, end, ','));
    out.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(commas / 2, limits.maxSamplesPerCurve)));
    double v[3];
    int k = -1;  // the next number: -1 is ds, then x, y, width
    for (;;) {
        while (p < end && isListSep(*p)) ++p;
        if (p == end) break;
        double x;
        if (detail::scanNumber(p, end, x) != detail::NumberStatus::Ok || (p < end && !isListSep(*p))) return false;
        if (k < 0) {
            ds = x;
            k = 0;
            continue;
        }
        v[k++] = x;
        if (k == 3) {
            if (out.size() >= limits.maxSamplesPerCurve) return false;
            out.push_back(Sample{v[0], v[1], v[2]});
            k = 0;
        }
    }
    return k <= 0;
}

}  // namespace

bool parseCurve(std::string_view s, bool format10, const Limits& limits, std::vector<Sample>& out, double& ds,
                Issues& is) {
    out.clear();
    ds = 5.0;
    std::size_t base = 0;
    std::string_view t = trim(s, base);
    std::string_view data;
    std::size_t dataBase = 0;
    constexpr std::string_view k16 = "xywdense(", k10 = "xyw-dense:";
    if (t.substr(0, k16.size()) == k16) {
        if (format10) is.add(Code::VecFragileSyntax, base, "curve uses the 1.6 syntax xywdense(...) in a 1.0 file");
        if (t.back() != ')') return is.fail(Code::BadValue, base + t.size(), "curve 'xywdense(' is not closed by ')'");
        data = t.substr(k16.size(), t.size() - k16.size() - 1);
        dataBase = base + k16.size();
    } else if (t.substr(0, k10.size()) == k10) {
        if (!format10)
            is.add(Code::VecFragileSyntax, base,
                   "curve uses the 1.0 syntax 'xyw-dense:' in a file that is not 1.0 (VPaint cannot read it)");
        data = t.substr(k10.size());
        dataBase = base + k10.size();
    } else {
        std::size_t paren = t.find('(');
        return is.fail(Code::BadValue, base,
                       "curve type " + quoted(t.substr(0, paren)) + " is not xywdense, the only one VPaint reads");
    }
    if (readPlainCurve(data, limits, out, ds)) return true;
    out.clear();
    ds = 5.0;
    // Count first, so that the limit is checked before anything is allocated.
    std::uint64_t count = 0;
    forEachToken(data, dataBase, isListSep, [&](const Token&) { ++count; });
    if (count == 0) return true;  // no ds: VPaint's empty curve
    std::uint64_t samples = (count - 1) / 3;
    if (samples > limits.maxSamplesPerCurve)
        return is.fail(Code::LimitSamples, dataBase,
                       "the curve has " + std::to_string(samples) + " samples, more than the limit of " +
                           std::to_string(limits.maxSamplesPerCurve));
    out.reserve(static_cast<std::size_t>(samples));
    std::uint64_t k = 0;
    double triple[3];
    std::size_t leftoverAt = 0;
    forEachToken(data, dataBase, isListSep, [&](const Token& tok) {
        if (is.failed) return;
        std::uint64_t i = k++;
        if (i > 3 * samples) {
            if (i == 3 * samples + 1) leftoverAt = tok.offset;
            return;
        }
        double v = 0.0;
        switch (parseReal(tok.text, v)) {
            case RealStatus::Ok: break;
            case RealStatus::NonFinite:
                is.fail(Code::NonFiniteNumber, tok.offset, "curve number " + quoted(tok.text) + " is not finite");
                return;
            case RealStatus::Bad:
                is.fail(Code::BadNumber, tok.offset, "curve number " + quoted(tok.text) + " is not a number");
                return;
        }
        if (i == 0) {
            ds = v;
            return;
        }
        triple[(i - 1) % 3] = v;
        if ((i - 1) % 3 == 2) out.push_back(Sample{triple[0], triple[1], triple[2]});
    });
    if (is.failed) {
        out.clear();
        return false;
    }
    if (count - 1 != 3 * samples)
        is.add(Code::VecIgnoredText, leftoverAt,
               "the curve ends with " + std::to_string(count - 1 - 3 * samples) +
                   " number(s) that do not make a whole x,y,width sample; ignored as VPaint does");
    return true;
}

bool parseKeyListBody(std::string_view body, std::size_t base, const Limits& limits, KeyList& out, Issues& is) {
    out = KeyList{};
    std::vector<Token> toks;
    bool tooLong = false;
    forEachToken(body, base, isListSep, [&](const Token& t) {
        if (toks.size() >= limits.maxListLength) tooLong = true;
        else toks.push_back(t);
    });
    if (tooLong)
        return is.fail(Code::LimitCycleLength, base,
                       "the list has more items than the limit of " + std::to_string(limits.maxListLength));
    if (toks.empty())
        return is.fail(Code::VecEmptyList, base > 0 ? base - 1 : 0, "the list \"[]\" is empty (VPaint crashes on it)");
    char last = toks[0].text.back();
    if (toks.size() == 1 && last != '+' && last != '-') {
        out.vertex = true;
        return parseIdToken(toks[0], "vertex id", out.vertexId, is);
    }
    out.halfedges.reserve(toks.size());
    for (const Token& t : toks) {
        char sign = t.text.back();
        if (sign != '+' && sign != '-')
            return is.fail(Code::BadValue, t.offset,
                           "halfedge " + quoted(t.text) + " has no sign '+' or '-' (VPaint misreads it)");
        Halfedge h;
        h.forward = sign == '+';
        if (!parseIdToken(Token{t.text.substr(0, t.text.size() - 1), t.offset}, "edge id", h.edge, is)) return false;
        out.halfedges.push_back(h);
    }
    return true;
}

bool parseKeyList(std::string_view s, const Limits& limits, KeyList& out, Issues& is) {
    std::vector<Block> blocks;
    if (!findBlocks(s, limits, blocks, is)) return false;
    if (blocks.size() != 1)
        return is.fail(blocks.empty() ? Code::VecEmptyList : Code::BadValue, 0,
                       blocks.empty() ? "expected a list \"[...]\""
                                      : "expected one list \"[...]\", found " + std::to_string(blocks.size()));
    return parseKeyListBody(s.substr(blocks[0].begin, blocks[0].size), blocks[0].begin, limits, out, is);
}

bool findBlocks(std::string_view s, const Limits& limits, std::vector<Block>& out, Issues& is) {
    out.clear();
    std::size_t i = 0;
    std::size_t ignoredAt = std::string_view::npos;
    while (i < s.size()) {
        char c = s[i];
        if (c == '[') {
            std::size_t close = s.find(']', i + 1);
            if (close == std::string_view::npos) return is.fail(Code::BadValue, i, "'[' is not closed by ']'");
            if (out.size() >= limits.maxListLength)
                return is.fail(Code::LimitCycleLength, i,
                               "more cycles than the limit of " + std::to_string(limits.maxListLength));
            out.push_back(Block{i + 1, close - i - 1});
            i = close + 1;
            continue;
        }
        if (!isWhite(c) && ignoredAt == std::string_view::npos) ignoredAt = i;
        ++i;
    }
    if (ignoredAt != std::string_view::npos)
        is.add(Code::VecIgnoredText, ignoredAt, "text outside \"[...]\" is ignored, as VPaint does");
    return true;
}

bool parseAnimatedVertex(std::string_view s, const Limits& limits, AnimatedVertex& out, Issues& is) {
    out.vertices.clear();
    bool ok = true;
    forEachToken(
        s, 0, [](char c) { return isListSep(c) || c == '[' || c == ']'; },
        [&](const Token& t) {
            if (!ok) return;
            if (out.vertices.size() >= limits.maxListLength) {
                ok = is.fail(
                    Code::LimitCycleLength, t.offset,
                    "the animated vertex has more items than the limit of " + std::to_string(limits.maxListLength));
                return;
            }
            Id v = 0;
            ok = parseIdToken(t, "inbetween vertex id", v, is);
            out.vertices.push_back(v);
        });
    if (!ok) return false;
    if (out.vertices.empty()) return is.fail(Code::VecEmptyList, 0, "the animated vertex \"[]\" is empty");
    return true;
}

bool parseAnimatedCycleBody(std::string_view body, std::size_t base, const Limits& limits, std::vector<RawNode>& out,
                            Issues& is) {
    out.clear();
    auto sep = [](char c) { return isListSep(c) || c == '[' || c == ']' || c == '(' || c == ')' || c == ':'; };
    Token group[6];
    int k = 0;
    bool ok = true;
    auto label = [&](const Token& t, const char* what, NodeLabel& v, bool nullable) {
        if (t.text == "_") {
            if (nullable) {
                v = kNullLabel;
                return true;
            }
            return is.fail(Code::BadValue, t.offset,
                           std::string(what) + " must name a node, not '_' (VPaint needs a " + what + " node)");
        }
        Id x = 0;
        if (!parseIdToken(t, what, x, is)) return false;
        v = x;
        return true;
    };
    forEachToken(body, base, sep, [&](const Token& t) {
        if (!ok) return;
        group[k++] = t;
        if (k < 6) return;
        k = 0;
        if (out.size() >= limits.maxNodesPerCycle) {
            ok = is.fail(
                Code::LimitNodes, t.offset,
                "the animated cycle has more nodes than the limit of " + std::to_string(limits.maxNodesPerCycle));
            return;
        }
        RawNode rn;
        rn.offset = group[0].offset;
        AnimatedCycleNode& n = rn.node;
        std::string_view cell = group[1].text;
        char sign = cell.back();
        if (sign == '+' || sign == '-') {
            rn.hasSign = true;
            n.orientation = sign == '+' ? Orientation::Forward : Orientation::Backward;
            cell.remove_suffix(1);
        }
        ok = label(group[0], "node label", n.label, false) &&
             parseIdToken(Token{cell, group[1].offset}, "node cell id", n.cell, is) &&
             label(group[2], "previous", n.previous, false) && label(group[3], "next", n.next, false) &&
             label(group[4], "before", n.before, true) && label(group[5], "after", n.after, true);
        out.push_back(rn);
    });
    if (!ok) return false;
    if (k != 0)
        is.add(Code::VecIgnoredText, group[0].offset,
               std::to_string(k) + " token(s) after the last whole node are ignored, as VPaint does");
    return true;
}

bool parseIdList(std::string_view s, const Limits& limits, std::vector<Id>& out, Issues& is) {
    out.clear();
    bool ok = true;
    forEachToken(s, 0, isWhite, [&](const Token& t) {
        if (!ok) return;
        if (out.size() >= limits.maxListLength) {
            ok = is.fail(Code::LimitCycleLength, t.offset,
                         "the list has more ids than the limit of " + std::to_string(limits.maxListLength));
            return;
        }
        Id v = 0;
        ok = parseIdToken(t, "face id", v, is);
        out.push_back(v);
    });
    return ok;
}

std::vector<StyleEntry> parseStyle(std::string_view s) {
    std::vector<StyleEntry> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= s.size(); ++i) {
        if (i < s.size() && s[i] != ';') continue;
        std::string_view entry = s.substr(start, i - start);
        std::size_t colon = entry.find(':');
        std::size_t kb = start;
        if (colon != std::string_view::npos) {
            std::size_t vb = start + colon + 1;
            std::string_view key = trim(entry.substr(0, colon), kb);
            std::string_view value = trim(entry.substr(colon + 1), vb);
            if (!key.empty() || !value.empty()) out.push_back(StyleEntry{key, value, vb});
        } else {
            std::string_view key = trim(entry, kb);
            if (!key.empty()) out.push_back(StyleEntry{key, {}, kb});
        }
        start = i + 1;
    }
    return out;
}

}  // namespace vac::vec
