// SPDX-License-Identifier: MIT
// Fuzz target: the binary reader (container and payload), then the whole pipeline.
#include <string_view>

#include "fuzz_support.hpp"
#include "vac/binary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vac;
    Diagnostics d;
    ReadResult r = readBinary(std::string_view(reinterpret_cast<const char*>(data), size), fuzz::readOptions(), d);
    fuzz::check(r.ok() || d.hasFatal(), "binary read failed without a Fatal diagnostic", &d);
    fuzz::checkDocument(r, fuzz::readClean(r, d));
    return 0;
}
