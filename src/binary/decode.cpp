// Protobuf message -> model, with the checks of spec 10.5. The same problems get the same
// codes as in the XML reader (BAD_ID, NON_FINITE_NUMBER, COLOR_OUT_OF_RANGE, BAD_STRING,
// UNKNOWN_ATTRIBUTE/ELEMENT, LIMIT_*); what only the binary coding can get wrong is
// BAD_FIELD. Limits are checked before the model's storage is allocated.
#include <cmath>
#include <cstring>

#include <google/protobuf/unknown_field_set.h>
#include <pugixml.hpp>

#include "binary/codec.hpp"
#include "binary/decimal.hpp"
#include "util/number.hpp"

namespace vac::binary {

namespace {

const char* const kKindField[7] = {"key_vertices",       "key_edges",       "key_faces", "?",
                                   "inbetween_vertices", "inbetween_edges", "inbetween_faces"};

// Attribute names the XML writer emits for each element: a kept attribute must not use one.
const char* const kCellAttrs[8] = {
    "id time position color",          "id time start end curve color", "id time curve color",
    "id time cycles winding color",    "id before after color",         "id before after start end color",
    "id before after color",           "id before after cycles winding color"};

bool inList(const char* list, std::string_view name) {
    const char* p = list;
    while (*p) {
        const char* e = p;
        while (*e && *e != ' ') ++e;
        if (std::string_view(p, static_cast<std::size_t>(e - p)) == name) return true;
        p = *e ? e + 1 : e;
    }
    return false;
}

bool isNameStart(unsigned char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':' || c >= 0x80; }
bool isNameChar(unsigned char c) { return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }
bool isXmlName(std::string_view s) {
    if (s.empty() || !isNameStart(static_cast<unsigned char>(s[0]))) return false;
    for (char c : s)
        if (!isNameChar(static_cast<unsigned char>(c))) return false;
    return true;
}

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
    explicit Decoder(DecodeContext& ctx) : c_(ctx), lim_(ctx.options.limits) {}
    void document(const pb::Document& in);

private:
    DecodeContext& c_;
    const Limits& lim_;
    bool stopped_ = false;
    int layer_ = -1;
    int kind_ = -1;      // cell kind being read, -1 when not in a cell
    int index_ = -1;     // its index in the layer's array
    Id cell_ = 0;
    const char* owner_ = "";  // message being read outside cells ("playback", ...)

    // --- diagnostics -----------------------------------------------------------------------
    std::string where(const Field& f) const {
        std::string field = f.str();
        std::string p;
        if (layer_ >= 0) {
            p = "layers[" + std::to_string(layer_) + "]";
            if (kind_ >= 0) p += std::string(".") + kKindField[kind_] + "[" + std::to_string(index_) + "]";
            else if (*owner_) p += std::string(".") + owner_;
        } else if (*owner_) {
            p = owner_;
        }
        if (!field.empty()) p += (p.empty() ? "" : ".") + field;
        return p;
    }
    std::uint64_t offset() const {
        const SourceMap& m = c_.result.sourceMap;
        if (layer_ >= 0 && static_cast<std::size_t>(layer_) < m.layers.size()) {
            const auto& lm = m.layers[static_cast<std::size_t>(layer_)];
            if (kind_ >= 0 && static_cast<std::size_t>(index_) < lm.cells[kind_].size()) return lm.cells[kind_][static_cast<std::size_t>(index_)];
            if (lm.offset != kNoOffset) return lm.offset;
        }
        return c_.payloadOffset;
    }
    void report(Code code, const Field& field, const std::string& msg) {
        Diagnostic d;
        d.code = code;
        d.severity = codeInfo(code).severity;
        if (c_.newerMinor && (code == Code::UnknownField || code == Code::UnknownAttribute || code == Code::UnknownElement))
            d.severity = Severity::Info;
        d.location.offset = offset();
        d.location.path = where(field);
        d.message = d.location.path.empty() ? msg : d.location.path + ": " + msg;
        d.layer = layer_;
        if (kind_ >= 0) d.cells.push_back(cell_);
        if (d.severity == Severity::Fatal) {
            stopped_ = true;
            if (c_.result.status == ReadStatus::Ok) c_.result.status = ReadStatus::LimitExceeded;
        }
        c_.diags.add(std::move(d));
    }
    bool limit(std::uint64_t n, std::uint64_t max, Code code, const Field& field, const char* what) {
        if (n <= max) return true;
        report(code, field, std::to_string(n) + " " + what + ", more than the limit of " + std::to_string(max));
        return false;
    }
    template <class M>
    void unknownFields(const M& m, const Field& field) {
        static const google::protobuf::Reflection* const reflection = M::GetReflection();  // once per type
        const auto& u = reflection->GetUnknownFields(m);
        if (u.empty()) return;
        std::string numbers;
        for (int i = 0; i < u.field_count() && i < 8; ++i) numbers += (i ? ", " : "") + std::to_string(u.field(i).number());
        report(Code::UnknownField, field,
               "field number(s) " + numbers + " are not defined by this version (ignored)");
    }

    // --- values ------------------------------------------------------------------------------
    bool scalar(bool hasDec, std::uint64_t dec, bool hasRaw, double raw, double& out, const Field& field) {
        if (hasDec) {
            double v = 0;
            if (!decodeScalar(dec, v)) {
                report(Code::BadField, field, "decimal code " + std::to_string(dec) + " has a scale above 22 or |n| >= 2^53");
                return false;
            }
            out = v;
        } else if (hasRaw) {
            if (!std::isfinite(raw)) {
                report(Code::NonFiniteNumber, field, "the value is not a finite double");
                return false;
            }
            out = raw;
        }
        return true;
    }
#define VAC_GET(m, f, out) scalar((m).has_##f##_dec(), (m).f##_dec(), (m).has_##f##_raw(), (m).f##_raw(), (out), #f)

    template <class M>
    void color(const M& m, Color& out, const Color& def) {
        out = def;
        int nd = m.color_size(), nr = m.color_raw_size();
        if (nd == 0 && nr == 0) return;
        if ((nd && nr) || (nd + nr) != 4) {
            report(Code::BadField, "color", "a colour is 4 decimal codes or 4 doubles; found " + std::to_string(nd) +
                                                " and " + std::to_string(nr));
            return;
        }
        double v[4];
        for (int i = 0; i < 4; ++i) {
            if (nd) {
                if (!decodeScalar(m.color(i), v[i])) {
                    report(Code::BadField, "color", "a decimal code has a scale above 22 or |n| >= 2^53");
                    return;
                }
            } else {
                v[i] = m.color_raw(i);
                if (!std::isfinite(v[i])) {
                    report(Code::NonFiniteNumber, "color", "a colour channel is not a finite double");
                    return;
                }
            }
        }
        for (int i = 0; i < 3; ++i)
            if (!(v[i] >= 0.0 && v[i] <= 255.0)) {
                report(Code::ColorOutOfRange, "color", "r, g, b must be in [0, 255]");
                return;
            }
        if (!(v[3] >= 0.0 && v[3] <= 1.0)) {
            report(Code::ColorOutOfRange, "color", "alpha must be in [0, 1]");
            return;
        }
        out = Color{v[0], v[1], v[2], v[3]};
    }

    void id(std::uint32_t v, const Field& field) {
        if (v > kMaxId) report(Code::BadId, field, "id " + std::to_string(v) + " is larger than 2147483647");
    }
    template <class R>
    bool ids(const R& in, std::vector<Id>& out, const char* field) {
        if (!limit(static_cast<std::uint64_t>(in.size()), lim_.maxListLength, Code::LimitCycleLength, field, "ids")) return false;
        out.assign(in.begin(), in.end());
        for (Id v : out)
            if (v > kMaxId) {
                id(v, field);
                break;
            }
        return true;
    }
    template <class R>
    bool halfedges(const R& in, std::vector<Halfedge>& out, const Field& field) {
        if (!limit(static_cast<std::uint64_t>(in.size()), lim_.maxListLength, Code::LimitCycleLength, field, "halfedges"))
            return false;
        out.resize(static_cast<std::size_t>(in.size()));
        for (int i = 0; i < in.size(); ++i) {
            std::uint64_t h = in.Get(i);
            if ((h >> 1) > kMaxId) {
                report(Code::BadId, field, "halfedge " + std::to_string(i) + " names edge " + std::to_string(h >> 1) +
                                               ", larger than 2147483647");
                out.clear();
                return true;
            }
            out[static_cast<std::size_t>(i)] = Halfedge{static_cast<Id>(h >> 1), (h & 1) == 0};
        }
        return true;
    }
    bool path(const pb::Path& in, Path& out, const char* field) {
        unknownFields(in, field);
        if (!halfedges(in.halfedges(), out.halfedges, Field(field, "halfedges"))) return false;
        out.vertex = in.vertex();
        id(in.vertex(), Field(field, "vertex"));
        return true;
    }
    bool cycle(const pb::Cycle& in, Cycle& out, const std::string& field) {
        unknownFields(in, field.c_str());
        if (!halfedges(in.halfedges(), out.halfedges, Field(field, "halfedges"))) return false;
        out.vertex = in.vertex();
        id(in.vertex(), Field(field, "vertex"));
        scalar(in.has_s0_dec(), in.s0_dec(), in.has_s0_raw(), in.s0_raw(), out.s0, Field(field, "s0"));
        return true;
    }

    // A curve: three sequences of one length (spec 10.4.2).
    bool sequence(const pb::Numbers& n, double* out, std::size_t count, const char* field) {
        unknownFields(n, field);
        if (n.deltas_size() && n.raw_size()) {
            report(Code::BadField, field, "a sequence has both decimal deltas and raw doubles");
            return false;
        }
        if (n.raw_size()) {
            for (std::size_t i = 0; i < count; ++i) {
                double v = n.raw(static_cast<int>(i));
                if (!std::isfinite(v)) {
                    report(Code::NonFiniteNumber, field, "value " + std::to_string(i) + " is not a finite double");
                    return false;
                }
                out[3 * i] = v;
            }
            return true;
        }
        if (n.scale() > kMaxScale) {
            report(Code::BadField, field, "the decimal scale " + std::to_string(n.scale()) + " is above 22");
            return false;
        }
        if (n.scale() == 0 && count == 0) return true;
        const double p = kPow10[n.scale()];
        const std::int64_t* d = n.deltas().data();
        constexpr std::int64_t kMaxDelta = (kMaxMantissa << 1) + 2;  // |n_i - n_(i-1)| < 2^54
        std::int64_t v = 0, first = 0;
        const bool second = n.second_order();
        for (std::size_t i = 0; i < count; ++i) {
            std::int64_t delta = d[i];
            // Each bound keeps the next sum from overflowing; the values must stay below 2^53.
            if (second) {
                if (delta > 2 * kMaxDelta || delta < -2 * kMaxDelta) delta = kMaxDelta + 1;
                else delta = (first += delta);
            }
            if (delta > kMaxDelta || delta < -kMaxDelta || (v += delta) > kMaxMantissa || v < -kMaxMantissa) {
                report(Code::BadField, field, "value " + std::to_string(i) + " has |n| >= 2^53");
                return false;
            }
            out[3 * i] = static_cast<double>(v) / p;
        }
        return true;
    }
    void curve(const pb::KeyEdge& m, std::vector<Sample>& out) {
        auto size = [](const pb::Numbers& n) { return static_cast<std::size_t>(n.deltas_size() + n.raw_size()); };
        std::size_t nx = size(m.curve_x()), ny = size(m.curve_y()), nw = size(m.curve_width());
        if (nx != ny || nx != nw) {
            report(Code::BadField, "curve_x", "the curve's x, y and width sequences have " + std::to_string(nx) + ", " +
                                                  std::to_string(ny) + " and " + std::to_string(nw) + " values");
            return;
        }
        if (!limit(nx, lim_.maxSamplesPerCurve, Code::LimitSamples, "curve_x", "samples")) return;
        if (nx == 0) return;  // empty: the validator's EMPTY_CURVE (spec 7.8.2, 10)
        out.resize(nx);
        double* base = &out[0].x;
        if (!sequence(m.curve_x(), base, nx, "curve_x") || !sequence(m.curve_y(), base + 1, nx, "curve_y") ||
            !sequence(m.curve_width(), base + 2, nx, "curve_width"))
            out.clear();
    }

    bool string(const std::string& in, std::string& out, const Field& field) {
        if (!limit(in.size(), lim_.maxStringBytes, Code::LimitString, field, "bytes")) return false;
        if (!detail::isValidXmlString(in.data(), in.size())) {
            report(Code::BadString, field, "the string is not valid UTF-8 or holds a character XML cannot carry");
            return false;
        }
        out = in;
        return true;
    }

    // Kept XML (spec 10.4.4): checked so that writing it as XML gives well-formed XML.
    template <class M>
    void extras(const M& m, Extras& out, const char* knownNames) {
        if (!m.has_extras()) return;
        const pb::Extras& e = m.extras();
        unknownFields(e, "extras");
        const bool keep = c_.options.keepExtras;
        for (int i = 0; i < e.attributes_size() && !stopped_; ++i) {
            const pb::Attribute& a = e.attributes(i);
            std::string field = "extras.attributes[" + std::to_string(i) + "]";
            unknownFields(a, field.c_str());
            ExtraAttribute x;
            if (!string(a.name(), x.name, field + ".name") || !string(a.value(), x.value, field + ".value")) continue;
            bool clash = inList(knownNames, x.name);
            for (const ExtraAttribute& o : out.attributes) clash = clash || o.name == x.name;
            if (!isXmlName(x.name) || clash) {
                report(Code::BadField, field, "kept attribute '" + x.name + "' is not an XML name or repeats an attribute of its element");
                continue;
            }
            if (x.name.find(':') == std::string::npos || c_.newerMinor || !keep)
                report(Code::UnknownAttribute, field, "unknown attribute '" + x.name + "'" + (keep ? " (kept)" : " (dropped)"));
            if (keep) out.attributes.push_back(std::move(x));
        }
        for (int i = 0; i < e.elements_size() && !stopped_; ++i) {
            std::string field = "extras.elements[" + std::to_string(i) + "]";
            std::string text;
            if (!string(e.elements(i), text, field)) continue;
            std::string name;
            if (!element(text, name, field)) continue;
            if (name.find(':') == std::string::npos || c_.newerMinor || !keep)
                report(Code::UnknownElement, field, "unknown element <" + name + ">" + (keep ? " (kept)" : " (dropped)"));
            if (keep) out.elements.push_back(std::move(text));
        }
    }
    bool element(const std::string& text, std::string& name, const Field& field) {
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
        // Nesting limit (our own elements are at most 3 deep, spec 8).
        std::uint32_t depth = 3, deepest = 3;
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
            report(Code::LimitDepth, field, "elements are nested deeper than the limit of " + std::to_string(lim_.maxDepth));
            return false;
        }
        return true;
    }

    template <class M>
    void enter(int kind, int index, const M& m) {
        kind_ = kind;
        index_ = index;
        cell_ = m.id();
        unknownFields(m, "");
        id(m.id(), "id");
    }
    template <class E>
    E enumValue(int v, int count, E def, const char* field) {
        if (v >= 0 && v < count) return static_cast<E>(v);
        report(Code::BadField, field, "value " + std::to_string(v) + " is not defined");
        return def;
    }

    void layer(const pb::Layer& in, Layer& out);
    void cells(const pb::Layer& in, Layer& out);
    void order(const pb::Layer& in, Layer& out);
    void background(const pb::Background& in, Background& out);
};

void Decoder::document(const pb::Document& in) {
    Document& doc = c_.result.document;
    unknownFields(in, "");
    for (int i = 0; i < in.meta_size() && !stopped_; ++i) {
        const pb::MetaEntry& e = in.meta(i);
        std::string field = "meta[" + std::to_string(i) + "]";
        unknownFields(e, field.c_str());
        MetaEntry m;
        if (string(e.key(), m.key, field + ".key") && string(e.value(), m.value, field + ".value"))
            doc.meta.push_back(std::move(m));
    }
    if (in.has_playback() && !stopped_) {
        const pb::Playback& m = in.playback();
        owner_ = "playback";
        unknownFields(m, "");
        Playback p;
        VAC_GET(m, start, p.start);
        VAC_GET(m, end, p.end);
        double fps = p.fps;
        if (VAC_GET(m, fps, fps)) {
            if (fps > 0.0) p.fps = fps;
            else report(Code::BadValue, "fps", "fps must be positive");
        }
        p.mode = enumValue(m.mode(), 3, PlayMode::Normal, "mode");
        p.subframes = m.subframes();
        extras(m, p.extras, "start end fps mode subframes");
        doc.playback = std::move(p);
    }
    if (in.has_canvas() && !stopped_) {
        const pb::Canvas& m = in.canvas();
        owner_ = "canvas";
        unknownFields(m, "");
        Canvas cv;
        VAC_GET(m, x, cv.x);
        VAC_GET(m, y, cv.y);
        double w = 0, h = 0;
        if (VAC_GET(m, width, w)) {
            if (w >= 0.0) cv.width = w;
            else report(Code::BadValue, "width", "width must not be negative");
        }
        if (VAC_GET(m, height, h)) {
            if (h >= 0.0) cv.height = h;
            else report(Code::BadValue, "height", "height must not be negative");
        }
        extras(m, cv.extras, "x y width height");
        doc.canvas = std::move(cv);
    }
    owner_ = "";
    if (!limit(static_cast<std::uint64_t>(in.layers_size()), lim_.maxLayers, Code::LimitLayers, "layers", "layers")) return;
    doc.layers.resize(static_cast<std::size_t>(in.layers_size()));
    for (int i = 0; i < in.layers_size() && !stopped_; ++i) {
        layer_ = i;
        layer(in.layers(i), doc.layers[static_cast<std::size_t>(i)]);
        layer_ = -1;
        kind_ = -1;
        owner_ = "";
    }
    if (stopped_) return;
    extras(in, doc.extras, "version");
}

void Decoder::layer(const pb::Layer& in, Layer& out) {
    unknownFields(in, "");
    string(in.name(), out.name, "name");
    out.visible = !in.hidden();
    if (in.has_background()) {
        owner_ = "background";
        Background b;
        background(in.background(), b);
        out.background = std::move(b);
        owner_ = "";
    }
    std::uint64_t total = static_cast<std::uint64_t>(in.key_vertices_size()) + in.key_edges_size() + in.key_faces_size() +
                          in.inbetween_vertices_size() + in.inbetween_edges_size() + in.inbetween_faces_size();
    if (!limit(total, lim_.maxCells, Code::LimitCells, "", "cells")) return;
    cells(in, out);
    if (stopped_) return;
    kind_ = -1;
    order(in, out);
    extras(in, out.extras, "name visible");
}

void Decoder::background(const pb::Background& m, Background& b) {
    unknownFields(m, "");
    color(m, b.color, b.color);
    string(m.image(), b.image, "image");
    VAC_GET(m, position_x, b.position.x);
    VAC_GET(m, position_y, b.position.y);
    b.cover = !m.fixed_size();
    VAC_GET(m, width, b.size.x);
    VAC_GET(m, height, b.size.y);
    b.repeat = enumValue(m.repeat(), 4, BackgroundRepeat::NoRepeat, "repeat");
    double opacity = 1.0;
    if (VAC_GET(m, opacity, opacity)) {
        if (opacity >= 0.0 && opacity <= 1.0) b.opacity = opacity;
        else report(Code::BadValue, "opacity", "opacity must be in [0, 1]");
    }
    b.hold = !m.no_hold();
    extras(m, b.extras, "color image position size repeat opacity hold");
}

void Decoder::cells(const pb::Layer& in, Layer& out) {
    const Color black;
    out.keyVertices.resize(static_cast<std::size_t>(in.key_vertices_size()));
    for (int i = 0; i < in.key_vertices_size() && !stopped_; ++i) {
        const pb::KeyVertex& m = in.key_vertices(i);
        KeyVertex& c = out.keyVertices[static_cast<std::size_t>(i)];
        enter(0, i, m);
        c.id = m.id();
        VAC_GET(m, time, c.time);
        VAC_GET(m, x, c.position.x);
        VAC_GET(m, y, c.position.y);
        color(m, c.color, black);
        extras(m, c.extras, kCellAttrs[0]);
    }
    out.keyEdges.resize(static_cast<std::size_t>(in.key_edges_size()));
    for (int i = 0; i < in.key_edges_size() && !stopped_; ++i) {
        const pb::KeyEdge& m = in.key_edges(i);
        KeyEdge& c = out.keyEdges[static_cast<std::size_t>(i)];
        enter(1, i, m);
        c.id = m.id();
        VAC_GET(m, time, c.time);
        c.closed = m.closed();
        c.start = m.start();
        c.end = m.end();
        id(c.start, "start");
        id(c.end, "end");
        curve(m, c.curve);
        color(m, c.color, black);
        extras(m, c.extras, kCellAttrs[c.closed ? 2 : 1]);
    }
    out.keyFaces.resize(static_cast<std::size_t>(in.key_faces_size()));
    for (int i = 0; i < in.key_faces_size() && !stopped_; ++i) {
        const pb::KeyFace& m = in.key_faces(i);
        KeyFace& c = out.keyFaces[static_cast<std::size_t>(i)];
        enter(2, i, m);
        c.id = m.id();
        VAC_GET(m, time, c.time);
        if (!limit(static_cast<std::uint64_t>(m.cycles_size()), lim_.maxListLength, Code::LimitCycleLength, "cycles", "cycles")) break;
        c.cycles.resize(static_cast<std::size_t>(m.cycles_size()));
        for (int j = 0; j < m.cycles_size() && !stopped_; ++j)
            cycle(m.cycles(j), c.cycles[static_cast<std::size_t>(j)], "cycles[" + std::to_string(j) + "]");
        c.winding = enumValue(m.winding(), 4, WindingRule::EvenOdd, "winding");
        color(m, c.color, black);
        extras(m, c.extras, kCellAttrs[3]);
    }
    out.inbetweenVertices.resize(static_cast<std::size_t>(in.inbetween_vertices_size()));
    for (int i = 0; i < in.inbetween_vertices_size() && !stopped_; ++i) {
        const pb::InbetweenVertex& m = in.inbetween_vertices(i);
        InbetweenVertex& c = out.inbetweenVertices[static_cast<std::size_t>(i)];
        enter(4, i, m);
        c.id = m.id();
        c.before = m.before();
        c.after = m.after();
        id(c.before, "before");
        id(c.after, "after");
        color(m, c.color, black);
        extras(m, c.extras, kCellAttrs[4]);
    }
    out.inbetweenEdges.resize(static_cast<std::size_t>(in.inbetween_edges_size()));
    for (int i = 0; i < in.inbetween_edges_size() && !stopped_; ++i) {
        const pb::InbetweenEdge& m = in.inbetween_edges(i);
        InbetweenEdge& c = out.inbetweenEdges[static_cast<std::size_t>(i)];
        enter(5, i, m);
        c.id = m.id();
        c.closed = m.closed();
        if (m.has_before_path()) path(m.before_path(), c.beforePath, "before_path");
        if (m.has_after_path()) path(m.after_path(), c.afterPath, "after_path");
        ids(m.start(), c.start.vertices, "start");
        ids(m.end(), c.end.vertices, "end");
        if (m.has_before_cycle()) cycle(m.before_cycle(), c.beforeCycle, "before_cycle");
        if (m.has_after_cycle()) cycle(m.after_cycle(), c.afterCycle, "after_cycle");
        color(m, c.color, black);
        extras(m, c.extras, kCellAttrs[c.closed ? 6 : 5]);
    }
    out.inbetweenFaces.resize(static_cast<std::size_t>(in.inbetween_faces_size()));
    for (int i = 0; i < in.inbetween_faces_size() && !stopped_; ++i) {
        const pb::InbetweenFace& m = in.inbetween_faces(i);
        InbetweenFace& c = out.inbetweenFaces[static_cast<std::size_t>(i)];
        enter(6, i, m);
        c.id = m.id();
        ids(m.before_faces(), c.beforeFaces, "before_faces");
        ids(m.after_faces(), c.afterFaces, "after_faces");
        if (!limit(static_cast<std::uint64_t>(m.cycles_size()), lim_.maxListLength, Code::LimitCycleLength, "cycles", "animated cycles")) break;
        c.cycles.resize(static_cast<std::size_t>(m.cycles_size()));
        for (int j = 0; j < m.cycles_size() && !stopped_; ++j) {
            const pb::AnimatedCycle& ac = m.cycles(j);
            std::string field = "cycles[" + std::to_string(j) + "]";
            unknownFields(ac, field.c_str());
            if (ac.nodes_size() % 7 != 0) {
                report(Code::BadField, field + ".nodes", "an animated cycle has 7 numbers per node; found " +
                                                             std::to_string(ac.nodes_size()));
                continue;
            }
            std::size_t count = static_cast<std::size_t>(ac.nodes_size() / 7);
            if (!limit(count, lim_.maxNodesPerCycle, Code::LimitNodes, field + ".nodes", "nodes")) break;
            auto& nodes = c.cycles[static_cast<std::size_t>(j)].nodes;
            nodes.resize(count);
            const std::uint32_t* v = ac.nodes().data();
            bool badLabel = false;
            for (std::size_t k = 0; k < count; ++k, v += 7) {
                AnimatedCycleNode& n = nodes[k];
                n.label = v[0];
                n.cell = v[1];
                n.orientation = v[2] <= 2 ? static_cast<Orientation>(v[2]) : Orientation::None;
                if (v[2] > 2) report(Code::BadField, field + ".nodes", "node " + std::to_string(k) + " has orientation " +
                                                                         std::to_string(v[2]) + " (0, 1 or 2)");
                n.previous = v[3] - 1u;
                n.next = v[4] - 1u;
                n.before = v[5] - 1u;
                n.after = v[6] - 1u;
                badLabel = badLabel || n.label > kMaxId || n.cell > kMaxId;
                for (NodeLabel l : {n.previous, n.next, n.before, n.after}) badLabel = badLabel || (l > kMaxId && l != kNullLabel);
            }
            if (badLabel) report(Code::BadId, field + ".nodes", "a node label or cell id is larger than 2147483647");
        }
        c.winding = enumValue(m.winding(), 4, WindingRule::EvenOdd, "winding");
        color(m, c.color, black);
        extras(m, c.extras, kCellAttrs[7]);
    }
}

void Decoder::order(const pb::Layer& in, Layer& out) {
    const int n = in.order_size();
    const bool explicitIndex = in.order_index_size() > 0;
    if (explicitIndex && in.order_index_size() != n) {
        report(Code::BadField, "order_index", "the depth order has " + std::to_string(n) + " kinds but " +
                                                   std::to_string(in.order_index_size()) + " indices");
        return;
    }
    std::uint32_t next[7] = {0, 0, 0, 0, 0, 0, 0};
    out.order.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        int k = in.order(i);
        if (k < 0 || k > 6 || k == 3) {
            report(Code::BadField, "order", "entry " + std::to_string(i) + " has cell kind " + std::to_string(k) +
                                                ", which the format does not define (dropped)");
            continue;
        }
        std::uint32_t index = explicitIndex ? in.order_index(i) : next[k]++;
        out.order.push_back(CellRef{static_cast<CellKind>(k), index});
    }
}

}  // namespace

void fromMessage(const pb::Document& in, DecodeContext& ctx) {
    Decoder(ctx).document(in);
}

}  // namespace vac::binary
