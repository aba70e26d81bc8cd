// SPDX-License-Identifier: MIT
// Animated-cycle rules (spec/invariants.md 11.6): static node rules, and the per-time rules
// checked exactly at every time where the structure can change.
#include <chrono>

#include <gtest/gtest.h>

#include "validate/context.hpp"
#include "validate_rules_util.hpp"
#include "vac/io.hpp"

using namespace vac;
using test::codes;

namespace {

std::string figure6() { return test::readText(test::sourcePath("conformance/valid/figure6.vac")); }

std::vector<std::string> codesOfDoc(const std::string& doc) {
    return test::codeNames(test::parseAndValidate(doc).diags);
}

// Closed edges 1 (t0), 2 (t5), 3 (t10); inbetween closed edges 4: 1->2, 5: 2->3, 6: 1->3;
// key faces 10 (t0) and 11 (t10); inbetween face 20 with the given cycles.
std::string disc(const std::string& cycles, const std::string& extra = "") {
    std::string c = "0,0,1 5,5,1 0,0,1";
    return test::layerXml(
        "<key-closed-edge id=\"1\" time=\"0\" curve=\"" + c + "\"/>\n<key-closed-edge id=\"2\" time=\"5\" curve=\"" +
        c + "\"/>\n<key-closed-edge id=\"3\" time=\"10\" curve=\"" + c + "\"/>\n" +
        "<inbetween-closed-edge id=\"4\" before=\"[1+]\" after=\"[2+]\"/>\n"
        "<inbetween-closed-edge id=\"5\" before=\"[2+]\" after=\"[3+]\"/>\n"
        "<inbetween-closed-edge id=\"6\" before=\"[1+]\" after=\"[3+]\"/>\n"
        "<key-face id=\"10\" time=\"0\" cycles=\"[1+]\"/>\n<key-face id=\"11\" time=\"10\" cycles=\"[3+]\"/>\n" +
        extra + "<inbetween-face id=\"20\" before=\"10\" after=\"11\" cycles=\"" + cycles + "\"/>\n");
}

}  // namespace

TEST(ValidateAnimatedCycle, Figure6IsValid) { EXPECT_EQ(codesOfDoc(figure6()), codes({})); }

TEST(ValidateAnimatedCycle, Figure6Mutations) {
    struct Case {
        const char* from;
        const char* to;
        const char* code;
    };
    const Case cases[] = {
        {"12:(12+,10,11,4,8)", "12:(12+,10,_,4,8)", "NULL_SPATIAL_LINK"},
        {"12:(12+,10,11,4,8)", "12:(12,10,11,4,8)", "NODE_ORIENTATION"},
        {"4:(4,4,4,5,10)", "4:(4+,4,4,5,10)", "NODE_ORIENTATION"},
        {"12:(12+,10,11,4,8)", "12:(12+,10,11,4,_)", "MISSING_TEMPORAL_LINK"},
        {"12:(12+,10,11,4,8)", "12:(12+,10,11,4,22)", "BAD_TEMPORAL_LINK"},
        {"16:(16,17,18,22,29)", "16:(16,17,18,23,29)", "TEMPORAL_LINK_BOUNDARY"},  // 16 is not on 23's after path
        {"12:(12+,10,11,4,8)", "12:(12+,10,13,4,8)", "CYCLE_ORBIT"},
        {"11:(11,12,13,4,7)", "11:(11,11,13,4,7)", "PREVIOUS_NOT_INVERSE"},
        {"12:(12+,10,11,4,8)", "12:(12-,10,11,4,8)", "SPATIAL_DISCONTINUITY"},
        {"17:(17+,14,16,22,31)", "17:(17+,14,16,22,26)", "BAD_TEMPORAL_LINK"},
        {"43:(43+,41,39,27,_)", "43:(43+,41,40,27,_)", "SPATIAL_LINK_AT_TIME"},  // no before chain to (40,45)
    };
    std::string doc = figure6();
    for (const Case& c : cases) {
        auto p = test::parseAndValidate(test::replaceOnce(doc, c.from, c.to));
        EXPECT_EQ(test::codeNames(p.diags), codes({c.code})) << c.from << " -> " << c.to << "\n" << test::dump(p.diags);
        for (const Diagnostic& d : p.diags.items()) EXPECT_EQ(d.cells.front(), 46u);
    }
}

TEST(ValidateAnimatedCycle, KindsAtEachTime) {
    EXPECT_EQ(codesOfDoc(disc("[1:(6+,1,1,_,_)]")), codes({}));
    EXPECT_EQ(codesOfDoc(disc("[1:(4+,1,1,_,2) 2:(2+,2,2,1,3) 3:(5+,3,3,2,_)]")), codes({}));
    EXPECT_EQ(codesOfDoc(disc("[1:(6+,2,2,_,_) 2:(6+,1,1,_,_)]")), codes({}));  // a closed halfedge twice
    EXPECT_EQ(codesOfDoc(disc("[1:(6+,2,2,_,_) 2:(6-,1,1,_,_)]")), codes({"BAD_CYCLE_KIND"}));
    EXPECT_EQ(codesOfDoc(disc("[1:(6+,1,1,_,_) 2:(6+,2,2,_,_)]")), codes({"CYCLE_ORBIT"}));  // two orbits
}

TEST(ValidateAnimatedCycle, PerTimeChecksAreExactNotSampled) {
    // Node 2 lives on (5, 5.001) only, and its next is wrong there: a checker sampling at
    // quarter frames would miss it.
    std::string c = "0,0,1 5,5,1 0,0,1";
    std::string extra = "<key-closed-edge id=\"30\" time=\"5.001\" curve=\"" + c + "\"/>\n" +
                        "<inbetween-closed-edge id=\"31\" before=\"[2+]\" after=\"[30+]\"/>\n"
                        "<inbetween-closed-edge id=\"32\" before=\"[30+]\" after=\"[3+]\"/>\n";
    std::string good = "[1:(4+,1,1,_,2) 2:(2+,2,2,1,3) 3:(31+,3,3,2,4) 4:(30+,4,4,3,5) 5:(32+,5,5,4,_)]";
    EXPECT_EQ(codesOfDoc(disc(good, extra)), codes({}));
    std::string bad = "[1:(4+,1,1,_,2) 2:(2+,2,2,1,3) 3:(31+,3,4,2,4) 4:(30+,4,4,3,5) 5:(32+,5,5,4,_)]";
    auto p = test::parseAndValidate(disc(bad, extra));
    ASSERT_EQ(test::codeNames(p.diags), codes({"SPATIAL_LINK_AT_TIME"})) << test::dump(p.diags);
    ASSERT_TRUE(p.diags.items()[0].time.has_value());
    EXPECT_GT(*p.diags.items()[0].time, 5.0);
    EXPECT_LT(*p.diags.items()[0].time, 5.001);
}

TEST(ValidateAnimatedCycle, HostileLinksAreReportedQuickly) {
    // Temporal links that loop, spatial links that never return: reported, never a hang.
    EXPECT_EQ(codesOfDoc(disc("[1:(4+,1,1,2,2) 2:(5+,2,2,1,1)]")), codes({"BAD_TEMPORAL_LINK"}));
    EXPECT_EQ(codesOfDoc(disc("[1:(6+,2,2,_,_) 2:(6+,3,3,_,_) 3:(6+,2,2,_,_)]")), codes({"CYCLE_ORBIT"}));
    // A big cycle whose next links all point at node 0 except one: linear per time.
    std::string nodes = "[";
    const int n = 20000;
    for (int i = 0; i < n; ++i)
        nodes += std::to_string(i) + ":(6+," + std::to_string((i + n - 1) % n) + "," +
                 std::to_string(i == n - 1 ? 5 : (i + 1) % n) + ",_,_) ";
    nodes += "]";
    auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(codesOfDoc(disc(nodes)), codes({"CYCLE_ORBIT"}));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0);
}

TEST(ValidateAnimatedCycle, SparseLabelsAndRepeatedCells) {
    EXPECT_EQ(codesOfDoc(disc("[2000000000:(6+,7,7,_,_) 7:(6+,2000000000,2000000000,_,_)]")), codes({}));
}

TEST(ValidateAnimatedCycle, StaticRuleCodes) {
    EXPECT_EQ(codesOfDoc(disc("[]")), codes({"EMPTY_ANIMATED_CYCLE"}));
    EXPECT_EQ(codesOfDoc(disc("[1:(6+,_,1,_,_)]")), codes({"NULL_SPATIAL_LINK"}));
    EXPECT_EQ(codesOfDoc(disc("[1:(6+,1,1,_,2) 2:(3+,2,2,1,_)]")), codes({"NODE_OUTSIDE_FACE"}));
    EXPECT_EQ(codesOfDoc(disc("[3:(5+,3,3,2,_) 2:(2+,2,2,1,3) 1:(4+,1,1,_,_)]")), codes({"MISSING_TEMPORAL_LINK"}));
    // The time of a per-time diagnostic is where it fails; static ones have none.
    auto p = test::parseAndValidate(disc("[1:(6+,2,2,_,_) 2:(6+,1,1,_,_) 3:(6+,3,3,_,_)]"));
    ASSERT_EQ(p.diags.items().size(), 1u);
    EXPECT_EQ(p.diags.items()[0].time, 5.0);
}

TEST(ValidateAnimatedCycle, EveryCycleOfAFaceIsChecked) {
    // A face with several animated cycles: a defect in any one of them is reported once, on
    // that cycle (fuzz/regressions/vec/face-orbit-open-between-key-times.vec: the last cycle
    // was skipped, and another checked twice, so only the 6.14 walk saw its open orbit).
    const std::string good = "[1:(6+,1,1,_,_)]";
    struct Bad {
        const char* cycle;
        const char* code;
    };
    const Bad bads[] = {
        {"[1:(4+,1,2,_,2) 2:(2+,2,2,1,3) 3:(5+,3,3,2,_)]", "SPATIAL_LINK_AT_TIME"},  // 11.6.2
        {"[1:(6+,1,1,_,2) 2:(3+,2,2,1,_)]", "NODE_OUTSIDE_FACE"},                    // 11.6.1
    };
    for (const Bad& bad : bads)
        for (std::size_t n = 1; n <= 3; ++n)
            for (std::size_t at = 0; at < n; ++at) {
                std::string cycles;
                for (std::size_t k = 0; k < n; ++k)
                    cycles += (k ? " " : "") + (k == at ? std::string(bad.cycle) : good);
                auto p = test::parseAndValidate(disc(cycles));
                ASSERT_EQ(test::codeNames(p.diags), codes({bad.code})) << cycles << "\n" << test::dump(p.diags);
                const Diagnostic& d = p.diags.items()[0];
                EXPECT_EQ(d.count, 1u) << cycles;
                EXPECT_NE(d.message.find("animated cycle " + std::to_string(at) + ":"), std::string::npos)
                    << cycles << "\n"
                    << d.message;
            }
}

TEST(ValidateAnimatedCycle, TopologyAndEvaluationAgreeOnTheFuzzedTorus) {
    // The reproducer itself: its second animated cycle has node 29 (inbetween edge 34 on
    // (7, 14)) whose next is a key vertex at t=14. 11.6.2 reports it; the 6.14 walk, run
    // alone, rejects the same cycle (FACE_CYCLE_UNDEFINED), so the two tiers agree.
    Diagnostics d;
    ReadResult r = readDocumentFile(
        test::sourcePath("fuzz/regressions/vec/face-orbit-open-between-key-times-wellformed.vec"), ReadOptions{}, d);
    ASSERT_TRUE(r.ok()) << test::dump(d);
    validate(r.document, ValidateOptions{}, d, &r.sourceMap);
    std::vector<std::string> errors;
    for (const Diagnostic& x : d.items())
        if (x.severity == Severity::Error) {
            errors.push_back(codeInfo(x.code).name);
            EXPECT_NE(x.message.find("animated cycle 1: at time 10.5"), std::string::npos) << x.message;
        }
    EXPECT_EQ(errors, codes({"SPATIAL_LINK_AT_TIME"})) << test::dump(d);
    Diagnostics alone;
    const ValidateOptions options;  // the context keeps a reference
    detail::LayerContext ctx(r.document, 0, options, alone, nullptr);
    detail::checkEvaluatedGeometry(ctx);
    ASSERT_EQ(test::codeNames(alone), codes({"FACE_CYCLE_UNDEFINED"})) << test::dump(alone);
    // Both tiers number a face's cycles from 0, so they name the same cycle.
    EXPECT_NE(alone.items()[0].message.find("animated cycle 1 at t="), std::string::npos) << alone.items()[0].message;
}
