// SPDX-License-Identifier: MIT
// Documents built through the public API (vac::LayerBuilder) with extreme numbers: NaN,
// infinities, the largest and smallest doubles, subnormals, -0, huge and tiny time spans.
// Every cell type is present, in a topology that is valid when the numbers are ordinary, so
// that both refusals and the evaluation of valid documents are exercised. Shared by
// tests/extreme_values_test.cpp (a fixed seed) and fuzz/fuzz_extreme.cpp (bytes).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <string>
#include <vector>

#include "vac/binary.hpp"
#include "vac/builder.hpp"
#include "vac/slice.hpp"
#include "vac/svg.hpp"
#include "vac/validate.hpp"
#include "vac/xml.hpp"

namespace vac::fuzz {

struct ExtremeModel {
    Document doc;
    bool nonFinite = false;   ///< some number of the document is NaN or infinite
    bool outOfRange = false;  ///< a colour, fps or canvas size outside what the readers hold (7.11)
    bool unwritable() const { return nonFinite || outOfRange; }
    double t0 = 0.0, t1 = 1.0;
};

/// `next()` returns the next 32 random bits (or fuzzer bytes).
template <class Next>
ExtremeModel makeExtremeModel(Next&& next) {
    ExtremeModel m;
    auto bits64 = [&] { return (std::uint64_t{next()} << 32) | next(); };
    auto pick = [&](double v) {
        if (!std::isfinite(v)) m.nonFinite = true;
        return v;
    };
    constexpr double kPool[] = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                1e308,
                                -1e308,
                                1e-308,
                                4.9e-324,
                                -4.9e-324,
                                std::numeric_limits<double>::max(),
                                -std::numeric_limits<double>::max(),
                                1e154,
                                -1e154,
                                1e300,
                                0.1,
                                255.0};
    auto value = [&]() -> double {
        std::uint32_t r = next() % 256;
        if (r == 0) return pick(std::numeric_limits<double>::quiet_NaN());
        if (r == 1) return pick(INFINITY);
        if (r == 2) return pick(-INFINITY);
        if (r == 3) {
            std::uint64_t b = bits64();
            double v;
            std::memcpy(&v, &b, sizeof v);
            return pick(v);
        }
        if (r < 100) return kPool[r % 16];
        return static_cast<double>(static_cast<int>(next() % 201) - 100) * 0.5;  // ordinary
    };
    // Times: ordinary most of the time, else extreme starts and spans (1e308 over 1e-300...).
    constexpr double kTimes[] = {0.0, 1.0, -1.0, 1e-300, 4.9e-324, 1e308, -1e308, 1e300, 0.25};
    constexpr double kSpans[] = {1.0, 10.0, 1e-300, 4.9e-324, 1e-15, 1e308, 1e300, 0.5};
    std::uint32_t tr = next() % 4;
    m.t0 = tr == 0 ? value() : kTimes[next() % 9];
    m.t1 = tr == 1 ? value() : m.t0 + kSpans[next() % 8];
    pick(m.t1);
    auto color = [&]() -> Color {
        if (next() % 16) return Color{};
        Color c{value(), value(), value(), value()};
        auto in = [](double v, double hi) { return !std::isfinite(v) || (v >= 0 && v <= hi); };
        if (!in(c.r, 255) || !in(c.g, 255) || !in(c.b, 255) || !in(c.a, 1)) m.outOfRange = true;
        return c;
    };
    auto pos = [&]() -> Vec2 {
        if (next() % 3 == 0) return Vec2{static_cast<double>(next() % 20), static_cast<double>(next() % 20)};
        return Vec2{value(), value()};
    };
    auto width = [&]() { return next() % 2 ? 2.0 : value(); };

    Document& doc = m.doc;
    if (next() % 2) {
        Playback p;
        p.start = value();
        p.end = value();
        p.fps = next() % 2 ? 24.0 : value();
        if (!(p.fps > 0) && std::isfinite(p.fps)) m.outOfRange = true;
        doc.playback = p;
    }
    if (next() % 2) {
        doc.canvas = Canvas{value(), value(), value(), value(), {}};
        if (doc.canvas->width < 0 || doc.canvas->height < 0) m.outOfRange = true;
    }
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers.back());
    // Two open edges a0-b0 (t0) and a1-b1 (t1), joined by inbetween vertices and an edge.
    Vec2 pa0 = pos(), pb0 = pos(), pa1 = pos(), pb1 = pos();
    Id a0 = b.keyVertex(m.t0, pa0, color()), b0 = b.keyVertex(m.t0, pb0, color());
    Id a1 = b.keyVertex(m.t1, pa1, color()), b1 = b.keyVertex(m.t1, pb1, color());
    auto curve = [&](Vec2 p, Vec2 q) {
        std::vector<Sample> c{{p.x, p.y, width()}, {value(), value(), width()}, {q.x, q.y, width()}};
        return c;
    };
    Id e0 = b.keyOpenEdge(m.t0, a0, b0, curve(pa0, pb0), color());
    Id e1 = b.keyOpenEdge(m.t1, a1, b1, curve(pa1, pb1), color());
    Id ia = b.inbetweenVertex(a0, a1, color()), ib = b.inbetweenVertex(b0, b1, color());
    b.inbetweenOpenEdge(halfedgePath({forward(e0)}), halfedgePath({forward(e1)}), AnimatedVertex{{ia}},
                        AnimatedVertex{{ib}}, color());
    // Two closed edges and their faces, joined by an inbetween closed edge and face.
    Vec2 c0 = pos(), c1 = pos();
    auto loop = [&](Vec2 c) {
        double r = next() % 2 ? 5.0 : value();
        std::vector<Sample> s{{pick(c.x + r), c.y, width()},
                              {c.x, pick(c.y + r), width()},
                              {pick(c.x - r), c.y, width()},
                              {pick(c.x + r), c.y, width()}};
        return s;
    };
    Id k0 = b.keyClosedEdge(m.t0, loop(c0), color()), k1 = b.keyClosedEdge(m.t1, loop(c1), color());
    double s0 = next() % 3 ? 0.0 : value();
    Id f0 = b.keyFace(m.t0, {halfedgeCycle({forward(k0)}, s0)}, color());
    Id f1 = b.keyFace(m.t1, {halfedgeCycle({forward(k1)})}, color());
    Id ie = b.inbetweenClosedEdge(halfedgeCycle({forward(k0)}), halfedgeCycle({forward(k1)}, s0), color());
    AnimatedCycleNode n;
    n.label = 1;
    n.cell = ie;
    n.orientation = Orientation::Forward;
    n.previous = 1;
    n.next = 1;
    b.inbetweenFace({f0}, {f1}, {AnimatedCycle{{n}}}, color());
    return m;
}

namespace detail {

// Reader codes that mean "these bytes are not what a writer may emit".
inline bool rejects(const Diagnostics& d) {
    for (Code c : {Code::XmlSyntax, Code::BadNumber, Code::NonFiniteNumber, Code::BadId, Code::BadValue,
                   Code::BadString, Code::MissingAttribute, Code::ElementOrder, Code::BadPayload, Code::BadField})
        if (d.has(c)) return true;
    return d.hasFatal();
}

inline bool refusedCleanly(const WriteResult& w, const std::string& out) {
    if (w.ok() || !out.empty() || w.diagnostics.empty()) return false;
    for (const Diagnostic& d : w.diagnostics)
        if (d.code != Code::UnwritableValue && d.code != Code::UnwritableDepthOrder && d.code != Code::UnwritableCell)
            return false;
    return true;
}

}  // namespace detail

/// The invariant of spec 7.11 and 6.12 on one model; returns what broke ("" when nothing).
/// Every writer either refuses (nothing written, UNWRITABLE_* codes) exactly when the model
/// holds a number that is not finite, or writes bytes its reader reads back equal, bit for
/// bit. Every slice, valid input or not, holds only finite numbers; the slice of a valid
/// document leaves nothing out.
inline std::string checkExtremeModel(const ExtremeModel& m) {
    const Document& doc = m.doc;
    std::string out;
    WriteResult w = writeXml(doc, out);
    if (m.unwritable() != !w.ok())
        return m.unwritable() ? "writeXml wrote a value its reader does not hold" : "writeXml refused: " + w.message();
    if (!w.ok() && !detail::refusedCleanly(w, out)) return "writeXml refused without a clear code: " + w.message();
    if (w.ok()) {
        Diagnostics d;
        ReadResult back = readXml(out, ReadOptions{}, d);
        if (!back.ok() || detail::rejects(d))
            return "the XML reader rejects what writeXml wrote: " +
                   (d.items().empty() ? std::string() : d.items()[0].message);
        if (!(back.document == doc)) return "XML read-back differs from the model";
    }
    for (bool compress : {false, true}) {
        WriteOptions bo;
        bo.compress = compress;
        std::string bin;
        WriteResult wb = writeBinary(doc, bo, bin);
        if (m.unwritable() != !wb.ok())
            return m.unwritable() ? "writeBinary wrote a value its reader does not hold"
                                  : "writeBinary refused: " + wb.message();
        if (!wb.ok()) {
            if (!detail::refusedCleanly(wb, bin)) return "writeBinary refused without a clear code: " + wb.message();
            continue;
        }
        Diagnostics d;
        ReadResult back = readBinary(bin, ReadOptions{}, d);
        if (!back.ok() || detail::rejects(d))
            return "the binary reader rejects what writeBinary wrote: " +
                   (d.items().empty() ? std::string() : d.items()[0].message);
        if (!(back.document == doc)) return "binary read-back differs from the model";
    }
    Diagnostics vd;
    const bool valid = validate(doc, ValidateOptions{}, vd).valid();
    EvalOptions eo;
    eo.maxSamples = 64;  // the invariants do not depend on the sample count; the run time does
    DocumentEvaluator de(doc, eo);
    std::vector<double> times{m.t0,
                              m.t1,
                              m.t0 + (m.t1 - m.t0) * 0.5,
                              m.t0 + (m.t1 - m.t0) * 0.37,
                              std::nextafter(m.t0, INFINITY),
                              std::nextafter(m.t1, -INFINITY)};
    for (double t : times) {
        if (!std::isfinite(t)) continue;
        SliceResult s = de.slice(t);
        if (valid && !s.ok())
            return "the slice of a valid document left out cell " + std::to_string(s.skipped.front().cell) + " (" +
                   evalErrorName(s.skipped.front().error) + ")";
        // Slices hold only finite key cells: every slice format takes them.
        std::string text, json, xml;
        WriteResult wt = sliceText(s.document, t, text);
        if (!wt.ok()) return "the slice at t=" + std::to_string(t) + " cannot be written as text: " + wt.message();
        WriteResult wj = sliceJson(s.document, t, json);
        if (!wj.ok()) return "the slice cannot be written as JSON: " + wj.message();
        bool playbackOk = !doc.playback || (std::isfinite(doc.playback->start) && std::isfinite(doc.playback->end) &&
                                            std::isfinite(doc.playback->fps));
        bool canvasOk = !doc.canvas || (std::isfinite(doc.canvas->x) && std::isfinite(doc.canvas->y) &&
                                        std::isfinite(doc.canvas->width) && std::isfinite(doc.canvas->height));
        if (playbackOk && canvasOk && !m.outOfRange) {
            WriteResult wx = writeXml(s.document, xml);
            if (!wx.ok()) return "the slice cannot be written as XML: " + wx.message();
        }
        std::string svg;
        WriteResult ws = renderSvg(s.document, SvgOptions{}, svg);
        if (!ws.ok() && !detail::refusedCleanly(ws, svg)) return "renderSvg refused without a clear code";
    }
    return "";
}

}  // namespace vac::fuzz
