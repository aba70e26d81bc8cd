// SPDX-License-Identifier: MIT
// An importer: what a player or a host application draws for every frame of a .vac file.
// Each drawable is handed to draw calls of the host's renderer (here: printed).
#include <cstdio>

#include "vac/io.hpp"
#include "vac/render.hpp"
#include "vac/validate.hpp"

// The host renderer's calls, for the example.
void fillPolygons(const std::vector<std::vector<vac::Vec2>>& rings, const char* rule, const vac::Color& c) {
    std::size_t points = 0;
    for (const auto& r : rings) points += r.size();
    std::printf("  fill %zu rings (%zu points) %s rgba(%g,%g,%g,%g)\n", rings.size(), points, rule, c.r, c.g, c.b, c.a);
}

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: vac-play FILE.vac\n");
        return 2;
    }
    vac::Diagnostics diags(vac::DiagnosticsOptions{});
    vac::ReadResult in = vac::readDocumentFile(argv[1], vac::ReadOptions{}, diags);
    if (!in.ok() || vac::validate(in.document, vac::ValidateOptions{}, diags, &in.sourceMap).errors > 0) {
        for (const vac::Diagnostic& d : diags.items()) std::fprintf(stderr, "%s: %s\n", argv[1], d.message.c_str());
        return 1;
    }
    vac::FrameBuilder frames(in.document);  // evaluators built once
    vac::Frame frame;                       // storage reused from frame to frame
    for (double t : frames.playbackTimes()) {
        frames.frameAt(t, frame);
        std::printf("frame t=%g: %zu drawables\n", t, frame.drawables.size());
        for (const vac::Drawable& d : frame.drawables) {
            if (d.kind == vac::DrawableKind::Stroke) fillPolygons(d.stroke.outline, "nonzero", d.color);
            else
                fillPolygons(d.face.rings, d.face.winding == vac::WindingRule::EvenOdd ? "evenodd" : "nonzero",
                             d.color);
        }
    }
    return 0;
}
