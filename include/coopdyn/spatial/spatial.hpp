// The spatial algebra layer: motion and force vectors, rigid-body and articulated-body inertia,
// rigid transforms.
#pragma once

#include "coopdyn/spatial/articulated_inertia.hpp"
#include "coopdyn/spatial/force.hpp"
#include "coopdyn/spatial/inertia.hpp"
#include "coopdyn/spatial/motion.hpp"
#include "coopdyn/spatial/rotation.hpp"
#include "coopdyn/spatial/transform.hpp"
