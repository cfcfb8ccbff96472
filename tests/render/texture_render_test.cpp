// Textures in the shaded view: CesiumMan (its base-colour JPEG embedded as a data URI) drawn by
// `rigscope render` and by the editor, against a copy of the same file without its texture.
// The shaded view takes the texture's hues; every other view is the same with or without it.
// Run under xvfb-run (rigscope_render_test in tests/CMakeLists.txt).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "render/test_image.h"
#include "render/view_modes.h"

namespace {

using test_image::decode;
using test_image::Image;
using test_image::load_png;

// Runs `command` (stdout and stderr discarded); returns its exit code, -1 when killed.
int run(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string temp(const std::string& name) {
  return testing::TempDir() + "/rigscope_textures_" + std::to_string(getpid()) + "_" + name;
}

// RFC 4648 base64, as a glTF data URI holds it; stops at the first '=' or foreign character.
std::string base64_decode(const std::string& text) {
  std::string out;
  uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    if (c >= '0' && c <= '9') v = c - '0' + 52;
    if (c == '+') v = 62;
    if (c == '/') v = 63;
    if (v < 0) break;
    bits = (bits << 6) | static_cast<uint32_t>(v);
    if ((count += 6) >= 8) {
      count -= 8;
      out.push_back(static_cast<char>((bits >> count) & 0xff));
    }
  }
  return out;
}

class CesiumTexture : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(model_)) GTEST_SKIP() << model_ << " is not installed";
    std::ifstream in(model_);
    nlohmann::json gltf = nlohmann::json::parse(in);
    // The texture as the file holds it: the first image's data URI.
    const std::string uri = gltf["images"][0]["uri"].get<std::string>();
    const size_t comma = uri.find(',');
    ASSERT_NE(comma, std::string::npos);
    const std::string jpeg = base64_decode(uri.substr(comma + 1));
    texture_ = decode(reinterpret_cast<const uint8_t*>(jpeg.data()), jpeg.size());
    ASSERT_GT(texture_.width, 0);
    // The same model without it: no image, texture or sampler, and materials without a
    // base-colour texture (the buffers are data URIs too, so the copy stands alone).
    gltf.erase("images");
    gltf.erase("textures");
    gltf.erase("samplers");
    for (nlohmann::json& m : gltf["materials"]) m["pbrMetallicRoughness"].erase("baseColorTexture");
    std::ofstream(untextured_, std::ios::trunc) << gltf.dump();
  }
  void TearDown() override { std::filesystem::remove(untextured_); }

  Image render(const std::string& model, const std::string& view) {
    const std::string out = temp(view + ".png");
    const std::string cmd = std::string("'") + RIGSCOPE_EXE + "' render '" + model + "' --output '" + out +
                            "' --resolution 240,240 --camera front --no-grid --view " + view;
    EXPECT_EQ(run(cmd), 0) << cmd;
    Image img = load_png(out);
    std::filesystem::remove(out);
    return img;
  }

  const std::string model_ = std::string(RIGSCOPE_SHARED_MODELS) + "/cesium_man.gltf";
  const std::string untextured_ = temp("untextured.gltf");
  Image texture_;
};

// The two hues of CesiumMan's suit: blue and green, clearly apart from grey.
bool bluish(const glm::ivec3& c) {
  return c.b > c.r + 40 && c.b > c.g + 10;
}
bool greenish(const glm::ivec3& c) {
  return c.g > c.r + 30 && c.g > c.b + 10;
}

struct Hues {
  double blue = 0, green = 0;  // shares of the counted pixels
};

// The hue shares of the pixels of `img` inside [x0, x1) x [y0, y1) that are not the 3D view's
// background (render::DrawOptions::background, 41 43 48 in 8 bits): the mesh's pixels.
Hues mesh_hues(const Image& img, int x0, int y0, int x1, int y1) {
  const glm::vec3 background(41, 43, 48);
  int mesh = 0, blue = 0, green = 0;
  for (int y = y0; y < y1 && y < img.height; ++y)
    for (int x = x0; x < x1 && x < img.width; ++x) {
      const glm::ivec3 c = img.at(x, y);
      if (glm::length(glm::vec3(c) - background) < 12.0f) continue;
      ++mesh;
      blue += bluish(c) ? 1 : 0;
      green += greenish(c) ? 1 : 0;
    }
  Hues h;
  if (mesh > 0) {
    h.blue = static_cast<double>(blue) / mesh;
    h.green = static_cast<double>(green) / mesh;
  }
  return h;
}

TEST_F(CesiumTexture, RenderShowsTheTexturesHuesInTheShadedViewOnly) {
  const Hues in_texture = mesh_hues(texture_, 0, 0, texture_.width, texture_.height);
  // The texture really is blue and green in good part (else this test could not tell).
  ASSERT_GT(in_texture.blue, 0.05);
  ASSERT_GT(in_texture.green, 0.05);

  const Image textured = render(model_, "shaded");
  const Image flat = render(untextured_, "shaded");
  ASSERT_EQ(textured.width, 240);
  ASSERT_EQ(flat.width, 240);
  const Hues with = mesh_hues(textured, 0, 0, 240, 240), without = mesh_hues(flat, 0, 0, 240, 240);
  EXPECT_GT(with.blue, 0.02) << "the shaded view lacks the texture's blue";
  EXPECT_GT(with.green, 0.02) << "the shaded view lacks the texture's green";
  // Without the texture the material is white: shades of grey, no hue at all.
  EXPECT_LT(without.blue, 0.002);
  EXPECT_LT(without.green, 0.002);

  // Every view that is not textured draws the same pixels whether the file has a texture or not.
  for (const render::ViewModeInfo& row : render::view_modes()) {
    if (row.textured) continue;
    const Image a = render(model_, row.name), b = render(untextured_, row.name);
    ASSERT_EQ(a.rgba.size(), b.rgba.size()) << row.name;
    EXPECT_TRUE(a.rgba == b.rgba) << row.name << " changed with the texture";
  }
}

TEST_F(CesiumTexture, TheEditorsShadedViewShowsItToo) {
  Hues hues[2];
  const std::string models[2] = {model_, untextured_};
  for (int i = 0; i < 2; ++i) {
    const std::string shot = temp("editor.png"), report = temp("editor.json");
    const std::string cmd = std::string("'") + RIGSCOPE_EXE + "' '" + models[i] +
                            "' --frames=3 --window-size 1280,720 --no-bones --screenshot '" + shot + "' --report '" +
                            report + "'";
    ASSERT_EQ(run(cmd), 0) << cmd;
    const Image img = load_png(shot);
    std::ifstream in(report);
    const nlohmann::json r = nlohmann::json::parse(in);
    const nlohmann::json& view = r["viewport"];
    const int x = view[0].get<int>(), y = view[1].get<int>();
    hues[i] = mesh_hues(img, x, y, x + view[2].get<int>(), y + view[3].get<int>());
    std::filesystem::remove(shot);
    std::filesystem::remove(report);
  }
  // The grid's axis lines are coloured in both; only the texture adds hue to the mesh.
  EXPECT_GT(hues[0].blue, hues[1].blue + 0.01);
  EXPECT_GT(hues[0].green, hues[1].green + 0.01);
}

}  // namespace
