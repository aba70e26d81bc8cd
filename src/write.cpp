// SPDX-License-Identifier: MIT
// WriteResult (vac/write.hpp): what every writer returns (spec 7.11); the message of the
// results that carry diagnostics the same way (EditResult, vac/animation.hpp).
#include "vac/write.hpp"

#include "vac/animation.hpp"

namespace vac {

namespace {

// One line per diagnostic, "CODE: message".
std::string lines(const std::vector<Diagnostic>& diagnostics) {
    std::string s;
    for (const Diagnostic& d : diagnostics) {
        if (!s.empty()) s += '\n';
        s += codeInfo(d.code).name;
        s += ": ";
        s += d.message;
    }
    return s;
}

}  // namespace

const char* formatName(Format f) noexcept {
    switch (f) {
        case Format::Xml: return "xml";
        case Format::Binary: return "binary";
        case Format::Vec: return "vec";
        case Format::Unknown: break;
    }
    return "unknown";
}

const char* writeStatusName(WriteStatus s) noexcept {
    switch (s) {
        case WriteStatus::Ok: return "ok";
        case WriteStatus::Unwritable: return "unwritable";
        case WriteStatus::Unsupported: return "unsupported";
        case WriteStatus::IoError: return "io-error";
    }
    return "unknown";
}

bool WriteResult::has(Code code) const noexcept {
    for (const Diagnostic& d : diagnostics)
        if (d.code == code) return true;
    return false;
}

std::string WriteResult::message() const {
    std::string s = lines(diagnostics);
    if (dropped) s += "\n(" + std::to_string(dropped) + " more problems)";
    return s;
}

std::string EditResult::message() const { return lines(diagnostics); }

}  // namespace vac
