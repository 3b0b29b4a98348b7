// POSIX side of stream/platform/: open/fstat/read for reading files, open(O_EXCL)/pwrite/
// fsync/close for takes, and the process's few questions (isatty, getpid, XDG folders, madvise).
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "stream/platform/native_file.h"
#include "stream/platform/process.h"

namespace mocap::platform {

namespace native {

namespace {

bool failed(std::string& error, int code = errno) {
  error = std::strerror(code);
  return false;
}

int fd_of(File file) {
  return static_cast<int>(file);
}

}  // namespace

File open_for_reading(const std::filesystem::path& path, std::string& error) {
  // O_NONBLOCK: opening a FIFO with no writer must not hang; it is refused after inspect().
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) failed(error);
  return fd < 0 ? kNoFile : File{fd};
}

bool inspect(File file, Kind& kind, std::uint64_t& size, std::string& error) {
  struct stat st {};
  if (::fstat(fd_of(file), &st) != 0) return failed(error);
  const mode_t m = st.st_mode;
  kind = S_ISREG(m)    ? Kind::Regular
         : S_ISDIR(m)  ? Kind::Directory
         : S_ISCHR(m)  ? Kind::CharacterDevice
         : S_ISBLK(m)  ? Kind::BlockDevice
         : S_ISFIFO(m) ? Kind::Pipe
         : S_ISSOCK(m) ? Kind::Socket
                       : Kind::Other;
  size = static_cast<std::uint64_t>(st.st_size);
  return true;
}

std::int64_t read_some(File file, char* into, std::size_t max, std::string& error) {
  for (;;) {
    const ssize_t got = ::read(fd_of(file), into, max);
    if (got >= 0) return got;
    if (errno != EINTR) {
      failed(error);
      return -1;
    }
  }
}

File create_for_writing(const std::filesystem::path& path, bool exclusive, bool& exists,
                        std::string& error) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (exclusive ? O_EXCL : O_TRUNC);
  const int fd = ::open(path.c_str(), flags, 0644);
  if (fd >= 0) return fd;
  exists = errno == EEXIST;
  failed(error);
  return kNoFile;
}

bool write_at(File file, std::uint64_t offset, const char* data, std::size_t size,
              std::string& error) {
  while (size > 0) {
    const ssize_t n = ::pwrite(fd_of(file), data, size, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return failed(error, n < 0 ? errno : ENOSPC);
    data += n;
    size -= static_cast<std::size_t>(n);
    offset += static_cast<std::uint64_t>(n);
  }
  return true;
}

bool sync(File file, std::string& error) {
  while (::fsync(fd_of(file)) != 0) {
    if (errno == EINTR) continue;
    // A file system without fsync (some FUSE or pseudo file systems) loses nothing by it.
    if (errno == EINVAL || errno == EROFS) return true;
    return failed(error);
  }
  return true;
}

bool close(File file, std::string& error) {
  // POSIX leaves the descriptor's state after EINTR unspecified; Linux has closed it.
  if (::close(fd_of(file)) != 0 && errno != EINTR) return failed(error);
  return true;
}

}  // namespace native

void prepare_process(int&, char**&) {}

std::filesystem::path user_config_root() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && xdg[0] == '/') return xdg;
  if (const char* home = std::getenv("HOME"); home && home[0] != '\0')
    return std::filesystem::path(home) / ".config";
  return {};
}

std::filesystem::path user_home() {
  if (const char* home = std::getenv("HOME"); home && home[0] != '\0') return home;
  return {};
}

std::filesystem::path user_documents() {
  return user_home();
}

bool is_terminal(std::FILE* stream) {
  return ::isatty(::fileno(stream)) != 0;
}

unsigned long process_id() {
  return static_cast<unsigned long>(::getpid());
}

void advise_huge_pages(void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  if (bytes < 4 * kHuge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHuge - 1) / kHuge * kHuge;
  const std::uintptr_t last = (begin + bytes) / kHuge * kHuge;
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace mocap::platform
