// SPDX-License-Identifier: MIT
// The canonical XML writer (spec 7.10): fixed element and attribute order, defaults
// omitted, shortest round-trip numbers, one element per line.
#include "util/number.hpp"
#include "util/write_check.hpp"
#include "vac/query.hpp"
#include "vac/xml.hpp"
#include "xml/syntax.hpp"

namespace vac {

namespace {

using detail::appendNumber;
using detail::appendUnsigned;

void escaped(std::string& out, std::string_view s) { detail::appendXmlAttribute(out, s); }

class Writer {
public:
    explicit Writer(std::string& out) : out_(out) {}

    void document(const Document& doc);

private:
    std::string& out_;

    void indent(int level) { out_.append(static_cast<std::size_t>(2 * level), ' '); }
    void open(int level, const char* name) {
        indent(level);
        out_ += '<';
        out_ += name;
    }
    void attrStart(const char* name) {
        out_ += ' ';
        out_ += name;
        out_ += "=\"";
    }
    void attrEnd() { out_ += '"'; }
    void attr(const char* name, std::string_view value) {
        attrStart(name);
        escaped(out_, value);
        attrEnd();
    }
    void attr(const char* name, double v) {
        attrStart(name);
        appendNumber(out_, v);
        attrEnd();
    }
    void attrId(const char* name, Id v) {
        attrStart(name);
        appendUnsigned(out_, v);
        attrEnd();
    }
    void attrVec2(const char* name, Vec2 v) {
        attrStart(name);
        appendNumber(out_, v.x);
        out_ += ' ';
        appendNumber(out_, v.y);
        attrEnd();
    }
    void attrColor(const char* name, const Color& c, const Color& def) {
        if (c == def) return;
        attrStart(name);
        xml::writeColor(out_, c);
        attrEnd();
    }
    template <class F>
    void attrWith(const char* name, F&& f) {
        attrStart(name);
        f();
        attrEnd();
    }
    // Closes the start tag: extras attributes, then either "/>" or children + end tag.
    void close(int level, const char* name, const Extras& extras) {
        for (const ExtraAttribute& a : extras.attributes) {
            out_ += ' ';
            out_ += a.name;
            out_ += "=\"";
            escaped(out_, a.value);
            out_ += '"';
        }
        if (extras.elements.empty()) {
            out_ += "/>\n";
            return;
        }
        out_ += ">\n";
        for (const std::string& e : extras.elements) {
            indent(level + 1);
            out_ += e;
            out_ += '\n';
        }
        indent(level);
        out_ += "</";
        out_ += name;
        out_ += ">\n";
    }
    void winding(WindingRule w) {
        static const char* const names[] = {"evenodd", "nonzero", "positive", "negative"};
        if (w != WindingRule::EvenOdd) attr("winding", names[static_cast<int>(w)]);
    }

    void layer(const Layer& l);
    void cell(const Layer& l, CellRef r);
};

void Writer::document(const Document& doc) {
    out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<vac version=\"";
    appendUnsigned(out_, doc.versionMajor);
    out_ += '.';
    appendUnsigned(out_, doc.versionMinor);
    out_ += '"';
    for (const ExtraAttribute& a : doc.extras.attributes) attr(a.name.c_str(), a.value);
    out_ += ">\n";
    for (const MetaEntry& m : doc.meta) {
        open(1, "meta");
        attr("key", m.key);
        attr("value", m.value);
        out_ += "/>\n";
    }
    if (doc.playback) {
        const Playback& p = *doc.playback;
        static const char* const modes[] = {"normal", "loop", "bounce"};
        open(1, "playback");
        attr("start", p.start);
        attr("end", p.end);
        attr("fps", p.fps);
        if (p.mode != PlayMode::Normal) attr("mode", modes[static_cast<int>(p.mode)]);
        if (p.subframes) attr("subframes", "true");
        close(1, "playback", p.extras);
    }
    if (doc.canvas) {
        const Canvas& c = *doc.canvas;
        open(1, "canvas");
        attr("x", c.x);
        attr("y", c.y);
        attr("width", c.width);
        attr("height", c.height);
        close(1, "canvas", c.extras);
    }
    for (const Layer& l : doc.layers) layer(l);
    for (const std::string& e : doc.extras.elements) {
        indent(1);
        out_ += e;
        out_ += '\n';
    }
    out_ += "</vac>\n";
}

void Writer::layer(const Layer& l) {
    open(1, "layer");
    if (!l.name.empty()) attr("name", l.name);
    if (!l.visible) attr("visible", "false");
    for (const ExtraAttribute& a : l.extras.attributes) attr(a.name.c_str(), a.value);
    out_ += ">\n";
    if (l.background) {
        const Background& b = *l.background;
        static const char* const repeats[] = {"norepeat", "repeatx", "repeaty", "repeat"};
        const Background def;
        open(2, "background");
        attrColor("color", b.color, def.color);
        if (!b.image.empty()) attr("image", b.image);
        if (!(b.position == def.position)) attrVec2("position", b.position);
        if (!b.cover) attrVec2("size", b.size);
        if (b.repeat != BackgroundRepeat::NoRepeat) attr("repeat", repeats[static_cast<int>(b.repeat)]);
        if (!sameBits(b.opacity, 1.0)) attr("opacity", b.opacity);
        if (!b.hold) attr("hold", "false");
        close(2, "background", b.extras);
    }
    // checkWritable() has refused an order that does not list every cell once.
    for (CellRef r : l.order) cell(l, r);
    for (const std::string& e : l.extras.elements) {
        indent(2);
        out_ += e;
        out_ += '\n';
    }
    indent(1);
    out_ += "</layer>\n";
}

void Writer::cell(const Layer& l, CellRef r) {
    const Color black;
    const char* name = cellTypeName(l.typeOf(r));
    open(2, name);
    switch (r.kind) {
        case CellKind::KeyVertex: {
            const KeyVertex& c = l.keyVertices[r.index];
            attrId("id", c.id);
            attr("time", c.time);
            attrVec2("position", c.position);
            attrColor("color", c.color, black);
            close(2, name, c.extras);
            return;
        }
        case CellKind::KeyEdge: {
            const KeyEdge& c = l.keyEdges[r.index];
            attrId("id", c.id);
            attr("time", c.time);
            if (!c.closed) {
                attrId("start", c.start);
                attrId("end", c.end);
            }
            attrWith("curve", [&] { xml::writeCurve(out_, c.curve); });
            attrColor("color", c.color, black);
            close(2, name, c.extras);
            return;
        }
        case CellKind::KeyFace: {
            const KeyFace& c = l.keyFaces[r.index];
            attrId("id", c.id);
            attr("time", c.time);
            if (!c.cycles.empty()) attrWith("cycles", [&] { xml::writeCycleList(out_, c.cycles); });
            winding(c.winding);
            attrColor("color", c.color, black);
            close(2, name, c.extras);
            return;
        }
        case CellKind::InbetweenVertex: {
            const InbetweenVertex& c = l.inbetweenVertices[r.index];
            attrId("id", c.id);
            attrId("before", c.before);
            attrId("after", c.after);
            attrColor("color", c.color, black);
            close(2, name, c.extras);
            return;
        }
        case CellKind::InbetweenEdge: {
            const InbetweenEdge& c = l.inbetweenEdges[r.index];
            attrId("id", c.id);
            if (c.closed) {
                attrWith("before", [&] { xml::writeCycle(out_, c.beforeCycle); });
                attrWith("after", [&] { xml::writeCycle(out_, c.afterCycle); });
            } else {
                attrWith("before", [&] { xml::writePath(out_, c.beforePath); });
                attrWith("after", [&] { xml::writePath(out_, c.afterPath); });
                attrWith("start", [&] { xml::writeIdList(out_, c.start.vertices); });
                attrWith("end", [&] { xml::writeIdList(out_, c.end.vertices); });
            }
            attrColor("color", c.color, black);
            close(2, name, c.extras);
            return;
        }
        case CellKind::InbetweenFace: {
            const InbetweenFace& c = l.inbetweenFaces[r.index];
            attrId("id", c.id);
            if (!c.beforeFaces.empty()) attrWith("before", [&] { xml::writeIdList(out_, c.beforeFaces); });
            if (!c.afterFaces.empty()) attrWith("after", [&] { xml::writeIdList(out_, c.afterFaces); });
            if (!c.cycles.empty()) attrWith("cycles", [&] { xml::writeAnimatedCycleList(out_, c.cycles); });
            winding(c.winding);
            attrColor("color", c.color, black);
            close(2, name, c.extras);
            return;
        }
    }
}

// Rough output size, so that the string grows once: about 24 bytes per sample.
std::size_t estimateSize(const Document& doc) {
    std::size_t n = 256;
    for (const Layer& l : doc.layers) {
        n += 96 * l.order.size();
        for (const KeyEdge& e : l.keyEdges) n += 24 * e.curve.size();
    }
    return n;
}

}  // namespace

WriteResult writeXml(const Document& doc, std::string& out) {
    WriteResult result;
    if (!detail::checkWritable(doc, detail::WriteRules{}, result)) return result;
    detail::AppendGuard guard(out);
    out.reserve(out.size() + estimateSize(doc));
    Writer(out).document(doc);
    guard.done();
    return result;
}

}  // namespace vac
