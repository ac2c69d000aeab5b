#include "common/scalar_eigen.hpp"
#include "coopdyn/algorithms/kinematics.hpp"

#include "algorithms/ground_frame.hpp"
#include "algorithms/joint_placements.hpp"
#include "coopdyn/common/error.hpp"

namespace coopdyn {

template <typename Scalar>
void detail::throwInvalidJointVector(const RobotModelTpl<Scalar>& model, const ConstVectorRef<Scalar>& x,
                                     const char* what) {
  if (x.size() != model.nv()) {
    throw ContractError(expectedGot(std::string(what) + " of robot '" + model.name() + "' (size)", model.nv(), x.size()));
  }
  throw ContractError(std::string(what) + " of robot '" + model.name() + "' is not finite");
}

template <typename Scalar>
void detail::throwDataForAnotherModel(const RobotModelTpl<Scalar>& model) {
  throw ContractError("a RobotData made for another model was passed with robot '" + model.name() +
                      "' (make one with RobotData(model) for each kinematic tree)");
}

template <typename Scalar>
void updateJointPlacements(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                           const ConstVectorRef<Scalar>& q) {
  placeJoints(model, data, q);
}

namespace {

// X_PL, X_0L, and optionally v and a, in one pass from the root.
template <typename Scalar>
COOPDYN_MULTIVERSIONED void kinematicPass(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                          const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>* v,
                                          const ConstVectorRef<Scalar>* a) {
  placeJoints(model, data, q);
  for (int i = 0; i < model.nv(); ++i) {
    const auto& joint = model.joint(i);
    const auto& X_PL = data.X_PL[static_cast<std::size_t>(i)];
    const int p = joint.parent;
    data.X_0L[static_cast<std::size_t>(i)] = p < 0 ? X_PL : data.X_0L[static_cast<std::size_t>(p)] * X_PL;
    if (v == nullptr) continue;
    visitJointType(joint.type, [&](auto tag) {
      using Axis = JointAxis<Scalar, tag.value>;
      // v_i = X_LP v_p + S q̇_i
      auto& v_i = data.v[static_cast<std::size_t>(i)];
      v_i = p >= 0 ? X_PL.actInverse(data.v[static_cast<std::size_t>(p)]) : MotionTpl<Scalar>::Zero();
      Axis::addTo(v_i, (*v)[i]);
      if (a == nullptr) return;
      // a_i = X_LP a_p + S q̈_i + v_i × S q̇_i
      auto& a_i = data.a[static_cast<std::size_t>(i)];
      a_i = p >= 0 ? X_PL.actInverse(data.a[static_cast<std::size_t>(p)]) : MotionTpl<Scalar>::Zero();
      Axis::addTo(a_i, (*a)[i]);
      a_i += Axis::cross(v_i, (*v)[i]);
    });
  }
}

}  // namespace

template <typename Scalar>
void forwardKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                       const ConstVectorRef<Scalar>& q) {
  demandJointVector(model, q, "q");
  kinematicPass<Scalar>(model, data, q, nullptr, nullptr);
}

template <typename Scalar>
void forwardKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                       const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v) {
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  kinematicPass<Scalar>(model, data, q, &v, nullptr);
}

template <typename Scalar>
void forwardKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                       const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                       const ConstVectorRef<Scalar>& a) {
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  demandJointVector(model, a, "a");
  kinematicPass<Scalar>(model, data, q, &v, &a);
}

template <typename Scalar>
COOPDYN_MULTIVERSIONED void groundFrameKinematics(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                  const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v) {
  demandJointVector(model, q, "q");
  demandJointVector(model, v, "v");
  placeJoints(model, data, q);
  for (int i = 0; i < model.nv(); ++i) {
    // v_i = v_p + S_i q̇_i ;  a_i = a_p + v_i × S_i q̇_i
    const auto k = static_cast<std::size_t>(i);
    const int p = model.joint(i).parent;
    const MotionTpl<Scalar> c = propagateGroundFrameVelocity(model, data, i, v[i]);
    data.a_0[k] = p < 0 ? c : data.a_0[static_cast<std::size_t>(p)] + c;
  }
}

template <typename Scalar>
const TransformTpl<Scalar>& updateFramePlacement(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                 int frame) {
  const auto& f = model.frame(frame);
  auto& X_0F = data.X_0F[static_cast<std::size_t>(frame)];
  X_0F = f.link < 0 ? f.X_LF : data.X_0L[static_cast<std::size_t>(f.link)] * f.X_LF;
  return X_0F;
}

template <typename Scalar>
void updateFramePlacements(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data) {
  for (int k = 0; k < static_cast<int>(model.frames().size()); ++k) updateFramePlacement(model, data, k);
}

namespace {

// Rotation from frame 0 to the axes `reference` asks for, for a point fixed on link L at p_L.
template <typename Scalar>
MotionTpl<Scalar> expressAtFrame(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data, int frame,
                                 ReferenceFrame reference, const typename MotionTpl<Scalar>::Vector3& linear_L,
                                 const typename MotionTpl<Scalar>::Vector3& angular_L) {
  const auto& f = model.frame(frame);
  const auto& R_0L = data.X_0L[static_cast<std::size_t>(f.link)].rotation();
  if (reference == ReferenceFrame::kBase) return {R_0L * linear_L, R_0L * angular_L};
  const auto& R_LF = f.X_LF.rotation();
  return {R_LF.transpose() * linear_L, R_LF.transpose() * angular_L};
}

}  // namespace

template <typename Scalar>
MotionTpl<Scalar> frameVelocity(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data, int frame,
                                ReferenceFrame reference) {
  const auto& f = model.frame(frame);
  if (f.link < 0) return MotionTpl<Scalar>::Zero();
  const auto& v_L = data.v[static_cast<std::size_t>(f.link)];
  return expressAtFrame(model, data, frame, reference, v_L.pointVelocity(f.X_LF.translation()), v_L.angular());
}

template <typename Scalar>
MotionTpl<Scalar> frameClassicalAcceleration(const RobotModelTpl<Scalar>& model, const RobotDataTpl<Scalar>& data,
                                             int frame, ReferenceFrame reference) {
  const auto& f = model.frame(frame);
  if (f.link < 0) return MotionTpl<Scalar>::Zero();
  const auto& v_L = data.v[static_cast<std::size_t>(f.link)];
  const auto& a_L = data.a[static_cast<std::size_t>(f.link)];
  return expressAtFrame(model, data, frame, reference, a_L.pointAcceleration(v_L, f.X_LF.translation()),
                        a_L.angular());
}

template <typename Scalar>
void updateLinkPlacements(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data) {
  for (int i = 0; i < model.nv(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const int p = model.joint(i).parent;
    data.X_0L[k] = p < 0 ? data.X_PL[k] : data.X_0L[static_cast<std::size_t>(p)] * data.X_PL[k];
  }
}

template <typename Scalar>
TransformTpl<Scalar> framePlacement(const RobotModelTpl<Scalar>& model, const ConstVectorRef<Scalar>& q, int frame) {
  RobotDataTpl<Scalar> data(model);
  forwardKinematics(model, data, q);
  return updateFramePlacement(model, data, frame);
}

template void updateJointPlacements<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&);
template void detail::throwInvalidJointVector<double>(const RobotModel&, const ConstVectorRef<double>&, const char*);
template void detail::throwDataForAnotherModel<double>(const RobotModel&);
template void forwardKinematics<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&);
template void forwardKinematics<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                        const ConstVectorRef<double>&);
template void forwardKinematics<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                        const ConstVectorRef<double>&, const ConstVectorRef<double>&);
template void groundFrameKinematics<double>(const RobotModel&, RobotData&, const ConstVectorRef<double>&,
                                            const ConstVectorRef<double>&);
template void updateLinkPlacements<double>(const RobotModel&, RobotData&);
template void updateFramePlacements<double>(const RobotModel&, RobotData&);
template const Transform& updateFramePlacement<double>(const RobotModel&, RobotData&, int);
template Motion frameVelocity<double>(const RobotModel&, const RobotData&, int, ReferenceFrame);
template Motion frameClassicalAcceleration<double>(const RobotModel&, const RobotData&, int, ReferenceFrame);
template Transform framePlacement<double>(const RobotModel&, const ConstVectorRef<double>&, int);

}  // namespace coopdyn
