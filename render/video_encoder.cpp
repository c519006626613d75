#include "render/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace stride::render {
namespace {

std::string averr(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

struct VideoEncoder::Impl {
  std::string path, tmp;
  int width = 0, height = 0, frames = 0;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  bool finished = false;

  [[noreturn]] void fail(const std::string& what, int code = 0) {
    throw std::runtime_error("video " + path + ": " + what + (code ? ": " + averr(code) : std::string()));
  }

  void drain(bool flush) {
    int r = avcodec_send_frame(codec, flush ? nullptr : frame);
    if (r < 0) fail("encoding failed", r);
    while (true) {
      r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) break;
      if (r < 0) fail("encoding failed", r);
      // Every frame lasts 1/fps: without a duration the last packet gets 0 and demuxers applying the MP4 edit
      // list drop that frame.
      if (packet->duration <= 0) packet->duration = 1;
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      r = av_interleaved_write_frame(fmt, packet);
      if (r < 0) fail("writing failed", r);
    }
  }

  void release() {
    if (sws) sws_freeContext(sws), sws = nullptr;
    if (frame) av_frame_free(&frame);
    if (packet) av_packet_free(&packet);
    if (codec) avcodec_free_context(&codec);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
      fmt = nullptr;
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, const VideoOptions& opt)
    : impl_(new Impl) {
  Impl& m = *impl_;
  m.path = path;
  m.tmp = path + ".tmp." + std::to_string(::getpid()) + ".mp4";
  m.width = width, m.height = height;
  av_log_set_level(AV_LOG_ERROR);  // libx264's banner and statistics are not ours to print
  try {
    if (width % 2 || height % 2) m.fail("width and height must be even for yuv420p");
    int r = avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.tmp.c_str());
    if (r < 0 || !m.fmt) m.fail("cannot create the MP4 container", r);
    const AVCodec* enc = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (!enc) m.fail("no H.264 encoder in this libavcodec (libx264 missing)");
    m.stream = avformat_new_stream(m.fmt, nullptr);
    m.codec = avcodec_alloc_context3(enc);
    m.codec->width = width;
    m.codec->height = height;
    m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    m.codec->time_base = AVRational{1, opt.fps};
    m.codec->framerate = AVRational{opt.fps, 1};
    m.codec->gop_size = opt.fps * 2;
    if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(m.codec->priv_data, "preset", opt.preset.c_str(), 0);
    av_opt_set(m.codec->priv_data, "crf", std::to_string(opt.crf).c_str(), 0);
    r = avcodec_open2(m.codec, enc, nullptr);
    if (r < 0) m.fail("cannot open the H.264 encoder", r);
    avcodec_parameters_from_context(m.stream->codecpar, m.codec);
    m.stream->time_base = m.codec->time_base;
    r = avio_open(&m.fmt->pb, m.tmp.c_str(), AVIO_FLAG_WRITE);
    if (r < 0) m.fail("cannot open the output file", r);
    AVDictionary* mux = nullptr;
    av_dict_set(&mux, "movflags", "+faststart", 0);  // index up front: plays while loading in browsers
    r = avformat_write_header(m.fmt, &mux);
    av_dict_free(&mux);
    if (r < 0) m.fail("cannot write the MP4 header", r);
    m.frame = av_frame_alloc();
    m.frame->format = AV_PIX_FMT_YUV420P;
    m.frame->width = width;
    m.frame->height = height;
    r = av_frame_get_buffer(m.frame, 0);
    if (r < 0) m.fail("cannot allocate a frame", r);
    m.packet = av_packet_alloc();
    m.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                           nullptr, nullptr);
    if (!m.sws) m.fail("cannot create the colour converter");
  } catch (...) {
    m.release();
    ::unlink(m.tmp.c_str());
    throw;
  }
}

VideoEncoder::~VideoEncoder() {
  if (!impl_->finished) {
    impl_->release();
    ::unlink(impl_->tmp.c_str());
  }
}

int VideoEncoder::frames() const { return impl_->frames; }

void VideoEncoder::addFrame(const Image& img) {
  Impl& m = *impl_;
  if (img.width != m.width || img.height != m.height) m.fail("frame size differs from the video size");
  int r = av_frame_make_writable(m.frame);
  if (r < 0) m.fail("frame not writable", r);
  const uint8_t* src[1] = {img.rgb.data()};
  const int stride[1] = {3 * img.width};
  sws_scale(m.sws, src, stride, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames++;
  m.drain(false);
}

void VideoEncoder::finish() {
  Impl& m = *impl_;
  m.drain(true);
  int r = av_write_trailer(m.fmt);
  if (r < 0) m.fail("cannot finish the MP4", r);
  m.release();
  if (std::rename(m.tmp.c_str(), m.path.c_str()) != 0) {
    ::unlink(m.tmp.c_str());
    m.fail("cannot rename the finished video into place");
  }
  m.finished = true;
}

VideoInfo probeVideo(const std::string& path) {
  AVFormatContext* fmt = nullptr;
  int r = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr);
  if (r < 0) throw std::runtime_error("cannot open video " + path + ": " + averr(r));
  VideoInfo info;
  AVCodecContext* dec = nullptr;
  AVFrame* frame = av_frame_alloc();
  AVPacket* pkt = av_packet_alloc();
  try {
    if ((r = avformat_find_stream_info(fmt, nullptr)) < 0) throw std::runtime_error(averr(r));
    const AVCodec* codec = nullptr;
    int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
    if (s < 0 || !codec) throw std::runtime_error("no video stream");
    dec = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(dec, fmt->streams[s]->codecpar);
    if ((r = avcodec_open2(dec, codec, nullptr)) < 0) throw std::runtime_error(averr(r));
    info.width = dec->width;
    info.height = dec->height;
    info.codec = codec->name;
    info.pixel_format = av_get_pix_fmt_name(dec->pix_fmt) ? av_get_pix_fmt_name(dec->pix_fmt) : "";
    if (fmt->duration > 0) info.duration = fmt->duration / static_cast<double>(AV_TIME_BASE);
    auto receive = [&]() {
      while (avcodec_receive_frame(dec, frame) == 0) ++info.frames;
    };
    while (av_read_frame(fmt, pkt) >= 0) {
      if (pkt->stream_index == s && avcodec_send_packet(dec, pkt) >= 0) receive();
      av_packet_unref(pkt);
    }
    avcodec_send_packet(dec, nullptr);
    receive();
  } catch (const std::exception& e) {
    av_frame_free(&frame);
    av_packet_free(&pkt);
    avcodec_free_context(&dec);
    avformat_close_input(&fmt);
    throw std::runtime_error("cannot decode video " + path + ": " + e.what());
  }
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  return info;
}

}  // namespace stride::render
