// SPDX-License-Identifier: MIT
// Path data (SVG 1.1 8.3, SVG 2 9.3), transforms (SVG 1.1 7.6) and flattening of Bézier
// curves and elliptical arcs (SVG 1.1 F.6) within a distance tolerance.
#include "svgin/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vac::svgin {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Scanner {
    std::string_view s;
    std::size_t i = 0;
    void skip() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r' || s[i] == ',')) ++i;
    }
    bool done() {
        skip();
        return i >= s.size();
    }
    // A number as SVG writes it: sign, digits, point, digits, exponent; "1.5.5" is 1.5 then .5.
    bool number(double& v) {
        skip();
        std::size_t j = i;
        if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
        std::size_t digits = 0;
        while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j, ++digits;
        if (j < s.size() && s[j] == '.') {
            ++j;
            while (j < s.size() && s[j] >= '0' && s[j] <= '9') ++j, ++digits;
        }
        if (digits == 0) return false;
        if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
            std::size_t k = j + 1;
            if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
            if (k < s.size() && s[k] >= '0' && s[k] <= '9') {
                while (k < s.size() && s[k] >= '0' && s[k] <= '9') ++k;
                j = k;
            }
        }
        std::string tmp(s.substr(i, j - i));
        v = std::strtod(tmp.c_str(), nullptr);
        if (!std::isfinite(v)) return false;
        i = j;
        return true;
    }
    bool flag(bool& f) {
        skip();
        if (i < s.size() && (s[i] == '0' || s[i] == '1')) {
            f = s[i++] == '1';
            return true;
        }
        return false;
    }
    bool peekNumber() {
        skip();
        return i < s.size() && (s[i] == '+' || s[i] == '-' || s[i] == '.' || (s[i] >= '0' && s[i] <= '9'));
    }
};

// Distance from p to the segment ab (a control point beyond an end counts to that end).
double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
    double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    double u = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(p.x - (a.x + u * dx), p.y - (a.y + u * dy));
}

// Appends the points of a cubic after p0 (p0 itself is already there).
void cubic(std::vector<Vec2>& out, Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tol, int depth) {
    if (depth >= 16 || std::max(distanceToSegment(p1, p0, p3), distanceToSegment(p2, p0, p3)) <= tol) {
        out.push_back(p3);
        return;
    }
    auto mid = [](Vec2 a, Vec2 b) { return Vec2{(a.x + b.x) / 2, (a.y + b.y) / 2}; };
    Vec2 a = mid(p0, p1), b = mid(p1, p2), c = mid(p2, p3), ab = mid(a, b), bc = mid(b, c), m = mid(ab, bc);
    cubic(out, p0, a, ab, m, tol, depth + 1);
    cubic(out, m, bc, c, p3, tol, depth + 1);
}

// An elliptical arc from the current point p0 to p (local coordinates), through m.
void arc(std::vector<Vec2>& out, const Matrix& m, Vec2 p0, double rx, double ry, double phiDeg, bool large, bool sweep,
         Vec2 p, double tol) {
    if (p0.x == p.x && p0.y == p.y) return;
    rx = std::fabs(rx);
    ry = std::fabs(ry);
    if (rx == 0 || ry == 0) {
        out.push_back(m.apply(p));
        return;
    }
    double phi = phiDeg * kPi / 180, cp = std::cos(phi), sp = std::sin(phi);
    double dx = (p0.x - p.x) / 2, dy = (p0.y - p.y) / 2;
    double x1 = cp * dx + sp * dy, y1 = -sp * dx + cp * dy;
    double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
    if (lambda > 1) {
        double s = std::sqrt(lambda);
        rx *= s;
        ry *= s;
    }
    double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double k = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0;
    if (large == sweep) k = -k;
    double cx1 = k * rx * y1 / ry, cy1 = -k * ry * x1 / rx;
    double cx = cp * cx1 - sp * cy1 + (p0.x + p.x) / 2, cy = sp * cx1 + cp * cy1 + (p0.y + p.y) / 2;
    auto angle = [](double ux, double uy, double vx, double vy) {
        return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    };
    double t1 = angle(1, 0, (x1 - cx1) / rx, (y1 - cy1) / ry);
    double dt = angle((x1 - cx1) / rx, (y1 - cy1) / ry, (-x1 - cx1) / rx, (-y1 - cy1) / ry);
    if (!sweep && dt > 0) dt -= 2 * kPi;
    if (sweep && dt < 0) dt += 2 * kPi;
    double r = std::max(rx, ry) * m.maxScale();
    double step = tol < r ? 2 * std::acos(1 - tol / r) : kPi / 2;
    int n = static_cast<int>(std::min(10000.0, std::max(1.0, std::ceil(std::fabs(dt) / step))));
    for (int i = 1; i <= n; ++i) {
        if (i == n) {
            out.push_back(m.apply(p));
            break;
        }
        double t = t1 + dt * i / n;
        double ex = rx * std::cos(t), ey = ry * std::sin(t);
        out.push_back(m.apply({cp * ex - sp * ey + cx, sp * ex + cp * ey + cy}));
    }
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

}  // namespace

Matrix Matrix::operator*(const Matrix& m) const {
    return {a * m.a + c * m.b, b * m.a + d * m.b,     a * m.c + c * m.d,
            b * m.c + d * m.d, a * m.e + c * m.f + e, b * m.e + d * m.f + f};
}

double Matrix::scale() const { return std::sqrt(std::fabs(a * d - b * c)); }

double Matrix::maxScale() const { return std::sqrt(std::max(a * a + b * b, c * c + d * d)) * std::sqrt(2.0); }

bool parseTransform(std::string_view text, Matrix& out, std::string& why) {
    Scanner sc{text};
    out = Matrix{};
    while (!sc.done()) {
        std::size_t start = sc.i;
        while (sc.i < text.size() && std::isalpha(static_cast<unsigned char>(text[sc.i]))) ++sc.i;
        std::string name(text.substr(start, sc.i - start));
        sc.skip();
        if (name.empty() || sc.i >= text.size() || text[sc.i] != '(') {
            why = "transform: expected a function at offset " + std::to_string(start);
            return false;
        }
        ++sc.i;
        std::vector<double> v;
        double x;
        while (sc.number(x)) v.push_back(x);
        sc.skip();
        if (sc.i >= text.size() || text[sc.i] != ')') {
            why = "transform: bad arguments of " + name;
            return false;
        }
        ++sc.i;
        Matrix t;
        std::size_t n = v.size();
        if (name == "matrix" && n == 6) t = {v[0], v[1], v[2], v[3], v[4], v[5]};
        else if (name == "translate" && (n == 1 || n == 2)) t = {1, 0, 0, 1, v[0], n == 2 ? v[1] : 0};
        else if (name == "scale" && (n == 1 || n == 2)) t = {v[0], 0, 0, n == 2 ? v[1] : v[0], 0, 0};
        else if (name == "rotate" && (n == 1 || n == 3)) {
            double r = v[0] * kPi / 180, cs = std::cos(r), sn = std::sin(r);
            t = {cs, sn, -sn, cs, 0, 0};
            if (n == 3) t = Matrix{1, 0, 0, 1, v[1], v[2]} * t * Matrix{1, 0, 0, 1, -v[1], -v[2]};
        } else if (name == "skewX" && n == 1) t = {1, 0, std::tan(v[0] * kPi / 180), 1, 0, 0};
        else if (name == "skewY" && n == 1) t = {1, std::tan(v[0] * kPi / 180), 0, 1, 0, 0};
        else {
            why = "transform: unknown function or wrong argument count: " + name;
            return false;
        }
        out = out * t;
    }
    return true;
}

bool flattenPath(std::string_view d, const Matrix& m, double tol, std::size_t budget, std::vector<Polyline>& subpaths,
                 std::string& why) {
    Scanner sc{d};
    Vec2 cur{0, 0}, start{0, 0}, lastCtrl{0, 0};
    char prev = 0, cmd = 0;
    Polyline* open = nullptr;
    std::size_t done = 0;  // points of the subpaths before the open one
    auto begin = [&](Vec2 p) {
        if (open) done += open->points.size();
        subpaths.emplace_back();
        open = &subpaths.back();
        open->points.push_back(m.apply(p));
    };
    auto ensure = [&]() {  // a drawing command right after Z starts again at the subpath's start
        if (!open) begin(cur);
    };
    while (!sc.done()) {
        char c = d[sc.i];
        if (std::isalpha(static_cast<unsigned char>(c))) {
            cmd = c;
            ++sc.i;
        } else if (cmd == 0 || cmd == 'Z' || cmd == 'z') {
            why = "path data: expected a command at offset " + std::to_string(sc.i);
            return false;
        } else if (cmd == 'M') {
            cmd = 'L';  // coordinates after a moveto are lineto
        } else if (cmd == 'm') {
            cmd = 'l';
        }
        bool rel = std::islower(static_cast<unsigned char>(cmd)) != 0;
        char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
        Vec2 o = rel ? cur : Vec2{0, 0};
        auto bad = [&]() {
            why = std::string("path data: bad arguments of '") + cmd + "' at offset " + std::to_string(sc.i);
            return false;
        };
        double x, y;
        switch (up) {
            case 'M':
                if (!sc.number(x) || !sc.number(y)) return bad();
                cur = start = {o.x + x, o.y + y};
                begin(cur);
                break;
            case 'Z':
                if (open) {
                    done += open->points.size();
                    open->closed = true;
                    open = nullptr;
                }
                cur = start;
                break;
            case 'L':
                if (!sc.number(x) || !sc.number(y)) return bad();
                ensure();
                cur = {o.x + x, o.y + y};
                open->points.push_back(m.apply(cur));
                break;
            case 'H':
                if (!sc.number(x)) return bad();
                ensure();
                cur.x = o.x + x;
                open->points.push_back(m.apply(cur));
                break;
            case 'V':
                if (!sc.number(y)) return bad();
                ensure();
                cur.y = (rel ? cur.y : 0) + y;
                open->points.push_back(m.apply(cur));
                break;
            case 'C':
            case 'S':
            case 'Q':
            case 'T': {
                Vec2 c1, c2, p;
                double v[6];
                int count = up == 'C' ? 6 : up == 'T' ? 2 : 4;
                for (int k = 0; k < count; ++k)
                    if (!sc.number(v[k])) return bad();
                ensure();
                char pu = static_cast<char>(std::toupper(static_cast<unsigned char>(prev)));
                Vec2 reflect = (up == 'S' && (pu == 'C' || pu == 'S')) || (up == 'T' && (pu == 'Q' || pu == 'T'))
                                   ? Vec2{2 * cur.x - lastCtrl.x, 2 * cur.y - lastCtrl.y}
                                   : cur;
                Vec2 q;  // quadratic control point
                if (up == 'C') {
                    c1 = {o.x + v[0], o.y + v[1]};
                    c2 = {o.x + v[2], o.y + v[3]};
                    p = {o.x + v[4], o.y + v[5]};
                    lastCtrl = c2;
                } else if (up == 'S') {
                    c1 = reflect;
                    c2 = {o.x + v[0], o.y + v[1]};
                    p = {o.x + v[2], o.y + v[3]};
                    lastCtrl = c2;
                } else {
                    q = up == 'Q' ? Vec2{o.x + v[0], o.y + v[1]} : reflect;
                    p = up == 'Q' ? Vec2{o.x + v[2], o.y + v[3]} : Vec2{o.x + v[0], o.y + v[1]};
                    c1 = {cur.x + 2.0 / 3 * (q.x - cur.x), cur.y + 2.0 / 3 * (q.y - cur.y)};
                    c2 = {p.x + 2.0 / 3 * (q.x - p.x), p.y + 2.0 / 3 * (q.y - p.y)};
                    lastCtrl = q;
                }
                cubic(open->points, m.apply(cur), m.apply(c1), m.apply(c2), m.apply(p), tol, 0);
                cur = p;
                break;
            }
            case 'A': {
                double rx, ry, phi;
                bool large, sweep;
                if (!sc.number(rx) || !sc.number(ry) || !sc.number(phi) || !sc.flag(large) || !sc.flag(sweep) ||
                    !sc.number(x) || !sc.number(y))
                    return bad();
                ensure();
                Vec2 p{o.x + x, o.y + y};
                arc(open->points, m, cur, rx, ry, phi, large, sweep, p, tol);
                cur = p;
                break;
            }
            default:
                why = std::string("path data: unknown command '") + cmd + "' at offset " + std::to_string(sc.i - 1);
                return false;
        }
        prev = cmd;
        std::size_t used = done + (open ? open->points.size() : 0);
        if (used > budget) {
            why = "path data: more points than the reader's budget (SvgImportOptions::maxPoints)";
            return false;
        }
        if (up == 'Z') {
            // Z takes no arguments; numbers after it are an error.
            if (sc.peekNumber()) {
                why = "path data: numbers after 'Z' at offset " + std::to_string(sc.i);
                return false;
            }
        }
    }
    return true;
}

std::string ellipsePath(double cx, double cy, double rx, double ry) {
    return "M" + num(cx + rx) + "," + num(cy) + " A" + num(rx) + "," + num(ry) + " 0 1 1 " + num(cx - rx) + "," +
           num(cy) + " A" + num(rx) + "," + num(ry) + " 0 1 1 " + num(cx + rx) + "," + num(cy) + " Z";
}

std::string rectPath(double x, double y, double w, double h, double rx, double ry) {
    if (rx <= 0 || ry <= 0)
        return "M" + num(x) + "," + num(y) + " H" + num(x + w) + " V" + num(y + h) + " H" + num(x) + " Z";
    std::string a = " A" + num(rx) + "," + num(ry) + " 0 0 1 ";
    return "M" + num(x + rx) + "," + num(y) + " H" + num(x + w - rx) + a + num(x + w) + "," + num(y + ry) + " V" +
           num(y + h - ry) + a + num(x + w - rx) + "," + num(y + h) + " H" + num(x + rx) + a + num(x) + "," +
           num(y + h - ry) + " V" + num(y + ry) + a + num(x + rx) + "," + num(y) + " Z";
}

}  // namespace vac::svgin
