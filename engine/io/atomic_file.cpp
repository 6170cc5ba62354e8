#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "error.h"

namespace fa {
namespace {

[[noreturn]] void throwCannotWrite(const std::filesystem::path& target, int error) {
    throw InputError("cannot write '" + target.string() + "': " + std::strerror(error));
}

// A name no other writer uses: this process's id and a per-process counter. O_EXCL below
// makes a clash with a stale file from a dead process fail instead of sharing the file.
std::filesystem::path temporaryPathBeside(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    std::filesystem::path temporary = target;
    temporary += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    return temporary;
}

bool writeAll(int fd, const std::string& contents) {
    const char* data = contents.data();
    size_t left = contents.size();
    while (left > 0) {
        ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        data += written;
        left -= static_cast<size_t>(written);
    }
    return true;
}

// The rename is only durable once the directory entry is on disk too. Best effort: some
// file systems refuse to fsync a directory, and the file itself is already safe.
void syncDirectoryOf(const std::filesystem::path& target) {
    std::filesystem::path directory = target.parent_path();
    if (directory.empty()) directory = ".";
    int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& target, const std::string& contents) {
    std::filesystem::path temporary;
    int fd = -1;
    for (int attempt = 0; fd < 0; ++attempt) {
        temporary = temporaryPathBeside(target);
        // 0666 so that the user's umask decides, as for any file the program creates.
        fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && (errno != EEXIST || attempt == 100)) throwCannotWrite(target, errno);
    }

    bool ok = writeAll(fd, contents) && ::fsync(fd) == 0;
    int error = errno;
    if (::close(fd) != 0 && ok) {
        ok = false;
        error = errno;
    }
    if (ok && ::rename(temporary.c_str(), target.c_str()) != 0) {
        ok = false;
        error = errno;
    }
    if (!ok) {
        ::unlink(temporary.c_str());
        throwCannotWrite(target, error);
    }
    syncDirectoryOf(target);
}

}  // namespace fa

namespace fa {

void checkWritableFolder(const std::filesystem::path& target) {
    const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
    struct stat info {};
    if (::stat(folder.c_str(), &info) != 0) throwCannotWrite(target, errno);
    if (!S_ISDIR(info.st_mode)) throwCannotWrite(target, ENOTDIR);
    if (::access(folder.c_str(), W_OK | X_OK) != 0) throwCannotWrite(target, errno);
}

std::string readWholeFile(const std::filesystem::path& path) {
    auto fail = [&](int error) -> std::string {
        throw InputError("cannot read '" + path.string() + "': " + std::strerror(error));
    };
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return fail(errno);
    std::string contents;
    char buffer[1 << 16];
    for (;;) {
        ssize_t got = ::read(fd, buffer, sizeof buffer);
        if (got < 0 && errno == EINTR) continue;
        if (got < 0) {
            int error = errno;  // e.g. EISDIR: open() succeeds on a directory
            ::close(fd);
            return fail(error);
        }
        if (got == 0) break;
        contents.append(buffer, static_cast<size_t>(got));
    }
    ::close(fd);
    return contents;
}

}  // namespace fa
