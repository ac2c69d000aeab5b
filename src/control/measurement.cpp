#include "coopdyn/control/measurement.hpp"

#include <cmath>
#include <random>

#include "coopdyn/common/error.hpp"

namespace coopdyn {

struct GaussianNoise::Generator {
  std::mt19937_64 engine;
  std::normal_distribution<double> normal;
};

GaussianNoise::GaussianNoise(std::uint64_t seed) : generator_(std::make_unique<Generator>(Generator{std::mt19937_64(seed), {}})) {}
GaussianNoise::~GaussianNoise() = default;
GaussianNoise::GaussianNoise(GaussianNoise&&) noexcept = default;
GaussianNoise& GaussianNoise::operator=(GaussianNoise&&) noexcept = default;

double GaussianNoise::sample(double deviation) {
  return deviation > 0 ? deviation * generator_->normal(generator_->engine) : 0.0;
}

Measurement::Measurement(const CooperativeModel& model)
    : q(Eigen::VectorXd::Zero(model.nv())),
      v(Eigen::VectorXd::Zero(model.nv())),
      wrench(static_cast<std::size_t>(model.numRobots()), Force::Zero()) {}

Sensors::Sensors(const CooperativeModel& model, const MeasurementNoise& noise)
    : model_(model), noise_(noise), random_(noise.seed) {
  for (const double deviation : {noise.joint_position, noise.joint_velocity, noise.force, noise.moment}) {
    COOPDYN_DEMAND(std::isfinite(deviation) && deviation >= 0, "measurement noise deviations must be finite and ≥ 0");
  }
}

void Sensors::read(double t, const CooperativeState& state, const CooperativeData& data, Measurement& measurement) {
  COOPDYN_DEMAND(measurement.q.size() == model_.nv(), expectedGot("joints of the measurement", model_.nv(), measurement.q.size()));
  measurement.time = t;
  for (Eigen::Index j = 0; j < state.q.size(); ++j) {
    measurement.q[j] = state.q[j] + sample(noise_.joint_position);
    measurement.v[j] = state.v[j] + sample(noise_.joint_velocity);
  }
  // The wrench at G in G's axes is B_i F_i (the contact basis in G's axes).
  for (int i = 0; i < model_.numRobots(); ++i) {
    const auto& B = model_.wrenchBasis(i);
    Eigen::Matrix<double, 6, 1> w = B * data.F.segment(model_.contactOffset(i), B.cols());
    for (int a = 0; a < 3; ++a) w[a] += sample(noise_.force);
    for (int a = 3; a < 6; ++a) w[a] += sample(noise_.moment);
    measurement.wrench[static_cast<std::size_t>(i)] = Force::FromVector(w);
  }
}

}  // namespace coopdyn
