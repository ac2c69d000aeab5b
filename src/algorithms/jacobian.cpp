#include "common/scalar_eigen.hpp"

#include "coopdyn/algorithms/jacobian.hpp"

#include "coopdyn/algorithms/kinematics.hpp"

namespace coopdyn {

template <typename Scalar>
void frameJacobian(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data, int frame,
                   ReferenceFrame reference, Matrix6XRef<Scalar> J) {
  using Vector3 = typename MotionTpl<Scalar>::Vector3;
  const auto& f = model.frame(frame);
  J.setZero();
  if (f.link < 0) return;
  const auto& X_0L = data.X_0L[static_cast<std::size_t>(f.link)];
  const Vector3 p_0F = X_0L.transformPoint(f.X_LF.translation());
  const auto R_0F = (X_0L.rotation() * f.X_LF.rotation()).eval();
  // Column j: the joint's motion subspace in frame 0, moved to the frame's origin:
  // [a_j × (p_F − p_j); a_j] for a revolute joint, [a_j; 0] for a prismatic one.
  for (int j = f.link; j >= 0; j = model.joint(j).parent) {
    const auto& X_0j = data.X_0L[static_cast<std::size_t>(j)];
    const auto& S = data.S[static_cast<std::size_t>(j)];
    const Vector3 angular = X_0j.rotation() * S.angular();
    Vector3 linear = X_0j.rotation() * S.linear() + angular.cross(p_0F - X_0j.translation());
    if (reference == ReferenceFrame::kWorld) {
      J.col(j) << linear, angular;
    } else {
      J.col(j) << R_0F.transpose() * linear, R_0F.transpose() * angular;
    }
  }
}

template <typename Scalar>
const typename RobotDataTpl<Scalar>::Matrix6X& computeFrameJacobian(const RobotModelTpl<Scalar>& model,
                                                                    RobotDataTpl<Scalar>& data,
                                                                    const ConstVectorRef<Scalar>& q, int frame,
                                                                    ReferenceFrame reference) {
  forwardKinematics(model, data, q);
  frameJacobian(model, data, frame, reference, data.J);
  return data.J;
}

template <typename Scalar>
MotionTpl<Scalar> frameAccelerationBias(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                        const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v, int frame,
                                        ReferenceFrame reference) {
  data.scratch.setZero();
  forwardKinematics(model, data, q, v, data.scratch);
  const MotionTpl<Scalar> bias = frameClassicalAcceleration(model, data, frame, ReferenceFrame::kWorld);
  if (reference == ReferenceFrame::kWorld) return bias;
  const auto& f = model.frame(frame);
  const auto R_0F = (data.X_0L[static_cast<std::size_t>(f.link)].rotation() * f.X_LF.rotation()).eval();
  return {R_0F.transpose() * bias.linear(), R_0F.transpose() * bias.angular()};
}

template void frameJacobian<double>(const RobotModel&, const RobotData&, int, ReferenceFrame, Matrix6XRef<double>);
template const RobotData::Matrix6X& computeFrameJacobian<double>(const RobotModel&, RobotData&,
                                                                 const ConstVectorRef<double>&, int, ReferenceFrame);
template Motion frameAccelerationBias<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                              const ConstVectorRef<double>&, int, ReferenceFrame);

}  // namespace coopdyn
