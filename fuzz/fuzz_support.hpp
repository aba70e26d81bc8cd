// SPDX-License-Identifier: MIT
// What every fuzz target shares: the options it reads with, the checks it runs on a document
// that was read, and the way it reports a broken invariant (abort, so that libFuzzer keeps the
// input). See fuzz/README.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "vac/diagnostics.hpp"
#include "vac/io.hpp"
#include "vac/read.hpp"

namespace vac::fuzz {

/// Read options of the fuzz targets: the library defaults, except a byte limit that keeps a
/// decompressed payload inside libFuzzer's memory budget.
ReadOptions readOptions();

/// Prints what broke (with the diagnostics, when given) and aborts.
[[noreturn]] void fail(const std::string& what, const Diagnostics* diags = nullptr);
inline void check(bool ok, const char* what, const Diagnostics* diags = nullptr) {
    if (!ok) fail(what, diags);
}

/// True when the document was read and no Fatal or Error diagnostic was reported.
bool readClean(const ReadResult& r, const Diagnostics& d);

/// The pipeline every reader's output goes through: validate, evaluate at several times
/// (when the evaluator is built), write in every encoding and read back. `clean` says the
/// read reported no error: then every re-read must be clean and equal to the document.
void checkDocument(const ReadResult& r, bool clean);

/// Writes `doc` in every encoding this build has and reads each back: the results must
/// read without errors and be equal (operator==), and XML -> binary -> XML must give the
/// same bytes (the canonical writer is a function of the document).
void checkRoundTrip(const Document& doc);

}  // namespace vac::fuzz
