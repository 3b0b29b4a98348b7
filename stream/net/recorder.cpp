// Recorder: per-avatar takes over one TakeWriter. Formatting happens here (network thread),
// the disk is the writer's; the only lock taken is the writer's, once per block.
#include "stream/net/recorder.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "stream/bvh/bvh_writer.h"
#include "stream/bvh/motion_line.h"

namespace mocap {

namespace {
// Something other than a regular file at `path` (a symlink's target counts): a FIFO would
// block the writer thread inside open() until a reader came, so it is refused up front.
std::string not_a_regular_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(fs::path(path), ec);
  if (ec || !fs::exists(st) || fs::is_regular_file(st)) return {};
  const char* kind = fs::is_fifo(st)             ? "a FIFO"
                     : fs::is_directory(st)      ? "a folder"
                     : fs::is_character_file(st) ? "a character device"
                     : fs::is_block_file(st)     ? "a block device"
                     : fs::is_socket(st)         ? "a socket"
                                                 : "something else";
  return "recorder: cannot record to " + path + ": it is " + kind + ", not a regular file";
}
}  // namespace

double snap_frame_time(double measured) {
  if (!(measured > 0.0)) return measured;
  for (double hz : {24.0, 25.0, 30.0, 50.0, 60.0, 90.0, 96.0, 100.0, 120.0, 125.0, 240.0}) {
    const double t = 1.0 / hz;
    if (std::fabs(measured - t) <= 0.005 * t) return t;
  }
  return measured;
}

std::string take_path(const std::string& base, std::uint32_t avatar, std::uint32_t part) {
  if (avatar == 0 && part <= 1) return base;
  std::filesystem::path p(base);
  const std::string ext = p.has_extension() ? p.extension().string() : std::string(".bvh");
  std::string suffix;
  if (avatar != 0) suffix += ".avatar" + std::to_string(avatar);
  if (part > 1) suffix += ".part" + std::to_string(part);
  p.replace_extension();
  return p.string() + suffix + ext;
}

namespace {
// True for "avatar12", "part3", "avatar2.part3": the names take_path gives the other files
// of a recording.
bool is_take_suffix(std::string_view s) {
  auto number_after = [&](std::string_view word) {
    if (!s.starts_with(word)) return false;
    s.remove_prefix(word.size());
    std::size_t digits = 0;
    while (digits < s.size() && s[digits] >= '0' && s[digits] <= '9') ++digits;
    s.remove_prefix(digits);
    return digits > 0;
  };
  if (s.starts_with("avatar")) {
    if (!number_after("avatar")) return false;
    if (s.empty()) return true;
    if (!s.starts_with(".")) return false;
    s.remove_prefix(1);
  }
  return number_after("part") && s.empty();
}

// The first file of the recording of `base` (base itself, base's .avatar<k> and .part<n>
// files) that exists; empty if none does.
std::string existing_take_file(const std::filesystem::path& base) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(base, ec))) return base.string();
  const fs::path folder = base.parent_path();
  const std::string ext = base.has_extension() ? base.extension().string() : std::string(".bvh");
  const std::string prefix = base.stem().string() + ".";
  for (fs::directory_iterator it(folder.empty() ? "." : folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + ext.size() || !name.starts_with(prefix) ||
        !name.ends_with(ext))
      continue;
    const std::string_view middle(name.data() + prefix.size(),
                                  name.size() - prefix.size() - ext.size());
    if (is_take_suffix(middle)) return (folder / name).string();
  }
  return {};
}
}  // namespace

std::string new_take_path(const std::string& folder, std::time_t now) {
  std::tm local{};
#ifdef _WIN32
  localtime_s(&local, &now);
#else
  localtime_r(&now, &local);
#endif
  char stamp[40];
  std::strftime(stamp, sizeof stamp, "take-%Y-%m-%d_%H-%M-%S", &local);
  const std::filesystem::path dir(folder);
  for (int n = 1; n <= 1000; ++n) {
    std::string stem = stamp;
    if (n > 1) stem.append("-").append(std::to_string(n));
    if (existing_take_file(dir / (stem + ".bvh")).empty()) return (dir / (stem + ".bvh")).string();
  }
  return {};
}

std::string typed_take_path(const std::string& typed, const std::string& folder) {
  std::filesystem::path p(typed);
  if (!p.has_extension()) p += ".bvh";
  if (!p.has_parent_path() && !folder.empty()) p = std::filesystem::path(folder) / p;
  return p.string();
}

Recorder::Recorder() : Recorder(Options{}) {}

Recorder::Recorder(Options options)
    : options_(options), writer_(std::make_unique<TakeWriter>(options.writer)) {
  takes_.reserve(kMaxTakes);
  line_.reserve(Frame::kMaxValues * 24 + 64);
}

Recorder::~Recorder() {
  stop();
  wait();
}

std::string Recorder::refusal(const RecordRequest& request) {
  namespace fs = std::filesystem;
  const fs::path path(request.path);
  std::error_code ec;
  if (request.path.empty()) return "recorder: no file name";
  if (std::string why = not_a_regular_file(request.path); !why.empty()) return why;
  if (!request.overwrite) {
    const std::string existing = existing_take_file(path);
    if (existing == request.path)
      return "recorder: " + request.path + " exists; a take is never overwritten";
    if (!existing.empty())
      return "recorder: " + existing + " exists (a file of the take " + request.path +
             "); a take is never overwritten";
  }
  if (const fs::path folder = path.parent_path(); !folder.empty() && !fs::is_directory(folder, ec))
    return "recorder: cannot record to " + request.path + ": the folder " + folder.string() +
           " does not exist";
  return {};
}

bool Recorder::start(RecordRequest request) {
  stop();
  takes_.clear();
  frames_ = rejected_ = 0;
  first_ns_ = last_ns_ = last_flush_ns_ = 0;
  request_ = std::move(request);
  error_ = refusal(request_);
  if (!error_.empty()) return false;
  active_ = true;
  return true;
}

Recorder::Take* Recorder::open_take(std::uint32_t avatar, std::uint32_t part, std::size_t values) {
  Skeleton header;
  if (request_.generic_header && request_.generic_header->values_per_frame == values) {
    header = *request_.generic_header;
  } else if (auto layout = layout_for_value_count(values, request_.variant, request_.order)) {
    header = neuron_skeleton(*layout);
  } else {
    error_ = "recorder: avatar " + std::to_string(avatar) + ": no BVH header for " +
             std::to_string(values) + " values a frame (load a matching header)";
    return nullptr;
  }
  if (takes_.size() >= kMaxTakes) {
    error_ = "recorder: more than " + std::to_string(kMaxTakes) + " takes in one recording";
    return nullptr;
  }
  const std::string path = take_path(request_.path, avatar, part);
  if (std::string why = not_a_regular_file(path); !why.empty()) {
    error_ = std::move(why);  // an avatar's or a part's file, checked when it is first needed
    return nullptr;
  }
  Take t;
  t.avatar = avatar;
  t.part = part;
  t.values = values;
  t.path = path;
  t.open = true;
  std::string text = bvh_header_text(header);
  text += "Frames: ";
  const std::size_t frames_offset = text.size();
  text += '0';
  text.append(kFramesFieldWidth - 1, ' ');
  text += "\nFrame Time: ";
  const std::size_t time_offset = text.size();
  std::string time =
      frame_time_text(request_.frame_time > 0.0 ? request_.frame_time
                                                 : request_.fallback_frame_time);
  time.resize(kFrameTimeFieldWidth, ' ');
  text += time;
  text += '\n';
  const auto mode =
      request_.overwrite ? platform::CreateMode::Overwrite : platform::CreateMode::Exclusive;
  t.id = writer_->open(t.path, std::move(text), frames_offset, kFramesFieldWidth, time_offset,
                       kFrameTimeFieldWidth, mode);
  takes_.push_back(std::move(t));
  return &takes_.back();
}

// The open take of `avatar`; a new part when its layout changed; null when none can be.
Recorder::Take* Recorder::take_for(std::uint32_t avatar, std::size_t values) {
  Take* current = nullptr;
  std::uint32_t parts = 0;
  for (Take& t : takes_) {
    if (t.avatar != avatar) continue;
    parts = std::max(parts, t.part);
    if (t.open) current = &t;
  }
  if (current && current->values == values) return current;
  if (current) close_take(*current);  // the layout changed: this part is done
  return open_take(avatar, parts + 1, values);
}

void Recorder::append(std::uint32_t avatar, std::span<const float> values, std::int64_t time_ns,
                      std::string_view text_values,
                      std::optional<std::uint32_t> sender_frame) {
  if (!active_) return;
  Take* take = take_for(avatar, values.size());
  if (!take) {
    ++rejected_;
    return;
  }
  line_.clear();
  if (!text_values.empty()) {
    // The sender's tokens, one space apart (its separators may be tabs, runs, NULs).
    std::size_t i = 0;
    while (i < text_values.size()) {
      while (i < text_values.size() && is_motion_separator(text_values[i])) ++i;
      const std::size_t begin = i;
      while (i < text_values.size() && !is_motion_separator(text_values[i])) ++i;
      if (i == begin) break;
      if (!line_.empty()) line_ += ' ';
      line_.append(text_values.substr(begin, i - begin));
    }
    line_ += '\n';
  } else {
    append_motion_line(values, line_);
  }
  if (!writer_->append(take->id, line_)) {
    ++take->overflow;
    return;
  }
  ++take->frames;
  ++frames_;
  if (time_ns != 0) {
    take->rate.add(time_ns, sender_frame ? *sender_frame : take->frames);
    if (first_ns_ == 0) first_ns_ = time_ns;
    last_ns_ = time_ns;
    if (last_flush_ns_ == 0) last_flush_ns_ = time_ns;
    flush_if_due(time_ns);
  }
}

double Recorder::frame_time_of(const Take& t) const {
  if (request_.frame_time > 0.0) return request_.frame_time;
  if (!t.rate.measured()) return request_.fallback_frame_time;
  return snap_frame_time(t.rate.frame_time());
}

void Recorder::flush_if_due(std::int64_t now_ns) {
  if (!active_) return;
  if (last_flush_ns_ == 0) {
    last_flush_ns_ = now_ns;
    return;
  }
  if (static_cast<double>(now_ns - last_flush_ns_) >= options_.flush_interval_s * 1e9) {
    last_flush_ns_ = now_ns;
    flush();
  }
}

void Recorder::flush() {
  for (Take& t : takes_)
    if (t.open) writer_->hand_off(t.id, frame_time_of(t));
}

void Recorder::close_take(Take& t) {
  writer_->close(t.id, frame_time_of(t));
  t.open = false;
}

void Recorder::stop() {
  if (!active_) return;
  for (Take& t : takes_)
    if (t.open) close_take(t);
  active_ = false;
}

void Recorder::wait() {
  writer_->wait_idle();
}

TakeStatus Recorder::take_status(std::size_t i) const {
  const Take& t = takes_[i];
  const TakeFileResult r = writer_->result(t.id);
  TakeStatus s;
  s.avatar = t.avatar;
  s.part = t.part;
  s.value_count = static_cast<std::uint32_t>(t.values);
  set_text(s.path, t.path);
  s.frames = t.frames;
  s.frames_on_disk = r.frames_on_disk;
  s.overflow = t.overflow;
  s.lost = r.frames_lost;
  s.frame_time = frame_time_of(t);
  s.rate_measured = request_.frame_time > 0.0 || t.rate.measured();
  s.slowest_hz = t.rate.slowest_hz();
  s.fastest_hz = t.rate.fastest_hz();
  s.rate_changed = t.rate.rate_changed();
  s.created = r.created;
  s.open = t.open;
  s.closed = r.closed;
  set_text(s.error, r.error);
  return s;
}

double Recorder::elapsed_s() const {
  return first_ns_ != 0 ? static_cast<double>(last_ns_ - first_ns_) * 1e-9 : 0.0;
}

}  // namespace mocap
