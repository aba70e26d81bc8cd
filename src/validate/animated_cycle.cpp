// SPDX-License-Identifier: MIT
// Inbetween faces and their animated cycles (spec 3.8, 4.2; spec/invariants.md 11.5).
//
// Static rules first (links not null, orientations, temporal links that alternate key and
// inbetween nodes and meet in time, the face's before and after times), then the per-time
// rules: at every time where the set of existing nodes can change (each node time inside the
// face's life) and once inside each open interval between two consecutive such times, the
// existing nodes must form exactly one orbit of next_t, of one of the three kinds, spatially
// continuous. Existence is constant on those open intervals, so this sampling is exact.
// Cost per animated cycle of N nodes and K distinct node times: O(N log N + K * N * L), where
// L <= N bounds the after/before walks of next_t/previous_t (L is 1 to 3 in practice).
#include <algorithm>
#include <string>

#include "validate/chains.hpp"

namespace vac::detail {

namespace {

enum class NodeKind : std::uint8_t {
    KeyVertex,
    KeyOpenEdge,
    KeyClosedEdge,
    InbetweenVertex,
    InbetweenOpenEdge,
    InbetweenClosedEdge
};
bool isVertex(NodeKind k) { return k == NodeKind::KeyVertex || k == NodeKind::InbetweenVertex; }
bool isClosed(NodeKind k) { return k == NodeKind::KeyClosedEdge || k == NodeKind::InbetweenClosedEdge; }
bool isKeyNode(NodeKind k) {
    return k == NodeKind::KeyVertex || k == NodeKind::KeyOpenEdge || k == NodeKind::KeyClosedEdge;
}

constexpr std::int32_t kNone = -1;

struct NodeInfo {
    CellRef ref;
    Id cell = 0;
    NodeKind kind = NodeKind::KeyVertex;
    bool forward = true;
    double first = 0.0;  // time span of the node's cell: [t, t] for key cells
    double last = 0.0;
    std::int32_t previous = kNone, next = kNone, before = kNone, after = kNone;
};

enum class Prep { Ok, Reported, Cascade };

// Scratch space reused by every animated cycle of a range of faces (no allocation per cycle
// once warm).
struct CycleWork {
    std::vector<NodeInfo> nodes;
    std::vector<std::uint32_t> dense;  // label -> index + 1
    std::vector<std::pair<NodeLabel, std::uint32_t>> sorted;
    bool useDense = true;
    std::vector<double> times;
    std::vector<std::int32_t> alive, nextT, prevT;
    std::vector<std::uint32_t> stamp;
    std::uint32_t epoch = 0;

    std::int32_t find(NodeLabel l) const {
        if (l == kNullLabel) return kNone;
        if (useDense) return l < dense.size() && dense[l] ? static_cast<std::int32_t>(dense[l] - 1) : kNone;
        auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(l, std::uint32_t{0}));
        return it != sorted.end() && it->first == l ? static_cast<std::int32_t>(it->second) : kNone;
    }
    bool exists(std::int32_t i, double t) const {
        const NodeInfo& n = nodes[static_cast<std::size_t>(i)];
        return isKeyNode(n.kind) ? n.first == t : n.first < t && t < n.last;
    }
};

class FaceChecker {
public:
    FaceChecker(LayerContext& ctx, CycleWork& w, CellRef face) : ctx_(ctx), w_(w), face_(face) {}

    void run();

private:
    LayerContext& ctx_;
    CycleWork& w_;
    CellRef face_;
    const InbetweenFace& f() const { return ctx_.layer.inbetweenFaces[face_.index]; }
    std::string label(std::int32_t i) const { return std::to_string(cycle_->nodes[static_cast<std::size_t>(i)].label); }
    std::string where() const { return "animated cycle " + std::to_string(cycleIndex_); }
    void report(Code code, const std::string& msg, std::vector<Id> related = {},
                std::optional<double> t = std::nullopt) {
        ctx_.report(code, face_, where() + ": " + msg, std::move(related), t);
    }

    const AnimatedCycle* cycle_ = nullptr;
    std::size_t cycleIndex_ = 0;
    double tb_ = 0.0, ta_ = 0.0;  // the face's life (tb_, ta_)

    Prep prepare(std::size_t k, bool reportErrors);
    void indexLabels();
    bool resolveNodes();
    bool nodeLinks(std::int32_t node, bool reportErrors);
    std::pair<double, double> cycleSpan() const;
    bool faceTimes();
    bool nodeRules();
    bool boundaryContains(const NodeInfo& inbetween, bool beforeSide, Id cell) const;
    bool perTime();
    bool checkAt(double t);
    bool linksAt(double t);
    bool oneOrbit(double t);
    bool kindAt(double t, std::size_t& closed, std::size_t& vertices);
    bool continuousAt(double t);
    bool walk(std::int32_t from, bool forward, double t, std::int32_t& out) const;
    Id vertexAt(const NodeInfo& edge, bool atEnd, double t) const;
};

Prep FaceChecker::prepare(std::size_t k, bool reportErrors) {
    cycle_ = &f().cycles[k];
    cycleIndex_ = k;
    if (cycle_->nodes.empty()) {
        if (reportErrors) report(Code::EmptyAnimatedCycle, "the animated cycle has no node");
        return Prep::Reported;
    }
    indexLabels();
    if (!resolveNodes()) return Prep::Cascade;
    bool ok = true;
    for (std::size_t i = 0; i < w_.nodes.size(); ++i)
        ok = nodeLinks(static_cast<std::int32_t>(i), reportErrors) && ok;  // every node reported
    return ok ? Prep::Ok : Prep::Reported;
}

// Labels are usually small and dense (1..n): a direct table then, a sorted list otherwise.
void FaceChecker::indexLabels() {
    const auto& src = cycle_->nodes;
    const std::size_t n = src.size();
    NodeLabel maxLabel = 0;
    for (const auto& x : src) maxLabel = std::max(maxLabel, x.label);
    w_.useDense = maxLabel < 4 * n + 64;
    if (w_.useDense) {
        w_.dense.assign(static_cast<std::size_t>(maxLabel) + 1, 0);
        for (std::uint32_t i = 0; i < n; ++i) w_.dense[src[i].label] = i + 1;
    } else {
        w_.sorted.clear();
        for (std::uint32_t i = 0; i < n; ++i) w_.sorted.emplace_back(src[i].label, i);
        std::sort(w_.sorted.begin(), w_.sorted.end());
    }
}

// Each node's cell, kind, time span and links as node indexes. False when a node's cell does
// not resolve or is broken: the reference rules report it, and this face is not checked.
bool FaceChecker::resolveNodes() {
    const auto& src = cycle_->nodes;
    w_.nodes.resize(src.size());
    const Layer& l = ctx_.layer;
    for (std::size_t i = 0; i < src.size(); ++i) {
        const AnimatedCycleNode& s = src[i];
        NodeInfo& d = w_.nodes[i];
        auto r = ctx_.lookup(
            s.cell, {CellKind::KeyVertex, CellKind::KeyEdge, CellKind::InbetweenVertex, CellKind::InbetweenEdge});
        if (!r || ctx_.broken(*r)) return false;
        auto span = timeSpan(l, ctx_.index, *r);
        if (!span) return false;
        d.ref = *r;
        d.cell = s.cell;
        d.first = span->first;
        d.last = span->last;
        d.forward = s.orientation != Orientation::Backward;
        switch (r->kind) {
            case CellKind::KeyVertex: d.kind = NodeKind::KeyVertex; break;
            case CellKind::KeyEdge:
                d.kind = l.keyEdges[r->index].closed ? NodeKind::KeyClosedEdge : NodeKind::KeyOpenEdge;
                break;
            case CellKind::InbetweenVertex: d.kind = NodeKind::InbetweenVertex; break;
            default:
                d.kind =
                    l.inbetweenEdges[r->index].closed ? NodeKind::InbetweenClosedEdge : NodeKind::InbetweenOpenEdge;
        }
        d.previous = w_.find(s.previous);
        d.next = w_.find(s.next);
        d.before = w_.find(s.before);
        d.after = w_.find(s.after);
    }
    return true;
}

// The rules of one node that need no time: spatial links not null, an orientation exactly on
// edge nodes, and (AC5, AC6) temporal links that join a key node and an inbetween node that
// meet in time. Every broken rule is reported (with reportErrors), not only the first.
bool FaceChecker::nodeLinks(std::int32_t i, bool reportErrors) {
    const AnimatedCycleNode& s = cycle_->nodes[static_cast<std::size_t>(i)];
    const NodeInfo& d = w_.nodes[static_cast<std::size_t>(i)];
    bool ok = true;
    if (d.previous == kNone || d.next == kNone) {
        if (reportErrors)
            report(Code::NullSpatialLink,
                   "node " + label(i) + " has a null " + (d.next == kNone ? "next" : "previous") + " link", {d.cell});
        ok = false;
    }
    bool vertex = isVertex(d.kind);
    if (vertex != (s.orientation == Orientation::None)) {
        if (reportErrors)
            report(Code::NodeOrientation,
                   "node " + label(i) +
                       (vertex ? " is a vertex node but has an orientation"
                               : " is an edge node but has no orientation (+ or -)"),
                   {d.cell});
        ok = false;
    }
    for (bool beforeSide : {true, false}) {
        std::int32_t m = beforeSide ? d.before : d.after;
        if (m == kNone) continue;
        const NodeInfo& o = w_.nodes[static_cast<std::size_t>(m)];
        bool good;
        if (isKeyNode(d.kind)) good = !isKeyNode(o.kind) && (beforeSide ? o.last == d.first : o.first == d.first);
        else good = isKeyNode(o.kind) && (beforeSide ? o.first == d.first : o.first == d.last);
        if (good) continue;
        if (reportErrors)
            report(Code::BadTemporalLink,
                   "node " + label(i) + " (cell " + std::to_string(d.cell) + ", time " + num(d.first) +
                       (isKeyNode(d.kind) ? "" : " to " + num(d.last)) + ") has " + (beforeSide ? "before" : "after") +
                       " = node " + label(m) + " (cell " + std::to_string(o.cell) + ", time " + num(o.first) +
                       (isKeyNode(o.kind) ? "" : " to " + num(o.last)) +
                       "); a temporal link must join a key node and an inbetween node that " +
                       (beforeSide ? "ends" : "starts") + " at the key node's time",
                   {d.cell, o.cell});
        ok = false;
    }
    return ok;
}

// The cycle's before and after times: where the before (after) chain from n0 ends. The walks
// terminate because prepare() checked that every temporal link moves strictly in time; the
// step bound is a second guard.
std::pair<double, double> FaceChecker::cycleSpan() const {
    std::size_t n = w_.nodes.size();
    std::int32_t b = 0, a = 0;
    for (std::size_t s = 0; s < n && w_.nodes[static_cast<std::size_t>(b)].before != kNone; ++s)
        b = w_.nodes[static_cast<std::size_t>(b)].before;
    for (std::size_t s = 0; s < n && w_.nodes[static_cast<std::size_t>(a)].after != kNone; ++s)
        a = w_.nodes[static_cast<std::size_t>(a)].after;
    return {w_.nodes[static_cast<std::size_t>(b)].first, w_.nodes[static_cast<std::size_t>(a)].last};
}

bool FaceChecker::faceTimes() {
    const InbetweenFace& face = f();
    const Layer& l = ctx_.layer;
    std::optional<double> side[2];
    bool ok = true;
    for (int s = 0; s < 2; ++s) {
        const auto& ids = s == 0 ? face.beforeFaces : face.afterFaces;
        for (Id id : ids) {
            auto r = ctx_.lookup(id, {CellKind::KeyFace});
            if (!r || ctx_.broken(*r)) return false;
            double t = l.keyFaces[r->index].time;
            if (!side[s]) {
                side[s] = t;
            } else if (t != *side[s]) {
                ctx_.report(Code::FaceTimeMismatch, face_,
                            std::string(s == 0 ? "before" : "after") + " face " + std::to_string(id) + " is at time " +
                                num(t) + ", but " + std::to_string(ids.front()) + " at time " + num(*side[s]),
                            {ids.front(), id}, t);
                ok = false;
            }
        }
    }
    for (std::size_t k = 0; k < face.cycles.size(); ++k) {
        Prep p = prepare(k, true);
        if (p == Prep::Cascade) return false;
        if (p == Prep::Reported) {
            ok = false;
            continue;
        }
        auto [b, a] = cycleSpan();
        double got[2] = {b, a};
        for (int s = 0; s < 2; ++s) {
            if (!side[s]) {
                side[s] = got[s];
            } else if (got[s] != *side[s]) {
                report(Code::FaceTimeMismatch,
                       std::string("the animated cycle ") + (s == 0 ? "starts" : "ends") + " at time " + num(got[s]) +
                           ", but the face " + (s == 0 ? "starts" : "ends") + " at time " + num(*side[s]),
                       {}, got[s]);
                ok = false;
            }
        }
    }
    if (!ok) return false;
    if (!side[0] || !side[1]) {
        ctx_.report(Code::FaceNoTime, face_,
                    std::string("the face has no ") + (!side[0] ? "before" : "after") +
                        " face and no animated cycle, so its " + (!side[0] ? "before" : "after") +
                        " time is undefined");
        return false;
    }
    tb_ = *side[0];
    ta_ = *side[1];
    if (!(tb_ < ta_)) {
        ctx_.report(Code::TimeOrder, face_,
                    "the face's before time " + num(tb_) + " is not earlier than its after time " + num(ta_), {}, tb_);
        return false;
    }
    return true;
}

bool FaceChecker::boundaryContains(const NodeInfo& n, bool beforeSide, Id cell) const {
    const Layer& l = ctx_.layer;
    if (n.ref.kind == CellKind::InbetweenVertex) {
        const InbetweenVertex& v = l.inbetweenVertices[n.ref.index];
        return (beforeSide ? v.before : v.after) == cell;
    }
    const InbetweenEdge& e = l.inbetweenEdges[n.ref.index];
    if (e.closed) {
        const Cycle& c = beforeSide ? e.beforeCycle : e.afterCycle;
        return chainContains(ctx_, c.halfedges, c.vertex, cell);
    }
    const Path& p = beforeSide ? e.beforePath : e.afterPath;
    return chainContains(ctx_, p.halfedges, p.vertex, cell);
}

// AC4, AC7, AC8 (prepare() has already checked AC5, AC6, AC10 and orientations).
bool FaceChecker::nodeRules() {
    bool ok = true;
    std::size_t n = w_.nodes.size();
    for (std::size_t i = 0; i < n; ++i) {
        const NodeInfo& d = w_.nodes[i];
        auto ii = static_cast<std::int32_t>(i);
        bool key = isKeyNode(d.kind);
        bool inside = key ? tb_ < d.first && d.first < ta_ : tb_ <= d.first && d.last <= ta_;
        if (!inside) {
            report(Code::NodeOutsideFace,
                   "node " + label(ii) + " (cell " + std::to_string(d.cell) + ") at time " + num(d.first) +
                       (key ? "" : " to " + num(d.last)) + " is not inside the face's life (" + num(tb_) + ", " +
                       num(ta_) + ")",
                   {d.cell});
            ok = false;
            continue;
        }
        if (d.before == kNone && (key || d.first != tb_)) {
            report(Code::MissingTemporalLink,
                   "node " + label(ii) + " (cell " + std::to_string(d.cell) +
                       ") has no before link, but it starts at " + num(d.first) + ", after the face's before time " +
                       num(tb_),
                   {d.cell}, d.first);
            ok = false;
        }
        if (d.after == kNone && (key || d.last != ta_)) {
            report(Code::MissingTemporalLink,
                   "node " + label(ii) + " (cell " + std::to_string(d.cell) + ") has no after link, but it ends at " +
                       num(d.last) + ", before the face's after time " + num(ta_),
                   {d.cell}, d.last);
            ok = false;
        }
        for (bool beforeSide : {true, false}) {
            std::int32_t m = beforeSide ? d.before : d.after;
            if (m == kNone) continue;
            const NodeInfo& o = w_.nodes[static_cast<std::size_t>(m)];
            // The inbetween cell of the pair must hold the key cell on the side they meet.
            bool good = key ? boundaryContains(o, !beforeSide, d.cell) : boundaryContains(d, beforeSide, o.cell);
            if (good) continue;
            report(Code::TemporalLinkBoundary,
                   "node " + label(ii) + " (cell " + std::to_string(d.cell) + ") has " +
                       (beforeSide ? "before" : "after") + " = node " + label(m) + " (cell " + std::to_string(o.cell) +
                       "), which is not on the " + (key == beforeSide ? "after" : "before") + " boundary of cell " +
                       std::to_string(key ? o.cell : d.cell),
                   {d.cell, o.cell});
            ok = false;
        }
    }
    return ok;
}

bool FaceChecker::walk(std::int32_t from, bool forward, double t, std::int32_t& out) const {
    std::int32_t m = from;
    for (std::size_t steps = 0; m != kNone && steps <= w_.nodes.size(); ++steps) {
        if (w_.exists(m, t)) {
            out = m;
            return true;
        }
        const NodeInfo& x = w_.nodes[static_cast<std::size_t>(m)];
        m = forward ? x.after : x.before;
    }
    return false;
}

// The vertex cell at the start (end) of an oriented open edge node at time t; 0 when none.
Id FaceChecker::vertexAt(const NodeInfo& n, bool atEnd, double t) const {
    const Layer& l = ctx_.layer;
    bool endSide = atEnd == n.forward;  // the edge's own end side after orientation
    if (n.kind == NodeKind::KeyOpenEdge) {
        const KeyEdge& e = l.keyEdges[n.ref.index];
        return endSide ? e.end : e.start;
    }
    const InbetweenEdge& e = l.inbetweenEdges[n.ref.index];
    const AnimatedVertex& av = endSide ? e.end : e.start;
    for (Id id : av.vertices) {
        auto r = ctx_.lookup(id, {CellKind::InbetweenVertex});
        if (!r) return 0;
        auto s = timeSpan(l, ctx_.index, *r);
        if (!s) return 0;
        if (s->first < t && t < s->last) return id;
        if (t == s->last) return l.inbetweenVertices[r->index].after;
    }
    return 0;
}

// The per-time rules at t, in order; the first that fails is reported and ends the check
// (the later rules read what the earlier ones established).
bool FaceChecker::checkAt(double t) {
    if (!linksAt(t) || !oneOrbit(t)) return false;
    std::size_t closed = 0, vertices = 0;
    if (!kindAt(t, closed, vertices)) return false;
    if (closed != 0 || vertices == w_.alive.size()) return true;  // no open edge: nothing to join
    return continuousAt(t);
}

// The nodes that exist at t, and next_t and previous_t of each (following after and before
// links from next and previous until a node that exists).
bool FaceChecker::linksAt(double t) {
    const auto n = static_cast<std::int32_t>(w_.nodes.size());
    w_.alive.clear();
    for (std::int32_t i = 0; i < n; ++i)
        if (w_.exists(i, t)) w_.alive.push_back(i);
    if (w_.alive.empty()) {
        report(Code::CycleOrbit, "no node exists at time " + num(t), {}, t);
        return false;
    }
    w_.nextT.resize(static_cast<std::size_t>(n));
    w_.prevT.resize(static_cast<std::size_t>(n));
    for (std::int32_t i : w_.alive) {
        const NodeInfo& d = w_.nodes[static_cast<std::size_t>(i)];
        auto ui = static_cast<std::size_t>(i);
        for (bool forward : {true, false}) {
            std::int32_t& out = forward ? w_.nextT[ui] : w_.prevT[ui];
            if (walk(forward ? d.next : d.previous, forward, t, out)) continue;
            report(Code::SpatialLinkAtTime,
                   "at time " + num(t) + ", following " + (forward ? "after" : "before") + " links from the " +
                       (forward ? "next" : "previous") + " of node " + label(i) + " (cell " + std::to_string(d.cell) +
                       ") reaches no node that exists at that time",
                   {d.cell}, t);
            return false;
        }
    }
    return true;
}

// Exactly one orbit: from one existing node, next_t returns to it after visiting each once;
// and previous_t is its inverse.
bool FaceChecker::oneOrbit(double t) {
    w_.stamp.resize(w_.nodes.size());
    if (++w_.epoch == 0) {  // the stamps wrapped: start them again
        std::fill(w_.stamp.begin(), w_.stamp.end(), 0);
        w_.epoch = 1;
    }
    std::int32_t start = w_.alive.front(), cur = start;
    std::size_t count = 0;
    do {
        if (w_.stamp[static_cast<std::size_t>(cur)] == w_.epoch) break;
        w_.stamp[static_cast<std::size_t>(cur)] = w_.epoch;
        cur = w_.nextT[static_cast<std::size_t>(cur)];
        ++count;
    } while (cur != start);
    if (cur != start || count != w_.alive.size()) {
        report(Code::CycleOrbit,
               "at time " + num(t) + ", " + std::to_string(w_.alive.size()) + " nodes exist but next_t from node " +
                   label(start) + (cur != start ? " never returns to it" : " returns after " + std::to_string(count)),
               {w_.nodes[static_cast<std::size_t>(start)].cell}, t);
        return false;
    }
    for (std::int32_t i : w_.alive) {
        std::int32_t nx = w_.nextT[static_cast<std::size_t>(i)];
        if (w_.prevT[static_cast<std::size_t>(nx)] == i) continue;
        report(Code::PreviousNotInverse,
               "at time " + num(t) + ", next_t of node " + label(i) + " is node " + label(nx) +
                   ", whose previous_t is node " + label(w_.prevT[static_cast<std::size_t>(nx)]),
               {w_.nodes[static_cast<std::size_t>(nx)].cell}, t);
        return false;
    }
    return true;
}

// AC18: the kind of the cycle at t; counts the closed-edge and vertex nodes that exist.
bool FaceChecker::kindAt(double t, std::size_t& closed, std::size_t& vertices) {
    for (std::int32_t i : w_.alive) {
        NodeKind k = w_.nodes[static_cast<std::size_t>(i)].kind;
        closed += isClosed(k);
        vertices += isVertex(k);
    }
    const NodeInfo& s = w_.nodes[static_cast<std::size_t>(w_.alive.front())];
    bool kindOk;
    if (w_.alive.size() == 1 && vertices == 1) {
        kindOk = true;  // Steiner vertex
    } else if (closed == w_.alive.size()) {
        kindOk = true;
        for (std::int32_t i : w_.alive) {
            const NodeInfo& x = w_.nodes[static_cast<std::size_t>(i)];
            kindOk &= x.cell == s.cell && x.forward == s.forward;
        }
    } else if (closed == 0) {
        kindOk = true;
        for (std::int32_t i : w_.alive)
            kindOk &= isVertex(w_.nodes[static_cast<std::size_t>(i)].kind) !=
                      isVertex(w_.nodes[static_cast<std::size_t>(w_.nextT[static_cast<std::size_t>(i)])].kind);
    } else {
        kindOk = false;
    }
    if (kindOk) return true;
    report(Code::BadCycleKind,
           "at time " + num(t) + ", the " + std::to_string(w_.alive.size()) +
               " existing nodes are neither one Steiner vertex, nor one closed halfedge repeated, nor alternating "
               "vertex and open-edge nodes",
           {s.cell}, t);
    return false;
}

// AC19: each edge node starts at the vertex node before it and ends at the one after it.
bool FaceChecker::continuousAt(double t) {
    for (std::int32_t i : w_.alive) {
        const NodeInfo& e = w_.nodes[static_cast<std::size_t>(i)];
        if (isVertex(e.kind)) continue;
        for (bool atEnd : {true, false}) {
            const NodeInfo& v = w_.nodes[static_cast<std::size_t>(atEnd ? w_.nextT[static_cast<std::size_t>(i)]
                                                                        : w_.prevT[static_cast<std::size_t>(i)])];
            Id want = vertexAt(e, atEnd, t);
            if (want == v.cell) continue;
            report(Code::SpatialDiscontinuity,
                   "at time " + num(t) + ", node " + label(i) + " (edge " + std::to_string(e.cell) +
                       (e.forward ? "+" : "-") + ") " + (atEnd ? "ends" : "starts") + " at vertex " +
                       std::to_string(want) + ", but its " + (atEnd ? "next" : "previous") + " node is vertex " +
                       std::to_string(v.cell),
                   {e.cell, v.cell}, t);
            return false;
        }
    }
    return true;
}

bool FaceChecker::perTime() {
    w_.times.clear();
    w_.times.push_back(tb_);
    w_.times.push_back(ta_);
    for (const NodeInfo& d : w_.nodes) {
        w_.times.push_back(d.first);
        w_.times.push_back(d.last);
    }
    std::sort(w_.times.begin(), w_.times.end());
    w_.times.erase(std::unique(w_.times.begin(), w_.times.end()), w_.times.end());
    for (std::size_t i = 0; i + 1 < w_.times.size(); ++i) {
        double a = w_.times[i], b = w_.times[i + 1];
        if (a < tb_ || b > ta_) continue;
        double mid = a + (b - a) / 2;
        if (a < mid && mid < b && !checkAt(mid)) return false;
        if (b < ta_ && !checkAt(b)) return false;
    }
    return true;
}

void FaceChecker::run() {
    if (ctx_.broken(face_)) return;
    if (!faceTimes()) {
        ctx_.markBroken(face_);
        return;
    }
    bool ok = true;
    for (std::size_t k = 0; k < f().cycles.size(); ++k) {
        // faceTimes() prepared every cycle in order, so a lone cycle is still in the scratch
        // space; with several, each must be prepared again (the scratch holds only the last).
        if (f().cycles.size() != 1 && prepare(k, false) != Prep::Ok) return;
        if (!nodeRules() || !perTime()) ok = false;
    }
    if (!ok) ctx_.markBroken(face_);
}

}  // namespace

// A face reads the broken flags of key faces and of its nodes' cells, and marks only itself.
void checkAnimatedCycles(LayerContext& ctx) {
    runRules(ctx, {{ctx.layer.inbetweenFaces.size(), [](LayerContext& range, std::uint32_t begin, std::uint32_t end) {
                        CycleWork work;
                        for (std::uint32_t i = begin; i < end; ++i)
                            FaceChecker(range, work, CellRef{CellKind::InbetweenFace, i}).run();
                    }}});
}

}  // namespace vac::detail
