// SPDX-License-Identifier: MIT
// The .vec importer (appendix A.2). pugixml parses in place; one walk over the DOM converts
// every attribute with VPaint's own value syntaxes (vec_syntax.hpp) and our locale-free
// number parsing; a second pass per layer does what VPaint does once all ids are known
// (warping open-edge curves onto their vertices, resolving the orientation of
// animated-cycle nodes). Both the 1.0 syntax and the 1.6/1.7 syntax are read in any file;
// the one the declared version's VPaint would not read is reported as VEC_FRAGILE_SYNTAX.
#include <cstdlib>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <set>
#include <sstream>

#include <pugixml.hpp>

#include "util/cell_scratch.hpp"
#include "util/number.hpp"
#include "util/utf8.hpp"
#include "vac/builder.hpp"
#include "vac/query.hpp"
#include "vac/vpaint.hpp"
#include "vpaint/vec_syntax.hpp"
#include "xml/dom_checks.hpp"

namespace vac {

namespace {

using vec::Issues;

constexpr std::uint32_t kNewestMinor = 7;  // .vec 1.7 is the newest format we know

// a == b (inline: element and attribute names are short, and compared per cell).
bool eq(const char* a, const char* b) {
    for (; *a == *b; ++a, ++b)
        if (!*a) return true;
    return false;
}

std::string_view sv(pugi::xml_attribute a) { return std::string_view(a.value(), std::strlen(a.value())); }

// The .vec element of each storage kind, in kind order (vac/cells.def); None: not a cell.
enum class VecCell { Vertex, Edge, Face, InbetweenVertex, InbetweenEdge, InbetweenFace, None };

VecCell vecCellOf(const char* name) {
    static const char* const names[] = {
#define VAC_CELL_KIND(Kind, member, Spatial, Temporal, vecName, pbField, pbNumber, pbMessage) vecName,
#include "vac/cells.def"
    };
    for (int i = 0; i < 6; ++i)
        if (name[0] == names[i][0] && eq(name, names[i])) return static_cast<VecCell>(i);
    return VecCell::None;
}
CellKind kindOf(VecCell c) { return kCellKinds[static_cast<int>(c)]; }

// What a cell element is once its attributes say whether an edge is closed: the attributes
// it may have and needs depend on it.
enum class Shape : std::uint8_t {
    Vertex,
    OpenEdge,
    ClosedEdge,
    Face,
    InbetweenVertex,
    InbetweenOpenEdge,
    InbetweenClosedEdge,
    InbetweenFace
};
constexpr unsigned shapeBit(Shape s) { return 1u << static_cast<unsigned>(s); }
constexpr unsigned kEdgeShapes = shapeBit(Shape::OpenEdge) | shapeBit(Shape::ClosedEdge);
constexpr unsigned kKeyShapes = shapeBit(Shape::Vertex) | kEdgeShapes | shapeBit(Shape::Face);
constexpr unsigned kAllShapes = 0xFF;

Cycle toCycle(vec::KeyList&& k) {
    Cycle c;
    c.halfedges = std::move(k.halfedges);
    c.vertex = k.vertexId;
    return c;
}

// One cell element being read: what its attributes fill besides the cell itself.
struct CellRead {
    CellRead(pugi::xml_node element, Layer& l, Shape s, std::vector<Id>& ids)
        : n(element), layer(l), shape(s), cells(ids) {
        cells.clear();
    }
    pugi::xml_node n;
    Layer& layer;
    Shape shape;
    Id id = 0;
    std::vector<Id>& cells;  // the cell's id for diagnostics (the reader's, reused)
    double time = 0.0;
    Color color;
    Extras extras;
    std::uint64_t curveOffset = 0;
};

class Reader;
// One attribute of the cell table (Reader::kCellAttributes).
struct CellAttribute {
    const char* name;
    unsigned shapes;  // the shapes on which it means something
    void (Reader::*read)(CellRead&, pugi::xml_attribute);
    unsigned required;  // the shapes that need it
    const char* why;    // why they need it
};

// An animated-cycle node whose orientation depends on the kind of its cell, known only once
// the whole layer is read.
struct PendingNode {
    std::uint32_t face, cycle, node;
    bool hasSign;
    std::uint64_t offset;
};

class Reader {
public:
    Reader(const char* base, std::size_t size, const ReadOptions& options, Diagnostics& diags, ReadResult& result,
           VecFileInfo& info)
        : base_(base), size_(size), opt_(options), diags_(diags), res_(result), info_(info) {}

    void run(pugi::xml_document& dom);

    // The attributes of cell elements, and the one of `name` for `shape` (or the table's size).
    static const CellAttribute kCellAttributes[];
    static std::size_t findCellAttribute(const char* name, Shape shape);

private:
    const char* base_;
    std::size_t size_;
    const ReadOptions& opt_;
    Diagnostics& diags_;
    ReadResult& res_;
    VecFileInfo& info_;
    bool v10_ = false;                    // the file declares format 1.0
    std::uint32_t minor_ = kNewestMinor;  // the VPaint 1.x whose reading the file asks for
    bool stopped_ = false;                // a Fatal diagnostic: stop reading
    int layer_ = -1;
    std::string path_;
    std::vector<PendingNode> pending_;
    std::vector<std::uint64_t> edgeCurveOffsets_;  // per key edge of the current layer
    std::set<std::string> offDialectSeen_;
    std::optional<LayerBuilder> builder_;  // of the layer being read
    // Reused: readCell resets only the cell it reads.
    detail::CellScratch scratch_;
    std::vector<Id> cellIds_;

    // --- locations and reports -----------------------------------------------------------
    std::uint64_t nodeOffset(pugi::xml_node n) const {
        std::ptrdiff_t o = n.offset_debug();
        return o <= 0 ? kNoOffset : static_cast<std::uint64_t>(o - 1);
    }
    std::uint64_t attrOffset(pugi::xml_node n, pugi::xml_attribute a, std::size_t within = 0) const {
        const char* v = a.value();
        if (v >= base_ && v <= base_ + size_) return static_cast<std::uint64_t>(v - base_) + within;
        return nodeOffset(n);
    }
    Location at(std::uint64_t offset, std::string path) const {
        Location l = res_.sourceMap.locateOffset(offset);
        l.path = std::move(path);
        return l;
    }
    Location atNode(pugi::xml_node n) const { return at(nodeOffset(n), path_); }
    Location atAttr(pugi::xml_node n, pugi::xml_attribute a, std::size_t within = 0) const {
        return at(attrOffset(n, a, within), path_ + "/@" + a.name());
    }
    void report(Code code, std::string msg, Location loc, std::vector<Id> cells = {}) {
        Diagnostic d;
        d.code = code;
        d.severity = codeInfo(code).severity;
        d.message = std::move(msg);
        d.location = std::move(loc);
        d.layer = layer_;
        d.cells = std::move(cells);
        if (d.severity == Severity::Fatal) {
            stopped_ = true;
            if (res_.status == ReadStatus::Ok) res_.status = ReadStatus::LimitExceeded;
        }
        diags_.add(std::move(d));
    }
    // Reports the problems of one attribute value; true when the value is usable.
    bool issues(pugi::xml_node n, pugi::xml_attribute a, const Issues& is, const std::vector<Id>& cells) {
        for (const vec::Issue& i : is.list)
            report(i.code, std::string("attribute '") + a.name() + "': " + i.message, atAttr(n, a, i.offset), cells);
        return !is.failed;
    }
    void missing(pugi::xml_node n, const char* attr, const std::vector<Id>& cells, const char* why) {
        report(Code::MissingAttribute,
               std::string("<") + n.name() + "> requires attribute '" + attr + "' (" + why + ")", atNode(n), cells);
    }
    void offDialect(pugi::xml_node n, pugi::xml_attribute a, const char* what, const std::vector<Id>& cells = {}) {
        std::string subject = a && std::strcmp(what, "value") == 0 ? std::string("attribute '") + a.name() + "'" : what;
        // Once per kind and document: a file in the other dialect would repeat it per cell.
        if (!offDialectSeen_.insert(subject).second) return;
        report(Code::VecFragileSyntax,
               subject + (v10_ ? " is 1.6 syntax in a 1.0 file" : " is 1.0 syntax in a file that is not 1.0") +
                   ": read here, but the VPaint of the declared version does not read it this way (reported once)",
               a ? atAttr(n, a) : atNode(n), cells);
    }

    // --- unknown content -----------------------------------------------------------------
    // Content kept under a name the .vac XML encoding gives a meaning at that place would turn
    // into a .vac cell or attribute (or repeat one) when the document is written as .vac: it
    // is dropped instead (reported like any dropped content).
    static bool vacMeaning(std::string_view element, std::string_view name, bool isElement) {
        static const std::string_view elements[] = {"vac",
                                                    "meta",
                                                    "playback",
                                                    "canvas",
                                                    "layer",
                                                    "background",
                                                    "key-vertex",
                                                    "key-open-edge",
                                                    "key-closed-edge",
                                                    "key-face",
                                                    "inbetween-vertex",
                                                    "inbetween-open-edge",
                                                    "inbetween-closed-edge",
                                                    "inbetween-face"};
        static const std::string_view cellAttributes[] = {"id",     "time",    "position", "start", "end",  "curve",
                                                          "cycles", "winding", "before",   "after", "color"};
        static const std::string_view playback[] = {"start", "end", "fps", "mode", "subframes"};
        static const std::string_view canvas[] = {"x", "y", "width", "height"};
        static const std::string_view layer[] = {"name", "visible"};
        static const std::string_view background[] = {"color",  "image",   "position", "size",
                                                      "repeat", "opacity", "hold"};
        static const std::string_view root[] = {"version"};
        auto in = [&](const auto& list) {
            for (std::string_view x : list)
                if (x == name) return true;
            return false;
        };
        if (isElement) return in(elements);
        if (element == "vec") return in(root);
        if (element == "playback") return in(playback);
        if (element == "canvas") return in(canvas);
        if (element == "layer") return in(layer);
        if (element == "background") return in(background);
        return in(cellAttributes);
    }

    void unknownAttribute(pugi::xml_node n, pugi::xml_attribute a, Extras& extras, const std::vector<Id>& cells = {},
                          const char* why = nullptr) {
        bool keep = opt_.keepExtras && !vacMeaning(n.name(), a.name(), false);
        report(Code::UnknownAttribute,
               std::string("attribute '") + a.name() + "' of <" + n.name() + "> is not part of .vec" +
                   (why ? std::string(" ") + why : std::string()) + "; VPaint ignores it" +
                   (keep              ? " (kept)"
                    : opt_.keepExtras ? " (dropped: .vac gives the name a meaning)"
                                      : " (dropped)"),
               atAttr(n, a), cells);
        if (!keep) return;
        // Names and values are XML 1.0 (the input passed 7.1), so they read back as they are.
        std::string_view v = sv(a);
        std::string_view name(a.name());
        if (v.size() > opt_.limits.maxStringBytes || name.size() > opt_.limits.maxStringBytes) {
            report(Code::LimitString,
                   std::string("kept attribute '") + a.name() + "' is longer than the limit of " +
                       std::to_string(opt_.limits.maxStringBytes) + " bytes",
                   atAttr(n, a), cells);
            return;
        }
        extras.attributes.push_back({std::string(name), std::string(v)});
    }
    void unknownElement(pugi::xml_node c, Extras& extras, const std::vector<Id>& cells = {}) {
        std::string saved = path_;
        path_ += std::string("/") + c.name();
        bool keep = opt_.keepExtras && !vacMeaning("", c.name(), true);
        report(Code::UnknownElement,
               std::string("element <") + c.name() + "> is not part of .vec here; VPaint skips it" +
                   (keep              ? " (kept)"
                    : opt_.keepExtras ? " (dropped: .vac gives the name a meaning)"
                                      : " (dropped)"),
               atNode(c), cells);
        if (keep && depthOk(c, cells)) {
            std::string text = xml::keptElementText(c);
            if (text.size() > opt_.limits.maxStringBytes)
                report(
                    Code::LimitString,
                    "kept element is longer than the limit of " + std::to_string(opt_.limits.maxStringBytes) + " bytes",
                    atNode(c), cells);
            else extras.elements.push_back(std::move(text));
        }
        path_ = saved;
    }
    bool depthOk(pugi::xml_node root, const std::vector<Id>& cells) {
        // vec > layer > objects > cell
        pugi::xml_node deep = xml::tooDeep(root, 4, opt_.limits.maxDepth);
        if (!deep) return true;
        report(Code::LimitDepth, "elements are nested deeper than the limit of " + std::to_string(opt_.limits.maxDepth),
               atNode(deep), cells);
        return false;
    }
    // Child elements, skipping text, comments and PIs (VPaint ignores text everywhere).
    template <class F>
    void forChildren(pugi::xml_node n, F&& f) {
        for (pugi::xml_node c = n.first_child(); c && !stopped_; c = c.next_sibling())
            if (c.type() == pugi::node_element) f(c);
    }

    // --- elements --------------------------------------------------------------------------
    void readRoot(pugi::xml_node root);
    bool readVersion(pugi::xml_node root);
    void readPlayback(pugi::xml_node n);
    void readCanvas(pugi::xml_node n);
    void nonNegative(pugi::xml_node n, pugi::xml_attribute a, double w, double h);
    void readLayer(pugi::xml_node n);
    void readLayerAttributes(pugi::xml_node n, Layer& layer);
    void clearCells(Layer& layer);
    void readBackground(pugi::xml_node n, Layer& layer);
    void readObjects(pugi::xml_node n, Layer& layer, bool& started);
    void readCell(pugi::xml_node n, Layer& layer, VecCell type);
    void readCellId(CellRead& c);
    void addCell(CellRead& c, CellKind kind);
    void idValue(CellRead& c, pugi::xml_attribute a, Id& out);
    bool keyList(CellRead& c, pugi::xml_attribute a, vec::KeyList& out);
    // One per entry of kCellAttributes.
    void cellIgnore(CellRead& c, pugi::xml_attribute a);
    void cellColor(CellRead& c, pugi::xml_attribute a);
    void cellStyle(CellRead& c, pugi::xml_attribute a);
    void cellFrame(CellRead& c, pugi::xml_attribute a);
    void cellPosition(CellRead& c, pugi::xml_attribute a);
    void cellCurve(CellRead& c, pugi::xml_attribute a);
    void cellEdgeVertex(CellRead& c, pugi::xml_attribute a);
    void cellFaceCycles(CellRead& c, pugi::xml_attribute a);
    void cellInbetweenVertex(CellRead& c, pugi::xml_attribute a);
    void cellInbetweenCycle(CellRead& c, pugi::xml_attribute a);
    void cellCycleOffset(CellRead& c, pugi::xml_attribute a);
    void cellInbetweenPath(CellRead& c, pugi::xml_attribute a);
    void cellAnimatedVertex(CellRead& c, pugi::xml_attribute a);
    void cellFaceList(CellRead& c, pugi::xml_attribute a);
    void cellAnimatedCycles(CellRead& c, pugi::xml_attribute a);
    bool readColor(pugi::xml_node n, pugi::xml_attribute a, Color& out, const std::vector<Id>& cells);
    void readStyle(pugi::xml_node n, pugi::xml_attribute a, Color& out, const char* key, bool& found,
                   const std::vector<Id>& cells);
    void finishLayer(Layer& layer);
    void fixOpenEdge(Layer& layer, const IdIndex& index, std::uint32_t i);
    void fixClosedEdge(Layer& layer, std::uint32_t i);
};

void Reader::run(pugi::xml_document& dom) {
    pugi::xml_node root = dom.document_element();
    if (!root) {
        report(Code::NotVac, "the document has no root element", at(0, ""));
        res_.status = ReadStatus::NotVac;
        return;
    }
    path_ = std::string("/") + root.name();
    if (!eq(root.name(), "vec")) {
        report(Code::NotVac, std::string("the root element is <") + root.name() + ">, not <vec>: not a VPaint file",
               atNode(root));
        res_.status = ReadStatus::NotVac;
        return;
    }
    readRoot(root);
}

// The version of the root element: which syntax the file is read with (A.2.1). False when
// the file is refused.
bool Reader::readVersion(pugi::xml_node root) {
    pugi::xml_attribute version = root.attribute("version");
    // VPaint splits the version at '.' or ' ' and reads the first two integers; anything
    // unreadable is 0.0, which it opens with its current parser.
    bool known = false;
    if (version) {
        info_.version = version.value();
        std::vector<vec::Token> parts;
        vec::forEachToken(
            sv(version), 0, [](char c) { return c == '.' || c == ' '; },
            [&](const vec::Token& t) { parts.push_back(t); });
        std::int64_t mj = 0, mn = 0;
        if (parts.size() >= 2 && vec::parseInt(parts[0].text, mj) == vec::IntStatus::Ok &&
            vec::parseInt(parts[1].text, mn) == vec::IntStatus::Ok && mj >= 0 && mn >= 0) {
            info_.major = static_cast<std::uint32_t>(mj);
            info_.minor = static_cast<std::uint32_t>(mn);
            known = true;
        }
    }
    if (known && info_.major > 1) {
        report(Code::UnsupportedVersion,
               ".vec format " + info_.version +
                   " is not supported: this importer reads 1.0 to 1.7 (VPaint refuses it too)",
               atAttr(root, version));
        res_.status = ReadStatus::UnsupportedVersion;
        return false;
    }
    if (known && info_.major == 1 && info_.minor == 0) {
        v10_ = true;
    } else if (known && info_.major == 1 && info_.minor > kNewestMinor) {
        report(Code::VecNewerVersion,
               ".vec format " + info_.version + " is newer than 1.7, the newest this importer knows: read as 1.7",
               atAttr(root, version));
    } else if (!known || info_.major == 0 || (info_.minor != 6 && info_.minor != 7)) {
        report(Code::VecBadVersion,
               version ? "version '" + info_.version + "' is not a .vec format version (1.0, 1.6, 1.7): read as 1.7"
                       : std::string("<vec> has no version: read as 1.7, as VPaint does"),
               version ? atAttr(root, version) : atNode(root));
    }
    info_.format10 = v10_;
    if (v10_) minor_ = 0;
    else if (known && info_.major == 1 && info_.minor == 6) minor_ = 6;
    report(Code::VecImported,
           "VPaint .vec file, format " + (version ? info_.version : std::string("(none)")) + ", read with the " +
               (v10_ ? "1.0" : "1.6/1.7") + " syntax",
           atNode(root));
    return true;
}

void Reader::readRoot(pugi::xml_node root) {
    Document& doc = res_.document;
    doc.versionMajor = 1;  // the .vac version of the result
    doc.versionMinor = 0;
    if (!readVersion(root)) return;
    for (pugi::xml_attribute a : root.attributes())
        if (!eq(a.name(), "version")) unknownAttribute(root, a, doc.extras);

    bool playback = false, canvas = false;
    forChildren(root, [&](pugi::xml_node c) {
        const char* name = c.name();
        std::string saved = path_;
        path_ += std::string("/") + name;
        if (eq(name, "playback")) {
            if (playback) report(Code::VecRepeatedElement, "<playback> is repeated: the last one is used", atNode(c));
            playback = true;
            readPlayback(c);
        } else if (eq(name, "canvas")) {
            if (canvas) report(Code::VecRepeatedElement, "<canvas> is repeated: the last one is used", atNode(c));
            canvas = true;
            readCanvas(c);
        } else if (eq(name, "layer")) {
            path_ = saved + "/layer[" + std::to_string(doc.layers.size()) + "]";
            readLayer(c);
        } else {
            path_ = saved;
            unknownElement(c, doc.extras);
        }
        path_ = saved;
    });
    if (stopped_) return;
    if (!playback) {
        report(Code::VecMissingElement, "<playback> is missing: VPaint's defaults are used (frames 0 to 47 at 24 fps)",
               atNode(root));
        doc.playback = Playback{0.0, 47.0, 24.0, PlayMode::Normal, false, {}};
    }
    if (!canvas) {
        report(Code::VecMissingElement, "<canvas> is missing: VPaint's default is used (0 0, 1280 x 720)",
               atNode(root));
        doc.canvas = Canvas{0.0, 0.0, 1280.0, 720.0, {}};
    }
    if (info_.layers > 1 && minor_ < 7)
        report(Code::VecVersionLimit,
               std::to_string(info_.layers) + " layers in a file of format " + info_.version +
                   ": VPaint 1.6 reads only the first one, 1.7 reads all (all are imported)",
               atNode(root));
}

void Reader::readPlayback(pugi::xml_node n) {
    Playback p{0.0, 47.0, 24.0, PlayMode::Normal, false, {}};
    if (v10_) p.end = 0.0;  // the 1.0 converter turns missing first/last frames into 0
    auto intAttr = [&](pugi::xml_attribute a, double& out) {
        std::int64_t v = 0;
        Issues is;
        vec::parseIntValue(sv(a), "value", v, is);
        bool ok = issues(n, a, is, {});
        out = static_cast<double>(v);
        return ok;
    };
    for (pugi::xml_attribute a : n.attributes()) {
        const char* name = a.name();
        if (eq(name, "framerange")) {
            if (v10_) offDialect(n, a, "value");
            Vec2 r;
            Issues is;
            vec::parsePair(sv(a), ' ', true, "value", r, is);
            issues(n, a, is, {});
            p.start = r.x;
            p.end = r.y;
        } else if (eq(name, "firstframe") || eq(name, "lastframe")) {
            if (!v10_) offDialect(n, a, std::string("'").append(name).append("'").c_str());
            intAttr(a, name[0] == 'f' ? p.start : p.end);
        } else if (eq(name, "fps")) {
            // As the .vac reader (7.4); the value is kept.
            if (intAttr(a, p.fps) && !(p.fps > 0.0))
                report(Code::BadValue, "attribute 'fps' must be positive", atAttr(n, a));
        } else if (eq(name, "subframeinbetweening")) {
            p.subframes = sv(a) == "on";
            if (!p.subframes && sv(a) != "off")
                report(Code::BadValue, "attribute 'subframeinbetweening' is neither 'on' nor 'off': read as off",
                       atAttr(n, a));
        } else if (eq(name, "playmode")) {
            std::string_view m = sv(a);
            if (m == "loop") p.mode = PlayMode::Loop;
            else if (m == "bounce") p.mode = PlayMode::Bounce;
            else if (m != "normal")
                report(Code::BadValue, "attribute 'playmode' must be normal, loop or bounce: read as normal",
                       atAttr(n, a));
        } else {
            unknownAttribute(n, a, p.extras);
        }
    }
    forChildren(n, [&](pugi::xml_node c) { unknownElement(c, p.extras); });
    res_.document.playback = std::move(p);
}

// As the .vac reader (7.4): a canvas cannot have a negative size; the value is kept.
void Reader::nonNegative(pugi::xml_node n, pugi::xml_attribute a, double w, double h) {
    if (w < 0.0 || h < 0.0)
        report(Code::BadValue, std::string("attribute '") + a.name() + "': the canvas size must not be negative",
               atAttr(n, a));
}

void Reader::readCanvas(pugi::xml_node n) {
    Canvas c{0.0, 0.0, 1280.0, 720.0, {}};
    if (v10_) c.width = c.height = 0.0;  // the 1.0 converter turns missing values into 0
    auto pair = [&](pugi::xml_attribute a, double& x, double& y) {
        if (v10_) offDialect(n, a, "value");
        Vec2 v{x, y};
        Issues is;
        vec::parsePair(sv(a), ' ', false, "value", v, is);
        if (issues(n, a, is, {})) {
            x = v.x;
            y = v.y;
        }
    };
    for (pugi::xml_attribute a : n.attributes()) {
        const char* name = a.name();
        if (eq(name, "position")) {
            pair(a, c.x, c.y);
        } else if (eq(name, "size")) {
            pair(a, c.width, c.height);
            nonNegative(n, a, c.width, c.height);
        } else if (eq(name, "left") || eq(name, "top") || eq(name, "width") || eq(name, "height")) {
            if (!v10_) offDialect(n, a, "value");
            double v = 0.0;
            Issues is;
            vec::parseRealValue(sv(a), "value", v, is);
            if (issues(n, a, is, {}))
                (eq(name, "left") ? c.x : eq(name, "top") ? c.y : eq(name, "width") ? c.width : c.height) = v;
            if (eq(name, "width") || eq(name, "height")) nonNegative(n, a, v, 0.0);
        } else {
            unknownAttribute(n, a, c.extras);
        }
    }
    forChildren(n, [&](pugi::xml_node k) { unknownElement(k, c.extras); });
    res_.document.canvas = std::move(c);
}

// VPaint clears the layer's cells when it meets another <objects>; what the layer itself
// holds stays.
void Reader::clearCells(Layer& layer) {
    Layer fresh;
    fresh.name = std::move(layer.name);
    fresh.visible = layer.visible;
    fresh.background = std::move(layer.background);
    fresh.extras = std::move(layer.extras);
    layer = std::move(fresh);
    for (auto& v : res_.sourceMap.layers.back().cells) v.clear();
    pending_.clear();
    edgeCurveOffsets_.clear();
}

void Reader::readLayerAttributes(pugi::xml_node n, Layer& layer) {
    for (pugi::xml_attribute a : n.attributes()) {
        const char* name = a.name();
        if (eq(name, "name")) {
            std::string_view v = sv(a);
            if (v.size() > opt_.limits.maxStringBytes)
                report(Code::LimitString, "the layer name is longer than the limit", atAttr(n, a));
            else if (!detail::isValidXmlString(v.data(), v.size()))
                report(Code::BadString, "the layer name is not valid UTF-8", atAttr(n, a));
            else layer.name = std::string(v);
        } else if (eq(name, "visible")) {
            if (sv(a) == "false") layer.visible = false;
            else if (sv(a) != "true")
                report(Code::BadValue, "attribute 'visible' is neither true nor false: VPaint keeps the layer visible",
                       atAttr(n, a));
        } else if (eq(name, "style")) {
            if (!v10_) offDialect(n, a, "'style'");
            Color bg{0.0, 0.0, 0.0, 0.0};
            bool found = false;
            readStyle(n, a, bg, "background-color", found, {});
            if (found) {
                if (layer.background)
                    report(Code::VecRepeatedElement,
                           "the layer has both a style background and <background>: the last is used", atAttr(n, a));
                Background b;
                b.color = bg;
                layer.background = std::move(b);
            }
        } else {
            unknownAttribute(n, a, layer.extras);
        }
    }
}

void Reader::readLayer(pugi::xml_node n) {
    Document& doc = res_.document;
    ++info_.layers;
    if (doc.layers.size() >= opt_.limits.maxLayers) {
        report(Code::LimitLayers,
               "the document has more layers than the limit of " + std::to_string(opt_.limits.maxLayers), atNode(n));
        return;
    }
    layer_ = static_cast<int>(doc.layers.size());
    doc.layers.emplace_back();
    res_.sourceMap.layers.emplace_back();
    res_.sourceMap.layers.back().offset = nodeOffset(n);
    Layer& layer = doc.layers.back();
    builder_.emplace(layer);
    pending_.clear();
    edgeCurveOffsets_.clear();
    readLayerAttributes(n, layer);
    bool started = false;  // cells were read (an <objects> or 1.0 direct children)
    bool objects = false;
    forChildren(n, [&](pugi::xml_node c) {
        const char* name = c.name();
        std::size_t saved = path_.size();  // each branch appends its step
        VecCell type = vecCellOf(name);
        if (type != VecCell::None) {
            if (!v10_ && !objects) offDialect(c, pugi::xml_attribute(), "cells directly in <layer> (not in <objects>)");
            if (objects) {
                path_ += std::string("/") + name;
                report(Code::ElementOrder, std::string("<") + name + "> beside <objects> is out of place; read anyway",
                       atNode(c));
                path_.resize(saved);
            }
            started = true;
            readCell(c, layer, type);
        } else if (eq(name, "objects")) {
            path_ += "/objects";
            if (v10_) offDialect(c, pugi::xml_attribute(), "<objects>");
            if (objects || started) {
                report(Code::VecRepeatedElement,
                       "a layer's cells are given again: VPaint clears the layer, so only these are kept", atNode(c));
                clearCells(layer);
            }
            objects = true;
            readObjects(c, layer, started);
        } else if (eq(name, "background")) {
            path_ += "/background";
            if (v10_) offDialect(c, pugi::xml_attribute(), "<background>");
            if (layer.background)
                report(Code::VecRepeatedElement, "the layer has several backgrounds: the last one is used", atNode(c));
            readBackground(c, layer);
        } else {
            unknownElement(c, layer.extras);
        }
        path_.resize(saved);
    });
    if (!stopped_) finishLayer(layer);
    layer_ = -1;
}

void Reader::readObjects(pugi::xml_node n, Layer& layer, bool& started) {
    for (pugi::xml_attribute a : n.attributes()) unknownAttribute(n, a, layer.extras);
    // Count the cells of each kind first, so that the arrays are allocated once.
    PerKind<std::size_t> count;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
        VecCell t = c.type() == pugi::node_element ? vecCellOf(c.name()) : VecCell::None;
        if (t != VecCell::None) ++count[kindOf(t)];
    }
    std::size_t total = 0;
    for (std::size_t k : count) total += k;
    if (total <= opt_.limits.maxCells) {
        auto& offsets = res_.sourceMap.layers.back().cells;
        for (CellKind k : kCellKinds) {
            visitCells(layer, k, [&](auto& cells) { cells.reserve(cells.size() + count[k]); });
            offsets[k].reserve(offsets[k].size() + count[k]);
        }
        layer.order.reserve(layer.order.size() + total);
        edgeCurveOffsets_.reserve(edgeCurveOffsets_.size() + count[CellKind::KeyEdge]);
    }
    forChildren(n, [&](pugi::xml_node c) {
        VecCell type = vecCellOf(c.name());
        if (type == VecCell::None) {
            unknownElement(c, layer.extras);
            return;
        }
        started = true;
        std::size_t saved = path_.size();  // readCell appends the cell's step
        readCell(c, layer, type);
        path_.resize(saved);
    });
}

void Reader::readBackground(pugi::xml_node n, Layer& layer) {
    Background b;
    for (pugi::xml_attribute a : n.attributes()) {
        const char* name = a.name();
        std::string_view v = sv(a);
        if (eq(name, "color")) {
            readColor(n, a, b.color, {});
        } else if (eq(name, "image")) {
            if (v.size() <= opt_.limits.maxStringBytes && detail::isValidXmlString(v.data(), v.size()))
                b.image = std::string(v);
            else report(Code::BadString, "the image path is too long or not valid UTF-8", atAttr(n, a));
        } else if (eq(name, "position") || (eq(name, "size") && v != "cover")) {
            Vec2 p;
            Issues is;
            vec::parsePair(v, ' ', false, "value", p, is);
            if (issues(n, a, is, {})) {
                if (name[0] == 'p') b.position = p;
                else b.size = p;
            }
            if (name[0] == 's') b.cover = false;
        } else if (eq(name, "size")) {
            b.cover = true;
        } else if (eq(name, "repeat")) {
            static const char* const names[] = {"norepeat", "repeatx", "repeaty", "repeat"};
            bool found = false;
            for (int i = 0; i < 4; ++i)
                if (v == names[i]) {
                    b.repeat = static_cast<BackgroundRepeat>(i);
                    found = true;
                }
            if (!found)
                report(Code::BadValue, "attribute 'repeat' must be norepeat, repeatx, repeaty or repeat", atAttr(n, a));
        } else if (eq(name, "opacity")) {
            Issues is;
            double o = 1.0;
            vec::parseRealValue(v, "value", o, is);
            if (issues(n, a, is, {})) {
                // As the .vac reader: an opacity outside [0, 1] is reported and left at 1.
                if (o >= 0.0 && o <= 1.0) b.opacity = o;
                else report(Code::BadValue, "attribute 'opacity' must be in [0, 1]", atAttr(n, a));
            }
        } else if (eq(name, "hold")) {
            if (v == "no") b.hold = false;
            else if (v != "yes") report(Code::BadValue, "attribute 'hold' must be yes or no", atAttr(n, a));
        } else {
            unknownAttribute(n, a, b.extras);
        }
    }
    forChildren(n, [&](pugi::xml_node c) { unknownElement(c, b.extras); });
    layer.background = std::move(b);
}

bool Reader::readColor(pugi::xml_node n, pugi::xml_attribute a, Color& out, const std::vector<Id>& cells) {
    Issues is;
    Color c = out;
    vec::parseColor(sv(a), c, is);
    bool anyFatal = false;
    for (const vec::Issue& i : is.list) anyFatal |= i.code == Code::BadValue || i.code == Code::BadNumber;
    issues(n, a, is, cells);
    if (!anyFatal) out = c;  // clamped or zeroed channels are what VPaint shows
    return !is.failed;
}

void Reader::readStyle(pugi::xml_node n, pugi::xml_attribute a, Color& out, const char* key, bool& found,
                       const std::vector<Id>& cells) {
    for (const vec::StyleEntry& e : vec::parseStyle(sv(a))) {
        if (e.key == key) {
            found = true;
            Issues is;
            Color c = out;
            vec::parseColor(e.value, c, is);
            for (vec::Issue& i : is.list) i.offset += e.offset;
            bool anyFatal = false;
            for (const vec::Issue& i : is.list) anyFatal |= i.code == Code::BadValue || i.code == Code::BadNumber;
            issues(n, a, is, cells);
            if (!anyFatal) out = c;
        } else {
            report(Code::VecIgnoredText,
                   "style entry '" + std::string(e.key) + "' is not used by VPaint (only '" + key + "'): dropped",
                   atAttr(n, a, e.offset), cells);
        }
    }
}

// --- cells ------------------------------------------------------------------------------

const char* const kCrashes = "VPaint crashes without it";

// Where each attribute of a cell element means something, how it is read, and where VPaint
// needs it. Attributes are looked up in table order; an attribute no entry of the cell's
// shape names is unknown (A.2.6). Missing required attributes are reported in table order.
const CellAttribute Reader::kCellAttributes[] = {
    {"id", kAllShapes, &Reader::cellIgnore, 0, nullptr},  // read first, by readCellId
    {"color", kAllShapes, &Reader::cellColor, 0, nullptr},
    {"style", kAllShapes, &Reader::cellStyle, 0, nullptr},
    {"frame", kKeyShapes, &Reader::cellFrame, 0, nullptr},
    {"position", shapeBit(Shape::Vertex), &Reader::cellPosition, shapeBit(Shape::Vertex), kCrashes},
    {"curve", kEdgeShapes, &Reader::cellCurve, kEdgeShapes, kCrashes},
    {"startvertex", shapeBit(Shape::OpenEdge), &Reader::cellEdgeVertex, 0, nullptr},
    {"endvertex", shapeBit(Shape::OpenEdge), &Reader::cellEdgeVertex, shapeBit(Shape::OpenEdge),
     "an edge with a start vertex needs one"},
    {"cycles", shapeBit(Shape::Face), &Reader::cellFaceCycles, 0, nullptr},
    {"beforevertex", shapeBit(Shape::InbetweenVertex), &Reader::cellInbetweenVertex, shapeBit(Shape::InbetweenVertex),
     kCrashes},
    {"aftervertex", shapeBit(Shape::InbetweenVertex), &Reader::cellInbetweenVertex, shapeBit(Shape::InbetweenVertex),
     kCrashes},
    {"beforecycle", shapeBit(Shape::InbetweenClosedEdge), &Reader::cellInbetweenCycle, 0, nullptr},
    {"aftercycle", shapeBit(Shape::InbetweenClosedEdge), &Reader::cellInbetweenCycle,
     shapeBit(Shape::InbetweenClosedEdge), kCrashes},
    {"cycleoffset", shapeBit(Shape::InbetweenClosedEdge), &Reader::cellCycleOffset, 0, nullptr},
    {"beforepath", shapeBit(Shape::InbetweenOpenEdge), &Reader::cellInbetweenPath, shapeBit(Shape::InbetweenOpenEdge),
     kCrashes},
    {"afterpath", shapeBit(Shape::InbetweenOpenEdge), &Reader::cellInbetweenPath, shapeBit(Shape::InbetweenOpenEdge),
     kCrashes},
    {"startanimatedvertex", shapeBit(Shape::InbetweenOpenEdge), &Reader::cellAnimatedVertex,
     shapeBit(Shape::InbetweenOpenEdge), "without it VPaint takes the edge as closed"},
    {"endanimatedvertex", shapeBit(Shape::InbetweenOpenEdge), &Reader::cellAnimatedVertex,
     shapeBit(Shape::InbetweenOpenEdge), kCrashes},
    {"beforefaces", shapeBit(Shape::InbetweenFace), &Reader::cellFaceList, 0, nullptr},
    {"afterfaces", shapeBit(Shape::InbetweenFace), &Reader::cellFaceList, 0, nullptr},
    {"cycles", shapeBit(Shape::InbetweenFace), &Reader::cellAnimatedCycles, 0, nullptr},
};
constexpr std::size_t kCellAttributeCount = sizeof(Reader::kCellAttributes) / sizeof(Reader::kCellAttributes[0]);
static_assert(kCellAttributeCount <= 32, "readCell's `seen` has one bit per entry");

// The entry of `name` for `shape`, or kCellAttributeCount.
std::size_t Reader::findCellAttribute(const char* name, Shape shape) {
    for (std::size_t i = 0; i < kCellAttributeCount; ++i) {
        const CellAttribute& e = kCellAttributes[i];
        if ((e.shapes & shapeBit(shape)) && name[0] == e.name[0] && eq(name, e.name)) return i;
    }
    return kCellAttributeCount;
}

// Why an attribute is unknown on this shape, when the element name alone does not say it.
const char* unknownWhy(Shape shape, const char* name) {
    switch (shape) {
        case Shape::InbetweenClosedEdge: return "for a closed inbetween edge (it has 'beforecycle')";
        case Shape::InbetweenOpenEdge: return "for an open inbetween edge (it has no 'beforecycle')";
        case Shape::ClosedEdge: return eq(name, "endvertex") ? "for a closed edge (it has no 'startvertex')" : nullptr;
        default: return nullptr;
    }
}

Shape shapeOf(pugi::xml_node n, VecCell type) {
    switch (type) {
        case VecCell::Vertex: return Shape::Vertex;
        case VecCell::Edge: return n.attribute("startvertex") ? Shape::OpenEdge : Shape::ClosedEdge;
        case VecCell::Face: return Shape::Face;
        case VecCell::InbetweenVertex: return Shape::InbetweenVertex;
        case VecCell::InbetweenEdge:
            return n.attribute("beforecycle") ? Shape::InbetweenClosedEdge : Shape::InbetweenOpenEdge;
        default: return Shape::InbetweenFace;
    }
}

// An id attribute: VPaint skips white space around the number.
bool parseIdAttribute(std::string_view v, const char* what, Id& out, Issues& is) {
    std::size_t b = 0;
    while (b < v.size() && vec::isWhite(v[b])) ++b;
    std::string_view t = v.substr(b);
    while (!t.empty() && vec::isWhite(t.back())) t.remove_suffix(1);
    return vec::parseIdToken(vec::Token{t, b}, what, out, is);
}

void Reader::idValue(CellRead& c, pugi::xml_attribute a, Id& out) {
    Issues is;
    parseIdAttribute(sv(a), "value", out, is);
    issues(c.n, a, is, c.cells);
}

bool Reader::keyList(CellRead& c, pugi::xml_attribute a, vec::KeyList& out) {
    Issues is;
    vec::parseKeyList(sv(a), opt_.limits, out, is);
    return issues(c.n, a, is, c.cells);
}

void Reader::cellIgnore(CellRead&, pugi::xml_attribute) {}

void Reader::cellColor(CellRead& c, pugi::xml_attribute a) {
    if (v10_) offDialect(c.n, a, "'color'", c.cells);
    readColor(c.n, a, c.color, c.cells);
}

void Reader::cellStyle(CellRead& c, pugi::xml_attribute a) {
    if (!v10_) offDialect(c.n, a, "'style'", c.cells);
    bool found = false;  // a missing colour is opaque black, VPaint's default
    readStyle(c.n, a, c.color, "color", found, c.cells);
}

void Reader::cellFrame(CellRead& c, pugi::xml_attribute a) {
    std::int64_t f = 0;
    Issues is;
    vec::parseIntValue(sv(a), "value", f, is);
    issues(c.n, a, is, c.cells);
    c.time = static_cast<double>(f);
}

void Reader::cellPosition(CellRead& c, pugi::xml_attribute a) {
    std::string_view v = sv(a);
    Issues is;
    // 1.0 writes "x,y", 1.6 "x y"; both are read, the other one is fragile.
    bool comma = v.find(',') != std::string_view::npos;
    vec::parsePair(v, comma ? ',' : ' ', false, "value", scratch_.get<KeyVertex>().position, is);
    if (comma != v10_) offDialect(c.n, a, comma ? "a comma in 'position'" : "a space in 'position'", c.cells);
    issues(c.n, a, is, c.cells);
}

void Reader::cellCurve(CellRead& c, pugi::xml_attribute a) {
    KeyEdge& ke = scratch_.get<KeyEdge>();
    c.curveOffset = attrOffset(c.n, a);
    Issues is;
    double ds = 5.0;
    vec::parseCurve(sv(a), v10_, opt_.limits, ke.curve, ds, is);
    if (!is.failed && !ke.curve.empty() && !sameBits(ds, 5.0))
        is.add(Code::VecSamplingStep, 0,
               "the sampling step is not 5; VPaint resamples with 5 anyway (the step is not kept)");
    issues(c.n, a, is, c.cells);
}

void Reader::cellEdgeVertex(CellRead& c, pugi::xml_attribute a) {
    KeyEdge& ke = scratch_.get<KeyEdge>();
    idValue(c, a, a.name()[0] == 's' ? ke.start : ke.end);
}

void Reader::cellFaceCycles(CellRead& c, pugi::xml_attribute a) {
    KeyFace& kf = scratch_.get<KeyFace>();
    const Limits& lim = opt_.limits;
    std::string_view v = sv(a);
    Issues is;
    std::vector<vec::Block> blocks;
    if (vec::findBlocks(v, lim, blocks, is)) {
        kf.cycles.reserve(blocks.size());
        for (const vec::Block& b : blocks) {
            vec::KeyList k;
            Issues one;
            if (vec::parseKeyListBody(v.substr(b.begin, b.size), b.begin, lim, k, one))
                kf.cycles.push_back(toCycle(std::move(k)));
            for (vec::Issue& i : one.list) is.list.push_back(std::move(i));
            if (one.failed && !one.list.empty() && one.list.back().code == Code::LimitCycleLength) break;
        }
    }
    issues(c.n, a, is, c.cells);
}

void Reader::cellInbetweenVertex(CellRead& c, pugi::xml_attribute a) {
    InbetweenVertex& iv = scratch_.get<InbetweenVertex>();
    idValue(c, a, a.name()[0] == 'b' ? iv.before : iv.after);
}

void Reader::cellInbetweenCycle(CellRead& c, pugi::xml_attribute a) {
    InbetweenEdge& ie = scratch_.get<InbetweenEdge>();
    Cycle& target = a.name()[0] == 'b' ? ie.beforeCycle : ie.afterCycle;
    vec::KeyList k;
    if (keyList(c, a, k)) {
        double s0 = target.s0;
        target = toCycle(std::move(k));
        target.s0 = s0;
    }
}

void Reader::cellCycleOffset(CellRead& c, pugi::xml_attribute a) {
    Issues is;
    double s0 = 0.0;
    if (vec::parseRealValue(sv(a), "value", s0, is) && !(s0 >= 0.0 && s0 <= 1.0)) {
        is.add(Code::BadValue, 0, "the cycle offset is outside [0, 1]; clamped");
        s0 = s0 < 0.0 ? 0.0 : 1.0;
    }
    issues(c.n, a, is, c.cells);
    // VPaint's offset 1 starts the cycle where 0 does: .vac keeps s0 in [0, 1).
    scratch_.get<InbetweenEdge>().afterCycle.s0 = s0 >= 1.0 ? 0.0 : s0;
}

void Reader::cellInbetweenPath(CellRead& c, pugi::xml_attribute a) {
    InbetweenEdge& ie = scratch_.get<InbetweenEdge>();
    vec::KeyList k;
    if (keyList(c, a, k)) {
        Path& p = a.name()[0] == 'b' ? ie.beforePath : ie.afterPath;
        p.halfedges = std::move(k.halfedges);
        p.vertex = k.vertexId;
    }
}

void Reader::cellAnimatedVertex(CellRead& c, pugi::xml_attribute a) {
    InbetweenEdge& ie = scratch_.get<InbetweenEdge>();
    Issues is;
    vec::parseAnimatedVertex(sv(a), opt_.limits, a.name()[0] == 's' ? ie.start : ie.end, is);
    issues(c.n, a, is, c.cells);
}

void Reader::cellFaceList(CellRead& c, pugi::xml_attribute a) {
    InbetweenFace& iff = scratch_.get<InbetweenFace>();
    Issues is;
    vec::parseIdList(sv(a), opt_.limits, a.name()[0] == 'b' ? iff.beforeFaces : iff.afterFaces, is);
    issues(c.n, a, is, c.cells);
}

void Reader::cellAnimatedCycles(CellRead& c, pugi::xml_attribute a) {
    InbetweenFace& iff = scratch_.get<InbetweenFace>();
    const Limits& lim = opt_.limits;
    std::string_view v = sv(a);
    Issues is;
    std::vector<vec::Block> blocks;
    if (vec::findBlocks(v, lim, blocks, is)) {
        iff.cycles.reserve(blocks.size());
        for (const vec::Block& b : blocks) {
            std::vector<vec::RawNode> raw;
            Issues one;
            bool ok = vec::parseAnimatedCycleBody(v.substr(b.begin, b.size), b.begin, lim, raw, one);
            for (vec::Issue& i : one.list) is.list.push_back(std::move(i));
            if (!ok) continue;
            if (raw.empty()) {
                is.add(Code::VecEmptyAnimatedCycle, b.begin > 0 ? b.begin - 1 : 0,
                       "an animated cycle \"[]\" has no node: VPaint 1.7 draws nothing for it, 1.6 crashes; dropped");
                continue;
            }
            AnimatedCycle ac;
            ac.nodes.reserve(raw.size());
            auto faceIndex = static_cast<std::uint32_t>(c.layer.inbetweenFaces.size());
            auto cycleIndex = static_cast<std::uint32_t>(iff.cycles.size());
            for (const vec::RawNode& r : raw) {
                pending_.push_back(PendingNode{faceIndex, cycleIndex, static_cast<std::uint32_t>(ac.nodes.size()),
                                               r.hasSign, attrOffset(c.n, a, r.offset)});
                ac.nodes.push_back(r.node);
            }
            iff.cycles.push_back(std::move(ac));
        }
    }
    issues(c.n, a, is, c.cells);
}

// The id first, so that every later diagnostic names the cell (in its path too).
void Reader::readCellId(CellRead& c) {
    pugi::xml_attribute idAttr = c.n.first_attribute();  // where VPaint writes it
    if (!idAttr || !eq(idAttr.name(), "id")) idAttr = c.n.attribute("id");
    if (!idAttr) {
        missing(c.n, "id", c.cells, "VPaint uses id 0");
    } else {
        path_ += "[@id=";
        detail::appendPathText(path_, idAttr.value());
        path_ += "]";
        Issues is;
        if (parseIdAttribute(sv(idAttr), "id", c.id, is)) c.cells.push_back(c.id);
        issues(c.n, idAttr, is, c.cells);
    }
    if (c.cells.empty()) c.cells.push_back(c.id);
}

void Reader::readCell(pugi::xml_node n, Layer& layer, VecCell type) {
    if (layer.order.size() >= opt_.limits.maxCells) {
        report(Code::LimitCells, "the layer has more cells than the limit of " + std::to_string(opt_.limits.maxCells),
               atNode(n));
        return;
    }
    path_ += std::string("/") + n.name();
    CellRead c{n, layer, shapeOf(n, type), cellIds_};
    c.curveOffset = nodeOffset(n);
    readCellId(c);
    const CellKind kind = kindOf(type);
    // The cell read starts from its defaults (the others are not used).
    scratch_.visit(kind, [](auto& cell) { cell = std::decay_t<decltype(cell)>{}; });
    scratch_.get<KeyEdge>().closed = c.shape == Shape::ClosedEdge;
    scratch_.get<InbetweenEdge>().closed = c.shape == Shape::InbetweenClosedEdge;

    std::uint32_t seen = 0;
    for (pugi::xml_attribute a : n.attributes()) {
        if (stopped_) return;
        std::size_t i = findCellAttribute(a.name(), c.shape);
        if (i == kCellAttributeCount) {
            unknownAttribute(n, a, c.extras, c.cells, unknownWhy(c.shape, a.name()));
            continue;
        }
        seen |= 1u << i;
        auto read = kCellAttributes[i].read;
        (this->*read)(c, a);
    }
    if (stopped_) return;
    // Required attributes: VPaint crashes (or misreads the cell) without them.
    for (std::size_t i = 0; i < kCellAttributeCount; ++i) {
        const CellAttribute& e = kCellAttributes[i];
        if ((e.required & shapeBit(c.shape)) && !(seen & (1u << i))) missing(n, e.name, c.cells, e.why);
    }
    const InbetweenFace& iff = scratch_.get<InbetweenFace>();
    if (c.shape == Shape::InbetweenFace && !v10_ && minor_ < 7 && (iff.beforeFaces.empty() || iff.afterFaces.empty()))
        report(Code::VecVersionLimit,
               "an empty 'beforefaces' or 'afterfaces': VPaint 1.6 reads it as a reference to id 0 (1.7 as empty, as "
               "imported here)",
               atNode(n), c.cells);
    forChildren(n, [&](pugi::xml_node k) { unknownElement(k, c.extras, c.cells); });
    addCell(c, kind);
}

// The builder appends in depth order; the source map gets the element's offset.
void Reader::addCell(CellRead& c, CellKind kind) {
    if (kind == CellKind::KeyEdge) edgeCurveOffsets_.push_back(c.curveOffset);
    scratch_.visit(kind, [&](auto& cell) {
        using C = std::decay_t<decltype(cell)>;
        if constexpr (isKey(CellTraits<C>::kind)) cell.time = c.time;
        cell.id = c.id;
        cell.color = c.color;
        cell.extras = std::move(c.extras);
        CellRef r = builder_->add(std::move(cell));
        res_.sourceMap.layers.back().cells[r.kind].push_back(nodeOffset(c.n));
    });
}

// What VPaint does once every cell of the layer exists (its second loading pass).
void Reader::finishLayer(Layer& layer) {
    IdIndex index(layer);
    for (std::uint32_t i = 0; i < layer.keyEdges.size(); ++i) {
        if (layer.keyEdges[i].closed) fixClosedEdge(layer, i);
        else fixOpenEdge(layer, index, i);
    }
    const auto& faceOffsets = res_.sourceMap.layers.back().cells[CellKind::InbetweenFace];
    for (const PendingNode& p : pending_) {
        InbetweenFace& f = layer.inbetweenFaces[p.face];
        AnimatedCycleNode& node = f.cycles[p.cycle].nodes[p.node];
        std::optional<CellRef> ref = index.find(node.cell);
        if (!ref) continue;  // the validator reports the dangling reference
        bool vertex = spatialDimension(ref->kind) == 0;
        bool edge = spatialDimension(ref->kind) == 1;
        if (vertex && node.orientation != Orientation::None) {
            node.orientation = Orientation::None;
            report(Code::VecNodeSign,
                   "node " + std::to_string(node.label) + " references vertex " + std::to_string(node.cell) +
                       " with a sign: ignored, as VPaint does",
                   at(p.offset, ""), {f.id, node.cell});
        } else if (edge && !p.hasSign) {
            node.orientation = Orientation::Forward;
            report(Code::VecNodeSign,
                   "node " + std::to_string(node.label) + " references edge " + std::to_string(node.cell) +
                       " without a sign: taken as '+', as VPaint does",
                   at(p.offset, ""), {f.id, node.cell});
        }
    }
    (void)faceOffsets;
}

void Reader::fixClosedEdge(Layer& layer, std::uint32_t i) {
    KeyEdge& e = layer.keyEdges[i];
    if (e.curve.empty()) {
        report(Code::VecEmptyCurve,
               "closed edge " + std::to_string(e.id) + " has no samples (VPaint makes a degenerate loop at the origin)",
               at(edgeCurveOffsets_[i], ""), {e.id});
        return;
    }
    const Sample& f = e.curve.front();
    const Sample& l = e.curve.back();
    if (e.curve.size() >= 2 && sameBits(f.x, l.x) && sameBits(f.y, l.y)) return;
    if (e.curve.size() >= 2 && f.x == l.x && f.y == l.y) return;  // +0 / -0
    Sample first = f;
    e.curve.push_back(first);
    report(Code::VecCurveNotClosed,
           "closed edge " + std::to_string(e.id) +
               ": the curve does not end on its first sample; that sample is repeated at the end",
           at(edgeCurveOffsets_[i], ""), {e.id});
}

void Reader::fixOpenEdge(Layer& layer, const IdIndex& index, std::uint32_t i) {
    KeyEdge& e = layer.keyEdges[i];
    auto position = [&](Id id, Vec2& p) {
        std::optional<CellRef> r = index.find(id);
        if (!r || r->kind != CellKind::KeyVertex) return false;
        p = layer.keyVertices[r->index].position;
        return true;
    };
    Vec2 ps, pe;
    if (!position(e.start, ps) || !position(e.end, pe)) return;  // reported by the validator
    std::vector<Sample>& c = e.curve;
    if (c.size() < 3) {
        // VPaint replaces a curve of fewer than 3 samples by the segment between the vertices.
        double w0 = c.empty() ? 0.0 : c.front().width;
        double w1 = c.empty() ? 0.0 : c.back().width;
        bool same = c.size() == 2 && c[0].x == ps.x && c[0].y == ps.y && c[1].x == pe.x && c[1].y == pe.y;
        if (same) return;
        report(c.empty() ? Code::VecEmptyCurve : Code::VecCurveWarped,
               "open edge " + std::to_string(e.id) + " has " + std::to_string(c.size()) +
                   " sample(s): it becomes the straight segment between its vertices, as in VPaint",
               at(edgeCurveOffsets_[i], ""), {e.id});
        c = {Sample{ps.x, ps.y, w0}, Sample{pe.x, pe.y, w1}};
        return;
    }
    double dsx = ps.x - c.front().x, dsy = ps.y - c.front().y;
    double dex = pe.x - c.back().x, dey = pe.y - c.back().y;
    if (dsx == 0.0 && dsy == 0.0 && dex == 0.0 && dey == 0.0) return;
    // Translate each sample by lerp(start shift, end shift, normalised arclength).
    double total = 0.0;
    std::vector<double> s(c.size(), 0.0);
    for (std::size_t k = 1; k < c.size(); ++k) {
        total += std::hypot(c[k].x - c[k - 1].x, c[k].y - c[k - 1].y);
        s[k] = total;
    }
    for (std::size_t k = 0; k < c.size(); ++k) {
        double u = total > 0.0 ? s[k] / total : static_cast<double>(k) / static_cast<double>(c.size() - 1);
        c[k].x += (1.0 - u) * dsx + u * dex;
        c[k].y += (1.0 - u) * dsy + u * dey;
    }
    c.front().x = ps.x;
    c.front().y = ps.y;
    c.back().x = pe.x;
    c.back().y = pe.y;
    // Positions are written with 6 significant digits: shifts within that rounding are silent.
    double shift = std::max(std::hypot(dsx, dsy), std::hypot(dex, dey));
    double scale = std::max({1.0, std::fabs(ps.x), std::fabs(ps.y), std::fabs(pe.x), std::fabs(pe.y)});
    if (shift > 5e-6 * scale)
        report(Code::VecCurveWarped,
               "open edge " + std::to_string(e.id) + ": the curve ends up to " + std::to_string(shift) +
                   " away from its vertices; it is warped onto them, as VPaint does on load",
               at(edgeCurveOffsets_[i], ""), {e.id});
}

ReadResult parse(char* buffer, std::size_t size, const ReadOptions& options, Diagnostics& diags, VecFileInfo& info) {
    ReadResult result;
    if (size > options.limits.maxBytes) {
        diags.report(Code::LimitBytes, "the input has " + std::to_string(size) + " bytes, more than the limit of " +
                                           std::to_string(options.limits.maxBytes));
        result.status = ReadStatus::LimitExceeded;
        return result;
    }
    result.sourceMap.lines = LineIndex(buffer, size);
    auto fail = [&](Code code, std::uint64_t offset, std::string msg) {
        diags.report(code, std::move(msg), result.sourceMap.locateOffset(offset));
        result.status = ReadStatus::SyntaxError;
        return std::move(result);
    };
    if (size == 0) return fail(Code::XmlSyntax, 0, "the input is empty");
    // The same XML 1.0 pass as the .vac reader (7.1): nothing is read with a meaning XML
    // does not give it, and what is kept reads back.
    xml::WellFormedError wf;
    pugi::xml_document dom;
    if (!xml::parseWellFormed(buffer, size, dom, wf, xml::kVecNames)) {
        std::string msg = xml::wellFormedMessage(wf, result.sourceMap.lines);
        if (wf.code == Code::XmlSyntax) msg += " (VPaint would silently keep what comes before this point)";
        return fail(wf.code, wf.offset, std::move(msg));
    }
    Reader reader(buffer, size, options, diags, result, info);
    reader.run(dom);
    return result;
}

}  // namespace

ReadResult readVec(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags, VecFileInfo* info) {
    std::vector<char> owned = std::move(bytes);
    VecFileInfo local;
    ReadResult r = parse(owned.data(), owned.size(), options, diags, info ? *info : local);
    return r;
}

ReadResult readVec(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags) {
    return readVec(std::move(bytes), options, diags, nullptr);
}

ReadResult readVec(std::string_view bytes, const ReadOptions& options, Diagnostics& diags, VecFileInfo* info) {
    return readVec(std::vector<char>(bytes.begin(), bytes.end()), options, diags, info);
}

ReadResult readVecFile(const std::string& path, const ReadOptions& options, Diagnostics& diags, VecFileInfo* info) {
    std::vector<char> bytes;
    if (ReadStatus s = readFile(path, bytes, options.limits.maxBytes, diags); s != ReadStatus::Ok) {
        ReadResult r;
        r.status = s;
        return r;
    }
    return readVec(std::move(bytes), options, diags, info);
}

}  // namespace vac
