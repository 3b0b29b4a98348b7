// Lossless recording of a live stream to a .bvh file: one motion line per received frame,
// flushed at least once a second so that a killed process leaves a recoverable file.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "stream/model/skeleton.h"

namespace mocap {

// Not thread-safe: one thread (the network thread) owns it. Allocation happens in start()
// only; append() writes into a buffer reserved there.
class Recorder {
 public:
  struct Options {
    double flush_interval_s = 1.0;         // at most this long between writes to the file
    std::size_t flush_bytes = 256 * 1024;  // or when this much text is buffered
  };

  Recorder();
  explicit Recorder(Options options);
  ~Recorder();  // stop()
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Creates (truncates) `path` and writes `header` with a "Frames:" and a "Frame Time:"
  // field of fixed width, patched in place at every flush and at stop. frame_time <= 0:
  // unknown yet; 1/60 is written until stop() patches the measured rate in.
  // Returns false and sets error() on failure. A recording in progress is stopped first.
  bool start(const std::string& path, const Skeleton& header, double frame_time);

  // Appends one frame (a motion line). `time_ns` (steady clock, 0 if unknown) measures the
  // rate and drives the once-a-second flush. Returns false when not recording or when the
  // count does not match the header (counted in rejected()).
  bool append(std::span<const float> values, std::int64_t time_ns);

  // Writes buffered lines if the last flush is older than flush_interval_s (call it now
  // and then even when no frames arrive, so the tail of a recording reaches the file).
  void flush_if_due(std::int64_t now_ns);
  // Writes buffered lines, then patches the Frames count. The file is a valid BVH after it.
  bool flush();
  // Final flush, patches "Frame Time:" (frame_time > 0: that value; otherwise the measured
  // rate if there are two or more timed frames; otherwise what start() wrote) and closes.
  void stop(double frame_time = 0.0);

  bool recording() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  std::uint64_t frames_written() const { return frames_; }  // appended (buffered or written)
  std::uint64_t frames_flushed() const { return flushed_frames_; }
  std::uint64_t rejected() const { return rejected_; }
  std::size_t values_per_frame() const { return values_per_frame_; }
  // Seconds between the first and the last appended frame's time stamps.
  double elapsed_s() const;
  // Mean interval of the appended frames (0 when unknown).
  double measured_frame_time() const;
  // The last error (open or write failure); empty if none.
  const std::string& error() const { return error_; }

  // Width of the patched "Frames:" number, right-padded with spaces.
  static constexpr std::size_t kFramesFieldWidth = 10;
  static constexpr std::size_t kFrameTimeFieldWidth = 16;

 private:
  bool write_all(const char* data, std::size_t size);
  bool patch(std::uint64_t offset, const char* text, std::size_t width);
  bool patch_frames(std::uint64_t frames);
  bool patch_frame_time(double frame_time);

  Options options_;
  int fd_ = -1;
  std::string path_;
  std::string error_;
  std::string buffer_;  // motion lines not yet written
  std::size_t values_per_frame_ = 0;
  std::uint64_t frames_offset_ = 0;      // file offset of the Frames number
  std::uint64_t frame_time_offset_ = 0;  // file offset of the Frame Time number
  std::uint64_t frames_ = 0, flushed_frames_ = 0, rejected_ = 0;
  std::int64_t first_time_ns_ = 0, last_time_ns_ = 0, last_flush_ns_ = 0;
  std::uint64_t timed_frames_ = 0;
};

// Snaps a measured frame time to 1/rate for a usual rate (24, 25, 30, 50, 60, 90, 100,
// 120, 125, 240 Hz) when within 2 %; otherwise returns it unchanged.
double snap_frame_time(double measured);

}  // namespace mocap
