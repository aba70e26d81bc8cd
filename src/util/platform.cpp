// SPDX-License-Identifier: MIT
#include "util/platform.hpp"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#define VAC_HAVE_POSIX 1
#else
#include <filesystem>
#endif

namespace vac::util {

MappedFile::~MappedFile() {
#ifdef VAC_HAVE_POSIX
    if (mapped_) munmap(const_cast<char*>(data_), size_);
#endif
}

bool MappedFile::open(const std::string& path, std::string& error) {
#ifdef VAC_HAVE_POSIX
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        error = std::strerror(errno);
        return false;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        error = fstat(fd, &st) != 0 ? std::strerror(errno) : "not a regular file";
        ::close(fd);
        return false;
    }
    size_ = static_cast<std::size_t>(st.st_size);
    if (size_ == 0) {  // mmap refuses an empty mapping
        ::close(fd);
        data_ = "";
        return true;
    }
    void* p = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    const int why = errno;
    ::close(fd);
    if (p == MAP_FAILED) {
        error = std::strerror(why);
        size_ = 0;
        return false;
    }
    data_ = static_cast<const char*>(p);
    mapped_ = true;
    return true;
#else
    if (isDirectory(path)) {
        error = "not a regular file";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot open the file";
        return false;
    }
    copy_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    data_ = copy_.data();
    size_ = copy_.size();
    return true;
#endif
}

char* releasePages(char* begin, char* end) {
#if defined(VAC_HAVE_POSIX) && defined(MADV_DONTNEED)
    static const std::uintptr_t page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const std::uintptr_t from = (reinterpret_cast<std::uintptr_t>(begin) + page - 1) / page * page;
    const std::uintptr_t to = reinterpret_cast<std::uintptr_t>(end) / page * page;
    if (from >= to || madvise(reinterpret_cast<void*>(from), to - from, MADV_DONTNEED) != 0) return begin;
    return begin + (to - reinterpret_cast<std::uintptr_t>(begin));
#else
    (void)end;
    return begin;
#endif
}

bool isDirectory(const std::string& path) {
#ifdef VAC_HAVE_POSIX
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
#else
    std::error_code ec;
    return std::filesystem::is_directory(path, ec);
#endif
}

namespace {

#ifdef VAC_HAVE_POSIX
// mkstemp gives a unique name and creates the file 0600; write, flush and close it, then give
// it the permissions of a newly created file (0666 less the umask).
bool writeTemporary(const std::string& path, std::string_view bytes, std::vector<char>& name, std::string& error) {
    const std::string pattern = path + ".tmp-XXXXXX";
    name.assign(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = mkstemp(name.data());
    if (fd < 0) {
        error = "cannot create a temporary file beside '" + path + "': " + std::strerror(errno);
        name.clear();
        return false;
    }
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    bool ok = true;
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            error = "cannot write '" + path + "': " + std::strerror(errno);
            ok = false;
            break;
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (ok && ::fsync(fd) != 0) {
        error = "cannot flush '" + path + "': " + std::strerror(errno);
        ok = false;
    }
    if (::close(fd) != 0 && ok) {
        error = "cannot close '" + path + "': " + std::strerror(errno);
        ok = false;
    }
    if (ok) {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::chmod(name.data(), 0666 & ~mask);
    }
    return ok;
}
#else
// Without mkstemp: a name beside `path` that no file has yet, opened exclusively ("x", C11
// and C++17's fopen), so two writers never share it.
bool writeTemporary(const std::string& path, std::string_view bytes, std::vector<char>& name, std::string& error) {
    std::FILE* f = nullptr;
    for (unsigned i = 0; i < 1000 && !f; ++i) {
        const std::string candidate = path + ".tmp-" + std::to_string(i);
        name.assign(candidate.begin(), candidate.end());
        name.push_back('\0');
        f = std::fopen(name.data(), "wbx");
    }
    if (!f) {
        error = "cannot create a temporary file beside '" + path + "': " + std::strerror(errno);
        name.clear();
        return false;
    }
    bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size() && std::fflush(f) == 0;
    if (!ok) error = "cannot write '" + path + "': " + std::strerror(errno);
    if (std::fclose(f) != 0 && ok) {
        error = "cannot close '" + path + "': " + std::strerror(errno);
        ok = false;
    }
    return ok;
}
#endif

}  // namespace

bool writeFileAtomically(const std::string& path, std::string_view bytes, std::string& error) {
    std::vector<char> name;
    bool ok = writeTemporary(path, bytes, name, error);
    if (ok && std::rename(name.data(), path.c_str()) != 0) {
#ifndef VAC_HAVE_POSIX
        // std::rename does not replace an existing file everywhere: remove it, then rename.
        if (std::remove(path.c_str()) != 0 || std::rename(name.data(), path.c_str()) != 0)
#endif
        {
            error = "cannot rename the temporary file to '" + path + "': " + std::strerror(errno);
            ok = false;
        }
    }
    if (!ok && !name.empty()) std::remove(name.data());
    return ok;
}

}  // namespace vac::util
