// SPDX-License-Identifier: MIT
// Validation on several threads (ValidateOptions::threads, spec 9.8): the report of every
// conformance file, and of generated documents with errors in every rule family, is the
// serial report byte for byte, for several thread counts and limits on the number of issues.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/gen.hpp"
#include "vac/io.hpp"
#include "vac/report.hpp"
#include "vac/validate.hpp"

using namespace vac;

namespace {

const unsigned kThreadCounts[] = {2, 3, 4, 8};

// Everything a report shows of one validation: the JSON report (issues, counts, truncation)
// and the text lines, then the summary.
std::string report(const Diagnostics& d, const ValidateSummary& s) {
    FileReport f;
    f.file = "f";
    f.format = "xml";
    f.readable = true;
    f.diagnostics = &d;
    std::string out = reportJson({f});
    for (const Diagnostic& x : d.items()) out += formatDiagnostic("f", x) + "\n";
    out += std::to_string(s.errors) + " " + std::to_string(s.warnings) + " " + std::to_string(s.readerErrors) + " " +
           std::to_string(d.dropped()) + "\n";
    return out;
}

// Validates `doc` on top of what `read` already holds (the reader's diagnostics).
std::string validated(const Document& doc, const Diagnostics& read, const SourceMap* map, unsigned threads,
                      ValidateOptions options = {}) {
    Diagnostics d = read;
    options.threads = threads;
    ValidateSummary s = validate(doc, options, d, map);
    return report(d, s);
}

// The serial report and the report of every thread count agree; returns the serial one.
std::string expectSameOnEveryThreadCount(const Document& doc, const Diagnostics& read, const SourceMap* map,
                                         const std::string& what, const ValidateOptions& options = {}) {
    std::string serial = validated(doc, read, map, 1, options);
    for (unsigned t : kThreadCounts)
        EXPECT_EQ(validated(doc, read, map, t, options), serial) << what << ", " << t << " threads";
    EXPECT_EQ(validated(doc, read, map, 0, options), serial) << what << ", automatic thread count";
    return serial;
}

std::vector<std::string> conformanceFiles() {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(test::sourcePath("conformance"))) {
        std::string ext = e.path().extension().string();
        if (e.is_regular_file() && (ext == ".vac" || ext == ".vacb" || ext == ".vec"))
            files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// A generated document with errors for every rule family, made by changing cells picked by
// a seeded generator (the same on every platform: only the raw engine output is used).
Document broken(GenPreset preset, std::uint64_t seed, int changes) {
    GenOptions o;
    o.preset = preset;
    o.strokes = 24;
    o.faces = 10;
    o.keys = 4;
    o.events = 12;
    o.seed = seed;
    Document doc = generateDocument(o).document;
    Layer& l = doc.layers[0];
    std::mt19937_64 rng(seed);
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    for (int k = 0; k < changes; ++k) {
        switch (rng() % 14) {
            case 0: l.keyVertices[pick(l.keyVertices.size())].time += 0.5; break;
            case 1: l.keyVertices[pick(l.keyVertices.size())].position.x += 7; break;
            case 2: l.keyVertices[pick(l.keyVertices.size())].position.y = NAN; break;
            case 3: {
                KeyEdge& e = l.keyEdges[pick(l.keyEdges.size())];
                if (!e.closed) e.end = 987654321;
                break;
            }
            case 4: {
                KeyEdge& e = l.keyEdges[pick(l.keyEdges.size())];
                if (!e.curve.empty()) e.curve[pick(e.curve.size())].width = -1;
                if (!e.curve.empty()) e.curve.back().x += 3;
                break;
            }
            case 5: l.keyEdges[pick(l.keyEdges.size())].time += 1; break;
            case 6: {
                KeyFace& f = l.keyFaces[pick(l.keyFaces.size())];
                f.time += 0.25;
                for (Cycle& c : f.cycles)
                    if (!c.halfedges.empty()) c.halfedges.front().forward = !c.halfedges.front().forward;
                break;
            }
            case 7: {
                InbetweenVertex& v = l.inbetweenVertices[pick(l.inbetweenVertices.size())];
                std::swap(v.before, v.after);
                break;
            }
            case 8: {
                InbetweenEdge& e = l.inbetweenEdges[pick(l.inbetweenEdges.size())];
                if (!e.closed && !e.start.vertices.empty())
                    e.start.vertices.front() = l.inbetweenVertices[pick(l.inbetweenVertices.size())].id;
                else if (e.closed) e.beforeCycle.s0 = 1.5;
                break;
            }
            case 9: {
                InbetweenFace& f = l.inbetweenFaces[pick(l.inbetweenFaces.size())];
                if (!f.cycles.empty() && !f.cycles[0].nodes.empty()) {
                    auto& nodes = f.cycles[0].nodes;
                    nodes[pick(nodes.size())].next = nodes[pick(nodes.size())].label;
                }
                break;
            }
            case 10: {
                InbetweenFace& f = l.inbetweenFaces[pick(l.inbetweenFaces.size())];
                if (!f.cycles.empty() && f.cycles[0].nodes.size() > 1)
                    f.cycles[0].nodes[1].label = f.cycles[0].nodes[0].label;
                break;
            }
            case 11:
                l.inbetweenFaces[pick(l.inbetweenFaces.size())].afterFaces = {l.keyFaces[pick(l.keyFaces.size())].id};
                break;
            case 12: l.keyEdges[pick(l.keyEdges.size())].id = l.keyVertices[pick(l.keyVertices.size())].id; break;
            case 13: l.keyVertices[pick(l.keyVertices.size())].color.r = 300; break;
        }
    }
    return doc;
}

}  // namespace

TEST(ValidateParallel, EveryConformanceFileGetsTheSerialReport) {
    std::vector<std::string> files = conformanceFiles();
    ASSERT_GT(files.size(), 150u);
    std::size_t withIssues = 0;
    for (const std::string& f : files) {
        for (std::size_t maxIssues : {std::size_t{0}, std::size_t{1}, std::size_t{3}}) {
            DiagnosticsOptions o;
            o.maxIssues = maxIssues;
            Diagnostics read(o);
            ReadResult r = readDocumentFile(f, ReadOptions{}, read);
            if (!r.ok()) break;
            std::string serial = expectSameOnEveryThreadCount(r.document, read, &r.sourceMap, f);
            if (maxIssues == 0) withIssues += serial.find("\"issues\": []") == std::string::npos;
        }
    }
    EXPECT_GT(withIssues, 100u);  // the comparison covers reports with issues, not only empty ones
}

TEST(ValidateParallel, GeneratedDocumentsWithErrorsGetTheSerialReport) {
    std::vector<std::string> codes;
    for (GenPreset preset : {GenPreset::Long, GenPreset::Huge})
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            Document doc = broken(preset, seed, 40);
            std::string what = std::string(genPresetName(preset)) + " seed " + std::to_string(seed);
            ValidateOptions options;
            for (std::size_t maxIssues : {std::size_t{0}, std::size_t{7}}) {
                DiagnosticsOptions o;
                o.maxIssues = maxIssues;
                std::string serial = expectSameOnEveryThreadCount(doc, Diagnostics(o), nullptr, what, options);
                EXPECT_NE(serial.find("\"severity\": \"error\""), std::string::npos) << what;
                for (const CodeInfo& c : allCodes())
                    if (serial.find(std::string("\"") + c.name + "\"") != std::string::npos) codes.push_back(c.name);
            }
            options.geometry = false;
            expectSameOnEveryThreadCount(doc, Diagnostics(), nullptr, what + " without geometry", options);
        }
    std::sort(codes.begin(), codes.end());
    codes.erase(std::unique(codes.begin(), codes.end()), codes.end());
    std::string all;
    for (const std::string& c : codes) all += c + " ";
    EXPECT_GE(codes.size(), 12u) << all;  // errors of every rule family
}

// A valid generated document has an empty report on every thread count, and a layer large
// enough for the automatic count to use every core gives the serial report too.
TEST(ValidateParallel, LargeGeneratedDocuments) {
    GenOptions o;
    o.preset = GenPreset::Huge;
    o.strokes = 1200;
    o.faces = 400;
    Document doc = generateDocument(o).document;
    ASSERT_GT(doc.layers[0].cellCount(), 20000u);
    std::string serial = expectSameOnEveryThreadCount(doc, Diagnostics(), nullptr, "valid huge");
    EXPECT_NE(serial.find("\"issues\": []"), std::string::npos) << serial.substr(0, 2000);

    // Errors spread over the whole layer, in every range of cells.
    std::mt19937_64 rng(7);
    Layer& l = doc.layers[0];
    for (int k = 0; k < 300; ++k) {
        l.keyVertices[rng() % l.keyVertices.size()].position.x += 5;
        std::swap(l.inbetweenVertices[rng() % l.inbetweenVertices.size()].before,
                  l.inbetweenVertices[rng() % l.inbetweenVertices.size()].after);
    }
    expectSameOnEveryThreadCount(doc, Diagnostics(), nullptr, "broken huge");
    // A small limit: the first issues of the serial order are kept, the others counted.
    DiagnosticsOptions five;
    five.maxIssues = 5;
    std::string limited = expectSameOnEveryThreadCount(doc, Diagnostics(five), nullptr, "broken huge, 5 issues");
    EXPECT_NE(limited.find("\"truncated\": true"), std::string::npos) << limited.substr(0, 2000);
}

// Documents built in code get the document-level checks too (no source map).
TEST(ValidateParallel, DocumentChecksAndSeveralLayers) {
    Document doc = broken(GenPreset::Long, 5, 20);
    doc.layers.push_back(broken(GenPreset::Huge, 6, 20).layers[0]);
    doc.layers.push_back(doc.layers[0]);
    doc.layers[2].order.pop_back();  // BAD_DEPTH_ORDER: the layer is not checked further
    doc.playback = Playback{};
    doc.playback->fps = -1;
    std::string serial = expectSameOnEveryThreadCount(doc, Diagnostics(), nullptr, "three layers");
    EXPECT_NE(serial.find("BAD_DEPTH_ORDER"), std::string::npos);
    EXPECT_NE(serial.find("\"layer\": 1"), std::string::npos);
}
