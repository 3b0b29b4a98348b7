// Win32 side of stream/platform/: CreateFileW/ReadFile for reading files, CreateFileW
// (CREATE_NEW)/WriteFile at explicit offsets/FlushFileBuffers/CloseHandle for takes, and the
// process: the wide command line in UTF-8, LF output, _isatty. Paths go to the wide (UTF-16)
// API as std::filesystem::path holds them. Errors use the POSIX side's words where one
// exists ("No such file or directory", "File exists"), so messages read alike on both.
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#include <windows.h>
// After windows.h:
#include <fcntl.h>
#include <io.h>
#include <shellapi.h>
#include <shlobj.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "stream/platform/native_file.h"
#include "stream/platform/process.h"

namespace mocap::platform {

namespace native {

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

bool failed(std::string& error, DWORD code = ::GetLastError()) {
  error = system_words(code);
  return false;
}

HANDLE handle_of(File file) {
  return reinterpret_cast<HANDLE>(file);
}

File file_of(HANDLE h) {
  return h == INVALID_HANDLE_VALUE ? kNoFile : reinterpret_cast<File>(h);
}

// One ReadFile or WriteFile moves at most this much (their counts are 32-bit).
constexpr std::size_t kChunk = std::size_t{1} << 30;

}  // namespace

File open_for_reading(const std::filesystem::path& path, std::string& error) {
  // Shared for writing and deleting too: a take still being recorded can be read.
  // BACKUP_SEMANTICS opens a directory, so that inspect() names it as one.
  const HANDLE h = ::CreateFileW(
      path.c_str(), GENERIC_READ, FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, nullptr,
      OPEN_EXISTING, FILE_FLAG_BACKUP_SEMANTICS | FILE_FLAG_SEQUENTIAL_SCAN, nullptr);
  if (h == INVALID_HANDLE_VALUE) failed(error);
  return file_of(h);
}

bool inspect(File file, Kind& kind, std::uint64_t& size, std::string& error) {
  size = 0;
  const DWORD type = ::GetFileType(handle_of(file));
  if (type != FILE_TYPE_DISK) {
    kind = type == FILE_TYPE_CHAR   ? Kind::CharacterDevice
           : type == FILE_TYPE_PIPE ? Kind::Pipe
                                    : Kind::Other;
    return true;
  }
  BY_HANDLE_FILE_INFORMATION info{};
  if (!::GetFileInformationByHandle(handle_of(file), &info)) return failed(error);
  kind = (info.dwFileAttributes & FILE_ATTRIBUTE_DIRECTORY) ? Kind::Directory : Kind::Regular;
  size = (std::uint64_t{info.nFileSizeHigh} << 32) | info.nFileSizeLow;
  return true;
}

std::int64_t read_some(File file, char* into, std::size_t max, std::string& error) {
  DWORD got = 0;
  if (!::ReadFile(handle_of(file), into, static_cast<DWORD>(std::min(max, kChunk)), &got,
                  nullptr)) {
    failed(error);
    return -1;
  }
  return got;
}

File create_for_writing(const std::filesystem::path& path, bool exclusive, bool& exists,
                        std::string& error) {
  const HANDLE h =
      ::CreateFileW(path.c_str(), GENERIC_WRITE, FILE_SHARE_READ, nullptr,
                    exclusive ? CREATE_NEW : CREATE_ALWAYS, FILE_ATTRIBUTE_NORMAL, nullptr);
  if (h == INVALID_HANDLE_VALUE) {
    const DWORD e = ::GetLastError();
    exists = e == ERROR_FILE_EXISTS || e == ERROR_ALREADY_EXISTS;
    failed(error, e);
  }
  return file_of(h);
}

bool write_at(File file, std::uint64_t offset, const char* data, std::size_t size,
              std::string& error) {
  while (size > 0) {
    OVERLAPPED at{};
    at.Offset = static_cast<DWORD>(offset);
    at.OffsetHigh = static_cast<DWORD>(offset >> 32);
    DWORD wrote = 0;
    if (!::WriteFile(handle_of(file), data, static_cast<DWORD>(std::min(size, kChunk)), &wrote,
                     &at))
      return failed(error);
    if (wrote == 0) return failed(error, ERROR_DISK_FULL);
    data += wrote;
    size -= wrote;
    offset += wrote;
  }
  return true;
}

bool sync(File file, std::string& error) {
  return ::FlushFileBuffers(handle_of(file)) || failed(error);
}

bool close(File file, std::string& error) {
  return ::CloseHandle(handle_of(file)) || failed(error);
}

}  // namespace native

namespace {

std::string utf8_of(const wchar_t* wide) {
  const int n = ::WideCharToMultiByte(CP_UTF8, 0, wide, -1, nullptr, 0, nullptr, nullptr);
  std::string out(n > 0 ? static_cast<std::size_t>(n) : 1, '\0');
  if (n > 0) ::WideCharToMultiByte(CP_UTF8, 0, wide, -1, out.data(), n, nullptr, nullptr);
  out.pop_back();  // the terminating NUL
  return out;
}

}  // namespace

void prepare_process(int& argc, char**& argv) {
  _setmode(_fileno(stdout), _O_BINARY);
  _setmode(_fileno(stderr), _O_BINARY);
  ::SetConsoleOutputCP(CP_UTF8);
  int count = 0;
  wchar_t** wide = ::CommandLineToArgvW(::GetCommandLineW(), &count);
  if (wide == nullptr) return;  // keep the narrow arguments
  // Kept for the whole run: argv points into them.
  static std::vector<std::string> arguments;
  static std::vector<char*> pointers;
  arguments.clear();
  for (int i = 0; i < count; ++i) arguments.push_back(utf8_of(wide[i]));
  ::LocalFree(wide);
  pointers.clear();
  for (std::string& a : arguments) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  argc = count;
  argv = pointers.data();
}

std::filesystem::path user_config_root() {
  // %APPDATA% (the roaming profile) is where Windows programs keep their settings.
  if (const wchar_t* appdata = _wgetenv(L"APPDATA"); appdata && appdata[0] != L'\0')
    return std::filesystem::path(appdata);
  return {};
}

std::filesystem::path user_home() {
  for (const wchar_t* name : {L"USERPROFILE", L"HOME"})
    if (const wchar_t* home = _wgetenv(name); home && home[0] != L'\0')
      return std::filesystem::path(home);
  return {};
}

std::filesystem::path user_documents() {
  wchar_t path[MAX_PATH];
  if (::SHGetFolderPathW(nullptr, CSIDL_PERSONAL, nullptr, SHGFP_TYPE_CURRENT, path) == S_OK)
    return std::filesystem::path(path);
  return user_home();
}

bool is_terminal(std::FILE* stream) {
  return _isatty(_fileno(stream)) != 0;
}

unsigned long process_id() {
  return ::GetCurrentProcessId();
}

void advise_huge_pages(void*, std::size_t) {}  // large pages need a privilege: no hint

}  // namespace mocap::platform
