#include "scenes/snapshot.h"

namespace anticipate::scenes {

render::Snapshot SceneSnapshot(const Scene& scene, const std::vector<sim::BodyPose>& poses, int location) {
  const sim::WorldSpec& w = scene.world;
  render::Snapshot snap;
  snap.camera = {w.camera_eye, w.camera_target, w.camera_fov};
  snap.location = location;
  snap.location_count = static_cast<int>(scene.automaton.locations.size());
  snap.ground_height = w.table_top - w.table_size.z() - 0.001;
  render::Shape table;
  table.kind = render::Shape::Kind::kBox;
  table.size = w.table_size;
  table.position = sim::Vector3(0, 0, w.table_top - 0.5 * w.table_size.z());
  table.colour = w.table_colour;
  snap.shapes.push_back(table);
  for (std::size_t b = 0; b < poses.size(); ++b) {
    const sim::BodySpec& body = w.bodies[b];
    render::Shape s;
    s.kind = body.shape == sim::BodySpec::Shape::kBox        ? render::Shape::Kind::kBox
             : body.shape == sim::BodySpec::Shape::kCylinder ? render::Shape::Kind::kCylinder
                                                             : render::Shape::Kind::kSphere;
    s.size = body.size;
    s.position = poses[b].position;
    s.orientation = poses[b].orientation;
    s.colour = body.colour;
    snap.shapes.push_back(s);
  }
  return snap;
}

}  // namespace anticipate::scenes
