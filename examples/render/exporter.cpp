// SPDX-License-Identifier: MIT
// An exporter: a keyframed drawing as a drawing tool holds it (strokes and filled regions with
// identities at key times) written as a .vac file. A ball with a hole moves right; the hole
// appears at the second key; a stroke under it appears at the second key and disappears at
// the third.
#include <cmath>
#include <cstdio>

#include "vac/animation.hpp"
#include "vac/io.hpp"

vac::KeyStroke circle(const char* id, double cx, double cy, double r) {
    vac::KeyStroke s;
    s.id = id;
    s.closed = true;
    for (int i = 0; i < 32; ++i) {
        double a = 2 * 3.14159265358979323846 * i / 32;
        s.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 2.0});
    }
    return s;
}

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: vac-keyframes OUT.vac\n");
        return 2;
    }
    std::vector<vac::KeyDrawing> keys(3);
    for (int k = 0; k < 3; ++k) {
        vac::KeyDrawing& d = keys[static_cast<std::size_t>(k)];
        d.time = 12.0 * k;
        double x = 100 + 80 * k;
        d.strokes.push_back(circle("ball", x, 100, 40));
        vac::KeyRegion fill;
        fill.id = "ball-fill";
        fill.boundary = {"ball"};
        fill.color = {230, 120, 40, 1};
        if (k >= 1) {
            d.strokes.push_back(circle("hole", x, 100, 12));
            fill.boundary.push_back("hole");
        }
        d.regions.push_back(fill);
        if (k == 1) d.strokes.push_back({"shadow", {{x - 40, 150, 1}, {x, 152, 4}, {x + 40, 150, 1}}, false, {}, {}});
    }
    vac::AnimationResult a = vac::buildAnimation(keys);
    if (!a.ok()) {
        std::fputs(vac::formatAnimationErrors(a.errors).c_str(), stderr);
        return 1;
    }
    vac::Document doc;
    doc.playback = vac::Playback{0, 24, 24, vac::PlayMode::Normal, false, {}};
    doc.canvas = vac::Canvas{0, 0, 400, 200, {}};
    doc.layers.push_back(std::move(a.layer));
    if (vac::WriteResult w = vac::writeDocumentFile(doc, argv[1], vac::WriteOptions{}); !w) {
        std::fprintf(stderr, "vac-keyframes: %s\n", w.message().c_str());
        return 2;
    }
    return 0;
}
