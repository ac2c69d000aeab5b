// Everything of coopdyn's single-robot layers in one include.
#pragma once

#include "coopdyn/algorithms/dynamics.hpp"
#include "coopdyn/algorithms/inverse_kinematics.hpp"
#include "coopdyn/algorithms/jacobian.hpp"
#include "coopdyn/algorithms/kinematics.hpp"
#include "coopdyn/common/error.hpp"
#include "coopdyn/model/catalogue.hpp"
#include "coopdyn/model/dh.hpp"
#include "coopdyn/model/robot_data.hpp"
#include "coopdyn/model/robot_model.hpp"
#include "coopdyn/model/urdf.hpp"
#include "coopdyn/spatial/spatial.hpp"
