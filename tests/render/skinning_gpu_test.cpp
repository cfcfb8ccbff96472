// Every skinning method's shader against its CPU path, vertex by vertex: the vertex shader runs
// with transform feedback (no rasterising), its posed positions and normals are read back and
// compared with the method's CPU function over the same palette and packed weights, on the
// demo rigs and the test models. Issue 14 asks DQS's two paths to agree within 1e-4 of the model
// size; linear blend is held to the same.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <gtest/gtest.h>

#include "app/gl_context.h"
#include "io/load.h"
#include "render/gpu_buffers.h"
#include "render/shader_source.h"
#include "rig/demo_rig.h"
#include "rig/packed_weights.h"
#include "rig/pose.h"
#include "rig/skinning_methods.h"
#include "rig/skinning_palette.h"
#include "rig/weight_compare.h"

namespace {

// The vertex stage of skinned.vert with `method`'s file, linked to capture gl_Position and
// v_normal by transform feedback. Returns 0 and fails the test on an error.
unsigned feedback_program(const rig::SkinningMethodInfo& method) {
  std::string main_source, method_source, error;
  const std::string dir = RIGSCOPE_SHADER_SOURCE_DIR;
  if (!render::read_text_file(dir + "/skinned.vert", &main_source, &error) ||
      !render::read_text_file(dir + "/" + method.shader_file, &method_source, &error)) {
    ADD_FAILURE() << error;
    return 0;
  }
  const char* sources[2] = {main_source.c_str(), method_source.c_str()};
  const GLuint shader = glCreateShader(GL_VERTEX_SHADER);
  glShaderSource(shader, 2, sources, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    ADD_FAILURE() << method.shader_file << ": " << log;
    return 0;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  const char* varyings[2] = {"gl_Position", "v_normal"};
  glTransformFeedbackVaryings(program, 2, varyings, GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(program);
  glDeleteShader(shader);
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof(log), nullptr, log);
    ADD_FAILURE() << log;
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

struct Readback {
  std::vector<glm::vec3> positions, normals;
};

// Runs `program` over one mesh's vertices as points with the palette uploaded as the renderer
// does (render::JointTexture) and reads the posed positions and normals back.
Readback run_shader(unsigned program, const rig::SkinningPalette& palette, const rig::Mesh& mesh,
                    const rig::PackedWeights& packed) {
  const size_t n = mesh.vertex_count();
  GLuint vao = 0, buffers[5] = {};
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(5, buffers);
  auto attribute = [&](int slot, const void* data, size_t bytes, int size, bool integer) {
    glBindBuffer(GL_ARRAY_BUFFER, buffers[slot]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
    glEnableVertexAttribArray(static_cast<GLuint>(slot));
    if (integer)
      glVertexAttribIPointer(static_cast<GLuint>(slot), size, GL_UNSIGNED_INT, 0, nullptr);
    else
      glVertexAttribPointer(static_cast<GLuint>(slot), size, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  attribute(0, mesh.positions.data(), n * sizeof(glm::vec3), 3, false);
  attribute(1, mesh.normals.data(), n * sizeof(glm::vec3), 3, false);
  attribute(2, packed.joints.data(), n * sizeof(glm::uvec4), 4, true);
  attribute(3, packed.weights.data(), n * sizeof(glm::vec4), 4, false);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers[4]);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(n * 7 * sizeof(float)), nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[4]);

  render::JointTexture joints;
  joints.create(palette.joint_count());
  if (palette.dual_quaternions())
    joints.upload(palette.dual_quaternions(), palette.joint_count());
  else
    joints.upload(palette.matrices(), palette.joint_count());
  glUseProgram(program);
  const glm::mat4 identity(1.0f);
  glUniformMatrix4fv(glGetUniformLocation(program, "u_view_projection"), 1, GL_FALSE, &identity[0][0]);
  glUniform1i(glGetUniformLocation(program, "u_skin"), 1);
  joints.bind(0);
  glUniform1i(glGetUniformLocation(program, "u_skinning"), 0);
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  std::vector<float> captured(n * 7);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(captured.size() * sizeof(float)),
                     captured.data());
  glDeleteBuffers(5, buffers);
  glDeleteVertexArrays(1, &vao);
  Readback out;
  for (size_t v = 0; v < n; ++v) {
    const float* f = &captured[v * 7];
    out.positions.emplace_back(f[0], f[1], f[2]);
    out.normals.emplace_back(f[4], f[5], f[6]);
  }
  return out;
}

// For every method and mesh of `rig` at three times of its first clip (the rest pose without
// one): the largest distance between the GPU's and the CPU's posed positions over the model's
// height, which must be within 1e-4, and normals that point the same way.
void expect_gpu_matches_cpu(const rig::Rig& rig, const std::string& label) {
  const double height = rig::model_height(rig);
  const rig::Clip* clip = rig.clips.empty() ? nullptr : &rig.clips[0];
  rig::Pose pose;
  pose.reset(rig.skeleton, clip);
  for (const rig::SkinningMethodInfo& method : rig::skinning_methods()) {
    const unsigned program = feedback_program(method);
    ASSERT_NE(program, 0u) << method.name;
    for (float share : {0.2f, 0.5f, 0.85f}) {
      if (clip)
        pose.evaluate(rig.skeleton, *clip, share * clip->duration_s, false);
      else
        pose.evaluate_rest(rig.skeleton);
      rig::SkinningPalette palette;
      palette.build(method.id, pose.skinning().data(), rig.skeleton.joint_count());
      double worst = 0.0, worst_normal = 0.0;
      for (const rig::Mesh& mesh : rig.meshes) {
        if (mesh.vertex_count() == 0) continue;
        rig::PackedWeights packed;
        rig::pack_weights(mesh.authored, &packed);
        std::vector<glm::vec3> cpu(mesh.vertex_count()), cpu_normals(mesh.vertex_count());
        method.skin(palette, packed, mesh.positions.data(), mesh.normals.data(), mesh.vertex_count(), cpu.data(),
                    cpu_normals.data());
        const Readback gpu = run_shader(program, palette, mesh, packed);
        for (size_t v = 0; v < mesh.vertex_count(); ++v) {
          worst = std::max(worst, static_cast<double>(glm::length(gpu.positions[v] - cpu[v])));
          const float len = glm::length(gpu.normals[v]);
          if (len > 1e-12f && glm::length(cpu_normals[v]) > 0.5f)
            worst_normal =
                std::max(worst_normal, static_cast<double>(glm::length(gpu.normals[v] / len - cpu_normals[v])));
        }
      }
      EXPECT_LE(worst / height, 1e-4) << label << " " << method.name << " at " << share << " of the clip";
      EXPECT_LE(worst_normal, 1e-3) << label << " " << method.name << " at " << share << " of the clip";
    }
    glDeleteProgram(program);
  }
}

class SkinningGpu : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(context_.create(64, 64, "skinning_gpu_test", false, &error)) << error;
  }
  app::GlContext context_;
};

TEST_F(SkinningGpu, EveryMethodsShaderPosesTheDemoRigsAsItsCpuPathDoes) {
  for (const std::string& name : rig::demo_rig_names()) {
    rig::Rig r;
    ASSERT_TRUE(rig::make_demo_rig(name, &r)) << name;
    expect_gpu_matches_cpu(r, "demo:" + name);
  }
}

TEST_F(SkinningGpu, EveryMethodsShaderPosesTheTestModelsAsItsCpuPathDoes) {
  const std::string a = RIGSCOPE_ASSIMP_MODELS, s = RIGSCOPE_SHARED_MODELS;
  int tried = 0;
  for (const std::string& path :
       {a + "/X/Testwuson.X", a + "/X/BCN_Epileptic.X", a + "/X/anim_test.x", a + "/FBX/animation_with_skeleton.fbx",
        a + "/FBX/huesitos.fbx", a + "/glTF2/simple_skin/simple_skin.gltf", a + "/MD5/SimpleCube.md5mesh",
        a + "/SMD/WusonSMD.smd", s + "/cesium_man.gltf", s + "/rigged_simple.gltf"}) {
    if (!std::ifstream(path)) continue;  // absent: nothing to check (present and broken fails below)
    const io::LoadResult loaded = io::load_rig(path);
    ASSERT_TRUE(loaded.ok()) << path << ": " << loaded.error;
    expect_gpu_matches_cpu(*loaded.rig, path);
    ++tried;
  }
  if (tried == 0) GTEST_SKIP() << "no test model on this machine";
}

}  // namespace
