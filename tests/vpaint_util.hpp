// Helpers shared by the VPaint interoperability tests (appendix A).
#pragma once

#include <string>
#include <vector>

#include "test_util.hpp"
#include "vac/vpaint.hpp"

namespace vac::test {

inline std::string torusPath(const char* version) {
    return std::string(VAC_SHARED_DIR) + "/data/vpaint/" + version + "/torus.vec";
}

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
