// SPDX-License-Identifier: MIT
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
const char* cellTypeName(CellType type) noexcept;
constexpr bool isKey(CellKind k) { return (static_cast<unsigned>(k) & 4u) == 0; }
constexpr int spatialDimension(CellKind k) { return static_cast<int>(static_cast<unsigned>(k) & 3u); }

/// The two halves of a cell type (spec 3.1): its spatial and its temporal dimension.
enum class CellSpatialType : std::uint8_t { Vertex, Edge, Face };
enum class CellTemporalType : std::uint8_t { Key, Inbetween };

/// Lower-case names of the halves: "vertex", "edge", "face"; "key", "inbetween".
constexpr const char* spatialTypeName(CellSpatialType s) {
    return s == CellSpatialType::Vertex ? "vertex" : s == CellSpatialType::Edge ? "edge" : "face";
}
constexpr const char* temporalTypeName(CellTemporalType t) { return t == CellTemporalType::Key ? "key" : "inbetween"; }

/// The six storage kinds in CellKind order (the order of vac/cells.def).
inline constexpr CellKind kCellKinds[6] = {CellKind::KeyVertex,       CellKind::KeyEdge,       CellKind::KeyFace,
                                           CellKind::InbetweenVertex, CellKind::InbetweenEdge, CellKind::InbetweenFace};
/// True for the six values CellKind names (a handle read from a file may hold another).
constexpr bool isCellKind(CellKind k) {
    unsigned v = static_cast<unsigned>(k);
    return v <= 6 && v != 3;
}
/// Position 0..5 of a kind in kCellKinds (the kind must be one of the six).
constexpr int kindSlot(CellKind k) {
    unsigned v = static_cast<unsigned>(k);
    return static_cast<int>(v - (v >> 2));
}
constexpr CellSpatialType spatialType(CellKind k) {
    return static_cast<CellSpatialType>(static_cast<unsigned>(k) & 3u);
}
constexpr CellTemporalType temporalType(CellKind k) {
    return isKey(k) ? CellTemporalType::Key : CellTemporalType::Inbetween;
}
/// Storage kind of a cell type.
constexpr CellKind kindOf(CellType t) {
    switch (t) {
// clang-format off
#define VAC_CELL_TYPE(Type, Kind, closed, xmlName) \
    case CellType::Type: return CellKind::Kind;
#include "vac/cells.def"
        // clang-format on
    }
    return CellKind::KeyVertex;
}
/// The cell type stored as `kind`; `closed` picks between the open and closed edge types.
constexpr CellType cellTypeOf(CellKind kind, bool closed) {
#define VAC_CELL_TYPE(Type, Kind, isClosed, xmlName)                                                  \
    if (kind == CellKind::Kind && (closed == isClosed || spatialType(kind) != CellSpatialType::Edge)) \
        return CellType::Type;
#include "vac/cells.def"
    return CellType::KeyVertex;
}

/// One value per storage kind, indexed by CellKind (no slot for the unused value 3).
template <class T>
struct PerKind {
    T slots[6] = {};                                                                ///< the values, in kCellKinds order
    constexpr T& operator[](CellKind k) { return slots[kindSlot(k)]; }              ///< The value of kind k.
    constexpr const T& operator[](CellKind k) const { return slots[kindSlot(k)]; }  ///< The value of kind k.
    T* begin() { return slots; }                                                    ///< Iteration over the six values.
    T* end() { return slots + 6; }                                                  ///< End of the iteration.
    const T* begin() const { return slots; }                                        ///< Iteration over the six values.
    const T* end() const { return slots + 6; }                                      ///< End of the iteration.
};

/// A handle to a cell inside one layer: its kind and its index in that kind's array.
struct CellRef {
    CellKind kind = CellKind::KeyVertex;  ///< which array
    std::uint32_t index = 0;              ///< position in that array
    friend bool operator==(CellRef a, CellRef b) {
        return a.kind == b.kind && a.index == b.index;
    }                                                                   ///< Same kind and index.
    friend bool operator!=(CellRef a, CellRef b) { return !(a == b); }  ///< Not the same handle.
};

/// A key vertex: a point at one time.
struct KeyVertex {
    Id id = 0;          ///< identifier, unique within the layer (spec 3.2)
    double time = 0.0;  ///< key time
    Vec2 position;      ///< position
    Color color;        ///< colour (see Color)
    Extras extras;      ///< content the reader did not know, kept for the round trip (spec 7.4)
};

/// A key edge: open (start and end vertices) or closed (no vertices).
struct KeyEdge {
    Id id = 0;                  ///< identifier, unique within the layer (spec 3.2)
    double time = 0.0;          ///< key time
    bool closed = false;        ///< closed edge (no vertices)
    Id start = 0;               ///< open edges only
    Id end = 0;                 ///< open edges only
    std::vector<Sample> curve;  ///< the sampled curve; a closed one repeats its first sample at the end
    Color color;                ///< colour (see Color)
    Extras extras;              ///< content the reader did not know, kept for the round trip (spec 7.4)
};

/// A key face: a region bounded by cycles at one time.
struct KeyFace {
    Id id = 0;                                   ///< identifier, unique within the layer (spec 3.2)
    double time = 0.0;                           ///< key time
    std::vector<Cycle> cycles;                   ///< boundary cycles (spec 3.6)
    WindingRule winding = WindingRule::EvenOdd;  ///< winding rule (spec 3.8)
    Color color;                                 ///< colour (see Color)
    Extras extras;  ///< content the reader did not know, kept for the round trip (spec 7.4)
};

/// An inbetween vertex: a point moving between two key vertices.
struct InbetweenVertex {
    Id id = 0;      ///< identifier, unique within the layer (spec 3.2)
    Id before = 0;  ///< key vertex
    Id after = 0;   ///< key vertex
    Color color;    ///< colour (see Color)
    Extras extras;  ///< content the reader did not know, kept for the round trip (spec 7.4)
};

/// An inbetween edge: open (paths + animated vertices) or closed (cycles).
struct InbetweenEdge {
    Id id = 0;             ///< identifier, unique within the layer (spec 3.2)
    bool closed = false;   ///< closed edge (cycles instead of paths)
    Path beforePath;       ///< open only
    Path afterPath;        ///< open only
    AnimatedVertex start;  ///< open only
    AnimatedVertex end;    ///< open only
    Cycle beforeCycle;     ///< closed only
    Cycle afterCycle;      ///< closed only
    Color color;           ///< colour (see Color)
    Extras extras;         ///< content the reader did not know, kept for the round trip (spec 7.4)
};

/// An inbetween face: a region moving between key faces, bounded by animated cycles.
struct InbetweenFace {
    Id id = 0;                                   ///< identifier, unique within the layer (spec 3.2)
    std::vector<Id> beforeFaces;                 ///< key faces or inbetween faces it comes from
    std::vector<Id> afterFaces;                  ///< key faces or inbetween faces it goes to
    std::vector<AnimatedCycle> cycles;           ///< its animated cycles (spec 3.8)
    WindingRule winding = WindingRule::EvenOdd;  ///< winding rule (spec 3.8)
    Color color;                                 ///< colour (see Color)
    Extras extras;  ///< content the reader did not know, kept for the round trip (spec 7.4)
};

enum class BackgroundRepeat : std::uint8_t { NoRepeat, RepeatX, RepeatY, Repeat };

/// Optional per-layer background (spec 2.6), as drawn by VPaint.
struct Background {
    Color color{0.0, 0.0, 0.0, 0.0};                       ///< colour under the image (default transparent)
    std::string image;                                     ///< image file name as written, empty for none
    Vec2 position;                                         ///< top-left corner of the image
    bool cover = true;                                     ///< stretch to canvas; otherwise `size`
    Vec2 size{1280.0, 720.0};                              ///< image size when not `cover`
    BackgroundRepeat repeat = BackgroundRepeat::NoRepeat;  ///< image tiling
    double opacity = 1.0;                                  ///< image opacity, 0-1
    bool hold = true;                                      ///< keep the last image of a sequence after its end
    Extras extras;  ///< content the reader did not know, kept for the round trip (spec 7.4)
};

/// One VAC: cells of one id space, drawn back to front in `order` (spec 2.5, 3.10).
struct Layer {
    std::string name;                                ///< display name
    bool visible = true;                             ///< drawn by players
    std::optional<Background> background;            ///< background, when given
    std::vector<KeyVertex> keyVertices;              ///< cells of kind KeyVertex
    std::vector<KeyEdge> keyEdges;                   ///< cells of kind KeyEdge (open and closed)
    std::vector<KeyFace> keyFaces;                   ///< cells of kind KeyFace
    std::vector<InbetweenVertex> inbetweenVertices;  ///< cells of kind InbetweenVertex
    std::vector<InbetweenEdge> inbetweenEdges;       ///< cells of kind InbetweenEdge (open and closed)
    std::vector<InbetweenFace> inbetweenFaces;       ///< cells of kind InbetweenFace
    /// Depth order, back (first) to front (last): every cell exactly once.
    std::vector<CellRef> order;
    Extras extras;  ///< content the reader did not know, kept for the round trip (spec 7.4)

    std::size_t cellCount() const { return order.size(); }  ///< Number of cells in the depth order.
    /// Number of cells of one kind (the size of that kind's array).
    std::size_t count(CellKind kind) const;
    /// True when the handle names an existing cell.
    bool contains(CellRef ref) const;
    /// Id of the cell a handle names (the handle must be in range).
    Id idOf(CellRef ref) const;
    /// The paper's type of a cell (the handle must be in range).
    CellType typeOf(CellRef ref) const;
    /// What every cell has, from its handle (the handle must be in range): its colour (stroke
    /// colour of vertices and edges, fill colour of faces; see Color), the content the reader
    /// kept for it, and, for key cells, its time (nothing for inbetween cells: their time span
    /// comes from their boundary, vac::timeSpan()).
    const Color& colorOf(CellRef ref) const;
    Color& colorOf(CellRef ref);                         ///< The colour, to change it.
    const Extras& extrasOf(CellRef ref) const;           ///< The kept content.
    Extras& extrasOf(CellRef ref);                       ///< The kept content, to change it.
    std::optional<double> keyTimeOf(CellRef ref) const;  ///< A key cell's time; nothing for inbetween cells.
};

/// The storage kind of a cell struct and its array in a Layer: CellTraits<KeyEdge>::kind is
/// CellKind::KeyEdge, CellTraits<KeyEdge>::cells(layer) is layer.keyEdges.
template <class C>
struct CellTraits;
#define VAC_CELL_KIND(Kind, member, Spatial, Temporal, vecName, pbField, pbNumber, pbMessage) \
    template <>                                                                               \
    struct CellTraits<Kind> {                                                                 \
        static constexpr CellKind kind = CellKind::Kind;                                      \
        static std::vector<Kind>& cells(Layer& l) { return l.member; }                        \
        static const std::vector<Kind>& cells(const Layer& l) { return l.member; }            \
    };
#include "vac/cells.def"

/// A value that names a cell struct type: what visitKind passes.
template <class C>
struct CellTag {
    using type = C;  ///< the cell struct
};

/// Calls f(CellTag<C>{}) with the cell struct C stored as `kind` and returns what f returns.
/// The one switch on the kind; `kind` must be one of the six.
template <class F>
decltype(auto) visitKind(CellKind kind, F&& f) {
    switch (kind) {
// clang-format off
#define VAC_CELL_KIND(Kind, member, Spatial, Temporal, vecName, pbField, pbNumber, pbMessage) \
    case CellKind::Kind: return f(CellTag<Kind>{});
#include "vac/cells.def"
        // clang-format on
    }
    return f(CellTag<InbetweenFace>{});
}

/// Calls f on the array of `layer` (a Layer, const or not) that holds cells of `kind`
/// and returns what f returns; f is called with each of the six array types, so it is
/// usually a generic lambda. `kind` must be one of the six.
template <class L, class F>
decltype(auto) visitCells(L& layer, CellKind kind, F&& f) {
    return visitKind(
        kind, [&](auto tag) -> decltype(auto) { return f(CellTraits<typename decltype(tag)::type>::cells(layer)); });
}

/// Calls f on the cell a handle names (the handle must be in range) and returns what f
/// returns: the one place that turns a handle into a typed cell.
template <class L, class F>
decltype(auto) visit(L& layer, CellRef ref, F&& f) {
    return visitCells(layer, ref.kind, [&](auto& cells) -> decltype(auto) { return f(cells[ref.index]); });
}

// Inline: called for every reference the validator and evaluator follow.
inline Id Layer::idOf(CellRef ref) const {
    return visit(*this, ref, [](const auto& c) { return c.id; });
}

inline const Color& Layer::colorOf(CellRef ref) const {
    return visit(*this, ref, [](const auto& c) -> const Color& { return c.color; });
}
inline Color& Layer::colorOf(CellRef ref) {
    return visit(*this, ref, [](auto& c) -> Color& { return c.color; });
}
inline const Extras& Layer::extrasOf(CellRef ref) const {
    return visit(*this, ref, [](const auto& c) -> const Extras& { return c.extras; });
}
inline Extras& Layer::extrasOf(CellRef ref) {
    return visit(*this, ref, [](auto& c) -> Extras& { return c.extras; });
}
inline std::optional<double> Layer::keyTimeOf(CellRef ref) const {
    switch (ref.kind) {
        case CellKind::KeyVertex: return keyVertices[ref.index].time;
        case CellKind::KeyEdge: return keyEdges[ref.index].time;
        case CellKind::KeyFace: return keyFaces[ref.index].time;
        default: return std::nullopt;
    }
}

inline std::size_t Layer::count(CellKind kind) const {
    return visitCells(*this, kind, [](const auto& v) { return v.size(); });
}

inline bool Layer::contains(CellRef ref) const {
    return isCellKind(ref.kind) && visitCells(*this, ref.kind, [&](const auto& v) { return ref.index < v.size(); });
}

enum class PlayMode : std::uint8_t { Normal, Loop, Bounce };

/// Playback settings (spec 2.3). They do not constrain the animation.
struct Playback {
    double start = 0.0;                ///< first frame time
    double end = 0.0;                  ///< last frame time
    double fps = 24.0;                 ///< frames per second (one frame = one time unit)
    PlayMode mode = PlayMode::Normal;  ///< what happens at the end
    bool subframes = false;            ///< players may show times between frames
    Extras extras;                     ///< content the reader did not know, kept for the round trip (spec 7.4)
};

/// Canvas: the document rectangle in scene coordinates, y down (spec 2.4).
struct Canvas {
    double x = 0.0;       ///< left
    double y = 0.0;       ///< top
    double width = 0.0;   ///< width
    double height = 0.0;  ///< height
    Extras extras;        ///< content the reader did not know, kept for the round trip (spec 7.4)
};

/// One metadata entry (spec 2.2).
struct MetaEntry {
    std::string key;    ///< name of the entry
    std::string value;  ///< its text
};

/// A whole .vac document.
struct Document {
    /// Format version the document was read as, or is to be written as.
    std::uint32_t versionMajor = 1;
    std::uint32_t versionMinor = 0;    ///< minor format version
    std::vector<MetaEntry> meta;       ///< metadata entries, in order
    std::optional<Playback> playback;  ///< playback settings, when given
    std::optional<Canvas> canvas;      ///< canvas, when given
    std::vector<Layer> layers;         ///< bottom (first) to top (last)
    Extras extras;                     ///< content the reader did not know, kept for the round trip (spec 7.4)

    std::size_t cellCount() const;  ///< Cells of every layer.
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
