// The document model: a Document holds layers; each Layer is one VAC with its own id space
// and owns its cells in typed arrays (spec/vac-format.md, chapters 2 and 3).
//
// Cells reference each other by file id (vac::Id), never by pointer. Use vac::IdIndex
// (query.hpp) to resolve ids; vac::validate() reports references that do not resolve.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vac/types.hpp"

VAC_API_BEGIN
namespace vac {

/// Storage kind of a cell. Values follow the layout bits 0-1 = spatial dimension,
/// bit 2 = temporal dimension (spec 3.1); open/closed edges share a kind.
enum class CellKind : std::uint8_t {
    KeyVertex = 0,
    KeyEdge = 1,
    KeyFace = 2,
    InbetweenVertex = 4,
    InbetweenEdge = 5,
    InbetweenFace = 6,
};

/// The eight cell types of the paper (spec 3.1), one per XML element.
enum class CellType : std::uint8_t {
    KeyVertex,
    KeyOpenEdge,
    KeyClosedEdge,
    KeyFace,
    InbetweenVertex,
    InbetweenOpenEdge,
    InbetweenClosedEdge,
    InbetweenFace,
};

/// XML element name of a cell type, e.g. "key-open-edge".
const char* cellTypeName(CellType type);
inline bool isKey(CellKind k) { return (static_cast<unsigned>(k) & 4u) == 0; }
inline int spatialDimension(CellKind k) { return static_cast<int>(static_cast<unsigned>(k) & 3u); }

/// A handle to a cell inside one layer: its kind and its index in that kind's array.
struct CellRef {
    CellKind kind = CellKind::KeyVertex;
    std::uint32_t index = 0;
    friend bool operator==(CellRef a, CellRef b) { return a.kind == b.kind && a.index == b.index; }
    friend bool operator!=(CellRef a, CellRef b) { return !(a == b); }
};

struct KeyVertex {
    Id id = 0;
    double time = 0.0;
    Vec2 position;
    Color color;
    Extras extras;
};

/// A key edge: open (start and end vertices) or closed (no vertices).
struct KeyEdge {
    Id id = 0;
    double time = 0.0;
    bool closed = false;
    Id start = 0;  ///< open edges only
    Id end = 0;    ///< open edges only
    std::vector<Sample> curve;
    Color color;
    Extras extras;
};

struct KeyFace {
    Id id = 0;
    double time = 0.0;
    std::vector<Cycle> cycles;
    WindingRule winding = WindingRule::EvenOdd;
    Color color;
    Extras extras;
};

struct InbetweenVertex {
    Id id = 0;
    Id before = 0;  ///< key vertex
    Id after = 0;   ///< key vertex
    Color color;
    Extras extras;
};

/// An inbetween edge: open (paths + animated vertices) or closed (cycles).
struct InbetweenEdge {
    Id id = 0;
    bool closed = false;
    Path beforePath;  ///< open only
    Path afterPath;   ///< open only
    AnimatedVertex start;  ///< open only
    AnimatedVertex end;    ///< open only
    Cycle beforeCycle;  ///< closed only
    Cycle afterCycle;   ///< closed only
    Color color;
    Extras extras;
};

struct InbetweenFace {
    Id id = 0;
    std::vector<Id> beforeFaces;
    std::vector<Id> afterFaces;
    std::vector<AnimatedCycle> cycles;
    WindingRule winding = WindingRule::EvenOdd;
    Color color;
    Extras extras;
};

enum class BackgroundRepeat : std::uint8_t { NoRepeat, RepeatX, RepeatY, Repeat };

/// Optional per-layer background (spec 2.6), as drawn by VPaint.
struct Background {
    Color color{0.0, 0.0, 0.0, 0.0};
    std::string image;
    Vec2 position;
    bool cover = true;  ///< stretch to canvas; otherwise `size`
    Vec2 size{1280.0, 720.0};
    BackgroundRepeat repeat = BackgroundRepeat::NoRepeat;
    double opacity = 1.0;
    bool hold = true;
    Extras extras;
};

/// One VAC: cells of one id space, drawn back to front in `order` (spec 2.5, 3.10).
struct Layer {
    std::string name;
    bool visible = true;
    std::optional<Background> background;
    std::vector<KeyVertex> keyVertices;
    std::vector<KeyEdge> keyEdges;
    std::vector<KeyFace> keyFaces;
    std::vector<InbetweenVertex> inbetweenVertices;
    std::vector<InbetweenEdge> inbetweenEdges;
    std::vector<InbetweenFace> inbetweenFaces;
    /// Depth order, back (first) to front (last): every cell exactly once.
    std::vector<CellRef> order;
    Extras extras;

    std::size_t cellCount() const { return order.size(); }
    /// True when the handle names an existing cell.
    bool contains(CellRef ref) const;
    /// Id of the cell a handle names (the handle must be in range).
    Id idOf(CellRef ref) const;
    /// The paper's type of a cell (the handle must be in range).
    CellType typeOf(CellRef ref) const;
};

// Inline: called for every reference the validator and evaluator follow.
inline Id Layer::idOf(CellRef ref) const {
    switch (ref.kind) {
        case CellKind::KeyVertex: return keyVertices[ref.index].id;
        case CellKind::KeyEdge: return keyEdges[ref.index].id;
        case CellKind::KeyFace: return keyFaces[ref.index].id;
        case CellKind::InbetweenVertex: return inbetweenVertices[ref.index].id;
        case CellKind::InbetweenEdge: return inbetweenEdges[ref.index].id;
        case CellKind::InbetweenFace: return inbetweenFaces[ref.index].id;
    }
    return 0;
}

inline bool Layer::contains(CellRef ref) const {
    switch (ref.kind) {
        case CellKind::KeyVertex: return ref.index < keyVertices.size();
        case CellKind::KeyEdge: return ref.index < keyEdges.size();
        case CellKind::KeyFace: return ref.index < keyFaces.size();
        case CellKind::InbetweenVertex: return ref.index < inbetweenVertices.size();
        case CellKind::InbetweenEdge: return ref.index < inbetweenEdges.size();
        case CellKind::InbetweenFace: return ref.index < inbetweenFaces.size();
    }
    return false;
}

enum class PlayMode : std::uint8_t { Normal, Loop, Bounce };

/// Playback settings (spec 2.3). They do not constrain the animation.
struct Playback {
    double start = 0.0;
    double end = 0.0;
    double fps = 24.0;
    PlayMode mode = PlayMode::Normal;
    bool subframes = false;
    Extras extras;
};

/// Canvas: the document rectangle in scene coordinates, y down (spec 2.4).
struct Canvas {
    double x = 0.0;
    double y = 0.0;
    double width = 0.0;
    double height = 0.0;
    Extras extras;
};

struct MetaEntry {
    std::string key;
    std::string value;
};

/// A whole .vac document.
struct Document {
    /// Format version the document was read as, or is to be written as.
    std::uint32_t versionMajor = 1;
    std::uint32_t versionMinor = 0;
    std::vector<MetaEntry> meta;
    std::optional<Playback> playback;
    std::optional<Canvas> canvas;
    std::vector<Layer> layers;  ///< bottom (first) to top (last)
    Extras extras;

    std::size_t cellCount() const;
};

bool operator==(const KeyVertex& a, const KeyVertex& b);
bool operator==(const KeyEdge& a, const KeyEdge& b);
bool operator==(const KeyFace& a, const KeyFace& b);
bool operator==(const InbetweenVertex& a, const InbetweenVertex& b);
bool operator==(const InbetweenEdge& a, const InbetweenEdge& b);
bool operator==(const InbetweenFace& a, const InbetweenFace& b);
bool operator==(const Background& a, const Background& b);
bool operator==(const Layer& a, const Layer& b);
bool operator==(const Playback& a, const Playback& b);
bool operator==(const Canvas& a, const Canvas& b);
bool operator==(const MetaEntry& a, const MetaEntry& b);
/// Identical documents: same content, every double bit for bit (spec 2.3).
bool operator==(const Document& a, const Document& b);
inline bool operator!=(const Document& a, const Document& b) { return !(a == b); }

}  // namespace vac
VAC_API_END
