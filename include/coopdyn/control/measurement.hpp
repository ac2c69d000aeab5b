// What a controller reads of the plant: joint encoders (positions), joint velocities, and a
// six-axis force/torque sensor at each wrist, all sampled at the control instants and corrupted
// by seeded Gaussian noise. A controller never sees the plant's state itself.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "coopdyn/cooperative/cooperative_data.hpp"

namespace coopdyn {

/// One reading of every sensor, at one sampling instant.
struct Measurement {
  explicit Measurement(const CooperativeModel& model);

  double time = 0;            ///< s
  Eigen::VectorXd q;          ///< N: joint positions (rad or m)
  Eigen::VectorXd v;          ///< N: joint velocities (rad/s or m/s)
  std::vector<Force> wrench;  ///< L: at each wrist, the wrench the robot exerts on the object at
                              ///< its grasp G, in G's axes [f; n] (N, N m)
};

/// Standard deviations of zero-mean Gaussian noise on each reading, and the generator's seed:
/// the same seed gives the same readings, bit for bit. Zero: that reading is exact.
struct MeasurementNoise {
  double joint_position = 0;  ///< rad (or m)
  double joint_velocity = 0;  ///< rad/s (or m/s)
  double force = 0;           ///< N, each axis of each wrist sensor
  double moment = 0;          ///< N m, each axis
  std::uint64_t seed = 1;
};

/// Zero-mean Gaussian samples from a seeded std::mt19937_64: the same seed gives the same sequence,
/// bit for bit. The one noise source of every sensor; its generator lives out of line, so that
/// this header (which every controller includes) pulls in no <random>.
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed);
  ~GaussianNoise();
  GaussianNoise(GaussianNoise&&) noexcept;
  GaussianNoise& operator=(GaussianNoise&&) noexcept;
  /// deviation × a standard normal sample; 0, drawing nothing, when the deviation is 0.
  double sample(double deviation);

 private:
  struct Generator;
  std::unique_ptr<Generator> generator_;
};

/// The sensors of a cooperative cell.
class Sensors {
 public:
  /// ContractError for a negative or non-finite deviation.
  Sensors(const CooperativeModel& model, const MeasurementNoise& noise);

  /// The reading at (t, state), with data holding the plant's contact wrenches data.F at that
  /// instant (as a sampled TorqueLaw receives it). Allocation-free.
  void read(double t, const CooperativeState& state, const CooperativeData& data, Measurement& measurement);

 private:
  double sample(double deviation) { return random_.sample(deviation); }

  const CooperativeModel& model_;
  MeasurementNoise noise_;
  GaussianNoise random_;
};

}  // namespace coopdyn
