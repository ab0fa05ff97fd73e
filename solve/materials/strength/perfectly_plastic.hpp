#pragma once
// Elastic-perfectly plastic (von Mises): sigma_y = Y, constant.
#include "solve/materials/strength/strength.hpp"

namespace crater::materials {

class PerfectlyPlastic final : public Strength {
 public:
  static constexpr const char* kName = "perfectly_plastic";
  explicit PerfectlyPlastic(double Y) : Y_(Y) {}
  std::string name() const override { return kName; }
  double yield(const YieldState&) const override { return Y_; }
  bool linear(const YieldState&, double& y0, double& h) const override {
    y0 = Y_;
    h = 0.0;
    return true;
  }

  // The closed-form return of a block, vectorised (linear_return.cpp).
  void return_block(const ReturnBlock& b, double G, double dt) const override;

 private:
  double Y_;
};

}  // namespace crater::materials
