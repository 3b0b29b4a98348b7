// TripleBuffer semantics on one thread: newest wins, nothing new means no take, overwrites.
#include <doctest/doctest.h>

#include "stream/model/frame.h"
#include "stream/net/triple_buffer.h"

using mocap::Frame;
using mocap::TripleBuffer;

TEST_CASE("take is false until something is published, then the value is read") {
  TripleBuffer<int> buffer;
  CHECK_FALSE(buffer.take());
  CHECK(buffer.read() == 0);
  buffer.write_slot() = 7;
  CHECK_FALSE(buffer.publish());  // nothing was overwritten
  CHECK(buffer.take());
  CHECK(buffer.read() == 7);
  CHECK_FALSE(buffer.take());  // nothing new: read() stays
  CHECK(buffer.read() == 7);
}

TEST_CASE("the newest published value wins and publish reports overwrites") {
  TripleBuffer<int> buffer;
  buffer.write_slot() = 1;
  CHECK_FALSE(buffer.publish());
  buffer.write_slot() = 2;
  CHECK(buffer.publish());  // 1 was never taken
  buffer.write_slot() = 3;
  CHECK(buffer.publish());  // nor was 2
  CHECK(buffer.take());
  CHECK(buffer.read() == 3);
  CHECK_FALSE(buffer.take());
  buffer.write_slot() = 4;
  CHECK_FALSE(buffer.publish());  // 3 was taken
  CHECK(buffer.take());
  CHECK(buffer.read() == 4);
}

TEST_CASE("the producer's slot is never the one the consumer reads") {
  TripleBuffer<Frame> buffer;
  for (std::uint32_t i = 1; i <= 20; ++i) {
    Frame& slot = buffer.write_slot();
    CHECK(&slot != &buffer.read());
    slot.frame_index = i;
    buffer.publish();
    if (i % 3 == 0) {
      CHECK(buffer.take());
      CHECK(buffer.read().frame_index == i);
    }
  }
  CHECK(buffer.take());
  CHECK(buffer.read().frame_index == 20);
}
