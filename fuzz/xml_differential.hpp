// SPDX-License-Identifier: MIT
// The differential check of the XML reader's parse stage (spec 7.1) against libxml2, an
// independent XML 1.0 processor: for one input, both must agree on well-formed or not, and
// for a well-formed input on the elements and on the value of every attribute (after XML's
// attribute-value normalisation). Used by the fuzz target fuzz_xml_differential and by
// tests/xml_differential_test.cpp.
#pragma once

#include <cstddef>
#include <string>

namespace vac::fuzz {

enum class XmlVerdict {
    BothWellFormed,     ///< and every element and attribute value agrees
    BothNotWellFormed,  ///< libvac's XML_SYNTAX and a libxml2 fatal error
    Refused,            ///< libvac refuses by 7.1's policy (XML_DTD, XML_ENCODING): not compared
    OutOfReach,         ///< libxml2 stopped on one of its own resource limits: not compared
    Disagree,           ///< see `detail`
};

struct XmlComparison {
    XmlVerdict verdict = XmlVerdict::Disagree;
    std::string detail;  ///< what disagrees, or libvac's and libxml2's messages
};

/// Compares libvac's parse stage with libxml2 (no network, no DTD loading, no entity
/// substitution, none of its size limits) on `size` bytes. Not thread-safe (libxml2's
/// global error state).
XmlComparison compareWithLibxml2(const char* data, std::size_t size);

}  // namespace vac::fuzz
