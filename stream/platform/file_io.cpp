// The file-access layer written once for both systems: reads in pieces with their bounds
// and checks, and take files (create, append, patch, sync, close) with their messages, on
// the system calls of native_file.h.
#include "stream/platform/file_io.h"

#include <algorithm>
#include <utility>

#include "stream/platform/native_file.h"

namespace mocap::platform {

namespace {

const char* kind_words(native::Kind kind) {
  switch (kind) {
    case native::Kind::CharacterDevice:
      return "a character device";
    case native::Kind::BlockDevice:
      return "a block device";
    case native::Kind::Pipe:
      return "a pipe";
    case native::Kind::Socket:
      return "a socket";
    default:
      return "not a plain file";
  }
}

}  // namespace

std::filesystem::path utf8_path(std::string_view name) {
  return std::filesystem::path(std::u8string(name.begin(), name.end()));
}

std::string utf8_string(const std::filesystem::path& path) {
  const std::u8string name = path.u8string();
  return std::string(name.begin(), name.end());
}

FileReader::~FileReader() {
  std::string ignored;
  if (file_ != native::kNoFile) native::close(file_, ignored);
}

bool FileReader::open(const std::filesystem::path& path, std::uint64_t max_bytes,
                      std::string& error) {
  std::string words;
  file_ = native::open_for_reading(path, words);
  if (file_ == native::kNoFile) {
    error = "cannot open: " + words;
    return false;
  }
  native::Kind kind{};
  std::uint64_t size = 0;
  if (!native::inspect(file_, kind, size, words)) {
    error = "cannot stat: " + words;
    return false;
  }
  if (kind == native::Kind::Directory) {
    error = "is a directory";
    return false;
  }
  if (kind != native::Kind::Regular) {
    error = std::string("is not a regular file (") + kind_words(kind) + ")";
    return false;
  }
  if (size > max_bytes) {
    error = "is larger than the " + std::to_string(max_bytes) + "-byte limit (" +
            std::to_string(size) + " bytes)";
    return false;
  }
  size_ = size;
  offset_ = 0;
  return true;
}

bool FileReader::read(char* into, std::size_t max, std::size_t& got, std::string& error) {
  got = 0;
  const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(max, size_ - offset_));
  std::string words;
  while (got < want) {
    const std::int64_t n = native::read_some(file_, into + got, want - got, words);
    if (n <= 0) {
      error = n < 0
                  ? "cannot read: " + words
                  : "the file became shorter while it was read (" + std::to_string(offset_ + got) +
                        " of " + std::to_string(size_) + " bytes)";
      return false;
    }
    got += static_cast<std::size_t>(n);
  }
  offset_ += got;
  return true;
}

TakeFile::~TakeFile() {
  discard();
}

TakeFile::TakeFile(TakeFile&& other) noexcept
    : file_(std::exchange(other.file_, native::kNoFile)),
      path_(std::move(other.path_)),
      error_(std::move(other.error_)),
      size_(other.size_) {}

TakeFile& TakeFile::operator=(TakeFile&& other) noexcept {
  if (this != &other) {
    discard();
    file_ = std::exchange(other.file_, native::kNoFile);
    path_ = std::move(other.path_);
    error_ = std::move(other.error_);
    size_ = other.size_;
  }
  return *this;
}

void TakeFile::discard() {
  std::string ignored;
  if (is_open()) native::close(std::exchange(file_, native::kNoFile), ignored);
}

bool TakeFile::fail(std::string message) {
  discard();
  error_ = std::move(message);
  return false;
}

bool TakeFile::create(const std::filesystem::path& path, CreateMode mode) {
  if (is_open()) close();
  path_ = utf8_string(path);
  error_.clear();
  size_ = 0;
  bool exists = false;
  std::string words;
  const native::File file =
      native::create_for_writing(path, mode == CreateMode::Exclusive, exists, words);
  if (file == native::kNoFile)
    return fail("cannot create " + path_ + ": " + words +
                (exists ? " (a take is never overwritten without --overwrite)" : ""));
  file_ = file;
  // Overwrite opens what is there: a device or a pipe is no take file.
  native::Kind kind{};
  std::uint64_t size = 0;
  if (native::inspect(file_, kind, size, words) && kind != native::Kind::Regular)
    return fail("cannot create " + path_ + ": " + kind_words(kind) + " is no take file");
  return true;
}

bool TakeFile::write(const char* data, std::size_t size) {
  if (!is_open()) return false;
  std::string words;
  if (!native::write_at(file_, size_, data, size, words))
    return fail("write to " + path_ + " failed: " + words);
  size_ += size;
  return true;
}

bool TakeFile::patch(std::uint64_t offset, const char* data, std::size_t size) {
  if (!is_open()) return false;
  if (offset + size > size_) return fail("patching " + path_ + ": offset past the written end");
  std::string words;
  if (!native::write_at(file_, offset, data, size, words))
    return fail("patching " + path_ + " failed: " + words);
  return true;
}

bool TakeFile::sync() {
  if (!is_open()) return false;
  std::string words;
  if (!native::sync(file_, words)) return fail("syncing " + path_ + " failed: " + words);
  return true;
}

bool TakeFile::close() {
  if (!is_open()) return error_.empty();
  std::string words;
  if (!native::close(std::exchange(file_, native::kNoFile), words)) {
    error_ = "closing " + path_ + " failed: " + words;
    return false;
  }
  return true;
}

}  // namespace mocap::platform
