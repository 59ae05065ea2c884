#pragma once
// The renderer's plain snapshot of a scene's world, posed: the table, every body at
// the given pose, the camera and the active location. The one bridge from a scene to
// render/ (its own target, anticipate_scene_snapshot, so that scenes/ itself does not
// link the renderer); frames (app/) and Env.render() (python/) both draw through it.
#include <vector>

#include "render/snapshot.h"
#include "scenes/scene.h"
#include "sim/kinematic_tree.h"

namespace anticipate::scenes {

// `poses`: one per body of scene.world, in its order (m, world frame), as
// sim::KinematicTree::Pose or a plant gives them; `location`: the active one (-1: none).
render::Snapshot SceneSnapshot(const Scene& scene, const std::vector<sim::BodyPose>& poses, int location);

}  // namespace anticipate::scenes
