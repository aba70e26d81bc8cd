// SPDX-License-Identifier: MIT
#include "view/movie.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "vac/number.hpp"

namespace vacview {

namespace {

constexpr double kMaxGrid = 1e15;  // fixed-point values stay exact in a JavaScript number

double snap(double v, double scale) {
    if (!std::isfinite(v)) return 0.0;
    return std::clamp(std::round(v * scale), -kMaxGrid, kMaxGrid) / scale;
}

void putU(std::string& s, std::uint64_t v) { appendVarint(s, v); }
void putS(std::string& s, std::int64_t v) { appendZigzag(s, v); }

int channel(double c) { return static_cast<int>(std::lround(std::clamp(std::isfinite(c) ? c : 0.0, 0.0, 255.0))); }

// Rounds a drawable to the grid and writes its record; `at` is the running point.
std::string record(vac::Drawable& d, double scale) {
    std::string s;
    bool face = d.kind == vac::DrawableKind::Face;
    putU(s, (face ? 1u : 0u) | (face && d.face.winding == vac::WindingRule::EvenOdd ? 2u : 0u));
    putU(s, static_cast<std::uint64_t>(std::max(0, d.layer)));
    putU(s, d.cell);
    putU(s, static_cast<std::uint64_t>(d.type));
    putU(s, static_cast<std::uint64_t>(channel(d.color.r)));
    putU(s, static_cast<std::uint64_t>(channel(d.color.g)));
    putU(s, static_cast<std::uint64_t>(channel(d.color.b)));
    putU(s, static_cast<std::uint64_t>(std::lround(alpha(d.color) * 1000)));
    std::int64_t px = 0, py = 0;
    auto point = [&](double& x, double& y) {
        x = snap(x, scale);
        y = snap(y, scale);
        auto qx = static_cast<std::int64_t>(std::llround(x * scale));
        auto qy = static_cast<std::int64_t>(std::llround(y * scale));
        putS(s, qx - px);
        putS(s, qy - py);
        px = qx;
        py = qy;
    };
    auto& rings = face ? d.face.rings : d.stroke.outline;
    putU(s, rings.size());
    for (auto& ring : rings) {
        putU(s, ring.size());
        for (vac::Vec2& p : ring) point(p.x, p.y);
    }
    if (!face) {
        putU(s, d.stroke.caps.size());
        for (vac::Disc& c : d.stroke.caps) {
            point(c.centre.x, c.centre.y);
            c.radius = std::max(0.0, snap(c.radius, scale));
            putU(s, static_cast<std::uint64_t>(std::llround(c.radius * scale)));
        }
        d.stroke.centreLine.clear();  // not drawn; kept out of the shape table
    }
    return s;
}

struct Extent {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    void add(double x, double y, double r = 0) {
        if (!std::isfinite(x) || !std::isfinite(y)) return;
        x0 = std::min(x0, x - r);
        y0 = std::min(y0, y - r);
        x1 = std::max(x1, x + r);
        y1 = std::max(y1, y + r);
    }
};

}  // namespace

void appendVarint(std::string& s, std::uint64_t v) {
    while (v >= 0x80) {
        s += static_cast<char>((v & 0x7f) | 0x80);
        v >>= 7;
    }
    s += static_cast<char>(v);
}

void appendZigzag(std::string& s, std::int64_t v) {
    appendVarint(s, v >= 0 ? static_cast<std::uint64_t>(v) * 2 : static_cast<std::uint64_t>(-(v + 1)) * 2 + 1);
}

void appendSvgOpen(std::string& s, const Box& b, double width, double height) {
    double k = width > 0 && height > 0 ? std::min(width / b.width, height / b.height) : 1.0;
    s += "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"";
    appendNum(s, b.x);
    s += ' ';
    appendNum(s, b.y);
    s += ' ';
    appendNum(s, b.width);
    s += ' ';
    appendNum(s, b.height);
    s += "\" width=\"";
    appendNum(s, b.width * k);
    s += "\" height=\"";
    appendNum(s, b.height * k);
    s += "\">";
}

bool canvasBox(const vac::Document& doc, Box& box) {
    if (!doc.canvas) return false;
    const vac::Canvas& c = *doc.canvas;
    if (!(c.width > 0 && c.height > 0 && std::isfinite(c.width) && std::isfinite(c.height) && std::isfinite(c.x) &&
          std::isfinite(c.y)))
        return false;
    box = Box{c.x, c.y, c.width, c.height};
    return true;
}

std::vector<double> playbackTimes(const vac::Document& doc, int subframes) {
    std::vector<double> whole = vac::FrameBuilder(doc).playbackTimes();
    subframes = std::clamp(subframes, 1, 1000);
    if (subframes == 1) return whole;
    std::vector<double> times;
    for (std::size_t k = 0; k < whole.size(); ++k) {
        times.push_back(whole[k]);
        if (k + 1 == whole.size()) break;
        for (int j = 1; j < subframes; ++j) times.push_back(whole[k] + static_cast<double>(j) / subframes);
    }
    return times;
}

Movie buildMovie(const vac::Document& doc, const std::vector<double>& times, double scale) {
    Movie m;
    m.scale = scale;
    m.times = times;
    vac::RenderOptions ro;
    ro.capSegments = 0;
    ro.visibleLayersOnly = false;
    vac::FrameBuilder builder(doc, ro);
    vac::Frame f;
    std::unordered_map<std::string, std::uint32_t> index;
    Extent extent;
    for (double t : times) {
        builder.frameAt(t, f);
        m.skipped += f.skipped.size();
        std::vector<std::uint32_t> frame;
        frame.reserve(f.drawables.size());
        for (vac::Drawable& d : f.drawables) {
            for (const vac::Sample& q : d.stroke.centreLine) extent.add(q.x, q.y, q.width / 2);
            for (const auto& ring : d.face.rings)
                for (const vac::Vec2& p : ring) extent.add(p.x, p.y);
            std::string r = record(d, scale);
            auto it = index.find(r);
            if (it == index.end()) {
                it = index.emplace(r, static_cast<std::uint32_t>(m.shapes.size())).first;
                m.shapes.push_back(std::move(d));
                d = vac::Drawable{};
                m.records.push_back(std::move(r));
            }
            frame.push_back(it->second);
        }
        m.frames.push_back(std::move(frame));
    }
    if (!canvasBox(doc, m.box)) {
        if (extent.x0 <= extent.x1 && extent.y0 <= extent.y1)
            m.box =
                Box{extent.x0, extent.y0, std::max(extent.x1 - extent.x0, 1.0), std::max(extent.y1 - extent.y0, 1.0)};
    }
    return m;
}

std::string rgb(const vac::Color& c) {
    return "rgb(" + std::to_string(channel(c.r)) + "," + std::to_string(channel(c.g)) + "," +
           std::to_string(channel(c.b)) + ")";
}

double alpha(const vac::Color& c) { return std::isfinite(c.a) ? std::clamp(c.a, 0.0, 1.0) : 1.0; }

void appendNum(std::string& s, double v, int decimals) {
    if (!vac::formatFixed(std::isfinite(v) ? v : 0.0, decimals, s)) s += "0";
}

std::string escape(const std::string& in) {
    std::string s;
    for (char c : in) {
        switch (c) {
            case '&': s += "&amp;"; break;
            case '<': s += "&lt;"; break;
            case '>': s += "&gt;"; break;
            case '"': s += "&quot;"; break;
            case '\'': s += "&#39;"; break;
            default: s += c;
        }
    }
    return s;
}

std::string base64(const std::string& in) {
    static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string s;
    s.reserve((in.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                     static_cast<unsigned char>(in[i + 2]);
        s += a[v >> 18];
        s += a[(v >> 12) & 63];
        s += a[(v >> 6) & 63];
        s += a[v & 63];
    }
    if (i < in.size()) {
        unsigned v = static_cast<unsigned char>(in[i]) << 16;
        if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
        s += a[v >> 18];
        s += a[(v >> 12) & 63];
        s += i + 1 < in.size() ? a[(v >> 6) & 63] : '=';
        s += '=';
    }
    return s;
}

namespace {

void rings(std::string& s, const std::vector<std::vector<vac::Vec2>>& rs) {
    for (std::size_t k = 0; k < rs.size(); ++k) {
        if (k > 0) s += ' ';
        for (std::size_t i = 0; i < rs[k].size(); ++i) {
            s += i == 0 ? "M" : " L";
            appendNum(s, rs[k][i].x);
            s += ',';
            appendNum(s, rs[k][i].y);
        }
        s += " Z";
    }
}

}  // namespace

void appendShapeSvg(std::string& s, const vac::Drawable& d, const std::string& extra) {
    double a = alpha(d.color);
    if (d.kind == vac::DrawableKind::Face) {
        s += "<path" + extra + " fill=\"" + rgb(d.color) + "\" fill-opacity=\"";
        appendNum(s, a);
        s += d.face.winding == vac::WindingRule::EvenOdd ? "\" fill-rule=\"evenodd\" d=\""
                                                         : "\" fill-rule=\"nonzero\" d=\"";
        rings(s, d.face.rings);
        s += "\"/>";
        return;
    }
    s += "<g" + extra + " fill=\"" + rgb(d.color) + '"';
    if (a < 1) {
        s += " opacity=\"";
        appendNum(s, a);
        s += '"';
    }
    s += '>';
    if (!d.stroke.outline.empty()) {
        s += "<path fill-rule=\"nonzero\" d=\"";
        rings(s, d.stroke.outline);
        s += "\"/>";
    }
    for (const vac::Disc& c : d.stroke.caps) {
        s += "<circle cx=\"";
        appendNum(s, c.centre.x);
        s += "\" cy=\"";
        appendNum(s, c.centre.y);
        s += "\" r=\"";
        appendNum(s, c.radius);
        s += "\"/>";
    }
    s += "</g>";
}

}  // namespace vacview
