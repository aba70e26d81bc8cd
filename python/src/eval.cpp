// SPDX-License-Identifier: MIT
// Slices (spec 6.12) and the drawables of a frame (6.19), with their SVG, JSON and text forms.
#include <pybind11/stl.h>

#include "state.hpp"
#include "vac/svg.hpp"

namespace vacpy {

namespace {

// A slice: a document with its time and what it left out.
struct SliceState : DocState {};

struct FrameHolder {
    vac::Frame frame;
};
using FramePtr = std::shared_ptr<FrameHolder>;

struct DrawableHandle {
    FramePtr frame;
    std::size_t index = 0;
    const vac::Drawable& get() const { return frame->frame.drawables.at(index); }
};

py::list ringViews(const std::vector<std::vector<vac::Vec2>>& rings, py::handle base) {
    py::list out;
    for (const auto& r : rings) out.append(rowsView(r, base));
    return out;
}

std::string refusal(const vac::WriteResult& w) { return w.message(); }

vac::RenderOptions renderOptions(double ds, int capSegments, bool visibleOnly) {
    if (!(ds > 0)) throw py::value_error("ds must be positive");
    if (capSegments < 0 || capSegments > 256) throw py::value_error("cap_segments must be in 0..256");
    vac::RenderOptions o;
    o.ds = ds;
    o.capSegments = capSegments;
    o.visibleLayersOnly = visibleOnly;
    return o;
}

py::object makeSlice(const StatePtr& s, double t) {
    auto out = std::make_shared<SliceState>();
    {
        ReadAccess ra(*s);
        vac::SliceResult r = s->evaluator().slice(t);
        out->doc = std::move(r.document);
        out->skipped = std::move(r.skipped);
        out->sources = std::move(r.sources);
    }
    out->sliceTime = t;
    return py::cast(std::shared_ptr<SliceState>(std::move(out)));
}

// Bytes that a slice refused to give raise ValueError with the refusal (spec 7.11).
template <class F>
std::string sliceOutput(const SliceState& s, F&& f) {
    std::string out;
    vac::WriteResult w;
    {
        ReadAccess ra(s);
        w = f(out);
    }
    if (!w.ok()) throw py::value_error(refusal(w));
    return out;
}

}  // namespace

void bindEval(py::module_& m) {
    py::class_<vac::SliceSkip>(m, "SliceSkip", "A cell a slice left out because it cannot be evaluated.")
        .def_readonly("layer", &vac::SliceSkip::layer)
        .def_readonly("cell", &vac::SliceSkip::cell)
        .def_property_readonly("error",
                               [](const vac::SliceSkip& s) { return std::string(vac::evalErrorName(s.error)); })
        .def("__repr__", [](const vac::SliceSkip& s) {
            return "<SliceSkip layer=" + std::to_string(s.layer) + " cell=" + std::to_string(s.cell) + " " +
                   vac::evalErrorName(s.error) + ">";
        });

    auto docCls = py::reinterpret_borrow<py::class_<DocState, StatePtr>>(m.attr("Document"));
    docCls.def("slice", &makeSlice, py::arg("t"),
               "The time slice at t (spec 6.12): a Slice, the key cells that exist at t with the slices "
               "of the inbetween cells alive at t. Releases the GIL; the evaluators are built once per "
               "document and kept.");

    py::class_<SliceState, DocState, std::shared_ptr<SliceState>>(m, "Slice",
                                                                  "A time slice: a Document of key cells at one time.")
        .def_property_readonly("time", [](const SliceState& s) { return *s.sliceTime; })
        .def_property_readonly(
            "skipped", [](const SliceState& s) { return s.skipped; },
            "Cells left out because they cannot be evaluated (invalid input only).")
        .def_property_readonly("complete", [](const SliceState& s) { return s.skipped.empty(); })
        .def(
            "source",
            [](const SliceState& s, std::size_t layer, std::size_t position) {
                if (layer >= s.sources.size() || position >= s.sources[layer].size())
                    throw py::index_error("no such slice cell");
                return s.sources[layer][position];
            },
            py::arg("layer"), py::arg("position"),
            "The (kind, index) handle in the source layer of the slice cell at `position` in depth order.")
        .def(
            "text",
            [](const SliceState& s) {
                return sliceOutput(s, [&](std::string& out) { return vac::sliceText(s.doc, *s.sliceTime, out); });
            },
            "The canonical text of the slice (spec 6.16), as the golden slices hold it.")
        .def(
            "json",
            [](const SliceState& s) {
                return sliceOutput(s, [&](std::string& out) { return vac::sliceJson(s.doc, *s.sliceTime, out); });
            },
            "The slice as JSON (spec/slice.schema.json), as vac-slice -o OUT.json writes it.")
        .def(
            "svg",
            [](const SliceState& s, bool background, int decimals) {
                vac::SvgOptions o;
                o.background = background;
                o.decimals = decimals;
                return sliceOutput(s, [&](std::string& out) { return vac::renderSvg(s.doc, o, out); });
            },
            py::arg("background") = true, py::arg("decimals") = 3,
            "The slice as SVG (spec 6.15), as vac-slice -o OUT.svg writes it.")
        .def("__repr__", [](const SliceState& s) {
            return "<vac.Slice t=" + py::repr(py::float_(*s.sliceTime)).cast<std::string>() + " " +
                   std::to_string(s.doc.cellCount()) + " cells" + (s.skipped.empty() ? "" : ", incomplete") + ">";
        });

    py::class_<vac::CellRef>(m, "CellRef", "A handle to a cell: its storage kind and index in that kind's array.")
        .def_property_readonly("kind",
                               [](const vac::CellRef& r) {
                                   return std::string(vac::temporalTypeName(vac::temporalType(r.kind))) + "-" +
                                          vac::spatialTypeName(vac::spatialType(r.kind));
                               })
        .def_readonly("index", &vac::CellRef::index)
        .def("__repr__", [](const vac::CellRef& r) {
            return "<CellRef " + std::string(vac::temporalTypeName(vac::temporalType(r.kind))) + "-" +
                   vac::spatialTypeName(vac::spatialType(r.kind)) + " " + std::to_string(r.index) + ">";
        });

    py::class_<FrameHolder, FramePtr>(m, "Frame",
                                      "Everything drawn at one time (spec 6.19): drawables back to front, "
                                      "layers bottom to top (a sequence of Drawable).")
        .def_property_readonly("time", [](const FrameHolder& f) { return f.frame.time; })
        .def_property_readonly("skipped", [](const FrameHolder& f) { return f.frame.skipped; })
        .def_property_readonly("complete", [](const FrameHolder& f) { return f.frame.ok(); })
        .def("__len__", [](const FrameHolder& f) { return f.frame.drawables.size(); })
        .def("__getitem__",
             [](const FramePtr& f, py::ssize_t i) {
                 py::ssize_t n = static_cast<py::ssize_t>(f->frame.drawables.size());
                 if (i < 0) i += n;
                 if (i < 0 || i >= n) throw py::index_error("drawable index out of range");
                 return DrawableHandle{f, static_cast<std::size_t>(i)};
             })
        .def("__iter__",
             [](const FramePtr& f) {
                 py::list l;
                 for (std::size_t i = 0; i < f->frame.drawables.size(); ++i) l.append(DrawableHandle{f, i});
                 return py::iter(l);
             })
        .def("__repr__", [](const FrameHolder& f) {
            return "<vac.Frame t=" + py::repr(py::float_(f.frame.time)).cast<std::string>() + " " +
                   std::to_string(f.frame.drawables.size()) + " drawables>";
        });

    py::class_<DrawableHandle>(m, "Drawable",
                               "One visible cell at t: a stroke (centre line and outline) or a face (rings). "
                               "Arrays are read-only views of the frame's memory.")
        .def_property_readonly("kind",
                               [](const DrawableHandle& d) {
                                   return std::string(d.get().kind == vac::DrawableKind::Stroke ? "stroke" : "face");
                               })
        .def_property_readonly("layer", [](const DrawableHandle& d) { return d.get().layer; })
        .def_property_readonly(
            "cell", [](const DrawableHandle& d) { return d.get().cell; }, "id of the source cell")
        .def_property_readonly("type",
                               [](const DrawableHandle& d) { return std::string(vac::cellTypeName(d.get().type)); })
        .def_property_readonly("color", [](const DrawableHandle& d) { return d.get().color; })
        .def_property_readonly("closed", [](const DrawableHandle& d) { return d.get().stroke.closed; })
        .def_property_readonly(
            "centre_line",
            [](const DrawableHandle& d) { return rowsView(d.get().stroke.centreLine, py::cast(d.frame)); },
            "Strokes: (N, 3) x, y, width at t (a closed edge repeats its first sample).")
        .def_property_readonly(
            "outline", [](const DrawableHandle& d) { return ringViews(d.get().stroke.outline, py::cast(d.frame)); },
            "Strokes: the outline rings as (N, 2) arrays, to fill with the nonzero rule.")
        .def_property_readonly(
            "caps",
            [](const DrawableHandle& d) {
                py::list l;
                for (const vac::Disc& c : d.get().stroke.caps)
                    l.append(py::make_tuple(c.centre.x, c.centre.y, c.radius));
                return l;
            },
            "Strokes: round caps as (x, y, radius).")
        .def_property_readonly(
            "rings", [](const DrawableHandle& d) { return ringViews(d.get().face.rings, py::cast(d.frame)); },
            "Faces: the rings as (N, 2) arrays.")
        .def_property_readonly("winding", [](const DrawableHandle& d) { return d.get().face.winding; })
        .def("__repr__", [](const DrawableHandle& d) {
            const vac::Drawable& x = d.get();
            return "<vac.Drawable " + std::string(x.kind == vac::DrawableKind::Stroke ? "stroke" : "face") +
                   " cell=" + std::to_string(x.cell) + " layer=" + std::to_string(x.layer) + ">";
        });

    docCls.def(
        "frame",
        [](const StatePtr& s, double t, double ds, int capSegments, bool visibleOnly) {
            vac::RenderOptions o = renderOptions(ds, capSegments, visibleOnly);
            auto f = std::make_shared<FrameHolder>();
            {
                ReadAccess ra(*s);
                s->frames(o).frameAt(t, f->frame);
            }
            return f;
        },
        py::arg("t"), py::kw_only(), py::arg("ds") = 2.0, py::arg("cap_segments") = 8,
        py::arg("visible_layers_only") = true,
        "The drawables at t (include/vac/render.hpp). Releases the GIL; evaluators are kept between calls.");
    docCls.def(
        "playback_times",
        [](const StatePtr& s) {
            ReadAccess ra(*s);
            return s->frames(vac::RenderOptions{}).playbackTimes();
        },
        "The times of the playback's frames (start, start + 1, ... end), or every whole time of the key times.");
    docCls.def(
        "svg",
        [](const StatePtr& s, double t) {
            std::string out;
            vac::WriteResult w;
            {
                ReadAccess ra(*s);
                vac::SliceResult r = s->evaluator().slice(t);
                w = vac::renderSvg(r.document, vac::SvgOptions{}, out);
            }
            if (!w.ok()) throw py::value_error(refusal(w));
            return out;
        },
        py::arg("t"), "The SVG of the slice at t (as vac-slice --time t -o OUT.svg).");
}

}  // namespace vacpy
