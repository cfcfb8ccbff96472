#include "io/test_models.h"

#include <filesystem>

namespace test_models {

std::vector<Model> skinned_models() {
  const std::string a = RIGSCOPE_ASSIMP_MODELS;
  const std::string s = RIGSCOPE_SHARED_MODELS;
  return {
      {"X_Testwuson", a + "/X/Testwuson.X"},
      {"X_BCN_Epileptic", a + "/X/BCN_Epileptic.X"},
      {"X_anim_test", a + "/X/anim_test.x"},
      {"FBX_animation_with_skeleton", a + "/FBX/animation_with_skeleton.fbx"},
      {"FBX_huesitos", a + "/FBX/huesitos.fbx"},
      {"glTF2_simple_skin", a + "/glTF2/simple_skin/simple_skin.gltf"},
      {"MD5_SimpleCube", a + "/MD5/SimpleCube.md5mesh"},
      {"SMD_WusonSMD", a + "/SMD/WusonSMD.smd"},
      {"shared_cesium_man", s + "/cesium_man.gltf"},
      {"shared_rigged_simple", s + "/rigged_simple.gltf"},
  };
}

std::vector<Model> named_models() {
  std::vector<Model> all = skinned_models();
  all.push_back({"shared_interpolation_test", std::string(RIGSCOPE_SHARED_MODELS) + "/interpolation_test.gltf"});
  return all;
}

bool available(const Model& model) {
  return available(model.path);
}

bool available(const std::string& path) {
  return std::filesystem::is_regular_file(path);
}

std::string label_of(const Model& model) {
  return model.label;
}

}  // namespace test_models
