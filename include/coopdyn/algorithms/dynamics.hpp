// Joint-space dynamics of one robot,  M(q) q̈ + C(q, q̇) q̇ + g(q) = τ + Σ J_iᵀ f_ext,i :
// recursive Newton–Euler (RNEA), composite-rigid-body mass matrix (CRBA), articulated-body
// forward dynamics (ABA), the Coriolis matrix and the energies. Featherstone, Rigid Body
// Dynamics Algorithms (2008), tables 5.1, 6.2 and 7.1; quantities in link frames.
#pragma once

#include <vector>

#include "coopdyn/algorithms/common.hpp"

namespace coopdyn {

/// Inverse dynamics τ = M q̈ + C q̇ + g into data.tau, returned.
template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& rnea(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                    const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                                                    const ConstVectorRef<Scalar>& a);
/// With external wrenches f_ext[i] acting on link i (in link i's frame, about its origin):
/// τ = M q̈ + C q̇ + g − Σ J_iᵀ f_ext,i.
template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& rnea(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                    const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                                                    const ConstVectorRef<Scalar>& a,
                                                    const std::vector<ForceTpl<Scalar>>& f_ext);
/// C(q, q̇) q̇ + g(q) into data.tau.
template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& nonLinearEffects(const RobotModelTpl<Scalar>& model,
                                                                RobotDataTpl<Scalar>& data,
                                                                const ConstVectorRef<Scalar>& q,
                                                                const ConstVectorRef<Scalar>& v);
/// g(q) into data.tau.
template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& gravityTorques(const RobotModelTpl<Scalar>& model,
                                                              RobotDataTpl<Scalar>& data,
                                                              const ConstVectorRef<Scalar>& q);

/// Joint-space mass matrix M(q) into data.M (both triangles), returned.
template <typename Scalar>
const typename RobotDataTpl<Scalar>::MatrixX& crba(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                   const ConstVectorRef<Scalar>& q);

/// Forward dynamics q̈ = M⁻¹ (τ − C q̇ − g) into data.ddq, returned. Throws ContractError for a
/// massless model and NumericalError when a joint sees no inertia.
template <typename Scalar>
const typename RobotModelTpl<Scalar>::VectorX& aba(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                                                   const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v,
                                                   const ConstVectorRef<Scalar>& tau);

/// Coriolis matrix C(q, q̇) into data.C with C q̇ = nonLinearEffects − g and Ṁ − 2C
/// skew-symmetric: C = Σ_i J_iᵀ (I_i J̇_i + B_i J_i), B_i m = ½ (v_i ×* I_i m − I_i (v_i × m)
/// + m ×* I_i v_i), every quantity in frame 0. O(n³); not for the hot path.
template <typename Scalar>
const typename RobotDataTpl<Scalar>::MatrixX& coriolisMatrix(const RobotModelTpl<Scalar>& model,
                                                             RobotDataTpl<Scalar>& data,
                                                             const ConstVectorRef<Scalar>& q,
                                                             const ConstVectorRef<Scalar>& v);

/// Everything a closed-chain solve needs from one robot, in one pass over the tree (placements
/// and their sines computed once): data.X_PL, data.X_0L, and in frame 0 data.S_0, data.v_0 and
/// data.a_0 (bias accelerations at q̈ = 0 without gravity, for J̇q̇), data.tau = C q̇ + g, and
/// data.M. Allocation-free.
template <typename Scalar>
void computeAllTerms(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data, const ConstVectorRef<Scalar>& q,
                     const ConstVectorRef<Scalar>& v);

/// ½ q̇ᵀ M q̇, summed link by link.
template <typename Scalar>
Scalar kineticEnergy(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                     const ConstVectorRef<Scalar>& q, const ConstVectorRef<Scalar>& v);
/// −Σ m_i gᵀ c_i (zero at the base frame's origin).
template <typename Scalar>
Scalar potentialEnergy(const RobotModelTpl<Scalar>& model, RobotDataTpl<Scalar>& data,
                       const ConstVectorRef<Scalar>& q);

}  // namespace coopdyn
