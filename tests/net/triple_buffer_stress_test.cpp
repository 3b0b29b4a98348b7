// TripleBuffer under two threads: frames are never torn and never go backwards (run under TSan).
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "stream/model/frame.h"
#include "stream/net/triple_buffer.h"

using mocap::Frame;
using mocap::TripleBuffer;

namespace {

#if defined(__SANITIZE_THREAD__)
constexpr std::uint32_t kFrames = 500'000;  // TSan is ~20x slower
#else
constexpr std::uint32_t kFrames = 1'000'000;
#endif
constexpr std::uint32_t kValues = 354;

// Every value is derived from the frame index: a torn frame mixes two indices.
void fill(Frame& f, std::uint32_t index) {
  f.frame_index = index;
  f.value_count = kValues;
  for (std::uint32_t k = 0; k < kValues; ++k) f.values[k] = static_cast<float>(index + k);
  f.sequence = index;
}
bool consistent(const Frame& f) {
  if (f.value_count != kValues || f.sequence != f.frame_index) return false;
  for (std::uint32_t k = 0; k < kValues; ++k)
    if (f.values[k] != static_cast<float>(f.frame_index + k)) return false;
  return true;
}

}  // namespace

TEST_CASE("a producer and a consumer thread: no torn frame, indices only go forward") {
  static TripleBuffer<Frame> buffer;  // ~13 KB: not on the stack
  std::atomic<bool> done{false}, consumer_ready{false};
  std::uint64_t overwritten = 0;

  std::thread producer([&] {
    while (!consumer_ready.load(std::memory_order_acquire)) std::this_thread::yield();
    for (std::uint32_t i = 1; i <= kFrames; ++i) {
      fill(buffer.write_slot(), i);
      overwritten += buffer.publish() ? 1 : 0;
      // On a loaded 2-core machine let the consumer run now and then, so that reads and
      // writes really overlap many times.
      if (i % 512 == 0) std::this_thread::yield();
    }
    done.store(true, std::memory_order_release);
  });

  std::uint64_t taken = 0, torn = 0, backwards = 0;
  std::uint32_t last = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  consumer_ready.store(true, std::memory_order_release);
  while (std::chrono::steady_clock::now() < deadline) {
    const bool finished = done.load(std::memory_order_acquire);
    if (buffer.take()) {
      ++taken;
      const Frame& f = buffer.read();
      torn += consistent(f) ? 0 : 1;
      backwards += f.frame_index <= last ? 1 : 0;
      last = f.frame_index;
    } else if (finished) {
      break;  // the producer is done and its last frame has been taken
    }
  }
  producer.join();
  MESSAGE("published " << kFrames << ", taken " << taken << ", overwritten " << overwritten);
  CHECK(torn == 0);
  CHECK(backwards == 0);
  CHECK(last == kFrames);
  CHECK(taken + overwritten == kFrames);  // every frame was either taken or replaced
  CHECK(taken > 100);
}
