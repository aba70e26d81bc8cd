// SPDX-License-Identifier: MIT
// The value syntaxes of VPaint's .vec attributes (appendix A.2.3): VPaint's tolerant list
// tokenisers (commas and any whitespace separate curve samples, cycle and path tokens),
// its integer and colour parsing, and its single-space pairs. Every parser takes one
// attribute value and records each problem with its byte offset inside the value.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/read.hpp"
#include "vac/types.hpp"

namespace vac::vec {

struct Issue {
    Code code;
    std::size_t offset;  ///< inside the attribute value
    std::string message;
};

/// Problems found in one value. `failed` means the value could not be used at all.
struct Issues {
    std::vector<Issue> list;
    bool failed = false;
    void add(Code code, std::size_t offset, std::string message) { list.push_back({code, offset, std::move(message)}); }
    bool fail(Code code, std::size_t offset, std::string message) {
        add(code, offset, std::move(message));
        failed = true;
        return false;
    }
};

struct Token {
    std::string_view text;
    std::size_t offset = 0;  ///< inside the whole value
};

/// Splits `s` (which starts at `base` inside the value) into non-empty tokens.
template <class IsSep, class F>
void forEachToken(std::string_view s, std::size_t base, IsSep&& isSep, F&& f) {
    std::size_t i = 0, n = s.size();
    while (i < n) {
        while (i < n && isSep(s[i])) ++i;
        std::size_t j = i;
        while (j < n && !isSep(s[j])) ++j;
        if (j > i) f(Token{s.substr(i, j - i), base + i});
        i = j;
    }
}

inline bool isWhite(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
inline bool isListSep(char c) { return c == ',' || isWhite(c); }

/// VPaint's integer: optional sign, decimal digits, within 32 bits. NotInteger: a number
/// that is not an integer ("7.5"), which VPaint reads as 0.
enum class IntStatus : std::uint8_t { Ok, NotInteger, Bad };
IntStatus parseInt(std::string_view t, std::int64_t& v);
/// A double as Qt reads it in the C locale (also "+1", ".5", "5."); locale-independent.
enum class RealStatus : std::uint8_t { Ok, Bad, NonFinite };
RealStatus parseReal(std::string_view t, double& v);

/// An integer-valued attribute (frame, fps): VPaint's reading on failure is 0.
bool parseIntValue(std::string_view s, const char* what, std::int64_t& v, Issues& is);
/// An id or node label in 0..2147483647.
bool parseIdToken(const Token& t, const char* what, Id& v, Issues& is);
bool parseRealValue(std::string_view s, const char* what, double& v, Issues& is);

/// "a b" (VPaint splits on exactly one space; the 1.0 position uses one comma). Any run of
/// whitespace or one comma is accepted; another form than VPaint's is VEC_FRAGILE_SYNTAX.
bool parsePair(std::string_view s, char vpaintSeparator, bool integers, const char* what, Vec2& out, Issues& is);

/// "rgba(r,g,b,a)" with integer r, g, b in [0,255] and a in [0,1], whitespace anywhere.
bool parseColor(std::string_view s, Color& out, Issues& is);

/// "xywdense(ds x,y,w ...)" or, in 1.0, "xyw-dense: ds x,y,w ...". `ds` is the sampling step.
bool parseCurve(std::string_view s, bool format10, const Limits& limits, std::vector<Sample>& out, double& ds,
                Issues& is);

/// The content of one "[...]" cycle or path: a single vertex id, or signed halfedges.
struct KeyList {
    bool vertex = false;
    Id vertexId = 0;
    std::vector<Halfedge> halfedges;
};
/// Parses one "[...]" (the whole value must be one bracket block, whitespace around).
bool parseKeyList(std::string_view s, const Limits& limits, KeyList& out, Issues& is);
/// Finds every "[...]" block of a value (cycles of faces): offsets of content and size.
/// Text outside the blocks is VEC_IGNORED_TEXT.
struct Block {
    std::size_t begin = 0;  ///< first character after '['
    std::size_t size = 0;
};
bool findBlocks(std::string_view s, const Limits& limits, std::vector<Block>& out, Issues& is);
/// The content of a block (no brackets) as a key cycle list.
bool parseKeyListBody(std::string_view body, std::size_t base, const Limits& limits, KeyList& out, Issues& is);

/// "[iv1 iv2 ...]": inbetween vertex ids, separated by commas, whitespace or brackets.
bool parseAnimatedVertex(std::string_view s, const Limits& limits, AnimatedVertex& out, Issues& is);

/// One animated-cycle node as written; `signed_` says whether the cell carried + or -.
struct RawNode {
    AnimatedCycleNode node;
    bool hasSign = false;
    std::size_t offset = 0;
};
/// The body of one animated-cycle block: groups of six tokens
/// label, cell[+|-], previous, next, before|_, after|_.
bool parseAnimatedCycleBody(std::string_view body, std::size_t base, const Limits& limits, std::vector<RawNode>& out,
                            Issues& is);

/// "1 2 3": ids separated by whitespace (beforefaces, afterfaces).
bool parseIdList(std::string_view s, const Limits& limits, std::vector<Id>& out, Issues& is);

/// Splits a 1.0 style ("color:rgba(...);key:value") into entries.
struct StyleEntry {
    std::string_view key;
    std::string_view value;
    std::size_t offset = 0;  ///< of the value
};
std::vector<StyleEntry> parseStyle(std::string_view s);

}  // namespace vac::vec
