// Lock-free single-producer / single-consumer exchange of the newest value.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace mocap {

// Three slots: one the producer writes, one the consumer reads, and one "middle" slot
// that is swapped atomically. The producer never waits; the consumer always gets the
// newest complete value, never a torn one. No allocation after construction.
template <class T>
class TripleBuffer {
  static_assert(std::is_default_constructible_v<T>);

 public:
  // Producer: the slot to fill. Valid until publish().
  T& write_slot() { return slots_[write_].value; }
  // Producer: makes the filled slot the newest. Returns true if the previous published
  // value was never taken by the consumer (it has been overwritten).
  bool publish() {
    const std::uint8_t old =
        middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
    write_ = old & kIndex;
    return (old & kFresh) != 0;
  }
  // Consumer: takes the newest published value if there is one since the last take.
  // Returns true and updates read() when there was.
  bool take() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t old = middle_.exchange(read_, std::memory_order_acq_rel);
    read_ = old & kIndex;
    return true;
  }
  // Consumer: the value last taken (default-constructed before the first take).
  const T& read() const { return slots_[read_].value; }

 private:
  static constexpr std::uint8_t kIndex = 0x3, kFresh = 0x4;
  // Each slot and each index on its own cache line: the producer writing its slot or index
  // does not invalidate the line the consumer is reading (no false sharing).
  static constexpr std::size_t kCacheLine = 64;
  struct alignas(kCacheLine) Slot {
    T value{};
  };
  Slot slots_[3]{};
  alignas(kCacheLine) std::uint8_t write_ = 0;               // producer-owned
  alignas(kCacheLine) std::uint8_t read_ = 1;                // consumer-owned
  alignas(kCacheLine) std::atomic<std::uint8_t> middle_{2};  // shared: index | fresh flag
};

}  // namespace mocap
