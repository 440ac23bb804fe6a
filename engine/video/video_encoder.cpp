#include "engine/video/video_encoder.h"

#include <algorithm>
#include <optional>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "engine/io/atomic_file.h"

namespace engine {
namespace {

std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

struct VideoEncoder::Impl {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::string path;
  std::optional<AtomicFile> file;  ///< libav writes its temporary file; close() commits it
  int width = 0, height = 0;
  int64_t frames = 0;
  bool open = false;

  bool fail(std::string& error, const std::string& what, int code) {
    error = path + ": " + what + (code < 0 ? ": " + avError(code) : std::string());
    release(true);
    return false;
  }
  bool drain(AVFrame* f, std::string& error);
  void release(bool removeTemp);
};

// Sends one frame (nullptr flushes) and writes every packet the encoder returns.
bool VideoEncoder::Impl::drain(AVFrame* f, std::string& error) {
  int rc = avcodec_send_frame(codec, f);
  if (rc < 0) return fail(error, "encoding failed", rc);
  for (;;) {
    rc = avcodec_receive_packet(codec, packet);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return true;
    if (rc < 0) return fail(error, "encoding failed", rc);
    // Each frame lasts one tick of 1/fps, so the file's duration is frames / fps.
    if (packet->duration == 0) packet->duration = 1;
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    rc = av_interleaved_write_frame(format, packet);
    if (rc < 0) return fail(error, "cannot write a packet", rc);
  }
}

void VideoEncoder::Impl::release(bool removeTemp) {
  if (format != nullptr && format->pb != nullptr) avio_closep(&format->pb);
  avformat_free_context(format);
  avcodec_free_context(&codec);
  av_frame_free(&frame);
  av_packet_free(&packet);
  sws_freeContext(sws);
  format = nullptr;
  stream = nullptr;
  sws = nullptr;
  if (removeTemp) file.reset();
  open = false;
}

VideoEncoder::VideoEncoder() : impl_(std::make_unique<Impl>()) {}

VideoEncoder::~VideoEncoder() {
  if (impl_->open) impl_->release(true);
}

bool VideoEncoder::open(const std::string& path, int width, int height, int fps, std::string& error,
                        const VideoOptions& options) {
  Impl& m = *impl_;
  if (m.open) {
    error = path + ": the encoder is already writing " + m.path;
    return false;
  }
  m.path = path;
  m.file.reset();
  m.frames = 0;
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    error = path + ": video size " + std::to_string(width) + "x" + std::to_string(height) +
            " must be positive and even in both dimensions (yuv420p)";
    return false;
  }
  if (fps <= 0 || fps > 1000) {
    error = path + ": fps " + std::to_string(fps) + " must be in 1..1000";
    return false;
  }
  const AVOutputFormat* container = av_guess_format(nullptr, path.c_str(), nullptr);
  if (container == nullptr) {
    error = path + ": unknown container; use an .mp4 file name";
    return false;
  }
  // FFmpeg's log level is process-wide; at its default (info) libx264 prints its settings to
  // stderr. Libraries do not print, so quieten it unless the application chose a level.
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_QUIET);
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (h264 == nullptr) {
    error = path + ": this FFmpeg has no libx264 encoder";
    return false;
  }
  m.width = width;
  m.height = height;
  m.file.emplace(path);
  int rc =
      avformat_alloc_output_context2(&m.format, container, nullptr, m.file->tempPath().c_str());
  if (rc < 0 || m.format == nullptr) return m.fail(error, "cannot create the container", rc);
  m.stream = avformat_new_stream(m.format, nullptr);
  m.codec = avcodec_alloc_context3(h264);
  if (m.stream == nullptr || m.codec == nullptr) return m.fail(error, "out of memory", 0);

  // H.264 in yuv420p with BT.709 tags, which every player shows with the intended colours.
  AVCodecContext* c = m.codec;
  c->width = width;
  c->height = height;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = AVRational{1, fps};
  c->framerate = AVRational{fps, 1};
  c->gop_size = std::max(1, fps * options.keyframeSeconds);
  c->thread_count = options.threads;
  c->colorspace = AVCOL_SPC_BT709;
  c->color_primaries = AVCOL_PRI_BT709;
  c->color_trc = AVCOL_TRC_BT709;
  c->color_range = AVCOL_RANGE_MPEG;
  av_opt_set(c->priv_data, "preset", options.preset.c_str(), 0);
  av_opt_set(c->priv_data, "crf", std::to_string(options.crf).c_str(), 0);
  // Libraries do not print: x264's own log is off; failures come back as error codes.
  av_opt_set(c->priv_data, "x264-params", "log=-1", 0);
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  rc = avcodec_open2(c, h264, nullptr);
  if (rc < 0) return m.fail(error, "cannot open libx264 (preset " + options.preset + ")", rc);
  rc = avcodec_parameters_from_context(m.stream->codecpar, c);
  if (rc < 0) return m.fail(error, "cannot set the stream parameters", rc);
  m.stream->time_base = c->time_base;
  m.stream->avg_frame_rate = c->framerate;

  rc = avio_open(&m.format->pb, m.file->tempPath().c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) return m.fail(error, "cannot open " + m.file->tempPath() + " for writing", rc);
  rc = avformat_write_header(m.format, nullptr);
  if (rc < 0) return m.fail(error, "cannot write the header", rc);

  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (m.frame == nullptr || m.packet == nullptr) return m.fail(error, "out of memory", 0);
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = width;
  m.frame->height = height;
  rc = av_frame_get_buffer(m.frame, 0);
  if (rc < 0) return m.fail(error, "cannot allocate a frame", rc);
  m.sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                         SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (m.sws == nullptr) return m.fail(error, "cannot create the RGBA to YUV converter", 0);
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(m.sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  m.open = true;
  return true;
}

bool VideoEncoder::addFrame(const uint8_t* rgbaTopRowFirst, std::string& error) {
  Impl& m = *impl_;
  if (!m.open) {
    error = (m.path.empty() ? std::string("video") : m.path) + ": addFrame before open";
    return false;
  }
  int rc = av_frame_make_writable(m.frame);
  if (rc < 0) return m.fail(error, "cannot reuse the frame buffer", rc);
  const uint8_t* src[1] = {rgbaTopRowFirst};
  const int stride[1] = {4 * m.width};
  sws_scale(m.sws, src, stride, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames++;
  return m.drain(m.frame, error);
}

bool VideoEncoder::close(std::string& error) {
  Impl& m = *impl_;
  if (!m.open) {
    error = (m.path.empty() ? std::string("video") : m.path) + ": close without open";
    return false;
  }
  if (!m.drain(nullptr, error)) return false;
  int rc = av_write_trailer(m.format);
  if (rc < 0) return m.fail(error, "cannot finish the file", rc);
  m.release(false);
  const bool committed = m.file->commit(error);
  m.file.reset();
  return committed;
}

bool VideoEncoder::isOpen() const { return impl_->open; }
int64_t VideoEncoder::frameCount() const { return impl_->frames; }

}  // namespace engine
