// A walk over the Protobuf wire format of a payload (spec 10.4), independent of the
// generated code: it finds where each layer and cell starts (for the source map), and
// narrows down where a payload that fails to parse is malformed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace vac::binary {

struct WireError {
    std::uint64_t offset = 0;  ///< inside the payload
    std::string path;          ///< e.g. "layers[0]"
    std::string message;
};

/// Calls `layer(index, bytes, offset)` for each layer and `cell(layer, kind, index, bytes,
/// offset)` for each cell (kind = the model's CellKind value, index within its kind), with
/// payload offsets of the field tags. False, with the first problem found, when the two
/// outer levels (document, layer) are malformed or a callback returns false.
bool walkPayload(std::string_view payload,
                 const std::function<bool(std::size_t, std::string_view, std::uint64_t)>& layer,
                 const std::function<bool(std::size_t, int, std::size_t, std::string_view, std::uint64_t)>& cell,
                 WireError& error);

}  // namespace vac::binary
