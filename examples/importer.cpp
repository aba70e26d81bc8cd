// SPDX-License-Identifier: MIT
// An importer as an animation tool would write one: it reads a .vac file (XML or binary)
// or a VPaint .vec file, shows every problem with its location, walks the layers and their
// cells, and prints what a renderer draws at one time.
//   importer FILE [TIME]      (TIME defaults to the first key time)
// Exit status: 0 drawn, 1 the file is not a valid VAC, 2 unreadable or bad arguments.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <vac/io.hpp>
#include <vac/report.hpp>
#include <vac/slice.hpp>
#include <vac/validate.hpp>

namespace {

void printCellCounts(const vac::Layer& layer) {
    std::size_t counts[8] = {};
    for (vac::CellRef ref : layer.order) ++counts[static_cast<int>(layer.typeOf(ref))];
    for (int t = 0; t < 8; ++t) {
        if (counts[t] > 0) std::printf(" %zu %s", counts[t], vac::cellTypeName(static_cast<vac::CellType>(t)));
    }
    std::printf("\n");
}

void printColor(const vac::Color& c) { std::printf("rgba(%g,%g,%g,%g)", c.r, c.g, c.b, c.a); }

// A slice holds key cells only: at one time every vertex is a point, every edge a
// sampled curve with a width and every face a set of cycles, drawn back to front.
void printDrawing(const vac::Layer& slice) {
    for (vac::CellRef ref : slice.order) {
        switch (ref.kind) {
            case vac::CellKind::KeyVertex: {
                const vac::KeyVertex& v = slice.keyVertices[ref.index];
                std::printf("    vertex %u at (%g, %g)\n", v.id, v.position.x, v.position.y);
                break;
            }
            case vac::CellKind::KeyEdge: {
                const vac::KeyEdge& e = slice.keyEdges[ref.index];
                std::printf("    %s edge %u: %zu samples", e.closed ? "closed" : "open", e.id, e.curve.size());
                if (!e.curve.empty()) {
                    std::printf(" from (%g, %g) to (%g, %g), width %g", e.curve.front().x, e.curve.front().y,
                                e.curve.back().x, e.curve.back().y, e.curve.front().width);
                }
                std::printf(", ");
                printColor(e.color);
                std::printf("\n");
                break;
            }
            case vac::CellKind::KeyFace: {
                const vac::KeyFace& f = slice.keyFaces[ref.index];
                std::printf("    face %u: %zu cycles, ", f.id, f.cycles.size());
                printColor(f.color);
                std::printf("\n");
                break;
            }
            default: break;
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: importer FILE [TIME]\n");
        return 2;
    }
    const std::string path = argv[1];
    vac::Diagnostics diags;
    vac::Format format = vac::Format::Unknown;
    vac::ReadResult r = vac::readDocumentFile(path, {}, diags, &format);
    if (r.ok()) vac::validate(r.document, {}, diags, &r.sourceMap);
    for (const vac::Diagnostic& d : diags.items()) std::fprintf(stderr, "%s\n", vac::formatDiagnostic(path, d).c_str());
    if (!r.ok()) return 2;
    if (diags.hasErrors()) {
        std::fprintf(stderr, "%s: not a valid VAC, not drawn\n", path.c_str());
        return 1;
    }

    const vac::Document& doc = r.document;
    const vac::Statistics stats = vac::computeStatistics(doc);
    std::printf("%s: %s, %zu layers, %zu cells, %zu key times\n", path.c_str(), vac::formatName(format),
                doc.layers.size(), doc.cellCount(), stats.keyTimes.size());
    for (std::size_t i = 0; i < doc.layers.size(); ++i) {
        std::printf("layer %zu \"%s\":", i, doc.layers[i].name.c_str());
        printCellCounts(doc.layers[i]);
    }

    double t = stats.firstTime.value_or(0.0);
    if (argc == 3) {
        char* end = nullptr;
        t = std::strtod(argv[2], &end);
        if (end == argv[2] || *end != '\0') {
            std::fprintf(stderr, "importer: TIME must be a number\n");
            return 2;
        }
    }
    const vac::SliceResult s = vac::slice(doc, t);
    std::printf("at t=%g:\n", t);
    for (std::size_t i = 0; i < s.document.layers.size(); ++i) {
        std::printf("  layer %zu draws %zu cells\n", i, s.document.layers[i].cellCount());
        printDrawing(s.document.layers[i]);
    }
    return s.ok() ? 0 : 1;
}
