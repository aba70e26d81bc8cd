// SPDX-License-Identifier: MIT
// A static SVG picture as one key drawing (spec/authoring.md 13.5): the tree is walked in
// document order with the inherited style and the current transform; each drawn element gives
// its fill region (when filled) and then its strokes, as SVG paints them.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>
#include <unordered_set>

#include "svgin/geometry.hpp"
#include "svgin/style.hpp"
#include "vac/svg_import.hpp"

namespace vac {

namespace {

using svgin::Matrix;
using svgin::Paint;

// Inherited properties (SVG 1.1 6.14), as far as VAC can hold them.
struct Style {
    Paint fill{Paint::Rgb, Color{0, 0, 0, 1}, false};
    Paint stroke;
    double strokeWidth = 1;
    WindingRule fillRule = WindingRule::NonZero;
    double fillOpacity = 1, strokeOpacity = 1;
    Color color{0, 0, 0, 1};
    bool visible = true;
    std::string dashes = "none";
};

struct Props {
    std::vector<std::pair<std::string, std::string>> items;
    const std::string* get(const char* name) const {
        for (auto it = items.rbegin(); it != items.rend(); ++it)
            if (it->first == name) return &it->second;
        return nullptr;
    }
};

const char* const kProperties[] = {
    "fill",      "stroke", "stroke-width", "fill-rule",  "fill-opacity",     "stroke-opacity",
    "opacity",   "color",  "display",      "visibility", "stroke-dasharray", "filter",
    "clip-path", "mask",   "marker-start", "marker-mid", "marker-end",       "marker"};

// Presentation attributes, then `style` declarations (which win).
Props properties(const pugi::xml_node& n) {
    Props p;
    for (const char* name : kProperties)
        if (pugi::xml_attribute a = n.attribute(name)) p.items.emplace_back(name, a.value());
    std::string_view style = n.attribute("style").value();
    std::size_t at = 0;
    while (at < style.size()) {
        std::size_t semi = style.find(';', at);
        std::string_view decl = style.substr(at, semi == std::string_view::npos ? std::string_view::npos : semi - at);
        at = semi == std::string_view::npos ? style.size() : semi + 1;
        std::size_t colon = decl.find(':');
        if (colon == std::string_view::npos) continue;
        std::string name(svgin::trim(decl.substr(0, colon)));
        std::string_view value = svgin::trim(decl.substr(colon + 1));
        if (value.size() > 10 && value.substr(value.size() - 10) == "!important")
            value = svgin::trim(value.substr(0, value.size() - 10));
        p.items.emplace_back(name, std::string(value));
    }
    return p;
}

double unitValue(const std::string& s, double fallback) {
    const std::string_view t = svgin::trim(s);
    double v = 0;
    const std::size_t used = svgin::scanNumber(t, v);
    if (used == 0) return fallback;
    if (used < t.size() && t[used] == '%') v /= 100;
    return std::clamp(v, 0.0, 1.0);
}

class Reader {
public:
    Reader(SvgImport& out, const SvgImportOptions& options, const std::string& text)
        : out_(out),
          tol_(std::max(1e-6, std::isfinite(options.tolerance) ? options.tolerance : 0.1)),
          budget_(options.maxPoints),
          text_(text) {}

    void root(const pugi::xml_node& svg) {
        std::string_view vb = svg.attribute("viewBox").value();
        double w = 0, h = 0;
        if (!vb.empty()) {
            std::string s(vb);
            for (char& c : s)
                if (c == ',') c = ' ';
            std::istringstream nums(s);
            Canvas c;
            if (nums >> c.x >> c.y >> c.width >> c.height && c.width > 0 && c.height > 0) out_.canvas = c;
            else warn(svg, "viewBox '" + std::string(vb) + "' is not four numbers with a positive size; ignored");
        } else if (svgin::parseLength(svg.attribute("width").value(), w) &&
                   svgin::parseLength(svg.attribute("height").value(), h) && w > 0 && h > 0) {
            Canvas c;
            c.width = w;
            c.height = h;
            out_.canvas = c;
        }
        children(svg, Matrix{}, Style{}, 1.0);
    }

private:
    SvgImport& out_;
    double tol_;
    std::size_t budget_;
    const std::string& text_;
    std::unordered_set<std::string> ids_;
    int anonymous_ = 0;

    std::size_t lineOf(const pugi::xml_node& n) const {
        std::ptrdiff_t off = n.offset_debug();
        if (off < 0) return 0;
        std::size_t line = 1;
        for (std::size_t i = 0; i < static_cast<std::size_t>(off) && i < text_.size(); ++i) line += text_[i] == '\n';
        return line;
    }

    void warn(const pugi::xml_node& n, const std::string& message) {
        out_.warnings.push_back(SvgWarning{lineOf(n), n.name(), n.attribute("id").value(), message});
    }

    // The element name without an svg: prefix; empty for elements of other namespaces.
    static std::string localName(const pugi::xml_node& n) {
        std::string name = n.name();
        std::size_t colon = name.find(':');
        if (colon == std::string::npos) return name;
        if (name.compare(0, colon, "svg") == 0) return name.substr(colon + 1);
        return "";
    }

    void children(const pugi::xml_node& parent, const Matrix& m, const Style& s, double opacity) {
        for (pugi::xml_node c = parent.first_child(); c; c = c.next_sibling())
            if (c.type() == pugi::node_element) element(c, m, s, opacity);
    }

    // Applies the element's properties to the inherited style; false when it is not drawn.
    bool apply(const pugi::xml_node& n, const Props& p, Style& s, double& opacity) {
        auto paint = [&](const char* name, Paint& target) {
            const std::string* v = p.get(name);
            if (!v || *v == "inherit") return;
            Paint q;
            if (!svgin::parsePaint(*v, q)) {
                warn(n, std::string(name) + " '" + *v + "' is not a colour VAC can hold; drawn without it");
                q = Paint{};
            } else if (q.kind == Paint::Url) {
                warn(n, std::string(name) + " '" + *v + "': gradients and patterns cannot be held by VAC; " +
                            (q.hasFallback ? "its fallback colour is used" : "drawn without it"));
                if (q.hasFallback) q.kind = Paint::Rgb;
            }
            target = q;
        };
        paint("fill", s.fill);
        paint("stroke", s.stroke);
        if (const std::string* v = p.get("stroke-width"); v && *v != "inherit") {
            double w = 0;
            if (svgin::parseLength(*v, w) && w >= 0) s.strokeWidth = w;
            else warn(n, "stroke-width '" + *v + "' is not a length in absolute units; the inherited width is used");
        }
        if (const std::string* v = p.get("fill-rule"); v && *v != "inherit")
            s.fillRule = *v == "evenodd" ? WindingRule::EvenOdd : WindingRule::NonZero;
        if (const std::string* v = p.get("fill-opacity"); v && *v != "inherit") s.fillOpacity = unitValue(*v, 1);
        if (const std::string* v = p.get("stroke-opacity"); v && *v != "inherit") s.strokeOpacity = unitValue(*v, 1);
        if (const std::string* v = p.get("opacity")) opacity *= unitValue(*v, 1);
        if (const std::string* v = p.get("color"); v && *v != "inherit") {
            if (!svgin::parseColor(*v, s.color)) warn(n, "color '" + *v + "' is not a colour");
        }
        if (const std::string* v = p.get("visibility"); v && *v != "inherit") s.visible = *v == "visible";
        if (const std::string* v = p.get("stroke-dasharray"); v && *v != "inherit") s.dashes = *v;
        for (const char* name : {"filter", "clip-path", "mask", "marker-start", "marker-mid", "marker-end", "marker"})
            if (const std::string* v = p.get(name); v && *v != "none" && !v->empty())
                warn(n, std::string(name) + " cannot be held by VAC; drawn without it");
        const std::string* d = p.get("display");
        return !(d && *d == "none");
    }

    void element(const pugi::xml_node& n, const Matrix& parentM, const Style& parentStyle, double parentOpacity) {
        std::string name = localName(n);
        if (name.empty() || name == "defs" || name == "metadata" || name == "title" || name == "desc" ||
            name == "symbol" || name == "linearGradient" || name == "radialGradient" || name == "pattern" ||
            name == "clipPath" || name == "mask" || name == "marker" || name == "filter" || name == "script")
            return;  // not drawn where they stand (editor data, definitions)
        if (name == "text" || name == "image" || name == "use" || name == "foreignObject" || name == "switch" ||
            name == "style" || name == "textPath" || name == "flowRoot") {
            const char* why = name == "style" ? "CSS style sheets are not applied" : "cannot be held by VAC";
            warn(n, "<" + name + "> " + why + "; left out");
            return;
        }
        bool container = name == "g" || name == "svg" || name == "a";
        bool shape = name == "path" || name == "rect" || name == "circle" || name == "ellipse" || name == "line" ||
                     name == "polyline" || name == "polygon";
        if (!container && !shape) {
            warn(n, "unknown element <" + name + ">; left out");
            return;
        }
        Style s = parentStyle;
        double opacity = parentOpacity;
        Props p = properties(n);
        if (!apply(n, p, s, opacity)) return;
        Matrix m = parentM;
        if (pugi::xml_attribute t = n.attribute("transform")) {
            Matrix local;
            std::string why;
            if (!svgin::parseTransform(t.value(), local, why)) {
                warn(n, why + "; the element is left out");
                return;
            }
            m = m * local;
        }
        if (name == "svg") {  // a nested viewport: its position only
            double x = 0, y = 0;
            svgin::parseLength(n.attribute("x").value(), x);
            svgin::parseLength(n.attribute("y").value(), y);
            m = m * Matrix{1, 0, 0, 1, x, y};
            if (n.attribute("viewBox"))
                warn(n, "the viewBox of a nested <svg> is not applied (no scaling, no clipping)");
        }
        if (container) {
            children(n, m, s, opacity);
            return;
        }
        std::string d;
        if (!shapePath(n, name, d)) return;
        draw(n, d, m, s, opacity);
    }

    bool length(const pugi::xml_node& n, const char* attr, double& v, double fallback = 0) {
        pugi::xml_attribute a = n.attribute(attr);
        if (!a) {
            v = fallback;
            return true;
        }
        if (svgin::parseLength(a.value(), v)) return true;
        warn(n, std::string(attr) + " '" + a.value() + "' is not a length in absolute units; the element is left out");
        return false;
    }

    // The element's geometry as path data; false when it draws nothing.
    bool shapePath(const pugi::xml_node& n, const std::string& name, std::string& d) {
        if (name == "path") {
            d = n.attribute("d").value();
            return true;
        }
        if (name == "rect") {
            double x, y, w, h, rx, ry;
            if (!length(n, "x", x) || !length(n, "y", y) || !length(n, "width", w) || !length(n, "height", h) ||
                !length(n, "rx", rx, -1) || !length(n, "ry", ry, -1))
                return false;
            if (!(w > 0 && h > 0)) return false;
            if (rx < 0 && ry < 0) rx = ry = 0;
            else if (rx < 0) rx = ry;
            else if (ry < 0) ry = rx;
            d = svgin::rectPath(x, y, w, h, std::min(rx, w / 2), std::min(ry, h / 2));
            return true;
        }
        if (name == "circle" || name == "ellipse") {
            double cx, cy, rx, ry;
            if (!length(n, "cx", cx) || !length(n, "cy", cy)) return false;
            if (name == "circle") {
                if (!length(n, "r", rx)) return false;
                ry = rx;
            } else if (!length(n, "rx", rx) || !length(n, "ry", ry)) {
                return false;
            }
            if (!(rx > 0 && ry > 0)) return false;
            d = svgin::ellipsePath(cx, cy, rx, ry);
            return true;
        }
        if (name == "line") {
            double x1, y1, x2, y2;
            if (!length(n, "x1", x1) || !length(n, "y1", y1) || !length(n, "x2", x2) || !length(n, "y2", y2))
                return false;
            std::ostringstream o;
            o.precision(17);
            o << "M" << x1 << "," << y1 << " L" << x2 << "," << y2;
            d = o.str();
            return true;
        }
        // polyline, polygon: "points" is a list of coordinate pairs
        std::string pts = n.attribute("points").value();
        if (pts.empty()) return false;
        d = "M" + pts;
        if (name == "polygon") d += " Z";
        return true;
    }

    std::string idOf(const pugi::xml_node& n) {
        std::string id = n.attribute("id").value();
        if (!id.empty() && ids_.insert(id).second) return id;
        if (!id.empty()) warn(n, "id '" + id + "' is used twice; this element is named by its position");
        std::string made;
        do made = "_" + std::to_string(++anonymous_);
        while (!ids_.insert(made).second);
        return made;
    }

    static Color withAlpha(Color c, double a) {
        c.a = std::clamp(c.a * a, 0.0, 1.0);
        return c;
    }

    void draw(const pugi::xml_node& n, const std::string& d, const Matrix& m, const Style& s, double opacity) {
        if (!s.visible) return;
        std::vector<svgin::Polyline> subs;
        std::string why;
        if (!svgin::flattenPath(d, m, tol_, budget_, subs, why)) warn(n, why + "; the path is kept up to there");
        for (const svgin::Polyline& sp : subs) budget_ -= std::min(budget_, sp.points.size());
        const std::string id = idOf(n);
        auto resolve = [&](const Paint& p, Color& c) {
            if (p.kind == Paint::None || (p.kind == Paint::Url && !p.hasFallback)) return false;
            c = p.kind == Paint::Current ? s.color : p.color;
            return true;
        };
        Color strokeColor, fillColor;
        const double width = s.strokeWidth * m.scale();
        const bool stroked = resolve(s.stroke, strokeColor) && width > 0;
        const bool filled = resolve(s.fill, fillColor);
        if (stroked && s.dashes != "none" && !s.dashes.empty()) warn(n, "dashes cannot be held by VAC; drawn solid");
        KeyDrawing& out = out_.drawing;
        KeyRegion region;
        region.id = id + "#fill";
        region.color = withAlpha(fillColor, s.fillOpacity * opacity);
        region.winding = s.fillRule;
        std::vector<KeyStroke> strokes, boundaries;
        for (std::size_t k = 0; k < subs.size(); ++k) {
            std::vector<Vec2>& pts = subs[k].points;
            std::vector<Vec2> q;
            for (const Vec2& p : pts)
                if (q.empty() || p.x != q.back().x || p.y != q.back().y) q.push_back(p);
            if (q.size() > 1 && q.front().x == q.back().x && q.front().y == q.back().y) q.pop_back();
            bool closed = subs[k].closed && q.size() >= 3;
            std::string sid = k == 0 ? id : id + "#" + std::to_string(k);
            if (stroked) {
                if (q.size() < 2) {
                    warn(n, "subpath " + std::to_string(k) + " is a single point; VAC strokes need a length, left out");
                } else {
                    KeyStroke st;
                    st.id = sid;
                    st.closed = closed;
                    st.color = withAlpha(strokeColor, s.strokeOpacity * opacity);
                    for (const Vec2& p : q) st.points.push_back({p.x, p.y, width});
                    if (!closed && subs[k].closed) st.points.push_back(st.points.front());  // "M a L b Z"
                    strokes.push_back(std::move(st));
                }
            }
            if (!filled) continue;
            if (q.size() < 3) continue;  // encloses nothing
            if (stroked && closed) {
                region.boundary.push_back(sid);
                continue;
            }
            KeyStroke b;  // an invisible boundary: the subpath closed, as SVG fills it
            b.id = id + "#b" + std::to_string(k);
            b.closed = true;
            b.color = Color{fillColor.r, fillColor.g, fillColor.b, 0};
            for (const Vec2& p : q) b.points.push_back({p.x, p.y, 0});
            region.boundary.push_back(b.id);
            boundaries.push_back(std::move(b));
        }
        if (!region.boundary.empty()) {
            out.regions.push_back(region);
            out.order.push_back(region.id);
        }
        for (KeyStroke& b : boundaries) {
            out.order.push_back(b.id);
            out.strokes.push_back(std::move(b));
        }
        for (KeyStroke& st : strokes) {
            out.order.push_back(st.id);
            out.strokes.push_back(std::move(st));
        }
    }
};

}  // namespace

SvgImport readSvgDrawing(std::string_view text, const SvgImportOptions& options) {
    SvgImport out;
    std::string copy(text);
    pugi::xml_document doc;
    pugi::xml_parse_result r = doc.load_buffer(copy.data(), copy.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!r) {
        out.error = std::string("not well-formed XML at byte ") + std::to_string(r.offset) + ": " + r.description();
        return out;
    }
    pugi::xml_node svg = doc.document_element();
    std::string name = svg.name();
    if (name != "svg" && name != "svg:svg") {
        out.error = "the root element is <" + name + ">, not <svg>";
        return out;
    }
    Reader(out, options, copy).root(svg);
    return out;
}

SvgImport readSvgDrawingFile(const std::string& path, const SvgImportOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        SvgImport out;
        out.error = "cannot open " + path;
        return out;
    }
    std::ostringstream s;
    s << in.rdbuf();
    return readSvgDrawing(s.str(), options);
}

std::string formatSvgWarnings(const std::vector<SvgWarning>& warnings) {
    std::string s;
    for (const SvgWarning& w : warnings) {
        s += "line " + std::to_string(w.line) + ": <" + w.element;
        if (!w.id.empty()) s += " id=\"" + w.id + "\"";
        s += ">: " + w.message + "\n";
    }
    return s;
}

}  // namespace vac
