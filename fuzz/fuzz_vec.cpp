// SPDX-License-Identifier: MIT
// Fuzz target: the VPaint .vec importer, the pipeline on what it imports, and the exporter
// (strict and lossy) on the result, whose output must import again.
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "vac/vpaint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vac;
    Diagnostics d;
    std::vector<char> bytes(data, data + size);
    ReadResult r = readVec(std::move(bytes), fuzz::readOptions(), d);
    fuzz::check(r.ok() || d.hasFatal(), ".vec read failed without a Fatal diagnostic", &d);
    bool clean = fuzz::readClean(r, d);
    fuzz::checkDocument(r, clean);
    if (!clean) return 0;
    for (bool lossy : {false, true}) {
        WriteOptions wo;
        wo.lossy = lossy;
        std::string out;
        VecWriteReport report;
        if (WriteResult w = writeVec(r.document, wo, out, &report); !w) {
            fuzz::check(!lossy, ("lossy writeVec refused a clean document: " + w.message()).c_str());
            continue;
        }
        Diagnostics d2;
        std::vector<char> again(out.begin(), out.end());
        ReadResult back = readVec(std::move(again), fuzz::readOptions(), d2);
        fuzz::check(back.ok(), "written .vec does not import again", &d2);
    }
    return 0;
}
