#pragma once
// A sensor channel sampled at its own rate and released after its latency:
// sample(t, value) is offered every physics step; read() is the newest sample
// whose release time t_sample + latency has passed. Fixed capacity, no allocation.
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::plant {

template <class T, int kCapacity = 64>
class SampledChannel {
 public:
  SampledChannel() = default;
  /// Throws if latency * rate needs more than kCapacity samples in flight (setup).
  SampledChannel(const std::string& name, double rate_Hz, double latency_s)
      : period_s_(1.0 / rate_Hz), latency_s_(latency_s) {
    if (latency_s * rate_Hz + 2 > kCapacity)
      throw std::runtime_error("sensor " + name + ": latency x rate exceeds " + std::to_string(kCapacity) + " samples");
  }

  /// Forget history; the first sample is due at t_s, then every period from there.
  void reset(double t_s) {
    head_ = count_ = 0;
    t0_s_ = next_sample_s_ = t_s;
    n_samples_ = 0;
    has_output_ = false;
  }
  /// Make `value` the current output as if sampled at t_s (used at reset: no gap before the first release).
  void prime(double t_s, const T& value) {
    out_ = Entry{t_s, value};
    has_output_ = true;
  }
  /// True if a sample is due at t_s (caller then computes the value and calls push). The sample
  /// times are t0 + n period, computed from the count (not accumulated), and compared with a
  /// tolerance far below a physics step: rounding can never move a sample to the next step.
  bool due(double t_s) const { return t_s + kTimeTolerance_s >= next_sample_s_; }
  void push(double t_s, const T& value) {
    n_samples_ += static_cast<long>(std::max(1.0, std::floor((t_s - next_sample_s_) / period_s_ + 1e-6) + 1.0));
    next_sample_s_ = t0_s_ + static_cast<double>(n_samples_) * period_s_;
    buf_[(head_ + count_) % kCapacity] = Entry{t_s, value};
    if (count_ < kCapacity) ++count_; else head_ = (head_ + 1) % kCapacity;
  }
  /// Move released samples to the output; call once per physics step after push.
  void release(double t_s) {
    while (count_ > 0 && buf_[head_].t_s + latency_s_ <= t_s + kTimeTolerance_s) {
      out_ = buf_[head_];
      has_output_ = true;
      head_ = (head_ + 1) % kCapacity;
      --count_;
    }
  }
  bool has_output() const { return has_output_; }
  const T& value() const { return out_.value; }
  double stamp_s() const { return out_.t_s; }
  double period_s() const { return period_s_; }

 private:
  struct Entry {
    double t_s = 0.0;
    T value{};
  };
  static constexpr double kTimeTolerance_s = 1e-9;
  std::array<Entry, kCapacity> buf_{};
  Entry out_{};
  int head_ = 0, count_ = 0;
  double period_s_ = 1e-3, latency_s_ = 0.0, next_sample_s_ = 0.0, t0_s_ = 0.0;
  long n_samples_ = 0;
  bool has_output_ = false;
};

}  // namespace strider::plant
