// SPDX-License-Identifier: MIT
// Fuzz target: the XML reader, then the whole pipeline (validator, slices, writers, re-reads).
// The reader parses the layers' content in pieces of about 1 MiB, more than a fuzz input
// holds: this target reads with small pieces (a size taken from the input's length, so that
// inputs are cut in different ways) and checks that the read with one piece per layer gives
// the same result.
#include <vector>

#include "fuzz_support.hpp"
#include "same_read.hpp"
#include "vac/xml.hpp"
#include "xml/read_pieces.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace vac;
    Diagnostics d;
    const std::size_t pieceBytes = 1 + size % 200;
    ReadResult r = xml::readXmlInPieces(std::vector<char>(data, data + size), fuzz::readOptions(), d, pieceBytes);
    fuzz::check(r.ok() || d.hasFatal(), "XML read failed without a Fatal diagnostic", &d);
    Diagnostics whole;
    ReadResult w = readXml(std::vector<char>(data, data + size), fuzz::readOptions(), whole);
    fuzz::check(fuzz::sameRead(r, d, w, whole), "reading in small pieces gave another result", &d);
    fuzz::checkDocument(r, fuzz::readClean(r, d));
    return 0;
}
