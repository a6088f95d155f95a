#include "engine/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "engine/core/error.h"
#include "engine/render/gl_api.h"

namespace periskin::render {
namespace {

// One program per mesh kind (smooth or faceted, vertex colours or not), from one source:
// a variant interpolates only what it uses (llvmpipe's triangle setup costs per varying).
const char* kVertexShader = R"(
layout(location = 0) in vec3 a_position;
#ifdef SMOOTH
layout(location = 1) in vec3 a_normal;
uniform mat3 u_R_CG;
out vec3 v_n_C;
#endif
#ifdef COLOURED
layout(location = 2) in vec4 a_rgba;
out vec4 v_rgba;
#endif
uniform mat4 u_X_CG;
uniform mat4 u_P;
out vec3 v_p_C;
void main() {
  vec4 p_C = u_X_CG * vec4(a_position, 1.0);
  v_p_C = p_C.xyz;
#ifdef SMOOTH
  v_n_C = u_R_CG * a_normal;
#endif
#ifdef COLOURED
  v_rgba = a_rgba;
#endif
  gl_Position = u_P * p_C;
}
)";

const char* kFragmentShader = R"(
in vec3 v_p_C;
#ifdef SMOOTH
in vec3 v_n_C;
#endif
#ifdef COLOURED
in vec4 v_rgba;
#endif
uniform vec4 u_rgba;
uniform vec3 u_light_C;
uniform float u_ambient;
uniform float u_diffuse;
uniform int u_lighting;
layout(location = 0) out vec4 o_color;
layout(location = 1) out float o_depth_m;
void main() {
#ifdef COLOURED
  vec4 rgba = v_rgba * u_rgba;
#else
  vec4 rgba = u_rgba;
#endif
  vec3 c = rgba.rgb;
  if (u_lighting != 0) {
#ifdef SMOOTH
    vec3 n = normalize(v_n_C);
#else
    // Faceted: the triangle's own normal, from the screen-space derivatives.
    vec3 n = normalize(cross(dFdx(v_p_C), dFdy(v_p_C)));
#endif
    if (dot(n, v_p_C) > 0.0) n = -n;  // two-sided: the side facing the camera
    c *= u_ambient + u_diffuse * max(dot(n, u_light_C), 0.0);
  }
  o_color = vec4(min(c, vec3(1.0)), rgba.a);
  o_depth_m = v_p_C.z;
}
)";

GLuint compile(GLenum type, const std::string& defines, const char* source) {
  const GLuint s = glCreateShader(type);
  const std::string version = "#version 330 core\n";
  const char* parts[] = {version.c_str(), defines.c_str(), source};
  glShaderSource(s, 3, parts, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof(log) - 1, nullptr, log);
    glDeleteShader(s);
    throw core::Error(std::string("renderer: shader does not compile: ") + log);
  }
  return s;
}

struct GpuMesh {
  std::weak_ptr<const MeshData> source;
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  bool coloured = false;
  bool faceted = false;
  Eigen::Vector3f center_G = Eigen::Vector3f::Zero();  // bounding sphere, for view culling
  float radius = 0;
  Eigen::Vector3f half_extent_G = Eigen::Vector3f::Zero();  // box about center_G, for LOD
};


// Whether a sphere (centre p_C in the optical frame, radius r) can reach the image: against
// the four side planes of the pinhole's view pyramid and the clip planes (conservative).
bool sphere_in_view(const Vec3& p_C, double r, const CameraIntrinsics& K) {
  if (p_C.z() + r <= K.near_clip || p_C.z() - r >= K.far_clip) return false;
  // u >= 0: fx x + cx z >= 0; u <= w: fx x + (cx - w) z <= 0; likewise for v.
  auto outside = [&](double a, double b, double x, double z) {  // a x + b z < -r |(a, b)|
    return a * x + b * z < -r * std::hypot(a, b);
  };
  return !(outside(K.fx, K.cx, p_C.x(), p_C.z()) ||
           outside(-K.fx, K.width - K.cx, p_C.x(), p_C.z()) ||
           outside(K.fy, K.cy, p_C.y(), p_C.z()) ||
           outside(-K.fy, K.height - K.cy, p_C.y(), p_C.z()));
}

struct Program {
  GLuint id = 0;
  GLint u_X_CG = -1, u_R_CG = -1, u_P = -1, u_rgba = -1, u_light_C = -1, u_ambient = -1,
        u_diffuse = -1, u_lighting = -1;
};

// Compiles and links one variant; throws core::Error with the driver's log.
Program make_program(bool smooth, bool coloured) {
  const std::string defines =
      std::string(smooth ? "#define SMOOTH\n" : "") + (coloured ? "#define COLOURED\n" : "");
  const GLuint vs = compile(GL_VERTEX_SHADER, defines, kVertexShader);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, defines, kFragmentShader);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(p, sizeof(log) - 1, nullptr, log);
    glDeleteProgram(p);
    throw core::Error(std::string("renderer: shaders do not link: ") + log);
  }
  Program g;
  g.id = p;
  g.u_X_CG = glGetUniformLocation(p, "u_X_CG");
  g.u_R_CG = glGetUniformLocation(p, "u_R_CG");
  g.u_P = glGetUniformLocation(p, "u_P");
  g.u_rgba = glGetUniformLocation(p, "u_rgba");
  g.u_light_C = glGetUniformLocation(p, "u_light_C");
  g.u_ambient = glGetUniformLocation(p, "u_ambient");
  g.u_diffuse = glGetUniformLocation(p, "u_diffuse");
  g.u_lighting = glGetUniformLocation(p, "u_lighting");
  return g;
}

}  // namespace

struct Renderer::Impl {
  Program programs[2][2];  // [smooth][coloured]
  std::map<const MeshData*, GpuMesh> meshes;

  ~Impl() {
    for (auto& [key, m] : meshes) release(m);
    for (auto& row : programs) {
      for (Program& p : row) {
        if (p.id) glDeleteProgram(p.id);
      }
    }
  }

  static void release(GpuMesh& m) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ebo);
  }

  // The GPU copy of `mesh`, uploading it (or replacing a stale entry at the same address).
  GpuMesh& gpu(const std::shared_ptr<const MeshData>& mesh, std::int64_t& uploads) {
    auto it = meshes.find(mesh.get());
    if (it != meshes.end()) {
      if (it->second.source.lock() == mesh) return it->second;
      release(it->second);
      meshes.erase(it);
    }
    const MeshData& d = *mesh;
    GpuMesh g;
    g.source = mesh;
    g.coloured = !d.rgba.empty() && d.rgba.size() == d.positions.size();
    g.faceted = d.normals.size() != d.positions.size();
    const std::size_t n = d.positions.size();
    if (n > 0) {
      Eigen::Vector3f lo = d.positions[0], hi = d.positions[0];
      for (const Eigen::Vector3f& p : d.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      g.center_G = 0.5f * (lo + hi);
      g.half_extent_G = 0.5f * (hi - lo);
      for (const Eigen::Vector3f& p : d.positions) {
        g.radius = std::max(g.radius, (p - g.center_G).norm());
      }
      g.radius *= 1.0001f;  // float rounding
    }
    // Interleaved: position, normal (smooth meshes only), colour (coloured meshes only).
    const std::size_t normal_at = 3, rgba_at = g.faceted ? 3 : 6;
    const std::size_t stride = rgba_at + (g.coloured ? 4 : 0);
    std::vector<float> interleaved(n * stride);
    for (std::size_t i = 0; i < n; ++i) {
      float* v = &interleaved[i * stride];
      for (int k = 0; k < 3; ++k) v[k] = d.positions[i][k];
      if (!g.faceted) {
        for (int k = 0; k < 3; ++k) v[normal_at + k] = d.normals[i][k];
      }
      if (g.coloured) {
        for (int k = 0; k < 4; ++k) v[rgba_at + k] = d.rgba[i][k];
      }
    }
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                 interleaved.data(), GL_STATIC_DRAW);
    const auto bytes = static_cast<GLsizei>(stride * sizeof(float));
    auto offset = [](std::size_t floats) {
      return reinterpret_cast<const void*>(floats * sizeof(float));
    };
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, bytes, nullptr);
    if (!g.faceted) {
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, bytes, offset(normal_at));
    } else {
      glDisableVertexAttribArray(1);
    }
    if (g.coloured) {
      glEnableVertexAttribArray(2);
      glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, bytes, offset(rgba_at));
    } else {
      glDisableVertexAttribArray(2);
    }
    glGenBuffers(1, &g.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(d.indices.size() * sizeof(std::uint32_t)),
                 d.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    g.count = static_cast<GLsizei>(d.indices.size());
    ++uploads;
    return meshes.emplace(mesh.get(), g).first->second;
  }

  // Frees GPU copies of meshes nobody holds any more.
  void collect() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (it->second.source.expired()) {
        release(it->second);
        it = meshes.erase(it);
      } else {
        ++it;
      }
    }
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {
  const auto* version = glGetString(GL_VERSION);
  if (!version) throw core::Error("renderer: no current OpenGL context (create an EglContext first)");
  for (int smooth = 0; smooth < 2; ++smooth) {
    for (int coloured = 0; coloured < 2; ++coloured) {
      impl_->programs[smooth][coloured] = make_program(smooth, coloured);
    }
  }
}

Renderer::~Renderer() = default;

void Renderer::render(const Scene& scene, const CameraView& view, RenderTarget& target) {
  if (view.intrinsics.width != target.width() || view.intrinsics.height != target.height()) {
    throw core::Error("renderer: camera of " + std::to_string(view.intrinsics.width) + "x" +
                      std::to_string(view.intrinsics.height) + " into a render target of " +
                      std::to_string(target.width()) + "x" + std::to_string(target.height()));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, buffers);
  glViewport(0, 0, target.width(), target.height());
  const float bg[4] = {scene.background_rgb.x(), scene.background_rgb.y(),
                       scene.background_rgb.z(), 1.0f};
  const float no_depth[4] = {0, 0, 0, 0};
  const float far_z = 1.0f;
  glClearBufferfv(GL_COLOR, 0, bg);
  glClearBufferfv(GL_COLOR, 1, no_depth);
  glClearBufferfv(GL_DEPTH, 0, &far_z);
  draw(scene, view, /*flip_y=*/false, true);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::render_to_bound_framebuffer(const Scene& scene, const CameraView& view, int x,
                                           int y, bool flip_y) {
  glViewport(x, y, view.intrinsics.width, view.intrinsics.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, view.intrinsics.width, view.intrinsics.height);
  glClearColor(scene.background_rgb.x(), scene.background_rgb.y(), scene.background_rgb.z(), 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  draw(scene, view, flip_y, false);
}

void Renderer::draw(const Scene& scene, const CameraView& view, bool flip_y, bool) {
  Impl& im = *impl_;
  im.collect();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  Eigen::Matrix4f P = view.intrinsics.gl_projection();
  if (flip_y) P.row(1) *= -1.0f;
  const Pose X_CW = view.X_WC.inverse();
  const Eigen::Vector3f l_C = (X_CW.linear() * scene.light.direction_W).normalized().cast<float>();
  for (auto& row : im.programs) {
    for (const Program& p : row) {
      glUseProgram(p.id);
      glUniformMatrix4fv(p.u_P, 1, GL_FALSE, P.data());
      glUniform3f(p.u_light_C, l_C.x(), l_C.y(), l_C.z());
      glUniform1f(p.u_ambient, scene.light.ambient);
      glUniform1f(p.u_diffuse, scene.light.diffuse);
    }
  }
  const Program* current = nullptr;
  stats_.items = 0;
  stats_.culled = 0;
  stats_.coarser = 0;
  stats_.triangles = 0;
  const double f_px = std::max(view.intrinsics.fx, view.intrinsics.fy);
  for (const SceneItem& item : scene.items) {
    if (!item.visible || !item.mesh || item.mesh->indices.empty()) continue;
    GpuMesh* full = &im.gpu(item.mesh, stats_.meshes_uploaded);
    // Pose composed in double, then rounded: float precision relative to the camera.
    const Pose X_CG = X_CW * item.X_WG;
    const Vec3 c_C = X_CG * full->center_G.cast<double>();
    if (!sphere_in_view(c_C, full->radius, view.intrinsics)) {
      ++stats_.culled;
      continue;
    }
    // Level of detail: the coarsest within lod_max_error_px at the nearest possible depth.
    // Nearest possible depth: of the bounding box (tighter than the sphere).
    const Eigen::Vector3d R_z = X_CG.linear().row(2).transpose();
    const double z_near = c_C.z() - R_z.cwiseAbs().dot(full->half_extent_G.cast<double>());
    const std::shared_ptr<const MeshData>* mesh = &item.mesh;
    for (auto it = item.levels.rbegin(); it != item.levels.rend() && z_near > 0; ++it) {
      if (it->mesh && !it->mesh->indices.empty() &&
          it->max_error_m * f_px <= scene.lod_max_error_px * z_near) {
        mesh = &it->mesh;
        ++stats_.coarser;
        break;
      }
    }
    const GpuMesh& g = mesh == &item.mesh ? *full : im.gpu(*mesh, stats_.meshes_uploaded);
    const Program& p = im.programs[g.faceted ? 0 : 1][g.coloured ? 1 : 0];
    if (current != &p) {
      glUseProgram(p.id);
      current = &p;
    }
    const Eigen::Matrix4f M = X_CG.matrix().cast<float>();
    glUniformMatrix4fv(p.u_X_CG, 1, GL_FALSE, M.data());
    if (!g.faceted) {
      const Eigen::Matrix3f R = X_CG.linear().cast<float>();
      glUniformMatrix3fv(p.u_R_CG, 1, GL_FALSE, R.data());
    }
    glUniform4f(p.u_rgba, item.rgba[0], item.rgba[1], item.rgba[2], item.rgba[3]);
    glBindVertexArray(g.vao);
    glUniform1i(p.u_lighting, scene.lighting && item.lit ? 1 : 0);  // taxel markers are unlit
    glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
    ++stats_.items;
    stats_.triangles += g.count / 3;
  }
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace periskin::render
