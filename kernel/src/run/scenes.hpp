// The scenes, in the order of the `scene` key's choices (the default is in io/keys.cpp).
#pragma once
#include "numerics/type_list.hpp"
#include "run/scene_couette.hpp"
#include "run/scene_particles.hpp"

namespace shearcell {

using Scenes = TypeList<CouetteScene, ParticlesScene>;

}  // namespace shearcell
