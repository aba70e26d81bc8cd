// SPDX-License-Identifier: MIT
// What the Python objects of the binding hold. A Document is shared (std::shared_ptr) by
// every object made from it: layers, cells, NumPy views of samples. Those are handles (a
// layer index, a cell handle) resolved on each access, so none of them can dangle.
//
// Lifetimes: the document is never changed in a way that frees a curve's samples (cells and
// layers are only appended; appending moves cells, and moving keeps their sample storage), so
// a NumPy view into samples stays valid as long as its base, the DocState, lives.
//
// Threads: functions that release the GIL (validation, writing, slicing, drawables) hold
// `lock` shared; everything that changes the document holds it exclusively (MutationLock).
// Evaluators are caches built on demand and dropped when the document changes (generation).
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <vector>

#include "vac/io.hpp"
#include "vac/query.hpp"
#include "vac/render.hpp"
#include "vac/slice.hpp"

namespace vacpy {

namespace py = pybind11;

struct DocState {
    vac::Document doc;
    /// Where each cell was read from; dropped when document-level values are changed (the
    /// validator then checks them itself, as for a document built in memory).
    vac::SourceMap sourceMap;
    bool fromReader = false;
    vac::Format format = vac::Format::Unknown;
    /// What the reader reported (warnings, errors of a document that was still read).
    std::vector<vac::Diagnostic> readDiagnostics;

    /// Slices only: the time, the cells left out, the source of every slice cell.
    std::optional<double> sliceTime;
    std::vector<vac::SliceSkip> skipped;
    std::vector<std::vector<vac::CellRef>> sources;

    mutable std::shared_mutex lock;
    std::uint64_t generation = 0;  // changed (under `lock`, exclusive) by every mutation

    virtual ~DocState() = default;

    const vac::SourceMap* sourceMapOrNull() const { return fromReader ? &sourceMap : nullptr; }

    /// Caches (call with `lock` held, shared or exclusive). Rebuilt when `generation` moved.
    const vac::DocumentEvaluator& evaluator() const;
    const vac::FrameBuilder& frames(const vac::RenderOptions& options) const;
    const vac::IdIndex& index(std::size_t layer) const;
    const vac::StarIndex& star(std::size_t layer) const;

private:
    mutable std::mutex cacheMutex_;
    mutable std::uint64_t cacheGeneration_ = ~std::uint64_t{0};
    mutable std::unique_ptr<vac::DocumentEvaluator> evaluator_;
    mutable std::unique_ptr<vac::FrameBuilder> frames_;
    mutable vac::RenderOptions framesOptions_;
    mutable std::vector<std::unique_ptr<vac::IdIndex>> indexes_;
    mutable std::vector<std::unique_ptr<vac::StarIndex>> stars_;
    void syncCaches() const;  // with cacheMutex_ held
};

using StatePtr = std::shared_ptr<DocState>;

/// Shared access for work done without the GIL: releases the GIL, then locks.
struct ReadAccess {
    py::gil_scoped_release release;
    std::shared_lock<std::shared_mutex> guard;
    explicit ReadAccess(const DocState& s) : guard(s.lock) {}
};

/// Exclusive access for a change: waits for the lock without the GIL (a reader may be
/// working without it), then takes the GIL back. Bumps the generation.
class MutationLock {
public:
    explicit MutationLock(DocState& s);
    ~MutationLock() { state_.generation++; }
    MutationLock(const MutationLock&) = delete;
    MutationLock& operator=(const MutationLock&) = delete;

private:
    DocState& state_;
    std::unique_lock<std::shared_mutex> guard_;
};

/// A layer of a document, by index.
struct LayerHandle {
    StatePtr state;
    std::size_t index = 0;
    vac::Layer& get() const;  // IndexError when the layer does not exist
};

/// A cell of a layer, by handle (kind, index).
struct CellHandle {
    StatePtr state;
    std::size_t layer = 0;
    vac::CellRef ref;
    template <class C>
    const C& get() const {
        const vac::Layer& l = LayerHandle{state, layer}.get();
        const auto& cells = vac::CellTraits<C>::cells(l);
        if (ref.kind != vac::CellTraits<C>::kind || ref.index >= cells.size())
            throw py::index_error("the cell does not exist");
        return cells[ref.index];
    }
};
// One Python class per storage kind.
struct KeyVertexCell : CellHandle {};
struct KeyEdgeCell : CellHandle {};
struct KeyFaceCell : CellHandle {};
struct InbetweenVertexCell : CellHandle {};
struct InbetweenEdgeCell : CellHandle {};
struct InbetweenFaceCell : CellHandle {};

/// The Python object of a cell (of its kind's class).
py::object wrapCell(const StatePtr& state, std::size_t layer, vac::CellRef ref);

/// A read-only NumPy view of `count` rows of `cols` doubles at `data` (row stride `stride`
/// bytes), kept alive by `base`.
py::object arrayView(const double* data, std::size_t count, std::size_t cols, std::size_t stride, py::handle base);
template <class T>
py::object rowsView(const std::vector<T>& v, py::handle base) {
    static_assert(sizeof(T) % sizeof(double) == 0, "rows of doubles");
    return arrayView(v.empty() ? nullptr : &v.front().x, v.size(), sizeof(T) / sizeof(double), sizeof(T), base);
}
/// An array that owns `v` (moved, not copied).
py::object ownedSamples(std::vector<vac::Sample>&& v);
py::object ownedPoints(std::vector<vac::Vec2>&& v);

/// Samples from Python: an (N, 3) array-like of x, y, width.
std::vector<vac::Sample> toSamples(py::handle points);

py::object diagnosticObject(const vac::Diagnostic& d);
py::list diagnosticList(const std::vector<vac::Diagnostic>& items);
vac::Color toColor(py::handle c);

void bindValues(py::module_& m);
void bindDocument(py::module_& m);
void bindIo(py::module_& m);
void bindEval(py::module_& m);
void bindBuild(py::module_& m);

}  // namespace vacpy
