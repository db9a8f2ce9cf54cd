#pragma once
/// \file InterfaceRiemann.hpp
/// \brief The interface Riemann problems of §5.3: two phases (fluid, solid, vacuum or a
/// rigid wall) on either side of a material interface, posed along its normal in the
/// frame of eq. (125), joined by the compatibility conditions of eqs. (127)–(132).
///
/// References:
///  - G. H. Miller, P. Colella, J. Comput. Phys. 183 (2002) 26-82, §5.3.2–5.3.3: the
///    conditions (127)–(132), the solid's one-sided linearized solution (140)–(142), the
///    fluid's Rankine–Hugoniot curve (143) and the solid–fluid iteration (144)–(148).
///  - P. Colella, H. M. Glaz, J. Comput. Phys. 59 (1985) 264-289: the fluid's two-shock
///    curve (here on the local stiffened gas of fluid/riemann/ColellaGlaz.hpp).
///
/// Frame and signs. Component 0 is along n, which points from the left side to the
/// right. Each side's waves leave the interface: the left solid's "−" family and the
/// right solid's "+" family (eq. 140), the left fluid's u − c and the right fluid's
/// u + c wave. With s = +1 on the left and −1 on the right, a side's star state satisfies
///  - solid (eqs. 140–142, LinearStick.hpp): v* = v + s Z⁻¹ (t* − t), Z = ρ X Λ Xᵀ its
///    impedance tensor, t = σ e_n its traction;
///  - fluid (eq. 143): v*_n = v_n − s (P* − P)/W(P*), the tangential velocity unchanged,
///    t* = −P* e_n;
///  - vacuum: t* = 0; rigid wall: v*_n = the wall's velocity.
/// Starred densities: a solid's from the ρ row of eq. (138), ρ* = ρ(1 − (X_ac c)_n); a
/// fluid's from eq. (143), ρ* = W²/(W²/ρ − (P* − P)), or on the isentrope for a release
/// to vacuum.
///
/// Each pair (Step 2 of solveInterface):
///  - solid–vacuum (127), fluid–vacuum (128): t* = 0. For the fluid the release to P* = 0
///    is a rarefaction of finite strength, not a small jump: the rarefaction-shock
///    approximation would give v*_n = v_n + s·c·√(2/(γ(γ − 1))), 0.38 of the escape
///    speed 2c/(γ − 1) of an ideal gas with γ = 1.4; the isentrope of the local stiffened
///    gas is used instead, v*_n = v_n + s·2(c − c*)/(γ̂ − 1) (exact for the ideal and the
///    stiffened gas);
///  - solid–fluid (129): one equation in P*, v_n,S(P*) = v_n,F(P*), the solid side linear
///    in P* (eq. 142, t* = −P* e_n) and the fluid's monotone (143). The paper iterates on
///    v* by Newton with a secant inner solve for P* (eqs. 144–148); the same root is found
///    here by Newton on P* with the fluid curve's exact derivative (the two-shock curve of
///    the local stiffened gas has one): f(P*) is strictly monotone, so the root is unique
///    when it exists. If even P* at the fluid's cavitation floor leaves the solid moving
///    away faster than the fluid, the sides separate (each then faces vacuum);
///  - fluid–fluid (130): the Colella–Glaz two-shock iteration, with the same separation;
///  - solid–solid stick (132): stickStar (LinearStick.hpp), which sustains tension;
///  - solid–solid slip (131): t* = σ* e_n on both sides (no shear), one linear equation
///    for σ*; a slip contact that would carry tension (σ* > 0) separates;
///  - rigid wall (v_n = w, with no shear: a slip wall; the paper gives v_n = 0 for a gas):
///    a solid has one linear equation for σ*, a fluid one monotone equation for P*; the
///    wall cannot pull, so a side that would need tension (σ* > 0, or P* below the
///    floor) separates from it.
///
/// Failure: a fluid or solid side that is not admissible (ρ ≤ 0, ρc² ≤ 0, an acoustic
/// speed ≤ 0), two vacuum or wall sides, or an iteration that does not converge in
/// kInterfaceMaxIterations stops with a RunError naming both sides.

#include <string>

#include "core/Real.hpp"
#include "fluid/FluidVars.hpp"
#include "materials/Tensor.hpp"
#include "solid/riemann/LinearStick.hpp"

namespace cesf::coupling {

using materials::Mat3;
using materials::Vec3;

/// What is on one side of an interface.
enum class SideKind { Fluid, Solid, Vacuum, Rigid };

/// One side of an interface problem, in the frame of eq. (125) (component 0 along n):
/// the solid's acoustic side (ρ, v, traction σe_n, λ_ac and X_ac of eq. 139), used by
/// every kind for ρ, v and the traction (a fluid's is (−P, 0, 0); a rigid wall's
/// velocity is v, component 0 used), and the fluid's thermodynamics.
struct InterfaceSide : solid::AcousticSide {
  SideKind kind = SideKind::Vacuum;
  Real rhoe = 0;                ///< ρ𝓔 (fluid)
  Real ks = 0;                  ///< ρc² (fluid)

  /// The fluid's pressure −t(0).
  Real pressure() const { return -t(0); }
};

/// A fluid side from a face state (un, ut1, ut2 as the frame's components).
InterfaceSide fluidSide(const fluid::FaceState& s);
/// A solid side from its acoustic side in the frame (LinearStick.hpp).
InterfaceSide solidSide(const solid::AcousticSide& s);
/// A vacuum side.
InterfaceSide vacuumSide();
/// A rigid wall moving with normal velocity w.
InterfaceSide rigidSide(Real w = 0);

/// Contact of two solids.
enum class SolidContact { Stick, Slip };

/// The interface state: the common normal velocity and traction, each side's velocity
/// (their tangential components may differ: slip, fluids), the solid sides' wave
/// amplitudes (eq. 141; zero for other sides).
struct InterfaceStar {
  Real vn = 0;               ///< v*_n (the material side's, when the other is vacuum)
  Vec3 t = Vec3::Zero();     ///< σ* e_n, single valued (zero when separated)
  Vec3 vL = Vec3::Zero();    ///< the left side's star velocity
  Vec3 vR = Vec3::Zero();    ///< the right side's star velocity
  Vec3 cL = Vec3::Zero();    ///< left solid: amplitudes of its "−" waves, c = Λ⁻¹Xᵀ(v*_L − v_L)
  Vec3 cR = Vec3::Zero();    ///< right solid: amplitudes of its "+" waves, c = Λ⁻¹Xᵀ(v_R − v*_R)
  Real rhoL = 0;             ///< the left side's starred density (0 for vacuum and walls)
  Real rhoR = 0;             ///< the right side's
  bool separated = false;    ///< the sides came apart (each faces vacuum)
  int iterations = 0;        ///< Newton steps (solid–fluid, fluid–fluid, fluid–wall)
};

/// The iteration cap of the interface iterations.
inline constexpr int kInterfaceMaxIterations = 50;
/// Their tolerance: |ΔP*| ≤ 1e-12 of the pressure scale (the sides' |P|, ρc² and
/// impedance-weighted velocity jump): round-off of the curves, far below their own
/// (two-shock, linearization) error.
inline constexpr Real kInterfaceTolerance = 1e-12;

/// The interface Riemann problem between L and R (see the file comment).
InterfaceStar solveInterface(const InterfaceSide& L, const InterfaceSide& R,
                             SolidContact contact = SolidContact::Stick);

/// The interface velocity of eq. (153a) in the frame: v*_n, and the tangential star
/// velocities of the two sides averaged with their starred densities (the material
/// side's alone when the other is vacuum or a wall; a gas expanded to zero density into
/// vacuum: the mean of vL and vR, both the gas's). LogicError when the sides have
/// separated: each then has its own front, moving with vL and vR.
Vec3 interfaceVelocity(const InterfaceStar& s);

/// The two sides' star velocities averaged with their starred densities (equal weights
/// when both are 0: a gas expanded to zero density into vacuum, whose vL and vR are then
/// both the gas's). Its tangential part is eq. (153a)'s; for separated sides, the
/// coupled step moves the cell's interface with all of it.
Vec3 massWeightedVelocity(const InterfaceStar& s);

/// A side in words, for diagnoses.
std::string describe(const InterfaceSide& s);

}  // namespace cesf::coupling
