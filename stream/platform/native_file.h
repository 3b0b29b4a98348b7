// The few calls the file-access layer needs from the operating system, one implementation
// each in system_posix.cpp and system_win32.cpp. Everything built on them (size bounds,
// read loops, take files, their messages) is file_io.cpp, written once for both systems.
// Internal to stream/platform/: no other folder includes this.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace mocap::platform::native {

// A POSIX descriptor or a Win32 HANDLE, as an integer; -1 is "no file" on both systems
// (INVALID_HANDLE_VALUE is (HANDLE)-1).
using File = std::intptr_t;
inline constexpr File kNoFile = -1;

enum class Kind : unsigned char {
  Regular,
  Directory,
  CharacterDevice,
  BlockDevice,
  Pipe,
  Socket,
  Other
};

// Each call returns false (or kNoFile, or -1) and sets `error` to the system's words for
// the failure ("No such file or directory", "File exists", ...), without the path.

// Opens for reading without blocking (a FIFO with no writer) and lets a take that is still
// being written be read.
File open_for_reading(const std::filesystem::path& path, std::string& error);
// What `file` is and, for a regular file, its size in bytes.
bool inspect(File file, Kind& kind, std::uint64_t& size, std::string& error);
// Reads up to `max` bytes (retried on interruption): the count, 0 at the end, -1 on error.
std::int64_t read_some(File file, char* into, std::size_t max, std::string& error);
// Creates `path` for writing: `exclusive` refuses an existing path (then `exists` is set),
// otherwise an existing file is truncated. Others may read it meanwhile, not write it.
File create_for_writing(const std::filesystem::path& path, bool exclusive, bool& exists,
                        std::string& error);
// Writes all of `size` bytes at `offset` (a full disk is an error).
bool write_at(File file, std::uint64_t offset, const char* data, std::size_t size,
              std::string& error);
// Puts what was written on the disk (fsync, FlushFileBuffers).
bool sync(File file, std::string& error);
// Closes `file`; false if the system reported an error (the data may be lost).
bool close(File file, std::string& error);

}  // namespace mocap::platform::native
