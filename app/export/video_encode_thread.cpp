// The encoder thread behind VideoEncodeThread's ring (see video_encode_thread.h).
#include "app/export/video_encode_thread.h"

#include <algorithm>
#include <cstring>

namespace mocap::app {

VideoEncodeThread::VideoEncodeThread(std::size_t capacity)
    : slots_(std::max<std::size_t>(capacity, 1)) {}

VideoEncodeThread::~VideoEncodeThread() {
  abort();
}

bool VideoEncodeThread::open(const std::filesystem::path& path, const VideoSettings& settings,
                             std::string& error) {
  abort();
  if (!encoder_.open(path, settings, error)) return false;
  frame_bytes_ = static_cast<std::size_t>(settings.width) * settings.height * 4;
  head_ = tail_ = 0;
  closing_ = failed_ = false;
  dropped_ = encoded_ = 0;
  peak_ = 0;
  error_.clear();
  worker_ = std::thread([this] { run(); });
  return true;
}

std::size_t VideoEncodeThread::queued() const {
  return static_cast<std::size_t>(head_.load(std::memory_order_acquire) -
                                  tail_.load(std::memory_order_acquire));
}

bool VideoEncodeThread::push(const unsigned char* rgba, std::int64_t index, bool wait_when_full) {
  if (!worker_.joinable() || failed()) return false;
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t tail = tail_.load(std::memory_order_acquire);
    if (head - tail < slots_.size()) break;
    if (!wait_when_full) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    if (failed()) return false;
    tail_.wait(tail, std::memory_order_acquire);
  }
  Slot& slot = slots_[head % slots_.size()];
  slot.rgba.resize(frame_bytes_);  // allocates only the first time round the ring
  std::memcpy(slot.rgba.data(), rgba, frame_bytes_);
  slot.index = index;
  head_.store(head + 1, std::memory_order_release);
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_one();
  const std::size_t depth =
      static_cast<std::size_t>(head + 1 - tail_.load(std::memory_order_acquire));
  if (depth > peak_.load(std::memory_order_relaxed)) peak_.store(depth, std::memory_order_relaxed);
  return true;
}

void VideoEncodeThread::run() {
  for (;;) {
    // Read the wake count before looking, so a push or close after the look still wakes us.
    const std::uint32_t wake = wake_.load(std::memory_order_acquire);
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    const std::uint64_t head = head_.load(std::memory_order_acquire);
    if (head == tail) {
      if (closing_.load(std::memory_order_acquire)) return;
      wake_.wait(wake, std::memory_order_acquire);
      continue;
    }
    Slot& slot = slots_[tail % slots_.size()];
    std::string error;
    if (!encoder_.write(slot.rgba.data(), slot.index, error)) {
      {
        const std::lock_guard<std::mutex> lock(error_mutex_);
        error_ = error;
      }
      failed_.store(true, std::memory_order_release);
      tail_.store(head, std::memory_order_release);  // release a waiting producer
      tail_.notify_all();
      return;
    }
    encoded_.fetch_add(1, std::memory_order_relaxed);
    tail_.store(tail + 1, std::memory_order_release);
    tail_.notify_all();
  }
}

void VideoEncodeThread::stop_worker() {
  if (!worker_.joinable()) return;
  closing_.store(true, std::memory_order_release);
  wake_.fetch_add(1, std::memory_order_release);
  wake_.notify_all();
  worker_.join();
}

bool VideoEncodeThread::finish(std::string& error) {
  stop_worker();
  if (failed()) {
    const std::lock_guard<std::mutex> lock(error_mutex_);
    error = error_;
    encoder_.abort();
    return false;
  }
  return encoder_.finish(error);
}

void VideoEncodeThread::abort() {
  stop_worker();
  encoder_.abort();
}

}  // namespace mocap::app
