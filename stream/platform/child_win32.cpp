// Windows side of child_process.h: CreateProcessW with a quoted wide command line, both
// outputs on an anonymous pipe read when PeekNamedPipe says bytes wait, its own process
// group so that CTRL_BREAK reaches the child alone.
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#include <windows.h>

#include <cwchar>
#include <string>

#include "stream/platform/child_process.h"

namespace mocap::platform {
namespace {

HANDLE handle_of(std::intptr_t h) {
  return reinterpret_cast<HANDLE>(h);
}

std::wstring wide_of(const std::string& utf8) {
  const int n =
      ::MultiByteToWideChar(CP_UTF8, 0, utf8.data(), static_cast<int>(utf8.size()), nullptr, 0);
  std::wstring out(static_cast<std::size_t>(n > 0 ? n : 0), L'\0');
  if (n > 0)
    ::MultiByteToWideChar(CP_UTF8, 0, utf8.data(), static_cast<int>(utf8.size()), out.data(), n);
  return out;
}

// One argument as CommandLineToArgvW reads it back: quoted, backslashes before a quote doubled.
void append_quoted(std::wstring& line, const std::wstring& arg) {
  line += L'"';
  std::size_t backslashes = 0;
  for (wchar_t c : arg) {
    if (c == L'\\') {
      ++backslashes;
      continue;
    }
    line.append(c == L'"' ? backslashes * 2 + 1 : backslashes, L'\\');
    backslashes = 0;
    line += c;
  }
  line.append(backslashes * 2, L'\\');
  line += L'"';
}

// This process's environment block without NAME=, then `setting`.
std::wstring environment_with(const std::wstring& setting) {
  const std::wstring prefix = setting.substr(0, setting.find(L'=') + 1);
  std::wstring block;
  wchar_t* env = ::GetEnvironmentStringsW();
  for (const wchar_t* e = env; e && *e; e += std::wcslen(e) + 1)
    if (_wcsnicmp(e, prefix.c_str(), prefix.size()) != 0) block.append(e).push_back(L'\0');
  if (env) ::FreeEnvironmentStringsW(env);
  block.append(setting).push_back(L'\0');
  block.push_back(L'\0');
  return block;
}

std::string message_of(DWORD code) {
  wchar_t* text = nullptr;
  ::FormatMessageW(
      FORMAT_MESSAGE_ALLOCATE_BUFFER | FORMAT_MESSAGE_FROM_SYSTEM | FORMAT_MESSAGE_IGNORE_INSERTS,
      nullptr, code, 0, reinterpret_cast<wchar_t*>(&text), 0, nullptr);
  std::string out = "error " + std::to_string(code);
  if (text) {
    const int n = ::WideCharToMultiByte(CP_UTF8, 0, text, -1, nullptr, 0, nullptr, nullptr);
    std::string words(static_cast<std::size_t>(n > 0 ? n - 1 : 0), '\0');
    ::WideCharToMultiByte(CP_UTF8, 0, text, -1, words.data(), n, nullptr, nullptr);
    ::LocalFree(text);
    while (!words.empty() && (words.back() == '\n' || words.back() == '\r' || words.back() == '.'))
      words.pop_back();
    out = words;
  }
  return out;
}

}  // namespace

ChildProcess::~ChildProcess() {
  if (running()) {
    interrupt();
    if (::WaitForSingleObject(handle_of(process_), 10000) != WAIT_OBJECT_0)
      ::TerminateProcess(handle_of(process_), 130);
    ::CloseHandle(handle_of(process_));
  }
  if (output_ != kNone) ::CloseHandle(handle_of(output_));
}

bool ChildProcess::start(const std::string& program, const std::vector<std::string>& args,
                         const std::string& setting, std::string& error) {
  if (running()) {
    error = "a child is already running";
    return false;
  }
  SECURITY_ATTRIBUTES inherit{sizeof(SECURITY_ATTRIBUTES), nullptr, TRUE};
  HANDLE read_end = nullptr, write_end = nullptr;
  if (!::CreatePipe(&read_end, &write_end, &inherit, 0)) {
    error = message_of(::GetLastError());
    return false;
  }
  ::SetHandleInformation(read_end, HANDLE_FLAG_INHERIT, 0);  // the child gets the write end only
  std::wstring line;
  append_quoted(line, wide_of(program));
  for (const std::string& a : args) {
    line += L' ';
    append_quoted(line, wide_of(a));
  }
  std::wstring environment = environment_with(wide_of(setting));
  STARTUPINFOW startup{};
  startup.cb = sizeof startup;
  startup.dwFlags = STARTF_USESTDHANDLES;
  startup.hStdInput = ::GetStdHandle(STD_INPUT_HANDLE);
  startup.hStdOutput = write_end;
  startup.hStdError = write_end;
  PROCESS_INFORMATION info{};
  const BOOL ok = ::CreateProcessW(wide_of(program).c_str(), line.data(), nullptr, nullptr, TRUE,
                                   CREATE_UNICODE_ENVIRONMENT | CREATE_NEW_PROCESS_GROUP,
                                   environment.data(), nullptr, &startup, &info);
  const DWORD code = ::GetLastError();
  ::CloseHandle(write_end);
  if (!ok) {
    ::CloseHandle(read_end);
    error = program + ": " + message_of(code);
    return false;
  }
  ::CloseHandle(info.hThread);
  if (output_ != kNone) ::CloseHandle(handle_of(output_));
  process_ = reinterpret_cast<std::intptr_t>(info.hProcess);
  output_ = reinterpret_cast<std::intptr_t>(read_end);
  id_ = info.dwProcessId;
  return true;
}

void ChildProcess::read_available(std::string& into) {
  if (output_ == kNone) return;
  char buffer[4096];
  for (;;) {
    DWORD waiting = 0, got = 0;
    if (!::PeekNamedPipe(handle_of(output_), nullptr, 0, nullptr, &waiting, nullptr) ||
        waiting == 0)
      return;
    const DWORD want = waiting < sizeof buffer ? waiting : static_cast<DWORD>(sizeof buffer);
    if (!::ReadFile(handle_of(output_), buffer, want, &got, nullptr) || got == 0) return;
    into.append(buffer, got);
  }
}

bool ChildProcess::ended(int& exit_code) {
  if (!running() || ::WaitForSingleObject(handle_of(process_), 0) != WAIT_OBJECT_0) return false;
  DWORD code = 0;
  ::GetExitCodeProcess(handle_of(process_), &code);
  ::CloseHandle(handle_of(process_));
  process_ = kNone;
  exit_code = static_cast<int>(code);
  return true;
}

void ChildProcess::interrupt() {
  // CTRL_C cannot be sent to a process group; CTRL_BREAK can, and the child's console
  // handler (interrupt.cpp) treats both alike. Without a shared console, stop it outright.
  if (running() && !::GenerateConsoleCtrlEvent(CTRL_BREAK_EVENT, id_))
    ::TerminateProcess(handle_of(process_), 130);
}

std::string own_program_path() {
  std::wstring path(32768, L'\0');
  const DWORD n = ::GetModuleFileNameW(nullptr, path.data(), static_cast<DWORD>(path.size()));
  path.resize(n);
  const int bytes =
      ::WideCharToMultiByte(CP_UTF8, 0, path.c_str(), -1, nullptr, 0, nullptr, nullptr);
  std::string out(static_cast<std::size_t>(bytes > 0 ? bytes - 1 : 0), '\0');
  ::WideCharToMultiByte(CP_UTF8, 0, path.c_str(), -1, out.data(), bytes, nullptr, nullptr);
  return out.empty() ? std::string("mocap-viewer.exe") : out;
}

}  // namespace mocap::platform
