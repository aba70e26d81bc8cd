// SPDX-License-Identifier: MIT
#include "validate/context.hpp"

#include "util/number.hpp"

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
}  // namespace

LayerContext::LayerContext(const Document& d, int li, const ValidateOptions& o, Diagnostics& sink,
                           const SourceMap* m)
    : doc(d), layerIndex(li), layer(d.layers[static_cast<std::size_t>(li)]), options(o), diags(sink),
      map(m), index(layer) {
    for (CellKind k : kCellKinds) broken_[k].resize(layer.count(k));
    // Cascade suppression across the reader: a cell the reader already reported an error for
    // (its attribute was unreadable and got a default) is not blamed again for the default.
    for (const Diagnostic& x : sink.items()) {
        if (x.layer != li || x.cells.empty() || (x.severity != Severity::Error && x.severity != Severity::Fatal)) continue;
        if (auto r = index.find(x.cells.front())) broken_[r->kind][r->index] |= kReaderBroken;
    }
}

void LayerContext::report(Code code, CellRef cell, std::string message, std::vector<Id> related,
                          std::optional<double> time) {
    std::vector<Id> cells;
    cells.reserve(1 + related.size());
    cells.push_back(layer.idOf(cell));
    cells.insert(cells.end(), related.begin(), related.end());
    Location loc = map ? map->locate(layerIndex, cell) : Location{};
    loc.path = "/vac/layer[" + std::to_string(layerIndex) + "]/" + cellTypeName(layer.typeOf(cell)) +
               "[@id=" + std::to_string(layer.idOf(cell)) + "]";
    diags.report(code, describe(cell) + ": " + message, std::move(loc), layerIndex, std::move(cells), time);
}

void LayerContext::reportLayer(Code code, std::string message) {
    Location loc;
    if (map && static_cast<std::size_t>(layerIndex) < map->layers.size())
        loc = map->locateOffset(map->layers[static_cast<std::size_t>(layerIndex)].offset);
    loc.path = "/vac/layer[" + std::to_string(layerIndex) + "]";
    diags.report(code, "layer " + std::to_string(layerIndex) + ": " + message, std::move(loc), layerIndex);
}

std::optional<CellRef> LayerContext::resolveSlow(CellRef from, Id id, std::initializer_list<CellKind> allowed,
                                                 const char* what) {
    if (broken_[from.kind][from.index] & kReaderBroken) return lookup(id, allowed);
    auto r = index.find(id);
    if (!r) {
        report(Code::UnresolvedReference, from,
               std::string(what) + " refers to id " + std::to_string(id) + ", which is no cell of this layer",
               {id});
        markBroken(from);
        return std::nullopt;
    }
    for (CellKind k : allowed)
        if (r->kind == k) return r;
    report(Code::WrongCellType, from,
           std::string(what) + " must be a " + kindList(allowed) + ", but " + describe(*r) + " is not",
           {id});
    markBroken(from);
    return std::nullopt;
}

std::string num(double v) {
    std::string s;
    appendNumber(s, v);
    return s;
}

void LayerContext::markBroken(CellRef c) { broken_[c.kind][c.index] |= 1; }

std::string LayerContext::describe(CellRef c) const {
    return std::string(cellTypeName(layer.typeOf(c))) + " " + std::to_string(layer.idOf(c));
}

}  // namespace vac::detail
