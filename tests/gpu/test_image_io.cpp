// Frame outputs (app/image_io): EXR channels, types and metadata read back through OpenEXR itself,
// PNG exposure and sRGB encoding decoded with stb_image, labels, and the write-then-rename rule.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <ImfArray.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfInputFile.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <half.h>


#include <gtest/gtest.h>

#include "app/image_io.h"
#include "core/error.h"
#include "core/exposure.h"
#include "core/tone_map.h"
#include "tests/support/png_decode.h"

namespace vitrail::app {
namespace {

namespace fs = std::filesystem;

class ImageIo : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vitrail_test_image_io_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

// 5 × 3 pixels, every value distinct so a swapped row, column or channel shows.
FrameImage sample_image() {
  FrameImage image;
  image.width = 5;
  image.height = 3;
  for (int i = 0; i < 15; ++i) {
    const float v = static_cast<float>(i);
    image.rgb.insert(image.rgb.end(), {0.5f + v, 100.0f * v, 0.001f * v});
    image.luminance.push_back(0.2126f * (0.5f + v) + 0.7152f * 100.0f * v + 0.0722f * 0.001f * v);
    image.sunlit.push_back(v / 14.0f);
    image.pane.push_back(i % 4 == 0 ? -1 : 100000 + i);
  }
  image.rgb[3 * 7] = 1.0e6f;  // above HALF's 65504
  image.metadata = {{"vitrail:utc", "2024-06-21T10:00:00Z"},
                    {"vitrail:zone", "Europe/Paris"},
                    {"vitrail:local_time", "2024-06-21T12:00:00+02:00"},
                    {"vitrail:latitude", "48.85299"},
                    {"vitrail:sun", "azimuth=180.000 elevation=64.500"},
                    {"vitrail:version", "0.1.0"}};
  return image;
}

Imf::PixelType channel_type(const Imf::Header& header, const char* name) {
  const Imf::Channel* channel = header.channels().findChannel(name);
  EXPECT_NE(channel, nullptr) << name;
  return channel ? channel->type : Imf::NUM_PIXELTYPES;
}

TEST_F(ImageIo, ExrFloatRoundTripIsExactWithChannelsTypesAndMetadata) {
  const FrameImage image = sample_image();
  const fs::path path = dir_ / "frame.exr";
  write_exr(path, image, false);
  EXPECT_EQ(listing(), std::vector<std::string>{"frame.exr"});  // no temporary left beside it

  {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    EXPECT_EQ(header.compression(), Imf::ZIP_COMPRESSION);
    EXPECT_EQ(channel_type(header, "R"), Imf::FLOAT);
    EXPECT_EQ(channel_type(header, "G"), Imf::FLOAT);
    EXPECT_EQ(channel_type(header, "B"), Imf::FLOAT);
    EXPECT_EQ(channel_type(header, "luminance.Y"), Imf::FLOAT);
    EXPECT_EQ(channel_type(header, "pane"), Imf::UINT);
    EXPECT_EQ(channel_type(header, "sunlit"), Imf::FLOAT);
    EXPECT_EQ(header.channels().findChannel("Y"), nullptr);
    ASSERT_TRUE(Imf::hasWhiteLuminance(header));
    EXPECT_EQ(Imf::whiteLuminance(header), 1.0f);
    ASSERT_TRUE(Imf::hasChromaticities(header));
    EXPECT_EQ(Imf::chromaticities(header).white, Imf::Chromaticities().white);  // D65
    const auto* zone = header.findTypedAttribute<Imf::StringAttribute>("vitrail:zone");
    ASSERT_NE(zone, nullptr);
    EXPECT_EQ(zone->value(), "Europe/Paris");
    // The stored pane values are id + 1, 0 for no pane.
    std::vector<std::uint32_t> raw(15);
    Imf::FrameBuffer frame;
    frame.insert("pane", Imf::Slice(Imf::UINT, reinterpret_cast<char*>(raw.data()), 4, 20));
    file.setFrameBuffer(frame);
    file.readPixels(0, 2);
    EXPECT_EQ(raw[0], 0u);
    EXPECT_EQ(raw[1], 100002u);
  }

  const FrameImage back = read_exr(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgb, image.rgb);
  EXPECT_EQ(back.luminance, image.luminance);
  EXPECT_EQ(back.sunlit, image.sunlit);
  EXPECT_EQ(back.pane, image.pane);
  for (const auto& [key, value] : image.metadata) {
    ASSERT_TRUE(back.metadata.count(key)) << key;
    EXPECT_EQ(back.metadata.at(key), value) << key;
  }
  EXPECT_TRUE(back.metadata.count("vitrail:units"));
  EXPECT_FALSE(back.metadata.count("vitrail:half_clamped"));
}

TEST_F(ImageIo, ExrHalfRoundsColourClampsPastHalfMaxAndKeepsIdsExact) {
  const FrameImage image = sample_image();
  const fs::path path = dir_ / "half.exr";
  write_exr(path, image, true);
  {
    Imf::InputFile file(path.c_str());
    EXPECT_EQ(channel_type(file.header(), "R"), Imf::HALF);
    EXPECT_EQ(channel_type(file.header(), "luminance.Y"), Imf::HALF);
    EXPECT_EQ(channel_type(file.header(), "pane"), Imf::UINT);
    EXPECT_EQ(channel_type(file.header(), "sunlit"), Imf::FLOAT);
  }
  const FrameImage back = read_exr(path);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    const float expected = i == 3 * 7 ? 65504.0f : static_cast<float>(Imath::half(image.rgb[i]));
    EXPECT_EQ(back.rgb[i], expected) << i;
  }
  EXPECT_EQ(back.luminance[4], static_cast<float>(Imath::half(image.luminance[4])));
  EXPECT_EQ(back.pane, image.pane);
  EXPECT_EQ(back.sunlit, image.sunlit);
  EXPECT_EQ(back.metadata.at("vitrail:half_clamped"), "1");
}

// Regression: with a bare "Y" channel OpenEXR's RGBA interface returned grey luminance for a red pane.
TEST_F(ImageIo, ExrReadsAsColourThroughTheRgbaInterface) {
  FrameImage image;
  image.width = 2;
  image.height = 1;
  image.rgb = {1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f};
  image.luminance = {0.2126f, 0.0722f};
  image.sunlit = {1.0f, 0.0f};
  image.pane = {3, -1};
  const fs::path path = dir_ / "red_blue.exr";
  write_exr(path, image, false);
  Imf::RgbaInputFile file(path.c_str());
  Imf::Array2D<Imf::Rgba> pixels(1, 2);
  file.setFrameBuffer(&pixels[0][0], 1, 2);
  file.readPixels(0, 0);
  EXPECT_EQ(static_cast<float>(pixels[0][0].r), 1.0f);
  EXPECT_EQ(static_cast<float>(pixels[0][0].g), 0.0f);
  EXPECT_EQ(static_cast<float>(pixels[0][1].b), 1.0f);
  EXPECT_EQ(static_cast<float>(pixels[0][1].r), 0.0f);
}

TEST_F(ImageIo, ExrFailuresLeaveNoFileBehind) {
  const FrameImage image = sample_image();
  EXPECT_THROW(write_exr(dir_ / "missing" / "frame.exr", image, false), InputError);
  // The final name is a directory: the temporary is written, the rename fails and the temporary goes.
  fs::create_directory(dir_ / "taken.exr");
  const std::string message = [&] {
    try {
      write_exr(dir_ / "taken.exr", image, false);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no InputError)");
  }();
  EXPECT_NE(message.find("cannot write"), std::string::npos) << message;
  EXPECT_EQ(listing(), std::vector<std::string>{"taken.exr"});
  FrameImage short_rgb = image;
  short_rgb.rgb.pop_back();
  EXPECT_THROW(write_exr(dir_ / "a.exr", short_rgb, false), std::invalid_argument);
  FrameImage clash = image;
  clash.metadata["whiteLuminance"] = "2";
  EXPECT_THROW(write_exr(dir_ / "b.exr", clash, false), std::invalid_argument);
  EXPECT_THROW(read_exr(dir_ / "none.exr"), InputError);
  EXPECT_EQ(listing(), std::vector<std::string>{"taken.exr"});
}

// The PNG's pixels are core/tone_map.h's display_rgb8 at the EV100's saturation luminance (its curve is
// tested in tests/core/test_tone_map.cpp): EV100 0 puts L_max at 1.2 cd/m², and each +1 EV100 halves the
// brightness of the same luminance.
TEST(PngExposure, Ev100SetsTheSaturationLuminanceOfTheDisplayTransform) {
  const double l0 = saturation_luminance(0.0);
  EXPECT_DOUBLE_EQ(l0, 1.2);
  const auto grey = [](double y, double ev100) { return display_rgb8({y, y, y}, saturation_luminance(ev100))[0]; };
  EXPECT_EQ(grey(1.2, 0.0), 188);    // x = 1: (1 + 1/256)/2 → sRGB 188
  EXPECT_EQ(grey(2.4, 1.0), 188);    // +1 EV100 takes twice the luminance to the same pixel
  EXPECT_EQ(grey(0.3, -2.0), 188);
  EXPECT_EQ(grey(1.2 * 16, 0.0), 255);  // the curve's white, 4 stops above L_max
  EXPECT_EQ(grey(1e9, 0.0), 255);
  EXPECT_EQ(grey(0.0, 5.0), 0);
  EXPECT_EQ(grey(-1.0, 0.0), 0);
  EXPECT_EQ(grey(std::numeric_limits<double>::quiet_NaN(), 0.0), 0);
  EXPECT_EQ(grey(0.0012, 0.0), 3);  // x = 1e-3, the linear segment: 12.92 · 0.999e-3 · 255 = 3.29
}

TEST(ImageKey, IsTheLogAverageOfThePanePixelsWithLight) {
  FrameImage image;
  image.width = 4;
  image.height = 1;
  image.rgb.assign(12, 0.0f);
  image.luminance = {20.0f, 2000.0f, 1e6f, 0.0f};  // the third is the enclosure, the fourth unlit glass
  image.pane = {0, 1, -1, 2};
  ASSERT_TRUE(image_key(image).has_value());
  EXPECT_NEAR(*image_key(image), 200.0, 1e-9);
  image.luminance = {0.0f, 0.0f, 5.0f, 0.0f};
  EXPECT_FALSE(image_key(image).has_value());
  image.pane.pop_back();
  EXPECT_THROW(image_key(image), std::invalid_argument);
}

using Decoded = vitrail::testing::DecodedPng;

Decoded decode_png(const fs::path& path) {
  Decoded out = vitrail::testing::decode_png(path);
  EXPECT_FALSE(out.rgb.empty()) << path;
  return out;
}

TEST_F(ImageIo, PngAppliesTheDisplayTransformPerPixelTopRowFirst) {
  FrameImage image;
  image.width = 3;
  image.height = 2;
  image.rgb = {2.4f, 2.4f, 2.4f, 1.0f, 2.0f, 0.0005f, 0.0f, 0.0f, 0.0f,      // top row
               0.6f, 0.6f, 0.6f, -1.0f, 0.0f, 0.0f, 38.4f, 38.4f, 38.4f};  // bottom row
  const fs::path path = dir_ / "frame.png";
  write_png(path, image, 1.0, "");  // L_max = 2.4 cd/m²
  EXPECT_EQ(listing(), std::vector<std::string>{"frame.png"});
  const Decoded png = decode_png(path);
  ASSERT_EQ(png.width, 3);
  ASSERT_EQ(png.height, 2);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) {
    EXPECT_EQ(png.rgb[i], display_rgb8({image.rgb[i / 3 * 3], image.rgb[i / 3 * 3 + 1], image.rgb[i / 3 * 3 + 2]},
                                      saturation_luminance(1.0))[i % 3])
        << i;
  }
  EXPECT_EQ(png.rgb[0], 188);   // L_max: x = 1
  EXPECT_LT(png.rgb[5], png.rgb[3]);  // the colour's ratios stay: blue far below red and green
  EXPECT_EQ(png.rgb[6], 0);
  EXPECT_EQ(png.rgb[9], 124);   // bottom row next: x = 0.25 → 0.2002 → sRGB 0.4848 → 124
  EXPECT_EQ(png.rgb[12], 0);    // no light (negative luminance): black, not red
  EXPECT_EQ(png.rgb[15], 255);  // x = 16, the curve's white
}

TEST_F(ImageIo, PngLabelIsWhiteTextOnADarkBoxBottomLeft) {
  FrameImage image;
  image.width = 400;
  image.height = 120;
  image.rgb.assign(static_cast<std::size_t>(3 * image.width * image.height), 0.2f);
  write_png(dir_ / "plain.png", image, 0.0, "");
  write_png(dir_ / "label.png", image, 0.0, "2024-06-21 12:00 Europe/Paris  az 180.0° el 64.5°");
  const Decoded plain = decode_png(dir_ / "plain.png");
  const Decoded label = decode_png(dir_ / "label.png");
  ASSERT_EQ(plain.rgb.size(), label.rgb.size());
  const unsigned char grey = display_rgb8({0.2f, 0.2f, 0.2f}, saturation_luminance(0.0))[0];
  int white = 0, dark = 0, changed_top_half = 0, changed_right = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::size_t i = 3 * static_cast<std::size_t>(y * image.width + x);
      EXPECT_EQ(plain.rgb[i], grey);
      if (label.rgb[i] == plain.rgb[i]) continue;
      white += label.rgb[i] == 255;
      dark += label.rgb[i] == grey / 4;
      changed_top_half += y < image.height / 2;
      changed_right += x >= 320;
    }
  }
  EXPECT_GT(white, 100);
  EXPECT_GT(dark, 1000);
  EXPECT_EQ(changed_top_half, 0);
  EXPECT_EQ(changed_right, 0);  // the box: margin 4 + pad 2 + 299 px of text (stb_easy_font_width) + pad 2
  EXPECT_EQ(listing(), (std::vector<std::string>{"label.png", "plain.png"}));
}

TEST_F(ImageIo, PngFailuresAreInputErrorsAndLeaveNothing) {
  FrameImage image;
  image.width = 2;
  image.height = 2;
  image.rgb.assign(12, 0.5f);
  EXPECT_THROW(write_png(dir_ / "missing" / "a.png", image, 0.0, ""), InputError);
  fs::create_directory(dir_ / "taken.png");
  EXPECT_THROW(write_png(dir_ / "taken.png", image, 0.0, "x"), InputError);
  EXPECT_THROW(write_png(dir_ / "b.png", image, std::numeric_limits<double>::infinity(), ""), InputError);
  image.rgb.pop_back();
  EXPECT_THROW(write_png(dir_ / "c.png", image, 0.0, ""), std::invalid_argument);
  EXPECT_EQ(listing(), std::vector<std::string>{"taken.png"});
}

}  // namespace
}  // namespace vitrail::app
