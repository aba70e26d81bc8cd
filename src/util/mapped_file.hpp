// SPDX-License-Identifier: MIT
// A file mapped read-only into memory: its bytes are paged in when first touched, so opening
// costs nothing per byte. POSIX mmap where there is one; elsewhere the file is read whole.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace vac::util {

class MappedFile {
public:
    MappedFile() = default;
    ~MappedFile();
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    /// Maps `path`. False with `error` set (the system's reason) when it cannot be opened,
    /// is not a regular file, or cannot be mapped.
    bool open(const std::string& path, std::string& error);
    std::string_view bytes() const { return {data_, size_}; }

private:
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    bool mapped_ = false;
    std::vector<char> copy_;  // without mmap
};

}  // namespace vac::util
