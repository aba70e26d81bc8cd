// SPDX-License-Identifier: MIT
// Validation throughput on a large generated layer (issue 3: target 5 M cells/s). The
// document is built in memory, so only vac::validate() is timed. Each unit is a square
// moving over one time step: 8 key vertices, 8 key open edges, 2 key faces, 4 inbetween
// vertices, 4 inbetween open edges and an inbetween face whose animated cycle has 8 nodes.
#include <benchmark/benchmark.h>

#include "vac/builder.hpp"
#include "vac/validate.hpp"

namespace {

vac::Document squares(int units) {
    using namespace vac;
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc, 0);
    for (int u = 0; u < units; ++u) {
        double x = (u % 1000) * 20.0, y = (u / 1000) * 20.0;
        Id v[2][4], e[2][4], f[2];
        for (int k = 0; k < 2; ++k) {
            double t = k, dx = k * 5.0;
            Vec2 p[4] = {{x + dx, y}, {x + dx + 10, y}, {x + dx + 10, y + 10}, {x + dx, y + 10}};
            for (int i = 0; i < 4; ++i) v[k][i] = b.keyVertex(t, p[i]);
            for (int i = 0; i < 4; ++i) {
                Vec2 a = p[i], c = p[(i + 1) % 4];
                e[k][i] = b.keyOpenEdge(t, v[k][i], v[k][(i + 1) % 4],
                                        {{a.x, a.y, 1}, {(a.x + c.x) / 2, (a.y + c.y) / 2, 1}, {c.x, c.y, 1}});
            }
            f[k] = b.keyFace(t, {halfedgeCycle({forward(e[k][0]), forward(e[k][1]), forward(e[k][2]), forward(e[k][3])})});
        }
        Id iv[4], ie[4];
        for (int i = 0; i < 4; ++i) iv[i] = b.inbetweenVertex(v[0][i], v[1][i]);
        for (int i = 0; i < 4; ++i)
            ie[i] = b.inbetweenOpenEdge(halfedgePath({forward(e[0][i])}), halfedgePath({forward(e[1][i])}),
                                        AnimatedVertex{{iv[i]}}, AnimatedVertex{{iv[(i + 1) % 4]}});
        AnimatedCycle cycle;
        for (std::uint32_t i = 0; i < 8; ++i) {
            AnimatedCycleNode n;
            n.label = i;
            n.cell = i % 2 == 0 ? iv[i / 2] : ie[i / 2];
            n.orientation = i % 2 == 0 ? Orientation::None : Orientation::Forward;
            n.previous = (i + 7) % 8;
            n.next = (i + 1) % 8;
            cycle.nodes.push_back(n);
        }
        b.inbetweenFace({f[0]}, {f[1]}, {cycle});
    }
    return doc;
}

void run(benchmark::State& state, bool geometry) {
    vac::Document doc = squares(static_cast<int>(state.range(0)));
    vac::ValidateOptions options;
    options.geometry = geometry;
    std::size_t cells = doc.cellCount();
    for (auto _ : state) {
        vac::Diagnostics d;
        vac::ValidateSummary s = vac::validate(doc, options, d);
        if (s.errors) state.SkipWithError("the generated document is invalid");
        benchmark::DoNotOptimize(s);
    }
    state.counters["cells/s"] = benchmark::Counter(static_cast<double>(cells) * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
    state.counters["cells"] = static_cast<double>(cells);
}
void BM_Validate(benchmark::State& state) { run(state, true); }
// Without the geometric block (static and evaluated geometry): topology, time, animated cycles.
void BM_ValidateNoGeometry(benchmark::State& state) { run(state, false); }
BENCHMARK(BM_Validate)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidateNoGeometry)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
