#include "common/scalar_eigen.hpp"

#include "coopdyn/algorithms/jacobian.hpp"

#include "coopdyn/algorithms/kinematics.hpp"

namespace coopdyn {

template <typename Scalar>
COOPDYN_MULTIVERSIONED void frameJacobian(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data,
                                          int frame, ReferenceFrame reference, Matrix6XRef<Scalar> J) {
  using Vector3 = typename MotionTpl<Scalar>::Vector3;
  demandDataFor(model, data);
  const auto& f = model.frame(frame);
  J.setZero();
  if (f.link < 0) return;
  const auto& X_0L = data.X_0L[static_cast<std::size_t>(f.link)];
  const Vector3 p_0F = X_0L.transformPoint(f.X_LF.translation());
  const auto R_0F = (X_0L.rotation() * f.X_LF.rotation()).eval();
  // Column j: the joint's motion subspace in frame 0 [p_j × a_j; a_j] (revolute) or [a_j; 0]
  // (prismatic), moved to the frame's origin: linear part + a_j × p_F for a revolute joint.
  for (int j = f.link; j >= 0; j = model.joint(j).parent) {
    const auto& X_0j = data.X_0L[static_cast<std::size_t>(j)];
    const MotionTpl<Scalar> S_0 = model.joint(j).motionSubspaceIn(X_0j);
    const Vector3 linear = S_0.linear() + S_0.angular().cross(p_0F);
    if (reference == ReferenceFrame::kBase) {
      J.col(j).template head<3>() = linear;
      J.col(j).template tail<3>() = S_0.angular();
    } else {
      J.col(j).template head<3>().noalias() = R_0F.transpose() * linear;
      J.col(j).template tail<3>().noalias() = R_0F.transpose() * S_0.angular();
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
  const MotionTpl<Scalar> bias = frameClassicalAcceleration(model, data, frame, ReferenceFrame::kBase);
  if (reference == ReferenceFrame::kBase) return bias;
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
