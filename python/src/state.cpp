// SPDX-License-Identifier: MIT
#include "state.hpp"

#include <pybind11/numpy.h>

namespace vacpy {

void DocState::syncCaches() const {
    if (cacheGeneration_ == generation) return;
    evaluator_.reset();
    frames_.reset();
    indexes_.clear();
    stars_.clear();
    indexes_.resize(doc.layers.size());
    stars_.resize(doc.layers.size());
    cacheGeneration_ = generation;
}

const vac::DocumentEvaluator& DocState::evaluator() const {
    std::lock_guard<std::mutex> g(cacheMutex_);
    syncCaches();
    if (!evaluator_) evaluator_ = std::make_unique<vac::DocumentEvaluator>(doc);
    return *evaluator_;
}

static bool sameRenderOptions(const vac::RenderOptions& a, const vac::RenderOptions& b) {
    return a.ds == b.ds && a.capSegments == b.capSegments && a.visibleLayersOnly == b.visibleLayersOnly;
}

const vac::FrameBuilder& DocState::frames(const vac::RenderOptions& options) const {
    std::lock_guard<std::mutex> g(cacheMutex_);
    syncCaches();
    if (!frames_ || !sameRenderOptions(options, framesOptions_)) {
        frames_ = std::make_unique<vac::FrameBuilder>(doc, options);
        framesOptions_ = options;
    }
    return *frames_;
}

const vac::IdIndex& DocState::index(std::size_t layer) const {
    std::lock_guard<std::mutex> g(cacheMutex_);
    syncCaches();
    auto& slot = indexes_.at(layer);
    if (!slot) slot = std::make_unique<vac::IdIndex>(doc.layers[layer]);
    return *slot;
}

const vac::StarIndex& DocState::star(std::size_t layer) const {
    const vac::IdIndex& idx = index(layer);
    std::lock_guard<std::mutex> g(cacheMutex_);
    auto& slot = stars_.at(layer);
    if (!slot) slot = std::make_unique<vac::StarIndex>(doc.layers[layer], idx);
    return *slot;
}

MutationLock::MutationLock(DocState& s) : state_(s) {
    py::gil_scoped_release release;
    guard_ = std::unique_lock<std::shared_mutex>(s.lock);
}

vac::Layer& LayerHandle::get() const {
    if (index >= state->doc.layers.size()) throw py::index_error("the layer does not exist");
    return state->doc.layers[index];
}

py::object wrapCell(const StatePtr& state, std::size_t layer, vac::CellRef ref) {
    CellHandle h{state, layer, ref};
    switch (ref.kind) {
        case vac::CellKind::KeyVertex: return py::cast(KeyVertexCell{h});
        case vac::CellKind::KeyEdge: return py::cast(KeyEdgeCell{h});
        case vac::CellKind::KeyFace: return py::cast(KeyFaceCell{h});
        case vac::CellKind::InbetweenVertex: return py::cast(InbetweenVertexCell{h});
        case vac::CellKind::InbetweenEdge: return py::cast(InbetweenEdgeCell{h});
        case vac::CellKind::InbetweenFace: return py::cast(InbetweenFaceCell{h});
    }
    throw py::value_error("not a cell kind");
}

py::object arrayView(const double* data, std::size_t count, std::size_t cols, std::size_t stride, py::handle base) {
    static const double empty[3] = {0, 0, 0};
    py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(cols)},
                {static_cast<py::ssize_t>(stride), static_cast<py::ssize_t>(sizeof(double))}, data ? data : empty,
                base);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return std::move(a);
}

template <class T>
static py::object owned(std::vector<T>&& v) {
    auto* holder = new std::vector<T>(std::move(v));
    py::capsule base(holder, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    const std::size_t cols = sizeof(T) / sizeof(double);
    static const double empty[3] = {0, 0, 0};
    py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(holder->size()), static_cast<py::ssize_t>(cols)},
                {static_cast<py::ssize_t>(sizeof(T)), static_cast<py::ssize_t>(sizeof(double))},
                holder->empty() ? empty : &holder->front().x, base);
    return std::move(a);
}
py::object ownedSamples(std::vector<vac::Sample>&& v) { return owned(std::move(v)); }
py::object ownedPoints(std::vector<vac::Vec2>&& v) { return owned(std::move(v)); }

std::vector<vac::Sample> toSamples(py::handle points) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
    if (!a) throw py::type_error("samples must be an (N, 3) array-like of x, y, width");
    if (a.ndim() == 1 && a.shape(0) == 0) return {};
    if (a.ndim() != 2 || a.shape(1) != 3) throw py::value_error("samples must have shape (N, 3): x, y, width");
    std::vector<vac::Sample> out(static_cast<std::size_t>(a.shape(0)));
    auto r = a.unchecked<2>();
    for (py::ssize_t i = 0; i < a.shape(0); ++i)
        out[static_cast<std::size_t>(i)] = vac::Sample{r(i, 0), r(i, 1), r(i, 2)};
    return out;
}

py::object diagnosticObject(const vac::Diagnostic& d) { return py::cast(d); }

py::list diagnosticList(const std::vector<vac::Diagnostic>& items) {
    py::list out;
    for (const vac::Diagnostic& d : items) out.append(py::cast(d));
    return out;
}

}  // namespace vacpy
