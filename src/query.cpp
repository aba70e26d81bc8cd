// SPDX-License-Identifier: MIT
#include "vac/query.hpp"

#include <algorithm>
#include <unordered_map>

namespace vac {

namespace {

std::uint64_t pack(CellRef r) { return (static_cast<std::uint64_t>(r.kind) << 32) | r.index; }
CellRef unpack(std::uint64_t v) {
    return CellRef{static_cast<CellKind>(v >> 32), static_cast<std::uint32_t>(v & 0xFFFFFFFFu)};
}
std::uint64_t mix(Id id) {
    std::uint64_t x = id * 0x9E3779B97F4A7C15ull;
    return x ^ (x >> 29);
}

std::optional<double> keyTime(const Layer& layer, const IdIndex& index, Id id, CellKind kind) {
    auto r = index.find(id);
    if (!r || r->kind != kind) return std::nullopt;
    switch (kind) {
        case CellKind::KeyVertex: return layer.keyVertices[r->index].time;
        case CellKind::KeyEdge: return layer.keyEdges[r->index].time;
        case CellKind::KeyFace: return layer.keyFaces[r->index].time;
        default: return std::nullopt;
    }
}

template <class P>
std::optional<double> chainTime(const Layer& layer, const IdIndex& index, const P& p) {
    if (p.isVertex()) return keyTime(layer, index, p.vertex, CellKind::KeyVertex);
    return keyTime(layer, index, p.halfedges.front().edge, CellKind::KeyEdge);
}

// Start (or end) time of a node's cell, used to derive an inbetween face's span.
std::optional<TimeSpan> nodeSpan(const Layer& layer, const IdIndex& index, Id cell) {
    auto r = index.find(cell);
    if (!r) return std::nullopt;
    if (r->kind == CellKind::KeyFace || r->kind == CellKind::InbetweenFace) return std::nullopt;
    return timeSpan(layer, index, *r);
}

// Follows before (or after) links from the starting node to the end of the chain; returns
// that node's span. Bounded by the node count, so malformed links cannot loop; O(N) with
// one label index per call.
std::optional<double> animatedCycleEnd(const Layer& layer, const IdIndex& index, const AnimatedCycle& cycle,
                                       bool before) {
    if (cycle.nodes.empty()) return std::nullopt;
    std::unordered_map<NodeLabel, std::size_t> byLabel;
    byLabel.reserve(cycle.nodes.size());
    for (std::size_t i = 0; i < cycle.nodes.size(); ++i) byLabel.emplace(cycle.nodes[i].label, i);
    const AnimatedCycleNode* n = &cycle.nodes.front();
    for (std::size_t steps = 0; steps <= cycle.nodes.size(); ++steps) {
        NodeLabel link = before ? n->before : n->after;
        if (link == kNullLabel) {
            auto s = nodeSpan(layer, index, n->cell);
            if (!s) return std::nullopt;
            return before ? s->first : s->last;
        }
        auto it = byLabel.find(link);
        if (it == byLabel.end()) return std::nullopt;
        n = &cycle.nodes[it->second];
    }
    return std::nullopt;
}

}  // namespace

IdIndex::IdIndex(const Layer& layer) {
    // Handles that name no cell are skipped (the validator reports them as BAD_DEPTH_ORDER).
    // The ids are read once (each read touches a cell) and kept for the insertion pass.
    Id maxId = 0;
    std::vector<Id> ids;
    ids.reserve(layer.order.size());
    for (CellRef r : layer.order)
        if (layer.contains(r)) {
            ids.push_back(layer.idOf(r));
            maxId = std::max(maxId, ids.back());
        }
    std::size_t n = layer.order.size();
    dense_ = static_cast<std::uint64_t>(maxId) < 4 * static_cast<std::uint64_t>(n) + 1024;
    if (dense_) {
        table_.assign(static_cast<std::size_t>(maxId) + 1, 0);
    } else {
        std::size_t cap = 16;
        while (cap < 2 * n) cap <<= 1;
        table_.assign(cap, 0);
        keys_.assign(cap, 0);
    }
    std::size_t k = 0;
    for (CellRef r : layer.order)
        if (layer.contains(r)) insert(ids[k++], r);
}

void IdIndex::insert(Id id, CellRef ref) {
    if (dense_) {
        if (table_[id] != 0) {
            duplicates_.emplace_back(id, ref);
            return;
        }
        table_[id] = pack(ref) + 1;
        return;
    }
    std::size_t mask = table_.size() - 1;
    for (std::size_t i = mix(id) & mask;; i = (i + 1) & mask) {
        if (table_[i] == 0) {
            table_[i] = pack(ref) + 1;
            keys_[i] = id;
            return;
        }
        if (keys_[i] == id) {
            duplicates_.emplace_back(id, ref);
            return;
        }
    }
}

std::optional<CellRef> IdIndex::findSparse(Id id) const {
    if (table_.empty()) return std::nullopt;
    std::size_t mask = table_.size() - 1;
    for (std::size_t i = mix(id) & mask;; i = (i + 1) & mask) {
        if (table_[i] == 0) return std::nullopt;
        if (keys_[i] == id) return unpack(table_[i] - 1);
    }
}

std::optional<TimeSpan> timeSpan(const Layer& layer, const IdIndex& index, CellRef ref) {
    switch (ref.kind) {
        case CellKind::KeyVertex: {
            double t = layer.keyVertices[ref.index].time;
            return TimeSpan{t, t};
        }
        case CellKind::KeyEdge: {
            double t = layer.keyEdges[ref.index].time;
            return TimeSpan{t, t};
        }
        case CellKind::KeyFace: {
            double t = layer.keyFaces[ref.index].time;
            return TimeSpan{t, t};
        }
        case CellKind::InbetweenVertex: {
            const auto& c = layer.inbetweenVertices[ref.index];
            auto a = keyTime(layer, index, c.before, CellKind::KeyVertex);
            auto b = keyTime(layer, index, c.after, CellKind::KeyVertex);
            if (!a || !b) return std::nullopt;
            return TimeSpan{*a, *b};
        }
        case CellKind::InbetweenEdge: {
            const auto& c = layer.inbetweenEdges[ref.index];
            auto a = c.closed ? chainTime(layer, index, c.beforeCycle) : chainTime(layer, index, c.beforePath);
            auto b = c.closed ? chainTime(layer, index, c.afterCycle) : chainTime(layer, index, c.afterPath);
            if (!a || !b) return std::nullopt;
            return TimeSpan{*a, *b};
        }
        case CellKind::InbetweenFace: {
            const auto& c = layer.inbetweenFaces[ref.index];
            std::optional<double> a, b;
            if (!c.beforeFaces.empty()) a = keyTime(layer, index, c.beforeFaces.front(), CellKind::KeyFace);
            else if (!c.cycles.empty()) a = animatedCycleEnd(layer, index, c.cycles.front(), true);
            if (!c.afterFaces.empty()) b = keyTime(layer, index, c.afterFaces.front(), CellKind::KeyFace);
            else if (!c.cycles.empty()) b = animatedCycleEnd(layer, index, c.cycles.front(), false);
            if (!a || !b) return std::nullopt;
            return TimeSpan{*a, *b};
        }
    }
    return std::nullopt;
}

bool existsAt(const Layer& layer, const IdIndex& index, CellRef ref, double t) {
    auto s = timeSpan(layer, index, ref);
    if (!s) return false;
    if (isKey(ref.kind)) return t == s->first;
    return s->first < t && t < s->last;
}

namespace {

// Direct references of a cell that resolve to a cell of an allowed kind.
void directRefs(const Layer& layer, const IdIndex& index, CellRef ref, std::vector<CellRef>& out) {
    forEachReference(layer, ref, [&](Id id, CellKindSet kinds) {
        if (std::optional<CellRef> r = index.find(id); r && (kinds & kindSet(r->kind))) out.push_back(*r);
    });
}

}  // namespace

std::vector<CellRef> boundary(const Layer& layer, const IdIndex& index, CellRef ref) {
    std::vector<CellRef> result, stack, refs;
    if (!isCellKind(ref.kind)) return result;  // names no cell
    PerKind<std::vector<bool>> seen;
    auto mark = [&](CellRef r) {
        auto& s = seen[r.kind];
        if (s.empty()) s.resize(layer.order.size() + 1, false);
        if (r.index >= s.size()) s.resize(r.index + 1, false);
        if (s[r.index]) return false;
        s[r.index] = true;
        return true;
    };
    mark(ref);
    stack.push_back(ref);
    while (!stack.empty()) {
        CellRef c = stack.back();
        stack.pop_back();
        refs.clear();
        directRefs(layer, index, c, refs);
        for (auto it = refs.rbegin(); it != refs.rend(); ++it) {
            if (!mark(*it)) continue;
            result.push_back(*it);
            stack.push_back(*it);
        }
    }
    return result;
}

StarIndex::StarIndex(const Layer& layer, const IdIndex& index) {
    for (CellKind k : kCellKinds) star_[k].resize(layer.count(k));
    for (CellRef r : layer.order)
        for (CellRef b : boundary(layer, index, r)) star_[b.kind][b.index].push_back(r);
}

const std::vector<CellRef>& StarIndex::star(CellRef ref) const {
    static const std::vector<CellRef> none;
    if (!isCellKind(ref.kind)) return none;
    const auto& v = star_[ref.kind];
    return ref.index < v.size() ? v[ref.index] : none;
}

std::vector<double> keyTimes(const Layer& layer) {
    std::vector<double> t;
    for (const auto& c : layer.keyVertices) t.push_back(c.time);
    for (const auto& c : layer.keyEdges) t.push_back(c.time);
    for (const auto& c : layer.keyFaces) t.push_back(c.time);
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
}

namespace {

// One flag per cell of each kind (indexed by CellKind), to see each handle once.
struct CellFlags {
    PerKind<std::vector<std::uint8_t>> seen;
    std::size_t total = 0;
    explicit CellFlags(const Layer& l) {
        for (CellKind k : kCellKinds) {
            seen[k].assign(l.count(k), 0);
            total += l.count(k);
        }
    }
    // True the first time a handle that names a cell is seen.
    bool first(const Layer& l, CellRef r) {
        if (!l.contains(r)) return false;
        auto& f = seen[r.kind][r.index];
        return !f && (f = 1);
    }
};

}  // namespace

DepthOrderProblem depthOrderProblem(const Layer& layer) {
    CellFlags flags(layer);
    for (CellRef r : layer.order)
        if (!flags.first(layer, r)) return DepthOrderProblem::BadOrRepeatedHandle;
    return layer.order.size() == flags.total ? DepthOrderProblem::None : DepthOrderProblem::WrongCount;
}

std::vector<CellRef> cellsInDepthOrder(const Layer& layer) {
    CellFlags flags(layer);
    std::vector<CellRef> out;
    out.reserve(flags.total);
    for (CellRef r : layer.order)
        if (flags.first(layer, r)) out.push_back(r);
    for (CellKind k : kCellKinds)
        for (std::uint32_t i = 0; i < flags.seen[k].size(); ++i)
            if (!flags.seen[k][i]) out.push_back(CellRef{k, i});
    return out;
}

std::vector<CellRef> cellsAt(const Layer& layer, const IdIndex& index, double t) {
    std::vector<CellRef> out;
    for (CellRef r : layer.order)
        if (existsAt(layer, index, r, t)) out.push_back(r);
    return out;
}

}  // namespace vac
