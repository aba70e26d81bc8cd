// SPDX-License-Identifier: MIT
// Building documents: LayerBuilder (cells one by one) and the animation builder (keyframed
// drawings, spec chapter 13).
#include <pybind11/stl.h>

#include "state.hpp"
#include "vac/animation.hpp"
#include "vac/builder.hpp"

namespace vacpy {

namespace {

// A vac::LayerBuilder holds a reference to its layer, which moves when layers are added;
// this one names the layer by index and remakes the C++ builder when the layer moved or
// changed behind its back (so ids stay fresh).
class PyLayerBuilder {
public:
    explicit PyLayerBuilder(LayerHandle layer) : layer_(std::move(layer)) { layer_.get(); }

    template <class F>
    vac::Id add(F&& f) {
        layer_.get();
        MutationLock lk(*layer_.state);
        vac::Layer& l = layer_.get();
        if (!builder_ || &l != built_ || l.cellCount() != cells_) {
            builder_ = std::make_unique<vac::LayerBuilder>(l);
            built_ = &l;
        }
        vac::Id id = f(*builder_);
        cells_ = l.cellCount();
        return id;
    }
    vac::Id nextId() {
        vac::Layer& l = layer_.get();
        if (!builder_ || &l != built_ || l.cellCount() != cells_) return vac::LayerBuilder(l).nextId();
        return builder_->nextId();
    }
    const LayerHandle& layer() const { return layer_; }

private:
    LayerHandle layer_;
    std::unique_ptr<vac::LayerBuilder> builder_;
    const vac::Layer* built_ = nullptr;
    std::size_t cells_ = 0;
};

vac::Vec2 toVec2(const py::sequence& p) {
    if (p.size() != 2) throw py::value_error("a position is (x, y)");
    return vac::Vec2{p[0].cast<double>(), p[1].cast<double>()};
}

struct AnimationOutput {
    StatePtr document;
    std::vector<std::unordered_map<std::string, vac::Id>> keyCells;
};

}  // namespace

void bindBuild(py::module_& m) {
    using B = vac::LayerBuilder;
    py::class_<PyLayerBuilder>(m, "LayerBuilder",
                               "Appends cells to a layer: each new cell goes in front, with a fresh id (one more "
                               "than the largest). Checks nothing: run vac.validate() on the result.")
        .def(py::init<LayerHandle>(), py::arg("layer"))
        .def_property_readonly("layer", &PyLayerBuilder::layer)
        .def_property_readonly("next_id", &PyLayerBuilder::nextId, "The id the next cell gets.")
        .def(
            "key_vertex",
            [](PyLayerBuilder& b, double t, const py::sequence& p, vac::Color c) {
                vac::Vec2 v = toVec2(p);
                return b.add([&](B& x) { return x.keyVertex(t, v, c); });
            },
            py::arg("time"), py::arg("position"), py::arg("color") = vac::Color{})
        .def(
            "key_open_edge",
            [](PyLayerBuilder& b, double t, vac::Id start, vac::Id end, const py::object& samples, vac::Color c) {
                auto s = toSamples(samples);
                return b.add([&](B& x) { return x.keyOpenEdge(t, start, end, std::move(s), c); });
            },
            py::arg("time"), py::arg("start"), py::arg("end"), py::arg("samples"), py::arg("color") = vac::Color{},
            "samples: (N, 3) array-like of x, y, width.")
        .def(
            "key_closed_edge",
            [](PyLayerBuilder& b, double t, const py::object& samples, vac::Color c) {
                auto s = toSamples(samples);
                return b.add([&](B& x) { return x.keyClosedEdge(t, std::move(s), c); });
            },
            py::arg("time"), py::arg("samples"), py::arg("color") = vac::Color{})
        .def(
            "key_face",
            [](PyLayerBuilder& b, double t, std::vector<vac::Cycle> cycles, vac::Color c, vac::WindingRule w) {
                return b.add([&](B& x) { return x.keyFace(t, std::move(cycles), c, w); });
            },
            py::arg("time"), py::arg("cycles"), py::arg("color") = vac::Color{},
            py::arg("winding") = vac::WindingRule::EvenOdd)
        .def(
            "inbetween_vertex",
            [](PyLayerBuilder& b, vac::Id before, vac::Id after, vac::Color c) {
                return b.add([&](B& x) { return x.inbetweenVertex(before, after, c); });
            },
            py::arg("before"), py::arg("after"), py::arg("color") = vac::Color{})
        .def(
            "inbetween_open_edge",
            [](PyLayerBuilder& b, vac::Path before, vac::Path after, std::vector<vac::Id> start,
               std::vector<vac::Id> end, vac::Color c) {
                return b.add([&](B& x) {
                    return x.inbetweenOpenEdge(std::move(before), std::move(after),
                                               vac::AnimatedVertex{std::move(start)},
                                               vac::AnimatedVertex{std::move(end)}, c);
                });
            },
            py::arg("before"), py::arg("after"), py::arg("start"), py::arg("end"), py::arg("color") = vac::Color{},
            "start, end: the animated vertices, inbetween vertex ids in time order.")
        .def(
            "inbetween_closed_edge",
            [](PyLayerBuilder& b, vac::Cycle before, vac::Cycle after, vac::Color c) {
                return b.add([&](B& x) { return x.inbetweenClosedEdge(std::move(before), std::move(after), c); });
            },
            py::arg("before"), py::arg("after"), py::arg("color") = vac::Color{})
        .def(
            "inbetween_face",
            [](PyLayerBuilder& b, std::vector<vac::Id> before, std::vector<vac::Id> after,
               std::vector<vac::AnimatedCycle> cycles, vac::Color c, vac::WindingRule w) {
                return b.add([&](B& x) {
                    return x.inbetweenFace(std::move(before), std::move(after), std::move(cycles), c, w);
                });
            },
            py::arg("before_faces"), py::arg("after_faces"), py::arg("cycles"), py::arg("color") = vac::Color{},
            py::arg("winding") = vac::WindingRule::EvenOdd)
        .def("__repr__", [](const PyLayerBuilder& b) {
            return "<vac.LayerBuilder of layer " + std::to_string(b.layer().index) + ">";
        });

    auto cycleCells = [](const std::vector<std::pair<vac::Id, vac::Orientation>>& cells) {
        std::vector<vac::CycleCell> out;
        for (const auto& [id, o] : cells) out.push_back(vac::CycleCell{id, o});
        return out;
    };
    m.def(
        "time_chain_cycle",
        [cycleCells](const std::vector<std::pair<vac::Id, vac::Orientation>>& cells) {
            return vac::timeChainCycle(cycleCells(cells));
        },
        py::arg("cells"),
        "An animated cycle that is one node at every time (spec 3.8): (id, Orientation) pairs in time order, "
        "alternating inbetween and key cells, first and last inbetween.");
    m.def(
        "ring_cycle",
        [cycleCells](const std::vector<std::pair<vac::Id, vac::Orientation>>& cells) {
            return vac::ringCycle(cycleCells(cells));
        },
        py::arg("cells"), "An animated cycle over one time span: (id, Orientation) pairs around the boundary.");

    py::class_<vac::KeyStroke>(m, "KeyStroke", "One stroke of a key drawing (spec 13.2).")
        .def(py::init([](std::string id, const py::object& points, bool closed, vac::Color color,
                         std::vector<std::string> from) {
                 vac::KeyStroke s;
                 s.id = std::move(id);
                 s.points = toSamples(points);
                 s.closed = closed;
                 s.color = color;
                 s.from = std::move(from);
                 return s;
             }),
             py::arg("id"), py::arg("points"), py::arg("closed") = false, py::arg("color") = vac::Color{},
             py::arg("from_") = std::vector<std::string>{},
             "points: (N, 3) array-like of x, y, width; from_: ids of the strokes of the previous key drawing "
             "this one continues (empty: the same id).")
        .def_readwrite("id", &vac::KeyStroke::id)
        .def_property(
            "points", [](const vac::KeyStroke& s) { return ownedSamples(std::vector<vac::Sample>(s.points)); },
            [](vac::KeyStroke& s, const py::object& p) { s.points = toSamples(p); })
        .def_readwrite("closed", &vac::KeyStroke::closed)
        .def_readwrite("color", &vac::KeyStroke::color)
        .def_readwrite("from_", &vac::KeyStroke::from)
        .def("__repr__", [](const vac::KeyStroke& s) {
            return "<vac.KeyStroke '" + s.id + "' " + std::to_string(s.points.size()) + " points>";
        });

    py::class_<vac::KeyRegion>(m, "KeyRegion", "A filled region of a key drawing, bounded by its closed strokes.")
        .def(py::init([](std::string id, std::vector<std::string> boundary, vac::Color color, vac::WindingRule w,
                         std::vector<std::string> from) {
                 return vac::KeyRegion{std::move(id), std::move(boundary), color, w, std::move(from)};
             }),
             py::arg("id"), py::arg("boundary"), py::arg("color") = vac::Color{},
             py::arg("winding") = vac::WindingRule::EvenOdd, py::arg("from_") = std::vector<std::string>{})
        .def_readwrite("id", &vac::KeyRegion::id)
        .def_readwrite("boundary", &vac::KeyRegion::boundary)
        .def_readwrite("color", &vac::KeyRegion::color)
        .def_readwrite("winding", &vac::KeyRegion::winding)
        .def_readwrite("from_", &vac::KeyRegion::from)
        .def("__repr__", [](const vac::KeyRegion& r) { return "<vac.KeyRegion '" + r.id + "'>"; });

    py::class_<vac::KeyDrawing>(m, "KeyDrawing", "Everything drawn at one key time.")
        .def(py::init([](double time, std::vector<vac::KeyStroke> strokes, std::vector<vac::KeyRegion> regions,
                         std::vector<std::string> order) {
                 return vac::KeyDrawing{time, std::move(strokes), std::move(regions), std::move(order)};
             }),
             py::arg("time"), py::arg("strokes") = std::vector<vac::KeyStroke>{},
             py::arg("regions") = std::vector<vac::KeyRegion>{}, py::arg("order") = std::vector<std::string>{})
        .def_readwrite("time", &vac::KeyDrawing::time)
        .def_readwrite("strokes", &vac::KeyDrawing::strokes)
        .def_readwrite("regions", &vac::KeyDrawing::regions)
        .def_readwrite("order", &vac::KeyDrawing::order)
        .def("__repr__", [](const vac::KeyDrawing& k) {
            return "<vac.KeyDrawing t=" + py::repr(py::float_(k.time)).cast<std::string>() + " " +
                   std::to_string(k.strokes.size()) + " strokes, " + std::to_string(k.regions.size()) + " regions>";
        });

    py::class_<vac::AnimationError>(m, "AnimationProblem", "Where the input of build_animation() is wrong.")
        .def_readonly("key", &vac::AnimationError::key, "index of the key drawing")
        .def_readonly("time", &vac::AnimationError::time)
        .def_readonly("id", &vac::AnimationError::id, "the stroke or region ('' for the drawing)")
        .def_readonly("message", &vac::AnimationError::message)
        .def("__str__", [](const vac::AnimationError& e) { return vac::formatAnimationErrors({e}); })
        .def("__repr__", [](const vac::AnimationError& e) {
            return "<vac.AnimationProblem key=" + std::to_string(e.key) + " id='" + e.id + "': " + e.message + ">";
        });

    m.def("_build_animation", [](const std::vector<vac::KeyDrawing>& keys, bool validate, std::string name) {
        vac::AnimationOptions o;
        o.validate = validate;
        vac::AnimationResult r;
        {
            py::gil_scoped_release release;
            r = vac::buildAnimation(keys, o);
        }
        if (!r.ok()) return py::make_tuple(py::none(), py::none(), r.errors);
        auto s = std::make_shared<DocState>();
        r.layer.name = std::move(name);
        s->doc.layers.push_back(std::move(r.layer));
        return py::make_tuple(py::cast(StatePtr(std::move(s))), r.keyCells, py::list());
    });
}

}  // namespace vacpy
