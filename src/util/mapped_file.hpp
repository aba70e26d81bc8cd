// SPDX-License-Identifier: MIT
// A file mapped read-only into memory: its bytes are paged in when first touched, so opening
// costs nothing per byte. POSIX mmap where there is one; elsewhere the file is read whole.
// Also the one other use of the platform's memory-mapping calls: giving back the pages of a
// buffer whose bytes are no longer needed (releasePages).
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

/// Gives the memory pages that lie wholly inside [begin, end) back to the system, so that they
/// no longer count in the process's resident memory; the bytes of the range are unspecified
/// afterwards (zero on POSIX; unchanged where the platform cannot release pages). For a
/// writable buffer the caller owns, of which it reads nothing in that range again; the parts
/// of the first and last page outside the range are left alone. Returns the end of the last
/// page released, or `begin` when none was.
char* releasePages(char* begin, char* end);

}  // namespace vac::util
