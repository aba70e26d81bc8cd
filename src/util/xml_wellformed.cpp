// SPDX-License-Identifier: MIT
// One pass over the bytes of an XML document (.vac, or .vec for the importer) checking the
// productions and well-formedness constraints of XML 1.0 (Fifth Edition) that apply to a
// document without a document type declaration (spec 7.1). The pass is iterative (no recursion on nesting) and
// linear: each byte is looked at a bounded number of times, attribute names of one element
// are compared pairwise only while they are few and sorted otherwise.
#include "util/xml_wellformed.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include "util/utf8.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vac::xml {

namespace {

using uchar = unsigned char;

// Byte classes of the ASCII fast paths.
enum : std::uint8_t {
    kAttrPlain = 1,  // needs no attention inside an attribute value
    kTextPlain = 2,  // needs no attention in character data
    kNameStart = 4,  // ASCII NameStartChar
    kName = 8,       // ASCII NameChar
    kSpace = 16,     // S
};

struct ByteClasses {
    std::uint8_t c[256] = {};
    constexpr ByteClasses() {
        for (int b = 0x20; b < 0x80; ++b) c[b] = kAttrPlain | kTextPlain;
        for (int b : {'\t', '\n', '\r'}) c[b] = kAttrPlain | kTextPlain | kSpace;
        c[0x20] |= kSpace;  // ' '
        for (int b : {'"', '\'', '<', '&'}) c[b] &= ~kAttrPlain;
        for (int b : {'<', '&', ']'}) c[b] &= ~kTextPlain;
        for (int b = 'A'; b <= 'Z'; ++b) c[b] |= kNameStart | kName;
        for (int b = 'a'; b <= 'z'; ++b) c[b] |= kNameStart | kName;
        for (int b : {'_', ':'}) c[b] |= kNameStart | kName;
        for (int b = '0'; b <= '9'; ++b) c[b] |= kName;
        for (int b : {'-', '.'}) c[b] |= kName;
    }
};
constexpr ByteClasses kClass;

bool isChar(std::uint32_t c) {
    if (c < 0x20) return c == 0x9 || c == 0xA || c == 0xD;
    return c <= 0xD7FF || (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

bool isNameStartChar(std::uint32_t c) {
    if (c < 0x80) return kClass.c[c] & kNameStart;
    return (c >= 0xC0 && c <= 0xD6) || (c >= 0xD8 && c <= 0xF6) || (c >= 0xF8 && c <= 0x2FF) ||
           (c >= 0x370 && c <= 0x37D) || (c >= 0x37F && c <= 0x1FFF) || (c >= 0x200C && c <= 0x200D) ||
           (c >= 0x2070 && c <= 0x218F) || (c >= 0x2C00 && c <= 0x2FEF) || (c >= 0x3001 && c <= 0xD7FF) ||
           (c >= 0xF900 && c <= 0xFDCF) || (c >= 0xFDF0 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0xEFFFF);
}

bool isNameChar(std::uint32_t c) {
    if (c < 0x80) return kClass.c[c] & kName;
    return isNameStartChar(c) || c == 0xB7 || (c >= 0x300 && c <= 0x36F) || (c >= 0x203F && c <= 0x2040);
}

std::string hexCode(std::uint32_t c) {
    static const char digits[] = "0123456789ABCDEF";
    std::string s;
    for (int shift = 20; shift >= 0; shift -= 4)
        if ((c >> shift) || shift < 16) s += digits[(c >> shift) & 0xF];
    return "U+" + s;
}

// Input bytes as reports quote bytes that are not UTF-8 (spec 9.6): \xNN each.
std::string hexBytes(const uchar* p, int n) {
    static const char digits[] = "0123456789ABCDEF";
    std::string s;
    for (int i = 0; i < n; ++i) s += std::string("\\x") + digits[p[i] >> 4] + digits[p[i] & 0xF];
    return s;
}
std::string hexByte(uchar b) { return hexBytes(&b, 1); }

// A name for messages: at most about 40 bytes of it, cut between characters (names are
// checked UTF-8 before they are quoted, so the message stays UTF-8).
std::string quoted(const uchar* p, std::size_t n) {
    if (n <= 40) return std::string(reinterpret_cast<const char*>(p), n);
    std::size_t cut = 40;
    while (cut > 0 && (p[cut] & 0xC0) == 0x80) --cut;
    return std::string(reinterpret_cast<const char*>(p), cut) + "...";
}

class Scanner {
public:
    Scanner(const char* data, std::size_t size, WellFormedError& err, const WellFormedNames& names,
            OutlineObserver* outline = nullptr)
        : b_(reinterpret_cast<const uchar*>(data)),
          p_(b_),
          e_(b_ + size),
          err_(err),
          names_(names),
          outline_(outline) {}

    bool document();
    bool element();

private:
    struct Open {
        std::size_t offset;  // of '<'
        const uchar* name;
        std::size_t len;
    };

    const uchar* b_;
    const uchar* p_;
    const uchar* e_;
    WellFormedError& err_;
    const WellFormedNames& names_;
    OutlineObserver* outline_;
    static constexpr std::size_t kOutlineDepth = 2;  // the deepest items told to outline_
    std::vector<Open> open_;
    struct Attribute {
        const uchar* name;
        std::size_t len;
        std::string_view view() const { return {reinterpret_cast<const char*>(name), len}; }
    };
    std::vector<Attribute> attrs_;  // of the start tag being read

    std::size_t off(const uchar* p) const { return static_cast<std::size_t>(p - b_); }
    std::string mustBeUtf8() const {
        return std::string("a ") + names_.kind + " XML file must be UTF-8 (" + names_.clause + ")";
    }
    bool fail(const uchar* at, std::string msg, Code code = Code::XmlSyntax) {
        err_.code = code;
        err_.offset = off(at);
        err_.message = code == Code::XmlSyntax ? "not well-formed XML: " + msg : std::move(msg);
        return false;
    }
    // The input ended inside `where`.
    bool ended(const std::string& where) {
        std::string msg = "the input ends too early, inside " + where;
        if (!open_.empty()) {
            const Open& o = open_.back();
            msg += "; <" + quoted(o.name, o.len) + "> is still open";
            err_.openOffset = o.offset;
        }
        return fail(e_, msg);
    }

    // 1 when the input at p_ starts with `lit`, -1 when the input ends before it could, else 0.
    template <std::size_t N>
    int match(const char (&lit)[N]) const {
        std::size_t n = N - 1;
        std::size_t have = static_cast<std::size_t>(e_ - p_);
        if (have >= n) return std::memcmp(p_, lit, n) == 0 ? 1 : 0;
        return have == 0 || std::memcmp(p_, lit, have) == 0 ? -1 : 0;
    }

    bool skipSpace() {
        const uchar* s = p_;
        while (p_ < e_ && (kClass.c[*p_] & kSpace)) ++p_;
        return p_ != s;
    }

    // One UTF-8 sequence at p_ (*p_ >= 0x80): its code point and length, or an error.
    bool decode(std::uint32_t& cp, int& len) {
        const uchar* p = p_;
        uchar c = *p;
        if (c < 0x80) {
            cp = c;
            len = 1;
            return true;
        }
        std::uint32_t min = 0;
        if (c >= 0xC2 && c <= 0xDF) len = 2, cp = c & 0x1F, min = 0x80;
        else if (c >= 0xE0 && c <= 0xEF) len = 3, cp = c & 0x0F, min = 0x800;
        else if (c >= 0xF0 && c <= 0xF4) len = 4, cp = c & 0x07, min = 0x10000;
        else if (c >= 0x80 && c <= 0xBF)
            return fail(p, "malformed UTF-8: byte " + hexByte(c) + " continues no sequence");
        else if (c == 0xC0 || c == 0xC1)
            return fail(p, "malformed UTF-8: byte " + hexByte(c) + " begins an overlong sequence");
        else return fail(p, "malformed UTF-8: byte " + hexByte(c) + " never occurs in UTF-8");
        for (int i = 1; i < len; ++i) {
            if (p + i == e_) return ended("a UTF-8 sequence");
            if ((p[i] & 0xC0) != 0x80)
                return fail(p, "malformed UTF-8: the sequence starting with " + hexByte(c) + " is cut short");
            cp = (cp << 6) | (p[i] & 0x3F);
        }
        if (cp < min)
            return fail(p, "malformed UTF-8: " + hexBytes(p, len) + " is an overlong encoding of " + hexCode(cp));
        if (cp >= 0xD800 && cp <= 0xDFFF)
            return fail(p, "malformed UTF-8: " + hexBytes(p, len) + " encodes the surrogate " + hexCode(cp));
        if (cp > 0x10FFFF)
            return fail(p, "malformed UTF-8: " + hexBytes(p, len) + " encodes " + hexCode(cp) + ", beyond U+10FFFF");
        return true;
    }

    // One character at p_ that the fast paths stopped at: checked to be an XML Char.
    bool character() {
        std::uint32_t cp;
        int len;
        if (!decode(cp, len)) return false;
        if (!isChar(cp)) {
            if (cp == 0) return fail(p_, "a NUL byte (XML text cannot hold U+0000)");
            return fail(p_, "character " + hexCode(cp) + " is not allowed in XML");
        }
        p_ += len;
        return true;
    }

    // A Name at p_; `what` names it in messages. Inline for the ASCII names of nearly every
    // document; anything else is read by nameSlow.
    bool name(const char* what) {
        if (p_ < e_ && (kClass.c[*p_] & kNameStart)) {
            const uchar* q = p_ + 1;
            while (q < e_ && (kClass.c[*q] & kName)) ++q;
            if (q == e_ || *q < 0x80) {
                p_ = q;
                return true;
            }
        }
        return nameSlow(what);
    }
#if defined(__GNUC__)
    __attribute__((noinline))
#endif
    bool
    nameSlow(const char* what) {
        if (p_ == e_) return ended(what);
        std::uint32_t cp;
        int len;
        if (*p_ < 0x80) {
            if (!(kClass.c[*p_] & kNameStart))
                return fail(p_, std::string(what) + " does not start with a name character");
            ++p_;
        } else {
            if (!decode(cp, len)) return false;
            if (!isNameStartChar(cp)) return fail(p_, std::string(what) + ": " + hexCode(cp) + " cannot start a name");
            p_ += len;
        }
        for (;;) {
            while (p_ < e_ && (kClass.c[*p_] & kName)) ++p_;
            if (p_ == e_ || *p_ < 0x80) return true;
            if (!decode(cp, len)) return false;
            if (!isNameChar(cp)) return true;
            p_ += len;
        }
    }

    bool reference();
    bool attributeValue();
    bool startTag();
    bool endTag();
    bool comment();
    bool pi();
    bool cdata();
    bool xmlDeclaration();
    bool content();
    void otherMarkupEnded() {
        if (outline_ && open_.size() <= kOutlineDepth) outline_->otherMarkup(open_.size(), off(p_));
    }
    bool misc(bool beforeRoot);
    bool uniqueAttributes();
};

// '&' at p_: one of the five predefined entities or a character reference to a Char.
bool Scanner::reference() {
    const uchar* amp = p_++;
    if (p_ < e_ && *p_ == '#') {
        ++p_;
        bool hex = p_ < e_ && *p_ == 'x';
        if (hex) ++p_;
        std::uint32_t v = 0;
        const uchar* digits = p_;
        for (; p_ < e_; ++p_) {
            uchar c = *p_;
            std::uint32_t d;
            if (c >= '0' && c <= '9') d = c - '0';
            else if (hex && c >= 'a' && c <= 'f') d = c - 'a' + 10;
            else if (hex && c >= 'A' && c <= 'F') d = c - 'A' + 10;
            else break;
            v = v * (hex ? 16 : 10) + d;
            if (v > 0x10FFFF) v = 0x110000;  // saturates: too large however many digits follow
        }
        if (p_ == e_) return ended("a character reference");
        if (p_ == digits || *p_ != ';')
            return fail(amp, hex ? "a character reference is &#x, hexadecimal digits and ';'"
                                 : "a character reference is &#, decimal digits and ';'");
        ++p_;
        if (!isChar(v))
            return fail(amp, "the character reference " + quoted(amp, off(p_) - off(amp)) + " names " +
                                 (v > 0x10FFFF ? std::string("no Unicode character") : hexCode(v)) +
                                 ", which XML does not allow");
        return true;
    }
    const uchar* start = p_;
    if (p_ < e_ && *p_ < 0x80 && !(kClass.c[*p_] & kNameStart))
        return fail(amp, "'&' must begin a reference such as &amp; (write &amp; for a literal '&')");
    if (!name("an entity reference")) return false;
    std::string_view n(reinterpret_cast<const char*>(start), off(p_) - off(start));
    if (p_ == e_) return ended("an entity reference");
    if (*p_ != ';') return fail(amp, "'&' must begin a reference such as &amp; (write &amp; for a literal '&')");
    ++p_;
    if (n == "lt" || n == "gt" || n == "amp" || n == "apos" || n == "quot") return true;
    return fail(amp, "undeclared entity '&" + quoted(start, n.size()) + ";': a " + names_.kind +
                         " document has no document type declaration, so only &lt; &gt; "
                         "&amp; &apos; &quot; and character references exist");
}

bool Scanner::attributeValue() {
    const uchar q = *p_++;
    for (;;) {
#if defined(__SSE2__)
        // 16 bytes at a time while none needs attention (the bulk of a .vac file is here).
        const __m128i quote = _mm_set1_epi8('"'), apos = _mm_set1_epi8('\''), lt = _mm_set1_epi8('<'),
                      amp = _mm_set1_epi8('&'), space = _mm_set1_epi8(' ');
        while (e_ - p_ >= 16) {
            __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p_));
            __m128i m = _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(v, quote), _mm_cmpeq_epi8(v, apos)),
                                     _mm_or_si128(_mm_cmpeq_epi8(v, lt), _mm_cmpeq_epi8(v, amp)));
            m = _mm_or_si128(m, _mm_cmplt_epi8(v, space));  // signed: controls and bytes >= 0x80
            if (int bits = _mm_movemask_epi8(m)) {
                p_ += __builtin_ctz(static_cast<unsigned>(bits));
                break;
            }
            p_ += 16;
        }
#endif
        while (p_ < e_ && (kClass.c[*p_] & kAttrPlain)) ++p_;
        if (p_ == e_) return ended("an attribute value");
        uchar c = *p_;
        if (c == q) {
            ++p_;
            return true;
        }
        if (c == '"' || c == '\'') {
            ++p_;
        } else if (c == '<') {
            return fail(p_, "'<' is not allowed in an attribute value (write &lt;)");
        } else if (c == '&') {
            if (!reference()) return false;
        } else if (!character()) {
            return false;
        }
    }
}

// Unique Att Spec: no name twice in one start tag.
bool Scanner::uniqueAttributes() {
    if (attrs_.size() < 2) return true;
    // Equal names have equal signatures (length, first and last byte): when no two
    // signatures of this tag meet in a 64-bit set, no name repeats, and none is compared.
    std::uint64_t seen = 0;
    bool meet = false;
    for (const Attribute& a : attrs_) {
        unsigned h = (static_cast<unsigned>(a.len) * 7u + a.name[0] * 3u + a.name[a.len - 1]) & 63u;
        std::uint64_t bit = std::uint64_t(1) << h;
        meet |= (seen & bit) != 0;
        seen |= bit;
    }
    if (!meet) return true;
    if (attrs_.size() <= 16) {
        for (std::size_t i = 1; i < attrs_.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (attrs_[i].len == attrs_[j].len && std::memcmp(attrs_[i].name, attrs_[j].name, attrs_[i].len) == 0)
                    return fail(attrs_[i].name, "attribute '" + quoted(attrs_[i].name, attrs_[i].len) +
                                                    "' appears twice on one element");
        return true;
    }
    // By name, then by position: of equal names, the later ones follow the first.
    std::sort(attrs_.begin(), attrs_.end(), [](const Attribute& x, const Attribute& y) {
        return x.view() < y.view() || (x.view() == y.view() && x.name < y.name);
    });
    std::size_t first = 0;  // the earliest second occurrence
    for (std::size_t i = 1; i < attrs_.size(); ++i)
        if (attrs_[i].view() == attrs_[i - 1].view() && (!first || attrs_[i].name < attrs_[first].name)) first = i;
    if (!first) return true;
    return fail(attrs_[first].name,
                "attribute '" + quoted(attrs_[first].name, attrs_[first].len) + "' appears twice on one element");
}

// '<' NameStartChar at p_: the start tag, pushed on the open elements unless empty.
bool Scanner::startTag() {
    const uchar* lt = p_++;
    const uchar* n = p_;
    if (!name("an element name")) return false;
    std::size_t len = off(p_) - off(n);
    const std::size_t depth = open_.size();
    open_.push_back({off(lt), n, len});
    auto tag = [&]() { return "the start tag of <" + quoted(n, len) + ">"; };
    auto done = [&](bool empty) {
        if (!uniqueAttributes()) return false;
        if (outline_ && depth <= kOutlineDepth)
            outline_->startTag(depth, reinterpret_cast<const char*>(n), len, off(p_), empty);
        return true;
    };
    auto endedInTag = [&]() {
        open_.pop_back();  // the parent is the element still open
        return ended(tag());
    };
    attrs_.clear();
    for (;;) {
        bool space = skipSpace();
        if (p_ == e_) return endedInTag();
        if (*p_ == '>') {
            ++p_;
            return done(false);
        }
        if (*p_ == '/') {
            if (e_ - p_ < 2) return endedInTag();
            if (p_[1] != '>') return fail(p_, "'/' in a start tag must be followed by '>'");
            p_ += 2;
            open_.pop_back();
            return done(true);
        }
        if (!space) return fail(p_, "expected whitespace, '>' or '/>' in " + tag());
        const uchar* a = p_;
        if (!name("an attribute name")) return false;
        std::size_t an = off(p_) - off(a);
        attrs_.push_back({a, an});
        if (p_ < e_ && *p_ != '=') skipSpace();  // name="value" has none
        if (p_ == e_) return endedInTag();
        if (*p_ != '=') return fail(p_, "attribute '" + quoted(a, an) + "' must be followed by '='");
        ++p_;
        if (p_ < e_ && *p_ != '"' && *p_ != '\'') skipSpace();
        if (p_ == e_) return endedInTag();
        if (*p_ != '"' && *p_ != '\'') return fail(p_, "the value of attribute '" + quoted(a, an) + "' must be quoted");
        if (!attributeValue()) return false;
    }
}

// "</" at p_: must close the innermost open element.
bool Scanner::endTag() {
    const uchar* lt = p_;
    p_ += 2;
    const uchar* n = p_;
    if (!name("an end tag")) return false;
    std::size_t len = off(p_) - off(n);
    const Open& o = open_.back();
    skipSpace();
    if (p_ == e_) return ended("the end tag </" + quoted(n, len) + ">");
    if (*p_ != '>') return fail(p_, "expected '>' to end the end tag </" + quoted(n, len) + ">");
    if (len != o.len || std::memcmp(n, o.name, len) != 0) {
        err_.openOffset = o.offset;
        return fail(
            lt, "the end tag </" + quoted(n, len) + "> does not match the start tag <" + quoted(o.name, o.len) + ">");
    }
    ++p_;
    open_.pop_back();
    if (outline_ && open_.size() <= kOutlineDepth) outline_->endTag(open_.size(), off(lt), off(p_));
    return true;
}

// "<!--" at p_: no "--" inside, and the comment does not end with '-'.
bool Scanner::comment() {
    p_ += 4;
    for (;;) {
        while (p_ < e_ && *p_ != '-' && (kClass.c[*p_] & kTextPlain)) ++p_;
        if (p_ == e_) return ended("a comment");
        if (*p_ == '-') {
            if (e_ - p_ < 2) return ended("a comment");
            if (p_[1] == '-') {
                if (e_ - p_ < 3) return ended("a comment");
                if (p_[2] != '>') return fail(p_, "'--' is not allowed inside a comment");
                p_ += 3;
                return true;
            }
            ++p_;
        } else if (*p_ == '<' || *p_ == '&' || *p_ == ']') {
            ++p_;
        } else if (!character()) {
            return false;
        }
    }
}

// "<?" at p_: a processing instruction whose target is not 'xml' in any case.
bool Scanner::pi() {
    const uchar* lt = p_;
    p_ += 2;
    const uchar* t = p_;
    if (!name("a processing instruction target")) return false;
    std::size_t len = off(p_) - off(t);
    if (len == 3 && (t[0] | 0x20) == 'x' && (t[1] | 0x20) == 'm' && (t[2] | 0x20) == 'l')
        return fail(lt, std::memcmp(t, "xml", 3) == 0
                            ? "an XML declaration is allowed only at the very start of the document"
                            : "the processing instruction target '" + quoted(t, 3) + "' is reserved");
    if (match("?>") > 0) {
        p_ += 2;
        return true;
    }
    if (!skipSpace()) {
        if (p_ == e_) return ended("a processing instruction");
        return fail(p_, "the target of a processing instruction must be followed by whitespace or '?>'");
    }
    for (;;) {
        while (p_ < e_ && *p_ != '?' && (kClass.c[*p_] & kTextPlain)) ++p_;
        if (p_ == e_) return ended("a processing instruction");
        if (*p_ == '?') {
            if (e_ - p_ < 2) return ended("a processing instruction");
            p_ += p_[1] == '>' ? 2 : 1;
            if (p_[-1] == '>') return true;
        } else if (*p_ == '<' || *p_ == '&' || *p_ == ']') {
            ++p_;
        } else if (!character()) {
            return false;
        }
    }
}

// "<![CDATA[" at p_, up to "]]>".
bool Scanner::cdata() {
    p_ += 9;
    for (;;) {
        while (p_ < e_ && *p_ != ']' && (kClass.c[*p_] & kAttrPlain)) ++p_;
        if (p_ == e_) return ended("a CDATA section");
        if (*p_ == ']' && e_ - p_ >= 3 && p_[1] == ']' && p_[2] == '>') {
            p_ += 3;
            return true;
        }
        if (*p_ < 0x80 && (*p_ >= 0x20 || (kClass.c[*p_] & kSpace))) ++p_;
        else if (!character()) return false;
    }
}

// "<?xml" S at p_ (byte 0, after a byte-order mark): version, then encoding and standalone.
bool Scanner::xmlDeclaration() {
    p_ += 5;
    auto eq = [&](const char* what) {
        skipSpace();
        if (p_ == e_) return ended("the XML declaration");
        if (*p_ != '=') return fail(p_, std::string("'") + what + "' in the XML declaration must be followed by '='");
        ++p_;
        skipSpace();
        if (p_ == e_) return ended("the XML declaration");
        return true;
    };
    // A quoted value of the declaration into [vs, ve).
    const uchar* vs = nullptr;
    const uchar* ve = nullptr;
    auto value = [&](const char* what) {
        if (*p_ != '"' && *p_ != '\'')
            return fail(p_, std::string("the ") + what + " in the XML declaration must be quoted");
        uchar q = *p_++;
        vs = p_;
        while (p_ < e_ && *p_ != q && *p_ >= 0x20 && *p_ < 0x80 && *p_ != '<') ++p_;
        if (p_ == e_) return ended("the XML declaration");
        if (*p_ != q)
            return fail(p_, std::string("the ") + what + " in the XML declaration holds a character it cannot");
        ve = p_++;
        return true;
    };
    auto word = [&](const char* w) {
        std::size_t n = std::strlen(w);
        if (static_cast<std::size_t>(e_ - p_) < n || std::memcmp(p_, w, n) != 0) return false;
        p_ += n;
        return true;
    };
    skipSpace();
    if (!word("version")) {
        if (p_ == e_) return ended("the XML declaration");
        return fail(p_, "the XML declaration must begin with version=\"1.0\"");
    }
    if (!eq("version") || !value("version")) return false;
    bool digits = ve - vs > 2 && vs[0] == '1' && vs[1] == '.';
    for (const uchar* d = vs + 2; digits && d < ve; ++d) digits = *d >= '0' && *d <= '9';
    if (!digits) return fail(vs, "the XML version '" + quoted(vs, off(ve) - off(vs)) + "' is not 1.x");
    bool encoding = false, standalone = false;
    for (;;) {
        bool space = skipSpace();
        if (p_ == e_) return ended("the XML declaration");
        if (e_ - p_ >= 2 && p_[0] == '?' && p_[1] == '>') {
            p_ += 2;
            return true;
        }
        if (!space) return fail(p_, "expected whitespace or '?>' in the XML declaration");
        if (!encoding && !standalone && word("encoding")) {
            encoding = true;
            if (!eq("encoding") || !value("encoding")) return false;
            bool ok = ve > vs && ((*vs | 0x20) >= 'a' && (*vs | 0x20) <= 'z');
            for (const uchar* c = vs; ok && c < ve; ++c) ok = (kClass.c[*c] & kName) && *c != ':';
            if (!ok) return fail(vs, "'" + quoted(vs, off(ve) - off(vs)) + "' is not an encoding name");
            std::string_view enc(reinterpret_cast<const char*>(vs), off(ve) - off(vs));
            std::string lower(enc);
            for (char& ch : lower)
                if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
            if (lower != "utf-8")
                return fail(vs, "the document declares the encoding '" + std::string(enc) + "': " + mustBeUtf8(),
                            Code::XmlEncoding);
        } else if (!standalone && word("standalone")) {
            standalone = true;
            if (!eq("standalone") || !value("standalone")) return false;
            std::string_view sd(reinterpret_cast<const char*>(vs), off(ve) - off(vs));
            if (sd != "yes" && sd != "no") return fail(vs, "standalone must be 'yes' or 'no'");
        } else {
            return fail(p_,
                        "the XML declaration holds version, then optionally encoding and standalone, "
                        "in this order and once each");
        }
    }
}

// Misc*: comments, processing instructions and whitespace, before the root element (where a
// document type declaration would be) or after it. Stops at the root's '<' or at the end.
bool Scanner::misc(bool beforeRoot) {
    for (;;) {
        skipSpace();
        if (p_ == e_) return true;
        if (*p_ == '<' && e_ - p_ >= 2) {
            if (p_[1] == '?') {
                if (!pi()) return false;
                continue;
            }
            if (p_[1] == '!') {
                int c = match("<!--");
                if (c > 0) {
                    if (!comment()) return false;
                    continue;
                }
                if (c < 0) return ended("a comment");
                if (beforeRoot && match("<!DOCTYPE") != 0)
                    return fail(p_,
                                std::string("a document type declaration (<!DOCTYPE): ") + names_.kind +
                                    " documents have none; entity declarations are not read (" + names_.clause + ")",
                                Code::XmlDtd);
                return fail(p_, beforeRoot ? "'<!' before the root element begins no comment"
                                           : "'<!' after the root element begins no comment");
            }
            if (beforeRoot) return true;
            const uchar* n = p_ + 1;
            const uchar* q = n;
            while (q < e_ && (kClass.c[*q] & kName)) ++q;
            if (q > n && (kClass.c[*n] & kNameStart))
                return fail(
                    p_, "a second root element <" + quoted(n, off(q) - off(n)) + ">: a document has one root element");
            return fail(p_, "markup after the end of the root element");
        }
        if (*p_ == '<') return beforeRoot ? ended("the markup before the root element") : ended("markup");
        if (*p_ == 0) return fail(p_, "a NUL byte (XML text cannot hold U+0000)");
        return fail(p_, beforeRoot ? "text before the root element" : "text after the end of the root element");
    }
}

// The root element and everything in it (iterative over the open elements).
bool Scanner::content() {
    if (!startTag()) return false;
    while (!open_.empty()) {
        // Character data up to the next markup.
        for (;;) {
            while (p_ < e_ && (kClass.c[*p_] & kTextPlain)) ++p_;
            if (p_ == e_) return ended("the content of <" + quoted(open_.back().name, open_.back().len) + ">");
            uchar c = *p_;
            if (c == '<') break;
            if (c == '&') {
                if (!reference()) return false;
            } else if (c == ']') {
                if (e_ - p_ >= 3 && p_[1] == ']' && p_[2] == '>')
                    return fail(p_, "']]>' is not allowed in text (write ]]&gt;)");
                ++p_;
            } else if (!character()) {
                return false;
            }
        }
        if (e_ - p_ < 2) return ended("markup");
        uchar c = p_[1];
        if (c == '/') {
            if (!endTag()) return false;
        } else if (c == '?') {
            if (!pi()) return false;
            otherMarkupEnded();
        } else if (c == '!') {
            int m = match("<!--");
            if (m > 0) {
                if (!comment()) return false;
                otherMarkupEnded();
                continue;
            }
            int d = match("<![CDATA[");
            if (d > 0) {
                if (!cdata()) return false;
                otherMarkupEnded();
                continue;
            }
            if (m < 0 || d < 0) return ended("markup");
            return fail(p_, "'<!' inside an element begins no comment or CDATA section");
        } else {
            ++p_;
            bool named = p_ < e_ && (*p_ >= 0x80 || (kClass.c[*p_] & kNameStart));
            --p_;
            if (!named) return fail(p_, "'<' must begin a tag (write &lt; for a literal '<')");
            if (!startTag()) return false;
        }
    }
    return true;
}

bool Scanner::document() {
    std::size_t n = static_cast<std::size_t>(e_ - b_);
    auto starts = [&](std::initializer_list<uchar> bytes) {
        if (n < bytes.size()) return false;
        return std::equal(bytes.begin(), bytes.end(), b_);
    };
    // Byte-order marks and the first '<' of other encodings (XML 1.0, appendix F).
    const char* other = nullptr;
    if (starts({0x00, 0x00, 0xFE, 0xFF}) || starts({0x00, 0x00, 0x00, 0x3C})) other = "UTF-32 (big-endian)";
    else if (starts({0xFF, 0xFE, 0x00, 0x00}) || starts({0x3C, 0x00, 0x00, 0x00})) other = "UTF-32 (little-endian)";
    else if (starts({0xFE, 0xFF}) || starts({0x00, 0x3C, 0x00})) other = "UTF-16 (big-endian)";
    else if (starts({0xFF, 0xFE}) || starts({0x3C, 0x00, 0x3F})) other = "UTF-16 (little-endian)";
    else if (starts({0x4C, 0x6F, 0xA7, 0x94})) other = "EBCDIC";
    if (other) return fail(b_, std::string("the input is ") + other + ": " + mustBeUtf8(), Code::XmlEncoding);
    if (starts({0xEF, 0xBB, 0xBF})) p_ += 3;
    if (match("<?xml") > 0 && e_ - p_ > 5 && ((kClass.c[p_[5]] & kSpace) || p_[5] == '?'))
        if (!xmlDeclaration()) return false;
    if (!misc(true)) return false;
    if (p_ == e_) return fail(p_, "the document has no root element");
    if (!content()) return false;
    return misc(false);
}

// Exactly one element, as a kept element is written inside its parent: no declaration, byte-
// order mark, comment or whitespace around it.
bool Scanner::element() {
    if (p_ == e_ || *p_ != '<' || e_ - p_ < 2 || p_[1] == '?' || p_[1] == '!')
        return fail(p_, "a kept element must begin with the '<' of its start tag");
    if (!content()) return false;
    if (p_ != e_) return fail(p_, "a kept element must end with its end tag");
    return true;
}

}  // namespace

bool isXmlName(std::string_view s) {
    const auto* p = reinterpret_cast<const uchar*>(s.data());
    const uchar* e = p + s.size();
    for (bool first = true; p < e; first = false) {
        std::size_t n = detail::utf8SequenceLength(p, e);
        if (n == 0) return false;
        std::uint32_t c = n == 1 ? p[0] : p[0] & (0x7Fu >> n);
        for (std::size_t i = 1; i < n; ++i) c = (c << 6) | (p[i] & 0x3Fu);
        if (!(first ? isNameStartChar(c) : isNameChar(c))) return false;
        p += n;
    }
    return !s.empty();
}

bool checkWellFormedElement(const char* data, std::size_t size, WellFormedError& err) {
    err = WellFormedError{};
    return Scanner(data, size, err, kVacNames).element();
}

bool checkWellFormed(const char* data, std::size_t size, WellFormedError& err, const WellFormedNames& names,
                     OutlineObserver* outline) {
    err = WellFormedError{};
    return Scanner(data, size, err, names, outline).document();
}

}  // namespace vac::xml
