// SPDX-License-Identifier: MIT
// The state of one validation pass over one layer, shared by the rule families, and the
// way they split their cells between threads (runRules).
#pragma once

#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vac/query.hpp"
#include "vac/validate.hpp"

namespace vac {
class EvalEngine;
}

namespace vac::detail {

class Workers;

/// What the rules of one layer share: built once per layer, read by every rule. The only
/// state written while the rules run is the per-cell data below, each cell's by the rule
/// that checks that cell (see runRules()).
struct LayerState {
    /// Builds the id index and reads every key edge's curve (keyEdgeMagnitude,
    /// negativeWidths) and the depth order, on `workers` when given.
    LayerState(const Document& d, int layerIndex, const ValidateOptions& o, const Diagnostics& sink, const SourceMap* m,
               Workers* workers);

    const Document& doc;
    int layerIndex;
    const Layer& layer;
    const ValidateOptions& options;
    const SourceMap* map;
    /// The threads that check this layer's cells; null: the calling thread alone.
    Workers* workers;
    IdIndex index;
    DepthOrderProblem depthOrder = DepthOrderProblem::None;
    bool topologyChecked = false;
    std::vector<double> keyEdgeMagnitude;
    std::vector<std::uint32_t> negativeWidths;
    /// Per cell: 1 when a rule marked it broken, kReaderBroken when the reader reported an
    /// error on it (both may be set).
    PerKind<std::vector<std::uint8_t>> broken;
    static constexpr std::uint8_t kReaderBroken = 2;
};

/// One validation pass over one layer, as the rules see it: id resolution, reporting with
/// source locations, and cascade suppression (a cell already blamed for a broken reference
/// is not blamed again by later checks that depend on it). The layer's context reports into
/// the sink; runRules() gives each range of cells it checks on a thread a context of its
/// own, with its own report buffer and scratch space, over the same LayerState.
struct LayerContext {
    /// The context of layer `layerIndex`, reporting into `sink`, its cells checked on
    /// `workers` (null: the calling thread alone).
    LayerContext(const Document& d, int layerIndex, const ValidateOptions& o, Diagnostics& sink, const SourceMap* m,
                 Workers* workers = nullptr);
    /// A context over `parent`'s layer that reports into `buffer` (a range's, see runRules()).
    LayerContext(LayerContext& parent, Diagnostics& buffer);
    LayerContext(const LayerContext&) = delete;
    LayerContext& operator=(const LayerContext&) = delete;

private:
    std::unique_ptr<LayerState> own_;  // the layer's context owns the state, ranges borrow it
    LayerState& state_;

public:
    const Document& doc;
    const int layerIndex;
    const Layer& layer;
    const ValidateOptions& options;
    const SourceMap* const map;
    const IdIndex& index;
    /// The topological rule families (checkCells, checkAnimatedCycles) have run on this
    /// layer: a cell they did not mark broken meets their invariants.
    bool& topologyChecked;
    /// The depth order's problem (3.10), which checkDepthOrder reports.
    const DepthOrderProblem& depthOrder;
    /// Per key edge, from reading every sample once when the layer's state is built:
    /// curveMagnitude() (eval.hpp; +inf for a non-finite number), which checkStructure
    /// reports and the evaluated tier hands to its evaluator, and the count of negative
    /// widths, which checkGeometry reports.
    const std::vector<double>& keyEdgeMagnitude;
    const std::vector<std::uint32_t>& negativeWidths;
    /// Scratch space of checkChain (the edges of the chain being checked), kept here so
    /// that the chains of a range of cells reuse one allocation.
    std::vector<const KeyEdge*> chainEdges;

    /// The threads that check this layer's cells (null: the calling thread alone).
    Workers* workers() const { return state_.workers; }

    /// Reports an issue about `cell` (first subject), with optional related cells.
    void report(Code code, CellRef cell, std::string message, std::vector<Id> related = {},
                std::optional<double> time = std::nullopt);
    /// Reports an issue about the layer as a whole.
    void reportLayer(Code code, std::string message);
    /// Where this context reports: the sink, or a range's buffer.
    Diagnostics& out() const { return out_; }

    /// Resolves a reference made by `from`. Reports UNRESOLVED_REFERENCE or WRONG_CELL_TYPE
    /// (and marks `from` broken) when it fails. `what` names the attribute, e.g. "start".
    /// Inline for the common case (resolved, of an allowed kind), the rest out of line.
    std::optional<CellRef> resolve(CellRef from, Id id, std::initializer_list<CellKind> allowed, const char* what) {
        if (!(state_.broken[from.kind][from.index] & LayerState::kReaderBroken))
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
    void markBroken(CellRef c) { state_.broken[c.kind][c.index] |= 1; }
    bool broken(CellRef c) const { return state_.broken[c.kind][c.index] != 0; }

    /// Human-readable name of a cell for messages: "key-open-edge 12".
    std::string describe(CellRef c) const;

private:
    std::optional<CellRef> resolveSlow(CellRef from, Id id, std::initializer_list<CellKind> allowed, const char* what);
    Diagnostics& out_;
};

/// Checks the cells [begin, end) of one rule (one cell kind, in array order).
using RangeCheck = std::function<void(LayerContext& ctx, std::uint32_t begin, std::uint32_t end)>;
struct RangeRule {
    std::size_t cells;
    RangeCheck check;
};

/// Runs each rule over all its cells, the rules in the order given, reporting through `ctx`
/// exactly as if each check ran once over [0, cells) in that order. Without workers that is
/// what happens. With workers the cells are cut into ranges checked on any thread, each
/// into a buffer of its own (a Diagnostics without options: it folds repeats, keeps every
/// issue), and each buffer is added to `ctx`'s sink, then freed, as soon as every range
/// before it has been: the sink sees every issue's first occurrence in the serial order and
/// the same counts, so folding and the limit on the number of issues give the serial result.
/// The rules given to one call must therefore not depend on each other within it: the
/// check of a cell may mark only that cell broken, and may read the broken flags only of
/// cells that no rule of the same call checks.
/// `alongside`, when given, runs on one of the threads meanwhile (first, so that it overlaps
/// the ranges): work that reports nothing and touches no flag, such as building a structure
/// that a later call reads.
void runRules(LayerContext& ctx, std::initializer_list<RangeRule> rules, const std::function<void()>& alongside = {});

/// Samples of a curve with a negative width (spec 5.1).
inline std::uint32_t countNegativeWidths(const std::vector<Sample>& curve) {
    std::uint32_t n = 0;
    for (const Sample& s : curve) n += s.width < 0;
    return n;
}

/// Shortest round-trip text of a number, for messages (times, coordinates).
std::string num(double v);

/// Rule families, run in this order for each layer.
void checkStructure(LayerContext& ctx);       // ids, references, labels, depth order, numbers
void checkCells(LayerContext& ctx);           // paths, cycles, animated vertices, times (cells.cpp)
void checkAnimatedCycles(LayerContext& ctx);  // inbetween faces, per-time orbits (animated_cycle.cpp)
// Static geometry: widths, ends, closure, s0 (geometry.cpp); `alongside` as for runRules().
void checkGeometry(LayerContext& ctx, const std::function<void()>& alongside = {});
// Evaluation-based geometry (spec 6.14), with the evaluator evaluatedTierEvaluator() built
// (null: builds it).
void checkEvaluatedGeometry(LayerContext& ctx, const EvalEngine* evaluator = nullptr);
// The evaluator of the evaluated tier on this layer; null when the tier has nothing to check.
std::unique_ptr<EvalEngine> evaluatedTierEvaluator(const LayerContext& ctx);

}  // namespace vac::detail
