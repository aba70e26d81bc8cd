// SPDX-License-Identifier: MIT
#include "util/mapped_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#define VAC_HAVE_MMAP 1
#endif

namespace vac::util {

MappedFile::~MappedFile() {
#ifdef VAC_HAVE_MMAP
    if (mapped_) munmap(const_cast<char*>(data_), size_);
#endif
}

bool MappedFile::open(const std::string& path, std::string& error) {
#ifdef VAC_HAVE_MMAP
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
#if defined(VAC_HAVE_MMAP) && defined(MADV_DONTNEED)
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

}  // namespace vac::util
