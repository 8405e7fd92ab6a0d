#include "engine/render/video_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/render/text_overlay.h"

namespace unipoint {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("unipoint_render_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A square moving across a gradient: every frame different, easy to compress.
RgbImage synthetic_frame(int w, int h, int i) {
  RgbImage img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 255 / w);
      p[1] = static_cast<std::uint8_t>(y * 255 / h);
      p[2] = 128;
      if (std::abs(x - (10 + 2 * i)) < 6 && std::abs(y - h / 2) < 6) p[0] = p[1] = p[2] = 255;
    }
  }
  return img;
}

double psnr(const RgbImage& a, const RgbImage& b) {
  double se = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const double d = double(a.rgb[i]) - double(b.rgb[i]);
    se += d * d;
  }
  const double mse = se / static_cast<double>(a.rgb.size());
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

TEST(VideoWriter, Mp4DecodesToTheFramesWritten) {
  const fs::path file = temp_dir("mp4") / "clip.mp4";
  const int w = 96, h = 64, n = 37;
  VideoOptions o;
  o.fps = 30;
  std::vector<RgbImage> written;
  {
    VideoWriter v(file, w, h, o);
    for (int i = 0; i < n; ++i) {
      written.push_back(synthetic_frame(w, h, i));
      v.write(written.back());
    }
    EXPECT_FALSE(fs::exists(file)) << "visible before finish()";
    v.finish();
    EXPECT_EQ(v.frames_written(), n);
    // Debian's libavcodec has libx264; anything else would be a silent downgrade
    EXPECT_EQ(v.codec_name(), "libx264");
  }
  std::vector<RgbImage> decoded;
  const VideoInfo info = read_video(file, &decoded);
  EXPECT_EQ(info.frames, n);
  EXPECT_EQ(info.width, w);
  EXPECT_EQ(info.height, h);
  EXPECT_NEAR(info.fps, 30.0, 1e-6);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_NEAR(info.duration_s, n / 30.0, 1e-9);
  ASSERT_EQ(decoded.size(), static_cast<std::size_t>(n));
  // lossy, but the same pictures in the same order
  EXPECT_GT(psnr(decoded[0], written[0]), 30.0);
  EXPECT_GT(psnr(decoded[n - 1], written[n - 1]), 30.0);
  EXPECT_LT(psnr(decoded[n - 1], written[0]), psnr(decoded[n - 1], written[n - 1]));
  // nothing but the video is left in the folder
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(file.parent_path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(VideoWriter, AbandonedVideoLeavesNoFile) {
  const fs::path dir = temp_dir("abandoned");
  {
    VideoWriter v(dir / "clip.mp4", 32, 32);
    v.write(synthetic_frame(32, 32, 0));
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(VideoWriter, RejectsOddSizesAndWrongFrames) {
  const fs::path dir = temp_dir("bad");
  EXPECT_THROW(VideoWriter(dir / "odd.mp4", 33, 32), std::runtime_error);
  VideoWriter v(dir / "ok.mp4", 32, 32);
  EXPECT_THROW(v.write(synthetic_frame(64, 32, 0)), std::runtime_error);
}

TEST(Png, RoundTripsExactly) {
  const fs::path file = temp_dir("png") / "still.png";
  RgbImage img = synthetic_frame(50, 30, 3);
  draw_text_strip(&img, "FALL AT 2.5 S", 1);
  write_png(file, img);
  std::vector<RgbImage> decoded;
  const VideoInfo info = read_video(file, &decoded);
  EXPECT_EQ(info.frames, 1);
  ASSERT_EQ(decoded.size(), 1u);
  EXPECT_EQ(decoded[0], img);
}

TEST(TextStrip, WritesInkInADarkBand) {
  RgbImage img(200, 40);
  std::fill(img.rgb.begin(), img.rgb.end(), 200);
  draw_text_strip(&img, "L9 | 12.5%", 1, 11);
  int ink = 0, dark = 0;
  for (int y = 29; y < 40; ++y) {
    for (int x = 0; x < 200; ++x) {
      const int v = img.pixel(x, y)[0];
      ink += v > 220;
      dark += v == 40;
    }
  }
  EXPECT_GT(ink, 20);
  EXPECT_GT(dark, 1000);
  EXPECT_EQ(img.pixel(5, 5)[0], 200);  // above the band: untouched
}

}  // namespace
}  // namespace unipoint
