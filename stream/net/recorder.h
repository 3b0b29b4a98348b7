// Lossless recording of a live stream: every avatar to its own take file (take.bvh,
// take.avatar<k>.bvh; a layout change opens take.part2.bvh ...), text values with the
// sender's own decimals, binary values bit-exact. Lines are formatted on the network
// thread and written by a TakeWriter thread; "Frames:" and "Frame Time:" (the sender's rate,
// measured over the take by a RateEstimator) are patched at every block, so a killed process
// leaves takes that play at the stream's rate.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "stream/model/frame.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/model/skeleton.h"
#include "stream/analysis/rate_estimator.h"
#include "stream/net/take_writer.h"

namespace mocap {

template <std::size_t N>
using FixedText = std::array<char, N>;  // NUL-terminated, truncated to fit

template <std::size_t N>
void set_text(FixedText<N>& dst, std::string_view src) {
  const std::size_t n = std::min(src.size(), N - 1);
  for (std::size_t i = 0; i < n; ++i) dst[i] = src[i];
  dst[n] = '\0';
}

// What and how to record. The header of each take follows its avatar's value count (a
// Neuron layout of `variant`/`order` for 180/186/354/360; `generic_header` when its count
// matches).
struct RecordRequest {
  std::string path;  // avatar 0's take; the others are named after it
  NeuronVariant variant = NeuronVariant::AxisNeuron;
  EulerOrder order = EulerOrder::YXZ;
  std::optional<Skeleton> generic_header;
  double frame_time = 0.0;  // > 0: written as is; 0: measured from the stream
  // Written while the stream's rate cannot be measured (every frame in one burst, too few).
  double fallback_frame_time = 1.0 / 60.0;
  bool overwrite = false;   // replace existing files (otherwise an existing path is refused)
};

// The file of (avatar, part): part 1 of avatar 0 is `base` itself; "take.bvh" gives
// "take.avatar2.bvh", "take.part2.bvh", "take.avatar2.part3.bvh".
std::string take_path(const std::string& base, std::uint32_t avatar, std::uint32_t part);

// A new take's path in `folder` (the window's default): take-YYYY-MM-DD_HH-MM-SS.bvh in
// the local time `now`, with "-2", "-3", ... appended while that name or any file of its
// recording (take_path's ".avatar<k>" and ".part<n>" names) exists, so no take is ever
// reused. Empty if 1000 names are taken.
std::string new_take_path(const std::string& folder, std::time_t now);

// The path of a take name typed by the operator: a bare name goes into `folder` (the takes
// folder), a name with a folder goes where it says; ".bvh" is added when it has no extension.
std::string typed_take_path(const std::string& typed, const std::string& folder);

// One take file, as the status shows it. Trivially copyable.
struct TakeStatus {
  std::uint32_t avatar = 0;
  std::uint32_t part = 1;
  std::uint32_t value_count = 0;
  FixedText<256> path{};
  std::uint64_t frames = 0;          // appended (queued or on disk)
  std::uint64_t frames_on_disk = 0;  // written and counted in "Frames:"
  std::uint64_t overflow = 0;        // refused: the write queue was full
  std::uint64_t lost = 0;            // queued but not written (a write error)
  double frame_time = 0.0;           // what "Frame Time:" says
  bool rate_measured = false;        // frame_time is the stream's (else the fallback)
  double slowest_hz = 0.0, fastest_hz = 0.0;  // over the take's blocks (0: none complete)
  bool rate_changed = false;         // they differ by more than RateEstimator::kChangeRatio
  bool created = false;              // the file exists
  bool open = false;                 // still receiving frames
  bool closed = false;               // closed, everything written
  FixedText<160> error{};
  // Written, closed, at least one frame, nothing refused or lost.
  bool ok() const {
    return created && closed && error[0] == '\0' && frames_on_disk > 0 && overflow == 0 &&
           lost == 0 && frames_on_disk == frames;
  }
};

// Not thread-safe: the network thread owns it (the writer thread is its own business).
// No allocation per frame: lines are formatted into a buffer reserved at construction.
class Recorder {
 public:
  struct Options {
    double flush_interval_s = 1.0;  // at most this long before lines reach the writer
    TakeWriter::Options writer;
  };
  static constexpr std::size_t kMaxTakes = 32;

  Recorder();
  explicit Recorder(Options options);
  ~Recorder();  // stop(), then waits until every take is written and closed
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Starts a recording (a running one is stopped first). Nothing is created until an
  // avatar's first frame tells its layout, but an existing `path` (without overwrite) and
  // a missing folder are refused now: false, with error().
  bool start(RecordRequest request);
  // Why start() would refuse `request` (empty: it would not). Creates nothing.
  static std::string refusal(const RecordRequest& request);
  // One frame of `avatar`, stamped `time_ns` (steady clock; 0: unknown). `text_values`:
  // the value tokens of a text frame as the sender wrote them (written verbatim, one space
  // apart), empty for a binary frame (its floats are written in shortest round-trip form).
  // `sender_frame`: the sender's frame index, when it sends one (the rate is measured
  // against it, so lost frames do not read as a slower rate).
  void append(std::uint32_t avatar, std::span<const float> values, std::int64_t time_ns,
              std::string_view text_values = {}, std::optional<std::uint32_t> sender_frame = {});
  void append(const Frame& frame) {
    append(frame.avatar_index, frame.view(), frame.receive_time_ns, frame.text_values,
           frame.sender_frame_index ? std::optional<std::uint32_t>(frame.frame_index)
                                    : std::nullopt);
  }
  // Hands buffered lines to the writer when the last hand-off is older than the interval.
  void flush_if_due(std::int64_t now_ns);
  // Hands every take's buffered lines to the writer now.
  void flush();
  // Closes every take (final patch, fsync, close happen on the writer thread).
  void stop();
  // Blocks until the writer has written and closed everything handed to it.
  void wait();

  bool recording() const { return active_; }
  const std::string& path() const { return request_.path; }
  std::size_t take_count() const { return takes_.size(); }
  // Refreshed from the writer (takes its mutex).
  TakeStatus take_status(std::size_t i) const;
  // Frames no take could hold: no header for their count, or more than kMaxTakes takes.
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t frames() const { return frames_; }  // appended to some take
  std::uint64_t queued_bytes() const { return writer_->queued_bytes(); }
  std::uint64_t queue_capacity_bytes() const { return writer_->queue_capacity_bytes(); }
  // Seconds between the first and the last appended frame.
  double elapsed_s() const;
  const std::string& error() const { return error_; }  // the last failure; empty if none

  // Widths of the patched "Frames:" and "Frame Time:" fields, right-padded with spaces.
  static constexpr std::size_t kFramesFieldWidth = 10;
  static constexpr std::size_t kFrameTimeFieldWidth = 16;

 private:
  struct Take {
    int id = -1;  // TakeWriter's
    std::uint32_t avatar = 0, part = 1;
    std::size_t values = 0;
    std::string path;
    std::uint64_t frames = 0, overflow = 0;
    bool open = false;
    RateEstimator rate;
  };

  Take* take_for(std::uint32_t avatar, std::size_t values);
  Take* open_take(std::uint32_t avatar, std::uint32_t part, std::size_t values);
  double frame_time_of(const Take& t) const;
  void close_take(Take& t);

  Options options_;
  std::unique_ptr<TakeWriter> writer_;
  RecordRequest request_;
  bool active_ = false;
  std::vector<Take> takes_;  // reserved to kMaxTakes: pointers stay valid
  std::string line_;         // the motion line being formatted
  std::string error_;
  std::uint64_t frames_ = 0, rejected_ = 0;
  std::int64_t first_ns_ = 0, last_ns_ = 0, last_flush_ns_ = 0;
};

// Snaps a measured frame time to 1/rate for a usual rate (24, 25, 30, 50, 60, 90, 96, 100,
// 120, 125, 240 Hz) when within 0.5 %; otherwise returns it unchanged.
double snap_frame_time(double measured);

}  // namespace mocap
