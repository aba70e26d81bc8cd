// SPDX-License-Identifier: MIT
#include "vac/version.hpp"

namespace vac {
const char* libraryVersion() { return VAC_VERSION_STRING; }
}  // namespace vac
