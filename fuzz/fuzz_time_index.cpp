// SPDX-License-Identifier: MIT
// Fuzz target: the range reader of the time index (spec 10.9). Whatever the bytes, opening
// and reading ranges never crash; and when the whole index checks out (checkIndex) and the
// full reader reads the file, every slice the range reader gives equals the full slice.
#include <cmath>
#include <string_view>

#include "fuzz_support.hpp"
#include "vac/binary.hpp"
#include "vac/binary_index.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vac;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    Diagnostics d;
    auto reader = BinaryRangeReader::fromBytes(bytes, fuzz::readOptions(), d);
    if (!reader) {
        fuzz::check(d.hasErrors(), "the range reader refused a file without saying why", &d);
        return 0;
    }
    Diagnostics full;
    ReadResult whole = readBinary(bytes, fuzz::readOptions(), full);
    Diagnostics c;
    const bool honest = reader->checkIndex(c) && whole.ok() && !full.hasErrors();
    std::vector<double> times;
    for (const TimeChunkInfo& k : reader->chunks()) {
        times.push_back(k.start);
        times.push_back((k.start + k.end) / 2);
        if (times.size() >= 8) break;
    }
    for (double t : times) {
        if (!std::isfinite(t)) continue;
        Diagnostics sd;
        SliceResult s;
        const bool ok = reader->sliceAt(t, s, sd);
        fuzz::check(ok || sd.hasErrors(), "a range slice failed without an error", &sd);
        if (!ok || !honest) continue;
        std::string part, all;
        const bool written =
            sliceText(s.document, t, part).ok() && sliceText(slice(whole.document, t).document, t, all).ok();
        fuzz::check(written && part == all, "a range slice differs from the slice of the whole document", &sd);
    }
    return 0;
}
