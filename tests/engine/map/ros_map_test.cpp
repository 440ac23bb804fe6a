#include "engine/map/ros_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/map/gray_image.h"
#include "engine/map/map_io.h"
#include "tests/engine/map/map_builders.h"
#include "tests/engine/map/temp_dir.h"
#include "rlpr_paths.h"

namespace engine {
namespace {

using test::readBytes;
using test::TempDir;
using test::writeBytes;

Map office() {
  std::string error;
  std::optional<Map> m = loadMap(RLPR_SOURCE_DIR "/maps/office.json", error);
  EXPECT_TRUE(m) << error;
  return m ? *m : Map{};
}

double distanceToWalls(const std::vector<Wall>& walls, const Vec2& p) {
  double best = 1e300;
  for (const Wall& w : walls) best = std::min(best, distancePointSegment(p, w.a, w.b));
  return best;
}

// Largest distance from points sampled every `step` m along `from` to the walls of `to`.
double worstDeviation(const std::vector<Wall>& from, const std::vector<Wall>& to, double step) {
  double worst = 0.0;
  for (const Wall& w : from) {
    const double len = (w.b - w.a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k <= n; ++k)
      worst = std::max(worst, distanceToWalls(to, w.a + (w.b - w.a) * (k / double(n))));
  }
  return worst;
}

// Export -> import reproduces the walls within one cell, both ways, with few segments.
void expectReproduces(const Map& original, const std::string& yaml, double cell) {
  std::string error;
  const std::optional<Map> back = importRosMap(yaml, error);
  ASSERT_TRUE(back) << error;
  EXPECT_TRUE(back->goals.empty());
  EXPECT_FALSE(back->walls.empty());
  for (const Wall& w : back->walls) EXPECT_EQ(w.color, 0);
  EXPECT_LE(worstDeviation(original.walls, back->walls, 0.02), cell);
  EXPECT_LE(worstDeviation(back->walls, original.walls, 0.02), cell);
  EXPECT_LE(back->walls.size(), 3 * original.walls.size());
}

TEST(RosMap, ExportWritesYamlAndPgm) {
  TempDir dir;
  std::string error;
  ASSERT_TRUE(exportRosMap(office(), dir.file("office.yaml"), 0.05, error)) << error;
  EXPECT_EQ(dir.listing(), "office.pgm office.yaml");
  EXPECT_EQ(readBytes(dir.file("office.yaml")),
            "image: office.pgm\nmode: trinary\nresolution: 0.05\norigin: [-0.3, -0.3, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const std::string pgm = readBytes(dir.file("office.pgm"));
  // 20 m + 2 x 0.3 m margin = 20.6 m = 412 pixels; 12.6 m = 252 pixels.
  EXPECT_EQ(pgm.rfind("P5\n412 252\n255\n", 0), 0u);
  EXPECT_EQ(pgm.size(), std::string("P5\n412 252\n255\n").size() + 412u * 252u);
  // The lower-left pixel is outside (unknown); the centre of a room is free.
  const size_t header = pgm.size() - 412u * 252u;
  EXPECT_EQ(static_cast<uint8_t>(pgm[header + 251 * 412]), 205);
  const int col = static_cast<int>((2.0 + 0.3) / 0.05),
            row = 251 - static_cast<int>((2.5 + 0.3) / 0.05);
  EXPECT_EQ(static_cast<uint8_t>(pgm[header + col + row * 412]), 254);
  expectReproduces(office(), dir.file("office.yaml"), 0.05);
}

TEST(RosMap, EveryShippedMapSurvivesExportImport) {
  TempDir dir;
  for (const char* name :
       {"office", "office-modified", "office-goal-s1", "office-unseen", "real-office", "grid6x6"}) {
    SCOPED_TRACE(name);
    std::string error;
    const std::optional<Map> m =
        loadMap(std::string(RLPR_SOURCE_DIR "/maps/") + name + ".json", error);
    ASSERT_TRUE(m) << error;
    ASSERT_TRUE(exportRosMap(*m, dir.file("m.yaml"), 0.05, error)) << error;
    expectReproduces(*m, dir.file("m.yaml"), 0.05);
  }
}

TEST(RosMap, PngExportImportsTheSame) {
  TempDir dir;
  std::string error;
  RosExportOptions o;
  o.resolution = 0.1;
  o.imageName = "floor.png";
  ASSERT_TRUE(exportRosMap(office(), dir.file("o.yaml"), o, error)) << error;
  EXPECT_EQ(dir.listing(), "floor.png o.yaml");
  EXPECT_EQ(readBytes(dir.file("floor.png")).substr(1, 3), "PNG");
  expectReproduces(office(), dir.file("o.yaml"), 0.1);
}

TEST(RosMap, OriginAndResolutionPlaceTheWalls) {
  Map m;
  m.walls.push_back({Vec2(10, 20), Vec2(13, 20), 0});
  TempDir dir;
  std::string error;
  ASSERT_TRUE(exportRosMap(m, dir.file("w.yaml"), 0.1, error)) << error;
  std::optional<Map> back = importRosMap(dir.file("w.yaml"), error);
  ASSERT_TRUE(back) << error;
  ASSERT_EQ(back->walls.size(), 1u);
  EXPECT_EQ(back->name, "w");
  EXPECT_LE(worstDeviation(m.walls, back->walls, 0.01), 0.15);
}

// A 5 x 1 image with grey levels 0, 100, 128, 200, 254.
std::string levelsPgm() {
  std::string s = "P5\n# levels\n5 1\n255\n";
  for (int v : {0, 100, 128, 200, 254}) s += static_cast<char>(v);
  return s;
}

std::vector<Occupancy> classify(const TempDir& dir, const std::string& yamlBody,
                                const std::string& image, const std::string& name) {
  writeBytes(dir.file(name), image);
  writeBytes(dir.file("t.yaml"),
             "image: " + name + "\nresolution: 0.1\norigin: [0, 0, 0]\n" + yamlBody);
  std::string error;
  std::optional<OccupancyGrid> g = loadRosMap(dir.file("t.yaml"), error);
  EXPECT_TRUE(g) << error;
  return g ? g->cells : std::vector<Occupancy>{};
}

constexpr Occupancy F = Occupancy::kFree, O = Occupancy::kOccupied, U = Occupancy::kUnknown;

TEST(RosMap, ThresholdsAndNegate) {
  TempDir dir;
  // p = (255 - v) / 255 = 1, 0.608, 0.498, 0.216, 0.004.
  EXPECT_EQ(classify(dir, "", levelsPgm(), "l.pgm"), (std::vector<Occupancy>{O, U, U, U, F}));
  EXPECT_EQ(classify(dir, "occupied_thresh: 0.5\nfree_thresh: 0.3\n", levelsPgm(), "l.pgm"),
            (std::vector<Occupancy>{O, O, U, F, F}));
  // negate: p = v / 255 = 0, 0.392, 0.502, 0.784, 0.996.
  EXPECT_EQ(classify(dir, "negate: 1\n", levelsPgm(), "l.pgm"),
            (std::vector<Occupancy>{F, U, U, O, O}));
}

TEST(RosMap, AsciiAndSixteenBitPgm) {
  TempDir dir;
  EXPECT_EQ(classify(dir, "", "P2\n5 1\n# comment\n1000\n0 400 500 800 1000\n", "a.pgm"),
            (std::vector<Occupancy>{O, U, U, U, F}));
  std::string wide = "P5 5 1 65535\n";
  for (int v : {0, 26000, 33000, 52000, 65535}) {
    wide += static_cast<char>(v >> 8);
    wide += static_cast<char>(v & 0xff);
  }
  EXPECT_EQ(classify(dir, "", wide, "w.pgm"), (std::vector<Occupancy>{O, U, U, U, F}));
}

TEST(RosMap, PngGreyAndTransparency) {
  TempDir dir;
  GrayImage im;
  im.width = 5;
  im.height = 1;
  im.pixels = {0, 100, 128, 200, 254};
  std::string error;
  std::optional<std::string> png = encodePng(im, error);
  ASSERT_TRUE(png) << error;
  EXPECT_EQ(classify(dir, "", *png, "l.png"), (std::vector<Occupancy>{O, U, U, U, F}));
  // Round trip through the decoder.
  std::optional<GrayImage> back = decodeImage(*png, "l.png", error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->pixels, im.pixels);
  EXPECT_TRUE(back->alpha.empty());
}

TEST(RosMap, ImageErrors) {
  TempDir dir;
  std::string error;
  EXPECT_FALSE(decodeImage("GIF89a", "x.gif", error));
  EXPECT_EQ(error, "x.gif: not a PGM (P5, P2) or PNG image");
  EXPECT_FALSE(decodeImage("P5\n5 1\n255\nabc", "t.pgm", error));
  EXPECT_EQ(error, "t.pgm: truncated PGM pixel data (3 of 5 bytes)");
  EXPECT_FALSE(decodeImage("P5\n5\n", "h.pgm", error));
  EXPECT_EQ(error, "h.pgm: bad PGM header (expected width, height and maxval)");
  EXPECT_FALSE(decodeImage("P2 2 1 10 3 11", "v.pgm", error));
  EXPECT_EQ(error, "v.pgm: PGM sample 11 exceeds maxval 10");
  EXPECT_FALSE(decodeImage("P5 0 1 255\n", "z.pgm", error));
  EXPECT_EQ(error, "z.pgm: unsupported PGM size 0 x 1");
  EXPECT_FALSE(decodeImage(std::string("\x89PNG\r\n\x1a\n", 8) + "junk", "b.png", error));
  EXPECT_EQ(error.rfind("b.png: bad PNG: ", 0), 0u) << error;
  writeBytes(dir.file("m.yaml"), "image: missing.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  EXPECT_FALSE(loadRosMap(dir.file("m.yaml"), error));
  EXPECT_EQ(error, dir.file("missing.pgm") + ": cannot open: No such file or directory");
}

// PNG chunk CRC (CRC-32, ISO 3309) of `data`.
uint32_t pngCrc(const std::string& data) {
  uint32_t c = 0xffffffffu;
  for (unsigned char b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

// Found by fuzz/fuzz_image: a few header bytes claiming a 16384 x 16384 image made the decoder
// allocate (and clear) 256 MiB before noticing the data was missing.
TEST(RosMap, HugeImageHeadersAreRefusedBeforeAllocating) {
  std::string error;
  EXPECT_FALSE(decodeImage("P2\n16384 16384\n255\n0 1", "a.pgm", error));
  EXPECT_EQ(error, "a.pgm: truncated PGM pixel data (4 bytes for 268435456 samples)");
  EXPECT_FALSE(decodeImage("P285572226\n3\n1", "c.pgm", error));  // the fuzzer's input
  EXPECT_EQ(error, "c.pgm: truncated PGM pixel data (0 bytes for 256716678 samples)");
  GrayImage one;
  one.width = one.height = 1;
  one.pixels = {128};
  std::optional<std::string> png = encodePng(one, error);
  ASSERT_TRUE(png) << error;
  // IHDR: length at 8, type at 12, width and height (big-endian) at 16 and 20, CRC at 29.
  std::string& b = *png;
  for (int i = 0; i < 4; ++i) b[16 + i] = b[20 + i] = "\x00\x00\x40\x00"[i];
  const uint32_t crc = pngCrc(b.substr(12, 17));
  for (int i = 0; i < 4; ++i) b[29 + i] = static_cast<char>((crc >> (24 - 8 * i)) & 0xff);
  EXPECT_FALSE(decodeImage(b, "b.png", error));
  EXPECT_EQ(error.rfind("b.png: PNG of 16384 x 16384 pixels cannot be stored in ", 0), 0u) << error;
}

std::string yamlError(const std::string& text) {
  TempDir dir;
  writeBytes(dir.file("i.pgm"), levelsPgm());
  writeBytes(dir.file("m.yaml"), text);
  std::string error;
  EXPECT_FALSE(loadRosMap(dir.file("m.yaml"), error)) << text;
  const std::string prefix = dir.file("m.yaml");
  EXPECT_EQ(error.rfind(prefix, 0), 0u) << error;
  return error.substr(prefix.size());
}

TEST(RosMap, YamlErrorsNameTheLine) {
  const std::string ok = "image: i.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  EXPECT_EQ(yamlError("image: i.pgm\nresolution: fine\norigin: [0, 0, 0]\n"),
            ":2: resolution: expected a positive number, got 'fine'");
  EXPECT_EQ(yamlError("image: i.pgm\nresolution: -0.1\n"),
            ":2: resolution: expected a positive number, got '-0.1'");
  EXPECT_EQ(yamlError("# map\nimage: i.pgm\nresolution: 0.1\norigin: [0, 0]\n"),
            ":4: origin: expected [x, y, yaw], got '[0, 0]'");
  EXPECT_EQ(yamlError(ok + "negate: maybe\n"), ":4: negate: expected 0 or 1, got 'maybe'");
  EXPECT_EQ(yamlError(ok + "occupied_thresh: 1.5\n"),
            ":4: occupied_thresh: expected a number in [0, 1], got '1.5'");
  EXPECT_EQ(yamlError(ok + "free_thresh: 0.7\n"),
            ":4: free_thresh: free_thresh must be below occupied_thresh (0.7 >= 0.65)");
  EXPECT_EQ(yamlError(ok + "mode: raw\n"),
            ":4: mode: mode 'raw' is not supported (trinary or scale)");
  EXPECT_EQ(yamlError(ok + "\nresolution: 0.2\n"),
            ":5: duplicate key 'resolution' (first on line 2)");
  EXPECT_EQ(yamlError("image: i.pgm\n  nested: 1\n"),
            ":2: nested YAML is not supported (map_server files are flat)");
  EXPECT_EQ(yamlError("image i.pgm\n"), ":1: expected 'key: value', got 'image i.pgm'");
  EXPECT_EQ(yamlError("image: i.pgm\norigin: [0, 0, 0]\n"), ": missing key 'resolution'");
}

TEST(RosMap, YamlCommentsQuotesAndUnknownKeys) {
  TempDir dir;
  EXPECT_EQ(classify(dir, "# trailing\nmode: scale   # comment\nsaved_by: someone\n---\n",
                     levelsPgm(), "l.pgm"),
            (std::vector<Occupancy>{O, U, U, U, F}));
  writeBytes(dir.file("q.yaml"),
             "image: \"l.pgm\"  # quoted\nresolution: 0.25\norigin: [1.5, -2, 0.0]\n");
  std::string error;
  std::optional<OccupancyGrid> g = loadRosMap(dir.file("q.yaml"), error);
  ASSERT_TRUE(g) << error;
  EXPECT_EQ(g->resolution, 0.25);
  EXPECT_EQ(g->origin, Vec2(1.5, -2));
  // Pixel centres: column 0 of the only row is 0.125 m right of and above the origin.
  EXPECT_EQ(g->toWorld(0, 0), Vec2(1.625, -1.875));
}

TEST(RosMap, YawRotatesTheImage) {
  OccupancyGrid g;
  g.width = 10;
  g.height = 4;
  g.resolution = 0.5;
  g.origin = Vec2(1, 2);
  g.yaw = std::acos(-1.0) / 2;
  const Vec2 p = g.toWorld(1, 3);  // local (0.75, 0.25) -> rotated (-0.25, 0.75)
  EXPECT_NEAR(p.x(), 0.75, 1e-12);
  EXPECT_NEAR(p.y(), 2.75, 1e-12);
}

TEST(RosMap, ExportRefusals) {
  TempDir dir;
  std::string error;
  EXPECT_FALSE(exportRosMap(Map{}, dir.file("e.yaml"), 0.05, error));
  EXPECT_EQ(error, "nothing to export: the map has no walls");
  EXPECT_FALSE(exportRosMap(office(), dir.file("e.yaml"), 0.0, error));
  EXPECT_EQ(error, "resolution must be a finite number > 0, got 0");
  EXPECT_FALSE(exportRosMap(office(), dir.file("e.yaml"), 1e-5, error));
  EXPECT_EQ(error, "the image would exceed 268435456 pixels at 1e-05 m per pixel");
  EXPECT_EQ(dir.listing(), "");
}

TEST(RosMap, RasteriseMarksOutsideUnknown) {
  const OccupancyGrid g = rasteriseMap(test::room(), RosExportOptions{});
  int occupied = 0, free = 0, unknown = 0;
  for (Occupancy o : g.cells) {
    occupied += o == Occupancy::kOccupied;
    free += o == Occupancy::kFree;
    unknown += o == Occupancy::kUnknown;
  }
  // The room's inside (4 x 3 m at 5 cm, minus its walls) is free; the margin ring unknown.
  EXPECT_NEAR(free * 0.05 * 0.05, 12.0, 0.5);
  EXPECT_GT(unknown, 0);
  EXPECT_NEAR(occupied * 0.05, 14.0 * 1.5, 14.0 * 0.6);  // walls 1-2 cells thick
}

}  // namespace
}  // namespace engine
