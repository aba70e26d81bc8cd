// SPDX-License-Identifier: MIT
// Time rules (spec/invariants.md 11.5): key edges at their vertices' time, key-face cycles at
// the face's time, t1 < t2 everywhere, the before/after times of inbetween faces.
#include <gtest/gtest.h>

#include "validate_rules_util.hpp"

using namespace vac;
using test::codes;
using test::codesOf;

namespace {
std::string kv(int id, const char* t, const char* pos = "0 0") {
    return "<key-vertex id=\"" + std::to_string(id) + "\" time=\"" + t + "\" position=\"" + pos + "\"/>\n";
}
std::string kce(int id, const char* t) {
    return "<key-closed-edge id=\"" + std::to_string(id) + "\" time=\"" + t + "\" curve=\"0,0,1 5,5,1 0,0,1\"/>\n";
}
}  // namespace

TEST(ValidateTime, KeyOpenEdgeAtItsVerticesTime) {
    std::string edge = "<key-open-edge id=\"3\" time=\"0\" start=\"1\" end=\"2\" curve=\"0,0,1 0,0,1\"/>\n";
    EXPECT_EQ(codesOf(kv(1, "0") + kv(2, "0") + edge), codes({}));
    EXPECT_EQ(codesOf(kv(1, "0.5") + kv(2, "0") + edge), codes({"EDGE_VERTEX_TIME"}));
    auto p = test::parseAndValidate(test::layerXml(kv(1, "0") + kv(2, "2") + edge));
    ASSERT_EQ(p.diags.items().size(), 1u);
    EXPECT_EQ(p.diags.items()[0].cells, (std::vector<Id>{3, 2}));
    EXPECT_EQ(p.diags.items()[0].time, 0.0);
    // Exact comparison: no tolerance on times (spec 4.1).
    EXPECT_EQ(codesOf(kv(1, "0") + kv(2, "1e-300") + edge), codes({"EDGE_VERTEX_TIME"}));
}

TEST(ValidateTime, KeyFaceCyclesAtTheFaceTime) {
    EXPECT_EQ(codesOf(kce(1, "3") + "<key-face id=\"2\" time=\"3\" cycles=\"[1+]\"/>\n"), codes({}));
    EXPECT_EQ(codesOf(kce(1, "3") + "<key-face id=\"2\" time=\"4\" cycles=\"[1+]\"/>\n"), codes({"FACE_CYCLE_TIME"}));
    EXPECT_EQ(codesOf(kv(1, "3") + "<key-face id=\"2\" time=\"4\" cycles=\"[1]\"/>\n"), codes({"FACE_CYCLE_TIME"}));
}

TEST(ValidateTime, BeforeStrictlyEarlierThanAfter) {
    EXPECT_EQ(codesOf(kv(1, "0") + kv(2, "1") + "<inbetween-vertex id=\"3\" before=\"1\" after=\"2\"/>\n"), codes({}));
    EXPECT_EQ(codesOf(kv(1, "1") + kv(2, "1") + "<inbetween-vertex id=\"3\" before=\"1\" after=\"2\"/>\n"),
              codes({"TIME_ORDER"}));
    EXPECT_EQ(codesOf(kce(1, "2") + kce(2, "1") + "<inbetween-closed-edge id=\"3\" before=\"[1+]\" after=\"[2+]\"/>\n"),
              codes({"TIME_ORDER"}));
    std::string ioe = kv(1, "2") + kv(2, "1") + "<inbetween-vertex id=\"3\" before=\"1\" after=\"2\"/>\n" +
                      "<inbetween-open-edge id=\"4\" before=\"1\" after=\"2\" start=\"3\" end=\"3\"/>\n";
    // Each cell is blamed for its own t1 < t2: the vertex and the edge whose paths are those
    // vertices; nothing else is reported about the edge (its animated vertex is broken).
    auto p = test::parseAndValidate(test::layerXml(ioe));
    ASSERT_EQ(test::codeNames(p.diags), codes({"TIME_ORDER", "TIME_ORDER"})) << test::dump(p.diags);
    EXPECT_EQ(p.diags.items()[0].cells.front(), 3u);
    EXPECT_EQ(p.diags.items()[1].cells.front(), 4u);
    EXPECT_EQ(p.diags.items()[0].time, 2.0);
}

TEST(ValidateTime, InbetweenFaceTimes) {
    std::string faces =
        kce(1, "0") + kce(2, "0") + kce(3, "10") + kce(4, "1") +
        "<key-face id=\"5\" time=\"0\" cycles=\"[1+]\"/>\n<key-face id=\"6\" time=\"0\" cycles=\"[2+]\"/>\n"
        "<key-face id=\"7\" time=\"10\" cycles=\"[3+]\"/>\n<key-face id=\"8\" time=\"1\" cycles=\"[4+]\"/>\n"
        "<inbetween-closed-edge id=\"9\" before=\"[1+]\" after=\"[3+]\"/>\n"
        "<inbetween-closed-edge id=\"10\" before=\"[4+]\" after=\"[3+]\"/>\n";
    auto face = [&](const char* b, const char* a, const char* cycles) {
        return codesOf(faces + "<inbetween-face id=\"20\" before=\"" + b + "\" after=\"" + a + "\" cycles=\"" + cycles +
                       "\"/>\n");
    };
    EXPECT_EQ(face("5 6", "7", ""), codes({}));
    EXPECT_EQ(face("5 6", "7", "[1:(9+,1,1,_,_)]"), codes({}));
    EXPECT_EQ(face("", "", "[1:(9+,1,1,_,_)]"), codes({}));  // times from the cycle
    EXPECT_EQ(face("5 8", "7", ""), codes({"FACE_TIME_MISMATCH"}));
    EXPECT_EQ(face("5", "7", "[1:(10+,1,1,_,_)]"), codes({"FACE_TIME_MISMATCH"}));  // cycle starts at 1
    EXPECT_EQ(face("", "7", ""), codes({"FACE_NO_TIME"}));
    EXPECT_EQ(face("5", "", ""), codes({"FACE_NO_TIME"}));
    EXPECT_EQ(face("7", "5", ""), codes({"TIME_ORDER"}));
}
