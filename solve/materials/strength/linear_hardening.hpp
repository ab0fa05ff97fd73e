#pragma once
// Linear isotropic hardening (the Arne tool-steel projectile, paper text):
// sigma_y = sigma_0 + E_p eps_p with the plastic modulus E_p = E E_t / (E - E_t) from the
// tangent modulus E_t of the uniaxial stress-strain curve.
#include "solve/materials/strength/strength.hpp"

namespace crater::materials {

class LinearHardening final : public Strength {
 public:
  static constexpr const char* kName = "linear_hardening";
  LinearHardening(double sigma0, double plastic_modulus) : s0_(sigma0), h_(plastic_modulus) {}
  static double plastic_modulus(double E, double Et) { return E * Et / (E - Et); }
  std::string name() const override { return kName; }
  double yield(const YieldState& s) const override { return s0_ + h_ * s.eps_p; }
  bool uses_plastic_strain() const override { return true; }
  bool linear(const YieldState& s, double& y0, double& h) const override {
    y0 = yield(s);
    h = h_;
    return true;
  }
  // The closed-form return of a block, vectorised (linear_return.cpp).
  void return_block(const ReturnBlock& b, double G, double dt) const override;
  double modulus() const { return h_; }

 private:
  double s0_, h_;
};

}  // namespace crater::materials
