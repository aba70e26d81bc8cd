// SPDX-License-Identifier: MIT
// The checks every writer runs before writing (spec 7.11). Internal code of several libraries
// (the XML, binary and slice writers), so it lives in vac_util: a shared build hides it.
#include <cmath>
#include <cstring>
#include <utility>

#include "util/kept_content.hpp"
#include "util/number.hpp"
#include "util/utf8.hpp"
#include "util/write_check.hpp"
#include "vac/query.hpp"

namespace vac {

namespace detail {

std::string writeSubject(const Layer& layer, int layerIndex, CellRef cell) {
    return "layer " + std::to_string(layerIndex) + " " + cellTypeName(layer.typeOf(cell)) + " " +
           std::to_string(layer.idOf(cell));
}

namespace {

// True when no value of the curve is infinite or NaN (exponent bits all ones): one pass of
// integer operations over its doubles, which the compiler vectorises; a failure is then
// looked for sample by sample.
bool allFinite(const std::vector<Sample>& c) {
    static_assert(sizeof(Sample) == 3 * sizeof(double), "a curve is an array of doubles");
    if (c.empty()) return true;
    const double* v = &c[0].x;
    std::uint64_t bad = 0;
    for (std::size_t i = 0; i < 3 * c.size(); ++i) {
        std::uint64_t bits;
        std::memcpy(&bits, v + i, sizeof bits);
        bad |= (((bits >> 52) & 0x7ff) + 1) >> 11;  // 1 exactly when the exponent is 0x7ff
    }
    return bad == 0;
}

std::string shown(double v) {
    std::string s;
    appendNumber(s, v);  // nan, inf, -inf
    return s;
}

// One pass over one layer's or the document's values; `where` prefixes every message.
class Checker {
public:
    Checker(const WriteRules& rules, WriteResult& out) : rules_(rules), out_(out) {}

    void document(const Document& doc) {
        layer_ = -1;
        cell_.clear();
        at("document");
        if (!rules_.documentValues) {
            for (std::size_t i = 0; i < doc.layers.size(); ++i) layer(doc.layers[i], static_cast<int>(i));
            return;
        }
        if (doc.versionMajor > kMaxVersionPart || doc.versionMinor > kMaxVersionPart)
            fail(Code::UnwritableValue, "the format version " + std::to_string(doc.versionMajor) + "." +
                                            std::to_string(doc.versionMinor) + " has a part beyond " +
                                            std::to_string(kMaxVersionPart) + " (7.3)");
        for (const MetaEntry& m : doc.meta) {
            str(m.key, "meta key");
            str(m.value, "meta value");
        }
        if (doc.playback) {
            at("playback");
            num(doc.playback->start, "start");
            num(doc.playback->end, "end");
            num(doc.playback->fps, "fps");
            range(doc.playback->fps, doc.playback->fps > 0, "fps");
            extras(doc.playback->extras, kPlaybackAttributes);
        }
        if (doc.canvas) {
            at("canvas");
            num(doc.canvas->x, "x");
            num(doc.canvas->y, "y");
            num(doc.canvas->width, "width");
            num(doc.canvas->height, "height");
            range(doc.canvas->width, doc.canvas->width >= 0, "width");
            range(doc.canvas->height, doc.canvas->height >= 0, "height");
            extras(doc.canvas->extras, kCanvasAttributes);
        }
        at("document");
        extras(doc.extras, kDocumentAttributes);
        for (std::size_t i = 0; i < doc.layers.size(); ++i) layer(doc.layers[i], static_cast<int>(i));
    }

private:
    const WriteRules& rules_;
    WriteResult& out_;
    int layer_ = -1;
    std::vector<Id> cell_;
    std::string where_;
    const Layer* cellLayer_ = nullptr;  // with cellRef_: the cell entered last, if any
    CellRef cellRef_{};
    CellType type_ = CellType::KeyVertex;  // of the cell entered last

    void at(std::string where) {
        where_ = std::move(where);
        cellLayer_ = nullptr;
    }
    void fail(Code code, const std::string& what) {
        const std::string where = cellLayer_ ? writeSubject(*cellLayer_, layer_, cellRef_) : where_;
        out_.fail(code, where + ": " + what, layer_, cell_);
    }
    void num(double v, const char* what) {
        if (!std::isfinite(v))
            fail(Code::UnwritableValue, std::string(what) + " is " + shown(v) + ", not a finite number");
    }
    void vec(Vec2 v, const char* what) {
        if (!std::isfinite(v.x) || !std::isfinite(v.y))
            fail(Code::UnwritableValue,
                 std::string(what) + " is (" + shown(v.x) + ", " + shown(v.y) + "), not finite numbers");
    }
    void color(const Color& c) {
        auto text = [&] {
            return "color rgba(" + shown(c.r) + "," + shown(c.g) + "," + shown(c.b) + "," + shown(c.a) + ")";
        };
        if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a))
            fail(Code::UnwritableValue, text() + " holds a number that is not finite");
        else if (rules_.readerRanges &&
                 !(c.r >= 0 && c.r <= 255 && c.g >= 0 && c.g <= 255 && c.b >= 0 && c.b <= 255 && c.a >= 0 && c.a <= 1))
            fail(Code::UnwritableValue, text() + " is outside r, g, b in [0, 255] and a in [0, 1] (3.9)");
    }
    void range(double v, bool ok, const char* what) {
        if (std::isfinite(v) && rules_.readerRanges && !ok)
            fail(Code::UnwritableValue, std::string(what) + " " + shown(v) + " is outside its range");
    }
    void id(Id v, const char* what) {
        if (v > kMaxId)
            fail(Code::UnwritableValue, std::string(what) + " " + std::to_string(v) + " is larger than 2147483647");
    }
    void label(NodeLabel v, const char* what, bool nullable) {
        if (v > kMaxId && !(nullable && v == kNullLabel))
            fail(Code::UnwritableValue, std::string(what) + " " + std::to_string(v) + " is larger than 2147483647");
    }
    void str(const std::string& s, const char* what) {
        if (rules_.strings && !isValidXmlString(s.data(), s.size()))
            fail(Code::UnwritableValue, std::string(what) + " is not UTF-8 that XML can carry");
    }
    void extras(const Extras& e, const KnownNames& known) {
        for (std::size_t k = 0; k < e.attributes.size(); ++k) {
            const ExtraAttribute& a = e.attributes[k];
            str(a.name, "a kept attribute's name");
            str(a.value, "a kept attribute's value");
            std::string why = keptAttributeProblem(a.name, known, e.attributes, k);
            if (!why.empty()) fail(Code::UnwritableValue, "kept attribute '" + reportText(a.name) + "' " + why);
        }
        for (const std::string& x : e.elements) {
            str(x, "a kept element");
            std::string why = keptElementProblem(x);
            if (!why.empty()) fail(Code::UnwritableValue, "a kept element " + why);
        }
    }
    void extras(const Extras& e) { extras(e, KnownNames(type_)); }
    void halfedges(const std::vector<Halfedge>& hs, Id vertex) {
        if (hs.empty()) id(vertex, "vertex");
        for (const Halfedge& h : hs) id(h.edge, "halfedge edge");
    }
    void cycle(const Cycle& c) {
        halfedges(c.halfedges, c.vertex);
        if (!c.isVertex()) num(c.s0, "s0");
    }
    void curve(const std::vector<Sample>& c) {
        if (allFinite(c)) return;
        for (std::size_t k = 0; k < c.size(); ++k)
            if (!std::isfinite(c[k].x) || !std::isfinite(c[k].y) || !std::isfinite(c[k].width)) {
                fail(Code::UnwritableValue, "curve sample " + std::to_string(k) + " is (" + shown(c[k].x) + ", " +
                                                shown(c[k].y) + ", " + shown(c[k].width) + "), not finite numbers");
                return;  // one report per curve
            }
    }

    void layer(const Layer& l, int index) {
        layer_ = index;
        cell_.clear();
        at("layer " + std::to_string(index));
        str(l.name, "name");
        if (l.background && rules_.documentValues) {
            const Background& b = *l.background;
            color(b.color);
            str(b.image, "background image");
            vec(b.position, "background position");
            vec(b.size, "background size");
            num(b.opacity, "background opacity");
            range(b.opacity, b.opacity >= 0 && b.opacity <= 1, "background opacity");
            extras(b.extras, kBackgroundAttributes);
        }
        if (rules_.documentValues) extras(l.extras, kLayerAttributes);
        order(l);
        for (CellKind k : kCellKinds)
            visitCells(l, k, [&](const auto& cells) {
                for (std::uint32_t i = 0; i < cells.size(); ++i) {
                    enter(l, CellRef{k, i});
                    fields(cells[i]);
                    color(cells[i].color);
                    extras(cells[i].extras);
                }
            });
    }

    // The values of each cell type beyond its colour and kept content.
    void fields(const KeyVertex& c) {
        num(c.time, "time");
        vec(c.position, "position");
    }
    void fields(const KeyEdge& c) {
        num(c.time, "time");
        if (!c.closed) {
            id(c.start, "start");
            id(c.end, "end");
        }
        if (rules_.curves) curve(c.curve);
    }
    void fields(const KeyFace& c) {
        num(c.time, "time");
        for (const Cycle& cy : c.cycles) cycle(cy);
    }
    void fields(const InbetweenVertex& c) {
        id(c.before, "before");
        id(c.after, "after");
    }
    void fields(const InbetweenEdge& c) {
        if (c.closed) {
            cycle(c.beforeCycle);
            cycle(c.afterCycle);
        } else {
            halfedges(c.beforePath.halfedges, c.beforePath.vertex);
            halfedges(c.afterPath.halfedges, c.afterPath.vertex);
            for (Id v : c.start.vertices) id(v, "start vertex");
            for (Id v : c.end.vertices) id(v, "end vertex");
        }
    }
    void fields(const InbetweenFace& c) {
        for (Id f : c.beforeFaces) id(f, "before face");
        for (Id f : c.afterFaces) id(f, "after face");
        for (const AnimatedCycle& ac : c.cycles)
            for (const AnimatedCycleNode& n : ac.nodes) {
                label(n.label, "node label", false);
                id(n.cell, "node cell");
                label(n.previous, "node previous link", true);
                label(n.next, "node next link", true);
                label(n.before, "node before link", true);
                label(n.after, "node after link", true);
            }
    }

    void enter(const Layer& l, CellRef r) {
        cell_.assign(1, l.idOf(r));
        type_ = l.typeOf(r);
        cellLayer_ = &l;  // the subject is spelled out only for a failure
        cellRef_ = r;
        id(l.idOf(r), "id");
        if (rules_.keyCellsOnly && !isKey(r.kind)) fail(Code::UnwritableCell, "a slice format holds key cells only");
    }

    static std::size_t cells(const Layer& l) {
        return l.keyVertices.size() + l.keyEdges.size() + l.keyFaces.size() + l.inbetweenVertices.size() +
               l.inbetweenEdges.size() + l.inbetweenFaces.size();
    }
    void order(const Layer& l) {
        if (!rules_.orderIsPermutation) return;  // the binary payload holds any order (10.4.3)
        for (std::size_t k = 0; k < l.order.size(); ++k)
            if (!l.contains(l.order[k])) {
                fail(Code::UnwritableDepthOrder, "depth-order entry " + std::to_string(k) + " names no cell");
                return;
            }
        if (depthOrderProblem(l) != DepthOrderProblem::None)
            fail(Code::UnwritableDepthOrder, "the depth order does not list every cell exactly once (" +
                                                 std::to_string(l.order.size()) + " entries for " +
                                                 std::to_string(cells(l)) + " cells)");
    }
};

}  // namespace

bool checkWritable(const Document& doc, const WriteRules& rules, WriteResult& out) {
    Checker(rules, out).document(doc);
    return out.ok();
}

}  // namespace detail

}  // namespace vac
