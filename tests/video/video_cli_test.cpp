// The real mocap-viewer's --video and --contact-sheet: the output is decoded with libavformat
// and checked for frame count, rate and size, and frame k against the headless screenshot
// of frame k (within a codec tolerance); Ctrl+C leaves no file; a live clip of the demo
// stream; the contact sheet against its golden image.
#ifdef MOCAP_VIEWER_EXE
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>

#include <stb/stb_easy_font.h>

#include "image_compare.h"
#include "test_support.h"
#include "video_decode.h"

namespace {

using mocap::test::output_dir;

struct Run {
  int exit_code = -1;
  std::string output;
};

std::string quoted(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

Run viewer(const std::string& args, const std::string& log_name) {
  const auto log = output_dir() / (log_name + ".log");
  const std::string command =
      "'" + std::string(MOCAP_VIEWER_EXE) + "' " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

std::string demo_clip() {
  return "'" + (mocap::test::source_dir() / "assets" / "demo.bvh").string() + "'";
}

// A 60-frame, 60 Hz take whose bounding box never changes: two corner posts fix it, and an
// arm turns a hand 6 degrees a frame inside it. The camera a screenshot of any frame frames
// is then the camera of the whole clip, so clip frame k and screenshot k must match.
std::string turning_clip() {
  const auto path = output_dir() / "turning-arm-60f.bvh";
  std::ofstream out(path);
  out << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
         "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "  JOINT PostA\n  {\n    OFFSET -50 0 -20\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    End Site\n    {\n      OFFSET 0 100 0\n    }\n  }\n"
         "  JOINT PostB\n  {\n    OFFSET 50 0 20\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    End Site\n    {\n      OFFSET 0 100 0\n    }\n  }\n"
         "  JOINT Arm\n  {\n    OFFSET 0 50 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    JOINT Hand\n    {\n      OFFSET 30 0 0\n      CHANNELS 3 Zrotation Xrotation "
         "Yrotation\n"
         "      End Site\n      {\n        OFFSET 10 0 0\n      }\n    }\n  }\n}\n"
         "MOTION\nFrames: 60\nFrame Time: 0.0166666667\n";
  for (int f = 0; f < 60; ++f)
    out << "0 0 0 0 0 0 0 0 0 0 0 0 " << f * 6 << " 0 0 " << -f * 3 << " 0 0\n";
  return quoted(path);
}

// Whether the caption strip at (x, y) of `sheet` (up to `width` px wide, `height` high) shows
// `text` and nothing else: the pixels in the caption colour are exactly the glyphs
// stb_easy_font makes of `text`, at twice their size, 4 px in from the strip's corner (as the
// sheet draws a caption that fits).
bool caption_shows(const mocap::test::Image& sheet, int x, int y, int width, int height,
                   const std::string& text) {
  std::vector<char> chars(text.begin(), text.end());
  chars.push_back('\0');
  std::vector<char> vertices(64 * 1024);
  const int quads = stb_easy_font_print(0, 0, chars.data(), nullptr, vertices.data(),
                                        static_cast<int>(vertices.size()));
  std::vector<bool> ink(static_cast<std::size_t>(width) * height, false);
  for (int q = 0; q < quads; ++q) {
    float v[4][4];
    std::memcpy(v, vertices.data() + static_cast<std::size_t>(q) * sizeof v, sizeof v);
    for (int py = 4 + static_cast<int>(v[0][1] * 2); py < 4 + static_cast<int>(v[2][1] * 2); ++py)
      for (int px = 4 + static_cast<int>(v[0][0] * 2); px < 4 + static_cast<int>(v[2][0] * 2); ++px)
        if (px < width && py < height) ink[static_cast<std::size_t>(py) * width + px] = true;
  }
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px) {
      const unsigned char* p = sheet.at(x + px, y + py);
      const bool text_colour = p[0] == 230 && p[1] == 232 && p[2] == 236;
      if (text_colour != ink[static_cast<std::size_t>(py) * width + px]) return false;
    }
  return true;
}

// The headless screenshot of frame `k` with the same view options.
std::vector<unsigned char> screenshot(int k, const std::string& view_args, const std::string& name,
                                      const std::string& clip) {
  const auto png = output_dir() / (name + "-shot-" + std::to_string(k) + ".png");
  const Run r = viewer("--headless --screenshot " + quoted(png) + " --frame " + std::to_string(k) +
                           " " + view_args + " " + clip,
                       name + "-shot");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return mocap::test::load_png(png).rgba;
}

// Exports `out` of the turning-arm take's frames 30..59 (every `nth` frame: a GIF plays at
// most 50 frames/s) and checks it picture by picture against screenshots of the same frames,
// and that where a frame 5 away differs, the picture is closer to its own frame.
void check_clip(const std::string& out_name, const char* codec, int nth, double max_mean) {
  const auto out = output_dir() / out_name;
  std::filesystem::remove(out);
  const std::string clip = turning_clip();
  const std::string view_args = "--size 320x180 --camera front --trail Hand --select Arm";
  const Run r = viewer(
      "--headless --video " + quoted(out) + " --range 30:59 " + view_args + " " + clip, out_name);
  INFO("mocap-viewer said: " << r.output);
  REQUIRE(r.exit_code == 0);
  const std::size_t count = 30 / static_cast<std::size_t>(nth);
  CHECK(r.output.find(std::to_string(count) + "/" + std::to_string(count) + " frames") !=
        std::string::npos);  // the progress bar
  CHECK_FALSE(std::filesystem::exists(out.string() + ".part"));
  const mocap::test::DecodedVideo v = mocap::test::decode_video(out);
  REQUIRE(v.error.empty());
  CHECK(v.codec == codec);
  CHECK(v.width == 320);
  CHECK(v.height == 180);
  REQUIRE(v.frames.size() == count);
  const double rate = 60.0 / nth;
  if (std::string(codec) != "gif") CHECK(av_q2d(v.rate) == doctest::Approx(rate).epsilon(0.001));
  CHECK(v.times_s[count - 1] - v.times_s[0] == doctest::Approx((count - 1) / rate).epsilon(0.03));
  // With the same --range, a screenshot's trail starts at the in frame as the clip's does.
  const std::string shot_args = view_args + " --range 30:59";
  for (std::size_t i : {std::size_t{0}, count / 2, count - 1}) {
    const int k = 30 + static_cast<int>(i) * nth;
    const auto& picture = v.frames[i];
    const auto shot = screenshot(k, shot_args, out_name, clip);
    const int near_k = k < 45 ? k + 5 : k - 5;
    const auto near_shot = screenshot(near_k, shot_args, out_name, clip);
    const auto d = mocap::test::frame_difference(picture, shot, 48);
    std::size_t changed = 0;
    const double closer = mocap::test::closer_to_first(picture, shot, near_shot, 48, &changed);
    INFO("frame " << k << ": mean " << d.mean << ", far " << d.far_fraction << "; of the "
                  << changed << " pixels frame " << near_k << " changes, " << closer
                  << " are closer to frame " << k);
    CHECK(d.mean < max_mean);
    CHECK(d.far_fraction < 0.005);
    CHECK(changed > 100);
    CHECK(closer > 0.9);
  }
}

}  // namespace

TEST_CASE("--video OUT.mp4: H.264 frames match the screenshots of the same frames") {
  check_clip("demo-30-59.mp4", "h264", 1, 2.5);
}

TEST_CASE("--video OUT.gif: a palette GIF, every second frame of 60 Hz, matching the screenshots") {
  check_clip("demo-30-59.gif", "gif", 2, 2.5);
}

TEST_CASE("--video OUT.webm: VP9 at the take's rate, --fps resamples") {
  const auto out = output_dir() / "demo-fps30.webm";
  std::filesystem::remove(out);
  // 60 frames of a 60 Hz take at 30 frames/s: frames 0, 2, ..., 58 (30 pictures).
  const Run r = viewer(
      "--headless --video " + quoted(out) + " --range 0:59 --fps 30 --size 160x90 " + demo_clip(),
      "demo-fps30");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const mocap::test::DecodedVideo v = mocap::test::decode_video(out);
  REQUIRE(v.error.empty());
  CHECK(v.codec == "vp9");
  CHECK(v.frames.size() == 30);
  CHECK(av_q2d(v.rate) == doctest::Approx(30.0));
}

TEST_CASE("--video refuses what it cannot write, and names why") {
  const auto dir = output_dir();
  Run r = viewer("--headless --video " + quoted(dir / "x.avi") + " " + demo_clip(), "video-avi");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("expected a .mp4, .gif or .webm") != std::string::npos);
  r = viewer("--headless --video " + quoted(dir / "odd.mp4") + " --size 321x180 " + demo_clip(),
             "video-odd");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("even width and height") != std::string::npos);
  r = viewer("--headless --video " + quoted(dir / "no-such-dir" / "x.mp4") + " " + demo_clip(),
             "video-nodir");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("cannot write") != std::string::npos);
  r = viewer("--headless --video " + quoted(dir / "nofile.mp4"), "video-nofile");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("needs a FILE.bvh") != std::string::npos);
}

TEST_CASE("Ctrl+C during --video leaves neither the clip nor its part file") {
  const auto out = output_dir() / "interrupted.mp4";
  const auto part = std::filesystem::path(out.string() + ".part");
  std::filesystem::remove(out);
  std::filesystem::remove(part);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    const std::string clip = (mocap::test::source_dir() / "assets" / "demo.bvh").string();
    execl(MOCAP_VIEWER_EXE, MOCAP_VIEWER_EXE, "--headless", "--video", out.c_str(), "--size",
          "320x180", clip.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Interrupt once the part file has frames in it (the encoder is running), within 30 s.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  const auto has_frames = [&] {
    std::error_code ec;
    return std::filesystem::file_size(part, ec) > 0 && !ec;
  };
  while (!has_frames() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  CHECK(has_frames());
  kill(child, SIGINT);
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  CHECK_FALSE(std::filesystem::exists(out));
  CHECK_FALSE(std::filesystem::exists(part));
}

TEST_CASE("--demo --video --duration: the live view at the stream's rate") {
  const auto out = output_dir() / "live-demo.mp4";
  std::filesystem::remove(out);
  const Run r = viewer("--headless --demo --video " + quoted(out) + " --duration 2 --size 160x90",
                       "live-demo-video");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("0 dropped") != std::string::npos);
  const mocap::test::DecodedVideo v = mocap::test::decode_video(out);
  REQUIRE(v.error.empty());
  CHECK(v.codec == "h264");
  CHECK(v.width == 160);
  REQUIRE(v.frames.size() >= 3);  // as many as the view rendered (llvmpipe sets the pace)
  // The demo sender streams at 60 Hz: the clip's rate is the one measured from the stream
  // (on a loaded machine the median gap may read a few % short), and ~2 s of it.
  // The rate the clip was encoded at, as the program says it ("... at N frames/s").
  CHECK(v.rate.num > 0);
  const auto at = r.output.find(" frames/s; ");
  REQUIRE(at != std::string::npos);
  const auto from = r.output.rfind(" at ", at);
  REQUIRE(from != std::string::npos);
  const double rate = std::stod(r.output.substr(from + 4, at - from - 4));
  CHECK(rate == doctest::Approx(60.0).epsilon(0.05));
  REQUIRE(v.times_s.size() == v.frames.size());
  CHECK(v.times_s.back() - v.times_s.front() == doctest::Approx(2.0).epsilon(0.4));
  // Pictures are placed at their frames' receive times: whole steps of the clip's frame time.
  for (std::size_t i = 1; i < v.times_s.size(); ++i) {
    const double steps = (v.times_s[i] - v.times_s[0]) * rate;
    CHECK(std::abs(steps - std::round(steps)) < 0.01);
  }
}

TEST_CASE("--contact-sheet: evenly spaced frames with numbers and times (golden)") {
  const auto png = output_dir() / "contact_sheet_demo.png";
  std::filesystem::remove(png);
  const Run r = viewer("--headless --contact-sheet " + quoted(png) +
                           " --count 6 --size 240x136 --camera side " + demo_clip(),
                       "contact_sheet_demo");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  CHECK(r.output.find("6 frames in 3 columns") != std::string::npos);
  mocap::test::check_golden("contact_sheet_demo", png);
  // Tile 0 is frame 0, pixel for pixel its screenshot (the sheet keeps that tile's camera
  // for every tile, so poses compare at one scale; the tiles 0, 96, 192, 287, 383, 479 are
  // checked by contact_sheet_frames and the golden).
  const mocap::test::Image sheet = mocap::test::load_png(png);
  const auto shot =
      screenshot(0, "--size 240x136 --camera side", "contact_sheet_demo", demo_clip());
  std::vector<unsigned char> tile(shot.size());
  for (int y = 0; y < 136; ++y)
    std::copy_n(sheet.at(4, 4 + y), 240 * 4, tile.begin() + y * 240 * 4);
  CHECK(mocap::test::frame_difference(tile, shot, 0).far_fraction == 0.0);
  // What the sheet means: --count 6 of 240x136 tiles in ceil(sqrt(6)) = 3 columns and 2 rows
  // (4 px gaps, a 22 px caption under each tile), and each tile's caption names its frame:
  // 6 frames spread evenly over the clip's 480 (0 .. 479, rounded), at 60 frames/s.
  REQUIRE(sheet.width == 4 + 3 * (240 + 4));
  REQUIRE(sheet.height == 4 + 2 * (136 + 22 + 4));
  for (int k = 0; k < 6; ++k) {
    const long frame = std::lround(k * 479.0 / 5.0);
    char caption[64];
    std::snprintf(caption, sizeof caption, "frame %ld  %.3f s", frame, frame / 60.0);
    const int x = 4 + (k % 3) * (240 + 4), y = 4 + (k / 3) * (136 + 22 + 4) + 136;
    CAPTURE(caption);
    CHECK(caption_shows(sheet, x, y, 240, 22, std::string(caption)));
    // The check tells captions apart: the next frame's caption is not what the tile shows.
    std::snprintf(caption, sizeof caption, "frame %ld  %.3f s", frame + 1, (frame + 1) / 60.0);
    CHECK_FALSE(caption_shows(sheet, x, y, 240, 22, std::string(caption)));
  }
}

#endif  // MOCAP_VIEWER_EXE
