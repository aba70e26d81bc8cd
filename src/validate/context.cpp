// SPDX-License-Identifier: MIT
#include "validate/context.hpp"

#include <algorithm>
#include <mutex>

#include "eval/engine.hpp"
#include "util/number.hpp"
#include "vac/eval.hpp"
#include "validate/workers.hpp"

namespace vac::detail {

namespace {
// Names used in WRONG_CELL_TYPE messages: "key vertex or key edge".
std::string kindList(std::initializer_list<CellKind> kinds) {
    std::string s;
    for (CellKind k : kinds) {
        if (!s.empty()) s += " or ";
        s += temporalTypeName(temporalType(k));
        s += ' ';
        s += spatialTypeName(spatialType(k));
    }
    return s;
}

// Several ranges per thread, taken in order as threads come free: cells do not all cost the
// same (a face with many nodes, a curve with many samples).
constexpr std::size_t kRangesPerThread = 8;

std::size_t rangeCount(std::size_t cells, const Workers* workers) {
    return std::min<std::size_t>(cells, kRangesPerThread * (workers ? workers->count() : 1));
}

}  // namespace

LayerState::LayerState(const Document& d, int li, const ValidateOptions& o, const Diagnostics& sink, const SourceMap* m,
                       Workers* w)
    : doc(d), layerIndex(li), layer(d.layers[static_cast<std::size_t>(li)]), options(o), map(m), workers(w) {
    for (CellKind k : kCellKinds) broken[k].resize(layer.count(k));
    // Three independent passes over the layer, side by side on the workers: the id index, the
    // depth order, and every sample of every key edge (read once, here).
    std::size_t edges = layer.keyEdges.size();
    keyEdgeMagnitude.assign(edges, 0.0);
    negativeWidths.assign(edges, 0);
    std::size_t ranges = rangeCount(edges, workers);
    auto task = [&](std::size_t k) {
        if (k == 0) {
            index = IdIndex(layer);
        } else if (k == 1) {
            depthOrder = depthOrderProblem(layer);
        } else {
            std::size_t r = k - 2;
            for (std::size_t i = edges * r / ranges; i < edges * (r + 1) / ranges; ++i) {
                keyEdgeMagnitude[i] = curveMagnitude(layer.keyEdges[i].curve);
                negativeWidths[i] = countNegativeWidths(layer.keyEdges[i].curve);
            }
        }
    };
    if (workers && workers->count() > 1) {
        workers->run(2 + ranges, task);
    } else {
        for (std::size_t k = 0; k < 2 + ranges; ++k) task(k);
    }
    // Cascade suppression across the reader: a cell the reader already reported an error for
    // (its attribute was unreadable and got a default) is not blamed again for the default.
    for (const Diagnostic& x : sink.items()) {
        if (x.layer != li || x.cells.empty() || (x.severity != Severity::Error && x.severity != Severity::Fatal))
            continue;
        if (auto r = index.find(x.cells.front())) broken[r->kind][r->index] |= kReaderBroken;
    }
}

LayerContext::LayerContext(const Document& d, int li, const ValidateOptions& o, Diagnostics& sink, const SourceMap* m,
                           Workers* workers)
    : own_(std::make_unique<LayerState>(d, li, o, sink, m, workers)),
      state_(*own_),
      doc(d),
      layerIndex(li),
      layer(state_.layer),
      options(o),
      map(m),
      index(state_.index),
      topologyChecked(state_.topologyChecked),
      depthOrder(state_.depthOrder),
      keyEdgeMagnitude(state_.keyEdgeMagnitude),
      negativeWidths(state_.negativeWidths),
      out_(sink) {}

LayerContext::LayerContext(LayerContext& parent, Diagnostics& buffer)
    : state_(parent.state_),
      doc(parent.doc),
      layerIndex(parent.layerIndex),
      layer(parent.layer),
      options(parent.options),
      map(parent.map),
      index(parent.index),
      topologyChecked(parent.topologyChecked),
      depthOrder(parent.depthOrder),
      keyEdgeMagnitude(parent.keyEdgeMagnitude),
      negativeWidths(parent.negativeWidths),
      out_(buffer) {}

void LayerContext::report(Code code, CellRef cell, std::string message, std::vector<Id> related,
                          std::optional<double> time) {
    std::vector<Id> cells;
    cells.reserve(1 + related.size());
    cells.push_back(layer.idOf(cell));
    cells.insert(cells.end(), related.begin(), related.end());
    Location loc = map ? map->locate(layerIndex, cell) : Location{};
    loc.path = "/vac/layer[" + std::to_string(layerIndex) + "]/" + cellTypeName(layer.typeOf(cell)) +
               "[@id=" + std::to_string(layer.idOf(cell)) + "]";
    out_.report(code, describe(cell) + ": " + message, std::move(loc), layerIndex, std::move(cells), time);
}

void LayerContext::reportLayer(Code code, std::string message) {
    Location loc;
    if (map && static_cast<std::size_t>(layerIndex) < map->layers.size())
        loc = map->locateOffset(map->layers[static_cast<std::size_t>(layerIndex)].offset);
    loc.path = "/vac/layer[" + std::to_string(layerIndex) + "]";
    out_.report(code, "layer " + std::to_string(layerIndex) + ": " + message, std::move(loc), layerIndex);
}

std::optional<CellRef> LayerContext::resolveSlow(CellRef from, Id id, std::initializer_list<CellKind> allowed,
                                                 const char* what) {
    if (state_.broken[from.kind][from.index] & LayerState::kReaderBroken) return lookup(id, allowed);
    auto r = index.find(id);
    if (!r) {
        report(Code::UnresolvedReference, from,
               std::string(what) + " refers to id " + std::to_string(id) + ", which is no cell of this layer", {id});
        markBroken(from);
        return std::nullopt;
    }
    for (CellKind k : allowed)
        if (r->kind == k) return r;
    report(Code::WrongCellType, from,
           std::string(what) + " must be a " + kindList(allowed) + ", but " + describe(*r) + " is not", {id});
    markBroken(from);
    return std::nullopt;
}

std::string num(double v) {
    std::string s;
    appendNumber(s, v);
    return s;
}

std::string LayerContext::describe(CellRef c) const {
    return std::string(cellTypeName(layer.typeOf(c))) + " " + std::to_string(layer.idOf(c));
}

void runRules(LayerContext& ctx, std::initializer_list<RangeRule> rules, const std::function<void()>& alongside) {
    Workers* workers = ctx.workers();
    if (!workers || workers->count() < 2) {
        if (alongside) alongside();
        for (const RangeRule& r : rules)
            if (r.cells) r.check(ctx, 0, static_cast<std::uint32_t>(r.cells));
        return;
    }
    struct Range {
        const RangeCheck* check;
        std::uint32_t begin, end;
    };
    std::vector<Range> ranges;
    if (alongside) ranges.push_back({nullptr, 0, 0});
    for (const RangeRule& r : rules) {
        std::size_t n = rangeCount(r.cells, workers);
        for (std::size_t k = 0; k < n; ++k)
            ranges.push_back({&r.check, static_cast<std::uint32_t>(r.cells * k / n),
                              static_cast<std::uint32_t>(r.cells * (k + 1) / n)});
    }
    // Ranges finish in any order; the one that completes the prefix of finished ranges adds
    // their buffers to the sink, so that at most the buffers of unfinished ranges (and of the
    // ranges after them) wait.
    std::vector<Diagnostics> buffers(ranges.size());
    std::vector<std::uint8_t> finished(ranges.size(), 0);
    std::size_t added = 0;  // buffers already added to the sink
    std::mutex addMutex;    // guards finished, added and the sink
    workers->run(ranges.size(), [&](std::size_t k) {
        if (ranges[k].check) {
            LayerContext range(ctx, buffers[k]);
            (*ranges[k].check)(range, ranges[k].begin, ranges[k].end);
        } else {
            alongside();
        }
        std::lock_guard<std::mutex> lock(addMutex);
        finished[k] = 1;
        for (; added < ranges.size() && finished[added]; ++added) {
            for (const Diagnostic& d : buffers[added].items()) ctx.out().add(d);
            buffers[added] = Diagnostics();
        }
    });
}

}  // namespace vac::detail
