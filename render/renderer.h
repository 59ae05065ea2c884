#pragma once
// Offscreen rendering with OSMesa (software GL; llvmpipe where Mesa provides it):
// lit boxes, cylinders and spheres, a ground grid, and a bar whose colour says which
// location is active.
#include <memory>
#include <stdexcept>

#include "render/snapshot.h"

namespace anticipate::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where `point` (world, m) lands in a width x height image of `camera` (pixels, x to
// the right, y down), as the renderer projects it.
Eigen::Vector2d ProjectToPixel(const Camera& camera, int width, int height, const Vector3& point);

class Renderer {
 public:
  // Creates an OSMesa context of width x height pixels. Throws RenderError when
  // OSMesa cannot make one (missing library, out of memory, bad size).
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the snapshot; the image is top-down RGB. Not thread-safe: one renderer per thread.
  Image Render(const Snapshot& snapshot);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace anticipate::render
