// SPDX-License-Identifier: MIT
// Key drawings to a VAC (spec/authoring.md 13.3): key cells per drawing, then per pair of
// consecutive keys the inbetween cells of every continuation, appearance and disappearance.
#include "vac/animation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vac/builder.hpp"
#include "vac/validate.hpp"

namespace vac {

namespace {

// The cells of one stroke or region at its key.
struct KeyItem {
    bool region = false;
    bool closed = false;
    Id edge = 0, start = 0, end = 0;  // strokes
    Id face = 0;                      // regions
    double rank = 0;                  // position in the drawing's depth order
};

struct Key {
    std::unordered_map<std::string, std::size_t> strokeAt, regionAt;  // id -> index
    std::unordered_map<std::string, double> rank;
    std::vector<KeyItem> strokes, regions;
};

// An inbetween closed edge, by the strokes at its two ends (-1: a point).
struct Loop {
    Id edge = 0;
    long before = -1, after = -1;
};

class Builder {
public:
    Builder(const std::vector<KeyDrawing>& keys, AnimationResult& out) : in_(keys), out_(out), b_(out.layer) {}

    void run() {
        keys_.resize(in_.size());
        for (std::size_t k = 0; k < in_.size(); ++k) check(k);
        if (!out_.errors.empty()) return;
        out_.keyCells.resize(in_.size());
        for (std::size_t k = 0; k < in_.size(); ++k) keyCells(k);
        for (std::size_t k = 0; k + 1 < in_.size(); ++k) between(k);
        std::stable_sort(ranked_.begin(), ranked_.end(), [](const Ranked& a, const Ranked& b) {
            return a.group != b.group ? a.group < b.group : a.rank < b.rank;
        });
        for (std::size_t i = 0; i < ranked_.size(); ++i) out_.layer.order[i] = ranked_[i].ref;
    }

private:
    struct Ranked {
        std::size_t group;
        double rank;
        CellRef ref;
    };
    const std::vector<KeyDrawing>& in_;
    AnimationResult& out_;
    LayerBuilder b_;
    std::vector<Key> keys_;
    std::vector<Ranked> ranked_;

    void error(std::size_t k, const std::string& id, const std::string& message) {
        out_.errors.push_back(AnimationError{k, k < in_.size() ? in_[k].time : 0.0, id, message});
    }

    // Every cell appended since the last call is placed at (group, rank).
    void place(std::size_t group, double rank) {
        while (ranked_.size() < out_.layer.order.size())
            ranked_.push_back(Ranked{group, rank, out_.layer.order[ranked_.size()]});
    }

    static bool finiteColor(const Color& c) {
        return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a) && c.r >= 0 &&
               c.r <= 255 && c.g >= 0 && c.g <= 255 && c.b >= 0 && c.b <= 255 && c.a >= 0 && c.a <= 1;
    }

    void checkStroke(std::size_t k, const KeyStroke& s) {
        for (std::size_t i = 0; i < s.points.size(); ++i) {
            const Sample& p = s.points[i];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.width) || p.width < 0) {
                error(k, s.id, "point " + std::to_string(i) + " is not finite or has a negative width");
                return;
            }
        }
        std::size_t distinct = 0;
        for (std::size_t i = 0; i < s.points.size(); ++i)
            if (i == 0 || s.points[i].x != s.points[i - 1].x || s.points[i].y != s.points[i - 1].y) ++distinct;
        if (!s.closed && s.points.size() < 2) error(k, s.id, "an open stroke needs at least 2 points");
        if (s.closed && distinct < 3) error(k, s.id, "a closed stroke needs at least 3 distinct points");
        if (!finiteColor(s.color)) error(k, s.id, "colour out of range (r, g, b in [0, 255], a in [0, 1])");
    }

    void check(std::size_t k) {
        const KeyDrawing& d = in_[k];
        Key& key = keys_[k];
        if (!std::isfinite(d.time)) error(k, "", "key time is not finite");
        if (k > 0 && !(in_[k - 1].time < d.time)) error(k, "", "key times must increase strictly");
        auto claim = [&](const std::string& id) {
            if (id.empty()) {
                error(k, id, "an item without id");
                return false;
            }
            if (key.strokeAt.count(id) || key.regionAt.count(id)) {
                error(k, id, "id used twice in one drawing");
                return false;
            }
            return true;
        };
        for (std::size_t i = 0; i < d.strokes.size(); ++i) {
            checkStroke(k, d.strokes[i]);
            if (claim(d.strokes[i].id)) key.strokeAt[d.strokes[i].id] = i;
        }
        for (std::size_t i = 0; i < d.regions.size(); ++i) {
            const KeyRegion& r = d.regions[i];
            if (claim(r.id)) key.regionAt[r.id] = i;
            if (!finiteColor(r.color)) error(k, r.id, "colour out of range (r, g, b in [0, 255], a in [0, 1])");
            if (r.boundary.empty()) error(k, r.id, "a region needs at least one boundary stroke");
            for (std::size_t j = 0; j < r.boundary.size(); ++j) {
                const std::string& b = r.boundary[j];
                auto it = key.strokeAt.find(b);
                if (it == key.strokeAt.end()) error(k, r.id, "boundary '" + b + "' is not a stroke of this drawing");
                else if (!d.strokes[it->second].closed) error(k, r.id, "boundary '" + b + "' is not a closed stroke");
                if (std::find(r.boundary.begin(), r.boundary.begin() + static_cast<long>(j), b) !=
                    r.boundary.begin() + static_cast<long>(j))
                    error(k, r.id, "boundary '" + b + "' listed twice");
            }
        }
        if (d.order.empty()) {
            double n = 0;
            for (const KeyRegion& r : d.regions) key.rank.emplace(r.id, n++);
            for (const KeyStroke& s : d.strokes) key.rank.emplace(s.id, n++);
        } else {
            for (std::size_t i = 0; i < d.order.size(); ++i) {
                const std::string& id = d.order[i];
                if (!key.strokeAt.count(id) && !key.regionAt.count(id)) error(k, id, "order names an unknown item");
                else if (!key.rank.emplace(id, static_cast<double>(i)).second)
                    error(k, id, "order names an item twice");
            }
            if (key.rank.size() != d.strokes.size() + d.regions.size())
                error(k, "", "order must name every stroke and region exactly once");
        }
        if (k == 0) return;
        const Key& prev = keys_[k - 1];
        for (const KeyStroke& s : d.strokes)
            for (const std::string& f : s.from) {
                auto it = prev.strokeAt.find(f);
                if (it == prev.strokeAt.end()) error(k, s.id, "from '" + f + "': no such stroke in the previous key");
                else if (in_[k - 1].strokes[it->second].closed != s.closed)
                    error(k, s.id, "from '" + f + "': an open stroke cannot continue a closed one, nor the reverse");
            }
        for (const KeyRegion& r : d.regions)
            for (const std::string& f : r.from)
                if (!prev.regionAt.count(f)) error(k, r.id, "from '" + f + "': no such region in the previous key");
        for (const KeyStroke& s : d.strokes) {
            if (!s.from.empty()) continue;
            auto it = prev.strokeAt.find(s.id);
            if (it != prev.strokeAt.end() && in_[k - 1].strokes[it->second].closed != s.closed)
                error(k, s.id,
                      "the stroke of this id in the previous key is " + std::string(s.closed ? "open" : "closed") +
                          "; give `from` to tell");
        }
    }

    void keyCells(std::size_t k) {
        const KeyDrawing& d = in_[k];
        Key& key = keys_[k];
        const std::size_t group = 2 * k;
        for (const KeyStroke& s : d.strokes) {
            KeyItem it;
            it.closed = s.closed;
            it.rank = key.rank[s.id];
            std::vector<Sample> curve = s.points;
            if (s.closed) {
                if (curve.front().x != curve.back().x || curve.front().y != curve.back().y)
                    curve.push_back(curve.front());
                else curve.back() = curve.front();
                it.edge = b_.keyClosedEdge(d.time, std::move(curve), s.color);
            } else {
                it.start = b_.keyVertex(d.time, {curve.front().x, curve.front().y});
                it.end = b_.keyVertex(d.time, {curve.back().x, curve.back().y});
                it.edge = b_.keyOpenEdge(d.time, it.start, it.end, std::move(curve), s.color);
            }
            place(group, it.rank);
            out_.keyCells[k][s.id] = it.edge;
            key.strokes.push_back(it);
        }
        for (const KeyRegion& r : d.regions) {
            KeyItem it;
            it.region = true;
            it.rank = key.rank[r.id];
            std::vector<Cycle> cycles;
            for (const std::string& bd : r.boundary)
                cycles.push_back(halfedgeCycle({forward(key.strokes[key.strokeAt[bd]].edge)}));
            it.face = b_.keyFace(d.time, std::move(cycles), r.color, r.winding);
            place(group, it.rank);
            out_.keyCells[k][r.id] = it.face;
            key.regions.push_back(it);
        }
    }

    // Where an appearing (disappearing) stroke starts (ends): the middle of an open stroke
    // by arclength, the mean of a closed stroke's points.
    static Vec2 point(const KeyStroke& s) {
        const std::vector<Sample>& p = s.points;
        if (s.closed) {
            double x = 0, y = 0;
            std::size_t n = p.size();
            if (n > 1 && p.front().x == p.back().x && p.front().y == p.back().y) --n;
            for (std::size_t i = 0; i < n; ++i) {
                x += p[i].x;
                y += p[i].y;
            }
            return {x / static_cast<double>(n), y / static_cast<double>(n)};
        }
        double total = 0;
        for (std::size_t i = 1; i < p.size(); ++i) total += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
        double run = 0;
        for (std::size_t i = 1; i < p.size(); ++i) {
            double l = std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
            if (run + l >= total / 2 && l > 0) {
                double u = (total / 2 - run) / l;
                return {p[i - 1].x + u * (p[i].x - p[i - 1].x), p[i - 1].y + u * (p[i].y - p[i - 1].y)};
            }
            run += l;
        }
        return {p.front().x, p.front().y};
    }

    // Ids of the previous key's items that item `id` of the next key continues.
    static std::vector<std::string> preds(const std::vector<std::string>& from, const std::string& id,
                                          const std::unordered_map<std::string, std::size_t>& prev) {
        if (!from.empty()) return from;
        if (prev.count(id)) return {id};
        return {};
    }

    void between(std::size_t k) {
        const KeyDrawing& da = in_[k];
        const KeyDrawing& db = in_[k + 1];
        const Key& ka = keys_[k];
        const Key& kb = keys_[k + 1];
        const std::size_t group = 2 * k + 1;
        const double span = static_cast<double>(std::max<std::size_t>(1, da.strokes.size() + da.regions.size()));
        auto rankA = [&](const std::string& id) {
            return ka.rank.at(id) * (1.0 + static_cast<double>(db.strokes.size() + db.regions.size())) / span;
        };
        std::vector<Loop> loops;
        std::vector<bool> continued(da.strokes.size(), false);
        for (std::size_t j = 0; j < db.strokes.size(); ++j) {
            const KeyStroke& s = db.strokes[j];
            const KeyItem& y = kb.strokes[j];
            std::vector<std::string> from = preds(s.from, s.id, ka.strokeAt);
            for (const std::string& f : from) {
                std::size_t i = ka.strokeAt.at(f);
                continued[i] = true;
                const KeyItem& x = ka.strokes[i];
                if (x.closed) {
                    Id e = b_.inbetweenClosedEdge(halfedgeCycle({forward(x.edge)}), halfedgeCycle({forward(y.edge)}),
                                                  da.strokes[i].color);
                    loops.push_back(Loop{e, static_cast<long>(i), static_cast<long>(j)});
                } else {
                    Id vs = b_.inbetweenVertex(x.start, y.start), ve = b_.inbetweenVertex(x.end, y.end);
                    b_.inbetweenOpenEdge(halfedgePath({forward(x.edge)}), halfedgePath({forward(y.edge)}), {{vs}},
                                         {{ve}}, da.strokes[i].color);
                }
            }
            if (from.empty()) {  // appears: grows from a vertex at the earlier key
                Id v = b_.keyVertex(da.time, point(s));
                if (y.closed) {
                    Id e = b_.inbetweenClosedEdge(steinerCycle(v), halfedgeCycle({forward(y.edge)}), s.color);
                    loops.push_back(Loop{e, -1, static_cast<long>(j)});
                } else {
                    Id vs = b_.inbetweenVertex(v, y.start), ve = b_.inbetweenVertex(v, y.end);
                    b_.inbetweenOpenEdge(vertexPath(v), halfedgePath({forward(y.edge)}), {{vs}}, {{ve}}, s.color);
                }
            }
            place(group, kb.rank.at(s.id));
        }
        for (std::size_t i = 0; i < da.strokes.size(); ++i) {
            if (continued[i]) continue;  // disappears: shrinks to a vertex at the later key
            const KeyStroke& s = da.strokes[i];
            const KeyItem& x = ka.strokes[i];
            Id v = b_.keyVertex(db.time, point(s));
            if (x.closed) {
                Id e = b_.inbetweenClosedEdge(halfedgeCycle({forward(x.edge)}), steinerCycle(v), s.color);
                loops.push_back(Loop{e, static_cast<long>(i), -1});
            } else {
                Id vs = b_.inbetweenVertex(x.start, v), ve = b_.inbetweenVertex(x.end, v);
                b_.inbetweenOpenEdge(halfedgePath({forward(x.edge)}), vertexPath(v), {{vs}}, {{ve}}, s.color);
            }
            place(group, rankA(s.id));
        }
        faces(k, loops, rankA);
    }

    static AnimatedCycle single(Id edge) {
        AnimatedCycle c;
        c.nodes.push_back(AnimatedCycleNode{1, edge, Orientation::Forward, 1, 1, kNullLabel, kNullLabel});
        return c;
    }

    // Boundary stroke indexes of a region.
    static std::vector<long> boundaryOf(const KeyRegion& r, const Key& key) {
        std::vector<long> out;
        for (const std::string& b : r.boundary) out.push_back(static_cast<long>(key.strokeAt.at(b)));
        return out;
    }

    template <class RankA>
    void faces(std::size_t k, const std::vector<Loop>& loops, const RankA& rankA) {
        const KeyDrawing& da = in_[k];
        const KeyDrawing& db = in_[k + 1];
        const Key& ka = keys_[k];
        const Key& kb = keys_[k + 1];
        const std::size_t group = 2 * k + 1;
        auto has = [](const std::vector<long>& v, long x) { return std::find(v.begin(), v.end(), x) != v.end(); };
        std::vector<bool> continued(da.regions.size(), false);
        for (std::size_t j = 0; j < db.regions.size(); ++j) {
            const KeyRegion& t = db.regions[j];
            std::vector<long> bt = boundaryOf(t, kb);
            std::vector<std::string> from = preds(t.from, t.id, ka.regionAt);
            for (const std::string& f : from) {
                std::size_t i = ka.regionAt.at(f);
                continued[i] = true;
                const KeyRegion& s = da.regions[i];
                std::vector<long> bs = boundaryOf(s, ka);
                std::vector<AnimatedCycle> cycles;
                std::vector<bool> coveredS(bs.size(), false), coveredT(bt.size(), false);
                for (const Loop& l : loops) {
                    bool okBefore = l.before >= 0 ? has(bs, l.before) : has(bt, l.after);
                    bool okAfter = l.after >= 0 ? has(bt, l.after) : has(bs, l.before);
                    if (!okBefore || !okAfter) continue;
                    cycles.push_back(single(l.edge));
                    for (std::size_t q = 0; q < bs.size(); ++q) coveredS[q] = coveredS[q] || bs[q] == l.before;
                    for (std::size_t q = 0; q < bt.size(); ++q) coveredT[q] = coveredT[q] || bt[q] == l.after;
                }
                for (std::size_t q = 0; q < bs.size(); ++q)
                    if (!coveredS[q])
                        error(k + 1, t.id,
                              "continues region '" + s.id + "', whose boundary '" + s.boundary[q] +
                                  "' neither continues into a boundary of this region nor disappears");
                for (std::size_t q = 0; q < bt.size(); ++q)
                    if (!coveredT[q])
                        error(k + 1, t.id,
                              "boundary '" + t.boundary[q] + "' neither continues a boundary of region '" + s.id +
                                  "' nor appears");
                b_.inbetweenFace({ka.regions[i].face}, {kb.regions[j].face}, std::move(cycles), s.color, s.winding);
                place(group, kb.rank.at(t.id));
            }
            if (from.empty()) {  // appears with its boundaries, when they all appear
                std::vector<AnimatedCycle> cycles;
                for (const Loop& l : loops)
                    if (l.before < 0 && has(bt, l.after)) cycles.push_back(single(l.edge));
                if (cycles.size() == bt.size()) {
                    b_.inbetweenFace({}, {kb.regions[j].face}, std::move(cycles), t.color, t.winding);
                    place(group, kb.rank.at(t.id));
                }
            }
        }
        for (std::size_t i = 0; i < da.regions.size(); ++i) {
            if (continued[i]) continue;  // disappears with its boundaries, when they all disappear
            const KeyRegion& s = da.regions[i];
            std::vector<long> bs = boundaryOf(s, ka);
            std::vector<AnimatedCycle> cycles;
            for (const Loop& l : loops)
                if (l.after < 0 && has(bs, l.before)) cycles.push_back(single(l.edge));
            if (cycles.size() == bs.size()) {
                b_.inbetweenFace({ka.regions[i].face}, {}, std::move(cycles), s.color, s.winding);
                place(group, rankA(s.id));
            }
        }
    }
};

}  // namespace

AnimationResult buildAnimation(const std::vector<KeyDrawing>& keys, const AnimationOptions& options) {
    AnimationResult out;
    Builder(keys, out).run();
    if (out.errors.empty() && options.validate) {
        Document doc;
        doc.layers.push_back(out.layer);
        Diagnostics diags(DiagnosticsOptions{});
        validate(doc, ValidateOptions{}, diags);
        for (const Diagnostic& d : diags.items())
            if (d.severity == Severity::Error)
                out.errors.push_back(AnimationError{0, keys.empty() ? 0.0 : keys[0].time, "",
                                                    "the built VAC does not validate: " + d.message});
    }
    if (!out.errors.empty()) {
        out.layer = Layer{};
        out.keyCells.clear();
    }
    return out;
}

std::string formatAnimationErrors(const std::vector<AnimationError>& errors) {
    std::ostringstream s;
    for (const AnimationError& e : errors) {
        s << "key " << e.key << " (t=" << e.time << ")";
        if (!e.id.empty()) s << " " << e.id;
        s << ": " << e.message << "\n";
    }
    return s.str();
}

namespace {

long position(const Layer& layer, Id cell) {
    for (std::size_t i = 0; i < layer.order.size(); ++i)
        if (layer.contains(layer.order[i]) && layer.idOf(layer.order[i]) == cell) return static_cast<long>(i);
    return -1;
}

void notFound(EditResult& r, Id cell) {
    Diagnostic d;
    d.code = Code::UnresolvedReference;
    d.severity = Severity::Error;
    d.message = "no cell with id " + std::to_string(cell) + " in the layer's depth order";
    d.cells = {cell};
    r.diagnostics.push_back(std::move(d));
}

}  // namespace

EditResult moveToFront(Layer& layer, Id cell) {
    EditResult r;
    long p = position(layer, cell);
    if (p < 0) {
        notFound(r, cell);
        return r;
    }
    std::rotate(layer.order.begin() + p, layer.order.begin() + p + 1, layer.order.end());
    return r;
}

EditResult moveToBack(Layer& layer, Id cell) {
    EditResult r;
    long p = position(layer, cell);
    if (p < 0) {
        notFound(r, cell);
        return r;
    }
    std::rotate(layer.order.begin(), layer.order.begin() + p, layer.order.begin() + p + 1);
    return r;
}

EditResult moveAbove(Layer& layer, Id cell, Id below) {
    EditResult r;
    long p = position(layer, cell), q = position(layer, below);
    if (p < 0) notFound(r, cell);
    if (q < 0) notFound(r, below);
    if (!r.ok() || p == q) return r;
    CellRef c = layer.order[static_cast<std::size_t>(p)];
    layer.order.erase(layer.order.begin() + p);
    if (p < q) --q;
    layer.order.insert(layer.order.begin() + q + 1, c);
    return r;
}

AnimatedCycle timeChainCycle(const std::vector<CycleCell>& cells) {
    AnimatedCycle c;
    for (std::size_t i = 0; i < cells.size(); ++i) {
        NodeLabel l = static_cast<NodeLabel>(i + 1);
        c.nodes.push_back(AnimatedCycleNode{l, cells[i].cell, cells[i].orientation, l, l, i == 0 ? kNullLabel : l - 1,
                                            i + 1 == cells.size() ? kNullLabel : l + 1});
    }
    return c;
}

AnimatedCycle ringCycle(const std::vector<CycleCell>& cells) {
    AnimatedCycle c;
    const std::size_t n = cells.size();
    for (std::size_t i = 0; i < n; ++i) {
        NodeLabel l = static_cast<NodeLabel>(i + 1);
        NodeLabel prev = static_cast<NodeLabel>(i == 0 ? n : i), next = static_cast<NodeLabel>(i + 1 == n ? 1 : i + 2);
        c.nodes.push_back(
            AnimatedCycleNode{l, cells[i].cell, cells[i].orientation, prev, next, kNullLabel, kNullLabel});
    }
    return c;
}

}  // namespace vac
