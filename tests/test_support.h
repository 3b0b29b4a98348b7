// Helpers for tests: where the shared recordings are, and skipping when they are absent.
#pragma once
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

namespace mocap::test {

inline std::filesystem::path shared_data_dir() { return MOCAP_SHARED_DATA_DIR; }
inline std::filesystem::path source_dir() { return MOCAP_SOURCE_DIR; }
inline std::filesystem::path output_dir() { return MOCAP_TEST_OUTPUT_DIR; }

// True when ../shared/data/ exists; otherwise prints "SKIPPED: ..." (CTest reports the
// test as skipped) and the caller returns.
inline bool have_shared_data() {
  if (std::filesystem::is_directory(shared_data_dir() / "bvh")) return true;
  MESSAGE("SKIPPED: ../shared/data/bvh is absent (" << shared_data_dir().string() << ")");
  return false;
}

}  // namespace mocap::test
