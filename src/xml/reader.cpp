// SPDX-License-Identifier: MIT
// The XML reader (spec 7): pugixml parses in place; we walk the DOM once, converting every
// attribute with our own locale-independent parsers and reporting each problem with its
// line:column. Nothing here throws for bad input.
#include <algorithm>
#include <cstring>
#include <sstream>

#include <pugixml.hpp>

#include "util/cell_attributes.hpp"
#include "util/cell_scratch.hpp"
#include "util/platform.hpp"
#include "util/number.hpp"
#include "util/utf8.hpp"
#include "vac/version.hpp"
#include "vac/xml.hpp"
#include "xml/dom_checks.hpp"
#include "xml/layer_bodies.hpp"
#include "xml/read_pieces.hpp"
#include "xml/syntax.hpp"

namespace vac {

namespace {

enum class Stage { Meta, Playback, Canvas, Layers };

class Reader {
public:
    // `base` is the input, owned by the caller of run() and read by nobody after it. With
    // `bodies`, `dom` holds `skeleton` (the input without the layers' content, see
    // parseSkeleton) and each layer's content is parsed in place piece by piece, each piece's
    // bytes given back once read; without, `dom` is the whole input parsed in place.
    Reader(char* base, std::size_t size, const ReadOptions& options, Diagnostics& diags, ReadResult& result)
        : base_(base), size_(size), unreleased_(base), opt_(options), diags_(diags), res_(result) {}

    void run(pugi::xml_document& dom, const xml::Skeleton* skeleton);

private:
    char* base_;
    std::size_t size_;
    char* unreleased_;  // the first byte of the input not yet given back (releasePages)
    const xml::Skeleton* skeleton_ = nullptr;
    static constexpr std::size_t kReleaseFrom = std::size_t(16) << 20;  // input bytes
    std::uint32_t pieceDepth_ = 0;  // elements above the nodes of a parsed piece (<vac>, <layer>)
    const ReadOptions& opt_;
    Diagnostics& diags_;
    ReadResult& res_;
    bool newerMinor_ = false;
    bool stopped_ = false;  // a limit was exceeded: stop reading
    int layer_ = -1;
    std::string path_;  // element path of the element being read, for diagnostics
    // The cell element being read: its path suffix is built only when a diagnostic needs it.
    const char* cellName_ = nullptr;
    const char* cellId_ = nullptr;
    std::vector<Id> cellIds_;  // the id of the cell being read, for diagnostics (0 or 1 entry)
    // The cell type of each child element of the layer being read (xml::LayerBody::types),
    // found once: by the 7.1 pass for a layer read in pieces, else by reserveCells().
    const std::vector<std::uint8_t>* childTypes_ = nullptr;
    std::vector<std::uint8_t> ownChildTypes_;
    // Reused: readCell resets only the cell it reads, so no cell is built and destroyed per
    // element.
    detail::CellScratch scratch_;

    // --- locations ---------------------------------------------------------------------
    // Offset in the input of a byte pugixml points at (in the input or in the skeleton);
    // kNoOffset for a string that is in neither.
    std::uint64_t offsetOf(const char* p) const {
        if (p >= base_ && p <= base_ + size_) return static_cast<std::uint64_t>(p - base_);
        return skeleton_ ? skeleton_->offsetOf(p) : kNoOffset;
    }
    std::uint64_t nodeOffset(pugi::xml_node n) const {
        const char* start = nullptr;  // where pugixml's offset_debug measures from
        switch (n.type()) {
            case pugi::node_element:
            case pugi::node_declaration:
            case pugi::node_pi: start = n.name(); break;
            case pugi::node_pcdata:
            case pugi::node_cdata:
            case pugi::node_comment:
            case pugi::node_doctype: start = n.value(); break;
            default: return kNoOffset;
        }
        std::uint64_t o = offsetOf(start);
        if (o == kNoOffset || o == 0) return kNoOffset;
        return o - 1;  // point at '<'
    }
    std::uint64_t attrOffset(pugi::xml_node n, pugi::xml_attribute a, std::size_t within = 0) const {
        std::uint64_t o = offsetOf(a.value());
        return o != kNoOffset ? o + within : nodeOffset(n);
    }
    Location at(std::uint64_t offset, std::string path) const {
        Location l = res_.sourceMap.locateOffset(offset);
        l.path = std::move(path);
        return l;
    }
    std::string currentPath() const {
        if (!cellName_) return path_;
        std::string p = path_ + "/" + cellName_;
        if (cellId_) {
            // Every diagnostic of the cell copies the path: keep the id's share of it bounded,
            // or a long id times many bad attributes costs quadratic time (spec 8.3).
            constexpr std::size_t kMaxIdInPath = 24;
            std::string_view id(cellId_, strnlen(cellId_, kMaxIdInPath + 1));
            p += "[@id=";
            detail::appendPathText(p, id.substr(0, kMaxIdInPath));
            if (id.size() > kMaxIdInPath) p += "...";
            p += "]";
        }
        return p;
    }
    Location atNode(pugi::xml_node n) const { return at(nodeOffset(n), currentPath()); }
    Location atAttr(pugi::xml_node n, pugi::xml_attribute a, std::size_t within = 0) const {
        return at(attrOffset(n, a, within), currentPath() + "/@" + a.name());
    }

    void report(Code code, std::string msg, Location loc, std::vector<Id> cells = {}) {
        Diagnostic d;
        d.code = code;
        d.severity = codeInfo(code).severity;
        // In a file of a newer minor version, unknown content is expected: say so quietly.
        if (newerMinor_ && (code == Code::UnknownElement || code == Code::UnknownAttribute))
            d.severity = Severity::Info;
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
    void syntaxError(pugi::xml_node n, pugi::xml_attribute a, const xml::SyntaxError& e, const std::vector<Id>& cells) {
        report(e.code, std::string("attribute '") + a.name() + "': " + e.message, atAttr(n, a, e.offset), cells);
    }

    // --- values --------------------------------------------------------------------------
    static std::string_view sv(pugi::xml_attribute a) {
        const char* v = a.value();
        return std::string_view(v, std::strlen(v));
    }
    bool checkString(pugi::xml_node n, pugi::xml_attribute a, std::string_view s, const std::vector<Id>& cells = {}) {
        if (s.size() > opt_.limits.maxStringBytes) {
            report(Code::LimitString,
                   std::string("attribute '") + a.name() + "' is longer than the limit of " +
                       std::to_string(opt_.limits.maxStringBytes) + " bytes",
                   atAttr(n, a), cells);
            return false;
        }
        if (!detail::isValidXmlString(s.data(), s.size())) {
            report(Code::BadString,
                   std::string("attribute '") + a.name() + "' is not valid UTF-8 or holds a control character",
                   atAttr(n, a), cells);
            return false;
        }
        return true;
    }
    template <class F>
    bool value(pugi::xml_node n, pugi::xml_attribute a, const std::vector<Id>& cells, F&& parse) {
        xml::SyntaxError e;
        if (parse(sv(a), e)) return true;
        syntaxError(n, a, e, cells);
        return false;
    }
    bool number(pugi::xml_node n, pugi::xml_attribute a, double& out, const std::vector<Id>& cells = {}) {
        return value(n, a, cells, [&](std::string_view s, xml::SyntaxError& e) { return xml::parseNumber(s, out, e); });
    }
    bool vec2(pugi::xml_node n, pugi::xml_attribute a, Vec2& out, const std::vector<Id>& cells = {}) {
        return value(n, a, cells, [&](std::string_view s, xml::SyntaxError& e) { return xml::parseVec2(s, out, e); });
    }
    bool boolean(pugi::xml_node n, pugi::xml_attribute a, bool& out, const std::vector<Id>& cells = {}) {
        return value(n, a, cells, [&](std::string_view s, xml::SyntaxError& e) { return xml::parseBool(s, out, e); });
    }
    bool color(pugi::xml_node n, pugi::xml_attribute a, Color& out, const std::vector<Id>& cells = {}) {
        return value(n, a, cells, [&](std::string_view s, xml::SyntaxError& e) { return xml::parseColor(s, out, e); });
    }
    bool id(pugi::xml_node n, pugi::xml_attribute a, Id& out, const std::vector<Id>& cells = {}) {
        return value(n, a, cells, [&](std::string_view s, xml::SyntaxError& e) { return xml::parseId(s, out, e); });
    }
    template <class E, std::size_t N>
    bool keyword(pugi::xml_node n, pugi::xml_attribute a, E& out, const char* const (&names)[N],
                 const std::vector<Id>& cells = {}) {
        std::string_view s = sv(a);
        for (std::size_t i = 0; i < N; ++i)
            if (s == names[i]) {
                out = static_cast<E>(i);
                return true;
            }
        std::string list;
        for (std::size_t i = 0; i < N; ++i) list += (i ? ", " : "") + std::string(names[i]);
        report(Code::BadValue, std::string("attribute '") + a.name() + "' must be one of " + list, atAttr(n, a), cells);
        return false;
    }

    // --- unknown content ---------------------------------------------------------------
    void unknownAttribute(pugi::xml_node n, pugi::xml_attribute a, Extras& extras, const std::vector<Id>& cells = {}) {
        std::string_view name(a.name());
        bool extension = name.find(':') != std::string_view::npos;
        if (!extension || newerMinor_ || !opt_.keepExtras)
            report(Code::UnknownAttribute,
                   std::string("unknown attribute '") + a.name() + "' on <" + n.name() + ">" +
                       (opt_.keepExtras ? " (kept)" : " (dropped)"),
                   atAttr(n, a), cells);
        if (!opt_.keepExtras) return;
        // The name too: pugixml takes any bytes in a name, and the binary encoding (and any
        // XML tool) would refuse to carry one that is not UTF-8.
        if (!checkString(n, a, name, cells) || !checkString(n, a, sv(a), cells)) return;
        extras.attributes.push_back({std::string(name), std::string(sv(a))});
    }

    void unknownElement(pugi::xml_node child, Extras& extras, const std::vector<Id>& cells = {}) {
        std::string_view name(child.name());
        bool extension = name.find(':') != std::string_view::npos;
        std::string saved = path_;
        path_ = currentPath() + "/" + child.name();
        const char* savedCell = cellName_;
        cellName_ = nullptr;
        if (!extension || newerMinor_ || !opt_.keepExtras)
            report(Code::UnknownElement,
                   std::string("unknown element <") + child.name() + ">" + (opt_.keepExtras ? " (kept)" : " (dropped)"),
                   atNode(child), cells);
        if (checkDepth(child, cells) && opt_.keepExtras) {
            std::string text = xml::keptElementText(child);
            if (text.size() > opt_.limits.maxStringBytes)
                report(
                    Code::LimitString,
                    "kept element is longer than the limit of " + std::to_string(opt_.limits.maxStringBytes) + " bytes",
                    atNode(child), cells);
            else if (!detail::isValidXmlString(text.data(), text.size()))
                report(Code::BadString, "kept element holds invalid UTF-8 or a control character", atNode(child),
                       cells);
            else extras.elements.push_back(std::move(text));
        }
        path_ = saved;
        cellName_ = savedCell;
    }

    // Nesting limit (spec 8) for an unknown element, kept or dropped, and its subtree: depth
    // counted from <vac> = 1, so that an element is as deep here as anywhere else.
    bool checkDepth(pugi::xml_node root, const std::vector<Id>& cells) {
        std::uint32_t depth = pieceDepth_;
        for (pugi::xml_node p = root; p && p.type() == pugi::node_element; p = p.parent()) ++depth;
        pugi::xml_node deep = depth > opt_.limits.maxDepth ? root : xml::tooDeep(root, depth, opt_.limits.maxDepth);
        if (!deep) return true;
        report(Code::LimitDepth, "elements are nested deeper than the limit of " + std::to_string(opt_.limits.maxDepth),
               atNode(deep), cells);
        return false;
    }

    // Text, comments and PIs between elements: whitespace only.
    bool isElement(pugi::xml_node c, const std::vector<Id>& cells = {}) {
        switch (c.type()) {
            case pugi::node_element: return true;
            case pugi::node_pcdata:
            case pugi::node_cdata: {
                const char* t = c.value();
                for (; *t; ++t)
                    if (!detail::isSpace(*t)) {
                        report(Code::UnexpectedText, "text content is not allowed here", atNode(c), cells);
                        break;
                    }
                return false;
            }
            default: return false;
        }
    }

    void missing(pugi::xml_node n, const char* attr, const std::vector<Id>& cells = {}) {
        report(Code::MissingAttribute, std::string("<") + n.name() + "> requires attribute '" + attr + "'", atNode(n),
               cells);
    }

    // --- elements --------------------------------------------------------------------------
    void readRoot(pugi::xml_node root);
    void readMeta(pugi::xml_node n);
    void readPlayback(pugi::xml_node n);
    void readCanvas(pugi::xml_node n);
    void readLayer(pugi::xml_node n);
    void readBackground(pugi::xml_node n, Layer& layer);
    void reserveCells(pugi::xml_node n, Layer& layer);
    void reserve(Layer& layer, const PerKind<std::size_t>& counts, std::size_t total);
    // What readLayer counts over the children of a layer, wherever they were parsed.
    struct LayerWalk {
        bool cellsStarted = false;
        std::uint64_t cells = 0;
        std::size_t k = 0;  // index of the child element, for childTypes_
    };
    bool readLayerChildren(pugi::xml_node first, Layer& layer, LayerWalk& walk);
    void readLayerPieces(const xml::LayerBody& body, Layer& layer);
    void readCell(pugi::xml_node n, Layer& layer, CellType type);

    // What readCell gathers of one cell besides its scratch cell, until the cell is added.
    struct CellRead {
        CellType type;
        CellKind kind;
        const detail::CellSpec& spec;
        Id id = 0;
        double time = 0.0;
        Color color{};
        Extras extras{};
        unsigned seen = 0;  // attributeBit of every known attribute met
    };
    Id startCell(pugi::xml_node n);
    void readCellAttribute(pugi::xml_node n, pugi::xml_attribute a, unsigned bit, CellRead& cell);
    void readSide(pugi::xml_node n, pugi::xml_attribute a, bool before, CellType type);
    void readCellChildren(pugi::xml_node n, Extras& extras);
    void addCell(pugi::xml_node n, Layer& layer, CellRead& read);
    // A list-valued attribute: parse(text, error) fills the scratch cell or says what is wrong.
    template <class F>
    void list(pugi::xml_node n, pugi::xml_attribute a, F&& parse) {
        xml::SyntaxError e;
        if (!parse(sv(a), e)) syntaxError(n, a, e, cellIds_);
    }
};

const char* const kWinding[] = {"evenodd", "nonzero", "positive", "negative"};
const char* const kPlayMode[] = {"normal", "loop", "bounce"};
const char* const kRepeat[] = {"norepeat", "repeatx", "repeaty", "repeat"};

// name == lit (util/cell_attributes.hpp).
template <std::size_t N>
bool is(const char* name, const char (&lit)[N]) {
    return detail::sameName(name, lit);
}

// The cell elements' names by length: the eight names have eight lengths (checked below), so
// the length picks the only candidate and one comparison confirms it (this runs once per cell).
struct CellNamesByLength {
    static constexpr std::size_t kMax = 32;
    static constexpr std::uint8_t kNone = 0xFF;
    std::uint8_t type[kMax] = {};
    const char* name[kMax] = {};
    bool distinct = true;
    constexpr CellNamesByLength() {
        for (std::uint8_t& t : type) t = kNone;
#define VAC_CELL_TYPE(Type, Kind, closed, xmlName)             \
    distinct = distinct && type[sizeof(xmlName) - 1] == kNone; \
    name[sizeof(xmlName) - 1] = xmlName;                       \
    type[sizeof(xmlName) - 1] = static_cast<std::uint8_t>(CellType::Type);
#include "vac/cells.def"
    }
};
constexpr CellNamesByLength kCellNamesByLength;
static_assert(kCellNamesByLength.distinct, "cellTypeFromName needs cell names of distinct lengths");

bool cellTypeFromName(std::string_view name, CellType& type) {
    if (name.size() >= CellNamesByLength::kMax) return false;
    const std::uint8_t t = kCellNamesByLength.type[name.size()];
    if (t == CellNamesByLength::kNone) return false;
    if (std::memcmp(name.data(), kCellNamesByLength.name[name.size()], name.size()) != 0) return false;
    type = static_cast<CellType>(t);
    return true;
}

bool isKnownElementName(const char* name) {
    CellType t;
    static const char* const others[] = {"vac", "meta", "playback", "canvas", "layer", "background"};
    for (const char* o : others)
        if (std::strcmp(name, o) == 0) return true;
    return cellTypeFromName(name, t);
}

void Reader::run(pugi::xml_document& dom, const xml::Skeleton* skeleton) {
    skeleton_ = skeleton;
    pugi::xml_node root;
    for (pugi::xml_node c = dom.first_child(); c; c = c.next_sibling())
        if (c.type() == pugi::node_element) {
            root = c;
            break;
        }
    if (!root) {
        report(Code::NotVac, "the document has no root element", at(0, ""));
        res_.status = ReadStatus::NotVac;
        return;
    }
    path_ = std::string("/") + root.name();
    // Our own elements are at most 3 deep (<vac>, <layer>, a cell); unknown ones are checked
    // where they are met (checkDepth). Below 3 the limit can cut our own elements too.
    if (opt_.limits.maxDepth < 3) {
        pugi::xml_node deep = opt_.limits.maxDepth == 0 ? root : xml::tooDeep(root, 1, opt_.limits.maxDepth);
        if (deep) {
            report(Code::LimitDepth,
                   "elements are nested deeper than the limit of " + std::to_string(opt_.limits.maxDepth),
                   atNode(deep));
            return;
        }
    }
    if (std::strcmp(root.name(), "vac") != 0) {
        report(Code::NotVac, std::string("the root element is <") + root.name() + ">, not <vac>", atNode(root));
        res_.status = ReadStatus::NotVac;
        return;
    }
    readRoot(root);
}

void Reader::readRoot(pugi::xml_node root) {
    Document& doc = res_.document;
    pugi::xml_attribute version = root.attribute("version");
    if (!version) {
        report(Code::BadVersion, "<vac> requires attribute 'version' (e.g. version=\"1.0\")", atNode(root));
        res_.status = ReadStatus::UnsupportedVersion;
        return;
    }
    if (!xml::parseVersion(sv(version), doc.versionMajor, doc.versionMinor)) {
        report(Code::BadVersion, std::string("version '") + version.value() + "' is not MAJOR.MINOR",
               atAttr(root, version));
        res_.status = ReadStatus::UnsupportedVersion;
        return;
    }
    if (doc.versionMajor != VAC_FORMAT_VERSION_MAJOR) {
        report(Code::UnsupportedVersion,
               "format version " + std::to_string(doc.versionMajor) + "." + std::to_string(doc.versionMinor) +
                   " is not supported: this reader reads 1.x",
               atAttr(root, version));
        res_.status = ReadStatus::UnsupportedVersion;
        return;
    }
    if (doc.versionMinor > VAC_FORMAT_VERSION_MINOR) {
        newerMinor_ = true;
        report(Code::NewerMinorVersion,
               "format version 1." + std::to_string(doc.versionMinor) +
                   " is newer than this reader (1.0): unknown content is kept but not checked",
               atAttr(root, version));
    }
    for (pugi::xml_attribute a : root.attributes())
        if (std::strcmp(a.name(), "version") != 0) unknownAttribute(root, a, doc.extras);

    Stage stage = Stage::Meta;
    std::size_t layerCount = 0;
    for (pugi::xml_node c = root.first_child(); c && !stopped_; c = c.next_sibling()) {
        if (!isElement(c)) continue;
        const char* name = c.name();
        std::string saved = path_;
        auto outOfPlace = [&]() {
            path_ += std::string("/") + name;
            report(Code::ElementOrder,
                   std::string("<") + name +
                       "> is out of place or repeated: <vac> holds meta*, playback?, canvas?, layer* in this order",
                   atNode(c));
            path_ = saved;
        };
        auto order = [&](Stage s, bool repeated) {
            if (stage > s || repeated) {
                outOfPlace();
                return false;
            }
            stage = s;
            return true;
        };
        if (std::strcmp(name, "meta") == 0) {
            if (order(Stage::Meta, false)) readMeta(c);
        } else if (std::strcmp(name, "playback") == 0) {
            if (order(Stage::Playback, doc.playback.has_value())) readPlayback(c);
        } else if (std::strcmp(name, "canvas") == 0) {
            if (order(Stage::Canvas, doc.canvas.has_value())) readCanvas(c);
        } else if (std::strcmp(name, "layer") == 0) {
            stage = Stage::Layers;
            if (++layerCount > opt_.limits.maxLayers) {
                report(Code::LimitLayers, "more layers than the limit of " + std::to_string(opt_.limits.maxLayers),
                       atNode(c));
                break;
            }
            readLayer(c);
        } else if (isKnownElementName(name)) {
            path_ += std::string("/") + name;
            report(Code::ElementOrder, std::string("<") + name + "> cannot be a child of <vac>", atNode(c));
        } else {
            unknownElement(c, doc.extras);
        }
        path_ = saved;
    }
}

void Reader::readMeta(pugi::xml_node n) {
    path_ += "/meta";
    MetaEntry m;
    bool hasKey = false, hasValue = false;
    for (pugi::xml_attribute a : n.attributes()) {
        const char* name = a.name();
        if (std::strcmp(name, "key") == 0) {
            hasKey = checkString(n, a, sv(a));
            m.key = a.value();
        } else if (std::strcmp(name, "value") == 0) {
            hasValue = checkString(n, a, sv(a));
            m.value = a.value();
        } else {
            // meta carries no Extras of its own: unknown attributes are reported and dropped.
            report(Code::UnknownAttribute, std::string("unknown attribute '") + name + "' on <meta> (dropped)",
                   atAttr(n, a));
        }
    }
    if (!n.attribute("key")) missing(n, "key");
    if (!n.attribute("value")) missing(n, "value");
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
        if (isElement(c))
            report(Code::UnknownElement, std::string("<meta> has no child elements: <") + c.name() + "> dropped",
                   atNode(c));
    if (hasKey && hasValue) res_.document.meta.push_back(std::move(m));
}

void Reader::readPlayback(pugi::xml_node n) {
    path_ += "/playback";
    Playback p;
    bool hasStart = false, hasEnd = false, hasFps = false;
    for (pugi::xml_attribute a : n.attributes()) {
        const char* name = a.name();
        if (std::strcmp(name, "start") == 0) {
            hasStart = true;
            number(n, a, p.start);
        } else if (std::strcmp(name, "end") == 0) {
            hasEnd = true;
            number(n, a, p.end);
        } else if (std::strcmp(name, "fps") == 0) {
            hasFps = true;
            if (number(n, a, p.fps) && !(p.fps > 0.0))
                report(Code::BadValue, "attribute 'fps' must be positive", atAttr(n, a));
        } else if (std::strcmp(name, "mode") == 0) {
            keyword(n, a, p.mode, kPlayMode);
        } else if (std::strcmp(name, "subframes") == 0) {
            boolean(n, a, p.subframes);
        } else {
            unknownAttribute(n, a, p.extras);
        }
    }
    if (!hasStart) missing(n, "start");
    if (!hasEnd) missing(n, "end");
    if (!hasFps) missing(n, "fps");
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
        if (isElement(c)) unknownElement(c, p.extras);
    res_.document.playback = std::move(p);
}

void Reader::readCanvas(pugi::xml_node n) {
    path_ += "/canvas";
    Canvas cv;
    bool has[4] = {false, false, false, false};
    static const char* const names[4] = {"x", "y", "width", "height"};
    double* fields[4] = {&cv.x, &cv.y, &cv.width, &cv.height};
    for (pugi::xml_attribute a : n.attributes()) {
        int k = -1;
        for (int i = 0; i < 4; ++i)
            if (std::strcmp(a.name(), names[i]) == 0) k = i;
        if (k < 0) {
            unknownAttribute(n, a, cv.extras);
            continue;
        }
        has[k] = true;
        if (number(n, a, *fields[k]) && k >= 2 && !(*fields[k] >= 0.0))
            report(Code::BadValue, std::string("attribute '") + names[k] + "' must not be negative", atAttr(n, a));
    }
    for (int i = 0; i < 4; ++i)
        if (!has[i]) missing(n, names[i]);
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
        if (isElement(c)) unknownElement(c, cv.extras);
    res_.document.canvas = std::move(cv);
}

void Reader::readLayer(pugi::xml_node n) {
    Document& doc = res_.document;
    layer_ = static_cast<int>(doc.layers.size());
    path_ += "/layer[" + std::to_string(layer_) + "]";
    doc.layers.emplace_back();
    res_.sourceMap.layers.emplace_back();
    res_.sourceMap.layers.back().offset = nodeOffset(n);
    Layer& layer = doc.layers.back();
    for (pugi::xml_attribute a : n.attributes()) {
        if (std::strcmp(a.name(), "name") == 0) {
            if (checkString(n, a, sv(a))) layer.name = a.value();
        } else if (std::strcmp(a.name(), "visible") == 0) {
            boolean(n, a, layer.visible);
        } else {
            unknownAttribute(n, a, layer.extras);
        }
    }
    if (skeleton_) {  // one body per <layer> child of the root, in order
        if (static_cast<std::size_t>(layer_) < skeleton_->bodies.size()) {
            const xml::LayerBody& body = skeleton_->bodies[static_cast<std::size_t>(layer_)];
            reserve(layer, body.cells, body.cellElements);
            childTypes_ = &body.types;
            readLayerPieces(body, layer);
        }
    } else {
        reserveCells(n, layer);
        LayerWalk walk;
        readLayerChildren(n.first_child(), layer, walk);
    }
    layer_ = -1;
}

// The layer's content, one piece at a time: each is parsed in place as a fragment, read, and
// its tree and bytes given back before the next (nothing refers to them once read).
void Reader::readLayerPieces(const xml::LayerBody& body, Layer& layer) {
    LayerWalk walk;
    pugi::xml_document piece;
    pieceDepth_ = 2;
    std::size_t from = body.begin;
    for (std::size_t to : body.cuts) {
        if (stopped_) break;
        pugi::xml_parse_result pr = piece.load_buffer_inplace(
            base_ + from, to - from, pugi::parse_default | pugi::parse_fragment, pugi::encoding_utf8);
        if (!pr) {  // not expected after the 7.1 pass; never read as content
            report(Code::XmlSyntax, std::string("not well-formed XML: ") + pr.description(),
                   at(from + static_cast<std::uint64_t>(pr.offset), currentPath()));
            stopped_ = true;
            res_.status = ReadStatus::SyntaxError;
            break;
        }
        bool more = readLayerChildren(piece.first_child(), layer, walk);
        piece.reset();
        // Below a few MiB what is given back would only be faulted in again by the cells that
        // follow (fresh pages cost more than the bytes are worth there).
        if (size_ >= kReleaseFrom) unreleased_ = util::releasePages(unreleased_, base_ + to);
        if (!more) break;
        from = to;
    }
    pieceDepth_ = 0;
}

// The children of a layer from `first` on: false once the cell limit stops the layer.
bool Reader::readLayerChildren(pugi::xml_node first, Layer& layer, LayerWalk& walk) {
    const std::vector<std::uint8_t>& types = *childTypes_;
    for (pugi::xml_node c = first; c && !stopped_; c = c.next_sibling()) {
        if (!isElement(c)) continue;
        const std::size_t k = walk.k++;
        const char* name = c.name();
        CellType type = CellType::KeyVertex;
        bool cell = false;
        if (k < types.size()) {  // past the cell limit the count stopped early
            cell = types[k] != xml::kNotACell;
            if (cell) type = static_cast<CellType>(types[k]);
        } else {
            cell = cellTypeFromName(name, type);
        }
        if (cell) {
            walk.cellsStarted = true;
            if (++walk.cells > opt_.limits.maxCells) {
                report(Code::LimitCells,
                       "the layer has more cells than the limit of " + std::to_string(opt_.limits.maxCells), atNode(c));
                return false;
            }
            readCell(c, layer, type);
            continue;
        }
        std::string saved = path_;
        if (std::strcmp(name, "background") == 0) {
            path_ += "/background";
            if (walk.cellsStarted || layer.background)
                report(Code::ElementOrder, "<background> must come once, before the cells of its layer", atNode(c));
            else readBackground(c, layer);
        } else if (isKnownElementName(name)) {
            path_ += std::string("/") + name;
            report(Code::ElementOrder, std::string("<") + name + "> cannot be a child of <layer>", atNode(c));
        } else {
            unknownElement(c, layer.extras);
        }
        path_ = saved;
    }
    return true;
}

// Sizes the layer's arrays (and its source map) once, from a count of the cell elements:
// growing them by doubling copies them and touches fresh memory several times over, which
// costs more than the count on large files (fresh pages are slow, perf-limits.md).
void Reader::reserveCells(pugi::xml_node n, Layer& layer) {
    PerKind<std::size_t> counts;
    std::size_t total = 0;
    ownChildTypes_.clear();
    childTypes_ = &ownChildTypes_;
    for (pugi::xml_node c = n.first_child(); c && total < opt_.limits.maxCells; c = c.next_sibling()) {
        if (c.type() != pugi::node_element) continue;
        CellType type;
        bool cell = cellTypeFromName(c.name(), type);
        ownChildTypes_.push_back(cell ? static_cast<std::uint8_t>(type) : xml::kNotACell);
        if (!cell) continue;
        ++counts[kindOf(type)];
        ++total;
    }
    reserve(layer, counts, total);
}

void Reader::reserve(Layer& layer, const PerKind<std::size_t>& counts, std::size_t total) {
    auto& offsets = res_.sourceMap.layers.back().cells;
    for (CellKind k : kCellKinds) {
        visitCells(layer, k, [&](auto& cells) { cells.reserve(counts[k]); });
        offsets[k].reserve(counts[k]);
    }
    layer.order.reserve(total);
}

void Reader::readBackground(pugi::xml_node n, Layer& layer) {
    Background b;
    for (pugi::xml_attribute a : n.attributes()) {
        const char* name = a.name();
        if (std::strcmp(name, "color") == 0) {
            color(n, a, b.color);
        } else if (std::strcmp(name, "image") == 0) {
            if (checkString(n, a, sv(a))) b.image = a.value();
        } else if (std::strcmp(name, "position") == 0) {
            vec2(n, a, b.position);
        } else if (std::strcmp(name, "size") == 0) {
            if (sv(a) == "cover") {
                b.cover = true;
            } else {
                b.cover = false;
                vec2(n, a, b.size);
            }
        } else if (std::strcmp(name, "repeat") == 0) {
            keyword(n, a, b.repeat, kRepeat);
        } else if (std::strcmp(name, "opacity") == 0) {
            if (number(n, a, b.opacity) && !(b.opacity >= 0.0 && b.opacity <= 1.0))
                report(Code::BadValue, "attribute 'opacity' must be in [0, 1]", atAttr(n, a));
        } else if (std::strcmp(name, "hold") == 0) {
            boolean(n, a, b.hold);
        } else {
            unknownAttribute(n, a, b.extras);
        }
    }
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
        if (isElement(c)) unknownElement(c, b.extras);
    layer.background = std::move(b);
}

using namespace detail::attr;
using detail::attributeBit;
using detail::attributeName;
using detail::specOf;

// The id first, so that every later diagnostic names the cell: sets cellName_, cellId_ and
// cellIds_ (empty when the id is missing or unreadable) and returns the id read.
Id Reader::startCell(pugi::xml_node n) {
    Id cellId = 0;
    cellIds_.clear();                                  // reused: no allocation per cell
    pugi::xml_attribute idAttr = n.first_attribute();  // where writers put it
    if (!idAttr || !is(idAttr.name(), "id")) idAttr = n.attribute("id");
    cellName_ = n.name();
    if (idAttr) {
        cellId_ = idAttr.value();
        if (id(n, idAttr, cellId)) cellIds_.push_back(cellId);
    }
    return cellId;
}

void Reader::readCell(pugi::xml_node n, Layer& layer, CellType type) {
    struct CellScope {  // the path of diagnostics names this cell until we return
        Reader& r;
        ~CellScope() { r.cellName_ = r.cellId_ = nullptr; }
    } scope{*this};
    CellRead cell{type, kindOf(type), specOf(type), 0, 0.0, Color{}, Extras{}, 0};
    cell.id = startCell(n);
    // The cell read starts from its defaults (the others are never read).
    scratch_.visit(cell.kind, [](auto& c) { c = std::decay_t<decltype(c)>{}; });
    scratch_.get<KeyEdge>().closed = type == CellType::KeyClosedEdge;
    scratch_.get<InbetweenEdge>().closed = type == CellType::InbetweenClosedEdge;

    for (pugi::xml_attribute a : n.attributes()) {
        if (stopped_) return;
        unsigned bit = attributeBit(a.name());
        if (!(bit & cell.spec.allowed)) {
            unknownAttribute(n, a, cell.extras, cellIds_);
            continue;
        }
        cell.seen |= bit;
        readCellAttribute(n, a, bit, cell);
    }
    if (stopped_) return;
    unsigned absent = cell.spec.required & ~cell.seen;
    for (unsigned bit = 1; absent; bit <<= 1)
        if (absent & bit) {
            missing(n, attributeName(bit), cellIds_);
            absent &= ~bit;
        }
    readCellChildren(n, cell.extras);
    // A cell whose id is missing or unreadable is not added: nothing could reference it.
    if (!(cell.seen & A_id) || cellIds_.empty()) return;
    addCell(n, layer, cell);
}

// One known attribute of the cell (bit is its attributeBit), into the scratch cell of its type.
void Reader::readCellAttribute(pugi::xml_node n, pugi::xml_attribute a, unsigned bit, CellRead& cell) {
    const std::vector<Id>& cells = cellIds_;
    const Limits& lim = opt_.limits;
    KeyVertex& kv = scratch_.get<KeyVertex>();
    KeyEdge& ke = scratch_.get<KeyEdge>();
    KeyFace& kf = scratch_.get<KeyFace>();
    InbetweenEdge& ie = scratch_.get<InbetweenEdge>();
    InbetweenFace& iff = scratch_.get<InbetweenFace>();
    switch (bit) {
        case A_id: break;
        case A_time: number(n, a, cell.time, cells); break;
        case A_color: color(n, a, cell.color, cells); break;
        case A_winding: {
            WindingRule w = WindingRule::EvenOdd;
            keyword(n, a, w, kWinding, cells);
            kf.winding = iff.winding = w;
            break;
        }
        case A_position: vec2(n, a, kv.position, cells); break;
        case A_curve:
            list(n, a, [&](std::string_view s, xml::SyntaxError& e) { return xml::parseCurve(s, ke.curve, lim, e); });
            break;
        case A_start:
        case A_end:
            if (cell.type == CellType::KeyOpenEdge) {
                id(n, a, bit == A_start ? ke.start : ke.end, cells);
            } else {
                AnimatedVertex& av = bit == A_start ? ie.start : ie.end;
                list(n, a,
                     [&](std::string_view s, xml::SyntaxError& e) { return xml::parseAnimatedVertex(s, av, lim, e); });
            }
            break;
        case A_cycles:
            if (cell.type == CellType::KeyFace)
                list(n, a, [&](std::string_view s, xml::SyntaxError& e) {
                    return xml::parseCycleList(s, kf.cycles, lim, e);
                });
            else
                list(n, a, [&](std::string_view s, xml::SyntaxError& e) {
                    return xml::parseAnimatedCycleList(s, iff.cycles, lim, e);
                });
            break;
        case A_before:
        case A_after: readSide(n, a, bit == A_before, cell.type); break;
        default: break;
    }
}

// 'before' or 'after' of an inbetween cell: what it holds depends on the cell's type.
void Reader::readSide(pugi::xml_node n, pugi::xml_attribute a, bool before, CellType type) {
    const Limits& lim = opt_.limits;
    InbetweenVertex& iv = scratch_.get<InbetweenVertex>();
    InbetweenEdge& ie = scratch_.get<InbetweenEdge>();
    InbetweenFace& iff = scratch_.get<InbetweenFace>();
    switch (type) {
        case CellType::InbetweenVertex: id(n, a, before ? iv.before : iv.after, cellIds_); break;
        case CellType::InbetweenOpenEdge:
            list(n, a, [&](std::string_view s, xml::SyntaxError& e) {
                return xml::parsePath(s, before ? ie.beforePath : ie.afterPath, lim, e);
            });
            break;
        case CellType::InbetweenClosedEdge:
            list(n, a, [&](std::string_view s, xml::SyntaxError& e) {
                return xml::parseCycle(s, before ? ie.beforeCycle : ie.afterCycle, lim, e);
            });
            break;
        case CellType::InbetweenFace:
            list(n, a, [&](std::string_view s, xml::SyntaxError& e) {
                return xml::parseIdList(s, before ? iff.beforeFaces : iff.afterFaces, lim, e);
            });
            break;
        default: break;
    }
}

// A cell holds no elements of ours; unknown ones are kept in its extras (spec 7.4).
void Reader::readCellChildren(pugi::xml_node n, Extras& extras) {
    for (pugi::xml_node c = n.first_child(); c && !stopped_; c = c.next_sibling()) {
        if (!isElement(c, cellIds_)) continue;
        if (isKnownElementName(c.name()))
            report(Code::ElementOrder, std::string("<") + c.name() + "> cannot be inside a cell", atNode(c), cellIds_);
        else unknownElement(c, extras, cellIds_);
    }
}

// Moves the scratch cell of the cell's type into the layer, with its source offset.
void Reader::addCell(pugi::xml_node n, Layer& layer, CellRead& read) {
    auto& offsets = res_.sourceMap.layers.back().cells;
    std::uint64_t offset = nodeOffset(n);
    const CellKind kind = read.kind;
    scratch_.visit(kind, [&](auto& cell) {
        using C = std::decay_t<decltype(cell)>;
        if constexpr (isKey(CellTraits<C>::kind)) cell.time = read.time;
        cell.id = read.id;
        cell.color = read.color;
        cell.extras = std::move(read.extras);
        auto& vec = CellTraits<C>::cells(layer);
        layer.order.push_back(CellRef{kind, static_cast<std::uint32_t>(vec.size())});
        vec.push_back(std::move(cell));
        offsets[kind].push_back(offset);
    });
}

ReadResult parse(char* buffer, std::size_t size, const ReadOptions& options, Diagnostics& diags,
                 std::size_t pieceBytes) {
    ReadResult result;
    if (size > options.limits.maxBytes) {
        diags.report(Code::LimitBytes, "the input has " + std::to_string(size) + " bytes, more than the limit of " +
                                           std::to_string(options.limits.maxBytes));
        result.status = ReadStatus::LimitExceeded;
        return result;
    }
    result.sourceMap.lines = LineIndex(buffer, size);
    auto fail = [&](Code code, ReadStatus status, std::uint64_t offset, std::string msg) {
        diags.report(code, std::move(msg), result.sourceMap.locateOffset(offset));
        result.status = status;
        return std::move(result);
    };
    if (size == 0) return fail(Code::XmlSyntax, ReadStatus::SyntaxError, 0, "the input is empty");
    // pugixml is not a conforming XML processor: it parses only what our own pass calls
    // well-formed (spec 7.1), so that nothing is read with another meaning. The same pass finds
    // the layers' content, which is parsed piece by piece (Reader::readLayerPieces) unless the
    // depth limit is below the depth of cells (run() then checks the whole tree first), a
    // layer's content cannot be cut exactly (LayerBodyFinder) or pieceBytes is 0.
    xml::Skeleton skeleton;
    xml::LayerBodyFinder finder(buffer, size, pieceBytes, options.limits.maxCells, cellTypeFromName, skeleton.bodies);
    const bool cut = options.limits.maxDepth >= 3 && pieceBytes > 0;
    xml::WellFormedError wf;
    if (!xml::checkWellFormed(buffer, size, wf, xml::kVacNames, cut ? &finder : nullptr))
        return fail(wf.code, ReadStatus::SyntaxError, wf.offset, xml::wellFormedMessage(wf, result.sourceMap.lines));
    const bool pieces = cut && finder.exact();
    if (pieces) skeleton.build(buffer, size);
    pugi::xml_document dom;
    char* text = pieces ? skeleton.bytes.data() : buffer;
    if (!xml::parseChecked(text, pieces ? skeleton.bytes.size() : size, dom, wf)) {
        std::uint64_t at = pieces ? skeleton.offsetOf(text + wf.offset) : wf.offset;
        return fail(wf.code, ReadStatus::SyntaxError, at, xml::wellFormedMessage(wf, result.sourceMap.lines));
    }

    Reader reader(buffer, size, options, diags, result);
    reader.run(dom, pieces ? &skeleton : nullptr);
    return result;
}

}  // namespace

ReadResult readXml(std::vector<char>&& buffer, const ReadOptions& options, Diagnostics& diags) {
    return xml::readXmlInPieces(std::move(buffer), options, diags, xml::kPieceBytes);
}

ReadResult xml::readXmlInPieces(std::vector<char>&& buffer, const ReadOptions& options, Diagnostics& diags,
                                std::size_t pieceBytes) {
    std::vector<char> owned = std::move(buffer);
    return parse(owned.data(), owned.size(), options, diags, pieceBytes);
}

ReadResult readXml(std::string_view bytes, const ReadOptions& options, Diagnostics& diags) {
    std::vector<char> copy(bytes.begin(), bytes.end());
    return readXml(std::move(copy), options, diags);
}

ReadResult readXmlFile(const std::string& path, const ReadOptions& options, Diagnostics& diags) {
    std::vector<char> bytes;
    if (ReadStatus s = readFile(path, bytes, options.limits.maxBytes, diags); s != ReadStatus::Ok) {
        ReadResult r;
        r.status = s;
        return r;
    }
    return readXml(std::move(bytes), options, diags);
}

}  // namespace vac
