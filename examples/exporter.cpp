// SPDX-License-Identifier: MIT
// An exporter as an animation tool would write one: it builds a small animation in code
// with vac::LayerBuilder, checks it with the validator, writes it in the XML and in the
// binary encoding, and reads both files back to check that nothing was lost.
// The animation has a topological event: at t=0 there is one point; between t=0 and t=1 it
// splits in two and a stroke grows out of it between the two halves (an inbetween edge
// whose "before" is a single vertex).
//   exporter OUT_DIR          (writes OUT_DIR/split.vac and OUT_DIR/split.vacb)
// Exit status: 0 written and read back identical, 1 otherwise.
#include <cstdio>
#include <string>

#include <vac/builder.hpp>
#include <vac/io.hpp>
#include <vac/report.hpp>
#include <vac/validate.hpp>

namespace {

vac::Document buildAnimation() {
    vac::Document doc;
    doc.playback = vac::Playback{};
    doc.playback->end = 1.0;
    doc.layers.emplace_back();
    doc.layers[0].name = "stroke";
    vac::LayerBuilder b(doc, 0);
    const vac::Color red{220, 30, 30, 1};

    const vac::Id point = b.keyVertex(0.0, {0, 0});
    const vac::Id left = b.keyVertex(1.0, {-50, 0});
    const vac::Id right = b.keyVertex(1.0, {50, 10});
    const vac::Id stroke = b.keyOpenEdge(1.0, left, right, {{-50, 0, 4}, {0, -20, 6}, {50, 10, 4}}, red);
    const vac::Id toLeft = b.inbetweenVertex(point, left);
    const vac::Id toRight = b.inbetweenVertex(point, right);
    b.inbetweenOpenEdge(vac::vertexPath(point), vac::halfedgePath({vac::forward(stroke)}),
                        vac::AnimatedVertex{{toLeft}}, vac::AnimatedVertex{{toRight}}, red);
    return doc;
}

bool writeAndReadBack(const vac::Document& doc, const std::string& path, vac::Format format) {
    vac::WriteOptions options;
    options.format = format;
    if (vac::WriteResult w = vac::writeDocumentFile(doc, path, options); !w) {
        std::fprintf(stderr, "%s: not written: %s\n", path.c_str(), w.message().c_str());
        return false;
    }
    vac::Diagnostics diags;
    vac::Format detected = vac::Format::Unknown;
    vac::ReadResult r = vac::readDocumentFile(path, {}, diags, &detected);
    for (const vac::Diagnostic& d : diags.items()) std::fprintf(stderr, "%s\n", vac::formatDiagnostic(path, d).c_str());
    const bool same = r.ok() && detected == format && r.document == doc;
    std::printf("%s: %s, read back %s\n", path.c_str(), vac::formatName(detected), same ? "identical" : "DIFFERENT");
    return same;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: exporter OUT_DIR\n");
        return 2;
    }
    const std::string dir = argv[1];
    const vac::Document doc = buildAnimation();

    vac::Diagnostics diags;
    const vac::ValidateSummary summary = vac::validate(doc, {}, diags);
    for (const vac::Diagnostic& d : diags.items())
        std::fprintf(stderr, "%s\n", vac::formatDiagnostic("(built)", d).c_str());
    std::printf("built %zu cells: %llu errors, %llu warnings\n", doc.cellCount(),
                static_cast<unsigned long long>(summary.errors), static_cast<unsigned long long>(summary.warnings));
    if (!summary.valid()) return 1;

    const bool xml = writeAndReadBack(doc, dir + "/split.vac", vac::Format::Xml);
    const bool binary = writeAndReadBack(doc, dir + "/split.vacb", vac::Format::Binary);
    return xml && binary ? 0 : 1;
}
