#include "candide/track/frame_source_decoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/display.h>
#include <libswscale/swscale.h>
}
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>

namespace candide {
namespace {

// FFmpeg prints its own complaints ("moov atom not found") on stderr, which would break the
// rule of one clear sentence per bad input.
void set_log_level() {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* level = std::getenv("OPENCV_FFMPEG_LOGLEVEL");
    av_log_set_level(level && *level ? std::atoi(level) : AV_LOG_QUIET);
  });
}

constexpr size_t kSlackBytes = 256;

}  // namespace

struct FrameSourceDecoder::State {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* convert = nullptr;
  int stream = -1;
  bool pending = false;              // `frame` holds the next frame to return (a seek left it)
  int64_t origin = AV_NOPTS_VALUE;   // the first frame's timestamp: frame 0
  int rotation = 0;                  // degrees OpenCV turns frames clockwise: the display matrix's angle
  cv::Mat upright;                   // the converted frame before its rotation

  ~State() { close(); }

  void close() {
    sws_freeContext(convert);
    convert = nullptr;
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
    stream = -1;
    pending = false;
    origin = AV_NOPTS_VALUE;
    rotation = 0;
  }

  const AVStream* video() const { return format->streams[stream]; }

  // The next decoded frame into `frame`: packets of the video stream fed to the decoder
  // (damaged ones skipped, as OpenCV's backend skips them), then its delayed frames at the end.
  bool decode_next() {
    for (;;) {
      const int got = avcodec_receive_frame(codec, frame);
      if (got == 0) {
        if (origin == AV_NOPTS_VALUE) origin = frame->best_effort_timestamp;
        return true;
      }
      if (got != AVERROR(EAGAIN)) return false;  // the end (or a decoder that cannot go on)
      for (;;) {
        if (av_read_frame(format, packet) < 0) {
          avcodec_send_packet(codec, nullptr);  // drain the frames the decoder still holds
          break;
        }
        const bool ours = packet->stream_index == stream;
        const int sent = ours ? avcodec_send_packet(codec, packet) : -1;
        av_packet_unref(packet);
        if (sent == 0) break;
      }
    }
  }

  // The frame's index at the stream's rate, counted from frame 0; -1 when it has no timestamp.
  int index_of_frame(double fps) const {
    const int64_t t = frame->best_effort_timestamp;
    if (t == AV_NOPTS_VALUE || origin == AV_NOPTS_VALUE) return -1;
    return static_cast<int>(std::llround(static_cast<double>(t - origin) * av_q2d(video()->time_base) * fps));
  }

  // Bicubic to BGR24 (OpenCV's choice: the same scaler, so the same bytes), then upright.
  bool convert_frame(cv::Mat& bgr) {
    convert = sws_getCachedContext(convert, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                                   frame->width, frame->height, AV_PIX_FMT_BGR24, SWS_BICUBIC, nullptr, nullptr,
                                   nullptr);
    if (!convert) return false;
    cv::Mat& out = rotation ? upright : bgr;
    // swscale's vector code writes whole blocks, up to a few dozen bytes past a row's end: the
    // image keeps slack rows after its last (a header over the top rows, still continuous).
    const size_t row = 3 * static_cast<size_t>(frame->width);
    if (out.rows != frame->height || out.cols != frame->width || out.type() != CV_8UC3 || !out.isContinuous() ||
        static_cast<size_t>(out.datalimit - out.dataend) < kSlackBytes) {
      const int slack_rows = static_cast<int>((kSlackBytes + row - 1) / row);
      out = cv::Mat(frame->height + slack_rows, frame->width, CV_8UC3).rowRange(0, frame->height);
    }
    uint8_t* planes[4] = {out.data, nullptr, nullptr, nullptr};
    int strides[4] = {static_cast<int>(out.step[0]), 0, 0, 0};
    sws_scale(convert, frame->data, frame->linesize, 0, frame->height, planes, strides);
    if (rotation == 90) cv::rotate(upright, bgr, cv::ROTATE_90_CLOCKWISE);
    if (rotation == 180) cv::rotate(upright, bgr, cv::ROTATE_180);
    if (rotation == 270) cv::rotate(upright, bgr, cv::ROTATE_90_COUNTERCLOCKWISE);
    return true;
  }
};

FrameSourceDecoder::FrameSourceDecoder() : s_(std::make_unique<State>()) {}
FrameSourceDecoder::~FrameSourceDecoder() = default;

bool FrameSourceDecoder::open(const std::string& path) {
  State& s = *s_;
  s.close();
  set_log_level();
  if (avformat_open_input(&s.format, path.c_str(), nullptr, nullptr) < 0) return false;
  if (avformat_find_stream_info(s.format, nullptr) < 0) return false;
  for (unsigned i = 0; i < s.format->nb_streams && s.stream < 0; ++i)
    if (s.format->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) s.stream = static_cast<int>(i);
  if (s.stream < 0) return false;
  const AVCodecParameters* parameters = s.video()->codecpar;
  const AVCodec* decoder = avcodec_find_decoder(parameters->codec_id);
  if (!decoder) return false;
  s.codec = avcodec_alloc_context3(decoder);
  if (!s.codec || avcodec_parameters_to_context(s.codec, parameters) < 0) return false;
  s.codec->thread_count = 1;
  if (avcodec_open2(s.codec, decoder, nullptr) < 0) return false;
  s.packet = av_packet_alloc();
  s.frame = av_frame_alloc();
  if (!s.packet || !s.frame) return false;
  // OpenCV's CAP_PROP_ORIENTATION_META, applied as its CAP_PROP_ORIENTATION_AUTO does.
  if (const uint8_t* matrix = av_stream_get_side_data(s.video(), AV_PKT_DATA_DISPLAYMATRIX, nullptr)) {
    const int degrees = static_cast<int>(std::lround(av_display_rotation_get(reinterpret_cast<const int32_t*>(matrix))));
    s.rotation = (degrees % 360 + 360) % 360;
  }
  return true;
}

bool FrameSourceDecoder::read(cv::Mat* bgr) {
  State& s = *s_;
  if (!s.codec) return false;
  if (!s.pending && !s.decode_next()) return false;
  s.pending = false;
  return !bgr || s.convert_frame(*bgr);
}

bool FrameSourceDecoder::seek(int index) {
  State& s = *s_;
  const double rate = fps();
  if (!s.codec || index < 0 || !(rate > 0)) return false;
  if (s.origin == AV_NOPTS_VALUE && !read(nullptr)) return false;  // frame 0's timestamp first
  // Seek to a key frame a little before the target (further back while it lands after it),
  // then decode forward to it.
  for (int before = 16;; before *= 2) {
    const int from = std::max(index - before, 0);
    const int64_t t = s.origin + std::llround(from / rate / av_q2d(s.video()->time_base));
    if (av_seek_frame(s.format, s.stream, t, AVSEEK_FLAG_BACKWARD) < 0) return false;
    avcodec_flush_buffers(s.codec);
    s.pending = false;
    if (!s.decode_next()) return false;
    int at = s.index_of_frame(rate);
    if (at < 0) return false;
    if (at > index) {
      if (from == 0) return false;
      continue;
    }
    while (at < index) {
      if (!s.decode_next()) return false;
      at = s.index_of_frame(rate);
      if (at < 0) return false;
    }
    s.pending = at == index;  // past it: the timestamps skip this frame
    return s.pending;
  }
}

double FrameSourceDecoder::frame_count() const {
  const State& s = *s_;
  if (!s.format || s.stream < 0) return 0;
  if (s.video()->nb_frames > 0) return static_cast<double>(s.video()->nb_frames);
  double seconds = static_cast<double>(s.format->duration) / AV_TIME_BASE;
  if (!(seconds > 0)) seconds = static_cast<double>(s.video()->duration) * av_q2d(s.video()->time_base);
  return std::floor(seconds * fps() + 0.5);
}

double FrameSourceDecoder::fps() const {
  const State& s = *s_;
  if (!s.format || s.stream < 0) return 0;
  const double guess = av_q2d(av_guess_frame_rate(s.format, const_cast<AVStream*>(s.video()), nullptr));
  if (guess > 0) return guess;
  return s.codec && s.codec->time_base.num > 0 ? 1.0 / av_q2d(s.codec->time_base) : 0;
}

}  // namespace candide
