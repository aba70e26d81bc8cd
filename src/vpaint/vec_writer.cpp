// SPDX-License-Identifier: MIT
// The .vec exporter (appendix A.3), following the writer checklist of VPaint's format:
// version 1.6 (1.7 when the document needs what only 1.7 reads), playback, canvas, one
// <layer> with <background> and <objects> per layer, cells in depth order, integer frames,
// curves as xywdense(5 ...), rgba colours with integer channels, signed halfedges.
// Everything .vec cannot say is collected first; in strict mode any loss stops the export,
// otherwise it is approximated and listed in the report. Curves are written so that VPaint's
// load-time resampling keeps them as written (vec_curves.hpp).
#include <cmath>
#include <map>
#include <set>

#include "util/number.hpp"
#include "util/write_check.hpp"
#include "vpaint/vec_curves.hpp"
#include "vac/query.hpp"
#include "vac/vpaint.hpp"

namespace vac {

namespace {

using detail::appendNumber;
using detail::appendUnsigned;

constexpr double kStep = detail::kVecStep;

void escaped(std::string& out, std::string_view s) { detail::appendXmlAttribute(out, s); }

bool isFrame(double t) { return std::isfinite(t) && std::floor(t) == t && std::fabs(t) <= 2147483647.0; }

// Losses of one kind, with the cells concerned (the first few named in the report).
class LossLog {
public:
    void add(const std::string& kind, bool blocking, int layer, Id id) {
        Entry& e = entries_[kind];
        e.blocking |= blocking;
        if (e.subjects.size() < 8)
            e.subjects.push_back("layer " + std::to_string(layer) + " cell " + std::to_string(id));
        ++e.count;
    }
    void add(const std::string& kind, bool blocking) {
        Entry& e = entries_[kind];
        e.blocking |= blocking;
        ++e.count;
    }
    void flush(std::vector<std::string>& lost, std::vector<std::string>& blocking) const {
        for (const auto& [kind, e] : entries_) {
            std::string line = kind;
            if (!e.subjects.empty()) {
                line += " (";
                for (std::size_t i = 0; i < e.subjects.size(); ++i) line += (i ? ", " : "") + e.subjects[i];
                if (e.count > e.subjects.size())
                    line += ", and " + std::to_string(e.count - e.subjects.size()) + " more";
                line += ")";
            }
            (e.blocking ? blocking : lost).push_back(line);
        }
    }

private:
    struct Entry {
        bool blocking = false;
        std::uint64_t count = 0;
        std::vector<std::string> subjects;
    };
    std::map<std::string, Entry> entries_;
};

class Writer {
public:
    Writer(const Document& doc, const WriteOptions& opt, std::string& out, VecWriteReport& rep)
        : doc_(doc), opt_(opt), out_(out), rep_(rep) {}
    bool run();
    const std::string& error() const { return error_; }  // why run() wrote nothing

private:
    const Document& doc_;
    const WriteOptions& opt_;
    std::string error_;
    // Samples densifying may still add to this document (appendix A.3.4), so that an export
    // stays linear in the size of its input.
    double densifyBudget_ = 0.0;
    std::string& out_;
    VecWriteReport& rep_;
    LossLog lost_;   // content .vec cannot hold
    LossLog notes_;  // lossless changes, and what VPaint will do on load
    bool nonFinite_ = false;
    double maxMoved_ = 0.0;  // the farthest a curve sample moved (thinned curves)
    std::string where_;      // what is being written, for the error on a non-finite number
    std::string nonFiniteWhere_;
    void markNonFinite() {
        if (!nonFinite_) nonFiniteWhere_ = where_.empty() ? "document" : where_;
        nonFinite_ = true;
    }
    int layer_ = 0;
    std::set<std::string> written_;  // attribute names of the element being written

    // --- output helpers --------------------------------------------------------------------
    void line(int level) {
        out_ += '\n';
        out_.append(static_cast<std::size_t>(2 * level), ' ');
    }
    void open(int level, const char* name) {
        line(level);
        out_ += '<';
        out_ += name;
        written_.clear();
    }
    void attrStart(int level, const char* name) {
        written_.insert(name);
        line(level + 1);
        out_ += name;
        out_ += "=\"";
    }
    void attr(int level, const char* name, std::string_view v) {
        attrStart(level, name);
        escaped(out_, v);
        out_ += '"';
    }
    void number(double v) {
        if (!std::isfinite(v)) {
            markNonFinite();
            v = 0.0;
        }
        appendNumber(out_, v == 0.0 ? 0.0 : v);  // never "-0"
    }
    void attrNumber(int level, const char* name, double v) {
        attrStart(level, name);
        number(v);
        out_ += '"';
    }
    void attrPair(int level, const char* name, double a, double b) {
        attrStart(level, name);
        number(a);
        out_ += ' ';
        number(b);
        out_ += '"';
    }
    void attrId(int level, const char* name, Id v) {
        attrStart(level, name);
        appendUnsigned(out_, v);
        out_ += '"';
    }
    void frame(int level, double t, Id id) {
        long long f = 0;
        if (isFrame(t)) {
            f = static_cast<long long>(t);
        } else {
            lost_.add("key times that are not whole frames (rounded to the nearest frame)", true, layer_, id);
            if (std::isfinite(t)) f = std::llround(std::max(-2147483647.0, std::min(2147483647.0, t)));
            else markNonFinite();
        }
        if (f == 0) return;  // VPaint omits frame 0
        attrStart(level, "frame");
        out_ += std::to_string(f);
        out_ += '"';
    }
    void color(int level, const char* name, const Color& c, Id id, bool cell) {
        attrStart(level, name);
        out_ += "rgba(";
        const double ch[3] = {c.r, c.g, c.b};
        for (int k = 0; k < 3; ++k) {
            double v = ch[k];
            if (!std::isfinite(v)) markNonFinite();
            double r = std::isfinite(v) ? std::round(std::max(0.0, std::min(255.0, v))) : 0.0;
            if (r != v) {
                if (cell) lost_.add("colour channels that are not integers (rounded)", false, layer_, id);
                else lost_.add("background colour channels that are not integers (rounded)", false);
            }
            out_ += std::to_string(static_cast<int>(r));
            out_ += ',';
        }
        number(c.a);
        out_ += ")\"";
    }
    // Extras of an element: attributes (unless the name is taken) then end of the start tag.
    // Returns true when the element has children (kept elements) and needs an end tag.
    void extrasAttributes(int level, const Extras& x, Id id, bool cell) {
        for (const ExtraAttribute& a : x.attributes) {
            if (written_.count(a.name)) {
                if (cell)
                    lost_.add("kept attributes whose name .vec uses for something else (dropped)", false, layer_, id);
                else lost_.add("kept attributes whose name .vec uses for something else (dropped)", false);
                continue;
            }
            attr(level, a.name.c_str(), a.value);
        }
    }
    void close(int level, const char* name, const Extras& x) {
        if (x.elements.empty()) {
            out_ += "/>";
            return;
        }
        out_ += '>';
        for (const std::string& e : x.elements) {
            line(level + 1);
            out_ += e;
        }
        line(level);
        out_ += "</";
        out_ += name;
        out_ += '>';
    }
    void halfedges(const std::vector<Halfedge>& hs) {
        for (std::size_t i = 0; i < hs.size(); ++i) {
            if (i) out_ += ' ';
            appendUnsigned(out_, hs[i].edge);
            out_ += hs[i].forward ? '+' : '-';
        }
    }
    void cycle(const Cycle& c) {
        out_ += '[';
        if (c.isVertex()) appendUnsigned(out_, c.vertex);
        else halfedges(c.halfedges);
        out_ += ']';
    }
    void path(const Path& p) {
        out_ += '[';
        if (p.isVertex()) appendUnsigned(out_, p.vertex);
        else halfedges(p.halfedges);
        out_ += ']';
    }
    void idList(const std::vector<Id>& ids, bool brackets) {
        if (brackets) out_ += '[';
        for (std::size_t i = 0; i < ids.size(); ++i) {
            if (i) out_ += ' ';
            appendUnsigned(out_, ids[i]);
        }
        if (brackets) out_ += ']';
    }
    void label(NodeLabel l, bool nullable, Id face) {
        if (l == kNullLabel) {
            if (!nullable)
                lost_.add("animated-cycle nodes without previous or next (VPaint cannot draw them)", true, layer_,
                          face);
            out_ += '_';
            return;
        }
        if (l > kMaxId) lost_.add("node labels beyond 2147483647 (VPaint cannot read them)", true, layer_, face);
        appendUnsigned(out_, l);
    }

    void playback();
    void canvas();
    void layer(const Layer& l);
    void cell(const Layer& l, const IdIndex& index, CellRef r);
    template <class C, class Body>
    void element(const char* name, const C& c, Body&& body);
    void winding(WindingRule w, Id id);
    template <class Value>
    void cellAttr(const char* name, Value&& value);
    void quotedList(const char* name, const std::vector<Id>& ids, bool brackets);
    void inbetweenEdge(const InbetweenEdge& c);
    void curve(const KeyEdge& e, const Layer& l, const IdIndex& index);
    void animatedCycles(const InbetweenFace& f, const IdIndex& index);
    std::string chooseVersion();
};

std::string Writer::chooseVersion() {
    std::vector<std::string> why;
    if (doc_.layers.size() > 1) why.push_back(std::to_string(doc_.layers.size()) + " layers");
    bool hidden = false, emptyFaces = false;
    for (const Layer& l : doc_.layers) {
        hidden |= !l.visible;
        for (const InbetweenFace& f : l.inbetweenFaces) emptyFaces |= f.beforeFaces.empty() || f.afterFaces.empty();
    }
    if (hidden) why.push_back("a hidden layer");
    if (emptyFaces) why.push_back("an inbetween face without before or after faces");
    if (why.empty()) return "1.6";
    std::string s = "written as .vec 1.7 for ";
    for (std::size_t i = 0; i < why.size(); ++i) s += (i ? ", " : "") + why[i];
    rep_.notes.push_back(s + ": VPaint 1.6 refuses 1.7 files; 1.7 and later read it");
    return "1.7";
}

bool Writer::run() {
    rep_ = VecWriteReport{};
    rep_.version = chooseVersion();
    densifyBudget_ = 1e4;
    for (const Layer& l : doc_.layers)
        for (const KeyEdge& e : l.keyEdges) densifyBudget_ += 64.0 * static_cast<double>(e.curve.size());
    out_.clear();
    out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- Written by libvac -->\n";
    open(0, "vec");
    attr(0, "version", rep_.version);
    extrasAttributes(0, doc_.extras, 0, false);
    out_ += '>';
    playback();
    canvas();
    for (std::size_t i = 0; i < doc_.layers.size(); ++i) {
        layer_ = static_cast<int>(i);
        layer(doc_.layers[i]);
    }
    for (const std::string& e : doc_.extras.elements) {
        line(1);
        out_ += e;
    }
    out_ += "\n</vec>\n";
    if (!doc_.meta.empty()) lost_.add("meta entries (.vec has no place for them)", false);
    if (doc_.layers.empty()) notes_.add("no layer: VPaint opens an empty document", false);

    std::vector<std::string> blocking;
    lost_.flush(rep_.lost, blocking);
    std::vector<std::string> ignored;
    notes_.flush(rep_.notes, ignored);
    if (maxMoved_ > 0) {
        std::string m;
        appendNumber(m, maxMoved_);
        rep_.lost.push_back("thinned curves moved by at most " + m + " units");
    }
    if (nonFinite_) {
        error_ = "the document holds numbers that are not finite (" + nonFiniteWhere_ + "); .vec cannot hold them";
    } else if ((!blocking.empty() || !rep_.lost.empty()) && !opt_.lossy) {
        // Strict: nothing is lost or approximated without the caller asking (A.3.2).
        error_ = "the document cannot be written as .vec without losing or changing content:";
        for (const std::string& b : blocking) error_ += "\n  " + b;
        for (const std::string& b : rep_.lost) error_ += "\n  " + b;
        error_ += "\n(export with lossy = true, vac-convert --lossy, to approximate and list the losses)";
        rep_.lost.clear();
    } else {
        for (std::string& b : blocking) rep_.lost.push_back(std::move(b));
        return true;
    }
    out_.clear();
    return false;
}

void Writer::playback() {
    where_ = "playback";
    Playback p;
    if (doc_.playback) {
        p = *doc_.playback;
    } else {
        // No playback settings: the range of the key times, 24 fps.
        double lo = 0.0, hi = 0.0;
        bool any = false;
        for (const Layer& l : doc_.layers)
            for (double t : keyTimes(l)) {
                lo = any ? std::min(lo, t) : t;
                hi = any ? std::max(hi, t) : t;
                any = true;
            }
        p.start = std::floor(lo);
        p.end = std::ceil(hi);
        notes_.add("no playback settings: frames " + std::to_string(static_cast<long long>(p.start)) + " to " +
                       std::to_string(static_cast<long long>(p.end)) + " at 24 fps written",
                   false);
    }
    auto frameOf = [&](double t) {
        if (!isFrame(t)) {
            lost_.add("playback start or end not on a whole frame (rounded)", false);
            return std::isfinite(t) ? std::llround(std::max(-2147483647.0, std::min(2147483647.0, t))) : 0LL;
        }
        return static_cast<long long>(t);
    };
    open(1, "playback");
    attrStart(1, "framerange");
    out_ += std::to_string(frameOf(p.start)) + " " + std::to_string(frameOf(p.end)) + "\"";
    long long fps = 24;
    if (isFrame(p.fps) && p.fps >= 1.0) {
        fps = static_cast<long long>(p.fps);
    } else {
        lost_.add("a frame rate that is not a whole number of at least 1 (rounded)", false);
        fps = std::isfinite(p.fps) ? std::max(1LL, std::llround(std::min(p.fps, 1e6))) : 24;
    }
    attrStart(1, "fps");
    out_ += std::to_string(fps) + "\"";
    attr(1, "subframeinbetweening", p.subframes ? "on" : "off");
    static const char* const modes[] = {"normal", "loop", "bounce"};
    attr(1, "playmode", modes[static_cast<int>(p.mode)]);
    extrasAttributes(1, p.extras, 0, false);
    close(1, "playback", p.extras);
}

void Writer::canvas() {
    where_ = "canvas";
    Canvas c{0.0, 0.0, 1280.0, 720.0, {}};
    if (doc_.canvas) c = *doc_.canvas;
    else notes_.add("no canvas: VPaint's default 0 0 1280 720 written", false);
    open(1, "canvas");
    attrPair(1, "position", c.x, c.y);
    attrPair(1, "size", c.width, c.height);
    extrasAttributes(1, c.extras, 0, false);
    close(1, "canvas", c.extras);
}

void Writer::layer(const Layer& l) {
    IdIndex index(l);
    where_ = "layer " + std::to_string(layer_);
    open(1, "layer");
    if (!l.name.empty()) attr(1, "name", l.name);
    if (!l.visible) attr(1, "visible", "false");
    extrasAttributes(1, l.extras, 0, false);
    out_ += '>';
    if (l.background) {
        const Background& b = *l.background;
        static const char* const repeats[] = {"norepeat", "repeatx", "repeaty", "repeat"};
        open(2, "background");
        color(2, "color", b.color, 0, false);
        attr(2, "image", b.image);
        attrPair(2, "position", b.position.x, b.position.y);
        if (b.cover) attr(2, "size", "cover");
        else attrPair(2, "size", b.size.x, b.size.y);
        attr(2, "repeat", repeats[static_cast<int>(b.repeat)]);
        attrNumber(2, "opacity", b.opacity);
        attr(2, "hold", b.hold ? "yes" : "no");
        extrasAttributes(2, b.extras, 0, false);
        close(2, "background", b.extras);
    }
    line(2);
    out_ += "<objects>";
    for (CellRef r : l.order)
        if (l.contains(r)) cell(l, index, r);
    line(2);
    out_ += "</objects>";
    for (const std::string& e : l.extras.elements) {
        line(2);
        out_ += e;
    }
    line(1);
    out_ += "</layer>";
    for (const auto& [id, ref] : index.duplicates()) {
        (void)ref;
        notes_.add("duplicate ids (VPaint mixes such cells up)", false, layer_, id);
    }
}

void Writer::curve(const KeyEdge& e, const Layer& l, const IdIndex& index) {
    std::vector<Sample> c = e.curve;
    if (e.closed && !c.empty() && (c.front().x != c.back().x || c.front().y != c.back().y)) {
        Sample first = c.front();
        c.push_back(first);
        notes_.add("closed curves whose first sample was repeated at the end (VPaint needs it)", false, layer_, e.id);
    }
    if (!e.closed && c.size() >= 1) {
        auto at = [&](Id v, Vec2& p) {
            std::optional<CellRef> r = index.find(v);
            if (!r || r->kind != CellKind::KeyVertex) return false;
            p = l.keyVertices[r->index].position;
            return true;
        };
        Vec2 ps, pe;
        if (at(e.start, ps) && at(e.end, pe) &&
            (c.front().x != ps.x || c.front().y != ps.y || c.back().x != pe.x || c.back().y != pe.y))
            notes_.add("open curves that do not end on their vertices (VPaint warps them onto the vertices on load)",
                       false, layer_, e.id);
    }
    // Curves VPaint keeps as written (A.3.4.2). Splitting long segments could multiply the
    // size of a document without bound: a curve that needs more samples than the document's
    // budget has left is written as it is.
    double added = 0.0;
    for (std::size_t k = 1; opt_.densify && k < c.size(); ++k) {
        double len = std::hypot(c[k].x - c[k - 1].x, c[k].y - c[k - 1].y);
        added += len > kStep ? (std::isfinite(len) ? std::ceil(len / kStep) - 1.0 : 1e300) : 0.0;
    }
    if (added > densifyBudget_) {
        notes_.add("curves too long to be given extra samples (VPaint will resample them)", false, layer_, e.id);
    } else if (opt_.densify && c.size() >= 2) {
        densifyBudget_ -= added;
        detail::StableCurve st = detail::makeVpaintStable(c, e.closed);
        if (st.split)
            notes_.add("curves given extra samples on their straight segments, so that VPaint's resampling keeps them",
                       false, layer_, e.id);
        if (st.thinned) {
            maxMoved_ = std::max(maxMoved_, st.moved);
            lost_.add(
                "curves with samples closer than 2.5 (half VPaint's step), which VPaint drops on load: "
                "written without them, so that VPaint keeps the curve as written",
                false, layer_, e.id);
        }
        c = std::move(st.samples);
    }
    if (c.empty())
        notes_.add("curves without samples (VPaint draws a zero-width segment or nothing)", false, layer_, e.id);
    attrStart(3, "curve");
    out_ += "xywdense(5";
    for (const Sample& s : c) {
        out_ += ' ';
        number(s.x);
        out_ += ',';
        number(s.y);
        out_ += ',';
        number(s.width);
    }
    out_ += ")\"";
}

void Writer::animatedCycles(const InbetweenFace& f, const IdIndex& index) {
    attrStart(3, "cycles");
    for (std::size_t c = 0; c < f.cycles.size(); ++c) {
        if (c) out_ += ' ';
        out_ += '[';
        const AnimatedCycle& ac = f.cycles[c];
        if (!ac.nodes.empty() && ac.nodes.front().before != kNullLabel)
            notes_.add(
                "animated cycles whose first node has a 'before' (VPaint 1.6/1.7 then start from the earliest node)",
                false, layer_, f.id);
        for (std::size_t i = 0; i < ac.nodes.size(); ++i) {
            const AnimatedCycleNode& n = ac.nodes[i];
            if (i) out_ += ' ';
            label(n.label, false, f.id);
            out_ += ":(";
            appendUnsigned(out_, n.cell);
            std::optional<CellRef> r = index.find(n.cell);
            bool edge = r && spatialDimension(r->kind) == 1;
            if (edge) {
                if (n.orientation == Orientation::None)
                    lost_.add("edge nodes without orientation (written as '+')", false, layer_, f.id);
                out_ += n.orientation == Orientation::Backward ? '-' : '+';
            } else if (n.orientation != Orientation::None) {
                lost_.add("vertex nodes with an orientation (dropped: VPaint ignores it)", false, layer_, f.id);
            }
            out_ += ',';
            label(n.previous, false, f.id);
            out_ += ',';
            label(n.next, false, f.id);
            out_ += ',';
            label(n.before, true, f.id);
            out_ += ',';
            label(n.after, true, f.id);
            out_ += ')';
        }
        if (ac.nodes.empty())
            notes_.add("animated cycles without nodes (VPaint 1.6 crashes on them)", false, layer_, f.id);
        out_ += ']';
    }
    out_ += '"';
}

// The start tag and id of a cell element, `body` (its own attributes), then the colour, kept
// content and the end of the element: the same frame for every cell type.
template <class C, class Body>
void Writer::element(const char* name, const C& c, Body&& body) {
    open(3, name);
    attrId(3, "id", c.id);
    body();
    color(3, "color", c.color, c.id, true);
    extrasAttributes(3, c.extras, c.id, true);
    close(3, name, c.extras);
}

void Writer::winding(WindingRule w, Id id) {
    if (w != WindingRule::EvenOdd)
        lost_.add("winding rules other than even-odd (VPaint fills with even-odd)", true, layer_, id);
}

// An attribute of a cell whose value `value` writes.
template <class Value>
void Writer::cellAttr(const char* name, Value&& value) {
    attrStart(3, name);
    value();
    out_ += '"';
}

void Writer::quotedList(const char* name, const std::vector<Id>& ids, bool brackets) {
    cellAttr(name, [&] { idList(ids, brackets); });
}

void Writer::inbetweenEdge(const InbetweenEdge& c) {
    if (c.closed) {
        if (c.beforeCycle.s0 != 0.0)
            lost_.add("starting points of before cycles of inbetween edges (.vec stores only the after cycle's)", true,
                      layer_, c.id);
        cellAttr("beforecycle", [&] { cycle(c.beforeCycle); });
        cellAttr("aftercycle", [&] { cycle(c.afterCycle); });
        if (c.afterCycle.s0 != 0.0) attrNumber(3, "cycleoffset", c.afterCycle.s0);
        return;
    }
    cellAttr("beforepath", [&] { path(c.beforePath); });
    cellAttr("afterpath", [&] { path(c.afterPath); });
    quotedList("startanimatedvertex", c.start.vertices, true);
    quotedList("endanimatedvertex", c.end.vertices, true);
}

void Writer::cell(const Layer& l, const IdIndex& index, CellRef r) {
    where_ = "layer " + std::to_string(layer_) + ", cell " + std::to_string(l.idOf(r));
    if (l.idOf(r) >= 16384)
        notes_.add("ids of 16384 or more (VPaint loads them, but its mouse picking confuses them)", false, layer_,
                   l.idOf(r));
    switch (r.kind) {
        case CellKind::KeyVertex: {
            const KeyVertex& c = l.keyVertices[r.index];
            element("vertex", c, [&] {
                frame(3, c.time, c.id);
                attrPair(3, "position", c.position.x, c.position.y);
            });
            return;
        }
        case CellKind::KeyEdge: {
            const KeyEdge& c = l.keyEdges[r.index];
            element("edge", c, [&] {
                frame(3, c.time, c.id);
                if (!c.closed) {
                    attrId(3, "startvertex", c.start);
                    attrId(3, "endvertex", c.end);
                }
                curve(c, l, index);
            });
            return;
        }
        case CellKind::KeyFace: {
            const KeyFace& c = l.keyFaces[r.index];
            winding(c.winding, c.id);
            for (const Cycle& cy : c.cycles)
                if (cy.s0 != 0.0)
                    notes_.add("starting points of key-face cycles (dropped: they do not change the fill)", false,
                               layer_, c.id);
            element("face", c, [&] {
                frame(3, c.time, c.id);
                cellAttr("cycles", [&] {
                    for (std::size_t i = 0; i < c.cycles.size(); ++i) {
                        if (i) out_ += ' ';
                        cycle(c.cycles[i]);
                    }
                });
            });
            return;
        }
        case CellKind::InbetweenVertex: {
            const InbetweenVertex& c = l.inbetweenVertices[r.index];
            element("inbetweenvertex", c, [&] {
                attrId(3, "beforevertex", c.before);
                attrId(3, "aftervertex", c.after);
            });
            return;
        }
        case CellKind::InbetweenEdge: {
            const InbetweenEdge& c = l.inbetweenEdges[r.index];
            element("inbetweenedge", c, [&] { inbetweenEdge(c); });
            return;
        }
        case CellKind::InbetweenFace: {
            const InbetweenFace& c = l.inbetweenFaces[r.index];
            winding(c.winding, c.id);
            element("inbetweenface", c, [&] {
                animatedCycles(c, index);
                quotedList("beforefaces", c.beforeFaces, false);
                quotedList("afterfaces", c.afterFaces, false);
            });
            return;
        }
    }
}

}  // namespace

WriteResult writeVec(const Document& doc, const WriteOptions& options, std::string& out, VecWriteReport* report) {
    VecWriteReport own;
    out.clear();
    detail::AppendGuard guard(out);  // out is empty: a std::bad_alloc leaves it so
    Writer w(doc, options, out, report ? *report : own);
    WriteResult r;
    if (!w.run()) r.fail(Code::UnwritableValue, w.error());
    guard.done();
    return r;
}

}  // namespace vac
