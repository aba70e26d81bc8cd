// SPDX-License-Identifier: MIT
// Helpers shared by the VPaint interoperability tests (appendix A).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "vac/vpaint.hpp"

namespace vac::test {

inline std::string torusPath(const char* version) {
    return std::string(VAC_SHARED_DIR) + "/data/vpaint/" + version + "/torus.vec";
}

/// Skips the calling test when ../shared (VPaint's torus, both formats) is not beside the
/// checkout: a clean clone elsewhere must skip these tests, not crash on an empty document.
#define VAC_REQUIRE_TORUS()                                                                     \
    do {                                                                                        \
        for (const char* v_ : {"1.0", "1.6"})                                                   \
            if (!std::filesystem::exists(::vac::test::torusPath(v_)))                           \
                GTEST_SKIP() << "shared VPaint data not found: " << ::vac::test::torusPath(v_); \
    } while (0)

struct VecParsed {
    ReadResult result;
    Diagnostics diags;
    VecFileInfo info;
};

inline VecParsed importVecText(const std::string& text) {
    VecParsed p;
    p.result = readVec(std::vector<char>(text.begin(), text.end()), ReadOptions{}, p.diags, &p.info);
    return p;
}

inline VecParsed importVecFile(const std::string& path) {
    VecParsed p;
    p.result = readVecFile(path, ReadOptions{}, p.diags, &p.info);
    return p;
}

}  // namespace vac::test
