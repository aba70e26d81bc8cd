// SPDX-License-Identifier: MIT
// SVG of key cells (spec 6.15): the drawables of render.hpp written as SVG elements.
#include "vac/svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "util/number.hpp"
#include "util/write_check.hpp"
#include "vac/render.hpp"

namespace vac {

namespace {

class Writer {
public:
    Writer(std::string& out, int decimals) : out_(out), decimals_(std::clamp(decimals, 0, 12)) {}

    void num(double v) {
        if (!std::isfinite(v)) {  // an outline computed from coordinates near the largest double
            ++nonFinite_;
            v = 0.0;
        }
        if (!detail::appendFixed(out_, v, decimals_)) detail::appendNumber(out_, v);
    }
    void pt(double x, double y) {
        num(x);
        out_ += ',';
        num(y);
    }
    std::string& out() { return out_; }
    /// Numbers that were not finite (the output is then refused).
    std::size_t nonFinite() const { return nonFinite_; }

private:
    std::string& out_;
    int decimals_;
    std::size_t nonFinite_ = 0;
};

// What SVG cannot draw faithfully: the key cells' numbers must be finite (inbetween cells are
// not drawn), and so must every coordinate computed from them.
detail::WriteRules svgRules() {
    detail::WriteRules r;
    r.orderIsPermutation = false;
    r.strings = false;
    r.documentValues = false;
    r.readerRanges =
        false;  // drawn clamped, as VPaint does  // the canvas and backgrounds are checked as computed numbers
    return r;
}

void refuseComputed(const Writer& w, WriteResult& r) {
    if (w.nonFinite())
        r.fail(Code::UnwritableValue, std::to_string(w.nonFinite()) +
                                          " computed coordinates of the picture are not finite (magnitudes near the "
                                          "largest double)");
}

int channel(double c) { return static_cast<int>(std::lround(std::clamp(std::isfinite(c) ? c : 0.0, 0.0, 255.0))); }

void rgb(std::string& s, const Color& c) {
    s += "rgb(" + std::to_string(channel(c.r)) + "," + std::to_string(channel(c.g)) + "," +
         std::to_string(channel(c.b)) + ")";
}

double alpha(const Color& c) { return std::isfinite(c.a) ? std::clamp(c.a, 0.0, 1.0) : 1.0; }

struct Box {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
    double x1 = -x0, y1 = -x0;
    void add(double x, double y, double r = 0) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        x0 = std::min(x0, x - r);
        y0 = std::min(y0, y - r);
        x1 = std::max(x1, x + r);
        y1 = std::max(y1, y + r);
    }
    bool empty() const { return !(x0 <= x1 && y0 <= y1); }
};

// ` x=".." y=".." width=".." height=".."` of a rectangle.
void rectAttributes(Writer& w, double x, double y, double width, double height) {
    std::string& s = w.out();
    s += " x=\"";
    w.num(x);
    s += "\" y=\"";
    w.num(y);
    s += "\" width=\"";
    w.num(width);
    s += "\" height=\"";
    w.num(height);
    s += '"';
}

void circle(Writer& w, double x, double y, double r) {
    std::string& s = w.out();
    s += "<circle cx=\"";
    w.num(x);
    s += "\" cy=\"";
    w.num(y);
    s += "\" r=\"";
    w.num(r);
    s += "\"/>";
}

void polyline(Writer& w, const std::vector<Vec2>& pts) {
    std::string& s = w.out();
    for (std::size_t k = 0; k < pts.size(); ++k) {
        s += k == 0 ? "M" : " L";
        w.pt(pts[k].x, pts[k].y);
    }
    s += " Z";
}

void rings(Writer& w, const std::vector<std::vector<Vec2>>& rs) {
    for (std::size_t k = 0; k < rs.size(); ++k) {
        if (k > 0) w.out() += ' ';
        polyline(w, rs[k]);
    }
}

void stroke(Writer& w, const Drawable& d, Box& box) {
    const StrokeShape& st = d.stroke;
    if (st.centreLine.empty()) return;
    for (const Sample& q : st.centreLine) box.add(q.x, q.y, q.width / 2);
    std::string& s = w.out();
    s += "<g fill=\"";
    rgb(s, d.color);
    s += '"';
    double a = alpha(d.color);
    if (a < 1) {
        s += " opacity=\"";
        w.num(a);
        s += '"';
    }
    s += '>';
    if (!st.outline.empty()) {
        s += "<path fill-rule=\"nonzero\" d=\"";
        rings(w, st.outline);
        s += "\"/>";
    }
    for (const Disc& c : st.caps) circle(w, c.centre.x, c.centre.y, c.radius);
    s += "</g>\n";
}

const char* fillRule(WindingRule r) {
    // SVG has only evenodd and nonzero: positive and negative become nonzero, exact when
    // every winding number of the face has one sign (6.15).
    return r == WindingRule::EvenOdd ? "evenodd" : "nonzero";
}

void face(Writer& w, const Drawable& d, Box& box) {
    if (d.face.rings.empty()) return;
    std::string& s = w.out();
    for (const auto& ring : d.face.rings)
        for (const Vec2& q : ring) box.add(q.x, q.y);
    s += "<path fill=\"";
    rgb(s, d.color);
    s += "\" fill-opacity=\"";
    w.num(alpha(d.color));
    s += "\" fill-rule=\"";
    s += fillRule(d.face.winding);
    s += "\" d=\"";
    Writer dw(s, 3);
    rings(dw, d.face.rings);
    s += "\"/>\n";
}

// Everything drawn for one document, without the <svg> wrapper.
void content(Writer& w, const Document& doc, const SvgOptions& options, Box& box, const Box* canvas) {
    std::string& s = w.out();
    for (const Layer& l : doc.layers) {
        if (!l.visible) continue;
        if (options.background && l.background && alpha(l.background->color) > 0 && canvas && !canvas->empty()) {
            s += "<rect";
            rectAttributes(w, canvas->x0, canvas->y0, canvas->x1 - canvas->x0, canvas->y1 - canvas->y0);
            s += " fill=\"";
            rgb(s, l.background->color);
            s += "\" fill-opacity=\"";
            w.num(alpha(l.background->color));
            s += "\"/>\n";
        }
        for (const KeyVertex& v : l.keyVertices) box.add(v.position.x, v.position.y);
        std::vector<Drawable> drawables;
        RenderOptions ro;
        ro.capSegments = 0;  // caps as discs
        appendKeyCellDrawables(l, 0, ro, drawables);
        for (const Drawable& d : drawables) {
            if (d.kind == DrawableKind::Stroke) stroke(w, d, box);
            else face(w, d, box);
        }
    }
}

Box canvasBox(const Document& doc) {
    Box b;
    if (doc.canvas && doc.canvas->width > 0 && doc.canvas->height > 0 && std::isfinite(doc.canvas->width) &&
        std::isfinite(doc.canvas->height)) {
        b.add(doc.canvas->x, doc.canvas->y);
        b.add(doc.canvas->x + doc.canvas->width, doc.canvas->y + doc.canvas->height);
    }
    return b;
}

// The frame of a drawing: the canvas, or else the bounding box of what was drawn.
Box frameOf(const Document& doc, const SvgOptions& options) {
    Box b = canvasBox(doc);
    if (!b.empty()) return b;
    std::string scratch;
    Writer w(scratch, options.decimals);
    content(w, doc, options, b, nullptr);
    if (b.empty()) b = Box{0, 0, 1, 1};
    if (b.x1 - b.x0 <= 0) b.x1 = b.x0 + 1;
    if (b.y1 - b.y0 <= 0) b.y1 = b.y0 + 1;
    return b;
}

void viewBox(Writer& w, const Box& b) {
    std::string& s = w.out();
    s += "viewBox=\"";
    w.num(b.x0);
    s += ' ';
    w.num(b.y0);
    s += ' ';
    w.num(b.x1 - b.x0);
    s += ' ';
    w.num(b.y1 - b.y0);
    s += '"';
}

}  // namespace

WriteResult renderSvg(const Document& doc, const SvgOptions& options, std::string& out) {
    WriteResult result;
    if (!detail::checkWritable(doc, svgRules(), result)) return result;
    std::string s;
    Writer w(s, options.decimals);
    Box frame = frameOf(doc, options);
    s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" ";
    viewBox(w, frame);
    s += " width=\"";
    w.num(frame.x1 - frame.x0);
    s += "\" height=\"";
    w.num(frame.y1 - frame.y0);
    s += "\">\n";
    Box drawn;
    content(w, doc, options, drawn, &frame);
    s += "</svg>\n";
    refuseComputed(w, result);
    if (result.ok()) out += s;
    return result;
}

WriteResult renderContactSheet(const std::vector<ContactFrame>& frames, int columns, const SvgOptions& options,
                               std::string& out) {
    WriteResult result;
    for (const ContactFrame& f : frames) {
        if (f.slice) detail::checkWritable(*f.slice, svgRules(), result);
        if (!std::isfinite(f.time)) result.fail(Code::UnwritableValue, "a frame's time is not finite");
    }
    if (!result.ok()) return result;
    std::string s;
    Writer w(s, options.decimals);
    columns = std::max(1, columns);
    double cw = 1, ch = 1;
    std::vector<Box> boxes;
    for (const ContactFrame& f : frames) {
        boxes.push_back(f.slice ? frameOf(*f.slice, options) : Box{0, 0, 1, 1});
        cw = std::max(cw, boxes.back().x1 - boxes.back().x0);
        ch = std::max(ch, boxes.back().y1 - boxes.back().y0);
    }
    const double gap = 10, label = 16;
    std::size_t n = frames.size();
    std::size_t cols = std::min<std::size_t>(static_cast<std::size_t>(columns), std::max<std::size_t>(n, 1));
    std::size_t rows = (n + cols - 1) / cols;
    double W = static_cast<double>(cols) * (cw + gap) + gap;
    double H = static_cast<double>(rows) * (ch + label + gap) + gap;
    s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" ";
    viewBox(w, Box{0, 0, W, H});
    s += " width=\"";
    w.num(W);
    s += "\" height=\"";
    w.num(H);
    s += "\">\n<rect";
    rectAttributes(w, 0, 0, W, H);
    s += " fill=\"rgb(235,235,235)\"/>\n";
    for (std::size_t k = 0; k < n; ++k) {
        double x = gap + static_cast<double>(k % cols) * (cw + gap);
        double y = gap + static_cast<double>(k / cols) * (ch + label + gap);
        const Box& b = boxes[k];
        s += "<rect";
        rectAttributes(w, x, y, cw, ch);
        s += " fill=\"rgb(255,255,255)\" stroke=\"rgb(160,160,160)\" stroke-width=\"1\"/>\n<svg";
        rectAttributes(w, x, y, cw, ch);
        s += ' ';
        viewBox(w, b);
        s += ">\n";
        Box drawn;
        if (frames[k].slice) content(w, *frames[k].slice, options, drawn, &b);
        s += "</svg>\n<text x=\"";
        w.num(x + 2);
        s += "\" y=\"";
        w.num(y + ch + label - 4);
        s += "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"rgb(0,0,0)\">t = ";
        w.num(frames[k].time);
        s += "</text>\n";
    }
    s += "</svg>\n";
    refuseComputed(w, result);
    if (result.ok()) out += s;
    return result;
}

}  // namespace vac
