// Renderer: draws a Scene as seen by a pinhole camera, with OpenGL 3.3 core, into a
// RenderTarget (colour + metric depth, for the eye cameras) or into the framebuffer bound
// by the caller (a viewer's window). It does not own a context: create it, and call it,
// with a GL 3.3 core context current (EglContext headless, or a GLFW window).
//
// Camera: CameraView = intrinsics (camera_intrinsics.h) + X_WC, the optical frame C in the
// world (+z forward, +x right, +y down). Shading: per-pixel Lambert with the scene's
// directional light, two-sided; no blending, no anti-aliasing (images are deterministic
// for a given driver). Items whose bounding sphere is outside the view pyramid or the
// clip range are skipped; items with levels of detail are drawn at the coarsest one whose
// error is at most Scene::lod_max_error_px at the item's nearest possible depth (bounding
// box). Meshes are uploaded on first use and kept while their MeshData lives
// (cached by the shared_ptr's object; dropped once the last shared_ptr is gone).
#pragma once

#include <cstdint>
#include <memory>

#include "engine/core/frames.h"
#include "engine/render/camera_intrinsics.h"
#include "engine/render/render_target.h"
#include "engine/render/scene.h"

namespace periskin::render {

struct CameraView {
  CameraIntrinsics intrinsics;
  Pose X_WC = Pose::Identity();
};

struct RenderStats {
  std::int64_t items = 0;      ///< items drawn in the last call
  std::int64_t culled = 0;     ///< items outside the view (bounding sphere) in the last call
  std::int64_t coarser = 0;    ///< items drawn at a coarser level of detail in the last call
  std::int64_t triangles = 0;  ///< triangles submitted in the last call
  std::int64_t meshes_uploaded = 0;  ///< over the renderer's life
};

class Renderer {
 public:
  /// Compiles the shaders; throws core::Error when no GL 3.3 context is current or a shader
  /// does not compile.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders into `target`; the view's intrinsics must have the target's size.
  void render(const Scene& scene, const CameraView& view, RenderTarget& target);

  /// Renders into the currently bound draw framebuffer over a viewport of the view's size
  /// at (x, y). flip_y: row 0 of that framebuffer is the bottom of the picture (a window).
  /// Only colour is meaningful there (the metric-depth output goes nowhere).
  void render_to_bound_framebuffer(const Scene& scene, const CameraView& view, int x = 0,
                                   int y = 0, bool flip_y = true);

  const RenderStats& stats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderStats stats_;
  void draw(const Scene& scene, const CameraView& view, bool flip_y, bool metric_depth);
};

}  // namespace periskin::render
