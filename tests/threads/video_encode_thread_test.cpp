// The video encoder thread under ThreadSanitizer (the tsan stage runs this suite): a producer
// thread pushes frames into VideoEncodeThread's ring as a live view does, a second thread
// reads its counters as the status line does, the encoder thread writes a real H.264 file,
// which is decoded again and compared with what was pushed.
#include <doctest/doctest.h>

#if MOCAP_HAS_VIDEO
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "app/export/video_encode_thread.h"
#include "test_support.h"
#include "video/video_decode.h"

namespace {

using mocap::app::VideoEncodeThread;
using mocap::app::VideoSettings;

// A frame with a moving bar and a flat colour that says its index: every picture differs.
std::vector<unsigned char> indexed_frame(int w, int h, int index) {
  std::vector<unsigned char> rgba(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      unsigned char* p = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      const bool bar = ((x + index * 6) % w) < w / 6;
      p[0] = bar ? 240 : static_cast<unsigned char>(10 + 3 * index);
      p[1] = bar ? 200 : 40;
      p[2] = bar ? 30 : static_cast<unsigned char>(200 - 2 * index);
      p[3] = 255;
    }
  return rgba;
}

}  // namespace

TEST_CASE("VideoEncodeThread: a producer thread and the encoder thread make a real MP4") {
  const int w = 96, h = 64, count = 48;
  const auto path = mocap::test::output_dir() / "threads_encode.mp4";
  std::filesystem::remove(path);
  std::vector<std::vector<unsigned char>> frames;
  for (int i = 0; i < count; ++i) frames.push_back(indexed_frame(w, h, i));

  VideoEncodeThread encoder(3);  // a small ring, so it fills and both push modes are used
  VideoSettings settings;
  settings.width = w;
  settings.height = h;
  settings.rate = {30, 1};
  std::string error;
  REQUIRE_MESSAGE(encoder.open(path, settings, error), error);

  // The producer: the first half as a live view (never waits, a full ring drops), the
  // second half as a file export (waits for a slot). It records which frames were taken.
  std::vector<int> taken;
  std::atomic<bool> producing{true};
  std::thread producer([&] {
    for (int i = 0; i < count; ++i) {
      const bool wait = i >= count / 2;
      if (encoder.push(frames[static_cast<std::size_t>(i)].data(), i, wait)) taken.push_back(i);
    }
    producing = false;
  });
  // A reader of the counters while both threads run, as the window's status line is.
  std::uint64_t seen_encoded = 0;
  std::size_t seen_peak = 0;
  bool seen_failed = false;
  std::thread watcher([&] {
    while (producing) {
      seen_encoded = std::max(seen_encoded, encoder.encoded());
      seen_peak = std::max(seen_peak, encoder.queued());
      seen_failed = seen_failed || encoder.failed();
      std::this_thread::yield();
    }
  });
  producer.join();
  watcher.join();
  REQUIRE_MESSAGE(encoder.finish(error), error);

  CHECK_FALSE(seen_failed);
  CHECK(seen_peak <= 3);
  CHECK(seen_encoded <= encoder.encoded());
  CHECK(taken.size() + encoder.dropped() == static_cast<std::size_t>(count));
  CHECK(taken.size() >= static_cast<std::size_t>(count / 2));  // nothing dropped while waiting
  CHECK(encoder.encoded() == taken.size());
  CHECK(std::filesystem::exists(path));
  CHECK_FALSE(std::filesystem::exists(path.string() + ".part"));

  // The file holds every frame taken, in order (a gap lengthens the frame before it).
  const mocap::test::DecodedVideo v = mocap::test::decode_video(path);
  REQUIRE_MESSAGE(v.error.empty(), v.error);
  CHECK(v.codec == "h264");
  CHECK(v.width == w);
  CHECK(v.height == h);
  REQUIRE(v.frames.size() == taken.size());
  for (std::size_t k = 0; k < taken.size(); ++k) {
    const auto d =
        mocap::test::frame_difference(v.frames[k], frames[static_cast<std::size_t>(taken[k])], 48);
    CHECK_MESSAGE(d.mean < 8.0, "frame ", k, " (pushed as ", taken[k], ") mean ", d.mean);
    CHECK(v.times_s[k] == doctest::Approx(taken[k] / 30.0).epsilon(0.001));
  }
}
#endif
