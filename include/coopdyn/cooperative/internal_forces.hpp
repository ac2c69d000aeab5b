// Internal forces: the contact wrenches that cancel on the object (the null space of W).
//   F = Φ Y + Ψ e,  e = M_e F,  [Φ Ψ] = [W; M_e]⁻¹   (Unseren eqs. 4.9–4.14)
// with Y = W F the object's load. Three choices of M_e:
//   orthogonal   M_e Φ = 0 with Φ = W⁺: motion and internal parts orthogonal (Wen & Kreutz-Delgado's
//                motion/squeeze decomposition);
//   master/slave M_e = [0 1]: the components after the first d are internal (for two rigid grasps,
//                the second arm's wrench; the first arm alone carries the object);
//   weighted     Φ = Q⁻¹Wᵀ(WQ⁻¹Wᵀ)⁻¹, M_e = (ΨᵀQΨ)⁻¹ΨᵀQ for a positive definite weight Q.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn {

enum class InternalForceChoice { kOrthogonal, kMasterSlave, kWeighted };
const char* internalForceChoiceName(InternalForceChoice choice);
InternalForceChoice internalForceChoiceFromName(const std::string& name);

struct InternalForceParametrization {
  Eigen::MatrixXd Phi;  ///< K × d: W Φ = 1, M_e Φ = 0
  Eigen::MatrixXd Psi;  ///< K × m: W Ψ = 0, M_e Ψ = 1, m = K − d
  Eigen::MatrixXd M_e;  ///< m × K: e = M_e F
};

/// Throws NumericalError when W loses rank (naming the grasp whose removal restores it is not
/// attempted: the message gives W's singular values) or when [W; M_e] is singular.
InternalForceParametrization internalForceParametrization(const Eigen::MatrixXd& W, InternalForceChoice choice,
                                                          const Eigen::MatrixXd& weight = Eigen::MatrixXd());

/// Φ alone, allocation-free, for a controller's every sample: F = Φ Y + (1 − Φ W) F splits a
/// contact wrench into the part that carries the object's load Y and its internal part (the
/// projector 1 − Φ W = Ψ M_e onto null(W), along range Φ). The same Φ as
/// internalForceParametrization's; weight_inverse is Q⁻¹ for kWeighted (ignored otherwise).
/// Φ must have K × d entries already. Throws NumericalError when W W_Q⁻¹ Wᵀ (or, for master/slave,
/// the first d contact components' block of W) is singular.
void updateLoadCarryingMap(const Eigen::MatrixXd& W, InternalForceChoice choice, const Eigen::MatrixXd& weight_inverse,
                           Eigen::MatrixXd& Phi);

/// The contact components of a squeeze of `magnitude` N: at each grasp, a force towards the
/// object's centre of mass, fixed in the grasp frame (so its components are constant). Its
/// internal part, (1 − Φ W) of it, is what a squeeze reference asks of the internal forces; for
/// two grasps on opposite sides of C it is internal already.
Eigen::VectorXd squeezeTowardsCentre(const CooperativeModel& model, double magnitude);

/// The physically meaningful internal forces of a set of contact wrenches (Walker, Freeman &
/// Marcus; Williams & Khatib's virtual linkage), from the squeeze part F − W⁺ W F:
struct InternalForceReport {
  struct Pair {
    int first = 0, second = 0;
    double tension = 0;  ///< N, along the line between the grasps; > 0 pulls apart, < 0 squeezes
    double twist = 0;    ///< N m, ½ (n_second − n_first) · e: opposite moments about the line
  };
  std::vector<Pair> pairs;                       ///< every pair of grasps
  std::vector<Eigen::Vector3d> internal_force;   ///< per grasp: squeeze force at G, world (N)
  std::vector<Eigen::Vector3d> internal_moment;  ///< per grasp: squeeze moment at G, world (N m)
  double tension_residual = 0;  ///< N: squeeze forces not explained by pairwise tensions
  double max_internal_force = 0;  ///< N: largest |internal_force|
};
InternalForceReport internalForceReport(const CooperativeModel& model, const CooperativeData& data,
                                        const Eigen::VectorXd& F);

}  // namespace coopdyn
