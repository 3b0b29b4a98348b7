// The take writer thread: the network thread fills blocks of motion text and hands them
// over; this thread writes them to the take files, patches each file's "Frames:" count and
// "Frame Time:" after every block, fsyncs at an interval and at close. The disk therefore
// never stalls socket reads. The queue is bounded (a pool of blocks); when it is full the
// producer's line is refused and counted, never silently lost.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "stream/platform/file_io.h"

namespace mocap {

// What the writer knows of one take, read by the producer for its status.
struct TakeFileResult {
  bool created = false;              // the file exists (it was created by this take)
  bool closed = false;               // closed, with every queued block written (or the take failed)
  std::uint64_t frames_on_disk = 0;  // frames written to the file and counted in "Frames:"
  std::uint64_t frames_lost = 0;     // frames of blocks that could not be written (an error)
  std::uint64_t syncs = 0;           // fsync calls that succeeded
  std::string error;                 // empty: no failure
};

class TakeWriter {
 public:
  struct Options {
    std::size_t block_bytes = 256 * 1024;                  // text per hand-off at most
    std::uint64_t queue_bytes = std::uint64_t{320} << 20;  // all blocks together at most
    double sync_interval_s = 2.0;                          // fsync at least this often
    // Test hook: the writer sleeps this long before writing each block (a slow disk).
    double delay_per_block_s = 0.0;
  };

  explicit TakeWriter(Options options);
  ~TakeWriter();  // writes and closes everything queued, then joins the thread
  TakeWriter(const TakeWriter&) = delete;
  TakeWriter& operator=(const TakeWriter&) = delete;

  // ---- producer side (one thread) ----
  // Queues the creation of a take file with its header. `frames_field` and `time_field`
  // are the offsets and widths of the fixed-width fields patched in place. Returns the id.
  int open(const std::string& path, std::string header, std::size_t frames_offset,
           std::size_t frames_width, std::size_t time_offset, std::size_t time_width,
           platform::CreateMode mode);
  // Appends one motion line (with its '\n') to the take's current block; false when the
  // queue is full (the line is not kept: the caller counts it).
  bool append(int take, std::string_view line);
  // Hands the take's current block over (if it holds anything), with the frame time to
  // patch in (<= 0: leave the field as it is).
  void hand_off(int take, double frame_time);
  // Hands the last block over and queues the close (final patch, fsync, close).
  void close(int take, double frame_time);
  // Blocks until everything queued so far is written (stop, tests).
  void wait_idle();
  // A copy of what the writer reports for `take`.
  TakeFileResult result(int take) const;
  // Bytes handed over and not yet written.
  std::uint64_t queued_bytes() const;
  std::uint64_t queue_capacity_bytes() const { return max_blocks_ * options_.block_bytes; }

 private:
  enum class Kind : unsigned char { Open, Data, Close };
  struct Block {
    Kind kind = Kind::Data;
    int take = -1;
    std::string text;
    std::uint64_t frames = 0;
    double frame_time = 0.0;
    // Open only: where the patched fields are, and how to create the file.
    std::size_t frames_offset = 0, frames_width = 0, time_offset = 0, time_width = 0;
    platform::CreateMode mode = platform::CreateMode::Exclusive;
    std::string path;
  };
  struct Take {  // writer-thread side
    platform::TakeFile file;
    std::size_t frames_offset = 0, frames_width = 0, time_offset = 0, time_width = 0;
    double last_sync_s = 0.0;
    bool failed = false;
  };
  struct Producer {  // producer-thread side
    std::unique_ptr<Block> current;
  };

  std::unique_ptr<Block> get_block();  // producer: from the pool, or a new one, or null
  void push(std::unique_ptr<Block> block);
  void run();
  void process(Block& block);
  void write_data(Take& take, TakeFileResult& result, const Block& block);
  bool patch_fields(Take& take, std::uint64_t frames, double frame_time);
  void sync(Take& take, TakeFileResult& result);
  void fail(Take& take, const std::string& error);

  Options options_;
  std::size_t max_blocks_ = 0;
  std::vector<Producer> producer_;  // by take id, producer thread only

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<std::unique_ptr<Block>> queue_;
  std::vector<std::unique_ptr<Block>> pool_;  // written blocks, reused (LIFO: warm pages)
  std::size_t blocks_ = 0;                    // blocks in existence
  std::uint64_t queued_bytes_ = 0;
  bool busy_ = false;  // the writer holds a block
  bool quit_ = false;
  // By take id. A deque: open() appends on the producer thread while the writer holds a
  // reference to another take's result (a vector would move it away under the writer).
  std::deque<TakeFileResult> results_;

  std::vector<Take> takes_;  // writer thread only: one per Open processed, by take id
  std::thread thread_;
};

// Formats a frame time for a fixed-width "Frame Time:" field (9 significant digits).
std::string frame_time_text(double frame_time);

}  // namespace mocap
