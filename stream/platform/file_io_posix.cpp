// POSIX side of the file-access layer: open/fstat/read for whole files, and
// open(O_EXCL)/write/pwrite/fsync/close for takes.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "stream/platform/file_io.h"

namespace mocap::platform {

namespace {

std::string system_words(int error) {
  return std::strerror(error);
}

const char* kind_of(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a pipe";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

// Closes on every path out of read_whole_file.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

bool read_whole_file(const std::filesystem::path& path, std::uint64_t max_bytes, FileBytes& out,
                     std::string& error) {
  out = FileBytes{};
  // O_NONBLOCK: opening a FIFO with no writer must not hang; it is refused below anyway.
  Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) {
    error = "cannot open: " + system_words(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) {
    error = "cannot stat: " + system_words(errno);
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    error = "is a directory";
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    error = std::string("is not a regular file (") + kind_of(st.st_mode) + ")";
    return false;
  }
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes) {
    error = "is larger than the " + std::to_string(max_bytes) + "-byte limit (" +
            std::to_string(size) + " bytes)";
    return false;
  }
  out.data.reset(new char[size > 0 ? size : 1]);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t got = ::read(file.fd, out.data.get() + done, size - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      error = "cannot read: " + system_words(errno);
      out = FileBytes{};
      return false;
    }
    if (got == 0) {
      error = "the file became shorter while it was read (" + std::to_string(done) + " of " +
              std::to_string(size) + " bytes)";
      out = FileBytes{};
      return false;
    }
    done += static_cast<std::size_t>(got);
  }
  out.size = done;
  return true;
}

struct TakeFile::Handle {
  int fd = -1;
};

TakeFile::TakeFile() = default;
TakeFile::~TakeFile() {
  if (handle_ && handle_->fd >= 0) ::close(handle_->fd);
}
TakeFile::TakeFile(TakeFile&&) noexcept = default;
TakeFile& TakeFile::operator=(TakeFile&& other) noexcept {
  if (this != &other) {
    if (handle_ && handle_->fd >= 0) ::close(handle_->fd);
    handle_ = std::move(other.handle_);
    path_ = std::move(other.path_);
    error_ = std::move(other.error_);
    size_ = other.size_;
  }
  return *this;
}

bool TakeFile::is_open() const {
  return handle_ && handle_->fd >= 0;
}

bool TakeFile::fail(std::string message) {
  if (is_open()) ::close(handle_->fd);
  if (handle_) handle_->fd = -1;
  error_ = std::move(message);
  return false;
}

bool TakeFile::create(const std::filesystem::path& path, CreateMode mode) {
  if (is_open()) close();
  path_ = path.string();
  error_.clear();
  size_ = 0;
  const int flags =
      O_WRONLY | O_CREAT | O_CLOEXEC | (mode == CreateMode::Exclusive ? O_EXCL : O_TRUNC);
  const int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) {
    const int e = errno;
    return fail("cannot create " + path_ + ": " + system_words(e) +
                (e == EEXIST ? " (a take is never overwritten without --overwrite)" : ""));
  }
  if (mode == CreateMode::Overwrite) {
    struct stat st {};
    if (::fstat(fd, &st) == 0 && !S_ISREG(st.st_mode)) {
      ::close(fd);
      return fail("cannot create " + path_ + ": " + kind_of(st.st_mode) + " is no take file");
    }
  }
  handle_ = std::make_unique<Handle>();
  handle_->fd = fd;
  return true;
}

bool TakeFile::write(const char* data, std::size_t size) {
  if (!is_open()) return false;
  while (size > 0) {
    const ssize_t n = ::write(handle_->fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      return fail("write to " + path_ + " failed: " + system_words(n < 0 ? errno : ENOSPC));
    data += n;
    size -= static_cast<std::size_t>(n);
    size_ += static_cast<std::uint64_t>(n);
  }
  return true;
}

bool TakeFile::patch(std::uint64_t offset, const char* data, std::size_t size) {
  if (!is_open()) return false;
  if (offset + size > size_) return fail("patching " + path_ + ": offset past the written end");
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n =
        ::pwrite(handle_->fd, data + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return fail("patching " + path_ + " failed: " + system_words(n < 0 ? errno : EIO));
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool TakeFile::sync() {
  if (!is_open()) return false;
  while (::fsync(handle_->fd) != 0) {
    if (errno == EINTR) continue;
    // A file system without fsync (some FUSE or pseudo file systems) loses nothing by it.
    if (errno == EINVAL || errno == EROFS) return true;
    return fail("fsync of " + path_ + " failed: " + system_words(errno));
  }
  return true;
}

bool TakeFile::close() {
  if (!is_open()) return error_.empty();
  const int fd = handle_->fd;
  handle_->fd = -1;
  // POSIX leaves the descriptor's state after EINTR unspecified; Linux has closed it.
  if (::close(fd) != 0 && errno != EINTR) {
    error_ = "closing " + path_ + " failed: " + system_words(errno);
    return false;
  }
  return true;
}

}  // namespace mocap::platform
