// The one file-access layer of stream/: a regular file read front to back in pieces
// (regular files only, with a size bound) and a take file written, patched in place and
// synced. The interface holds no POSIX or Win32 type: file_io.cpp implements it once, on
// the few system calls of native_file.h (system_posix.cpp, system_win32.cpp). Names are
// UTF-8 on both systems.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace mocap::platform {

// A UTF-8 name as a path (on Windows std::filesystem::path(std::string) would read the
// bytes in the ANSI code page), and a path's name in UTF-8, for messages and options.
std::filesystem::path utf8_path(std::string_view name);
std::string utf8_string(const std::filesystem::path& path);

// Larger files are refused rather than read: the limit is far beyond any real take.
inline constexpr std::uint64_t kDefaultMaxFileBytes = std::uint64_t{8} << 30;

// A regular file read front to back in pieces into the caller's buffer (the BVH reader's
// bounded buffer), up to the size it had when it was opened: a file that grows meanwhile
// gives the bytes it had then, one that shrinks is an error. Not thread-safe.
class FileReader {
 public:
  FileReader() = default;
  ~FileReader();  // closes
  FileReader(const FileReader&) = delete;
  FileReader& operator=(const FileReader&) = delete;

  // Opens `path` and checks it. On failure returns false and sets `error` to words without
  // the path: "cannot open: No such file or directory", "is a directory", "is not a regular
  // file (a character device)", "is larger than the 8589934592-byte limit (9000000000
  // bytes)", ... A pipe or a device is refused before anything is read, so /dev/zero costs
  // no memory and a FIFO without a writer does not hang.
  bool open(const std::filesystem::path& path, std::uint64_t max_bytes, std::string& error);
  // Reads min(max, size() - offset()) bytes into `into` (several system reads if need be)
  // and sets `got`. False with `error` on a read error or "the file became shorter while
  // it was read (12 of 400 bytes)".
  bool read(char* into, std::size_t max, std::size_t& got, std::string& error);

  std::uint64_t size() const { return size_; }      // bytes when it was opened
  std::uint64_t offset() const { return offset_; }  // bytes read so far
  bool at_end() const { return offset_ == size_; }

 private:
  std::intptr_t file_ = -1;  // native_file.h's File
  std::uint64_t size_ = 0, offset_ = 0;
};

// How TakeFile::create treats an existing path.
enum class CreateMode : unsigned char {
  Exclusive,  // refuse an existing path (the default: a take is never replaced silently)
  Overwrite,  // truncate an existing file
};

// A file being written front to back, with a few fixed-width fields patched in place
// (a BVH "Frames:" count and "Frame Time:"). Not thread-safe: one thread owns it. After a
// failure the file is closed and error() says why; every later call returns false.
class TakeFile {
 public:
  TakeFile() = default;
  ~TakeFile();  // closes without reporting (call close() to know whether it worked)
  TakeFile(TakeFile&&) noexcept;
  TakeFile& operator=(TakeFile&&) noexcept;
  TakeFile(const TakeFile&) = delete;
  TakeFile& operator=(const TakeFile&) = delete;

  // Creates `path` (its folder must exist). False with error() on failure, e.g.
  // "cannot create take.bvh: File exists".
  bool create(const std::filesystem::path& path, CreateMode mode);
  // Appends all of `size` bytes at the end (retried on interruption; a short write such as
  // a full disk is an error).
  bool write(const char* data, std::size_t size);
  // Overwrites `size` bytes at `offset` (which must lie in what was written).
  bool patch(std::uint64_t offset, const char* data, std::size_t size);
  // Asks the system to put what was written on the disk (fsync).
  bool sync();
  // Closes the file; false if closing reported an error (NFS, quota: the data may be lost)
  // or an earlier call had failed. Closing a file never opened returns true.
  bool close();

  bool is_open() const { return file_ != -1; }
  std::uint64_t size() const { return size_; }       // bytes appended so far
  const std::string& path() const { return path_; }  // UTF-8
  const std::string& error() const { return error_; }

 private:
  bool fail(std::string message);  // closes, keeps the message, returns false
  void discard();                  // closes without reporting

  std::intptr_t file_ = -1;  // native_file.h's File: a descriptor or a HANDLE
  std::string path_;
  std::string error_;
  std::uint64_t size_ = 0;
};

}  // namespace mocap::platform
