// SPDX-License-Identifier: MIT
// The one place for the operating system's file and memory calls (POSIX where there is one,
// standard C++ elsewhere), so that every other file of libvac is portable C++17:
// - a file mapped read-only into memory;
// - giving back the pages of a buffer whose bytes are no longer needed;
// - whether a path names a directory;
// - writing a file atomically (a temporary file beside it, flushed, renamed over it).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace vac::util {

/// A file mapped read-only: its bytes are paged in when first touched, so opening costs
/// nothing per byte. Without mmap the file is read whole.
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

/// True when `path` exists and is a directory (opening one for reading succeeds on some
/// systems and then fails on the first read with a less helpful reason).
bool isDirectory(const std::string& path);

/// Writes `bytes` to `path` so that `path` holds either its old content or all of `bytes`,
/// never a part: a new file beside it, written and flushed, then renamed over it, with the
/// permissions a newly created file gets. False with `error` set (what failed, the path and
/// the system's reason); the temporary file is removed then.
bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string& error);

}  // namespace vac::util
