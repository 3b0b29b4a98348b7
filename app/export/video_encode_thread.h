// A VideoEncoder on its own thread behind a single-producer ring of frame buffers, so the
// thread that renders (a live view) never waits for the codec: push() copies the frame into
// a free slot and returns. Slot buffers are allocated on first use only; the ring holds at
// most `capacity` frames, which bounds memory (a full ring refuses the frame and counts it,
// or, for a file export that may wait, blocks until a slot frees).
#pragma once
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/export/video_encoder.h"

namespace mocap::app {

class VideoEncodeThread {
 public:
  explicit VideoEncodeThread(std::size_t capacity = 32);
  ~VideoEncodeThread();  // abandons an unfinished file
  VideoEncodeThread(const VideoEncodeThread&) = delete;
  VideoEncodeThread& operator=(const VideoEncodeThread&) = delete;

  // Opens the file (on the caller's thread, so errors come back here) and starts the worker.
  bool open(const std::filesystem::path& path, const VideoSettings& settings, std::string& error);
  // Queues one frame (width*height*4 bytes) shown at `index` frames of the rate. With
  // `wait_when_full` false a full ring drops the frame (counted in dropped()) and returns
  // false; with true it waits for a slot. False too once the encoder has failed.
  bool push(const unsigned char* rgba, std::int64_t index, bool wait_when_full);
  // Encodes what is queued, finishes and renames the file. False and `error` on failure.
  bool finish(std::string& error);
  // Stops the worker and deletes the part file.
  void abort();

  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t encoded() const { return encoded_.load(std::memory_order_relaxed); }
  std::size_t queued() const;
  std::size_t peak_queued() const { return peak_.load(std::memory_order_relaxed); }
  bool failed() const { return failed_.load(std::memory_order_acquire); }

 private:
  struct Slot {
    std::vector<unsigned char> rgba;
    std::int64_t index = 0;
  };
  void run();
  void stop_worker();

  VideoEncoder encoder_;
  std::vector<Slot> slots_;
  std::size_t frame_bytes_ = 0;
  // Producer advances head_, the worker tail_. The worker sleeps on wake_ (bumped by every
  // push and by close), a full producer on tail_: atomic wait/notify, no lock.
  std::atomic<std::uint64_t> head_{0}, tail_{0};
  std::atomic<std::uint32_t> wake_{0};
  std::atomic<bool> closing_{false}, failed_{false};
  std::atomic<std::uint64_t> dropped_{0}, encoded_{0};
  std::atomic<std::size_t> peak_{0};
  std::mutex error_mutex_;  // the worker's error text, read after it stopped
  std::string error_;
  std::thread worker_;
};

}  // namespace mocap::app
