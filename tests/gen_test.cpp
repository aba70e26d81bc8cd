// SPDX-License-Identifier: MIT
// The generator (include/vac/gen.hpp, tools/vac-gen): every generated document validates
// with zero errors and zero warnings, for several seeds, sizes and both presets; the same
// options give the same bytes; the events and local keyframes asked for are there.
//
// Besides vac::validate(), an independent checker below re-derives the paper's invariants
// (spec 3.5-3.8, 4.1) on the generated documents, so that the generator is held to the
// semantics even where the validator does not check them yet.
#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/gen.hpp"
#include "vac/query.hpp"
#include "vac/validate.hpp"
#include "vac/xml.hpp"

using namespace vac;

namespace {

/// Independent checks of what the paper requires; returns the problems found (empty = ok).
class SemanticCheck {
public:
    explicit SemanticCheck(const Layer& layer) : layer_(layer), index_(layer), keys_(keyTimes(layer)) {}

    std::vector<std::string> run() {
        for (const KeyEdge& e : layer_.keyEdges) keyEdge(e);
        for (const KeyFace& f : layer_.keyFaces)
            for (const Cycle& c : f.cycles) cycleAt(c, f.time, f.id);
        for (const InbetweenVertex& v : layer_.inbetweenVertices)
            if (!(time(v.before) < time(v.after))) fail(v.id, "inbetween vertex does not go forward in time");
        for (const InbetweenEdge& e : layer_.inbetweenEdges) inbetweenEdge(e);
        for (const InbetweenFace& f : layer_.inbetweenFaces) inbetweenFace(f);
        return problems_;
    }

private:
    const Layer& layer_;
    IdIndex index_;
    std::vector<double> keys_;
    std::vector<std::string> problems_;

    void fail(Id id, const std::string& what) {
        if (problems_.size() < 20) problems_.push_back("cell " + std::to_string(id) + ": " + what);
    }
    CellRef ref(Id id) {
        auto r = index_.find(id);
        if (!r) {
            fail(id, "unresolved");
            return CellRef{};
        }
        return *r;
    }
    double time(Id id) {
        auto s = timeSpan(layer_, index_, ref(id));
        return s ? s->first : -1e300;
    }
    const KeyVertex* keyVertex(Id id) {
        CellRef r = ref(id);
        return r.kind == CellKind::KeyVertex ? &layer_.keyVertices[r.index] : nullptr;
    }
    const KeyEdge* keyEdgeOf(Id id) {
        CellRef r = ref(id);
        return r.kind == CellKind::KeyEdge ? &layer_.keyEdges[r.index] : nullptr;
    }
    const InbetweenVertex* inbetweenVertex(Id id) {
        CellRef r = ref(id);
        return r.kind == CellKind::InbetweenVertex ? &layer_.inbetweenVertices[r.index] : nullptr;
    }

    void keyEdge(const KeyEdge& e) {
        if (e.curve.size() < 2) return fail(e.id, "curve too short");
        const Sample& a = e.curve.front();
        const Sample& b = e.curve.back();
        if (e.closed) {
            if (!(sameBits(a.x, b.x) && sameBits(a.y, b.y))) fail(e.id, "closed curve not closed");
            return;
        }
        const KeyVertex* s = keyVertex(e.start);
        const KeyVertex* t = keyVertex(e.end);
        if (!s || !t) return fail(e.id, "open edge ends are not key vertices");
        if (s->time != e.time || t->time != e.time) fail(e.id, "open edge ends at another time");
        if (!sameBits(a.x, s->position.x) || !sameBits(a.y, s->position.y) || !sameBits(b.x, t->position.x) ||
            !sameBits(b.y, t->position.y))
            fail(e.id, "curve does not end on its vertices");
    }

    // Start and end vertices of a halfedge; false when it is not an open key edge.
    bool ends(const Halfedge& h, Id& start, Id& end, double& t) {
        const KeyEdge* e = keyEdgeOf(h.edge);
        if (!e || e->closed) return false;
        start = h.forward ? e->start : e->end;
        end = h.forward ? e->end : e->start;
        t = e->time;
        return true;
    }

    // A path's end vertices and time (spec 3.5).
    bool path(const Path& p, Id owner, Id& start, Id& end, double& t) {
        if (p.isVertex()) {
            if (!keyVertex(p.vertex)) return false;
            start = end = p.vertex;
            t = time(p.vertex);
            return true;
        }
        Id prevEnd = 0;
        for (std::size_t i = 0; i < p.halfedges.size(); ++i) {
            Id s, e;
            double ti;
            if (!ends(p.halfedges[i], s, e, ti)) return false;
            if (i == 0) start = s, t = ti;
            else if (s != prevEnd || ti != t) fail(owner, "path is not a chain at one time");
            prevEnd = e;
        }
        end = prevEnd;
        return true;
    }

    void cycleAt(const Cycle& c, double t, Id owner) {
        if (c.isVertex()) {
            if (!keyVertex(c.vertex) || time(c.vertex) != t) fail(owner, "Steiner cycle not a key vertex at its time");
            return;
        }
        for (const Halfedge& h : c.halfedges) {
            const KeyEdge* e = keyEdgeOf(h.edge);
            if (!e || e->time != t) fail(owner, "cycle edge not a key edge at its time");
        }
        if (c.halfedges.size() == 1 && !keyEdgeOf(c.halfedges[0].edge)->closed)
            fail(owner, "one-halfedge cycle of an open edge");
    }

    // Animated vertex (spec 3.7): a chain from `from` to `to`.
    void animatedVertex(const AnimatedVertex& av, Id from, Id to, Id owner) {
        if (av.vertices.empty()) return fail(owner, "empty animated vertex");
        Id at = from;
        for (Id id : av.vertices) {
            const InbetweenVertex* v = inbetweenVertex(id);
            if (!v) return fail(owner, "animated vertex member is not an inbetween vertex");
            if (v->before != at) return fail(owner, "animated vertex is not a chain");
            at = v->after;
        }
        if (at != to) fail(owner, "animated vertex does not end at the path's vertex");
    }

    void inbetweenEdge(const InbetweenEdge& e) {
        if (e.closed) {
            double tb = e.beforeCycle.isVertex() ? time(e.beforeCycle.vertex) : time(e.beforeCycle.halfedges[0].edge);
            double ta = e.afterCycle.isVertex() ? time(e.afterCycle.vertex) : time(e.afterCycle.halfedges[0].edge);
            cycleAt(e.beforeCycle, tb, e.id);
            cycleAt(e.afterCycle, ta, e.id);
            if (!(tb < ta)) fail(e.id, "closed inbetween edge does not go forward in time");
            return;
        }
        Id bs, be, as, ae;
        double tb, ta;
        if (!path(e.beforePath, e.id, bs, be, tb) || !path(e.afterPath, e.id, as, ae, ta))
            return fail(e.id, "bad path");
        if (!(tb < ta)) fail(e.id, "open inbetween edge does not go forward in time");
        animatedVertex(e.start, bs, as, e.id);
        animatedVertex(e.end, be, ae, e.id);
    }

    // At every time of the face's life, the existing nodes of each cycle form one orbit of
    // next_t (spec 3.8; AC17 of the VPaint reference), made of one kind of cycle.
    void inbetweenFace(const InbetweenFace& f) {
        auto span = timeSpan(layer_, index_, ref(f.id));
        if (!span || !(span->first < span->last)) return fail(f.id, "inbetween face has no time span");
        for (Id k : f.beforeFaces)
            if (time(k) != span->first) fail(f.id, "before face at another time");
        for (Id k : f.afterFaces)
            if (time(k) != span->last) fail(f.id, "after face at another time");
        std::vector<double> times;
        const std::vector<double>& keys = keys_;
        auto first = std::lower_bound(keys.begin(), keys.end(), span->first) - keys.begin();
        for (std::size_t i = static_cast<std::size_t>(first); i < keys.size() && keys[i] < span->last; ++i) {
            if (keys[i] > span->first && keys[i] < span->last) times.push_back(keys[i]);
            double mid = i + 1 < keys.size() ? (keys[i] + keys[i + 1]) / 2 : keys[i];
            if (mid > span->first && mid < span->last) times.push_back(mid);
        }
        for (const AnimatedCycle& c : f.cycles)
            for (double t : times) orbitAt(f.id, c, t);
    }

    void orbitAt(Id face, const AnimatedCycle& c, double t) {
        std::map<NodeLabel, const AnimatedCycleNode*> byLabel;
        for (const auto& n : c.nodes) byLabel[n.label] = &n;
        auto exists = [&](const AnimatedCycleNode* n) { return existsAt(layer_, index_, ref(n->cell), t); };
        auto nextAt = [&](const AnimatedCycleNode* n) -> const AnimatedCycleNode* {
            const AnimatedCycleNode* m = byLabel.count(n->next) ? byLabel[n->next] : nullptr;
            for (std::size_t i = 0; m && !exists(m) && i <= c.nodes.size(); ++i)
                m = byLabel.count(m->after) ? byLabel[m->after] : nullptr;
            return m && exists(m) ? m : nullptr;
        };
        std::set<NodeLabel> alive;
        for (const auto& n : c.nodes)
            if (exists(&n)) alive.insert(n.label);
        if (alive.empty()) return fail(face, "no node of a cycle exists at t=" + std::to_string(t));
        const AnimatedCycleNode* start = byLabel[*alive.begin()];
        std::set<NodeLabel> orbit;
        const AnimatedCycleNode* n = start;
        do {
            if (!orbit.insert(n->label).second) return fail(face, "next_t does not come back to the start");
            n = nextAt(n);
        } while (n && n != start);
        if (!n || orbit != alive) fail(face, "existing nodes are not one orbit at t=" + std::to_string(t));
    }
};

struct Generated {
    Document doc;
    GenStats stats;
    std::string xml;
};

Generated generate(const GenOptions& o) {
    Generated g;
    EXPECT_EQ(checkGenOptions(o), "");
    GenResult r = generateDocument(o);
    EXPECT_TRUE(r.ok()) << r.error;
    g.doc = std::move(r.document);
    g.stats = r.stats;
    g.xml = vac::test::xmlOf(g.doc);
    return g;
}

// Reads the XML back and validates it; expects no diagnostic at all.
void expectValid(const Generated& g, const std::string& what) {
    auto p = test::parseAndValidate(g.xml);
    ASSERT_TRUE(p.result.ok()) << what;
    EXPECT_EQ(p.diags.items().size(), 0u) << what << "\n" << test::dump(p.diags);
    EXPECT_TRUE(p.result.document == g.doc) << what << ": the XML does not read back as the generated document";
    std::vector<std::string> problems = SemanticCheck(g.doc.layers.at(0)).run();
    EXPECT_TRUE(problems.empty()) << what << ": " << (problems.empty() ? "" : problems.front());
}

std::string name(const GenOptions& o) {
    return std::string(genPresetName(o.preset)) + " strokes=" + std::to_string(o.strokes) +
           " faces=" + std::to_string(o.faces) + " keys=" + std::to_string(o.keys) +
           " samples=" + std::to_string(o.samples) + " events=" + std::to_string(o.events) +
           " seed=" + std::to_string(o.seed);
}

}  // namespace

TEST(Gen, ValidForSeedsSizesAndPresets) {
    for (GenPreset preset : {GenPreset::Long, GenPreset::Huge})
        for (std::uint64_t seed : {1ull, 2ull, 3ull, 12345678901ull})
            for (std::uint32_t keys : {1u, 2u, 3u, 4u, 7u}) {
                GenOptions o;
                o.preset = preset;
                o.seed = seed;
                o.keys = keys;
                o.strokes = 12 + static_cast<std::uint32_t>(seed % 5) * 10;
                o.faces = 6 + keys;
                o.events = 12;
                o.samples = 2 + keys * 3;
                expectValid(generate(o), name(o));
            }
}

TEST(Gen, ValidAtALargerSize) {
    GenOptions o;
    o.strokes = 1500;
    o.faces = 400;
    o.events = 600;
    o.keys = 6;
    o.samples = 8;
    for (GenPreset preset : {GenPreset::Long, GenPreset::Huge}) {
        o.preset = preset;
        Generated g = generate(o);
        EXPECT_GT(g.xml.size(), 1000000u);
        expectValid(g, name(o));
    }
}

TEST(Gen, SameOptionsSameBytes) {
    GenOptions o;
    o.events = 30;
    std::string a = generate(o).xml;
    EXPECT_EQ(a, generate(o).xml);
    o.seed = 2;
    std::string b = generate(o).xml;
    EXPECT_NE(a, b);
    EXPECT_EQ(b, generate(o).xml);
    // A pinned digest catches generators that drift between platforms or versions.
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
    for (unsigned char c : a) h = (h ^ c) * 1099511628211ull;
    EXPECT_EQ(a.size(), 228631u);
    EXPECT_EQ(h, 3479277770250503048ull) << std::hex << h;
}

TEST(Gen, PlacesEveryEventAndLocalKeyframes) {
    GenOptions o;
    o.keys = 5;
    o.faces = 24;
    o.events = 60;
    Generated g = generate(o);
    for (int e = 0; e < kGenEventKinds; ++e)
        EXPECT_EQ(g.stats.events[e], 10u) << genEventName(static_cast<GenEvent>(e));
    EXPECT_GT(g.stats.localKeys, 20u);
    EXPECT_EQ(g.stats.cells, g.doc.cellCount());
    // The events show in the topology: a path that is a single vertex (grow), a path of two
    // halfedges (cut), a Steiner cycle growing into a closed edge (hole) and a closed edge
    // shrinking to one (shrink), inbetween vertices sharing a before (split) or an after
    // (merge) vertex, and animated vertices of several inbetween vertices (local keyframes).
    const Layer& l = g.doc.layers[0];
    int vertexPaths = 0, twoHalfedgePaths = 0, grows = 0, shrinks = 0, longAnimatedVertices = 0;
    for (const InbetweenEdge& e : l.inbetweenEdges) {
        if (e.closed) {
            grows += e.beforeCycle.isVertex() && !e.afterCycle.isVertex();
            shrinks += !e.beforeCycle.isVertex() && e.afterCycle.isVertex();
            continue;
        }
        vertexPaths += e.beforePath.isVertex();
        twoHalfedgePaths += e.afterPath.halfedges.size() == 2;
        longAnimatedVertices += e.start.vertices.size() > 1 || e.end.vertices.size() > 1;
    }
    std::map<Id, int> leaving, arriving;
    for (const InbetweenVertex& v : l.inbetweenVertices) ++leaving[v.before], ++arriving[v.after];
    int splits = 0, merges = 0;
    for (auto& [id, n] : leaving) splits += n >= 2;
    for (auto& [id, n] : arriving) merges += n >= 2;
    EXPECT_GE(vertexPaths, 10);
    EXPECT_GE(twoHalfedgePaths, 10);
    EXPECT_GE(grows, 10);
    EXPECT_GE(shrinks, 20);  // the outer closed edges, and the holes closing again
    EXPECT_GE(splits, 20);   // split pairs, and the growing edges
    EXPECT_GE(merges, 20);
    EXPECT_GE(longAnimatedVertices, 10);
    int multiNodeCycles = 0;
    for (const InbetweenFace& f : l.inbetweenFaces)
        for (const AnimatedCycle& c : f.cycles) multiNodeCycles += c.nodes.size() > 1;
    EXPECT_GE(multiNodeCycles, 5);
}

TEST(Gen, PresetsPlaceUnitsInTime) {
    GenOptions o;
    o.strokes = 400;
    o.faces = 100;
    o.events = 0;
    o.preset = GenPreset::Long;
    Generated lg = generate(o);
    o.preset = GenPreset::Huge;
    Generated hg = generate(o);
    const Layer& ll = lg.doc.layers[0];
    const Layer& hl = hg.doc.layers[0];
    IdIndex li(ll), hi(hl);
    double mid = hg.doc.playback->end / 2;
    // Huge: everything alive at once (one stroke edge or a face per unit at mid-time).
    EXPECT_GE(cellsAt(hl, hi, mid).size(), 500u);
    // Long: a long animation, far fewer cells alive at any time than in the file.
    EXPECT_GT(lg.doc.playback->end, 20 * hg.doc.playback->end);
    std::size_t most = 0;
    for (double t = 0; t <= lg.doc.playback->end; t += lg.doc.playback->end / 16)
        most = std::max(most, cellsAt(ll, li, t + 0.5).size());
    EXPECT_LT(most * 10, ll.cellCount());
    EXPECT_GT(most, 0u);
}

TEST(Gen, ScalesToATargetSize) {
    GenOptions o;
    auto xmlSize = [](const Document& d) { return static_cast<std::uint64_t>(vac::test::xmlOf(d).size()); };
    GenOptions s = scaleGenOptions(o, 3000000, xmlSize);
    std::uint64_t size = vac::test::xmlOf(generateDocument(s).document).size();
    EXPECT_GT(size, 2700000u);
    EXPECT_LT(size, 3300000u);
    EXPECT_NEAR(static_cast<double>(s.faces) / s.strokes, 16.0 / 64.0, 0.01);
}

TEST(Gen, RejectsUnusableOptions) {
    GenOptions o;
    o.samples = 1;
    EXPECT_NE(checkGenOptions(o), "");
    o = GenOptions{};
    o.keys = 0;
    EXPECT_NE(checkGenOptions(o), "");
    o = GenOptions{};
    o.strokes = GenBounds::maxUnits + 1;
    EXPECT_NE(checkGenOptions(o), "");
    o = GenOptions{};
    o.events = o.strokes + o.faces + 1;
    EXPECT_NE(checkGenOptions(o), "");
    EXPECT_EQ(checkGenOptions(GenOptions{}), "");
    EXPECT_EQ(parseGenPreset("huge"), GenPreset::Huge);
    EXPECT_EQ(parseGenPreset(genPresetName(GenPreset::Long)), GenPreset::Long);
    EXPECT_FALSE(parseGenPreset("wide"));
    // Options checkGenOptions() refuses give no document and the same message.
    GenOptions bad;
    bad.samples = 1;
    GenResult refused = generateDocument(bad);
    EXPECT_FALSE(refused.ok());
    EXPECT_EQ(refused.error, checkGenOptions(bad));
    EXPECT_TRUE(refused.document.layers.empty());
}

TEST(Gen, ToolWritesTheSameValidFileTwice) {
    std::string dir = std::string(VAC_BINARY_DIR) + "/tests";
    std::string a = dir + "/gen_a.vac", b = dir + "/gen_b.vac", out;
    std::string args = " --strokes 40 --faces 10 --keys 5 --samples 6 --events 18 --seed 9 --preset huge -o ";
    ASSERT_EQ(test::run(test::tool("vac-gen") + args + a, &out), 0) << out;
    ASSERT_EQ(test::run(test::tool("vac-gen") + args + b, &out), 0) << out;
    std::string text = test::readText(a);
    EXPECT_EQ(text, test::readText(b));
    EXPECT_EQ(test::run(test::tool("vac-validate") + " " + a, &out), 0) << out;
    GenOptions o;
    o.strokes = 40, o.faces = 10, o.keys = 5, o.samples = 6, o.events = 18, o.seed = 9, o.preset = GenPreset::Huge;
    EXPECT_EQ(text, generate(o).xml);  // the tool writes what the library generates
    EXPECT_EQ(test::run(test::tool("vac-gen") + " --samples 1 -o " + a, &out), 2);
    EXPECT_NE(out.find("samples"), std::string::npos) << out;
    EXPECT_EQ(test::run(test::tool("vac-gen") + " --strokes x -o " + a, &out), 2);
    std::remove(a.c_str());
    std::remove(b.c_str());
}

TEST(Gen, SemanticCheckFindsBrokenDocuments) {
    GenOptions o;
    o.keys = 4;
    Generated g = generate(o);
    ASSERT_TRUE(SemanticCheck(g.doc.layers[0]).run().empty());
    {  // an animated vertex that no longer ends at its path's vertex
        Document d = g.doc;
        for (InbetweenEdge& e : d.layers[0].inbetweenEdges)
            if (!e.closed) {
                e.end = e.start;
                break;
            }
        EXPECT_FALSE(SemanticCheck(d.layers[0]).run().empty());
    }
    {  // an animated cycle whose chain in time is cut: some times have no node
        Document d = g.doc;
        bool cut = false;
        for (InbetweenFace& f : d.layers[0].inbetweenFaces)
            for (AnimatedCycle& c : f.cycles)
                if (!cut && c.nodes.size() >= 3) {
                    c.nodes.erase(c.nodes.begin() + 1);
                    c.nodes[0].after = kNullLabel;
                    cut = true;
                }
        ASSERT_TRUE(cut);
        EXPECT_FALSE(SemanticCheck(d.layers[0]).run().empty());
    }
    {  // a curve that does not end on its vertex
        Document d = g.doc;
        for (KeyEdge& e : d.layers[0].keyEdges)
            if (!e.closed) {
                e.curve.back().x += 1;
                break;
            }
        EXPECT_FALSE(SemanticCheck(d.layers[0]).run().empty());
    }
}
