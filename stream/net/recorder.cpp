// Recorder: BVH text written with POSIX write/pwrite so that the Frames count can be patched
// in place; whatever reached write() survives a killed process (the kernel has it).
#include "stream/net/recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "stream/bvh/bvh_writer.h"

namespace mocap {

namespace {
constexpr double kDefaultFrameTime = 1.0 / 60.0;
}

double snap_frame_time(double measured) {
  if (!(measured > 0.0)) return measured;
  for (double hz : {24.0, 25.0, 30.0, 50.0, 60.0, 90.0, 100.0, 120.0, 125.0, 240.0}) {
    const double t = 1.0 / hz;
    if (std::fabs(measured - t) <= 0.02 * t) return t;
  }
  return measured;
}

Recorder::Recorder() : Recorder(Options{}) {}
Recorder::Recorder(Options options) : options_(options) {}
Recorder::~Recorder() {
  stop();
}

bool Recorder::start(const std::string& path, const Skeleton& header, double frame_time) {
  stop();
  error_.clear();
  frames_ = flushed_frames_ = rejected_ = timed_frames_ = 0;
  first_time_ns_ = last_time_ns_ = last_flush_ns_ = 0;
  path_ = path;
  values_per_frame_ = header.values_per_frame;
  if (values_per_frame_ == 0) {
    error_ = "recorder: the header has no channels";
    return false;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    error_ = "recorder: cannot create " + path + ": " + std::strerror(errno);
    return false;
  }
  fd_ = fd;

  std::string text = bvh_header_text(header);
  text += "Frames: ";
  frames_offset_ = text.size();
  text.append(kFramesFieldWidth, ' ');
  text[frames_offset_] = '0';
  text += "\nFrame Time: ";
  frame_time_offset_ = text.size();
  char number[64];
  const int n = std::snprintf(number, sizeof number, "%.*g", 9,
                              frame_time > 0.0 ? frame_time : kDefaultFrameTime);
  std::string field(number, static_cast<std::size_t>(n));
  field.resize(kFrameTimeFieldWidth, ' ');
  text += field;
  text += '\n';
  if (!write_all(text.data(), text.size())) return false;

  // A motion line is at most ~16 characters a value; reserve enough that append() never
  // reallocates between flushes.
  buffer_.clear();
  buffer_.reserve(options_.flush_bytes + values_per_frame_ * 20 + 64);
  return true;
}

bool Recorder::append(std::span<const float> values, std::int64_t time_ns) {
  if (fd_ < 0) return false;
  if (values.size() != values_per_frame_) {
    ++rejected_;
    return false;
  }
  append_motion_line(values, buffer_);
  ++frames_;
  if (time_ns != 0) {
    if (timed_frames_ == 0) {
      first_time_ns_ = time_ns;
      if (last_flush_ns_ == 0) last_flush_ns_ = time_ns;
    }
    last_time_ns_ = time_ns;
    ++timed_frames_;
  }
  if (buffer_.size() >= options_.flush_bytes) return flush();
  if (time_ns != 0) flush_if_due(time_ns);
  return fd_ >= 0;
}

void Recorder::flush_if_due(std::int64_t now_ns) {
  if (fd_ < 0) return;
  if (last_flush_ns_ == 0) {
    last_flush_ns_ = now_ns;
    return;
  }
  if (static_cast<double>(now_ns - last_flush_ns_) >= options_.flush_interval_s * 1e9) {
    last_flush_ns_ = now_ns;
    flush();
  }
}

bool Recorder::flush() {
  if (fd_ < 0) return false;
  if (frames_ == flushed_frames_) return true;
  // Lines first, then the count: at every instant the count never exceeds the lines.
  if (!write_all(buffer_.data(), buffer_.size())) return false;
  buffer_.clear();
  if (!patch_frames(frames_)) return false;
  flushed_frames_ = frames_;
  return true;
}

void Recorder::stop(double frame_time) {
  if (fd_ < 0) return;
  flush();
  if (fd_ >= 0) {
    double t = frame_time;
    if (!(t > 0.0)) t = snap_frame_time(measured_frame_time());
    if (t > 0.0) patch_frame_time(t);
  }
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

double Recorder::elapsed_s() const {
  return timed_frames_ > 0 ? static_cast<double>(last_time_ns_ - first_time_ns_) * 1e-9 : 0.0;
}

double Recorder::measured_frame_time() const {
  if (timed_frames_ < 2) return 0.0;
  return elapsed_s() / static_cast<double>(timed_frames_ - 1);
}

bool Recorder::write_all(const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      error_ = "recorder: write to " + path_ + " failed: " + std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool Recorder::patch(std::uint64_t offset, const char* text, std::size_t width) {
  char field[32];
  std::memset(field, ' ', sizeof field);
  std::memcpy(field, text, std::min(std::strlen(text), width));
  std::size_t done = 0;
  while (done < width) {
    const ssize_t n = ::pwrite(fd_, field + done, width - done, static_cast<off_t>(offset + done));
    if (n < 0) {
      if (errno == EINTR) continue;
      error_ = "recorder: patching " + path_ + " failed: " + std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool Recorder::patch_frames(std::uint64_t frames) {
  char text[32];
  std::snprintf(text, sizeof text, "%llu", static_cast<unsigned long long>(frames));
  return patch(frames_offset_, text, kFramesFieldWidth);
}

bool Recorder::patch_frame_time(double frame_time) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", 9, frame_time);
  return patch(frame_time_offset_, text, kFrameTimeFieldWidth);
}

}  // namespace mocap
