// SPDX-License-Identifier: MIT
// Plain values: colours, halfedges, paths, cycles, animated cycles, playback, canvas, the
// enumerations, diagnostics and the code catalogue.
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "state.hpp"

namespace vacpy {

namespace {

std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

std::string idList(const std::vector<vac::Id>& ids) {
    std::string s = "[";
    for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
    return s + "]";
}

std::string halfedgesRepr(const std::vector<vac::Halfedge>& hs) {
    std::string s = "[";
    for (std::size_t i = 0; i < hs.size(); ++i)
        s += (i ? ", " : "") + std::string(hs[i].forward ? "+" : "-") + std::to_string(hs[i].edge);
    return s + "]";
}

py::object label(vac::NodeLabel l) { return l == vac::kNullLabel ? py::object(py::none()) : py::int_(l); }
vac::NodeLabel toLabel(const py::object& o) { return o.is_none() ? vac::kNullLabel : o.cast<vac::NodeLabel>(); }

}  // namespace

vac::Color toColor(py::handle c) {
    if (c.is_none()) return vac::Color{};
    return c.cast<vac::Color>();
}

void bindValues(py::module_& m) {
    py::enum_<vac::Severity> severity(m, "Severity",
                                      "Severity of a diagnostic (spec 9.1); str() gives its "
                                      "report name: 'fatal', 'error', 'warning', 'info'.");
    severity.value("FATAL", vac::Severity::Fatal, "the input could not be read into a document")
        .value("ERROR", vac::Severity::Error, "the document violates a MUST of the spec")
        .value("WARNING", vac::Severity::Warning, "legal but suspicious or lossy")
        .value("INFO", vac::Severity::Info, "for the record");
    // After the values: py::enum_ installs its own __str__ when the first value is added.
    severity.attr("__str__") =
        py::cpp_function([](vac::Severity s) { return std::string(vac::severityName(s)); }, py::is_method(severity));

    py::enum_<vac::WindingRule>(m, "WindingRule", "Winding rule of a face (spec 3.8).")
        .value("EVEN_ODD", vac::WindingRule::EvenOdd)
        .value("NON_ZERO", vac::WindingRule::NonZero)
        .value("POSITIVE", vac::WindingRule::Positive)
        .value("NEGATIVE", vac::WindingRule::Negative);

    py::enum_<vac::Orientation>(m, "Orientation", "Orientation of an animated-cycle node (spec 3.8).")
        .value("NONE", vac::Orientation::None)
        .value("FORWARD", vac::Orientation::Forward)
        .value("BACKWARD", vac::Orientation::Backward);

    py::enum_<vac::PlayMode>(m, "PlayMode", "How the playback repeats (spec 2.3).")
        .value("NORMAL", vac::PlayMode::Normal)
        .value("LOOP", vac::PlayMode::Loop)
        .value("BOUNCE", vac::PlayMode::Bounce);

    py::class_<vac::Color>(m, "Color",
                           "A colour: r, g, b in [0, 255], a in [0, 1] (spec 3.9). Tuples (r, g, b[, a]) "
                           "are accepted wherever a Color is.")
        .def(py::init([](double r, double g, double b, double a) {
                 return vac::Color{r, g, b, a};
             }),
             py::arg("r") = 0.0, py::arg("g") = 0.0, py::arg("b") = 0.0, py::arg("a") = 1.0)
        .def(py::init([](const py::tuple& t) {
            if (t.size() != 3 && t.size() != 4) throw py::value_error("a colour is (r, g, b) or (r, g, b, a)");
            return vac::Color{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(),
                              t.size() == 4 ? t[3].cast<double>() : 1.0};
        }))
        .def_readwrite("r", &vac::Color::r)
        .def_readwrite("g", &vac::Color::g)
        .def_readwrite("b", &vac::Color::b)
        .def_readwrite("a", &vac::Color::a)
        .def("__iter__", [](const vac::Color& c) { return py::iter(py::make_tuple(c.r, c.g, c.b, c.a)); })
        .def(
            "__eq__", [](const vac::Color& a, const vac::Color& b) { return a == b; }, py::is_operator())
        .def("__repr__", [](const vac::Color& c) {
            return "Color(" + num(c.r) + ", " + num(c.g) + ", " + num(c.b) + ", " + num(c.a) + ")";
        });
    py::implicitly_convertible<py::tuple, vac::Color>();

    py::class_<vac::Halfedge>(m, "Halfedge", "A key edge traversed forward (start to end) or backward.")
        .def(py::init([](vac::Id edge, bool forward) {
                 return vac::Halfedge{edge, forward};
             }),
             py::arg("edge"), py::arg("forward") = true)
        .def_readwrite("edge", &vac::Halfedge::edge, "id of the key edge")
        .def_readwrite("forward", &vac::Halfedge::forward)
        .def(
            "__eq__", [](const vac::Halfedge& a, const vac::Halfedge& b) { return a == b; }, py::is_operator())
        .def("__repr__", [](const vac::Halfedge& h) {
            return "Halfedge(" + std::to_string(h.edge) + (h.forward ? ")" : ", forward=False)");
        });

    py::class_<vac::Path>(m, "Path", "A path (spec 3.5): one key vertex, or a chain of open halfedges.")
        .def(py::init([](std::vector<vac::Halfedge> halfedges, vac::Id vertex) {
                 return vac::Path{std::move(halfedges), vertex};
             }),
             py::arg("halfedges") = std::vector<vac::Halfedge>{}, py::arg("vertex") = 0)
        .def_readwrite("halfedges", &vac::Path::halfedges)
        .def_readwrite("vertex", &vac::Path::vertex, "the key vertex when there are no halfedges")
        .def_property_readonly("is_vertex", &vac::Path::isVertex)
        .def(
            "__eq__", [](const vac::Path& a, const vac::Path& b) { return a == b; }, py::is_operator())
        .def("__repr__", [](const vac::Path& p) {
            return p.isVertex() ? "Path(vertex=" + std::to_string(p.vertex) + ")"
                                : "Path(" + halfedgesRepr(p.halfedges) + ")";
        });

    py::class_<vac::Cycle>(m, "Cycle",
                           "A cycle (spec 3.6): a Steiner vertex, one closed halfedge repeated, or a "
                           "circular chain of open halfedges; s0 in [0, 1) is its starting point.")
        .def(py::init([](std::vector<vac::Halfedge> halfedges, vac::Id vertex, double s0) {
                 return vac::Cycle{std::move(halfedges), vertex, s0};
             }),
             py::arg("halfedges") = std::vector<vac::Halfedge>{}, py::arg("vertex") = 0, py::arg("s0") = 0.0)
        .def_readwrite("halfedges", &vac::Cycle::halfedges)
        .def_readwrite("vertex", &vac::Cycle::vertex, "the Steiner vertex when there are no halfedges")
        .def_readwrite("s0", &vac::Cycle::s0)
        .def_property_readonly("is_vertex", &vac::Cycle::isVertex)
        .def(
            "__eq__", [](const vac::Cycle& a, const vac::Cycle& b) { return a == b; }, py::is_operator())
        .def("__repr__", [](const vac::Cycle& c) {
            if (c.isVertex()) return "Cycle(vertex=" + std::to_string(c.vertex) + ")";
            return "Cycle(" + halfedgesRepr(c.halfedges) + (c.s0 != 0 ? ", s0=" + num(c.s0) : "") + ")";
        });

    py::class_<vac::AnimatedCycleNode>(m, "AnimatedCycleNode",
                                       "One node of an animated cycle (spec 3.8); links are labels of "
                                       "nodes of the same cycle, None for no node.")
        .def(py::init([](vac::NodeLabel lbl, vac::Id cell, vac::Orientation o, py::object previous, py::object next,
                         py::object before, py::object after) {
                 return vac::AnimatedCycleNode{
                     lbl, cell, o, toLabel(previous), toLabel(next), toLabel(before), toLabel(after)};
             }),
             py::arg("label"), py::arg("cell"), py::arg("orientation") = vac::Orientation::None,
             py::arg("previous") = py::none(), py::arg("next") = py::none(), py::arg("before") = py::none(),
             py::arg("after") = py::none())
        .def_readwrite("label", &vac::AnimatedCycleNode::label)
        .def_readwrite("cell", &vac::AnimatedCycleNode::cell)
        .def_readwrite("orientation", &vac::AnimatedCycleNode::orientation)
        .def_property(
            "previous", [](const vac::AnimatedCycleNode& n) { return label(n.previous); },
            [](vac::AnimatedCycleNode& n, py::object o) { n.previous = toLabel(o); })
        .def_property(
            "next", [](const vac::AnimatedCycleNode& n) { return label(n.next); },
            [](vac::AnimatedCycleNode& n, py::object o) { n.next = toLabel(o); })
        .def_property(
            "before", [](const vac::AnimatedCycleNode& n) { return label(n.before); },
            [](vac::AnimatedCycleNode& n, py::object o) { n.before = toLabel(o); })
        .def_property(
            "after", [](const vac::AnimatedCycleNode& n) { return label(n.after); },
            [](vac::AnimatedCycleNode& n, py::object o) { n.after = toLabel(o); })
        .def(
            "__eq__", [](const vac::AnimatedCycleNode& a, const vac::AnimatedCycleNode& b) { return a == b; },
            py::is_operator())
        .def("__repr__", [](const vac::AnimatedCycleNode& n) {
            return "AnimatedCycleNode(label=" + std::to_string(n.label) + ", cell=" + std::to_string(n.cell) + ")";
        });

    py::class_<vac::AnimatedCycle>(m, "AnimatedCycle", "An animated cycle (spec 3.8); the first node is n0.")
        .def(py::init([](std::vector<vac::AnimatedCycleNode> nodes) { return vac::AnimatedCycle{std::move(nodes)}; }),
             py::arg("nodes") = std::vector<vac::AnimatedCycleNode>{})
        .def_readwrite("nodes", &vac::AnimatedCycle::nodes)
        .def("__len__", [](const vac::AnimatedCycle& c) { return c.nodes.size(); })
        .def(
            "__eq__", [](const vac::AnimatedCycle& a, const vac::AnimatedCycle& b) { return a == b; },
            py::is_operator())
        .def("__repr__", [](const vac::AnimatedCycle& c) {
            return "<AnimatedCycle of " + std::to_string(c.nodes.size()) + " nodes>";
        });

    py::class_<vac::Playback>(m, "Playback", "Playback settings (spec 2.3).")
        .def(py::init([](double start, double end, double fps, vac::PlayMode mode, bool subframes) {
                 vac::Playback p;
                 p.start = start, p.end = end, p.fps = fps, p.mode = mode, p.subframes = subframes;
                 return p;
             }),
             py::arg("start") = 0.0, py::arg("end") = 0.0, py::arg("fps") = 24.0,
             py::arg("mode") = vac::PlayMode::Normal, py::arg("subframes") = false)
        .def_readwrite("start", &vac::Playback::start)
        .def_readwrite("end", &vac::Playback::end)
        .def_readwrite("fps", &vac::Playback::fps)
        .def_readwrite("mode", &vac::Playback::mode)
        .def_readwrite("subframes", &vac::Playback::subframes)
        .def(
            "__eq__", [](const vac::Playback& a, const vac::Playback& b) { return a == b; }, py::is_operator())
        .def("__repr__", [](const vac::Playback& p) {
            return "Playback(start=" + num(p.start) + ", end=" + num(p.end) + ", fps=" + num(p.fps) + ")";
        });

    py::class_<vac::Canvas>(m, "Canvas", "The document rectangle in scene coordinates, y down (spec 2.4).")
        .def(py::init([](double x, double y, double w, double h) {
                 vac::Canvas c;
                 c.x = x, c.y = y, c.width = w, c.height = h;
                 return c;
             }),
             py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("width") = 0.0, py::arg("height") = 0.0)
        .def_readwrite("x", &vac::Canvas::x)
        .def_readwrite("y", &vac::Canvas::y)
        .def_readwrite("width", &vac::Canvas::width)
        .def_readwrite("height", &vac::Canvas::height)
        .def(
            "__eq__", [](const vac::Canvas& a, const vac::Canvas& b) { return a == b; }, py::is_operator())
        .def("__repr__", [](const vac::Canvas& c) {
            return "Canvas(x=" + num(c.x) + ", y=" + num(c.y) + ", width=" + num(c.width) +
                   ", height=" + num(c.height) + ")";
        });

    py::class_<vac::Diagnostic>(m, "Diagnostic",
                                "One issue found while reading or validating (spec 9): a stable code, "
                                "a severity, where it is and which cells and time it concerns.")
        .def_property_readonly(
            "code", [](const vac::Diagnostic& d) { return vac::codeInfo(d.code).name; },
            "stable name, e.g. 'DUPLICATE_ID'")
        .def_readonly("severity", &vac::Diagnostic::severity)
        .def_property_readonly(
            "clause", [](const vac::Diagnostic& d) { return vac::codeInfo(d.code).clause; },
            "the spec clause the code enforces")
        .def_readonly("message", &vac::Diagnostic::message)
        .def_property_readonly(
            "line",
            [](const vac::Diagnostic& d) -> py::object {
                return d.location.line ? py::int_(d.location.line) : py::object(py::none());
            },
            "1-based line (XML input), or None")
        .def_property_readonly(
            "column",
            [](const vac::Diagnostic& d) -> py::object {
                return d.location.column ? py::int_(d.location.column) : py::object(py::none());
            },
            "1-based column in bytes (XML input), or None")
        .def_property_readonly(
            "offset",
            [](const vac::Diagnostic& d) -> py::object {
                return d.location.offset != vac::kNoOffset ? py::int_(d.location.offset) : py::object(py::none());
            },
            "byte offset in the input, or None")
        .def_property_readonly(
            "path", [](const vac::Diagnostic& d) { return d.location.path; },
            "element or field path (spec 9.2.1), '' when unknown")
        .def_property_readonly(
            "layer",
            [](const vac::Diagnostic& d) -> py::object {
                return d.layer >= 0 ? py::int_(d.layer) : py::object(py::none());
            },
            "layer index, or None")
        .def_readonly("cells", &vac::Diagnostic::cells, "ids of the cells concerned, the blamed one first")
        .def_readonly("time", &vac::Diagnostic::time, "the time concerned, or None")
        .def_readonly("count", &vac::Diagnostic::count, "occurrences folded into this one")
        .def("__str__",
             [](const vac::Diagnostic& d) {
                 std::string s;
                 if (d.location.line)
                     s += std::to_string(d.location.line) + ":" + std::to_string(d.location.column) + ": ";
                 return s + vac::severityName(d.severity) + " " + vac::codeInfo(d.code).name + ": " + d.message;
             })
        .def("__repr__", [](const vac::Diagnostic& d) {
            std::string s =
                "<Diagnostic " + std::string(vac::severityName(d.severity)) + " " + vac::codeInfo(d.code).name;
            if (d.location.line)
                s += " at " + std::to_string(d.location.line) + ":" + std::to_string(d.location.column);
            if (!d.cells.empty()) s += " cells=" + idList(d.cells);
            if (d.time) s += " t=" + num(*d.time);
            return s + ">";
        });

    py::class_<vac::CodeInfo>(m, "CodeInfo", "One entry of the code catalogue (include/vac/codes.def).")
        .def_property_readonly("name", [](const vac::CodeInfo& c) { return c.name; })
        .def_readonly("severity", &vac::CodeInfo::severity, "default severity")
        .def_property_readonly("clause", [](const vac::CodeInfo& c) { return c.clause; })
        .def_property_readonly("summary", [](const vac::CodeInfo& c) { return c.summary; })
        .def("__repr__", [](const vac::CodeInfo& c) { return "<CodeInfo " + std::string(c.name) + ">"; });

    m.def(
        "codes", [] { return vac::allCodes(); }, "The catalogue of diagnostic codes.");
}

}  // namespace vacpy
