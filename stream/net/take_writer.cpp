// TakeWriter: one mutex guards the block queue, the pool and the results; the producer
// takes it once per block (about every 70 frames or once a second), never per frame.
#include "stream/net/take_writer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

namespace mocap {

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// `text` left-aligned in a field of `width` spaces.
std::string field(const std::string& text, std::size_t width) {
  std::string f = text.substr(0, width);
  f.resize(width, ' ');
  return f;
}

}  // namespace

std::string frame_time_text(double frame_time) {
  char number[64];
  const int n = std::snprintf(number, sizeof number, "%.*g", 9, frame_time);
  return std::string(number, static_cast<std::size_t>(n > 0 ? n : 0));
}

TakeWriter::TakeWriter(Options options) : options_(options) {
  if (options_.block_bytes < 4096) options_.block_bytes = 4096;
  max_blocks_ = static_cast<std::size_t>(
      std::max<std::uint64_t>(4, options_.queue_bytes / options_.block_bytes));
  thread_ = std::thread([this] { run(); });
}

TakeWriter::~TakeWriter() {
  for (std::size_t id = 0; id < producer_.size(); ++id)
    if (producer_[id].current) hand_off(static_cast<int>(id), 0.0);
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

int TakeWriter::open(const std::string& path, std::string header, std::size_t frames_offset,
                     std::size_t frames_width, std::size_t time_offset, std::size_t time_width,
                     platform::CreateMode mode) {
  auto block = std::make_unique<Block>();  // not from the pool: an Open is rare
  block->kind = Kind::Open;
  block->text = std::move(header);
  block->frames_offset = frames_offset;
  block->frames_width = frames_width;
  block->time_offset = time_offset;
  block->time_width = time_width;
  block->mode = mode;
  int id = 0;
  {
    std::lock_guard lock(mutex_);
    id = static_cast<int>(results_.size());
    results_.emplace_back();
    ++blocks_;
  }
  block->take = id;
  producer_.emplace_back();
  block->path = path;
  push(std::move(block));
  return id;
}

std::unique_ptr<TakeWriter::Block> TakeWriter::get_block() {
  {
    std::lock_guard lock(mutex_);
    if (!pool_.empty()) {
      auto b = std::move(pool_.back());
      pool_.pop_back();
      return b;
    }
    if (blocks_ >= max_blocks_) return nullptr;
    ++blocks_;
  }
  auto b = std::make_unique<Block>();
  b->text.reserve(options_.block_bytes);
  return b;
}

bool TakeWriter::append(int take, std::string_view line) {
  Producer& p = producer_[static_cast<std::size_t>(take)];
  if (!p.current || p.current->text.size() + line.size() > options_.block_bytes) {
    auto next = get_block();
    if (!next) return false;  // the queue is full: refused, counted by the caller
    if (p.current) hand_off(take, 0.0);
    p.current = std::move(next);
    p.current->kind = Kind::Data;
    p.current->take = take;
    p.current->text.clear();
    p.current->frames = 0;
  }
  p.current->text.append(line);
  ++p.current->frames;
  return true;
}

void TakeWriter::hand_off(int take, double frame_time) {
  Producer& p = producer_[static_cast<std::size_t>(take)];
  if (!p.current) return;
  p.current->frame_time = frame_time;
  push(std::move(p.current));
}

void TakeWriter::close(int take, double frame_time) {
  hand_off(take, frame_time);
  auto block = std::make_unique<Block>();
  block->kind = Kind::Close;
  block->take = take;
  block->frame_time = frame_time;
  {
    std::lock_guard lock(mutex_);
    ++blocks_;
  }
  push(std::move(block));
}

void TakeWriter::push(std::unique_ptr<Block> block) {
  {
    std::lock_guard lock(mutex_);
    queued_bytes_ += block->text.size();
    queue_.push_back(std::move(block));
  }
  wake_.notify_one();
}

void TakeWriter::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return queue_.empty() && !busy_; });
}

TakeFileResult TakeWriter::result(int take) const {
  std::lock_guard lock(mutex_);
  return results_[static_cast<std::size_t>(take)];
}

std::uint64_t TakeWriter::queued_bytes() const {
  std::lock_guard lock(mutex_);
  return queued_bytes_;
}

void TakeWriter::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return quit_ || !queue_.empty(); });
    if (queue_.empty()) break;  // quit, and everything is written
    std::unique_ptr<Block> block = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    process(*block);
    lock.lock();
    busy_ = false;
    queued_bytes_ -= block->text.size();
    if (block->kind == Kind::Data) {
      pool_.push_back(std::move(block));
    } else {
      --blocks_;
    }
    if (queue_.empty()) idle_.notify_all();
  }
  idle_.notify_all();
}

void TakeWriter::fail(Take& take, const std::string& error) {
  take.failed = true;
  take.file.close();
  std::lock_guard lock(mutex_);
  TakeFileResult& r = results_[static_cast<std::size_t>(&take - takes_.data())];
  if (r.error.empty()) r.error = error;
}

bool TakeWriter::patch_fields(Take& take, std::uint64_t frames, double frame_time) {
  const std::string count = field(std::to_string(frames), take.frames_width);
  if (!take.file.patch(take.frames_offset, count.data(), count.size())) return false;
  if (!(frame_time > 0.0)) return true;
  const std::string time = field(frame_time_text(frame_time), take.time_width);
  return take.file.patch(take.time_offset, time.data(), time.size());
}

void TakeWriter::sync(Take& take, TakeFileResult& result) {
  if (!take.file.sync()) return fail(take, take.file.error());
  take.last_sync_s = now_s();
  std::lock_guard lock(mutex_);
  ++result.syncs;
}

void TakeWriter::process(Block& block) {
  if (block.kind == Kind::Open) {
    takes_.emplace_back();
    Take& take = takes_.back();
    take.frames_offset = block.frames_offset;
    take.frames_width = block.frames_width;
    take.time_offset = block.time_offset;
    take.time_width = block.time_width;
    if (!take.file.create(platform::utf8_path(block.path), block.mode))
      return fail(take, take.file.error());
    {
      std::lock_guard lock(mutex_);
      results_[static_cast<std::size_t>(block.take)].created = true;
    }
    if (!take.file.write(block.text.data(), block.text.size()))
      return fail(take, take.file.error());
    take.last_sync_s = now_s();
    return;
  }
  Take& take = takes_[static_cast<std::size_t>(block.take)];
  TakeFileResult& result = results_[static_cast<std::size_t>(block.take)];  // fields under mutex_
  if (block.kind == Kind::Data) return write_data(take, result, block);
  // Close: the final patch, fsync, close; whatever failed before is already reported.
  if (!take.failed) {
    std::uint64_t frames = 0;
    {
      std::lock_guard lock(mutex_);
      frames = result.frames_on_disk;
    }
    if (!patch_fields(take, frames, block.frame_time)) {
      fail(take, take.file.error());
    } else {
      sync(take, result);
      if (!take.failed && !take.file.close()) fail(take, take.file.error());
    }
  }
  std::lock_guard lock(mutex_);
  result.closed = true;
}

void TakeWriter::write_data(Take& take, TakeFileResult& result, const Block& block) {
  if (options_.delay_per_block_s > 0.0)
    std::this_thread::sleep_for(std::chrono::duration<double>(options_.delay_per_block_s));
  std::uint64_t frames = 0;
  {
    std::lock_guard lock(mutex_);
    if (take.failed) {
      result.frames_lost += block.frames;
      return;
    }
    frames = result.frames_on_disk + block.frames;
  }
  // Lines first, then the count: at every instant the count never exceeds the lines.
  if (!take.file.write(block.text.data(), block.text.size()) ||
      !patch_fields(take, frames, block.frame_time)) {
    fail(take, take.file.error());
    std::lock_guard lock(mutex_);
    result.frames_lost += block.frames;
    return;
  }
  {
    std::lock_guard lock(mutex_);
    result.frames_on_disk = frames;
  }
  if (now_s() - take.last_sync_s >= options_.sync_interval_s) sync(take, result);
}

}  // namespace mocap
