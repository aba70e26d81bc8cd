#include "binary/wire.hpp"

namespace vac::binary::wire {

void describe(WireError& err, std::uint64_t offset, const std::string& path, std::string message) {
    err.offset = offset;
    err.path = path;
    err.message = std::move(message);
}

}  // namespace vac::binary::wire
