#include "engine/render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "core/atomic_file.h"

namespace unipoint {
namespace {

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof(buf));
  return buf;
}

// RAII owners of the libav objects
struct CodecContextDeleter {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsDeleter {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using FramePtr = std::unique_ptr<AVFrame, FrameDeleter>;
using PacketPtr = std::unique_ptr<AVPacket, PacketDeleter>;
using SwsPtr = std::unique_ptr<SwsContext, SwsDeleter>;

const AVCodec* pick_encoder(const std::string& forced, const std::filesystem::path& path) {
  if (!forced.empty()) {
    const AVCodec* c = avcodec_find_encoder_by_name(forced.c_str());
    if (!c) throw std::runtime_error(path.string() + ": libavcodec has no encoder '" + forced + "'");
    return c;
  }
  if (const AVCodec* c = avcodec_find_encoder_by_name("libx264")) return c;
  if (const AVCodec* c = avcodec_find_encoder(AV_CODEC_ID_H264)) return c;
  std::cerr << "video: libavcodec has no H.264 encoder; writing MPEG-4 Part 2 to " << path.string()
            << "\n";
  if (const AVCodec* c = avcodec_find_encoder(AV_CODEC_ID_MPEG4)) return c;
  throw std::runtime_error(path.string() + ": libavcodec has neither an H.264 nor an MPEG-4 encoder");
}

}  // namespace

struct VideoWriter::Impl {
  std::filesystem::path path, temp;
  int width = 0, height = 0;
  AVFormatContext* format = nullptr;
  AVStream* stream = nullptr;
  CodecContextPtr codec;
  FramePtr frame;
  PacketPtr packet;
  SwsPtr sws;
  int frames = 0;
  bool header_written = false, finished = false;

  ~Impl() {
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished && !temp.empty()) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
    }
  }

  void check(int ret, const char* what) const {
    if (ret < 0) throw std::runtime_error(path.string() + ": " + what + ": " + av_error(ret));
  }

  // Sends a frame (or nullptr to flush) and writes every packet the encoder returns.
  void encode(AVFrame* f) {
    check(avcodec_send_frame(codec.get(), f), "encoding a frame");
    for (;;) {
      const int ret = avcodec_receive_packet(codec.get(), packet.get());
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
      check(ret, "receiving a packet");
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet.get()), "writing a packet");
    }
  }
};

VideoWriter::VideoWriter(std::filesystem::path path, int width, int height,
                         const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = std::move(path);
  m.width = width;
  m.height = height;
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw std::runtime_error(m.path.string() + ": video size " + std::to_string(width) + "x" +
                             std::to_string(height) + " must be positive and even");
  }
  if (options.fps <= 0 || options.fps > 240) {
    throw std::runtime_error(m.path.string() + ": fps " + std::to_string(options.fps) +
                             " out of range (1..240)");
  }
  // libx264 reports its settings and statistics through av_log at info level: keep errors only
  av_log_set_level(AV_LOG_ERROR);
  if (!m.path.parent_path().empty()) std::filesystem::create_directories(m.path.parent_path());
  // the temporary keeps the .mp4 ending so that libavformat and readers see an MP4
  // (built by append: GCC 12 warns falsely about "." + std::string under -O3)
  std::string temp_name = ".";
  temp_name.append(m.path.stem().string()).append(".tmp").append(std::to_string(::getpid()));
  temp_name.append(".mp4");
  m.temp = m.path.parent_path() / temp_name;

  m.check(avformat_alloc_output_context2(&m.format, nullptr, "mp4", m.temp.c_str()),
          "allocating the MP4 muxer");
  const AVCodec* enc = pick_encoder(options.codec, m.path);
  m.stream = avformat_new_stream(m.format, nullptr);
  if (!m.stream) throw std::runtime_error(m.path.string() + ": cannot add a video stream");
  m.codec.reset(avcodec_alloc_context3(enc));
  AVCodecContext* c = m.codec.get();
  c->width = width;
  c->height = height;
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->time_base = AVRational{1, options.fps};
  c->framerate = AVRational{options.fps, 1};
  c->gop_size = 2 * options.fps;
  c->max_b_frames = 2;
  // one encoder thread: bench workers render in parallel, and output bytes stay reproducible
  c->thread_count = 1;
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* opts = nullptr;
  if (enc->id == AV_CODEC_ID_H264) {
    av_dict_set(&opts, "preset", options.preset.c_str(), 0);
    av_dict_set(&opts, "crf", std::to_string(options.crf).c_str(), 0);
  } else {
    c->bit_rate = 4'000'000;
  }
  const int ret = avcodec_open2(c, enc, &opts);
  av_dict_free(&opts);
  m.check(ret, "opening the encoder");
  m.check(avcodec_parameters_from_context(m.stream->codecpar, c), "copying codec parameters");
  m.stream->time_base = c->time_base;
  m.stream->avg_frame_rate = c->framerate;
  m.check(avio_open(&m.format->pb, m.temp.c_str(), AVIO_FLAG_WRITE), "opening the file");
  m.check(avformat_write_header(m.format, nullptr), "writing the MP4 header");
  m.header_written = true;

  m.frame.reset(av_frame_alloc());
  m.frame->format = c->pix_fmt;
  m.frame->width = width;
  m.frame->height = height;
  m.check(av_frame_get_buffer(m.frame.get(), 0), "allocating a frame");
  m.packet.reset(av_packet_alloc());
  m.sws.reset(sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                             SWS_BILINEAR, nullptr, nullptr, nullptr));
  if (!m.sws) throw std::runtime_error(m.path.string() + ": cannot set up RGB -> YUV conversion");
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const RgbImage& img) {
  Impl& m = *impl_;
  if (m.finished) throw std::runtime_error(m.path.string() + ": write after finish");
  if (img.width != m.width || img.height != m.height) {
    throw std::runtime_error(m.path.string() + ": frame " + std::to_string(img.width) + "x" +
                             std::to_string(img.height) + " in a " + std::to_string(m.width) +
                             "x" + std::to_string(m.height) + " video");
  }
  m.check(av_frame_make_writable(m.frame.get()), "making the frame writable");
  const std::uint8_t* src[1] = {img.rgb.data()};
  const int stride[1] = {3 * img.width};
  sws_scale(m.sws.get(), src, stride, 0, img.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.frames++;
  m.encode(m.frame.get());
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.encode(nullptr);
  m.check(av_write_trailer(m.format), "writing the MP4 trailer");
  m.check(avio_closep(&m.format->pb), "closing the file");
  std::filesystem::rename(m.temp, m.path);
  m.finished = true;
}

int VideoWriter::frames_written() const { return impl_->frames; }
std::string VideoWriter::codec_name() const { return impl_->codec->codec->name; }

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  const AVCodec* enc = avcodec_find_encoder(AV_CODEC_ID_PNG);
  if (!enc) throw std::runtime_error(path.string() + ": libavcodec has no PNG encoder");
  CodecContextPtr c(avcodec_alloc_context3(enc));
  c->width = image.width;
  c->height = image.height;
  c->pix_fmt = AV_PIX_FMT_RGB24;
  c->time_base = AVRational{1, 1};
  auto check = [&](int ret, const char* what) {
    if (ret < 0) throw std::runtime_error(path.string() + ": " + what + ": " + av_error(ret));
  };
  check(avcodec_open2(c.get(), enc, nullptr), "opening the PNG encoder");
  FramePtr f(av_frame_alloc());
  f->format = AV_PIX_FMT_RGB24;
  f->width = image.width;
  f->height = image.height;
  check(av_frame_get_buffer(f.get(), 0), "allocating a frame");
  for (int y = 0; y < image.height; ++y) {
    std::copy_n(image.pixel(0, y), 3 * image.width, f->data[0] + y * f->linesize[0]);
  }
  f->pts = 0;
  PacketPtr p(av_packet_alloc());
  check(avcodec_send_frame(c.get(), f.get()), "encoding");
  check(avcodec_send_frame(c.get(), nullptr), "flushing");
  check(avcodec_receive_packet(c.get(), p.get()), "receiving the PNG");
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(p->data),
                                           static_cast<std::size_t>(p->size)));
}

VideoInfo read_video(const std::filesystem::path& path, std::vector<RgbImage>* frames) {
  auto fail = [&](const std::string& what, int ret) {
    return std::runtime_error(path.string() + ": " + what + (ret < 0 ? ": " + av_error(ret) : ""));
  };
  AVFormatContext* raw = nullptr;
  int ret = avformat_open_input(&raw, path.c_str(), nullptr, nullptr);
  if (ret < 0) throw fail("cannot open", ret);
  std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> fmt(
      raw, [](AVFormatContext* f) { avformat_close_input(&f); });
  if ((ret = avformat_find_stream_info(fmt.get(), nullptr)) < 0) throw fail("no stream info", ret);
  const AVCodec* dec = nullptr;
  const int si = av_find_best_stream(fmt.get(), AVMEDIA_TYPE_VIDEO, -1, -1, &dec, 0);
  if (si < 0 || !dec) throw fail("no video stream", si);
  const AVStream* st = fmt->streams[si];
  CodecContextPtr c(avcodec_alloc_context3(dec));
  if ((ret = avcodec_parameters_to_context(c.get(), st->codecpar)) < 0) throw fail("codec parameters", ret);
  c->thread_count = 1;
  if ((ret = avcodec_open2(c.get(), dec, nullptr)) < 0) throw fail("cannot open the decoder", ret);

  VideoInfo info;
  info.width = st->codecpar->width;
  info.height = st->codecpar->height;
  info.codec = dec->name;
  const AVRational r = st->avg_frame_rate.num ? st->avg_frame_rate : st->r_frame_rate;
  info.fps = r.den ? av_q2d(r) : 0.0;

  FramePtr f(av_frame_alloc());
  PacketPtr p(av_packet_alloc());
  SwsPtr sws;
  auto drain = [&]() {
    for (;;) {
      const int r2 = avcodec_receive_frame(c.get(), f.get());
      if (r2 == AVERROR(EAGAIN) || r2 == AVERROR_EOF) return;
      if (r2 < 0) throw fail("decoding", r2);
      ++info.frames;
      if (frames) {
        sws.reset(sws_getCachedContext(sws.release(), f->width, f->height,
                                       static_cast<AVPixelFormat>(f->format), f->width, f->height,
                                       AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr));
        RgbImage img(f->width, f->height);
        std::uint8_t* dst[1] = {img.rgb.data()};
        const int stride[1] = {3 * img.width};
        sws_scale(sws.get(), f->data, f->linesize, 0, f->height, dst, stride);
        frames->push_back(std::move(img));
      }
    }
  };
  while (av_read_frame(fmt.get(), p.get()) >= 0) {
    if (p->stream_index == si) {
      if ((ret = avcodec_send_packet(c.get(), p.get())) < 0) throw fail("decoding", ret);
      drain();
    }
    av_packet_unref(p.get());
  }
  avcodec_send_packet(c.get(), nullptr);
  drain();
  info.duration_s = info.fps > 0 ? info.frames / info.fps : 0.0;
  return info;
}

}  // namespace unipoint
