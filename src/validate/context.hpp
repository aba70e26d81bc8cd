// SPDX-License-Identifier: MIT
// Shared state of one validation pass over one layer: id resolution, reporting with source
// locations, and cascade suppression (a cell already blamed for a broken reference is not
// blamed again by later checks that depend on it).
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "vac/query.hpp"
#include "vac/validate.hpp"

namespace vac::detail {

struct LayerContext {
    LayerContext(const Document& d, int layerIndex, const ValidateOptions& o, Diagnostics& sink,
                 const SourceMap* m);

    const Document& doc;
    int layerIndex;
    const Layer& layer;
    const ValidateOptions& options;
    Diagnostics& diags;
    const SourceMap* map;
    IdIndex index;
    /// The topological rule families (checkCells, checkAnimatedCycles) have run on this
    /// layer: a cell they did not mark broken meets their invariants.
    bool topologyChecked = false;
    /// Per key edge, filled by checkStructure, which reads every sample: curveMagnitude()
    /// (eval.hpp; +inf for a non-finite number), which the evaluated tier hands to its
    /// evaluator, and the count of negative widths, which checkGeometry reports. Each curve
    /// is then read once.
    std::vector<double> keyEdgeMagnitude;
    std::vector<std::uint32_t> negativeWidths;
    /// Scratch space of checkChain (the edges of the chain being checked), kept here so
    /// that the chains of a layer reuse one allocation.
    std::vector<const KeyEdge*> chainEdges;

    /// Reports an issue about `cell` (first subject), with optional related cells.
    void report(Code code, CellRef cell, std::string message, std::vector<Id> related = {},
                std::optional<double> time = std::nullopt);
    /// Reports an issue about the layer as a whole.
    void reportLayer(Code code, std::string message);

    /// Resolves a reference made by `from`. Reports UNRESOLVED_REFERENCE or WRONG_CELL_TYPE
    /// (and marks `from` broken) when it fails. `what` names the attribute, e.g. "start".
    /// Inline for the common case (resolved, of an allowed kind), the rest out of line.
    std::optional<CellRef> resolve(CellRef from, Id id, std::initializer_list<CellKind> allowed,
                                   const char* what) {
        if (!(broken_[from.kind][from.index] & kReaderBroken))
            if (auto r = lookup(id, allowed)) return r;
        return resolveSlow(from, id, allowed, what);
    }
    /// Like resolve() but silent: for checks that run after the references were reported.
    /// Inline: the innermost operation of most rules.
    std::optional<CellRef> lookup(Id id, std::initializer_list<CellKind> allowed) const {
        auto r = index.find(id);
        if (!r) return std::nullopt;
        for (CellKind k : allowed)
            if (r->kind == k) return r;
        return std::nullopt;
    }

    /// Cascade suppression: a broken cell's dependent checks are skipped.
    void markBroken(CellRef c);
    bool broken(CellRef c) const { return broken_[c.kind][c.index] != 0; }

    /// Human-readable name of a cell for messages: "key-open-edge 12".
    std::string describe(CellRef c) const;

private:
    std::optional<CellRef> resolveSlow(CellRef from, Id id, std::initializer_list<CellKind> allowed,
                                       const char* what);
    static constexpr std::uint8_t kReaderBroken = 2;  // the reader reported an error on the cell
    PerKind<std::vector<std::uint8_t>> broken_;
};

/// Samples of a curve with a negative width (spec 5.1).
inline std::uint32_t countNegativeWidths(const std::vector<Sample>& curve) {
    std::uint32_t n = 0;
    for (const Sample& s : curve) n += s.width < 0;
    return n;
}

/// Shortest round-trip text of a number, for messages (times, coordinates).
std::string num(double v);

/// Rule families, run in this order for each layer.
void checkStructure(LayerContext& ctx);  // ids, references, labels, depth order, numbers
void checkCells(LayerContext& ctx);      // paths, cycles, animated vertices, times (cells.cpp)
void checkAnimatedCycles(LayerContext& ctx);  // inbetween faces, per-time orbits (animated_cycle.cpp)
void checkGeometry(LayerContext& ctx);   // static geometry: widths, ends, closure, s0 (geometry.cpp)
void checkEvaluatedGeometry(LayerContext& ctx);  // evaluation-based geometry (spec 6.14)

}  // namespace vac::detail
