// SPDX-License-Identifier: MIT
// Wire bytes -> model in one pass over views of the payload (view.hpp), with the checks of
// spec 10.5. The same problems get the same
// codes as in the XML reader (BAD_ID, NON_FINITE_NUMBER, COLOR_OUT_OF_RANGE, BAD_STRING,
// UNKNOWN_ATTRIBUTE/ELEMENT, LIMIT_*); what only the binary coding can get wrong is
// BAD_FIELD. Limits are checked before the model's storage is allocated.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include <pugixml.hpp>

#include "binary/check.hpp"
#include "binary/codec.hpp"
#include "binary/decimal.hpp"
#include "binary/deltas.hpp"
#include "binary/view.hpp"
#include "util/cell_attributes.hpp"
#include "util/kept_content.hpp"
#include "util/number.hpp"

namespace vac::binary {

namespace {

namespace v = view;

using detail::KnownNames;

// A field path below the current cell or message, concatenated only when reported.
struct Field {
    std::string_view parent;
    const char* leaf = nullptr;
    Field(const char* s) : parent(s) {}
    Field(const std::string& s) : parent(s) {}
    Field(std::string_view p, const char* l) : parent(p), leaf(l) {}
    std::string str() const {
        std::string s(parent);
        if (leaf) s += (s.empty() ? "" : ".") + std::string(leaf);
        return s;
    }
};

class Decoder {
public:
    Decoder(DecodeContext& ctx, std::string_view payload)
        : c_(ctx),
          lim_(ctx.options.limits),
          payload_(reinterpret_cast<const v::Byte*>(payload.data())),
          payloadEnd_(payload_ + payload.size()) {}
    /// False when a cell is not well-formed (nothing is reported then).
    bool document();

private:
    DecodeContext& c_;
    const Limits& lim_;
    const v::Byte* payload_;
    const v::Byte* payloadEnd_;
    bool stopped_ = false;
    int layer_ = -1;
    std::optional<CellKind> kind_;  // cell kind being read, none when not in a cell
    int index_ = -1;                // its index in the layer's array
    Id cell_ = 0;
    const char* owner_ = "";  // message being read outside cells ("playback", ...)
    bool malformed_ = false;
    // Diagnostics wait until the whole payload is known to be well-formed (spec 10.5.4).
    std::vector<Diagnostic> pending_;

    template <class V>
    void check(const V& view) {
        malformed_ = malformed_ || !view.ok;
    }

    // --- diagnostics -----------------------------------------------------------------------
    std::string where(const Field& f) const {
        std::string field = f.str();
        std::string p;
        if (layer_ >= 0) {
            p = "layers[" + std::to_string(layer_) + "]";
            if (kind_) p += std::string(".") + kCellField[*kind_] + "[" + std::to_string(index_) + "]";
            else if (*owner_) p += std::string(".") + owner_;
        } else if (*owner_) {
            p = owner_;
        }
        if (!field.empty()) p += (p.empty() ? "" : ".") + field;
        // The location path syntax of spec 9.2.1: "/" before every step.
        if (!p.empty()) {
            std::replace(p.begin(), p.end(), '.', '/');
            p.insert(p.begin(), '/');
        }
        return p;
    }
    std::uint64_t offset() const {
        const SourceMap& m = c_.result.sourceMap;
        if (layer_ >= 0 && static_cast<std::size_t>(layer_) < m.layers.size()) {
            const auto& lm = m.layers[static_cast<std::size_t>(layer_)];
            if (kind_ && static_cast<std::size_t>(index_) < lm.cells[*kind_].size())
                return lm.cells[*kind_][static_cast<std::size_t>(index_)];
            if (lm.offset != kNoOffset) return lm.offset;
        }
        return c_.payloadOffset;
    }
    void report(Code code, const Field& field, const std::string& msg) {
        Diagnostic d;
        d.code = code;
        d.severity = codeInfo(code).severity;
        if (c_.newerMinor &&
            (code == Code::UnknownField || code == Code::UnknownAttribute || code == Code::UnknownElement))
            d.severity = Severity::Info;
        d.location.offset = offset();
        d.location.path = where(field);
        d.message = d.location.path.empty() ? msg : d.location.path + ": " + msg;
        d.layer = layer_;
        if (kind_) d.cells.push_back(cell_);
        if (d.severity == Severity::Fatal) {
            stopped_ = true;
            if (c_.result.status == ReadStatus::Ok) c_.result.status = ReadStatus::LimitExceeded;
        }
        pending_.push_back(std::move(d));
    }
    bool limit(std::uint64_t n, std::uint64_t max, Code code, const Field& field, const char* what) {
        if (n <= max) return true;
        report(code, field, std::to_string(n) + " " + what + ", more than the limit of " + std::to_string(max));
        return false;
    }
    void unknownFields(const v::Unknown& u, const Field& field) {
        if (u.count == 0) return;
        std::string numbers;
        for (int i = 0; i < u.count && i < 8; ++i) numbers += (i ? ", " : "") + std::to_string(u.numbers[i]);
        report(Code::UnknownField, field, "field number(s) " + numbers + " are not defined by this version (ignored)");
    }

    // --- values ------------------------------------------------------------------------------
    bool scalar(const v::Scalar& s, double& out, const Field& field) {
        if (s.hasDec) {
            double d = 0;
            if (!decodeScalar(s.dec, d)) {
                report(Code::BadField, field,
                       "decimal code " + std::to_string(s.dec) + " has a scale above 22 or |n| >= 2^53");
                return false;
            }
            out = d;
        } else if (s.hasRaw) {
            if (!std::isfinite(s.raw)) {
                report(Code::NonFiniteNumber, field, "the value is not a finite double");
                return false;
            }
            out = s.raw;
        }
        return true;
    }

    // Up to `max` elements of a repeated scalar field, as 64-bit values.
    static std::size_t firstValues(const v::Msg& owner, const v::Repeated& r, std::uint64_t* out, std::size_t max) {
        std::size_t n = 0;
        v::elements(owner, r, [&](std::uint64_t x) {
            if (n < max) out[n] = x;
            ++n;
        });
        return n;
    }

    void color(const v::Msg& owner, const v::Repeated& dec, const v::Repeated& raw, Color& out, const Color& def) {
        out = def;
        std::size_t nd = dec.count, nr = raw.count;
        if (nd == 0 && nr == 0) return;
        if ((nd && nr) || (nd + nr) != 4) {
            report(
                Code::BadField, "color",
                "a colour is 4 decimal codes or 4 doubles; found " + std::to_string(nd) + " and " + std::to_string(nr));
            return;
        }
        std::uint64_t bits[4];
        firstValues(owner, nd ? dec : raw, bits, 4);
        double c[4];
        for (int i = 0; i < 4; ++i) {
            if (nd) {
                if (!decodeScalar(bits[i], c[i])) {
                    report(Code::BadField, "color", "a decimal code has a scale above 22 or |n| >= 2^53");
                    return;
                }
            } else {
                c[i] = v::asDouble(bits[i]);
                if (!std::isfinite(c[i])) {
                    report(Code::NonFiniteNumber, "color", "a colour channel is not a finite double");
                    return;
                }
            }
        }
        for (int i = 0; i < 3; ++i)
            if (!(c[i] >= 0.0 && c[i] <= 255.0)) {
                report(Code::ColorOutOfRange, "color", "r, g, b must be in [0, 255]");
                return;
            }
        if (!(c[3] >= 0.0 && c[3] <= 1.0)) {
            report(Code::ColorOutOfRange, "color", "alpha must be in [0, 1]");
            return;
        }
        out = Color{c[0], c[1], c[2], c[3]};
    }

    void id(std::uint32_t value, const Field& field) {
        if (value > kMaxId) report(Code::BadId, field, "id " + std::to_string(value) + " is larger than 2147483647");
    }
    bool ids(const v::Msg& owner, const v::Repeated& in, std::vector<Id>& out, const char* field) {
        if (!limit(in.count, lim_.maxListLength, Code::LimitCycleLength, field, "ids")) return false;
        out.resize(in.count);
        std::size_t i = 0;
        v::elements(owner, in, [&](std::uint64_t x) { out[i++] = static_cast<Id>(x); });
        for (Id x : out)
            if (x > kMaxId) {
                id(x, field);
                break;
            }
        return true;
    }
    bool halfedges(const v::Msg& owner, const v::Repeated& in, std::vector<Halfedge>& out, const Field& field) {
        if (!limit(in.count, lim_.maxListLength, Code::LimitCycleLength, field, "halfedges")) return false;
        out.resize(in.count);
        std::size_t i = 0;
        bool bad = false;
        v::elements(owner, in, [&](std::uint64_t h) {
            if (bad) return;
            if ((h >> 1) > kMaxId) {
                report(Code::BadId, field,
                       "halfedge " + std::to_string(i) + " names edge " + std::to_string(h >> 1) +
                           ", larger than 2147483647");
                bad = true;
                return;
            }
            out[i++] = Halfedge{static_cast<Id>(h >> 1), (h & 1) == 0};
        });
        if (bad) out.clear();
        return true;
    }
    bool path(const v::Msg& m, Path& out, const char* field) {
        const v::Path in = v::path(m, false);
        check(in);
        unknownFields(in.unknown, field);
        if (!halfedges(in.self, in.halfedges, out.halfedges, Field(field, "halfedges"))) return false;
        out.vertex = in.vertex;
        id(in.vertex, Field(field, "vertex"));
        return true;
    }
    bool cycle(const v::Msg& m, Cycle& out, const std::string& field) {
        const v::Path in = v::path(m, true);
        check(in);
        unknownFields(in.unknown, field.c_str());
        if (!halfedges(in.self, in.halfedges, out.halfedges, Field(field, "halfedges"))) return false;
        out.vertex = in.vertex;
        id(in.vertex, Field(field, "vertex"));
        scalar(in.s0, out.s0, Field(field, "s0"));
        return true;
    }

    // The layer's curve_deltas (spec 10.4.2): the sequences of its key edges take their
    // deltas from it in order. A stream in several chunks (or unpacked) is copied into one
    // run of canonical varints first, no longer than the payload bytes it came from.
    struct DeltaStream {
        const v::Byte* p = nullptr;
        const v::Byte* e = nullptr;
        std::uint64_t left = 0;  // deltas not yet taken
        std::string copy;
    } deltas_;
    void startDeltas(const v::Layer& in) {
        deltas_ = DeltaStream{};
        deltas_.left = in.curveDeltas.count;
        if (in.curveDeltas.chunks == 1) {
            deltas_.p = in.curveDeltas.only.b;
            deltas_.e = in.curveDeltas.only.e;
            return;
        }
        v::elements(in.self, in.curveDeltas, [&](std::uint64_t z) {
            for (; z >= 0x80; z >>= 7) deltas_.copy.push_back(static_cast<char>((z & 0x7F) | 0x80));
            deltas_.copy.push_back(static_cast<char>(z));
        });
        deltas_.p = reinterpret_cast<const v::Byte*>(deltas_.copy.data());
        deltas_.e = deltas_.p + deltas_.copy.size();
    }
    void skipDeltas(std::uint64_t n) {
        n = n < deltas_.left ? n : deltas_.left;
        deltas_.p = skipVarints(deltas_.p, deltas_.e, static_cast<std::size_t>(n));
        deltas_.left -= n;
    }

    // One sequence of a curve, written into every third double. Takes exactly its
    // kept (or count) deltas from the layer's stream (the caller checked that they are there).
    bool sequence(const v::Numbers& n, double* out, std::size_t count, const char* field) {
        unknownFields(n.unknown, field);
        if (n.raw.count) {
            std::size_t i = 0;
            bool bad = false;
            v::elements(n.self, n.raw, [&](std::uint64_t bits) {
                if (bad) return;
                double x = v::asDouble(bits);
                if (!std::isfinite(x)) {
                    report(Code::NonFiniteNumber, field, "value " + std::to_string(i) + " is not a finite double");
                    bad = true;
                    return;
                }
                out[3 * i++] = x;
            });
            return !bad;
        }
        const std::size_t present = n.kept ? static_cast<std::size_t>(n.kept) : count;
        if (n.scale > kMaxScale || n.order > kMaxOrder) {
            skipDeltas(present);
            report(Code::BadField, field,
                   "scale " + std::to_string(n.scale) + " above 22 or order " + std::to_string(n.order) + " above 2");
            return false;
        }
        DeltaDecoder d;
        d.out = out;
        d.stride = 3;
        d.divisor = kPow10[n.scale];
        d.order = n.order;
        const v::Byte* after = present ? d.run(deltas_.p, deltas_.e, present) : deltas_.p;
        bool ok = after != nullptr;
        if (ok) {
            deltas_.p = after;
            deltas_.left -= present;
        } else {
            skipDeltas(present);  // from where this sequence started
        }
        ok = ok && d.zeros(count - present);  // the deltas after `kept` are 0
        if (!ok) {
            report(Code::BadField, field,
                   "value " + std::to_string(d.index) + " has |n| >= 2^53 or a difference beyond its bound");
            return false;
        }
        return exceptions(n, out, count, field);
    }
    // Values that are not exact at the sequence's scale (spec 10.4.2).
    bool exceptions(const v::Numbers& n, double* out, std::size_t count, const char* field) {
        if (n.exceptionIndex.count == 0 && n.exceptionValue.count == 0) return true;
        if (n.exceptionIndex.count != n.exceptionValue.count) {
            report(Code::BadField, field,
                   "a sequence has " + std::to_string(n.exceptionIndex.count) + " exception indices but " +
                       std::to_string(n.exceptionValue.count) + " values");
            return false;
        }
        // Bounded by the payload: each index is at least one byte of it.
        std::vector<std::size_t> at;
        at.reserve(n.exceptionIndex.count);
        std::uint64_t next = 0;
        bool bad = false;
        v::elements(n.self, n.exceptionIndex, [&](std::uint64_t gap) {
            if (bad) return;
            if (gap >= count || next + gap >= count) {
                bad = true;
                return;
            }
            at.push_back(static_cast<std::size_t>(next + gap));
            next += gap + 1;
        });
        if (bad) {
            report(Code::BadField, field,
                   "an exception index is beyond the sequence's " + std::to_string(count) + " values");
            return false;
        }
        std::size_t j = 0;
        v::elements(n.self, n.exceptionValue, [&](std::uint64_t code) {
            if (bad) return;
            double x = 0;
            if (!decodeScalar(code, x)) {
                bad = true;
                return;
            }
            out[3 * at[j++]] = x;
        });
        if (bad) report(Code::BadField, field, "an exception's decimal code has a scale above 22 or |n| >= 2^53");
        return !bad;
    }
    // The deltas a sequence of `samples` values takes from the stream.
    static std::uint64_t takes(const v::Numbers& n, std::uint64_t samples) {
        return n.raw.count || n.kept >= samples ? 0 : n.kept ? n.kept : samples;
    }
    bool numbersOk(const v::Numbers& n, std::uint64_t samples, const char* field) {
        if (n.raw.count) {
            if (n.kept || n.scale || n.order || n.exceptionIndex.count || n.exceptionValue.count) {
                report(Code::BadField, field, "a sequence has both raw doubles and decimal fields");
                return false;
            }
            if (n.raw.count == samples) return true;
            report(Code::BadField, field,
                   "the curve has " + std::to_string(samples) + " samples but the sequence " +
                       std::to_string(n.raw.count) + " raw doubles");
            return false;
        }
        if (n.kept < samples || n.kept == 0) return true;
        report(Code::BadField, field,
               "kept " + std::to_string(n.kept) + " is not below the curve's " + std::to_string(samples) + " samples");
        return false;
    }
    // A curve: `samples`, three sequences of that length (spec 10.4.2). The counts are
    // checked before anything is allocated for them (spec 10.4.2, 8.3).
    void curve(const v::KeyEdgeCell& m, std::vector<Sample>& out) {
        const v::Numbers xs = v::numbers(m.curve[0]), ys = v::numbers(m.curve[1]), ws = v::numbers(m.curve[2]);
        check(xs);
        check(ys);
        check(ws);
        const std::uint64_t n = m.samples, left = deltas_.left;
        // The limit first: a count beyond it is LIMIT_SAMPLES whatever else is wrong (10.4.2).
        if (!limit(n, lim_.maxSamplesPerCurve, Code::LimitSamples, "samples", "samples")) return;
        const std::uint64_t tx = takes(xs, n), ty = takes(ys, n), tw = takes(ws, n);
        if (tx > left || ty > left - tx || tw > left - tx - ty) {
            report(
                Code::BadField, "curve_x",
                "the curve takes more deltas than the " + std::to_string(left) + " left in the layer's curve_deltas");
            skipDeltas(left);
            return;
        }
        const std::uint64_t target = left - tx - ty - tw;
        read(m.samples, xs, ys, ws, tx + ty + tw, out);
        if (deltas_.left > target) skipDeltas(deltas_.left - target);  // after a fault
    }
    void read(std::uint64_t n, const v::Numbers& xs, const v::Numbers& ys, const v::Numbers& ws, std::uint64_t taken,
              std::vector<Sample>& out) {
        if (!numbersOk(xs, n, "curve_x") || !numbersOk(ys, n, "curve_y") || !numbersOk(ws, n, "curve_width")) return;
        const std::uint64_t present = taken + xs.raw.count + ys.raw.count + ws.raw.count;
        if (n > 0 && (n - 1) / kCountRatio > present) {  // n > 4 (present + 1), without overflow
            report(Code::BadField, "samples",
                   std::to_string(n) + " samples from " + std::to_string(present) +
                       " deltas and raw values: more than 4 per value present, plus 4");
            return;
        }
        if (n == 0) return;  // empty: the validator's EMPTY_CURVE (spec 7.8.2, 10)
        out.resize(static_cast<std::size_t>(n));
        double* base = &out[0].x;
        if (!sequence(xs, base, n, "curve_x") || !sequence(ys, base + 1, n, "curve_y") ||
            !sequence(ws, base + 2, n, "curve_width"))
            out.clear();
    }

    bool string(v::Span in, std::string& out, const Field& field) {
        if (!limit(in.size(), lim_.maxStringBytes, Code::LimitString, field, "bytes")) return false;
        if (!detail::isValidXmlString(reinterpret_cast<const char*>(in.b), in.size())) {
            report(Code::BadString, field, "the string is not valid UTF-8 or holds a character XML cannot carry");
            return false;
        }
        out.assign(reinterpret_cast<const char*>(in.b), in.size());
        return true;
    }

    // Kept XML (spec 10.4.4): checked so that writing it as XML gives well-formed XML.
    // `depth`: the nesting depth (spec 8, <vac> = 1) the kept elements have in XML.
    void extras(const v::Msg& m, Extras& out, const KnownNames& knownNames, std::uint32_t depth) {
        if (!m.present()) return;
        const v::Extras e = v::extras(m);
        check(e);
        unknownFields(e.unknown, "extras");
        const bool keep = c_.options.keepExtras;
        std::size_t i = 0;
        v::occurrences(e.self, 1, [&](v::Span s) {
            if (stopped_) return;
            const v::Attribute a = v::attribute(s, e.self.level + 1);
            check(a);
            std::string field = "extras.attributes[" + std::to_string(i++) + "]";
            unknownFields(a.unknown, field.c_str());
            ExtraAttribute x;
            if (!string(a.name, x.name, field + ".name") || !string(a.value, x.value, field + ".value")) return;
            std::string why = detail::keptAttributeProblem(x.name, knownNames, out.attributes, out.attributes.size());
            if (!why.empty()) {
                report(Code::BadField, field, "kept attribute '" + x.name + "' " + why);
                return;
            }
            if (x.name.find(':') == std::string::npos || c_.newerMinor || !keep)
                report(Code::UnknownAttribute, field,
                       "unknown attribute '" + x.name + "'" + (keep ? " (kept)" : " (dropped)"));
            if (keep) out.attributes.push_back(std::move(x));
        });
        i = 0;
        v::occurrences(e.self, 2, [&](v::Span s) {
            if (stopped_) return;
            std::string field = "extras.elements[" + std::to_string(i++) + "]";
            std::string text;
            if (!string(s, text, field)) return;
            std::string name;
            if (!element(text, name, field, depth)) return;
            if (name.find(':') == std::string::npos || c_.newerMinor || !keep)
                report(Code::UnknownElement, field,
                       "unknown element <" + name + ">" + (keep ? " (kept)" : " (dropped)"));
            if (keep) out.elements.push_back(std::move(text));
        });
    }
    bool element(const std::string& text, std::string& name, const Field& field, std::uint32_t elementDepth) {
        std::string why = detail::keptElementProblem(text);
        if (!why.empty()) {
            report(Code::BadField, field, "a kept element " + why);
            return false;
        }
        pugi::xml_document d;
        unsigned flags = pugi::parse_default | pugi::parse_fragment | pugi::parse_comments | pugi::parse_pi |
                         pugi::parse_declaration | pugi::parse_doctype | pugi::parse_ws_pcdata;
        pugi::xml_parse_result r = d.load_buffer(text.data(), text.size(), flags, pugi::encoding_utf8);
        pugi::xml_node n = d.first_child();
        if (!r || !n || n.type() != pugi::node_element || n.next_sibling()) {
            report(Code::BadField, field, "a kept element must be exactly one well-formed XML element");
            return false;
        }
        name = n.name();
        // Nesting limit (spec 8), counted as in the XML the element belongs to.
        std::uint32_t depth = elementDepth, deepest = elementDepth;
        for (pugi::xml_node x = n; x;) {
            if (x.first_child()) {
                x = x.first_child();
                deepest = std::max(deepest, ++depth);
                continue;
            }
            while (x && x != n && !x.next_sibling()) {
                x = x.parent();
                --depth;
            }
            if (!x || x == n) break;
            x = x.next_sibling();
        }
        if (deepest > lim_.maxDepth) {
            report(Code::LimitDepth, field,
                   "elements are nested deeper than the limit of " + std::to_string(lim_.maxDepth));
            return false;
        }
        return true;
    }

    void enter(CellKind kind, int index, const v::CellCommon& m) {
        kind_ = kind;
        index_ = index;
        cell_ = m.id;
        unknownFields(m.unknown, "");
        id(m.id, "id");
    }
    template <class E>
    E enumValue(int value, int count, E def, const char* field) {
        if (value >= 0 && value < count) return static_cast<E>(value);
        report(Code::BadField, field, "value " + std::to_string(value) + " is not defined");
        return def;
    }

    // The bytes of the cell whose field tag is at file offset `at` (from the first pass).
    v::Span cellBytes(std::uint64_t at) const { return wire::valueAt(payload_ + (at - c_.payloadOffset), payloadEnd_); }
    template <class View, class C, class F>
    void eachCell(std::vector<C>& out, F&& f) {
        const CellKind kind = View::kKind;
        const auto& offsets = c_.result.sourceMap.layers[static_cast<std::size_t>(layer_)].cells[kind];
        out.resize(offsets.size());
        for (std::size_t i = 0; i < offsets.size() && !stopped_; ++i) {
            const View m = v::cell<View>(cellBytes(offsets[i]));
            check(m);
            enter(kind, static_cast<int>(i), m);
            out[i].id = m.id;
            if (!f(m, out[i])) break;  // a limit: the rest of this kind is not read
        }
    }

    void read();
    bool animatedCycle(v::Span bytes, AnimatedCycle& out, const std::string& field);
    void layer(const v::Layer& in, Layer& out);
    void cells(const v::Layer& in, Layer& out);
    void order(const v::Layer& in, Layer& out);
    void background(const v::Msg& m, Background& out);
};

bool Decoder::document() {
    read();
    if (malformed_) return false;
    // Stopped by a fatal problem: the cells not read must still be well-formed.
    if (stopped_ && !cellsWellFormed(wire::view(payload_, payloadEnd_), c_.payloadOffset, c_.result.sourceMap))
        return false;
    for (Diagnostic& d : pending_) c_.diags.add(std::move(d));
    return true;
}

void Decoder::read() {
    Document& doc = c_.result.document;
    const v::Document in = v::document(v::Span{payload_, payloadEnd_});
    unknownFields(in.unknown, "");
    std::size_t i = 0;
    v::occurrences(in.self, 1, [&](v::Span s) {
        if (stopped_) return;
        const v::MetaEntry e = v::metaEntry(s);
        std::string field = "meta[" + std::to_string(i++) + "]";
        unknownFields(e.unknown, field.c_str());
        MetaEntry m;
        if (string(e.key, m.key, field + ".key") && string(e.value, m.value, field + ".value"))
            doc.meta.push_back(std::move(m));
    });
    if (in.playback.present() && !stopped_) {
        const v::Playback m = v::playback(in.playback);
        owner_ = "playback";
        unknownFields(m.unknown, "");
        Playback p;
        scalar(m.start, p.start, "start");
        scalar(m.end, p.end, "end");
        double fps = p.fps;
        if (scalar(m.fps, fps, "fps")) {
            if (fps > 0.0) p.fps = fps;
            else report(Code::BadValue, "fps", "fps must be positive");
        }
        p.mode = enumValue(m.mode, 3, PlayMode::Normal, "mode");
        p.subframes = m.subframes;
        extras(m.extras, p.extras, detail::kPlaybackAttributes, 3);
        doc.playback = std::move(p);
    }
    if (in.canvas.present() && !stopped_) {
        const v::Canvas m = v::canvas(in.canvas);
        owner_ = "canvas";
        unknownFields(m.unknown, "");
        Canvas cv;
        scalar(m.x, cv.x, "x");
        scalar(m.y, cv.y, "y");
        double w = 0, h = 0;
        if (scalar(m.width, w, "width")) {
            if (w >= 0.0) cv.width = w;
            else report(Code::BadValue, "width", "width must not be negative");
        }
        if (scalar(m.height, h, "height")) {
            if (h >= 0.0) cv.height = h;
            else report(Code::BadValue, "height", "height must not be negative");
        }
        extras(m.extras, cv.extras, detail::kCanvasAttributes, 3);
        doc.canvas = std::move(cv);
    }
    owner_ = "";
    if (!limit(in.layers, lim_.maxLayers, Code::LimitLayers, "layers", "layers")) return;
    doc.layers.resize(in.layers);
    i = 0;
    v::occurrences(in.self, 4, [&](v::Span s) {
        if (stopped_) return;
        layer_ = static_cast<int>(i);
        (void)s;
        layer((*c_.layers)[i], doc.layers[i]);
        ++i;
        layer_ = -1;
        kind_.reset();
        owner_ = "";
    });
    if (stopped_) return;
    extras(in.extras, doc.extras, detail::kDocumentAttributes, 2);
}

void Decoder::layer(const v::Layer& in, Layer& out) {
    unknownFields(in.unknown, "");
    string(in.name, out.name, "name");
    out.visible = !in.hidden;
    if (in.background.present()) {
        owner_ = "background";
        Background b;
        background(in.background, b);
        out.background = std::move(b);
        owner_ = "";
    }
    std::uint64_t total = 0;
    for (std::size_t n : in.cells) total += n;
    if (!limit(total, lim_.maxCells, Code::LimitCells, "", "cells")) return;
    startDeltas(in);
    cells(in, out);
    if (stopped_) return;
    kind_.reset();
    if (deltas_.left)
        report(Code::BadField, "curve_deltas",
               std::to_string(deltas_.left) + " deltas are left over after the key edges' curves");
    order(in, out);
    extras(in.extras, out.extras, detail::kLayerAttributes, 3);
}

void Decoder::background(const v::Msg& bytes, Background& b) {
    const v::Background m = v::background(bytes);
    unknownFields(m.unknown, "");
    color(m.self, m.color, m.colorRaw, b.color, b.color);
    string(m.image, b.image, "image");
    scalar(m.positionX, b.position.x, "position_x");
    scalar(m.positionY, b.position.y, "position_y");
    b.cover = !m.fixedSize;
    scalar(m.width, b.size.x, "width");
    scalar(m.height, b.size.y, "height");
    b.repeat = enumValue(m.repeat, 4, BackgroundRepeat::NoRepeat, "repeat");
    double opacity = 1.0;
    if (scalar(m.opacity, opacity, "opacity")) {
        if (opacity >= 0.0 && opacity <= 1.0) b.opacity = opacity;
        else report(Code::BadValue, "opacity", "opacity must be in [0, 1]");
    }
    b.hold = !m.noHold;
    extras(m.extras, b.extras, detail::kBackgroundAttributes, 4);
}

void Decoder::cells(const v::Layer&, Layer& out) {
    const Color black;
    eachCell<v::KeyVertexCell>(out.keyVertices, [&](const v::KeyVertexCell& m, KeyVertex& c) {
        scalar(m.time, c.time, "time");
        scalar(m.x, c.position.x, "x");
        scalar(m.y, c.position.y, "y");
        color(m.self, m.color, m.colorRaw, c.color, black);
        extras(m.extras, c.extras, CellType::KeyVertex, 4);
        return true;
    });
    eachCell<v::KeyEdgeCell>(out.keyEdges, [&](const v::KeyEdgeCell& m, KeyEdge& c) {
        scalar(m.time, c.time, "time");
        c.closed = m.closed;
        c.start = m.start;
        c.end = m.end;
        id(c.start, "start");
        id(c.end, "end");
        curve(m, c.curve);
        color(m.self, m.color, m.colorRaw, c.color, black);
        extras(m.extras, c.extras, c.closed ? CellType::KeyClosedEdge : CellType::KeyOpenEdge, 4);
        return true;
    });
    eachCell<v::KeyFaceCell>(out.keyFaces, [&](const v::KeyFaceCell& m, KeyFace& c) {
        scalar(m.time, c.time, "time");
        if (!limit(m.cycles, lim_.maxListLength, Code::LimitCycleLength, "cycles", "cycles")) return false;
        c.cycles.resize(m.cycles);
        std::size_t j = 0;
        v::occurrences(m.self, 4, [&](v::Span s) {
            if (stopped_) return;
            cycle(v::Msg::of(s, m.self.level + 1), c.cycles[j], "cycles[" + std::to_string(j) + "]");
            ++j;
        });
        c.winding = enumValue(m.winding, 4, WindingRule::EvenOdd, "winding");
        color(m.self, m.color, m.colorRaw, c.color, black);
        extras(m.extras, c.extras, CellType::KeyFace, 4);
        return true;
    });
    eachCell<v::InbetweenVertexCell>(out.inbetweenVertices, [&](const v::InbetweenVertexCell& m, InbetweenVertex& c) {
        c.before = m.before;
        c.after = m.after;
        id(c.before, "before");
        id(c.after, "after");
        color(m.self, m.color, m.colorRaw, c.color, black);
        extras(m.extras, c.extras, CellType::InbetweenVertex, 4);
        return true;
    });
    eachCell<v::InbetweenEdgeCell>(out.inbetweenEdges, [&](const v::InbetweenEdgeCell& m, InbetweenEdge& c) {
        c.closed = m.closed;
        if (m.beforePath.present()) path(m.beforePath, c.beforePath, "before_path");
        if (m.afterPath.present()) path(m.afterPath, c.afterPath, "after_path");
        ids(m.self, m.startIds, c.start.vertices, "start");
        ids(m.self, m.endIds, c.end.vertices, "end");
        if (m.beforeCycle.present()) cycle(m.beforeCycle, c.beforeCycle, "before_cycle");
        if (m.afterCycle.present()) cycle(m.afterCycle, c.afterCycle, "after_cycle");
        color(m.self, m.color, m.colorRaw, c.color, black);
        extras(m.extras, c.extras, c.closed ? CellType::InbetweenClosedEdge : CellType::InbetweenOpenEdge, 4);
        return true;
    });
    eachCell<v::InbetweenFaceCell>(out.inbetweenFaces, [&](const v::InbetweenFaceCell& m, InbetweenFace& c) {
        ids(m.self, m.beforeFaces, c.beforeFaces, "before_faces");
        ids(m.self, m.afterFaces, c.afterFaces, "after_faces");
        if (!limit(m.cycles, lim_.maxListLength, Code::LimitCycleLength, "cycles", "animated cycles")) return false;
        c.cycles.resize(m.cycles);
        std::size_t j = 0;
        bool more = true;  // false after a node limit: the face's other cycles are not read
        v::occurrences(m.self, 4, [&](v::Span s) {
            if (!more || stopped_) return;
            more = animatedCycle(s, c.cycles[j], "cycles[" + std::to_string(j) + "]");
            ++j;
        });
        c.winding = enumValue(m.winding, 4, WindingRule::EvenOdd, "winding");
        color(m.self, m.color, m.colorRaw, c.color, black);
        extras(m.extras, c.extras, CellType::InbetweenFace, 4);
        return true;
    });
}

// 6 numbers per node (spec 10.4.3). False when the node count is over the limit.
bool Decoder::animatedCycle(v::Span bytes, AnimatedCycle& out, const std::string& field) {
    const v::AnimatedCycle ac = v::animatedCycle(bytes);
    check(ac);
    unknownFields(ac.unknown, field.c_str());
    if (ac.nodes.count % 6 != 0) {
        report(Code::BadField, field + ".nodes",
               "an animated cycle has 6 numbers per node; found " + std::to_string(ac.nodes.count));
        return true;
    }
    const std::size_t count = ac.nodes.count / 6;
    if (!limit(count, lim_.maxNodesPerCycle, Code::LimitNodes, field + ".nodes", "nodes")) return false;
    out.nodes.resize(count);
    std::uint64_t v6[6];
    std::size_t at = 0, k = 0;
    std::uint32_t label = ~std::uint32_t{0};  // the first gap is the label itself
    bool badLabel = false, badGap = false;
    v::elements(ac.self, ac.nodes, [&](std::uint64_t x) {
        v6[at++] = x;
        if (at < 6) return;
        at = 0;
        AnimatedCycleNode& n = out.nodes[k++];
        if (v6[0] >= std::uint64_t{3} << 32) badGap = true;
        label = label + 1u + static_cast<std::uint32_t>(v6[0] / 3);
        n.label = label;
        n.orientation = static_cast<Orientation>(v6[0] % 3);
        n.cell = static_cast<std::uint32_t>(v6[1]);
        n.previous = static_cast<std::uint32_t>(v6[2]) - 1u;
        n.next = static_cast<std::uint32_t>(v6[3]) - 1u;
        n.before = static_cast<std::uint32_t>(v6[4]) - 1u;
        n.after = static_cast<std::uint32_t>(v6[5]) - 1u;
        badLabel = badLabel || n.label > kMaxId || v6[1] > kMaxId;
        for (int j = 2; j < 6; ++j) badLabel = badLabel || (v6[j] > std::uint64_t{kMaxId} + 1);
    });
    if (badGap) report(Code::BadField, field + ".nodes", "a node's first number is at or above 3 * 2^32");
    if (badLabel) report(Code::BadId, field + ".nodes", "a node label, cell id or link is larger than 2147483647");
    return true;
}

void Decoder::order(const v::Layer& in, Layer& out) {
    const std::size_t n = in.order.count;
    const bool explicitIndex = in.orderIndex.count > 0;
    if (explicitIndex && in.orderIndex.count != n) {
        report(Code::BadField, "order_index",
               "the depth order has " + std::to_string(n) + " kinds but " + std::to_string(in.orderIndex.count) +
                   " indices");
        return;
    }
    std::vector<std::uint32_t> index;
    if (explicitIndex) {
        index.reserve(n);
        v::elements(in.self, in.orderIndex, [&](std::uint64_t x) { index.push_back(static_cast<std::uint32_t>(x)); });
    }
    PerKind<std::uint32_t> next;
    out.order.reserve(n);
    std::size_t i = 0;
    v::elements(in.self, in.order, [&](std::uint64_t x) {
        const int k = static_cast<std::int32_t>(static_cast<std::uint32_t>(x));
        const std::size_t at = i++;
        if (k < 0 || k > 6 || !isCellKind(static_cast<CellKind>(k))) {
            report(Code::BadField, "order",
                   "entry " + std::to_string(at) + " has cell kind " + std::to_string(k) +
                       ", which the format does not define (dropped)");
            return;
        }
        std::uint32_t idx = explicitIndex ? index[at] : next[static_cast<CellKind>(k)]++;
        out.order.push_back(CellRef{static_cast<CellKind>(k), idx});
    });
}

}  // namespace

bool decodePayload(std::string_view payload, DecodeContext& ctx) { return Decoder(ctx, payload).document(); }

}  // namespace vac::binary
