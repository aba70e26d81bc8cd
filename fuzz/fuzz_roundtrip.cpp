// SPDX-License-Identifier: MIT
// Fuzz target, differential: any input that reads without errors (whatever its encoding,
// detected from content) must write in every encoding, read back and compare equal;
// XML -> binary -> XML must give the same bytes.
#include <vector>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vac;
    Diagnostics d;
    std::vector<char> bytes(data, data + size);
    ReadResult r = readDocument(std::move(bytes), fuzz::readOptions(), d);
    if (fuzz::readClean(r, d)) fuzz::checkRoundTrip(r.document);
    return 0;
}
