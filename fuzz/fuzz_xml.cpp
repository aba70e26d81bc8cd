// SPDX-License-Identifier: MIT
// Fuzz target: the XML reader, then the whole pipeline (validator, slices, writers, re-reads).
#include <vector>

#include "fuzz_support.hpp"
#include "vac/xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vac;
    Diagnostics d;
    std::vector<char> bytes(data, data + size);
    ReadResult r = readXml(std::move(bytes), fuzz::readOptions(), d);
    fuzz::check(r.ok() || d.hasFatal(), "XML read failed without a Fatal diagnostic", &d);
    fuzz::checkDocument(r, fuzz::readClean(r, d));
    return 0;
}
