// SPDX-License-Identifier: MIT
// Fuzz target: the XML reader's parse stage against libxml2 (xml_differential.hpp). Any
// disagreement on well-formed-or-not, on an element or on an attribute value aborts.
#include <string>

#include "fuzz_support.hpp"
#include "xml_differential.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    vac::fuzz::XmlComparison c = vac::fuzz::compareWithLibxml2(reinterpret_cast<const char*>(data), size);
    if (c.verdict == vac::fuzz::XmlVerdict::Disagree) vac::fuzz::fail("libvac and libxml2 disagree: " + c.detail);
    return 0;
}
