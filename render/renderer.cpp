#include "render/renderer.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <numbers>

namespace anticipate::render {

Vector3 LocationColour(int location) {
  static const Vector3 palette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                                    {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}};
  if (location < 0) return {0.2, 0.2, 0.2};
  return palette[location % 8];
}

namespace {

void Colour(const Vector3& c) { glColor3d(c.x(), c.y(), c.z()); }

void DrawBox(const Vector3& size) {
  const double x = size.x() / 2, y = size.y() / 2, z = size.z() / 2;
  glBegin(GL_QUADS);
  glNormal3d(1, 0, 0); glVertex3d(x, -y, -z); glVertex3d(x, y, -z); glVertex3d(x, y, z); glVertex3d(x, -y, z);
  glNormal3d(-1, 0, 0); glVertex3d(-x, -y, -z); glVertex3d(-x, -y, z); glVertex3d(-x, y, z); glVertex3d(-x, y, -z);
  glNormal3d(0, 1, 0); glVertex3d(-x, y, -z); glVertex3d(-x, y, z); glVertex3d(x, y, z); glVertex3d(x, y, -z);
  glNormal3d(0, -1, 0); glVertex3d(-x, -y, -z); glVertex3d(x, -y, -z); glVertex3d(x, -y, z); glVertex3d(-x, -y, z);
  glNormal3d(0, 0, 1); glVertex3d(-x, -y, z); glVertex3d(x, -y, z); glVertex3d(x, y, z); glVertex3d(-x, y, z);
  glNormal3d(0, 0, -1); glVertex3d(-x, -y, -z); glVertex3d(-x, y, -z); glVertex3d(x, y, -z); glVertex3d(x, -y, -z);
  glEnd();
}

void DrawCylinder(double radius, double height, int slices = 32) {
  const double h = height / 2;
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= slices; ++i) {
    const double a = 2 * std::numbers::pi * i / slices;
    glNormal3d(std::cos(a), std::sin(a), 0);
    glVertex3d(radius * std::cos(a), radius * std::sin(a), h);
    glVertex3d(radius * std::cos(a), radius * std::sin(a), -h);
  }
  glEnd();
  for (int side : {1, -1}) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0, 0, side);
    glVertex3d(0, 0, side * h);
    for (int i = 0; i <= slices; ++i) {
      const double a = side * 2 * std::numbers::pi * i / slices;
      glVertex3d(radius * std::cos(a), radius * std::sin(a), side * h);
    }
    glEnd();
  }
}

void DrawSphere(double radius, int stacks = 16, int slices = 24) {
  for (int i = 0; i < stacks; ++i) {
    const double t0 = std::numbers::pi * i / stacks - std::numbers::pi / 2;
    const double t1 = std::numbers::pi * (i + 1) / stacks - std::numbers::pi / 2;
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double a = 2 * std::numbers::pi * j / slices;
      for (double t : {t1, t0}) {
        const double nx = std::cos(t) * std::cos(a), ny = std::cos(t) * std::sin(a), nz = std::sin(t);
        glNormal3d(nx, ny, nz);
        glVertex3d(radius * nx, radius * ny, radius * nz);
      }
    }
    glEnd();
  }
}

Eigen::Matrix4d PerspectiveMatrix(double fov_degrees, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fov_degrees * std::numbers::pi / 360.0);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

Eigen::Matrix4d LookAtMatrix(const Vector3& eye, const Vector3& target, const Vector3& up) {
  const Vector3 f = (target - eye).normalized();
  Vector3 s = f.cross(up);
  if (s.norm() < 1e-9) s = f.cross(Vector3::UnitY());
  s.normalize();
  const Vector3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

constexpr double kNear = 0.05, kFar = 50.0;

}  // namespace

Eigen::Vector2d ProjectToPixel(const Camera& camera, int width, int height, const Vector3& point) {
  const Eigen::Vector4d clip = PerspectiveMatrix(camera.fov, static_cast<double>(width) / height, kNear, kFar) *
                               LookAtMatrix(camera.eye, camera.target, Vector3::UnitZ()) * point.homogeneous();
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return {(x + 1) * 0.5 * width, (1 - y) * 0.5 * height};
}

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // RGBA, bottom-up
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw RenderError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is out of range (16..8192 each way)");
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!impl_->context) throw RenderError("OSMesa could not create a context (is libosmesa6 installed?)");
  impl_->buffer.resize(static_cast<std::size_t>(width) * height * 4);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->context);
    throw RenderError("OSMesa could not bind a " + std::to_string(width) + "x" + std::to_string(height) + " buffer");
  }
}

Renderer::~Renderer() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

Image Renderer::Render(const Snapshot& snap) {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("OSMesa lost its context");
  glViewport(0, 0, width_, height_);
  glClearColor(0.93f, 0.95f, 0.98f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(PerspectiveMatrix(snap.camera.fov, static_cast<double>(width_) / height_, kNear, kFar).data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(LookAtMatrix(snap.camera.eye, snap.camera.target, Vector3::UnitZ()).data());

  // A light from above and behind the camera, fixed in the world.
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat direction[4] = {0.3f, -0.5f, 1.0f, 0.0f};
  const GLfloat ambient[4] = {0.35f, 0.35f, 0.35f, 1.0f};
  const GLfloat diffuse[4] = {0.75f, 0.75f, 0.75f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);

  // Ground grid, 10 cm spacing, slightly below the ground height to avoid z-fighting.
  glDisable(GL_LIGHTING);
  glColor3d(0.75, 0.78, 0.82);
  glBegin(GL_LINES);
  for (int i = -20; i <= 20; ++i) {
    const double g = 0.1 * i, z = snap.ground_height - 0.001;
    glVertex3d(g, -2, z); glVertex3d(g, 2, z);
    glVertex3d(-2, g, z); glVertex3d(2, g, z);
  }
  glEnd();
  glEnable(GL_LIGHTING);

  for (const Shape& s : snap.shapes) {
    glPushMatrix();
    const Eigen::Affine3d pose = Eigen::Translation3d(s.position) * s.orientation;
    glMultMatrixd(pose.matrix().data());
    Colour(s.colour);
    switch (s.kind) {
      case Shape::Kind::kBox: DrawBox(s.size); break;
      case Shape::Kind::kCylinder: DrawCylinder(s.size[0], s.size[1]); break;
      case Shape::Kind::kSphere: DrawSphere(s.size[0]); break;
    }
    glPopMatrix();
  }

  // The location bar: one cell per location along the top, the active one full height.
  if (snap.location_count > 0) {
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, width_, 0, height_, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const double cell = std::min(60.0, (width_ - 20.0) / snap.location_count);
    for (int z = 0; z < snap.location_count; ++z) {
      const double x0 = 10 + z * cell, top = height_ - 8.0;
      const double bottom = top - (z == snap.location ? 22.0 : 8.0);
      const Vector3 c = z == snap.location ? LocationColour(z) : Vector3(0.5 * LocationColour(z) + Vector3(0.4, 0.4, 0.4));
      Colour(c);
      glBegin(GL_QUADS);
      glVertex2d(x0, bottom); glVertex2d(x0 + cell - 4, bottom); glVertex2d(x0 + cell - 4, top); glVertex2d(x0, top);
      glEnd();
    }
    glEnable(GL_DEPTH_TEST);
  }
  glFinish();

  Image image;
  image.width = width_;
  image.height = height_;
  image.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  // OSMesa's image is bottom-up: flip rows while dropping alpha.
  for (int y = 0; y < height_; ++y) {
    const unsigned char* src = &impl_->buffer[static_cast<std::size_t>(height_ - 1 - y) * width_ * 4];
    unsigned char* dst = &image.rgb[static_cast<std::size_t>(y) * width_ * 3];
    for (int x = 0; x < width_; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
  return image;
}

}  // namespace anticipate::render
