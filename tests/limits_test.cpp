// SPDX-License-Identifier: MIT
// Every resource limit has its own fatal code (spec 8, spec/invariants.md 11.8). The default
// limits are too large for conformance files except LIMIT_DEPTH and LIMIT_LAYERS; these tests
// lower each limit instead.
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "validate_rules_util.hpp"
#include "vac/io.hpp"
#include "vac/vpaint.hpp"
#include "vac/xml.hpp"

using namespace vac;

namespace {

std::vector<std::string> readWith(const std::string& text, void (*set)(Limits&)) {
    ReadOptions o;
    set(o.limits);
    Diagnostics d;
    ReadResult r = readXml(std::string_view(text), o, d);
    EXPECT_EQ(r.status, ReadStatus::LimitExceeded) << test::dump(d);
    return test::codeNames(d);
}

bool has(const std::vector<std::string>& v, const char* code) { return std::find(v.begin(), v.end(), code) != v.end(); }

}  // namespace

TEST(Limits, EachLimitHasItsCode) {
    std::string edge = test::layerXml("<key-closed-edge id=\"1\" time=\"0\" curve=\"0,0,1 1,1,1 0,0,1\"/>\n");
    EXPECT_TRUE(has(readWith(edge, [](Limits& l) { l.maxBytes = 20; }), "LIMIT_BYTES"));
    EXPECT_TRUE(has(readWith(edge, [](Limits& l) { l.maxSamplesPerCurve = 2; }), "LIMIT_SAMPLES"));
    EXPECT_TRUE(has(readWith("<vac version=\"1.0\"><layer/><layer/><layer/></vac>", [](Limits& l) { l.maxLayers = 2; }),
                    "LIMIT_LAYERS"));
    EXPECT_TRUE(has(readWith(test::layerXml("<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>"
                                            "<key-vertex id=\"2\" time=\"0\" position=\"0 0\"/>"),
                             [](Limits& l) { l.maxCells = 1; }),
                    "LIMIT_CELLS"));
    EXPECT_TRUE(has(readWith(test::layerXml("<key-face id=\"1\" time=\"0\" cycles=\"[2+ 3+ 4+ 5+]\"/>"),
                             [](Limits& l) { l.maxListLength = 3; }),
                    "LIMIT_CYCLE_LENGTH"));
    EXPECT_TRUE(has(
        readWith(test::layerXml("<inbetween-face id=\"1\" cycles=\"[1:(2+,1,1,_,_) 2:(2+,2,2,_,_) 3:(2+,3,3,_,_)]\"/>"),
                 [](Limits& l) { l.maxNodesPerCycle = 2; }),
        "LIMIT_NODES"));
    EXPECT_TRUE(has(readWith(test::layerXml("<key-vertex id=\"1\" time=\"0\" position=\"0 0\" note=\"" +
                                            std::string(100, 'x') + "\"/>"),
                             [](Limits& l) { l.maxStringBytes = 50; }),
                    "LIMIT_STRING"));
    EXPECT_TRUE(
        has(readWith(test::layerXml("<a><b><c><d/></c></b></a>"), [](Limits& l) { l.maxDepth = 3; }), "LIMIT_DEPTH"));
}

// The reader that finds a file too large says so in its status: what the caller's sink keeps
// (here LIMIT_BYTES is ignored) does not change it (spec 8).
TEST(Limits, OversizedFileIsLimitExceededEvenWhenItsCodeIsIgnored) {
    const std::string path = std::string(VAC_BINARY_DIR) + "/limits_test_oversized.vac";
    std::ofstream(path, std::ios::binary) << test::layerXml("<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>");
    ReadOptions o;
    o.limits.maxBytes = 20;
    DiagnosticsOptions quiet;
    quiet.ignore.push_back(Code::LimitBytes);
    for (int reader = 0; reader < 3; ++reader) {
        Diagnostics d(quiet);
        ReadResult r = reader == 0   ? readXmlFile(path, o, d)
                       : reader == 1 ? readDocumentFile(path, o, d)
                                     : readVecFile(path, o, d);
        EXPECT_EQ(r.status, ReadStatus::LimitExceeded) << "reader " << reader << ": " << test::dump(d);
        EXPECT_FALSE(d.has(Code::LimitBytes));
    }
    std::vector<char> bytes;
    Diagnostics d(quiet);
    EXPECT_EQ(readFile(path, bytes, 20, d), ReadStatus::LimitExceeded);
    EXPECT_EQ(readFile(path + ".absent", bytes, 20, d), ReadStatus::IoError);
    std::remove(path.c_str());
}
