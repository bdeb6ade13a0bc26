// The scenes, in the order of the `scene` key's choices (the default is in io/keys.cpp).
#pragma once
#include "base/type_list.hpp"
#include "world/scene_cooling.hpp"
#include "world/scene_couette.hpp"
#include "world/scene_oscillating.hpp"
#include "world/scene_particles.hpp"

namespace shearcell {

using Scenes = TypeList<CouetteScene, ParticlesScene, CoolingScene, OscillatingScene>;

}  // namespace shearcell
