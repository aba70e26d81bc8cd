// SPDX-License-Identifier: MIT
// Every limit of chapter 8 fails at exactly limit + 1, wherever it is reached, in both
// encodings: one table, each row a document with `n` counted things, read with the limit at
// n (no LIMIT_* code) and at n - 1 (the row's code, fatal, status LimitExceeded).
#include <functional>

#include <gtest/gtest.h>

#include "validate_rules_util.hpp"
#include "vac/binary.hpp"
#include "vac/builder.hpp"
#include "vac/xml.hpp"

using namespace vac;

namespace {

struct Row {
    const char* what;
    Code code;
    std::function<Document(std::uint32_t n)> make;
    std::function<void(Limits&, std::uint64_t)> set;
    bool xml = true, binary = true;
};

Document oneLayer(const std::function<void(Layer&)>& fill) {
    Document d;
    d.layers.emplace_back();
    fill(d.layers.back());
    return d;
}

std::vector<Halfedge> halfedges(std::uint32_t n) {
    std::vector<Halfedge> hs;
    for (std::uint32_t k = 0; k < n; ++k) hs.push_back(forward(100 + k));
    return hs;
}

// A kept element nested `levels` deep: <x:e><x:e>...</x:e></x:e>.
std::string nested(std::uint32_t levels) {
    std::string s;
    for (std::uint32_t k = 0; k < levels; ++k) s += "<x:e>";
    for (std::uint32_t k = 0; k < levels; ++k) s += "</x:e>";
    return s;
}

std::vector<Row> rows() {
    auto depth = [](Limits& l, std::uint64_t v) { l.maxDepth = static_cast<std::uint32_t>(v); };
    auto list = [](Limits& l, std::uint64_t v) { l.maxListLength = v; };
    auto str = [](Limits& l, std::uint64_t v) { l.maxStringBytes = v; };
    return {
        {"layers", Code::LimitLayers,
         [](std::uint32_t n) {
             Document d;
             d.layers.resize(n);
             return d;
         },
         [](Limits& l, std::uint64_t v) { l.maxLayers = static_cast<std::uint32_t>(v); }},
        {"cells of a layer", Code::LimitCells,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) {
                 LayerBuilder b(l);
                 for (std::uint32_t k = 0; k < n; ++k) b.keyVertex(0, Vec2{0, 0});
             });
         },
         [](Limits& l, std::uint64_t v) { l.maxCells = v; }},
        {"samples of a curve", Code::LimitSamples,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) {
                 std::vector<Sample> c(n, Sample{1, 2, 3});
                 LayerBuilder(l).keyClosedEdge(0, c);
             });
         },
         [](Limits& l, std::uint64_t v) { l.maxSamplesPerCurve = v; }},
        {"halfedges of a face cycle", Code::LimitCycleLength,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) { LayerBuilder(l).keyFace(0, {halfedgeCycle(halfedges(n))}); });
         },
         list},
        {"cycles of a face", Code::LimitCycleLength,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) { LayerBuilder(l).keyFace(0, std::vector<Cycle>(n, steinerCycle(7))); });
         },
         list},
        {"halfedges of a path", Code::LimitCycleLength,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) {
                 LayerBuilder(l).inbetweenOpenEdge(halfedgePath(halfedges(n)), vertexPath(1), AnimatedVertex{{5}},
                                                   AnimatedVertex{{6}});
             });
         },
         list},
        {"inbetween vertices of an animated vertex", Code::LimitCycleLength,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) {
                 LayerBuilder(l).inbetweenOpenEdge(vertexPath(1), vertexPath(2), AnimatedVertex{std::vector<Id>(n, 5)},
                                                   AnimatedVertex{{6}});
             });
         },
         list},
        {"faces before an inbetween face", Code::LimitCycleLength,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) { LayerBuilder(l).inbetweenFace(std::vector<Id>(n, 3), {}, {}); });
         },
         list},
        {"animated cycles of a face", Code::LimitCycleLength,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) {
                 AnimatedCycleNode x;
                 x.label = 1;
                 x.cell = 4;
                 x.previous = x.next = 1;
                 LayerBuilder(l).inbetweenFace({}, {}, std::vector<AnimatedCycle>(n, AnimatedCycle{{x}}));
             });
         },
         list},
        {"nodes of an animated cycle", Code::LimitNodes,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) {
                 AnimatedCycle c;
                 for (std::uint32_t k = 0; k < n; ++k) {
                     AnimatedCycleNode x;
                     x.label = k;
                     x.cell = 4;
                     x.previous = x.next = k;
                     c.nodes.push_back(x);
                 }
                 LayerBuilder(l).inbetweenFace({}, {}, {c});
             });
         },
         [](Limits& l, std::uint64_t v) { l.maxNodesPerCycle = v; }},
        {"bytes of a layer name", Code::LimitString,
         [](std::uint32_t n) { return oneLayer([n](Layer& l) { l.name.assign(n, 'a'); }); }, str},
        {"bytes of a meta value", Code::LimitString,
         [](std::uint32_t n) {
             Document d;
             d.meta.push_back(MetaEntry{"k", std::string(n, 'v')});
             return d;
         },
         str},
        {"bytes of a kept attribute", Code::LimitString,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) {
                 LayerBuilder(l).keyVertex(0, Vec2{0, 0});
                 l.keyVertices[0].extras.attributes.push_back(ExtraAttribute{"x:note", std::string(n, 'n')});
             });
         },
         str},
        // Depth counted from <vac> = 1: a cell's kept child is at 4, a layer's at 3, the
        // document's at 2; n is the depth of the deepest element.
        {"nesting under a cell", Code::LimitDepth,
         [](std::uint32_t n) {
             return oneLayer([n](Layer& l) {
                 LayerBuilder(l).keyVertex(0, Vec2{0, 0});
                 l.keyVertices[0].extras.elements.push_back(nested(n - 3));
             });
         },
         depth},
        {"nesting under a layer", Code::LimitDepth,
         [](std::uint32_t n) { return oneLayer([n](Layer& l) { l.extras.elements.push_back(nested(n - 2)); }); },
         depth},
        {"nesting under the document", Code::LimitDepth,
         [](std::uint32_t n) {
             Document d;
             d.extras.elements.push_back(nested(n - 1));
             return d;
         },
         depth},
    };
}

ReadResult readWith(const std::string& bytes, bool binary, const Row& row, std::uint64_t limit, Diagnostics& d) {
    ReadOptions o;
    row.set(o.limits, limit);
    return binary ? readBinary(bytes, o, d) : readXml(std::string_view(bytes), o, d);
}

}  // namespace

TEST(LimitsExact, EachLimitFailsAtExactlyLimitPlusOne) {
    const std::uint32_t n = 6;  // the count in each document
    for (const Row& row : rows()) {
        Document doc = row.make(n);
        for (bool binary : {false, true}) {
            std::string bytes;
            ASSERT_TRUE(binary ? writeBinary(doc, WriteOptions{}, bytes).ok() : writeXml(doc, bytes).ok()) << row.what;
            SCOPED_TRACE(std::string(row.what) + (binary ? " (binary)" : " (XML)"));
            Diagnostics atLimit;
            ReadResult r = readWith(bytes, binary, row, n, atLimit);
            EXPECT_TRUE(r.ok()) << test::dump(atLimit);
            EXPECT_FALSE(atLimit.has(row.code)) << test::dump(atLimit);
            Diagnostics over;
            ReadResult s = readWith(bytes, binary, row, n - 1, over);
            EXPECT_EQ(s.status, ReadStatus::LimitExceeded) << test::dump(over);
            EXPECT_TRUE(over.has(row.code)) << test::dump(over);
            EXPECT_EQ(test::codeNames(over).size(), 1u) << "one answer per problem: " << test::dump(over);
        }
    }
}

// The byte limit counts the input as given (XML) and the container bytes or, compressed, the
// declared payload (binary).
TEST(LimitsExact, BytesAndCompressionRatio) {
    Document doc = oneLayer([](Layer& l) {
        LayerBuilder(l).keyClosedEdge(0, std::vector<Sample>(500, Sample{1, 2, 3}));
    });
    std::string xml;
    ASSERT_TRUE(writeXml(doc, xml).ok());
    for (std::uint64_t limit : {std::uint64_t{xml.size()}, std::uint64_t{xml.size() - 1}}) {
        ReadOptions o;
        o.limits.maxBytes = limit;
        Diagnostics d;
        ReadResult r = readXml(std::string_view(xml), o, d);
        EXPECT_EQ(d.has(Code::LimitBytes), limit < xml.size()) << limit;
        EXPECT_EQ(r.status == ReadStatus::LimitExceeded, limit < xml.size());
    }
    WriteOptions z;
    z.compress = true;
    std::string bin;
    ASSERT_TRUE(writeBinary(doc, z, bin).ok());
    Diagnostics probe;
    ASSERT_TRUE(readBinary(bin, ReadOptions{}, probe).ok());
    std::string plain;
    ASSERT_TRUE(writeBinary(doc, WriteOptions{}, plain).ok());
    const std::uint64_t payload = plain.size() - kBinaryHeaderSize, stored = bin.size() - kBinaryHeaderSize;
    ASSERT_GT(payload, 2 * stored);
    // The smallest ratio limit that holds: ceil(payload / stored).
    const std::uint64_t ratio = (payload + stored - 1) / stored;
    for (std::uint64_t limit : {ratio, ratio - 1}) {
        ReadOptions o;
        o.limits.maxCompressionRatio = limit;
        Diagnostics d;
        static_cast<void>(readBinary(bin, o, d));  // its diagnostics
        EXPECT_EQ(d.has(Code::LimitDecompressed), limit < ratio) << limit << " " << test::dump(d);
    }
    for (std::uint64_t limit : {payload, payload - 1}) {
        ReadOptions o;
        o.limits.maxBytes = limit;
        Diagnostics d;
        static_cast<void>(readBinary(bin, o, d));
        EXPECT_EQ(d.has(Code::LimitDecompressed) || d.has(Code::LimitBytes), limit < payload)
            << limit << " " << test::dump(d);
    }
    for (std::uint64_t limit : {std::uint64_t{plain.size()}, std::uint64_t{plain.size() - 1}}) {
        ReadOptions o;
        o.limits.maxBytes = limit;
        Diagnostics d;
        static_cast<void>(readBinary(plain, o, d));
        EXPECT_EQ(d.has(Code::LimitBytes), limit < plain.size()) << limit << " " << test::dump(d);
    }
}
