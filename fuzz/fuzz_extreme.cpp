// SPDX-License-Identifier: MIT
// Fuzz target: documents built through the public API from the input bytes, with extreme
// numbers (fuzz/extreme_model.hpp). Every writer refuses with a code or is read back equal
// bit for bit; every slice holds only finite numbers; valid documents slice completely.
#include <cstring>

#include "extreme_model.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::size_t at = 0;
    // Four bytes per draw; past the end, zeros (the ordinary choices).
    auto next = [&]() -> std::uint32_t {
        std::uint32_t v = 0;
        std::size_t n = size - at < 4 ? size - at : 4;
        std::memcpy(&v, data + at, n);
        at += n;
        return v;
    };
    vac::fuzz::ExtremeModel m = vac::fuzz::makeExtremeModel(next);
    std::string broke = vac::fuzz::checkExtremeModel(m);
    if (!broke.empty()) vac::fuzz::fail(broke);
    return 0;
}
