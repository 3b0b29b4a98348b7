// FFmpeg side of VideoEncoder: one output stream, RGBA -> YUV 4:2:0 through libswscale for
// H.264 and VP9, RGBA -> a per-frame palette (GifPalette) for GIF.
#include "app/export/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <system_error>

#include "app/export/gif_palette.h"

namespace mocap::app {
namespace {

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

struct CodecChoice {
  const char* encoder;
  const char* muxer;
  AVPixelFormat pixels;
};
CodecChoice codec_for(VideoFormat format) {
  switch (format) {
    case VideoFormat::Gif:
      return {"gif", "gif", AV_PIX_FMT_PAL8};
    case VideoFormat::Webm:
      return {"libvpx-vp9", "webm", AV_PIX_FMT_YUV420P};
    case VideoFormat::Mp4:
      break;
  }
  return {"libx264", "mp4", AV_PIX_FMT_YUV420P};
}

}  // namespace

std::optional<VideoFormat> video_format_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".mp4") return VideoFormat::Mp4;
  if (ext == ".gif") return VideoFormat::Gif;
  if (ext == ".webm") return VideoFormat::Webm;
  return std::nullopt;
}

const char* to_string(VideoFormat format) {
  switch (format) {
    case VideoFormat::Gif:
      return "GIF";
    case VideoFormat::Webm:
      return "VP9 WebM";
    case VideoFormat::Mp4:
      break;
  }
  return "H.264 MP4";
}

FrameRate frame_rate_of(double frame_time) {
  if (!(frame_time > 0) || !std::isfinite(frame_time)) return {60, 1};
  const AVRational q = av_d2q(1.0 / frame_time, 1001);
  if (q.num <= 0 || q.den <= 0) return {60, 1};
  return {q.num, q.den};
}

FrameRate playable_rate(VideoFormat format, FrameRate rate, int* every_nth) {
  int n = 1;
  if (format == VideoFormat::Gif)
    while (rate.value() / n > 50.0 + 1e-9) ++n;
  if (every_nth) *every_nth = n;
  return {rate.num, rate.den * n};
}

struct VideoEncoder::Impl {
  VideoFormat format = VideoFormat::Mp4;
  AVFormatContext* container = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scale = nullptr;
  GifPalette palette;
  bool header_written = false;

  ~Impl() {
    sws_freeContext(scale);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (container) {
      if (container->pb) avio_closep(&container->pb);
      avformat_free_context(container);
    }
  }

  // Sends `input` (nullptr: flush) and writes every packet the codec has ready.
  bool drain(AVFrame* input, std::string& error) {
    int rc = avcodec_send_frame(codec, input);
    if (rc < 0) {
      error = std::string("encoding failed: ") + av_error(rc);
      return false;
    }
    for (;;) {
      rc = avcodec_receive_packet(codec, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return true;
      if (rc < 0) {
        error = std::string("encoding failed: ") + av_error(rc);
        return false;
      }
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(container, packet);
      if (rc < 0) {
        error = std::string("writing failed: ") + av_error(rc);
        return false;
      }
    }
  }

  bool setup_codec(const VideoSettings& s, std::string& error);
};

bool VideoEncoder::Impl::setup_codec(const VideoSettings& s, std::string& error) {
  const CodecChoice choice = codec_for(format);
  const AVCodec* encoder = avcodec_find_encoder_by_name(choice.encoder);
  if (!encoder) {
    error =
        std::string("this FFmpeg has no ") + choice.encoder + " encoder for " + to_string(format);
    return false;
  }
  codec = avcodec_alloc_context3(encoder);
  codec->width = s.width;
  codec->height = s.height;
  codec->time_base = AVRational{s.rate.den, s.rate.num};
  codec->framerate = AVRational{s.rate.num, s.rate.den};
  codec->pix_fmt = choice.pixels;
  codec->gop_size = std::max(1, static_cast<int>(std::lround(s.rate.value())));  // a key a second
  if (format != VideoFormat::Gif) {
    // What libswscale's default RGB -> YUV matrix is: BT.601, limited range.
    codec->colorspace = AVCOL_SPC_SMPTE170M;
    codec->color_range = AVCOL_RANGE_MPEG;
    codec->color_primaries = AVCOL_PRI_SMPTE170M;
    codec->color_trc = AVCOL_TRC_SMPTE170M;
  }
  if (container->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* opts = nullptr;
  const std::string crf = std::to_string(s.quality);
  if (format == VideoFormat::Mp4) {
    av_dict_set(&opts, "preset", "veryfast", 0);
    av_dict_set(&opts, "crf", crf.c_str(), 0);
  } else if (format == VideoFormat::Webm) {
    av_dict_set(&opts, "deadline", "realtime", 0);
    av_dict_set(&opts, "cpu-used", "8", 0);
    av_dict_set(&opts, "crf", std::to_string(s.quality + 12).c_str(), 0);
    av_dict_set(&opts, "b", "0", 0);
    av_dict_set(&opts, "row-mt", "1", 0);
  }
  const int rc = avcodec_open2(codec, encoder, &opts);
  av_dict_free(&opts);
  if (rc < 0) {
    error = std::string("cannot open the ") + choice.encoder + " encoder: " + av_error(rc);
    return false;
  }
  frame = av_frame_alloc();
  frame->format = codec->pix_fmt;
  frame->width = s.width;
  frame->height = s.height;
  if (av_frame_get_buffer(frame, 0) < 0) {
    error = "out of memory for a video frame";
    return false;
  }
  if (format != VideoFormat::Gif) {
    scale = sws_getContext(s.width, s.height, AV_PIX_FMT_RGBA, s.width, s.height, codec->pix_fmt,
                           SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!scale) {
      error = "libswscale cannot convert RGBA to YUV 4:2:0";
      return false;
    }
  }
  packet = av_packet_alloc();
  return true;
}

VideoEncoder::VideoEncoder() = default;
VideoEncoder::~VideoEncoder() {
  abort();
}

std::filesystem::path VideoEncoder::part_path() const {
  return std::filesystem::path(path_.string() + ".part");
}

bool VideoEncoder::open(const std::filesystem::path& path, const VideoSettings& s,
                        std::string& error) {
  abort();
  path_ = path;
  next_ = written_ = 0;
  const std::optional<VideoFormat> format = video_format_for(path);
  if (!format) {
    error = path.string() + ": expected a .mp4, .gif or .webm file name";
    return false;
  }
  if (s.width <= 0 || s.height <= 0 || s.rate.num <= 0 || s.rate.den <= 0) {
    error = "a video needs a positive size and frame rate";
    return false;
  }
  if (*format != VideoFormat::Gif && (s.width % 2 || s.height % 2)) {
    error = std::string(to_string(*format)) + " needs an even width and height, got " +
            std::to_string(s.width) + "x" + std::to_string(s.height);
    return false;
  }
  av_log_set_level(AV_LOG_ERROR);
  auto impl = std::make_unique<Impl>();
  impl->format = *format;
  const std::string part = part_path().string();
  int rc = avformat_alloc_output_context2(&impl->container, nullptr, codec_for(*format).muxer,
                                          part.c_str());
  if (rc < 0 || !impl->container) {
    error = std::string("no ") + codec_for(*format).muxer + " muxer: " + av_error(rc);
    return false;
  }
  if (!impl->setup_codec(s, error)) return false;
  impl->stream = avformat_new_stream(impl->container, nullptr);
  impl->stream->time_base = impl->codec->time_base;
  impl->stream->avg_frame_rate = impl->codec->framerate;
  impl->stream->r_frame_rate = impl->codec->framerate;
  avcodec_parameters_from_context(impl->stream->codecpar, impl->codec);
  rc = avio_open(&impl->container->pb, part.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) {
    error = "cannot write " + part + ": " + av_error(rc);
    return false;
  }
  impl_ = std::move(impl);  // from here on abort() removes the part file
  AVDictionary* mux = nullptr;
  if (*format == VideoFormat::Mp4) av_dict_set(&mux, "movflags", "+faststart", 0);
  rc = avformat_write_header(impl_->container, &mux);
  av_dict_free(&mux);
  if (rc < 0) {
    error = "cannot write the header of " + part + ": " + av_error(rc);
    abort();
    return false;
  }
  impl_->header_written = true;
  return true;
}

bool VideoEncoder::write(const unsigned char* rgba, std::int64_t index, std::string& error) {
  if (!impl_) {
    error = "the video is not open";
    return false;
  }
  if (index < next_) {
    error = "video frames must come in order";
    return false;
  }
  Impl& m = *impl_;
  if (av_frame_make_writable(m.frame) < 0) {
    error = "out of memory for a video frame";
    return false;
  }
  if (m.format == VideoFormat::Gif) {
    // The palette of the first frame, until a frame brings colours it lacks (a trail
    // appearing, a selection): then that frame's own.
    const int w = m.codec->width, h = m.codec->height;
    if (!m.palette.built()) m.palette.build(rgba, w, h);
    const std::size_t far = m.palette.map(rgba, w, h, m.frame->data[0], m.frame->linesize[0]);
    if (far > 8 + static_cast<std::size_t>(w) * h / 4000) {
      m.palette.build(rgba, w, h);
      m.palette.map(rgba, w, h, m.frame->data[0], m.frame->linesize[0]);
    }
    std::memcpy(m.frame->data[1], m.palette.colours().data(), 256 * 4);
  } else {
    const uint8_t* planes[1] = {rgba};
    const int strides[1] = {m.codec->width * 4};
    sws_scale(m.scale, planes, strides, 0, m.codec->height, m.frame->data, m.frame->linesize);
  }
  m.frame->pts = index;
  if (!m.drain(m.frame, error)) return false;
  next_ = index + 1;
  ++written_;
  return true;
}

bool VideoEncoder::finish(std::string& error) {
  if (!impl_) {
    error = "the video is not open";
    return false;
  }
  if (!impl_->drain(nullptr, error)) {
    abort();
    return false;
  }
  int rc = av_write_trailer(impl_->container);
  impl_->header_written = false;  // written once, even if closing fails
  if (rc >= 0) rc = avio_closep(&impl_->container->pb);
  if (rc < 0) {
    error = "cannot finish " + part_path().string() + ": " + av_error(rc);
    abort();
    return false;
  }
  impl_.reset();
  std::error_code ec;
  std::filesystem::rename(part_path(), path_, ec);
  if (ec) {
    error = "cannot rename " + part_path().string() + " to " + path_.string() + ": " + ec.message();
    std::filesystem::remove(part_path(), ec);
    return false;
  }
  return true;
}

void VideoEncoder::abort() {
  if (!impl_) return;
  // Some muxers free what they hold back (GIF: the last packet) only in the trailer; the
  // part file it goes into is deleted below.
  if (impl_->header_written) av_write_trailer(impl_->container);
  impl_.reset();
  std::error_code ec;
  std::filesystem::remove(part_path(), ec);
}

}  // namespace mocap::app
