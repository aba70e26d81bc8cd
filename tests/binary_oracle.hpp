// SPDX-License-Identifier: MIT
// The model as a libprotobuf message (binary_oracle.cpp): the independent reference the
// direct encoder's bytes are compared with (spec 10.5.6).
#pragma once

#include <string>

#include "vac.pb.h"
#include "vac/document.hpp"

namespace vac::binary {

/// Model -> message. False (with a message) only for a model the format cannot express.
bool toMessage(const Document& doc, pb::Document& out, std::string& error);

}  // namespace vac::binary
