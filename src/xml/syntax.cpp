// SPDX-License-Identifier: MIT
#include "xml/syntax.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "util/number.hpp"

#if defined(__GNUC__)
#define VAC_COLD __attribute__((noinline, cold))
#else
#define VAC_COLD
#endif

namespace vac::xml {

using detail::isSpace;
using detail::NumberStatus;
using detail::skipSpace;

namespace {

// Occurrences of byte b in s, eight bytes at a time (a byte-wise loop was a tenth of the
// reader's time on curve-heavy files).
std::size_t countByte(std::string_view s, char b) {
    constexpr std::uint64_t ones = 0x0101010101010101ull, low7 = 0x7F7F7F7F7F7F7F7Full;
    const std::uint64_t pattern = ones * static_cast<unsigned char>(b);
    std::size_t n = 0, i = 0;
    for (; i + 8 <= s.size(); i += 8) {
        std::uint64_t w;
        std::memcpy(&w, s.data() + i, 8);
        std::uint64_t x = w ^ pattern;              // zero bytes where w has b
        std::uint64_t t = ((x & low7) + low7) | x;  // high bit set where the byte is non-zero
        n += static_cast<std::size_t>((((~t & (ones << 7)) >> 7) * ones) >> 56);  // sum of the flags
    }
    for (; i < s.size(); ++i) n += s[i] == b;
    return n;
}

// The bytes that would continue a number's token: ASCII letters and digits, '.', '_', '+', '-'
// (a table: this is asked after every number).
struct TokenBytes {
    bool of[256] = {};
    constexpr TokenBytes() {
        for (int c = '0'; c <= '9'; ++c) of[c] = true;
        for (int c = 'a'; c <= 'z'; ++c) of[c] = true;
        for (int c = 'A'; c <= 'Z'; ++c) of[c] = true;
        for (int c : {'.', '_', '+', '-'}) of[c] = true;
    }
};
constexpr TokenBytes kContinuesToken;

// A cursor over one attribute value that knows how to report errors at its position.
struct Cursor {
    const char* begin;
    const char* p;
    const char* end;
    SyntaxError& err;

    Cursor(std::string_view s, SyntaxError& e) : begin(s.data()), p(s.data()), end(s.data() + s.size()), err(e) {}
    bool atEnd() const { return p >= end; }
    void space() { skipSpace(p, end); }
    bool fail(Code code, std::string message, const char* at = nullptr) {
        err.code = code;
        err.offset = static_cast<std::size_t>((at ? at : p) - begin);
        err.message = std::move(message);
        return false;
    }
    // Success paths are small enough to inline; the failure paths that build messages are not.
    bool expect(char c, const char* what) {
        if (p < end && *p == c) {
            ++p;
            return true;
        }
        return expectFailed(c, what);
    }
    VAC_COLD bool expectFailed(char c, const char* what) {
        return fail(Code::BadValue, std::string("expected '") + c + "' " + what + describe());
    }
    std::string describe() const {
        if (p >= end) return " but the value ends";
        std::string s = " but found '";
        s += *p;
        return s + "'";
    }
    bool number(double& v, const char* what) {
        const char* at = p;
        NumberStatus st = detail::scanNumber(p, end, v);
        // A number ends at a separator: "0x10" or "1e5x" is one token outside the grammar,
        // BAD_NUMBER, not a number followed by a syntax error (spec 9.7, rule 2).
        if (st == NumberStatus::Ok && p < end && continuesToken(*p)) st = NumberStatus::Bad;
        if (st == NumberStatus::Ok) return true;
        return numberFailed(st, what, at);
    }
    static bool continuesToken(char c) { return kContinuesToken.of[static_cast<unsigned char>(c)]; }
    VAC_COLD bool numberFailed(NumberStatus st, const char* what, const char* at) {
        if (st == NumberStatus::NonFinite)
            return fail(Code::NonFiniteNumber, std::string(what) + " is not a finite double", at);
        return fail(Code::BadNumber, std::string("expected a number for ") + what + describe(), at);
    }
    bool id(Id& v, const char* what) {
        const char* at = p;
        std::uint64_t x = 0;
        if (p < end && *p >= '0' && *p <= '9' && detail::scanUnsigned(p, end, kMaxId, x)) {
            v = static_cast<Id>(x);
            return true;
        }
        return idFailed(what, at);
    }
    VAC_COLD bool idFailed(const char* what, const char* at) {
        if (at < end && *at >= '0' && *at <= '9')
            return fail(Code::BadId, std::string(what) + " is larger than 2147483647", at);
        return fail(Code::BadId, std::string("expected ") + what + describe(), at);
    }
    // After an item, a separator (whitespace) or the end must follow.
    bool separatorOrEnd(char close = '\0') {
        if (p >= end || isSpace(*p) || (close && *p == close)) return true;
        return separatorFailed();
    }
    VAC_COLD bool separatorFailed() { return fail(Code::BadValue, "expected whitespace between items" + describe()); }
    bool onlySpaceLeft() {
        space();
        if (p < end) return fail(Code::BadValue, "unexpected text after the value" + describe());
        return true;
    }
};

bool limit(Cursor& c, std::uint64_t n, std::uint64_t max, Code code, const char* what) {
    if (n < max) return true;
    return c.fail(code, std::string("more ") + what + " than the limit of " + std::to_string(max));
}

// halfedge := id ("+" | "-")
bool halfedgeOrVertex(Cursor& c, bool& isHalfedge, Halfedge& h, Id& vertex) {
    Id id = 0;
    if (!c.id(id, "a cell id")) return false;
    if (c.p < c.end && (*c.p == '+' || *c.p == '-')) {
        isHalfedge = true;
        h.edge = id;
        h.forward = *c.p == '+';
        ++c.p;
    } else {
        isHalfedge = false;
        vertex = id;
    }
    return true;
}

// body := vertex-id | halfedge (ws halfedge)*   (up to `close`, or to the end when '\0')
bool chainBody(Cursor& c, std::vector<Halfedge>& hs, Id& vertex, char close, const Limits& limits, const char* what) {
    hs.clear();
    c.space();
    bool first = true;
    bool single = false;
    while (!c.atEnd() && *c.p != close) {
        const char* at = c.p;
        bool isH = false;
        Halfedge h;
        Id v = 0;
        if (!halfedgeOrVertex(c, isH, h, v)) return false;
        if (!isH) {
            if (!first)
                return c.fail(
                    Code::BadValue,
                    std::string("a ") + what + " is a single vertex id or a list of signed halfedges (id+ or id-)", at);
            single = true;
            vertex = v;
        } else {
            if (single)
                return c.fail(
                    Code::BadValue,
                    std::string("a ") + what + " is a single vertex id or a list of signed halfedges (id+ or id-)", at);
            if (!limit(c, hs.size(), limits.maxListLength, Code::LimitCycleLength, "halfedges")) return false;
            hs.push_back(h);
        }
        first = false;
        if (!c.separatorOrEnd(close)) return false;
        c.space();
    }
    if (first) return c.fail(Code::BadValue, std::string("empty ") + what);
    return true;
}

bool cycleAt(Cursor& c, Cycle& cy, const Limits& limits) {
    if (!c.expect('[', "to open a cycle")) return false;
    if (!chainBody(c, cy.halfedges, cy.vertex, ']', limits, "cycle")) return false;
    if (!c.expect(']', "to close the cycle")) return false;
    cy.s0 = 0.0;
    if (c.p < c.end && *c.p == '@') {
        ++c.p;
        if (!c.number(cy.s0, "the starting point s0")) return false;
    }
    return true;
}

}  // namespace

bool parseNumber(std::string_view s, double& out, SyntaxError& err) {
    Cursor c(s, err);
    c.space();
    if (!c.number(out, "the value")) return false;
    return c.onlySpaceLeft();
}

bool parseId(std::string_view s, Id& out, SyntaxError& err) {
    Cursor c(s, err);
    c.space();
    if (!c.id(out, "an id")) return false;
    return c.onlySpaceLeft();
}

bool parseVec2(std::string_view s, Vec2& out, SyntaxError& err) {
    Cursor c(s, err);
    c.space();
    if (!c.number(out.x, "x")) return false;
    if (c.atEnd() || !isSpace(*c.p)) return c.fail(Code::BadValue, "expected two numbers 'x y'" + c.describe());
    c.space();
    if (!c.number(out.y, "y")) return false;
    return c.onlySpaceLeft();
}

bool parseColor(std::string_view s, Color& out, SyntaxError& err) {
    Cursor c(s, err);
    c.space();
    if (s.size() - static_cast<std::size_t>(c.p - c.begin) < 5 || std::string_view(c.p, 5) != "rgba(")
        return c.fail(Code::BadValue, "a colour is written rgba(R,G,B,A)");
    c.p += 5;
    double v[4];
    const char* names[4] = {"red", "green", "blue", "alpha"};
    const char* at[4];
    for (int i = 0; i < 4; ++i) {
        at[i] = c.p;
        if (!c.number(v[i], names[i])) return false;
        if (i < 3 && !c.expect(',', "between colour channels")) return false;
    }
    if (!c.expect(')', "to close rgba(")) return false;
    if (!c.onlySpaceLeft()) return false;
    for (int i = 0; i < 3; ++i)
        if (!(v[i] >= 0.0 && v[i] <= 255.0))
            return c.fail(Code::ColorOutOfRange, std::string(names[i]) + " channel must be in [0, 255]", at[i]);
    if (!(v[3] >= 0.0 && v[3] <= 1.0)) return c.fail(Code::ColorOutOfRange, "alpha must be in [0, 1]", at[3]);
    out = Color{v[0], v[1], v[2], v[3]};
    return true;
}

bool parseBool(std::string_view s, bool& out, SyntaxError& err) {
    if (s == "true") {
        out = true;
        return true;
    }
    if (s == "false") {
        out = false;
        return true;
    }
    err.code = Code::BadValue;
    err.offset = 0;
    err.message = "expected 'true' or 'false'";
    return false;
}

bool parseVersion(std::string_view s, std::uint32_t& major, std::uint32_t& minor) {
    const char* p = s.data();
    const char* end = p + s.size();
    std::uint64_t a = 0, b = 0;
    if (!detail::scanUnsigned(p, end, kMaxVersionPart, a)) return false;
    if (p >= end || *p != '.') return false;
    ++p;
    if (!detail::scanUnsigned(p, end, kMaxVersionPart, b)) return false;
    if (p != end) return false;
    major = static_cast<std::uint32_t>(a);
    minor = static_cast<std::uint32_t>(b);
    return true;
}

bool parseCurve(std::string_view s, std::vector<Sample>& out, const Limits& limits, SyntaxError& err) {
    Cursor c(s, err);
    // Size the array once: every sample has exactly two commas.
    std::size_t expected = countByte(s, ',') / 2;
    if (expected > limits.maxSamplesPerCurve)
        return c.fail(Code::LimitSamples,
                      "the curve has more samples than the limit of " + std::to_string(limits.maxSamplesPerCurve));
    out.clear();
    out.reserve(expected);
    c.space();
    while (!c.atEnd()) {
        Sample smp;
        if (!c.number(smp.x, "x")) return false;
        if (!c.expect(',', "after x (a sample is x,y,width)")) return false;
        if (!c.number(smp.y, "y")) return false;
        if (!c.expect(',', "after y (a sample is x,y,width)")) return false;
        if (!c.number(smp.width, "width")) return false;
        out.push_back(smp);
        if (!c.separatorOrEnd()) return false;
        c.space();
    }
    // An empty curve is an invariant the validator reports (EMPTY_CURVE), not syntax: every
    // document stays writable (spec 7.8.2).
    return true;
}

bool parseIdList(std::string_view s, std::vector<Id>& out, const Limits& limits, SyntaxError& err) {
    Cursor c(s, err);
    out.clear();
    c.space();
    while (!c.atEnd()) {
        Id id = 0;
        if (!c.id(id, "a cell id")) return false;
        if (!limit(c, out.size(), limits.maxListLength, Code::LimitCycleLength, "ids")) return false;
        out.push_back(id);
        if (!c.separatorOrEnd()) return false;
        c.space();
    }
    return true;
}

bool parsePath(std::string_view s, Path& out, const Limits& limits, SyntaxError& err) {
    Cursor c(s, err);
    if (!chainBody(c, out.halfedges, out.vertex, '\0', limits, "path")) return false;
    return c.onlySpaceLeft();
}

bool parseCycle(std::string_view s, Cycle& out, const Limits& limits, SyntaxError& err) {
    Cursor c(s, err);
    c.space();
    if (!cycleAt(c, out, limits)) return false;
    return c.onlySpaceLeft();
}

bool parseCycleList(std::string_view s, std::vector<Cycle>& out, const Limits& limits, SyntaxError& err) {
    Cursor c(s, err);
    out.clear();
    c.space();
    while (!c.atEnd()) {
        if (!limit(c, out.size(), limits.maxListLength, Code::LimitCycleLength, "cycles")) return false;
        out.emplace_back();
        if (!cycleAt(c, out.back(), limits)) return false;
        if (!c.separatorOrEnd()) return false;
        c.space();
    }
    return true;
}

bool parseAnimatedVertex(std::string_view s, AnimatedVertex& out, const Limits& limits, SyntaxError& err) {
    // Emptiness is an invariant the validator reports (EMPTY_ANIMATED_VERTEX), not syntax.
    return parseIdList(s, out.vertices, limits, err);
}

namespace {

bool label(Cursor& c, NodeLabel& v, bool nullable) {
    if (nullable && c.p < c.end && *c.p == '_') {
        ++c.p;
        v = kNullLabel;
        return true;
    }
    const char* at = c.p;
    std::uint64_t x = 0;
    if (c.p < c.end && *c.p >= '0' && *c.p <= '9') {
        if (!detail::scanUnsigned(c.p, c.end, kMaxId, x))
            return c.fail(Code::BadId, "a node label is larger than 2147483647", at);
        v = static_cast<NodeLabel>(x);
        return true;
    }
    return c.fail(Code::BadId,
                  std::string(nullable ? "expected a node label or '_'" : "expected a node label") + c.describe(), at);
}

// node := label ":(" id [sign] "," label "," label "," label|"_" "," label|"_" ")"
bool node(Cursor& c, AnimatedCycleNode& n) {
    if (!label(c, n.label, false)) return false;
    if (!c.expect(':', "after the node label")) return false;
    if (!c.expect('(', "to open the node")) return false;
    if (!c.id(n.cell, "the node's cell id")) return false;
    n.orientation = Orientation::None;
    if (c.p < c.end && (*c.p == '+' || *c.p == '-')) {
        n.orientation = *c.p == '+' ? Orientation::Forward : Orientation::Backward;
        ++c.p;
    }
    if (!c.expect(',', "after the node's cell")) return false;
    // A null previous/next is syntax the validator rejects, so that writing stays total.
    if (!label(c, n.previous, true)) return false;
    if (!c.expect(',', "after the previous label")) return false;
    if (!label(c, n.next, true)) return false;
    if (!c.expect(',', "after the next label")) return false;
    if (!label(c, n.before, true)) return false;
    if (!c.expect(',', "after the before label")) return false;
    if (!label(c, n.after, true)) return false;
    return c.expect(')', "to close the node");
}

}  // namespace

bool parseAnimatedCycleList(std::string_view s, std::vector<AnimatedCycle>& out, const Limits& limits,
                            SyntaxError& err) {
    Cursor c(s, err);
    out.clear();
    c.space();
    while (!c.atEnd()) {
        if (!limit(c, out.size(), limits.maxListLength, Code::LimitCycleLength, "animated cycles")) return false;
        out.emplace_back();
        auto& nodes = out.back().nodes;
        if (!c.expect('[', "to open an animated cycle")) return false;
        c.space();
        while (!c.atEnd() && *c.p != ']') {
            if (!limit(c, nodes.size(), limits.maxNodesPerCycle, Code::LimitNodes, "nodes")) return false;
            nodes.emplace_back();
            if (!node(c, nodes.back())) return false;
            if (!c.separatorOrEnd(']')) return false;
            c.space();
        }
        if (!c.expect(']', "to close the animated cycle")) return false;
        if (!c.separatorOrEnd()) return false;
        c.space();
    }
    return true;
}

// --- writers -------------------------------------------------------------------------

using detail::appendNumber;
using detail::appendUnsigned;

void writeColor(std::string& out, const Color& c) {
    out += "rgba(";
    appendNumber(out, c.r);
    out += ',';
    appendNumber(out, c.g);
    out += ',';
    appendNumber(out, c.b);
    out += ',';
    appendNumber(out, c.a);
    out += ')';
}

void writeCurve(std::string& out, const std::vector<Sample>& curve) {
    bool first = true;
    for (const Sample& s : curve) {
        if (!first) out += ' ';
        first = false;
        appendNumber(out, s.x);
        out += ',';
        appendNumber(out, s.y);
        out += ',';
        appendNumber(out, s.width);
    }
}

static void writeChain(std::string& out, const std::vector<Halfedge>& hs, Id vertex) {
    if (hs.empty()) {
        appendUnsigned(out, vertex);
        return;
    }
    bool first = true;
    for (const Halfedge& h : hs) {
        if (!first) out += ' ';
        first = false;
        appendUnsigned(out, h.edge);
        out += h.forward ? '+' : '-';
    }
}

void writePath(std::string& out, const Path& p) { writeChain(out, p.halfedges, p.vertex); }

void writeCycle(std::string& out, const Cycle& c) {
    out += '[';
    writeChain(out, c.halfedges, c.vertex);
    out += ']';
    if (!sameBits(c.s0, 0.0)) {
        out += '@';
        appendNumber(out, c.s0);
    }
}

void writeCycleList(std::string& out, const std::vector<Cycle>& cycles) {
    bool first = true;
    for (const Cycle& c : cycles) {
        if (!first) out += ' ';
        first = false;
        writeCycle(out, c);
    }
}

void writeIdList(std::string& out, const std::vector<Id>& ids) {
    bool first = true;
    for (Id id : ids) {
        if (!first) out += ' ';
        first = false;
        appendUnsigned(out, id);
    }
}

static void writeLabel(std::string& out, NodeLabel l) {
    if (l == kNullLabel) out += '_';
    else appendUnsigned(out, l);
}

void writeAnimatedCycleList(std::string& out, const std::vector<AnimatedCycle>& cycles) {
    bool firstCycle = true;
    for (const AnimatedCycle& c : cycles) {
        if (!firstCycle) out += ' ';
        firstCycle = false;
        out += '[';
        bool first = true;
        for (const AnimatedCycleNode& n : c.nodes) {
            if (!first) out += ' ';
            first = false;
            writeLabel(out, n.label);
            out += ":(";
            appendUnsigned(out, n.cell);
            if (n.orientation == Orientation::Forward) out += '+';
            if (n.orientation == Orientation::Backward) out += '-';
            out += ',';
            writeLabel(out, n.previous);
            out += ',';
            writeLabel(out, n.next);
            out += ',';
            writeLabel(out, n.before);
            out += ',';
            writeLabel(out, n.after);
            out += ')';
        }
        out += ']';
    }
}

}  // namespace vac::xml
