// SPDX-License-Identifier: MIT
// Path data (SVG 1.1 8.3, SVG 2 9.3), transforms (SVG 1.1 7.6) and flattening of Bézier
// curves and elliptical arcs (SVG 1.1 F.6) within a distance tolerance.
#include "svgin/geometry.hpp"
#include "svgin/style.hpp"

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
        const std::size_t used = scanNumber(s.substr(i), v);
        i += used;
        return used > 0;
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

namespace {

// Path data command by command (SVG 1.1, 8.3): the current point, the open subpath and the
// last control point (for S and T) carried from one command to the next.
class PathFlattener {
public:
    PathFlattener(std::string_view d, const Matrix& m, double tol, std::vector<Polyline>& subpaths, std::string& why)
        : d_(d), sc_{d}, m_(m), tol_(tol), subpaths_(subpaths), why_(why) {}

    bool run(std::size_t budget) {
        char cmd = 0;
        while (!sc_.done()) {
            const char c = d_[sc_.i];
            if (std::isalpha(static_cast<unsigned char>(c))) {
                cmd = c;
                ++sc_.i;
            } else if (cmd == 0 || cmd == 'Z' || cmd == 'z') {
                why_ = "path data: expected a command at offset " + std::to_string(sc_.i);
                return false;
            } else if (cmd == 'M') {
                cmd = 'L';  // coordinates after a moveto are lineto
            } else if (cmd == 'm') {
                cmd = 'l';
            }
            if (!command(cmd)) return false;
            prev_ = cmd;
            if (done_ + (open_ ? open_->points.size() : 0) > budget) {
                why_ = "path data: more points than the reader's budget (SvgImportOptions::maxPoints)";
                return false;
            }
            if ((cmd == 'Z' || cmd == 'z') && sc_.peekNumber()) {  // Z takes no arguments
                why_ = "path data: numbers after 'Z' at offset " + std::to_string(sc_.i);
                return false;
            }
        }
        return true;
    }

private:
    bool command(char cmd) {
        const bool rel = std::islower(static_cast<unsigned char>(cmd)) != 0;
        const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
        const Vec2 o = rel ? cur_ : Vec2{0, 0};
        double x, y;
        switch (up) {
            case 'M':
                if (!sc_.number(x) || !sc_.number(y)) return bad(cmd);
                cur_ = start_ = {o.x + x, o.y + y};
                begin(cur_);
                return true;
            case 'Z':
                if (open_) {
                    done_ += open_->points.size();
                    open_->closed = true;
                    open_ = nullptr;
                }
                cur_ = start_;
                return true;
            case 'L':
                if (!sc_.number(x) || !sc_.number(y)) return bad(cmd);
                return lineTo({o.x + x, o.y + y});
            case 'H':
                if (!sc_.number(x)) return bad(cmd);
                return lineTo({o.x + x, cur_.y});
            case 'V':
                if (!sc_.number(y)) return bad(cmd);
                return lineTo({cur_.x, (rel ? cur_.y : 0) + y});
            case 'C':
            case 'S':
            case 'Q':
            case 'T': return curve(cmd, up, o);
            case 'A': return arcTo(cmd, o);
            default:
                why_ = std::string("path data: unknown command '") + cmd + "' at offset " + std::to_string(sc_.i - 1);
                return false;
        }
    }

    bool lineTo(Vec2 p) {
        ensure();
        cur_ = p;
        open_->points.push_back(m_.apply(cur_));
        return true;
    }

    // C and S as cubics; Q and T as the cubics equal to them. S and T reflect the previous
    // command's last control point when it was of their family, else start at the current point.
    bool curve(char cmd, char up, Vec2 o) {
        double v[6];
        const int count = up == 'C' ? 6 : up == 'T' ? 2 : 4;
        for (int k = 0; k < count; ++k)
            if (!sc_.number(v[k])) return bad(cmd);
        ensure();
        const char pu = static_cast<char>(std::toupper(static_cast<unsigned char>(prev_)));
        const Vec2 reflect = (up == 'S' && (pu == 'C' || pu == 'S')) || (up == 'T' && (pu == 'Q' || pu == 'T'))
                                 ? Vec2{2 * cur_.x - lastCtrl_.x, 2 * cur_.y - lastCtrl_.y}
                                 : cur_;
        Vec2 c1, c2, p;
        if (up == 'C' || up == 'S') {
            c1 = up == 'C' ? Vec2{o.x + v[0], o.y + v[1]} : reflect;
            const double* rest = up == 'C' ? v + 2 : v;
            c2 = {o.x + rest[0], o.y + rest[1]};
            p = {o.x + rest[2], o.y + rest[3]};
            lastCtrl_ = c2;
        } else {
            const Vec2 q = up == 'Q' ? Vec2{o.x + v[0], o.y + v[1]} : reflect;  // the quadratic's control
            p = up == 'Q' ? Vec2{o.x + v[2], o.y + v[3]} : Vec2{o.x + v[0], o.y + v[1]};
            c1 = {cur_.x + 2.0 / 3 * (q.x - cur_.x), cur_.y + 2.0 / 3 * (q.y - cur_.y)};
            c2 = {p.x + 2.0 / 3 * (q.x - p.x), p.y + 2.0 / 3 * (q.y - p.y)};
            lastCtrl_ = q;
        }
        cubic(open_->points, m_.apply(cur_), m_.apply(c1), m_.apply(c2), m_.apply(p), tol_, 0);
        cur_ = p;
        return true;
    }

    bool arcTo(char cmd, Vec2 o) {
        double rx, ry, phi, x, y;
        bool large, sweep;
        if (!sc_.number(rx) || !sc_.number(ry) || !sc_.number(phi) || !sc_.flag(large) || !sc_.flag(sweep) ||
            !sc_.number(x) || !sc_.number(y))
            return bad(cmd);
        ensure();
        const Vec2 p{o.x + x, o.y + y};
        arc(open_->points, m_, cur_, rx, ry, phi, large, sweep, p, tol_);
        cur_ = p;
        return true;
    }

    void begin(Vec2 p) {
        if (open_) done_ += open_->points.size();
        subpaths_.emplace_back();
        open_ = &subpaths_.back();
        open_->points.push_back(m_.apply(p));
    }
    void ensure() {  // a drawing command right after Z starts again at the subpath's start
        if (!open_) begin(cur_);
    }
    bool bad(char cmd) {
        why_ = std::string("path data: bad arguments of '") + cmd + "' at offset " + std::to_string(sc_.i);
        return false;
    }

    std::string_view d_;
    Scanner sc_;
    const Matrix& m_;
    double tol_;
    std::vector<Polyline>& subpaths_;
    std::string& why_;
    Vec2 cur_{0, 0}, start_{0, 0}, lastCtrl_{0, 0};
    char prev_ = 0;
    Polyline* open_ = nullptr;
    std::size_t done_ = 0;  // points of the subpaths before the open one
};

}  // namespace

bool flattenPath(std::string_view d, const Matrix& m, double tol, std::size_t budget, std::vector<Polyline>& subpaths,
                 std::string& why) {
    return PathFlattener(d, m, tol, subpaths, why).run(budget);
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
