#pragma once
/// \file SolidCurve.hpp
/// \brief The right-facing longitudinal wave curve of the elastic-plastic solid of §5.2.2
/// (eqs. 93–122) in uniaxial strain along x, and complete solid point states.
///
/// Modelling choices (why; what is an approximation) — see also the solid section of docs/reference.md:
///
/// 1. Uniaxial strain about a transversely isotropic state. The undisturbed state must
///    have g and Fᵖ diagonal, g₂₂ = g₃₃, Fᵖ₂₂ = Fᵖ₃₃ (to 1e-12 relative; round-off
///    off-diagonals are dropped in the wave states) and zero shear stress (which follows).
///    Longitudinal waves then change only g₁₁ (ρ = ρ₀ det g, eq. 96), 𝓔, u, Fᵖ and κ; g₂₂,
///    g₃₃ and the tangential velocity are continuous (their x-fluxes are zero, eq. 93) and
///    no shear wave is excited. With g₂₂ ≠ g₃₃ the plastic flow direction would rotate in
///    the transverse plane and a plastic shock's end state would not be fixed by f = 0
///    alone; none of the paper's problems needs that case, so it is an InputError.
/// 2. In this restriction σ is diagonal, σ_yy = σ_zz, sqrt(3/2)‖dev σ‖ = |σ_xx − σ_yy| and
///    the flow direction of eq. (119a) is N ∝ ±diag(2, −1, −1): plastic flow only moves
///    Fᵖ along diag(e^{Δπ}, e^{−Δπ/2}, e^{−Δπ/2}) (det Fᵖ = 1 exactly), dζ = sqrt(3/2)|dΔπ|
///    and dκ = (ρ₀/ρ)|dΔπ| (eq. 119b). The yield surface (eq. 118) is then one scalar
///    equation, solved to round-off.
/// 3. Wave order. The stress moving away from σ_ahead: compression (σ* < σ_ahead) gives
///    shocks, tension gives rarefactions (the elastic and plastic branches are assumed
///    genuinely nonlinear; the rarefaction tables check it, RunError otherwise, since
///    composite waves are not implemented). An elastic wave takes the state to the yield
///    surface on the side the stress moves to — from a state yielded on the other side
///    this crosses the whole elastic range (reverse yield) — and a plastic wave continues.
/// 4. Elastic shock: Fᵖ and κ unchanged (their jump conditions are m[Fᵖ] = m[κ] = 0), mass,
///    momentum and energy Rankine–Hugoniot with the full energy of eq. (107); solved to
///    round-off (σ is affine in 𝓔 at fixed g, Fᵖ, κ).
/// 5. Plastic shock: the rate-independent model does not say how Fᵖ and κ evolve inside a
///    shock's structure, so a path is chosen: a straight path in ln Fᵖ (fixed N) and
///    κ_b = κ_a + (ρ₀/ρ_b)|Δπ|, i.e. eq. (119b) with ρ₀/ρ taken at the end state. This is
///    exactly the model's closest-point return (eq. 120, `plasticReturn`) of the elastic
///    trial state (g_b, Fᵖ_a, κ_a), so the behind state is what one elastic predictor and
///    one return would give. Another path (e.g. ρ₀/ρ averaged through the shock) changes κ_b
///    by ≈ ½(Δρ/ρ)Δκ — 3 % of Δκ, 1.5e-4 GPa of flow stress, for a 10 GPa copper shock.
///    The behind state lies on f = 0 (1e-12 relative) with det Fᵖ = 1.
/// 6. Two-wave structure: elastic precursor to the yield point (the HEL state P), then a
///    plastic shock from P. When that plastic shock would run faster than the precursor
///    (σ* below `overdriveStress()`), a single plastic shock from the undisturbed state
///    (overdriven); the two constructions coincide at the threshold, so u*(σ*) is
///    continuous there.
/// 7. Rarefactions are integrated exactly (no rarefaction-shock approximation): the
///    right-facing simple-wave relation du = −dσ_xx/(ρc) = c d ln ρ, with d𝓔 = σ_xx dτ.
///    Elastic: isentropic at fixed Fᵖ, κ, c² = 𝒜_xx,xx/ρ (eqs. 135, 139). Plastic: f = 0
///    held by the consistency condition (eq. 120), Fᵖ, κ by eq. (119), the plastic work
///    raising the entropy by ρT dS = σ_Y |dΔπ|, and c² = −(1/ρ) dσ_xx/d ln ρ along that
///    path. Tables in ln ρ (spacing 1e-3) from the adaptive rk8pd driver (rel. tol. 1e-13),
///    cubic Hermite between nodes using the ODE's own derivative (measured against a 10×
///    finer table: ≤ 1e-13 relative in u, κ, 𝓔 away from the tensile limit); `fan(ξ)`
///    inverts ξ = u + c by Brent on that interpolant (≈25 µs per call).
/// 8. Tensile limit: the tension branch is followed to where c² = 0 (dσ_xx/dρ = 0, loss of
///    hyperbolicity; σ_xx peaks there); `maxNormalStress()` is that σ_xx. Beyond it
///    `velocity` and `fan` throw InputError. Near that point u(ρ) has a square-root
///    singularity and the interpolation is less accurate (≈2e-11 in the last interval).
/// 9. Energy convention of the materials library: 𝓔_h(ρ₀) = 0 (reading notes).
///
/// The ahead state is completed (σ, T) from the model; it must lie inside or on
/// (f ≤ 1e-10 σ_Y) the yield surface and have ρ = ρ₀ det g. Every state of the fan
/// carries ahead().material, its tangential velocity and g₂₂, g₃₃. The branches are built
/// on first use (the tension table to the tensile limit costs ≈40 ms): a SolidCurve is
/// not safe to share between threads; fans keep their tables alive after the curve dies.

#include <memory>

#include "PointState.hpp"
#include "WaveCurve.hpp"
#include "materials/SolidParams.hpp"

namespace cesf::reference {

namespace solid {
class Uniaxial;
class RarefactionLeg;
}  // namespace solid

/// A complete solid point state: ρ = ρ₀ det g (eq. 96), σ (eq. 101) and T (eq. 122) from
/// the model, Q = 0. InputError naming the value for non-finite input, det g ≤ 0,
/// |det Fᵖ − 1| > 1e-12, κ < 0, or an energy below the cold curve (T ≤ 0).
PointState solidState(const materials::SolidParams& p, const Vec3& v, const Mat3& g, const Mat3& Fp,
                      Real kappa, Real e, int material = 0);

/// As solidState with 𝓔 such that 𝓔_t = 0: 𝓔 = 𝓔_h + 𝓔_s + 𝓔_w (eq. 121; Tables II–III).
PointState solidStateZeroThermal(const materials::SolidParams& p, const Vec3& v, const Mat3& g,
                                 const Mat3& Fp, Real kappa, int material = 0);

/// Right-facing longitudinal waves of the solid of §5.2.2 in uniaxial strain along x
/// (elastic/plastic shocks and rarefactions; see the file comment for the choices).
class SolidCurve final : public RightWaveCurve {
 public:
  /// The curve from the undisturbed state `ahead` (validated, InputError otherwise).
  SolidCurve(const materials::SolidParams& p, const PointState& ahead);
  /// Releases the curve (fans already returned keep their tables).
  ~SolidCurve() override;

  /// The undisturbed state, completed (σ, T) from the model.
  const PointState& ahead() const override;
  /// u*(σ*): shocks for σ* < σ_ahead, rarefactions for σ* > σ_ahead (InputError beyond
  /// maxNormalStress() or for a non-finite σ*).
  Real velocity(Real sigmaStar) const override;
  /// σ_xx where the tension branch loses hyperbolicity (c = 0).
  Real maxNormalStress() const override;
  /// The waves (contact outward) and segments on [u*, +∞) for σ*.
  SideFan fan(Real sigmaStar) const override;

  /// σ_xx at the end of the compressive elastic precursor (the HEL state), or σ_ahead
  /// when the ahead state is already on the compressive side of the yield surface.
  Real compressiveYieldStress() const;
  /// σ_xx where the tension branch reaches the yield surface (σ_ahead if already there).
  Real tensileYieldStress() const;
  /// σ* below which a single (overdriven) plastic shock replaces precursor + plastic
  /// shock; equal to compressiveYieldStress() when the plastic shock is always faster.
  Real overdriveStress() const;

 private:
  struct Compression;
  struct Tension;
  struct Structure;
  const Compression& compression() const;
  const Tension& tension() const;
  Structure structure(Real sigmaStar) const;

  std::shared_ptr<const solid::Uniaxial> ux_;
  mutable std::shared_ptr<const Compression> comp_;  // built on first use
  mutable std::shared_ptr<const Tension> tens_;      // built on first use
};

}  // namespace cesf::reference
