// SPDX-License-Identifier: MIT
// The document as Python objects: Document, its layers, the cells of each layer by kind and
// in depth order, their ids, times, references and samples (NumPy views).
#include <pybind11/stl.h>

#include "state.hpp"
#include "vac/animation.hpp"
#include "vac/eval.hpp"

namespace vacpy {

namespace {

// The cells of one kind of one layer, or all cells in depth order (kind unset).
struct CellList {
    LayerHandle layer;
    std::optional<vac::CellKind> kind;
    std::size_t size() const {
        const vac::Layer& l = layer.get();
        return kind ? l.count(*kind) : l.order.size();
    }
    py::object at(py::ssize_t i) const {
        py::ssize_t n = static_cast<py::ssize_t>(size());
        if (i < 0) i += n;
        if (i < 0 || i >= n) throw py::index_error("cell index out of range");
        const vac::Layer& l = layer.get();
        vac::CellRef ref =
            kind ? vac::CellRef{*kind, static_cast<std::uint32_t>(i)} : l.order[static_cast<std::size_t>(i)];
        if (!l.contains(ref)) throw py::index_error("the depth order names a cell that does not exist");
        return wrapCell(layer.state, layer.index, ref);
    }
};

struct CellIterator {
    CellList list;
    std::size_t next = 0;
};

struct LayerList {
    StatePtr state;
};

const char* kindAttr(vac::CellKind k) {
    switch (k) {
        case vac::CellKind::KeyVertex: return "key_vertices";
        case vac::CellKind::KeyEdge: return "key_edges";
        case vac::CellKind::KeyFace: return "key_faces";
        case vac::CellKind::InbetweenVertex: return "inbetween_vertices";
        case vac::CellKind::InbetweenEdge: return "inbetween_edges";
        case vac::CellKind::InbetweenFace: return "inbetween_faces";
    }
    return "cells";
}

py::object cellById(const LayerHandle& h, vac::Id id) {
    h.get();
    auto ref = h.state->index(h.index).find(id);
    if (!ref) throw py::key_error("no cell with id " + std::to_string(id));
    return wrapCell(h.state, h.index, *ref);
}

// A depth-order edit that names no cell is a KeyError with the library's message.
void checkEdit(const vac::EditResult& r) {
    if (!r.ok()) throw py::key_error(r.message());
}

py::list cellObjects(const CellHandle& h, const std::vector<vac::CellRef>& refs) {
    py::list out;
    for (vac::CellRef r : refs) out.append(wrapCell(h.state, h.layer, r));
    return out;
}

py::object extrasDict(const vac::Extras& e) {
    py::list attrs;
    for (const auto& a : e.attributes) attrs.append(py::make_tuple(a.name, a.value));
    py::dict d;
    d["attributes"] = attrs;
    d["elements"] = e.elements;
    return std::move(d);
}

const vac::Extras& cellExtras(const CellHandle& h) {
    const vac::Layer& l = LayerHandle{h.state, h.layer}.get();
    if (!l.contains(h.ref)) throw py::index_error("the cell does not exist");
    return vac::visit(l, h.ref, [](const auto& c) -> const vac::Extras& { return c.extras; });
}

vac::Color cellColor(const CellHandle& h) {
    const vac::Layer& l = LayerHandle{h.state, h.layer}.get();
    if (!l.contains(h.ref)) throw py::index_error("the cell does not exist");
    return vac::visit(l, h.ref, [](const auto& c) { return c.color; });
}

const vac::Evaluator& evaluatorOf(const CellHandle& h) { return h.state->evaluator().layer(h.layer); }

// Runs f(evaluator of the cell's layer) without the GIL, under the document's shared lock.
template <class F>
auto evaluate(const CellHandle& h, F&& f) {
    LayerHandle{h.state, h.layer}.get();
    ReadAccess ra(*h.state);
    return f(evaluatorOf(h));
}

std::optional<double> keyTimeOf(const vac::Layer& l, vac::CellRef ref) {
    return vac::visit(l, ref, [](const auto& c) -> std::optional<double> {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, vac::KeyVertex> || std::is_same_v<C, vac::KeyEdge> ||
                      std::is_same_v<C, vac::KeyFace>)
            return c.time;
        else return std::nullopt;
    });
}

std::string cellRepr(const CellHandle& h) {
    const vac::Layer& l = LayerHandle{h.state, h.layer}.get();
    if (!l.contains(h.ref)) return "<deleted cell>";
    std::string s = "<vac." + std::string(vac::cellTypeName(l.typeOf(h.ref))) + " id=" + std::to_string(l.idOf(h.ref));
    if (auto t = keyTimeOf(l, h.ref)) s += " t=" + py::repr(py::float_(*t)).cast<std::string>();
    return s + " layer=" + std::to_string(h.layer) + ">";
}

}  // namespace

void bindDocument(py::module_& m) {
    static_assert(
        std::is_nothrow_move_constructible_v<vac::KeyEdge> && std::is_nothrow_move_constructible_v<vac::Layer>,
        "appending cells or layers must move, never copy, sample storage (views point into it)");

    py::class_<DocState, StatePtr> doc(m, "Document",
                                       "A .vac document: layers of cells, playback, canvas and meta data. "
                                       "Read one with vac.read(), or build one: Document(), add_layer(), "
                                       "LayerBuilder.");
    doc.def(py::init([] { return std::make_shared<DocState>(); }))
        .def_property_readonly(
            "layers", [](const StatePtr& s) { return LayerList{s}; }, "The layers, bottom (first) to top (last).")
        .def(
            "__len__", [](const DocState& s) { return s.doc.layers.size(); }, "Number of layers.")
        .def("__iter__", [](const StatePtr& s) { return py::iter(py::cast(LayerList{s})); })
        .def_property_readonly("cell_count", [](const DocState& s) { return s.doc.cellCount(); })
        .def_property_readonly(
            "version", [](const DocState& s) { return py::make_tuple(s.doc.versionMajor, s.doc.versionMinor); },
            "Format version (major, minor) the document was read as.")
        .def_property_readonly(
            "format",
            [](const DocState& s) -> py::object {
                if (s.format == vac::Format::Unknown) return py::none();
                return py::str(vac::formatName(s.format));
            },
            "The encoding it was read from: 'xml', 'binary', 'vec', or None.")
        .def_property_readonly(
            "read_diagnostics", [](const DocState& s) { return diagnosticList(s.readDiagnostics); },
            "What the reader reported (vac.validate() includes these).")
        .def_property(
            "playback", [](const DocState& s) { return s.doc.playback; },
            [](DocState& s, std::optional<vac::Playback> p) {
                MutationLock lk(s);
                s.doc.playback = std::move(p);
                s.fromReader = false;
            },
            "Playback settings or None; assign a Playback to change them.")
        .def_property(
            "canvas", [](const DocState& s) { return s.doc.canvas; },
            [](DocState& s, std::optional<vac::Canvas> c) {
                MutationLock lk(s);
                s.doc.canvas = std::move(c);
                s.fromReader = false;
            },
            "Canvas or None; assign a Canvas to change it.")
        .def_property(
            "meta",
            [](const DocState& s) {
                py::dict d;
                for (const auto& e : s.doc.meta) d[py::str(e.key)] = e.value;
                return d;
            },
            [](DocState& s, const py::dict& d) {
                std::vector<vac::MetaEntry> meta;
                for (auto item : d) meta.push_back({item.first.cast<std::string>(), item.second.cast<std::string>()});
                MutationLock lk(s);
                s.doc.meta = std::move(meta);
                s.fromReader = false;
            },
            "Meta data as a dict (a copy); assign a dict to change it.")
        .def_property_readonly(
            "key_times",
            [](const DocState& s) {
                std::vector<double> all;
                for (const vac::Layer& l : s.doc.layers) {
                    auto t = vac::keyTimes(l);
                    all.insert(all.end(), t.begin(), t.end());
                }
                std::sort(all.begin(), all.end());
                all.erase(std::unique(all.begin(), all.end()), all.end());
                return all;
            },
            "Sorted distinct times of the key cells of every layer.")
        .def(
            "add_layer",
            [](const StatePtr& s, std::string name, bool visible) {
                MutationLock lk(*s);
                vac::Layer l;
                l.name = std::move(name);
                l.visible = visible;
                s->doc.layers.push_back(std::move(l));
                return LayerHandle{s, s->doc.layers.size() - 1};
            },
            py::arg("name") = "", py::arg("visible") = true, "Appends an empty layer on top and returns it.")
        .def(
            "__eq__", [](const DocState& a, const DocState& b) { return a.doc == b.doc; }, py::is_operator(),
            "Identical content, every number bit for bit (spec 2.3).")
        .def("__repr__", [](const DocState& s) {
            std::string f = s.format == vac::Format::Unknown ? "" : std::string(" ") + vac::formatName(s.format);
            return "<vac.Document" + f + " " + std::to_string(s.doc.layers.size()) + " layers, " +
                   std::to_string(s.doc.cellCount()) + " cells>";
        });
    doc.attr("__hash__") = py::none();

    py::class_<LayerList>(m, "LayerList", "The layers of a document (a sequence).")
        .def("__len__", [](const LayerList& l) { return l.state->doc.layers.size(); })
        .def("__getitem__",
             [](const LayerList& l, py::ssize_t i) {
                 py::ssize_t n = static_cast<py::ssize_t>(l.state->doc.layers.size());
                 if (i < 0) i += n;
                 if (i < 0 || i >= n) throw py::index_error("layer index out of range");
                 return LayerHandle{l.state, static_cast<std::size_t>(i)};
             })
        .def("__repr__", [](const LayerList& l) {
            return "<vac.LayerList of " + std::to_string(l.state->doc.layers.size()) + ">";
        });

    py::class_<LayerHandle> layer(m, "Layer",
                                  "One VAC of a document: its cells in depth order (iteration), by kind "
                                  "(key_vertices, ...) and by id (layer[id]).");
    layer.def_property_readonly("index", [](const LayerHandle& h) { return h.index; })
        .def_property_readonly("document", [](const LayerHandle& h) { return h.state; })
        .def_property(
            "name", [](const LayerHandle& h) { return h.get().name; },
            [](const LayerHandle& h, std::string n) {
                h.get();
                MutationLock lk(*h.state);
                h.get().name = std::move(n);
            })
        .def_property(
            "visible", [](const LayerHandle& h) { return h.get().visible; },
            [](const LayerHandle& h, bool v) {
                h.get();
                MutationLock lk(*h.state);
                h.get().visible = v;
            })
        .def(
            "__len__", [](const LayerHandle& h) { return h.get().cellCount(); }, "Number of cells.")
        .def(
            "__iter__",
            [](const LayerHandle& h) {
                return CellIterator{CellList{h, std::nullopt}};
            },
            "The cells in depth order, back to front.")
        .def("__getitem__", &cellById, py::arg("id"), "The cell with this id (KeyError when none).")
        .def("__contains__",
             [](const LayerHandle& h, vac::Id id) {
                 h.get();
                 return h.state->index(h.index).find(id).has_value();
             })
        .def(
            "get",
            [](const LayerHandle& h, vac::Id id) -> py::object {
                h.get();
                auto ref = h.state->index(h.index).find(id);
                return ref ? wrapCell(h.state, h.index, *ref) : py::object(py::none());
            },
            py::arg("id"), "The cell with this id, or None.")
        .def_property_readonly(
            "cells",
            [](const LayerHandle& h) {
                return CellList{h, std::nullopt};
            },
            "Every cell in depth order, back to front.")
        .def_property_readonly("key_times", [](const LayerHandle& h) { return vac::keyTimes(h.get()); })
        .def(
            "cells_at",
            [](const LayerHandle& h, double t) {
                h.get();
                std::vector<vac::CellRef> refs;
                {
                    ReadAccess ra(*h.state);
                    refs = h.state->evaluator().layer(h.index).cellsAt(t);
                }
                return cellObjects(CellHandle{h.state, h.index, {}}, refs);
            },
            py::arg("t"), "The cells alive at t (spec 4.1), in depth order.")
        .def(
            "move_to_front",
            [](const LayerHandle& h, vac::Id id) {
                h.get();
                MutationLock lk(*h.state);
                checkEdit(vac::moveToFront(h.get(), id));
            },
            py::arg("id"), "Draws the cell last (spec 3.10).")
        .def(
            "move_to_back",
            [](const LayerHandle& h, vac::Id id) {
                h.get();
                MutationLock lk(*h.state);
                checkEdit(vac::moveToBack(h.get(), id));
            },
            py::arg("id"), "Draws the cell first.")
        .def(
            "move_above",
            [](const LayerHandle& h, vac::Id id, vac::Id below) {
                h.get();
                MutationLock lk(*h.state);
                checkEdit(vac::moveAbove(h.get(), id, below));
            },
            py::arg("id"), py::arg("below"), "Draws the cell just in front of `below`.")
        .def_property_readonly("extras", [](const LayerHandle& h) { return extrasDict(h.get().extras); })
        .def(
            "__eq__", [](const LayerHandle& a, const LayerHandle& b) { return a.get() == b.get(); }, py::is_operator())
        .def("__repr__", [](const LayerHandle& h) {
            const vac::Layer& l = h.get();
            return "<vac.Layer " + std::to_string(h.index) + " '" + l.name + "' " + std::to_string(l.cellCount()) +
                   " cells>";
        });
    for (vac::CellKind k : vac::kCellKinds)
        layer.def_property_readonly(kindAttr(k), [k](const LayerHandle& h) { return CellList{h, k}; });
    layer.attr("__hash__") = py::none();

    py::class_<CellList>(m, "CellList", "Cells of a layer (a sequence): of one kind, or all in depth order.")
        .def("__len__", &CellList::size)
        .def("__getitem__", &CellList::at)
        .def("__iter__", [](const CellList& l) { return CellIterator{l}; })
        .def("__repr__", [](const CellList& l) { return "<vac.CellList of " + std::to_string(l.size()) + ">"; });
    py::class_<CellIterator>(m, "_CellIterator")
        .def("__iter__", [](CellIterator& it) -> CellIterator& { return it; })
        .def("__next__", [](CellIterator& it) {
            if (it.next >= it.list.size()) throw py::stop_iteration();
            return it.list.at(static_cast<py::ssize_t>(it.next++));
        });

    py::class_<CellHandle>(m, "Cell", "A cell of a layer (base class of the six cell classes).")
        .def_property_readonly("id",
                               [](const CellHandle& h) {
                                   const vac::Layer& l = LayerHandle{h.state, h.layer}.get();
                                   if (!l.contains(h.ref)) throw py::index_error("the cell does not exist");
                                   return l.idOf(h.ref);
                               })
        .def_property_readonly(
            "type",
            [](const CellHandle& h) {
                const vac::Layer& l = LayerHandle{h.state, h.layer}.get();
                if (!l.contains(h.ref)) throw py::index_error("the cell does not exist");
                return std::string(vac::cellTypeName(l.typeOf(h.ref)));
            },
            "The paper's type as its XML name, e.g. 'key-open-edge'.")
        .def_property_readonly("is_key", [](const CellHandle& h) { return vac::isKey(h.ref.kind); })
        .def_property_readonly("layer",
                               [](const CellHandle& h) {
                                   return LayerHandle{h.state, h.layer};
                               })
        .def_property_readonly("color", &cellColor)
        .def_property_readonly(
            "extras", [](const CellHandle& h) { return extrasDict(cellExtras(h)); },
            "Content the reader kept but did not know: {'attributes': [(name, value)], "
            "'elements': [xml]}.")
        .def_property_readonly(
            "time_span",
            [](const CellHandle& h) -> py::object {
                LayerHandle{h.state, h.layer}.get();
                auto span = evaluatorOf(h).timeSpan(h.ref);
                if (!span) return py::none();
                return py::make_tuple(span->first, span->last);
            },
            "(first, last) times (spec 4.2), or None when a reference does not resolve.")
        .def(
            "alive_at",
            [](const CellHandle& h, double t) {
                LayerHandle{h.state, h.layer}.get();
                return evaluatorOf(h).existsAt(h.ref, t);
            },
            py::arg("t"), "Whether the cell exists at t (spec 4.1).")
        .def_property_readonly(
            "boundary",
            [](const CellHandle& h) {
                const vac::Layer& l = LayerHandle{h.state, h.layer}.get();
                return cellObjects(h, vac::boundary(l, h.state->index(h.layer), h.ref));
            },
            "The cells this cell references (spec 3.3), each once.")
        .def_property_readonly(
            "star",
            [](const CellHandle& h) {
                LayerHandle{h.state, h.layer}.get();
                return cellObjects(h, h.state->star(h.layer).star(h.ref));
            },
            "The cells whose boundary holds this cell.")
        .def(
            "__eq__",
            [](const CellHandle& a, const CellHandle& b) {
                return a.state == b.state && a.layer == b.layer && a.ref == b.ref;
            },
            py::is_operator())
        .def("__hash__",
             [](const CellHandle& h) {
                 return py::hash(py::make_tuple(reinterpret_cast<std::uintptr_t>(h.state.get()), h.layer,
                                                static_cast<int>(h.ref.kind), h.ref.index));
             })
        .def("__repr__", &cellRepr);

    py::class_<KeyVertexCell, CellHandle>(m, "KeyVertex", "A key vertex: a point at one time.")
        .def_property_readonly("time", [](const KeyVertexCell& h) { return h.get<vac::KeyVertex>().time; })
        .def_property_readonly("position", [](const KeyVertexCell& h) {
            const auto& v = h.get<vac::KeyVertex>();
            return py::make_tuple(v.position.x, v.position.y);
        });

    py::class_<KeyEdgeCell, CellHandle>(m, "KeyEdge", "A key edge: an open or closed sampled curve at one time.")
        .def_property_readonly("time", [](const KeyEdgeCell& h) { return h.get<vac::KeyEdge>().time; })
        .def_property_readonly("closed", [](const KeyEdgeCell& h) { return h.get<vac::KeyEdge>().closed; })
        .def_property_readonly(
            "start",
            [](const KeyEdgeCell& h) -> py::object {
                const auto& e = h.get<vac::KeyEdge>();
                return e.closed ? py::object(py::none()) : py::int_(e.start);
            },
            "Id of the start vertex (None for a closed edge).")
        .def_property_readonly(
            "end",
            [](const KeyEdgeCell& h) -> py::object {
                const auto& e = h.get<vac::KeyEdge>();
                return e.closed ? py::object(py::none()) : py::int_(e.end);
            },
            "Id of the end vertex (None for a closed edge).")
        .def_property_readonly(
            "samples", [](const KeyEdgeCell& h) { return rowsView(h.get<vac::KeyEdge>().curve, py::cast(h.state)); },
            "The curve as a read-only (N, 3) float64 array of x, y, width: a view of the document's "
            "memory (no copy), valid for as long as the array lives.");

    py::class_<KeyFaceCell, CellHandle>(m, "KeyFace", "A key face: cycles filled with a winding rule at one time.")
        .def_property_readonly("time", [](const KeyFaceCell& h) { return h.get<vac::KeyFace>().time; })
        .def_property_readonly("cycles", [](const KeyFaceCell& h) { return h.get<vac::KeyFace>().cycles; })
        .def_property_readonly("winding", [](const KeyFaceCell& h) { return h.get<vac::KeyFace>().winding; });

    py::class_<InbetweenVertexCell, CellHandle>(m, "InbetweenVertex",
                                                "An inbetween vertex: a point moving between two key vertices.")
        .def_property_readonly("before",
                               [](const InbetweenVertexCell& h) { return h.get<vac::InbetweenVertex>().before; })
        .def_property_readonly("after",
                               [](const InbetweenVertexCell& h) { return h.get<vac::InbetweenVertex>().after; })
        .def(
            "position_at",
            [](const InbetweenVertexCell& h, double t) -> py::object {
                h.get<vac::InbetweenVertex>();
                vac::Vec2 p;
                if (!evaluate(h, [&](const vac::Evaluator& ev) { return ev.vertexPosition(h.ref, t, p); }))
                    return py::none();
                return py::make_tuple(p.x, p.y);
            },
            py::arg("t"), "Position at t (clamped to its span), or None when it cannot be evaluated.");

    py::class_<InbetweenEdgeCell, CellHandle>(m, "InbetweenEdge",
                                              "An inbetween edge: a curve moving between key edges.")
        .def_property_readonly("closed", [](const InbetweenEdgeCell& h) { return h.get<vac::InbetweenEdge>().closed; })
        .def_property_readonly("before_path",
                               [](const InbetweenEdgeCell& h) { return h.get<vac::InbetweenEdge>().beforePath; })
        .def_property_readonly("after_path",
                               [](const InbetweenEdgeCell& h) { return h.get<vac::InbetweenEdge>().afterPath; })
        .def_property_readonly(
            "start", [](const InbetweenEdgeCell& h) { return h.get<vac::InbetweenEdge>().start.vertices; },
            "The animated start vertex: inbetween vertex ids in time order.")
        .def_property_readonly("end",
                               [](const InbetweenEdgeCell& h) { return h.get<vac::InbetweenEdge>().end.vertices; })
        .def_property_readonly("before_cycle",
                               [](const InbetweenEdgeCell& h) { return h.get<vac::InbetweenEdge>().beforeCycle; })
        .def_property_readonly("after_cycle",
                               [](const InbetweenEdgeCell& h) { return h.get<vac::InbetweenEdge>().afterCycle; });

    py::class_<InbetweenFaceCell, CellHandle>(m, "InbetweenFace",
                                              "An inbetween face: animated cycles between key faces.")
        .def_property_readonly("before_faces",
                               [](const InbetweenFaceCell& h) { return h.get<vac::InbetweenFace>().beforeFaces; })
        .def_property_readonly("after_faces",
                               [](const InbetweenFaceCell& h) { return h.get<vac::InbetweenFace>().afterFaces; })
        .def_property_readonly("cycles", [](const InbetweenFaceCell& h) { return h.get<vac::InbetweenFace>().cycles; })
        .def_property_readonly("winding",
                               [](const InbetweenFaceCell& h) { return h.get<vac::InbetweenFace>().winding; });

    // Geometry at t of any edge or face (key cells give their own).
    auto curveAt = [](const CellHandle& h, double t) -> py::object {
        std::vector<vac::Sample> out;
        if (!evaluate(h, [&](const vac::Evaluator& ev) { return ev.edgeCurve(h.ref, t, out); })) return py::none();
        return ownedSamples(std::move(out));
    };
    const char* curveDoc =
        "The sampled curve at t (spec 6.8, 6.9) as an (N, 3) array it owns, or None when the "
        "edge cannot be evaluated.";
    py::reinterpret_borrow<py::class_<KeyEdgeCell, CellHandle>>(m.attr("KeyEdge"))
        .def("curve_at", curveAt, py::arg("t"), curveDoc);
    py::reinterpret_borrow<py::class_<InbetweenEdgeCell, CellHandle>>(m.attr("InbetweenEdge"))
        .def("curve_at", curveAt, py::arg("t"), curveDoc);
    auto cyclesAt = [](const CellHandle& h, double t) -> py::object {
        std::vector<vac::FaceCycle> out;
        if (!evaluate(h, [&](const vac::Evaluator& ev) { return ev.faceCycles(h.ref, t, out); })) return py::none();
        py::list rings;
        for (vac::FaceCycle& c : out) rings.append(ownedPoints(std::move(c.points)));
        return std::move(rings);
    };
    const char* cyclesDoc =
        "The closed polylines of the face at t (spec 6.10) as (N, 2) arrays whose last point "
        "repeats the first (as a closed edge's curve does), or None when it cannot be evaluated.";
    py::reinterpret_borrow<py::class_<KeyFaceCell, CellHandle>>(m.attr("KeyFace"))
        .def("cycles_at", cyclesAt, py::arg("t"), cyclesDoc);
    py::reinterpret_borrow<py::class_<InbetweenFaceCell, CellHandle>>(m.attr("InbetweenFace"))
        .def("cycles_at", cyclesAt, py::arg("t"), cyclesDoc);
}

}  // namespace vacpy
