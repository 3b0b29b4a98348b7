// Test helper: every frame of a video file decoded through libavformat/libavcodec into RGBA
// (top row first), with the stream's size, rate and each frame's time.
#pragma once
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <filesystem>
#include <string>
#include <vector>

namespace mocap::test {

struct DecodedVideo {
  std::string error;  // empty when the file decoded
  std::string codec;  // "h264", "gif", "vp9"
  int width = 0, height = 0;
  AVRational rate{0, 1};  // the stream's average frame rate
  std::vector<std::vector<unsigned char>> frames;
  std::vector<double> times_s;  // presentation time of each frame
};

inline DecodedVideo decode_video(const std::filesystem::path& path) {
  DecodedVideo v;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.string().c_str(), nullptr, nullptr) < 0) {
    v.error = "cannot open " + path.string();
    return v;
  }
  AVCodecContext* ctx = nullptr;
  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  SwsContext* sws = nullptr;
  const AVCodec* codec = nullptr;
  const int index = avformat_find_stream_info(fmt, nullptr) < 0
                        ? -1
                        : av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (index < 0 || !codec) {
    v.error = "no video stream in " + path.string();
  } else {
    AVStream* st = fmt->streams[index];
    ctx = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(ctx, st->codecpar);
    ctx->thread_count = 1;
    if (avcodec_open2(ctx, codec, nullptr) < 0) v.error = "cannot open the decoder";
    v.codec = codec->name;
    v.width = ctx->width;
    v.height = ctx->height;
    v.rate = st->avg_frame_rate;
    auto take_frames = [&] {
      while (avcodec_receive_frame(ctx, frame) == 0) {
        sws = sws_getCachedContext(
            sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
            frame->width, frame->height, AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
        std::vector<unsigned char> rgba(static_cast<std::size_t>(frame->width) * frame->height * 4);
        uint8_t* planes[1] = {rgba.data()};
        int strides[1] = {frame->width * 4};
        sws_scale(sws, frame->data, frame->linesize, 0, frame->height, planes, strides);
        v.frames.push_back(std::move(rgba));
        const int64_t pts = frame->best_effort_timestamp;
        v.times_s.push_back(
            pts == AV_NOPTS_VALUE ? -1.0 : static_cast<double>(pts) * av_q2d(st->time_base));
      }
    };
    while (v.error.empty() && av_read_frame(fmt, packet) >= 0) {
      if (packet->stream_index == index && avcodec_send_packet(ctx, packet) == 0) take_frames();
      av_packet_unref(packet);
    }
    if (v.error.empty()) {
      avcodec_send_packet(ctx, nullptr);
      take_frames();
    }
  }
  sws_freeContext(sws);
  av_packet_free(&packet);
  av_frame_free(&frame);
  avcodec_free_context(&ctx);
  avformat_close_input(&fmt);
  return v;
}

// Mean absolute difference over the RGB channels of two same-size RGBA images, and the
// fraction of pixels whose worst channel differs by more than `far`.
struct FrameDifference {
  double mean = 1e9;
  double far_fraction = 1.0;
};
inline FrameDifference frame_difference(const std::vector<unsigned char>& a,
                                        const std::vector<unsigned char>& b, int far) {
  FrameDifference d;
  if (a.size() != b.size() || a.empty()) return d;
  double sum = 0;
  std::size_t far_count = 0;
  for (std::size_t i = 0; i < a.size(); i += 4) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a[i + c]) - int(b[i + c]));
      sum += diff;
      worst = std::max(worst, diff);
    }
    far_count += worst > far;
  }
  d.mean = sum / static_cast<double>(a.size() / 4 * 3);
  d.far_fraction = static_cast<double>(far_count) / static_cast<double>(a.size() / 4);
  return d;
}

// Where frames `a` and `b` differ (worst channel > `threshold`), the fraction of those pixels
// at which `picture` is closer to `a` than to `b`: near 1 when the picture shows a's frame.
inline double closer_to_first(const std::vector<unsigned char>& picture,
                              const std::vector<unsigned char>& a,
                              const std::vector<unsigned char>& b, int threshold,
                              std::size_t* changed = nullptr) {
  std::size_t differ = 0, closer = 0;
  if (picture.size() != a.size() || a.size() != b.size()) return 0.0;
  for (std::size_t i = 0; i < a.size(); i += 4) {
    int worst = 0, da = 0, db = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      worst = std::max(worst, std::abs(int(a[i + c]) - int(b[i + c])));
      da += std::abs(int(picture[i + c]) - int(a[i + c]));
      db += std::abs(int(picture[i + c]) - int(b[i + c]));
    }
    if (worst <= threshold) continue;
    ++differ;
    closer += da < db;
  }
  if (changed) *changed = differ;
  return differ ? static_cast<double>(closer) / static_cast<double>(differ) : 0.0;
}

}  // namespace mocap::test
