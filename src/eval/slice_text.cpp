// SPDX-License-Identifier: MIT
// Canonical text and JSON forms of a slice (spec 6.16) and the tolerant comparison of two
// canonical texts.
#include <cmath>
#include <sstream>

#include "util/number.hpp"
#include "util/write_check.hpp"
#include "vac/slice.hpp"

namespace vac {

namespace {

using detail::appendNumber;
using detail::appendUnsigned;

const char* windingName(WindingRule w) {
    switch (w) {
        case WindingRule::EvenOdd: return "evenodd";
        case WindingRule::NonZero: return "nonzero";
        case WindingRule::Positive: return "positive";
        case WindingRule::Negative: return "negative";
    }
    return "evenodd";
}

void num(std::string& s, double v) {
    s += ' ';
    appendNumber(s, v);
}
void id(std::string& s, Id v) {
    s += ' ';
    appendUnsigned(s, v);
}
void color(std::string& s, const Color& c) {
    s += " color";
    num(s, c.r);
    num(s, c.g);
    num(s, c.b);
    num(s, c.a);
}

void cycleText(std::string& s, const Cycle& c) {
    s += "  cycle";
    if (c.isVertex()) {
        s += " vertex";
        id(s, c.vertex);
    } else {
        for (const Halfedge& h : c.halfedges) {
            id(s, h.edge);
            s += h.forward ? '+' : '-';
        }
        s += " s0";
        num(s, c.s0);
    }
    s += '\n';
}

}  // namespace

namespace {

// The slice formats hold key cells with finite numbers, in an order that lists each once.
bool sliceWritable(const Document& slice, double t, WriteResult& result) {
    detail::WriteRules rules;
    rules.keyCellsOnly = true;
    rules.strings = false;         // no string is written
    rules.documentValues = false;  // nor anything but the cells
    rules.readerRanges = false;    // numbers are written as they are
    detail::checkWritable(slice, rules, result);
    if (!std::isfinite(t)) result.fail(Code::UnwritableValue, "the slice time is not finite");
    return result.ok();
}

void textOf(const Document& slice, double t, std::string& s) {
    s += "vac-slice-text 1\ntime";
    num(s, t);
    s += '\n';
    for (std::size_t li = 0; li < slice.layers.size(); ++li) {
        const Layer& l = slice.layers[li];
        s += "layer";
        id(s, static_cast<Id>(li));
        s += '\n';
        for (CellRef r : l.order) {
            if (!l.contains(r)) continue;
            switch (r.kind) {
                case CellKind::KeyVertex: {
                    const KeyVertex& v = l.keyVertices[r.index];
                    s += "key-vertex";
                    id(s, v.id);
                    num(s, v.position.x);
                    num(s, v.position.y);
                    s += '\n';
                    break;
                }
                case CellKind::KeyEdge: {
                    const KeyEdge& e = l.keyEdges[r.index];
                    s += e.closed ? "key-closed-edge" : "key-open-edge";
                    id(s, e.id);
                    if (!e.closed) {
                        s += " start";
                        id(s, e.start);
                        s += " end";
                        id(s, e.end);
                    }
                    color(s, e.color);
                    s += " samples";
                    id(s, static_cast<Id>(e.curve.size()));
                    s += '\n';
                    for (const Sample& p : e.curve) {
                        s += " ";
                        num(s, p.x);
                        num(s, p.y);
                        num(s, p.width);
                        s += '\n';
                    }
                    break;
                }
                case CellKind::KeyFace: {
                    const KeyFace& f = l.keyFaces[r.index];
                    s += "key-face";
                    id(s, f.id);
                    s += " winding ";
                    s += windingName(f.winding);
                    color(s, f.color);
                    s += " cycles";
                    id(s, static_cast<Id>(f.cycles.size()));
                    s += '\n';
                    for (const Cycle& c : f.cycles) cycleText(s, c);
                    break;
                }
                default: break;  // refused by sliceWritable()
            }
        }
    }
}

void jsonOf(const Document& slice, double t, std::string& s);

}  // namespace

WriteResult sliceText(const Document& slice, double t, std::string& out) {
    WriteResult result;
    if (!sliceWritable(slice, t, result)) return result;
    detail::AppendGuard guard(out);
    textOf(slice, t, out);
    guard.done();
    return result;
}

WriteResult sliceJson(const Document& slice, double t, std::string& out) {
    WriteResult result;
    if (!sliceWritable(slice, t, result)) return result;
    detail::AppendGuard guard(out);
    jsonOf(slice, t, out);
    guard.done();
    return result;
}

namespace {

bool numberToken(const std::string& w, double& v) {
    const char* p = w.data();
    const char* end = p + w.size();
    return !w.empty() && detail::scanNumber(p, end, v) == detail::NumberStatus::Ok && p == end;
}

}  // namespace

bool sameSliceText(const std::string& expected, const std::string& actual, std::string& why, double absTol,
                   double relTol) {
    std::istringstream a(expected), b(actual);
    std::string la, lb;
    for (std::size_t line = 1;; ++line) {
        bool ga = static_cast<bool>(std::getline(a, la));
        bool gb = static_cast<bool>(std::getline(b, lb));
        if (!ga && !gb) return true;
        if (ga != gb) {
            why = "line " + std::to_string(line) + ": one text ends before the other";
            return false;
        }
        std::istringstream wa(la), wb(lb);
        std::string x, y;
        for (;;) {
            bool gx = static_cast<bool>(wa >> x);
            bool gy = static_cast<bool>(wb >> y);
            if (!gx && !gy) break;
            double u = 0, v = 0;
            bool same = gx && gy &&
                        (x == y || (numberToken(x, u) && numberToken(y, v) &&
                                    std::fabs(u - v) <= absTol + relTol * std::max(std::fabs(u), std::fabs(v))));
            if (!same) {
                why = "line " + std::to_string(line) + ": expected '" + la + "', got '" + lb + "'";
                return false;
            }
        }
    }
}

namespace {

void jsonOf(const Document& slice, double t, std::string& s) {
    s += "{\"time\":";
    appendNumber(s, t);
    s += ",\"layers\":[";
    auto pt = [&](double x, double y) {
        s += '[';
        appendNumber(s, x);
        s += ',';
        appendNumber(s, y);
        s += ']';
    };
    for (std::size_t li = 0; li < slice.layers.size(); ++li) {
        const Layer& l = slice.layers[li];
        if (li) s += ',';
        s += "{\"cells\":[";
        bool first = true;
        for (CellRef r : l.order) {
            if (!l.contains(r)) continue;
            if (!first) s += ',';
            first = false;
            s += "{\"id\":";
            appendUnsigned(s, l.idOf(r));
            s += ",\"type\":\"";
            s += cellTypeName(l.typeOf(r));
            s += '"';
            if (r.kind == CellKind::KeyVertex) {
                s += ",\"position\":";
                pt(l.keyVertices[r.index].position.x, l.keyVertices[r.index].position.y);
            } else if (r.kind == CellKind::KeyEdge) {
                const KeyEdge& e = l.keyEdges[r.index];
                if (!e.closed) {
                    s += ",\"start\":";
                    appendUnsigned(s, e.start);
                    s += ",\"end\":";
                    appendUnsigned(s, e.end);
                }
                s += ",\"samples\":[";
                for (std::size_t k = 0; k < e.curve.size(); ++k) {
                    if (k) s += ',';
                    s += '[';
                    appendNumber(s, e.curve[k].x);
                    s += ',';
                    appendNumber(s, e.curve[k].y);
                    s += ',';
                    appendNumber(s, e.curve[k].width);
                    s += ']';
                }
                s += ']';
            } else if (r.kind == CellKind::KeyFace) {
                const KeyFace& f = l.keyFaces[r.index];
                s += ",\"winding\":\"";
                s += windingName(f.winding);
                s += "\",\"cycles\":[";
                for (std::size_t c = 0; c < f.cycles.size(); ++c) {
                    if (c) s += ',';
                    const Cycle& cy = f.cycles[c];
                    if (cy.isVertex()) {
                        s += "{\"vertex\":";
                        appendUnsigned(s, cy.vertex);
                        s += '}';
                        continue;
                    }
                    s += "{\"halfedges\":[";
                    for (std::size_t h = 0; h < cy.halfedges.size(); ++h) {
                        if (h) s += ',';
                        s += '"';
                        appendUnsigned(s, cy.halfedges[h].edge);
                        s += cy.halfedges[h].forward ? '+' : '-';
                        s += '"';
                    }
                    s += "]}";
                }
                s += ']';
            }
            s += '}';
        }
        s += "]}";
    }
    s += "]}\n";
}

}  // namespace

}  // namespace vac
