#include "coopdyn/spatial/spatial.hpp"

namespace coopdyn {

template class MotionTpl<double>;
template class ForceTpl<double>;
template class InertiaTpl<double>;
template class ArticulatedInertiaTpl<double>;
template class TransformTpl<double>;

}  // namespace coopdyn
