#pragma once
// What the renderer sees: plain shapes with poses and colours, a camera, and which
// location is active. No physics types: the app fills it from a plant.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace anticipate::render {

using Vector3 = Eigen::Vector3d;

struct Shape {
  enum class Kind { kBox, kCylinder, kSphere };
  Kind kind = Kind::kBox;
  Vector3 size = Vector3::Constant(0.1);  // m: box full extents; cylinder (radius, height, -); sphere (radius, -, -)
  Vector3 position = Vector3::Zero();     // m, world frame (z up)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Vector3 colour = Vector3(0.7, 0.7, 0.7);  // RGB in [0, 1]
};

struct Camera {
  Vector3 eye = Vector3(0.6, -2.2, 1.8);  // m
  Vector3 target = Vector3(0.5, 0.3, 0.0);
  double fov = 45.0;  // vertical, degrees
};

struct Snapshot {
  std::vector<Shape> shapes;
  Camera camera;
  int location = -1;        // active location, -1 for none
  int location_count = 0;   // for the location bar
  double ground_height = 0; // m: the grid is drawn here
};

// An RGB image, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3

  const unsigned char* Pixel(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

// Colour of location i in the location bar (a fixed palette, listed in docs/frames.md).
Vector3 LocationColour(int location);

}  // namespace anticipate::render
