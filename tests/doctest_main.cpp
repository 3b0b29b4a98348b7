// The doctest entry point shared by every test program: a test case that only skipped exits
// with the skip code (CTest's SKIP_RETURN_CODE), so a skip is the test's own verdict.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <atomic>
#include <cstring>

#include "test_support.h"

namespace {

// Counts the test cases that ran and those that were nothing but a skip: a "SKIPPED:"
// message and no assertion passed or failed (an assertion beside a skip keeps its verdict).
struct SkipVerdict {
  int ran = 0;
  int only_skipped = 0;
  std::atomic<bool> skip_seen = false;  // a MESSAGE may come from a test's own thread
};
SkipVerdict g_verdict;

struct SkipListener : doctest::IReporter {
  explicit SkipListener(const doctest::ContextOptions&) {}
  void report_query(const doctest::QueryData&) override {}
  void test_run_start() override {}
  void test_run_end(const doctest::TestRunStats&) override {}
  void test_case_start(const doctest::TestCaseData&) override { g_verdict.skip_seen = false; }
  void test_case_reenter(const doctest::TestCaseData&) override {}
  void test_case_end(const doctest::CurrentTestCaseStats& st) override {
    ++g_verdict.ran;
    if (g_verdict.skip_seen && st.testCaseSuccess && st.numAssertsCurrentTest == 0)
      ++g_verdict.only_skipped;
  }
  void test_case_exception(const doctest::TestCaseException&) override {}
  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}
  void log_assert(const doctest::AssertData&) override {}
  void log_message(const doctest::MessageData& m) override {
    const char* text = m.m_string.c_str();
    if (std::strncmp(text, mocap::test::kSkipPrefix, std::strlen(mocap::test::kSkipPrefix)) == 0)
      g_verdict.skip_seen = true;
  }
  void test_case_skipped(const doctest::TestCaseData&) override {}
};

}  // namespace

DOCTEST_REGISTER_LISTENER("mocap_skip_verdict", 1, SkipListener);

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int rc = context.run();
  if (context.shouldExit() || rc != 0) return rc;
  // CTest runs one test case a process; run by hand, the code says skipped only when every
  // case that ran did.
  if (g_verdict.ran > 0 && g_verdict.only_skipped == g_verdict.ran)
    return mocap::test::kSkipExitCode;
  return rc;
}
