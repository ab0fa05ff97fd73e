#pragma once
// What an interface coupling may ask of a material (solve/multimaterial/coupling.hpp):
// the face state along a normal, a ghost state carrying a prescribed traction, the
// mirror image of a state, the state of a body at rest, the shear modulus and the failure
// flag at a state. The coupling never reads component indices or material constants: a
// damage-dependent modulus, a porosity or a new EOS pass through this interface without
// the coupling knowing. States are the physics' primitive vectors (Physics::primitive_names),
// the first four always rho, u, v, p.
//
// Frame: n = (nx, ny) a unit normal pointing out of the material, t = (-ny, nx).
// Tractions are tension positive: sigma = n.sigma.n, tau = t.sigma.n.
#include <memory>

#include "solve/physics/physics.hpp"

namespace crater {

struct FaceState {
  double u = 0, ut = 0;      // normal and tangential velocity
  double sigma = 0, tau = 0; // normal and shear traction (tension positive)
  double Z = 0, Zs = 0;      // longitudinal (rho c_L) and shear (rho c_s) impedance
};

// The end of a normal wave from a material's state (InterfacePhysics::wave): the change of
// normal velocity along the outward normal, and the bulk state behind the wave.
struct WaveEnd {
  double du = 0;   // u* - u along n (a release moves the face outward: du > 0)
  double rho = 0;  // density behind the wave
  double p = 0;    // pressure behind the wave
  double snn = 0;  // normal deviator behind the wave (the traction is -p + snn)
  bool ok = true;  // false: the EOS gave out along the way (the curve is cut there)
};

class InterfacePhysics {
 public:
  virtual ~InterfacePhysics() = default;
  virtual const Physics& physics() const = 0;
  int components() const { return physics().components(); }
  // Number of primitive variables (the length of every state below).
  virtual int primitives() const = 0;

  virtual FaceState face(const double* w, double nx, double ny) const = 0;
  // The state w given the normal velocity un, tangential velocity ut, normal traction
  // sigma and shear traction tau along n; the rest of w (the tangential stress, scalars)
  // kept, the density moved along the material's Hugoniot to the new normal stress.
  virtual void with_traction(const double* w, double nx, double ny, double un, double ut, double sigma,
                             double tau, double* out) const = 0;
  // The material's normal wave curve: the wave that takes the normal traction of w (outward
  // normal n) to sigma. An elastic precursor (longitudinal impedance rho c_L) up to the
  // yield limit of the normal deviator, then the plastic wave with the deviator at yield:
  // on the Rankine-Hugoniot curve through the elastic-limit state in compression, along
  // its release isentrope in expansion. A fluid has only the bulk wave. u* = u + du is the
  // face's normal velocity behind it; the curve rises monotonically with sigma.
  virtual WaveEnd wave(const double* w, double nx, double ny, double sigma) const = 0;
  // The state behind a wave (the ghost of the nonlinear interface problem): w with normal
  // velocity un, tangential velocity ut, shear traction tau, and the wave end's density,
  // pressure and normal deviator (the in-plane tangential and hoop deviators each take
  // minus half its change, as in uniaxial strain), so that the normal traction is sigma.
  virtual void with_wave(const double* w, double nx, double ny, double un, double ut, double sigma,
                         double tau, const WaveEnd& end, double* out) const = 0;
  // The mirror image of w across a plane of normal n: velocities kept, normal and shear
  // traction reversed (a ghost whose traction vanishes midway), density on the Hugoniot.
  virtual void reflected(const double* w, double nx, double ny, double* out) const = 0;
  // A body of this material at rest at its reference state, moving with (u, v) at
  // temperature T (where the state carries one).
  virtual void body_state(double u, double v, double T, double* out) const = 0;
  // Shear modulus at a primitive state (Pa; 0 for a fluid).
  virtual double shear_modulus(const double* w) const = 0;
  // Elastic strain energy per unit volume s:s/(4G) of a conserved state (0 for a fluid).
  virtual double elastic_energy(const double* U) const = 0;
  // True where the material has failed at this primitive state (damage at its critical
  // value); crack growth reads it.
  virtual bool failed(const double* w) const = 0;
};

}  // namespace crater
