// The incremental wire decoder: text lines and the two binary headers, told apart per frame.
//
// Bytes are decoded straight out of the caller's chunk; only the one unfinished frame at a
// chunk's end is copied into a fixed buffer, and only the bytes that can finish it are
// appended to it, so splitting the stream differently never changes the result. This file
// holds the loop between frames; frame_decoder_text.cpp and frame_decoder_binary.cpp scan
// one frame each.
#include "stream/net/frame_decoder.h"

#include <algorithm>
#include <cstring>

#include "stream/net/frame_decoder_scan.h"

namespace mocap {

using namespace decoder_detail;

std::string_view to_string(WireFormat f) {
  switch (f) {
    case WireFormat::Text:
      return "text";
    case WireFormat::BinaryCurrent:
      return "binary";
    case WireFormat::BinaryOld:
      return "binary (old header)";
    case WireFormat::Unknown:
      break;
  }
  return "unknown";
}

std::string_view to_string(DecodeError e) {
  switch (e) {
    case DecodeError::Garbage:
      return "garbage bytes";
    case DecodeError::NotANumber:
      return "value is not a number";
    case DecodeError::NonFinite:
      return "NaN or Inf value";
    case DecodeError::WrongCount:
      return "wrong value count";
    case DecodeError::LineTooLong:
      return "line too long";
    case DecodeError::BadHeader:
      return "bad binary header";
    case DecodeError::BadDataCount:
      return "bad DataCount";
    case DecodeError::Truncated:
      return "truncated frame";
    case DecodeError::kCount:
      break;
  }
  return "unknown error";
}

std::uint64_t DecoderStats::errors_total() const {
  std::uint64_t total = 0;
  for (auto n : errors) total += n;
  return total;
}

FrameDecoder::FrameDecoder() : FrameDecoder(Options{}) {}

FrameDecoder::FrameDecoder(Options options) : options_(options) {
  options_.max_line_bytes = std::clamp<std::size_t>(options_.max_line_bytes, 64, 64 << 20);
  capacity_ = std::max(options_.max_line_bytes + 16, kMaxBinaryFrame + 16);
  buffer_ = std::make_unique<std::uint8_t[]>(capacity_);
}

void FrameDecoder::reset() {
  buffered_ = 0;
  need_ = 0;
  text_scanned_ = 0;
  discarding_ = false;
  in_bad_run_ = false;
  update_discarded();
}

bool FrameDecoder::is_accepted(std::size_t count) const {
  if (options_.expected_values != 0) return count == options_.expected_values;
  return count == 180 || count == 186 || count == 354 || count == 360;
}

std::uint32_t FrameDecoder::next_counter(std::uint32_t avatar) {
  for (auto& c : counters_)
    if (c.used && c.avatar == avatar) return c.next++;
  for (auto& c : counters_)
    if (!c.used) {
      c = {avatar, 1, true};
      return 0;
    }
  // More avatars than slots: reuse one in turn (a counter restarts; memory stays bounded).
  counters_[counter_victim_] = {avatar, 1, true};
  counter_victim_ = (counter_victim_ + 1) % counters_.size();
  return 0;
}

void FrameDecoder::emit(FrameSink& sink, std::size_t bytes) {
  good_bytes_ += bytes;
  frame_.sequence = ++stats_.frames;
  stats_.last_format = frame_.format;
  stats_.last_value_count = frame_.value_count;
  in_bad_run_ = false;
  sink.on_frame(frame_);
}

void FrameDecoder::fail(DecodeError error, std::uint64_t offset, FrameSink& sink) {
  ++stats_.errors[static_cast<std::size_t>(error)];
  in_bad_run_ = false;
  sink.on_error(error, offset);
}

// Garbage and failed header candidates come in runs (every byte of a false header is
// skipped singly): a run is counted once, until something recognisable comes.
void FrameDecoder::fail_unrecognized(DecodeError error, std::uint64_t offset, FrameSink& sink) {
  if (in_bad_run_) return;
  fail(error, offset, sink);
  in_bad_run_ = true;
}

// An error in a text line that may be no text frame at all (bytes of binary data after a
// false header): counted as its kind only when the line looks like a frame.
void FrameDecoder::fail_text(bool frame_like, DecodeError error, std::uint64_t offset,
                             FrameSink& sink) {
  if (frame_like)
    fail(error, offset, sink);
  else
    fail_unrecognized(DecodeError::Garbage, offset, sink);
}

// In a discarded run: skips to the next line terminator ('\n' or '|') or the start of a
// binary frame. Returns where decoding goes on; `discarding_` stays set when the run
// reaches the end of the bytes (the return value is then what to keep: n, or a lone FF).
std::size_t FrameDecoder::skip_discarded(const std::uint8_t* d, std::size_t n, std::size_t p,
                                         SpecialScanner& scan) {
  std::size_t from = p;
  while (true) {
    const std::size_t e = scan.next(from);
    if (e == n) return n;
    if (d[e] != 0xFF) {
      discarding_ = false;
      return e + 1;
    }
    if (e + 1 == n) {  // FF DD may be split: keep the FF
      need_ = 2;
      text_scanned_ = 0;
      return e;
    }
    if (d[e + 1] == kToken1[1]) {
      discarding_ = false;
      return e;
    }
    from = e + 1;
  }
}

std::size_t FrameDecoder::consume(const std::uint8_t* d, std::size_t n, std::uint64_t base,
                                  std::size_t scanned, FrameSink& sink) {
  SpecialScanner scan(d, n);
  std::size_t p = 0;
  while (true) {
    if (discarding_) {
      p = skip_discarded(d, n, p, scan);
      if (discarding_) return p;
    }
    // A frame starts here: white space, NULs and the bars of a split "||" go first.
    const std::size_t before = p;
    while (p < n && (is_separator(d[p]) || d[p] == '|')) ++p;
    separator_bytes_ += p - before;
    if (p == n) return n;
    const bool whole = d[p] == 0xFF ? scan_binary(d, n, p, base, sink)
                                    : scan_text(d, n, p, base, p == 0 ? scanned : 0, scan, sink);
    if (!whole) return p;  // an unfinished frame begins at p
  }
}

std::size_t FrameDecoder::bytes_wanted(std::span<const std::uint8_t> bytes) const {
  if (need_ > buffered_) return need_ - buffered_;  // a binary frame: exactly its rest
  // A text line: its end is unknown, so append a few KiB (one Neuron line is about 3 KiB)
  // and let consume() scan only the new bytes. At most this much is copied per feed.
  return std::min<std::size_t>(bytes.size(), 4096);
}

void FrameDecoder::update_discarded() {
  stats_.discarded_bytes = stats_.bytes - buffered_ - good_bytes_ - separator_bytes_;
}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes, FrameSink& sink) {
  feed_chunk(bytes, sink);
  update_discarded();
}

void FrameDecoder::feed_chunk(std::span<const std::uint8_t> bytes, FrameSink& sink) {
  const std::uint8_t* in = bytes.data();
  std::size_t n = bytes.size();
  std::uint64_t offset = stats_.bytes;
  stats_.bytes += n;
  while (n > 0) {
    if (buffered_ == 0) {
      const std::size_t used = consume(in, n, offset, 0, sink);
      buffered_ = n - used;  // the unfinished frame: < capacity_ by construction
      std::memcpy(buffer_.get(), in + used, buffered_);
      buffer_offset_ = offset + used;
      return;
    }
    const std::size_t k = std::min({bytes_wanted({in, n}), n, capacity_ - buffered_});
    std::memcpy(buffer_.get() + buffered_, in, k);
    const std::size_t before = buffered_;
    buffered_ += k;
    const std::size_t used = consume(buffer_.get(), buffered_, buffer_offset_, text_scanned_, sink);
    if (used >= before) {
      // The buffered frame is done; what followed it is still in `in`: decode it there.
      const std::size_t from_input = used - before;
      buffered_ = 0;
      in += from_input;
      n -= from_input;
      offset += from_input;
    } else {
      std::memmove(buffer_.get(), buffer_.get() + used, buffered_ - used);
      buffered_ -= used;
      buffer_offset_ += used;
      in += k;
      n -= k;
      offset += k;
    }
  }
}

void FrameDecoder::finish(FrameSink& sink) {
  if (buffered_ > 0) {
    if (discarding_) {
      // a lone 0xFF kept at the end of a discarded run: part of that run
    } else if (need_ != 0) {
      fail(DecodeError::Truncated, buffer_offset_, sink);
    } else {
      fail_text(looks_like_text_frame(buffer_.get(), buffered_), DecodeError::Truncated,
                buffer_offset_, sink);
    }
  }
  reset();
  update_discarded();
}

}  // namespace mocap
