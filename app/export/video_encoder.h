// Encodes RGBA frames into a video file through FFmpeg's libraries: H.264 (libx264) in MP4,
// an animated GIF with a palette per frame, or VP9 in WebM, chosen by the file's extension.
// It knows nothing of OpenGL: a frame is width*height*4 bytes, top row first. The file is
// written aside (OUT.part) and renamed over OUT only by finish(), so an interrupted run
// never leaves a half-written OUT.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace mocap::app {

enum class VideoFormat { Mp4, Gif, Webm };

// .mp4 / .gif / .webm (case-insensitive); nullopt for anything else.
std::optional<VideoFormat> video_format_for(const std::filesystem::path& path);
const char* to_string(VideoFormat format);

// A frame rate as a fraction (1000/17 for a 0.017 s frame time).
struct FrameRate {
  int num = 60, den = 1;
  double value() const { return static_cast<double>(num) / den; }
};
// The closest fraction to 1 / frame_time with a small denominator (60/1, 1000/17, 125/1).
FrameRate frame_rate_of(double frame_time);

// GIF frame delays are whole hundredths of a second and players stretch 0.01 s ones to 0.1 s:
// the rate divided by the smallest whole number that brings it to 50 frames/s or less (every
// second frame of a 60 Hz take). Other formats keep `rate`.
FrameRate playable_rate(VideoFormat format, FrameRate rate, int* every_nth = nullptr);

struct VideoSettings {
  int width = 1280, height = 720;  // MP4 and WebM need both even
  FrameRate rate;
  int quality = 18;  // x264/VP9 constant rate factor (lower: better); GIF ignores it
};

class VideoEncoder {
 public:
  VideoEncoder();
  ~VideoEncoder();  // abandons an unfinished file (abort())
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Creates `path`.part and sets up the codec. False and `error` on failure (unknown
  // extension, odd size for MP4/WebM, a codec Debian's FFmpeg lacks, an unwritable folder).
  bool open(const std::filesystem::path& path, const VideoSettings& settings, std::string& error);
  // One frame shown at `index` frames of the rate (increasing; a gap makes the previous
  // frame last longer). False and `error` if the codec fails.
  bool write(const unsigned char* rgba, std::int64_t index, std::string& error);
  bool write(const unsigned char* rgba, std::string& error) { return write(rgba, next_, error); }
  // Flushes the codec, writes the trailer and renames OUT.part to OUT.
  bool finish(std::string& error);
  // Closes and deletes OUT.part (Ctrl+C, an error upstream). Safe to call at any time.
  void abort();

  bool is_open() const { return impl_ != nullptr; }
  std::int64_t frames_written() const { return written_; }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path part_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path path_;
  std::int64_t next_ = 0, written_ = 0;
};

}  // namespace mocap::app
