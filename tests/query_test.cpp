// SPDX-License-Identifier: MIT
// Queries on a layer (query.hpp) and the builder (builder.hpp).
#include <algorithm>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/builder.hpp"
#include "vac/query.hpp"
#include "vac/version.hpp"

using namespace vac;

namespace {

// A segment from t=0 to t=10 (inbetween vertices 7, 8 and inbetween edge 9), as in
// conformance/valid/inbetween-cells.vac.
const Layer& animatedLayer() {
    static auto p = test::parseXml(test::readText(test::sourcePath("conformance/valid/inbetween-cells.vac")));
    return p.result.document.layers.at(0);
}

CellRef ref(const IdIndex& index, Id id) {
    auto r = index.find(id);
    EXPECT_TRUE(r.has_value()) << "no cell " << id;
    return r.value_or(CellRef{});
}

}  // namespace

TEST(Query, FindsCellsByIdDenseAndSparse) {
    Layer l;
    LayerBuilder b(l);
    b.add(KeyVertex{5, 0, {}, {}, {}});
    b.add(KeyVertex{2000000000, 1, {}, {}, {}});  // sparse ids switch to hashing
    b.add(KeyVertex{5, 2, {}, {}, {}});           // duplicate
    IdIndex index(l);
    ASSERT_TRUE(index.find(5));
    EXPECT_EQ(index.find(5)->index, 0u);
    ASSERT_TRUE(index.find(2000000000));
    EXPECT_EQ(index.find(2000000000)->index, 1u);
    EXPECT_FALSE(index.find(6));
    ASSERT_EQ(index.duplicates().size(), 1u);
    EXPECT_EQ(index.duplicates()[0].second.index, 2u);
    EXPECT_EQ(b.nextId(), 2000000001u);
}

TEST(Query, TimeSpansAndExistence) {
    const Layer& l = animatedLayer();
    IdIndex index(l);
    auto span = timeSpan(l, index, ref(index, 9));
    ASSERT_TRUE(span);
    EXPECT_EQ(span->first, 0.0);
    EXPECT_EQ(span->last, 10.0);
    auto face = timeSpan(l, index, ref(index, 15));
    ASSERT_TRUE(face);
    EXPECT_EQ(face->first, 0.0);
    EXPECT_EQ(face->last, 10.0);
    // Key cells exist exactly at their time; inbetween cells on the open interval.
    EXPECT_TRUE(existsAt(l, index, ref(index, 1), 0.0));
    EXPECT_FALSE(existsAt(l, index, ref(index, 1), 1e-300));
    EXPECT_FALSE(existsAt(l, index, ref(index, 7), 0.0));
    EXPECT_TRUE(existsAt(l, index, ref(index, 7), 5.0));
    EXPECT_FALSE(existsAt(l, index, ref(index, 7), 10.0));
    EXPECT_EQ(keyTimes(l), (std::vector<double>{0.0, 10.0}));
    auto at5 = cellsAt(l, index, 5.0);
    std::vector<Id> ids;
    for (CellRef r : at5) ids.push_back(l.idOf(r));
    EXPECT_EQ(ids, (std::vector<Id>{15, 7, 8, 9, 12}));  // depth order
    EXPECT_EQ(cellsAt(l, index, 0.0).size(), 5u);        // faces 13, vertices 1, 2, edge 3, edge 10
}

TEST(Query, BoundaryAndStar) {
    const Layer& l = animatedLayer();
    IdIndex index(l);
    std::vector<Id> b;
    for (CellRef r : boundary(l, index, ref(index, 9))) b.push_back(l.idOf(r));
    // Paths (edges 3, 6 and their vertices) and animated vertices (7, 8 and theirs).
    std::sort(b.begin(), b.end());
    EXPECT_EQ(b, (std::vector<Id>{1, 2, 3, 4, 5, 6, 7, 8}));
    StarIndex star(l, index);
    std::vector<Id> s;
    for (CellRef r : star.star(ref(index, 1))) s.push_back(l.idOf(r));
    std::sort(s.begin(), s.end());
    EXPECT_EQ(s, (std::vector<Id>{3, 7, 9}));
    std::vector<Id> s10;
    for (CellRef r : star.star(ref(index, 10))) s10.push_back(l.idOf(r));
    std::sort(s10.begin(), s10.end());
    EXPECT_EQ(s10, (std::vector<Id>{12, 13, 15}));
}

TEST(Query, EachReferenceWithTheKindsItMayName) {
    const Layer& l = animatedLayer();
    IdIndex index(l);
    auto refs = [&](Id id) {
        std::vector<std::pair<Id, CellKindSet>> out;
        forEachReference(l, ref(index, id), [&](Id r, CellKindSet kinds) { out.emplace_back(r, kinds); });
        return out;
    };
    const CellKindSet kv = kindSet(CellKind::KeyVertex), ke = kindSet(CellKind::KeyEdge),
                      kf = kindSet(CellKind::KeyFace), iv = kindSet(CellKind::InbetweenVertex),
                      ie = kindSet(CellKind::InbetweenEdge);
    using Refs = std::vector<std::pair<Id, CellKindSet>>;
    EXPECT_EQ(refs(1), Refs{});                                                // a key vertex references nothing
    EXPECT_EQ(refs(3), (Refs{{1, kv}, {2, kv}}));                              // start, end
    EXPECT_EQ(refs(10), Refs{});                                               // a closed key edge neither
    EXPECT_EQ(refs(13), (Refs{{10, ke}}));                                     // its cycle's halfedge
    EXPECT_EQ(refs(7), (Refs{{1, kv}, {4, kv}}));                              // before, after
    EXPECT_EQ(refs(9), (Refs{{3, ke}, {6, ke}, {7, iv}, {8, iv}}));            // paths, then animated vertices
    EXPECT_EQ(refs(12), (Refs{{10, ke}, {11, ke}}));                           // before and after cycles
    EXPECT_EQ(refs(15), (Refs{{13, kf}, {14, kf}, {12, kv | ke | iv | ie}}));  // faces, then nodes
    // A handle that names no cell references nothing.
    bool called = false;
    forEachReference(l, CellRef{CellKind::KeyEdge, 99}, [&](Id, CellKindSet) { called = true; });
    EXPECT_FALSE(called);
}

TEST(Version, LibraryAndFormatVersions) {
    EXPECT_EQ(std::string(libraryVersion()), VAC_VERSION_STRING);
    EXPECT_EQ(VAC_VERSION, VAC_VERSION_MAJOR * 10000 + VAC_VERSION_MINOR * 100 + VAC_VERSION_PATCH);
    EXPECT_EQ(VAC_FORMAT_VERSION_MAJOR, 1);
    EXPECT_EQ(VAC_FORMAT_VERSION_MINOR, 0);
    Document d;
    EXPECT_EQ(d.versionMajor, 1u);
    EXPECT_EQ(d.versionMinor, 0u);
}
