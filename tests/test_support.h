// Helpers for tests: where the shared recordings are, and skipping when they are absent.
#pragma once
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

// Built with AddressSanitizer or ThreadSanitizer: slower, and with more memory of its own.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MOCAP_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define MOCAP_SANITIZED 1
#endif
#endif

namespace mocap::test {

#ifdef MOCAP_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

// The prefix that runs a child program in a window under Xvfb. Mesa's GLX/DRI stack leaves
// a few allocations at exit that LeakSanitizer cannot attribute (unsymbolised frames), so
// leak checking is off for those child runs only; libLLVM's own new/free mismatch is not ours.
inline constexpr const char* kXvfbRun =
    "env ASAN_OPTIONS=detect_leaks=0:alloc_dealloc_mismatch=0:abort_on_error=1 "
    "xvfb-run -a -s '-screen 0 640x480x24' ";

inline std::filesystem::path shared_data_dir() {
  return MOCAP_SHARED_DATA_DIR;
}
inline std::filesystem::path source_dir() {
  return MOCAP_SOURCE_DIR;
}
inline std::filesystem::path output_dir() {
  return MOCAP_TEST_OUTPUT_DIR;
}

// A test case that cannot run says MESSAGE("SKIPPED: reason") and returns. When nothing else
// in it asserted, its program exits with kSkipExitCode (tests/doctest_main.cpp), which CTest
// reports as skipped (SKIP_RETURN_CODE); beside a passing or failing assertion the case keeps
// that verdict and the skipped part is still named in its output.
inline constexpr const char* kSkipPrefix = "SKIPPED:";
inline constexpr int kSkipExitCode = MOCAP_TEST_SKIP_EXIT_CODE;

// True when ../shared/data/ exists; otherwise says it is skipped and the caller returns.
inline bool have_shared_data() {
  if (std::filesystem::is_directory(shared_data_dir() / "bvh")) return true;
  MESSAGE("SKIPPED: ../shared/data/bvh is absent (" << shared_data_dir().string() << ")");
  return false;
}

}  // namespace mocap::test
