// The encoder library without GL: GifPalette, VideoEncoder and the encoder thread on
// synthetic RGBA frames, decoded again with libavformat; the contact sheet's frame choice.
#include <atomic>
#include <cstring>
#include <thread>

#include "app/export/contact_sheet.h"
#include "app/export/gif_palette.h"
#include "app/export/video_encode_thread.h"
#include "app/export/video_encoder.h"
#include "test_support.h"
#include "video_decode.h"

namespace {

using mocap::app::GifPalette;
using mocap::app::VideoEncoder;
using mocap::app::VideoEncodeThread;
using mocap::app::VideoSettings;

// A frame with a moving bar: a different picture for every index.
std::vector<unsigned char> test_frame(int w, int h, int index) {
  std::vector<unsigned char> rgba(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      unsigned char* p = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      const bool bar = ((x + index * 4) % w) < w / 8;
      p[0] = bar ? 230 : static_cast<unsigned char>(20 + y);
      p[1] = bar ? 120 : 30;
      p[2] = bar ? 40 : static_cast<unsigned char>(40 + x / 4);
      p[3] = 255;
    }
  return rgba;
}

}  // namespace

TEST_CASE("GifPalette: few colours are kept exactly, many are reduced to 256") {
  const int w = 64, h = 32;
  std::vector<unsigned char> rgba(static_cast<std::size_t>(w) * h * 4);
  const unsigned char colours[5][3] = {
      {0, 0, 0}, {255, 255, 255}, {200, 40, 10}, {10, 90, 250}, {33, 34, 35}};
  for (int i = 0; i < w * h; ++i) {
    std::memcpy(&rgba[static_cast<std::size_t>(i) * 4], colours[(i / 7) % 5], 3);
    rgba[static_cast<std::size_t>(i) * 4 + 3] = 255;
  }
  GifPalette palette;
  CHECK(palette.build(rgba.data(), w, h) == 5);
  std::vector<unsigned char> indices(static_cast<std::size_t>(w) * h);
  palette.map(rgba.data(), w, h, indices.data(), w);
  for (int i = 0; i < w * h; ++i) {
    const std::uint32_t c = palette.colours()[indices[static_cast<std::size_t>(i)]];
    const unsigned char* want = colours[(i / 7) % 5];
    CHECK((c >> 16 & 255) == want[0]);
    CHECK((c >> 8 & 255) == want[1]);
    CHECK((c & 255) == want[2]);
    if ((c >> 16 & 255) != want[0]) break;
  }
  // A gradient of 65536 colours: 256 entries, each pixel within a few counts of its own.
  std::vector<unsigned char> ramp(256 * 256 * 4);
  for (int i = 0; i < 256 * 256; ++i) {
    ramp[static_cast<std::size_t>(i) * 4 + 0] = static_cast<unsigned char>(i & 255);
    ramp[static_cast<std::size_t>(i) * 4 + 1] = static_cast<unsigned char>(i >> 8);
    ramp[static_cast<std::size_t>(i) * 4 + 2] = 128;
    ramp[static_cast<std::size_t>(i) * 4 + 3] = 255;
  }
  GifPalette many;
  CHECK(many.build(ramp.data(), 256, 256) == 256);
  std::vector<unsigned char> ramp_indices(256 * 256);
  many.map(ramp.data(), 256, 256, ramp_indices.data(), 256);
  double error = 0;
  for (int i = 0; i < 256 * 256; ++i) {
    const std::uint32_t c = many.colours()[ramp_indices[static_cast<std::size_t>(i)]];
    error += std::abs(int(c >> 16 & 255) - (i & 255)) + std::abs(int(c >> 8 & 255) - (i >> 8));
  }
  CHECK(error / (256.0 * 256.0 * 2.0) < 8.0);  // 256 cells of 16x16: about 4 counts off
  // A colour the palette never saw maps to its nearest entry.
  const unsigned char orange[4] = {250, 130, 0, 255};
  unsigned char index = 0;
  palette.map(orange, 1, 1, &index, 1);
  CHECK(palette.colours()[index] == 0xffc8280au);  // {200, 40, 10} is the nearest
}

TEST_CASE("VideoEncoder: MP4 and GIF decode to the frames written, at the rate given") {
  const int w = 96, h = 64;
  for (const char* name : {"synthetic.mp4", "synthetic.gif", "synthetic.webm"}) {
    const auto path = mocap::test::output_dir() / name;
    VideoEncoder encoder;
    std::string error;
    VideoSettings settings;
    settings.width = w;
    settings.height = h;
    settings.rate = {25, 1};
    REQUIRE_MESSAGE(encoder.open(path, settings, error), error);
    CHECK(std::filesystem::exists(encoder.part_path()));
    for (int i = 0; i < 20; ++i) REQUIRE(encoder.write(test_frame(w, h, i).data(), error));
    REQUIRE_MESSAGE(encoder.finish(error), error);
    CHECK_FALSE(std::filesystem::exists(encoder.part_path()));
    const mocap::test::DecodedVideo v = mocap::test::decode_video(path);
    INFO(name);
    REQUIRE(v.error.empty());
    CHECK(v.width == w);
    CHECK(v.height == h);
    REQUIRE(v.frames.size() == 20);
    CHECK(v.times_s[19] - v.times_s[0] == doctest::Approx(19.0 / 25.0).epsilon(0.01));
    for (int i : {0, 7, 19}) {
      const auto d = mocap::test::frame_difference(v.frames[static_cast<std::size_t>(i)],
                                                   test_frame(w, h, i), 64);
      const auto other = mocap::test::frame_difference(v.frames[static_cast<std::size_t>(i)],
                                                       test_frame(w, h, i + 5), 64);
      INFO("frame " << i << " mean " << d.mean << " other " << other.mean);
      CHECK(d.mean < 4.0);
      CHECK(other.mean > 10.0);
    }
  }
}

TEST_CASE("VideoEncoder: a gap in the indices makes the previous frame last longer") {
  const auto path = mocap::test::output_dir() / "gaps.mp4";
  VideoEncoder encoder;
  std::string error;
  VideoSettings settings;
  settings.width = 64;
  settings.height = 32;
  settings.rate = {60, 1};
  REQUIRE(encoder.open(path, settings, error));
  for (int i : {0, 1, 5, 6, 30}) REQUIRE(encoder.write(test_frame(64, 32, i).data(), i, error));
  CHECK_FALSE(encoder.write(test_frame(64, 32, 0).data(), 3, error));  // out of order
  REQUIRE(encoder.finish(error));
  const mocap::test::DecodedVideo v = mocap::test::decode_video(path);
  REQUIRE(v.frames.size() == 5);
  CHECK(v.times_s[2] - v.times_s[0] == doctest::Approx(5.0 / 60.0).epsilon(0.01));
  CHECK(v.times_s[4] - v.times_s[0] == doctest::Approx(30.0 / 60.0).epsilon(0.01));
}

TEST_CASE("VideoEncoder: abort (or destruction) leaves no file") {
  const auto path = mocap::test::output_dir() / "aborted.gif";
  std::filesystem::remove(path);
  std::filesystem::path part;
  {
    VideoEncoder encoder;
    std::string error;
    VideoSettings settings;
    settings.width = 33;  // odd is fine for GIF
    settings.height = 17;
    REQUIRE(encoder.open(path, settings, error));
    part = encoder.part_path();
    REQUIRE(encoder.write(test_frame(33, 17, 0).data(), error));
    CHECK(std::filesystem::exists(part));
  }
  CHECK_FALSE(std::filesystem::exists(part));
  CHECK_FALSE(std::filesystem::exists(path));
}

TEST_CASE("VideoEncodeThread: the producer never waits, and every queued frame is encoded") {
  const int w = 64, h = 48;
  const auto path = mocap::test::output_dir() / "threaded.gif";
  VideoEncodeThread encoder(4);
  std::string error;
  VideoSettings settings;
  settings.width = w;
  settings.height = h;
  settings.rate = {30, 1};
  REQUIRE(encoder.open(path, settings, error));
  std::vector<std::vector<unsigned char>> frames;
  for (int i = 0; i < 40; ++i) frames.push_back(test_frame(w, h, i));
  // Without waiting: a full ring refuses and counts; what it took is encoded, in order.
  int accepted = 0;
  for (int i = 0; i < 40; ++i)
    accepted += encoder.push(frames[static_cast<std::size_t>(i)].data(), i, false);
  CHECK(static_cast<std::uint64_t>(accepted) + encoder.dropped() == 40);
  CHECK(encoder.peak_queued() <= 4);
  // Waiting when full (a file export): nothing is dropped.
  const std::uint64_t dropped_before = encoder.dropped();
  for (int i = 40; i < 80; ++i)
    CHECK(encoder.push(frames[static_cast<std::size_t>(i % 40)].data(), i, true));
  CHECK(encoder.dropped() == dropped_before);
  REQUIRE_MESSAGE(encoder.finish(error), error);
  CHECK(encoder.encoded() == static_cast<std::uint64_t>(accepted) + 40);
  const mocap::test::DecodedVideo v = mocap::test::decode_video(path);
  CHECK(v.frames.size() == static_cast<std::size_t>(accepted) + 40);
}

TEST_CASE("VideoEncoder: bad names and sizes are refused with the reason") {
  VideoEncoder encoder;
  std::string error;
  VideoSettings settings;
  CHECK_FALSE(encoder.open(mocap::test::output_dir() / "x.mkv", settings, error));
  CHECK(error.find("expected a .mp4, .gif or .webm") != std::string::npos);
  settings.width = 101;
  CHECK_FALSE(encoder.open(mocap::test::output_dir() / "x.mp4", settings, error));
  CHECK(error.find("even width and height") != std::string::npos);
  settings.width = 100;
  CHECK_FALSE(encoder.open(mocap::test::output_dir() / "missing" / "x.mp4", settings, error));
  CHECK(error.find("cannot write") != std::string::npos);
  CHECK(mocap::app::frame_rate_of(0.017).num == 1000);
  CHECK(mocap::app::frame_rate_of(0.017).den == 17);
  CHECK(mocap::app::frame_rate_of(0.008).num == 125);
  CHECK(mocap::app::frame_rate_of(1.0 / 60.0).num == 60);
}

TEST_CASE("contact_sheet_frames: evenly spaced, both ends, or every N") {
  using mocap::app::contact_sheet_frames;
  CHECK(contact_sheet_frames(0, 479, 0, 6) == std::vector<std::size_t>{0, 96, 192, 287, 383, 479});
  CHECK(contact_sheet_frames(10, 12, 0, 12) == std::vector<std::size_t>{10, 11, 12});
  CHECK(contact_sheet_frames(5, 5, 0, 4) == std::vector<std::size_t>{5});
  CHECK(contact_sheet_frames(0, 100, 30, 0) == std::vector<std::size_t>{0, 30, 60, 90});
  CHECK(contact_sheet_frames(0, 100, 0, 0).empty());
  mocap::app::ContactSheet sheet(6, 40, 30);
  CHECK(sheet.columns() == 3);
  CHECK(sheet.rows() == 2);
  CHECK(sheet.width() == 4 + 3 * 44);
  CHECK(mocap::app::contact_sheet_caption(120, 2.0) == "frame 120  2.000 s");
}
