#pragma once

#include <vector>

#include <Eigen/Core>

namespace rcdpr::systems {

// A time series of fixed-size vectors, as recorded by VectorLogSink. Storage grows only past the
// reserved capacity, which copies keep (each Context starts from a copy of the model log).
class VectorLog {
 public:
  explicit VectorLog(int size = 0, int reserve_samples = 0);
  VectorLog(const VectorLog& other);
  VectorLog& operator=(const VectorLog& other);

  int size() const { return size_; }
  int num_samples() const { return static_cast<int>(times_.size()); }
  void Reserve(int num_samples);
  void Clear();
  void AddSample(double time_s, const Eigen::Ref<const Eigen::VectorXd>& value);

  // Sample times (num_samples) and values (size x num_samples, one column per sample).
  Eigen::Map<const Eigen::VectorXd> sample_times() const;
  Eigen::Map<const Eigen::MatrixXd> data() const;

 private:
  int size_;
  int reserved_samples_ = 0;
  std::vector<double> times_;
  std::vector<double> values_;
};

}  // namespace rcdpr::systems
