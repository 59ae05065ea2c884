#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/png.h"
#include "tests/temp_paths.h"

namespace anticipate::render {
namespace {

Snapshot KnownSnapshot() {
  Snapshot s;
  s.camera = {Vector3(0.6, -1.4, 1.1), Vector3(0.5, 0.3, 0.0), 50.0};
  Shape table;
  table.kind = Shape::Kind::kBox;
  table.size = Vector3(2, 2, 0.05);
  table.position = Vector3(0, 0, -0.025);
  table.colour = Vector3(0.55, 0.45, 0.35);
  Shape ball;
  ball.kind = Shape::Kind::kSphere;
  ball.size = Vector3(0.06, 0, 0);
  ball.position = Vector3(0.5, 0.3, 0.06);
  ball.colour = Vector3(0.85, 0.1, 0.1);
  Shape gripper;
  gripper.kind = Shape::Kind::kBox;
  gripper.size = Vector3(0.05, 0.05, 0.1);
  gripper.position = Vector3(0.9, 0.1, 0.05);
  gripper.colour = Vector3(0.95, 0.8, 0.1);
  Shape base;
  base.kind = Shape::Kind::kCylinder;
  base.size = Vector3(0.08, 0.12, 0);
  base.position = Vector3(0, 0, 0.06);
  base.colour = Vector3(0.3, 0.3, 0.35);
  s.shapes = {table, ball, gripper, base};
  s.location = 1;
  s.location_count = 4;
  s.ground_height = -0.06;
  return s;
}

class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { setenv("GALLIUM_DRIVER", "llvmpipe", 1); }
};

TEST_F(RendererTest, FrameShowsTheBallAndTheTableWhereTheyProject) {
  Renderer renderer(320, 240);
  const Snapshot snap = KnownSnapshot();
  const Image image = renderer.Render(snap);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.rgb.size(), 320u * 240u * 3u);
  // Not blank: many pixels differ from the background colour of the top-left-most row.
  int different = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3)
    different += std::abs(image.rgb[i] - image.rgb[3 * 320 * 239]) > 20;
  EXPECT_GT(different, 1000);
  const Eigen::Vector2d ball = ProjectToPixel(snap.camera, 320, 240, snap.shapes[1].position);
  const unsigned char* b = image.Pixel(static_cast<int>(ball.x()), static_cast<int>(ball.y()));
  EXPECT_GT(b[0], 120) << "ball pixel " << int(b[0]) << "," << int(b[1]) << "," << int(b[2]);
  EXPECT_LT(b[1], 60);
  EXPECT_LT(b[2], 60);
  const Eigen::Vector2d table = ProjectToPixel(snap.camera, 320, 240, Vector3(0.2, 0.6, 0.0));
  const unsigned char* t = image.Pixel(static_cast<int>(table.x()), static_cast<int>(table.y()));
  EXPECT_GT(t[0], t[1]) << "table pixel " << int(t[0]) << "," << int(t[1]) << "," << int(t[2]);
  EXPECT_GT(t[1], t[2]);
  EXPECT_GT(t[0], 90);
  // The gripper is yellow: red and green high, blue low.
  const Eigen::Vector2d grip = ProjectToPixel(snap.camera, 320, 240, snap.shapes[2].position);
  const unsigned char* g = image.Pixel(static_cast<int>(grip.x()), static_cast<int>(grip.y()));
  EXPECT_GT(g[0], 120);
  EXPECT_GT(g[1], 100);
  EXPECT_LT(g[2], 60);
}

constexpr std::uint64_t kGolden = 0x88070e9acc0d475aull;  // llvmpipe, Mesa 22.3 (Debian 12)

TEST_F(RendererTest, GoldenImageHashWithLlvmpipe) {
  Renderer renderer(160, 120);
  const Image image = renderer.Render(KnownSnapshot());
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : image.rgb) h = (h ^ c) * 1099511628211ull;
  EXPECT_EQ(h, kGolden) << std::hex << "got 0x" << h;
}

TEST_F(RendererTest, SameSnapshotSamePixels) {
  Renderer a(200, 150), b(200, 150);
  EXPECT_EQ(a.Render(KnownSnapshot()).rgb, b.Render(KnownSnapshot()).rgb);
}

TEST_F(RendererTest, BadSizesAreAClearError) {
  try {
    Renderer renderer(0, 480);
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("frame size 0x480 is out of range"), std::string::npos);
  }
}

TEST(Png, WrittenThenReadGivesThePixelsBack) {
  Image image{37, 23, {}};
  image.rgb.resize(37 * 23 * 3);
  for (std::size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = static_cast<unsigned char>((i * 7919) % 251);
  const std::string path = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_png_roundtrip.png");
  WritePng(path, image);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, image.rgb);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_THROW(WritePng("/nonexistent-dir/x.png", image), std::runtime_error);
  EXPECT_THROW(ReadPng("/nonexistent-dir/x.png"), std::runtime_error);
}

TEST(Png, WorkerThreadWritesEveryFrameAndReportsErrors) {
  Image image{16, 16, std::vector<unsigned char>(16 * 16 * 3, 128)};
  const std::string dir = anticipate::testing::RemovedAtExit(::testing::TempDir() + "/anticipate_png_thread");
  std::filesystem::create_directories(dir);
  {
    PngWriterThread writer(2);
    for (int i = 0; i < 10; ++i) writer.Push(dir + "/" + std::to_string(i) + ".png", image);
    writer.Finish();
  }
  for (int i = 0; i < 10; ++i) EXPECT_EQ(ReadPng(dir + "/" + std::to_string(i) + ".png").rgb, image.rgb);
  PngWriterThread failing;
  failing.Push("/nonexistent-dir/0.png", image);
  EXPECT_THROW(failing.Finish(), std::runtime_error);
}

}  // namespace
}  // namespace anticipate::render
