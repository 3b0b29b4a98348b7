// Win32 side of the file-access layer: CreateFileW/ReadFile for whole files, and
// CreateFileW(CREATE_NEW)/WriteFile at explicit offsets/FlushFileBuffers/CloseHandle for
// takes. Paths go to the wide (UTF-16) API as std::filesystem::path holds them. Errors use
// the same words as the POSIX side where one exists ("No such file or directory", "File
// exists"), so messages and tests read alike on both systems.
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#include <windows.h>

#include <algorithm>
#include <string>

#include "stream/platform/file_io.h"

namespace mocap::platform {

namespace {

std::string system_words(DWORD error) {
  switch (error) {
    case ERROR_FILE_NOT_FOUND:
    case ERROR_PATH_NOT_FOUND:
    case ERROR_INVALID_NAME:
      return "No such file or directory";
    case ERROR_FILE_EXISTS:
    case ERROR_ALREADY_EXISTS:
      return "File exists";
    case ERROR_ACCESS_DENIED:
      return "Permission denied";
    case ERROR_SHARING_VIOLATION:
    case ERROR_LOCK_VIOLATION:
      return "the file is in use by another program";
    case ERROR_DISK_FULL:
    case ERROR_HANDLE_DISK_FULL:
      return "No space left on device";
    case ERROR_WRITE_PROTECT:
      return "Read-only file system";
    default:
      break;
  }
  char buffer[256] = {};
  DWORD n = ::FormatMessageA(FORMAT_MESSAGE_FROM_SYSTEM | FORMAT_MESSAGE_IGNORE_INSERTS, nullptr,
                             error, 0, buffer, sizeof buffer, nullptr);
  while (n > 0 && (buffer[n - 1] == '\n' || buffer[n - 1] == '\r' || buffer[n - 1] == '.')) --n;
  if (n == 0) return "Windows error " + std::to_string(error);
  return std::string(buffer, n);
}

// What GetFileType says a handle is, when it is not a file on a disk.
const char* kind_of(DWORD type) {
  if (type == FILE_TYPE_CHAR) return "a character device";
  if (type == FILE_TYPE_PIPE) return "a pipe";
  return "not a plain file";
}

// Closes on every path out of read_whole_file.
struct ScopedHandle {
  HANDLE h = INVALID_HANDLE_VALUE;
  ~ScopedHandle() {
    if (h != INVALID_HANDLE_VALUE) ::CloseHandle(h);
  }
};

// One ReadFile or WriteFile moves at most this much (their counts are 32-bit).
constexpr std::size_t kChunk = std::size_t{1} << 30;

}  // namespace

bool read_whole_file(const std::filesystem::path& path, std::uint64_t max_bytes, FileBytes& out,
                     std::string& error) {
  out = FileBytes{};
  // Shared for writing and deleting too: a take still being recorded can be read.
  // BACKUP_SEMANTICS opens a directory, so that it is named as one below.
  ScopedHandle file{::CreateFileW(
      path.c_str(), GENERIC_READ, FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, nullptr,
      OPEN_EXISTING, FILE_FLAG_BACKUP_SEMANTICS | FILE_FLAG_SEQUENTIAL_SCAN, nullptr)};
  if (file.h == INVALID_HANDLE_VALUE) {
    error = "cannot open: " + system_words(::GetLastError());
    return false;
  }
  const DWORD type = ::GetFileType(file.h);
  if (type != FILE_TYPE_DISK) {
    error = std::string("is not a regular file (") + kind_of(type) + ")";
    return false;
  }
  BY_HANDLE_FILE_INFORMATION info{};
  if (!::GetFileInformationByHandle(file.h, &info)) {
    error = "cannot stat: " + system_words(::GetLastError());
    return false;
  }
  if (info.dwFileAttributes & FILE_ATTRIBUTE_DIRECTORY) {
    error = "is a directory";
    return false;
  }
  const std::uint64_t size = (std::uint64_t{info.nFileSizeHigh} << 32) | info.nFileSizeLow;
  if (size > max_bytes) {
    error = "is larger than the " + std::to_string(max_bytes) + "-byte limit (" +
            std::to_string(size) + " bytes)";
    return false;
  }
  out.data.reset(new char[size > 0 ? size : 1]);
  std::size_t done = 0;
  while (done < size) {
    const DWORD want = static_cast<DWORD>(std::min<std::uint64_t>(size - done, kChunk));
    DWORD got = 0;
    if (!::ReadFile(file.h, out.data.get() + done, want, &got, nullptr)) {
      error = "cannot read: " + system_words(::GetLastError());
      out = FileBytes{};
      return false;
    }
    if (got == 0) {
      error = "the file became shorter while it was read (" + std::to_string(done) + " of " +
              std::to_string(size) + " bytes)";
      out = FileBytes{};
      return false;
    }
    done += got;
  }
  out.size = done;
  return true;
}

struct TakeFile::Handle {
  HANDLE h = INVALID_HANDLE_VALUE;
};

TakeFile::TakeFile() = default;
TakeFile::~TakeFile() {
  if (is_open()) ::CloseHandle(handle_->h);
}
TakeFile::TakeFile(TakeFile&&) noexcept = default;
TakeFile& TakeFile::operator=(TakeFile&& other) noexcept {
  if (this != &other) {
    if (is_open()) ::CloseHandle(handle_->h);
    handle_ = std::move(other.handle_);
    path_ = std::move(other.path_);
    error_ = std::move(other.error_);
    size_ = other.size_;
  }
  return *this;
}

bool TakeFile::is_open() const {
  return handle_ && handle_->h != INVALID_HANDLE_VALUE;
}

bool TakeFile::fail(std::string message) {
  if (is_open()) ::CloseHandle(handle_->h);
  if (handle_) handle_->h = INVALID_HANDLE_VALUE;
  error_ = std::move(message);
  return false;
}

bool TakeFile::create(const std::filesystem::path& path, CreateMode mode) {
  if (is_open()) close();
  const std::u8string name = path.u8string();  // UTF-8 in messages, whatever the code page
  path_.assign(name.begin(), name.end());
  error_.clear();
  size_ = 0;
  // Others may read a take while it is recorded, not write it.
  const HANDLE h = ::CreateFileW(path.c_str(), GENERIC_WRITE, FILE_SHARE_READ, nullptr,
                                 mode == CreateMode::Exclusive ? CREATE_NEW : CREATE_ALWAYS,
                                 FILE_ATTRIBUTE_NORMAL, nullptr);
  if (h == INVALID_HANDLE_VALUE) {
    const DWORD e = ::GetLastError();
    const bool exists = e == ERROR_FILE_EXISTS || e == ERROR_ALREADY_EXISTS;
    return fail("cannot create " + path_ + ": " + system_words(e) +
                (exists ? " (a take is never overwritten without --overwrite)" : ""));
  }
  if (const DWORD type = ::GetFileType(h); type != FILE_TYPE_DISK) {
    ::CloseHandle(h);
    return fail("cannot create " + path_ + ": " + kind_of(type) + " is no take file");
  }
  handle_ = std::make_unique<Handle>();
  handle_->h = h;
  return true;
}

namespace {

// Writes all of `size` bytes at `offset` (an explicit offset, so appends and patches need
// no shared file position). 0 on success, else the Win32 error.
DWORD write_at(HANDLE h, std::uint64_t offset, const char* data, std::size_t size) {
  while (size > 0) {
    OVERLAPPED at{};
    at.Offset = static_cast<DWORD>(offset);
    at.OffsetHigh = static_cast<DWORD>(offset >> 32);
    const DWORD want = static_cast<DWORD>(std::min(size, kChunk));
    DWORD wrote = 0;
    if (!::WriteFile(h, data, want, &wrote, &at)) return ::GetLastError();
    if (wrote == 0) return ERROR_DISK_FULL;
    data += wrote;
    size -= wrote;
    offset += wrote;
  }
  return 0;
}

}  // namespace

bool TakeFile::write(const char* data, std::size_t size) {
  if (!is_open()) return false;
  if (const DWORD e = write_at(handle_->h, size_, data, size); e != 0)
    return fail("write to " + path_ + " failed: " + system_words(e));
  size_ += size;
  return true;
}

bool TakeFile::patch(std::uint64_t offset, const char* data, std::size_t size) {
  if (!is_open()) return false;
  if (offset + size > size_) return fail("patching " + path_ + ": offset past the written end");
  if (const DWORD e = write_at(handle_->h, offset, data, size); e != 0)
    return fail("patching " + path_ + " failed: " + system_words(e));
  return true;
}

bool TakeFile::sync() {
  if (!is_open()) return false;
  if (!::FlushFileBuffers(handle_->h))
    return fail("FlushFileBuffers of " + path_ + " failed: " + system_words(::GetLastError()));
  return true;
}

bool TakeFile::close() {
  if (!is_open()) return error_.empty();
  const HANDLE h = handle_->h;
  handle_->h = INVALID_HANDLE_VALUE;
  if (!::CloseHandle(h)) {
    error_ = "closing " + path_ + " failed: " + system_words(::GetLastError());
    return false;
  }
  return true;
}

}  // namespace mocap::platform
