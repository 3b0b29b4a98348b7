// StreamClient's frames and status, on the network thread: each decoded frame is counted,
// recorded and published to its avatar's triple buffer; the status (rates, network health,
// stalls, the recording) is published at every tick and state change.
#include <algorithm>
#include <cstring>

#include "stream/net/stream_client_impl.h"

namespace mocap {

namespace {

// Copies the used part of a frame only (the values array is 4 KiB, a frame often 720 B).
void copy_frame(Frame& dst, const Frame& src) {
  dst.avatar_index = src.avatar_index;
  dst.avatar_name = src.avatar_name;
  dst.frame_index = src.frame_index;
  dst.sender_frame_index = src.sender_frame_index;
  dst.format = src.format;
  dst.with_displacement = src.with_displacement;
  dst.with_reference = src.with_reference;
  dst.sequence = src.sequence;
  dst.receive_time_ns = src.receive_time_ns;
  dst.value_count = std::min<std::uint32_t>(src.value_count, Frame::kMaxValues);
  std::memcpy(dst.values.data(), src.values.data(), dst.value_count * sizeof(float));
}

}  // namespace

// ---- status -------------------------------------------------------------------------

void StreamClient::Impl::set_state(ConnectionState s, std::string_view reason, double retry_in) {
  st.state = s;
  st.retry_in_s = retry_in;
  st.retry_at_ns = retry_in > 0.0 ? steady_now_ns() + static_cast<std::int64_t>(retry_in * 1e9) : 0;
  set_text(st.reason, reason);
  publish_status();
}

void StreamClient::Impl::publish_status() {
  const std::int64_t now = steady_now_ns();
  ++st.snapshot;
  st.decoder = decoder->stats();
  st.since_last_frame_s =
      st.last_frame_ns ? static_cast<double>(now - st.last_frame_ns) * 1e-9 : -1.0;
  update_stall(now);
  fill_recorder_status();
  // Oldest first.
  st.arrival_count = arrival_count;
  const std::uint32_t start = (arrival_head + kArrivalHistory - arrival_count) % kArrivalHistory;
  for (std::uint32_t i = 0; i < arrival_count; ++i)
    st.inter_arrival_ms[i] = arrivals[(start + i) % kArrivalHistory];
  status_buffer.write_slot() = st;
  status_buffer.publish();
}

// Connected but quiet for longer than the threshold: no bytes at all, or bytes that made
// no valid frame.
void StreamClient::Impl::update_stall(std::int64_t now) {
  const std::int64_t quiet_since = std::max(st.last_frame_ns, connected_ns);
  st.stalled = st.state == ConnectionState::Connected && quiet_since != 0 &&
               static_cast<double>(now - quiet_since) * 1e-9 > options.stall_threshold_s;
  st.bytes_since_frame = st.total_bytes - static_cast<std::uint64_t>(bytes_at_last_frame);
  const bool bytes_lately =
      st.last_bytes_ns > quiet_since &&
      static_cast<double>(now - st.last_bytes_ns) * 1e-9 <= options.stall_threshold_s;
  st.stall = !st.stalled ? Stall::None : bytes_lately ? Stall::NoValidFrames : Stall::NoBytes;
}

void StreamClient::Impl::on_status_tick() {
  const std::int64_t now = steady_now_ns();
  update_rates(now);
  update_median_arrival();
  recorder.flush_if_due(now);
  publish_status();
}

// Frames and bytes per second over the last second, from one sample a tick.
void StreamClient::Impl::update_rates(std::int64_t now) {
  window[window_head] = {now, st.total_frames, st.total_bytes};
  window_head = (window_head + 1) % window.size();
  window_count = std::min(window_count + 1, window.size());
  const Sample& newest = window[(window_head + window.size() - 1) % window.size()];
  std::size_t back = 0;  // find the oldest sample no older than ~1 s
  for (std::size_t k = window_count - 1; k > 0; --k) {
    const Sample& s = window[(window_head + window.size() - 1 - k) % window.size()];
    if (newest.t_ns - s.t_ns <= 1'050'000'000) {
      back = k;
      break;
    }
  }
  if (back > 0) {
    const Sample& old = window[(window_head + window.size() - 1 - back) % window.size()];
    const double dt = static_cast<double>(newest.t_ns - old.t_ns) * 1e-9;
    st.frames_per_s = static_cast<double>(newest.frames - old.frames) / dt;
    st.bytes_per_s = static_cast<double>(newest.bytes - old.bytes) / dt;
  }
}

// Median inter-arrival of avatar 0, and the late threshold (1.5x) it sets.
void StreamClient::Impl::update_median_arrival() {
  if (arrival_count < 8) return;
  std::array<float, kArrivalHistory> tmp;
  std::copy_n(arrivals.begin(), arrival_count, tmp.begin());
  auto mid = tmp.begin() + arrival_count / 2;
  std::nth_element(tmp.begin(), mid, tmp.begin() + arrival_count);
  st.median_inter_arrival_ms = *mid;
  late_threshold_ns = static_cast<std::int64_t>(*mid * 1.5e6);
}

void StreamClient::Impl::arm_status_timer() {
  next_tick += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options.status_interval_s));
  status_timer.expires_at(next_tick);
  status_timer.async_wait([this](const asio::error_code& ec) {
    if (ec) return;
    on_status_tick();
    arm_status_timer();
  });
}

// ---- frames -------------------------------------------------------------------------

void StreamClient::Impl::received(std::size_t n) {
  rx_time_ns = steady_now_ns();
  st.last_bytes_ns = rx_time_ns;
  st.total_bytes += n;
  decoder->feed(std::span<const std::uint8_t>(rx.data(), n), *this);
}

void StreamClient::Impl::on_error(DecodeError error, std::uint64_t offset) {
  st.any_decode_error = true;
  st.last_decode_error = error;
  st.last_decode_error_offset = offset;
}

void StreamClient::Impl::on_frame(const Frame& f) {
  const std::uint32_t avatar = f.avatar_index;
  const bool kept = avatar < kMaxAvatars;
  Frame& out = kept ? frames[avatar].write_slot() : scratch;
  copy_frame(out, f);
  out.receive_time_ns = rx_time_ns;

  ++st.total_frames;
  st.last_frame_ns = rx_time_ns;
  st.format = f.format;
  st.value_count = f.value_count;
  st.with_displacement = f.with_displacement;
  st.with_reference = f.with_reference;
  if (kept)
    count_avatar_frame(f, avatar);
  else
    ++st.dropped_avatars;

  bytes_at_last_frame = static_cast<std::int64_t>(st.total_bytes);
  recorder.append(avatar, out.view(), rx_time_ns, f.text_values);
  if (options.tap) options.tap->on_frame(out);
  if (kept && frames[avatar].publish()) ++st.overwritten;
}

// The avatar's name and count, skipped sender indices, and avatar 0's inter-arrival times.
void StreamClient::Impl::count_avatar_frame(const Frame& f, std::uint32_t avatar) {
  AvatarInfo& info = st.avatars[avatar];
  if (!info.seen || std::strcmp(info.name.data(), f.avatar_name.data()) != 0) {
    info.seen = true;
    set_text(info.name, f.name());
  }
  ++info.frames;
  info.value_count = f.value_count;
  if (f.sender_frame_index) {
    if (have_index[avatar] && f.frame_index > last_index[avatar] + 1)
      st.missing_frames += f.frame_index - last_index[avatar] - 1;
    last_index[avatar] = f.frame_index;
    have_index[avatar] = true;
  }
  if (avatar != 0) return;
  if (last_arrival0_ns != 0) {
    const std::int64_t gap = rx_time_ns - last_arrival0_ns;
    arrivals[arrival_head] = static_cast<float>(static_cast<double>(gap) * 1e-6);
    arrival_head = (arrival_head + 1) % kArrivalHistory;
    arrival_count = std::min<std::uint32_t>(arrival_count + 1, kArrivalHistory);
    if (late_threshold_ns > 0 && gap > late_threshold_ns) ++st.late_frames;
  }
  last_arrival0_ns = rx_time_ns;
}

// ---- recording ----------------------------------------------------------------------

void StreamClient::Impl::fill_recorder_status() {
  RecorderStatus& r = st.recorder;
  r.recording = recorder.recording();
  r.waiting_for_layout = r.recording && recorder.take_count() == 0;
  set_text(r.path, recorder.path());
  r.frames_written = recorder.frames();
  r.rejected = recorder.rejected();
  r.elapsed_s = recorder.elapsed_s();
  r.queued_bytes = recorder.queued_bytes();
  r.queue_capacity_bytes = recorder.queue_capacity_bytes();
  r.take_count = static_cast<std::uint32_t>(recorder.take_count());
  r.frames_flushed = r.overflow = r.lost = 0;
  r.finishing = false;
  std::string error = !refused.empty() ? refused : recorder.error();
  for (std::size_t i = 0; i < recorder.take_count(); ++i) {
    TakeStatus& t = r.takes[i];
    t = recorder.take_status(i);
    r.frames_flushed += t.frames_on_disk;
    r.overflow += t.overflow;
    r.lost += t.lost;
    r.finishing = r.finishing || (!t.open && !t.closed);
    if (t.error[0] != '\0') error = t.error.data();
  }
  set_text(r.error, error);
}

void StreamClient::Impl::start_recording(RecordRequest r) {
  refused.clear();
  if (!recorder.start(std::move(r))) refused = recorder.error();
  publish_status();
}

void StreamClient::Impl::stop_recording() {
  recorder.stop();
  publish_status();
}

}  // namespace mocap
