/// \file FluidPhysics.cpp
/// \brief The per-state operations of FluidPhysics: q → U, the corrected traced state
/// (eqs. 56, 58, 59–62) and the face flux.

#include "fluid/FluidPhysics.hpp"

#include <cmath>

namespace cesf::fluid {

FluidPhysics::FluidPhysics(std::shared_ptr<const materials::FluidEos> eos, FluidOptions opt)
    : eos_(std::move(eos)), opt_(opt) {}

void FluidPhysics::primToCons(const Real* q, Real* U) const {
  const Real rho = q[QRHO];
  U[URHO] = rho;
  U[UMX] = rho * q[QU];
  U[UMY] = rho * q[QV];
  U[UMZ] = rho * q[QW];
  // E = 𝓔 + ½v·v + Q (eq. 92), per unit volume.
  U[UENER] = q[QREINT] + 0.5 * rho * (q[QU] * q[QU] + q[QV] * q[QV] + q[QW] * q[QW]) + rho * q[QQ];
  U[URHOQ] = rho * q[QQ];
}

void FluidPhysics::correct(const Real* q, const Real* a, const Real* dU, Real* qo) const {
  Real U[kNumCons];
  primToCons(q, U);
  for (int n = 0; n < kNumCons; ++n) U[n] += dU[n];
  const Real rho = U[URHO];
  if (!(rho > 0)) {  // safeguard: keep the traced state
    for (int n = 0; n < kNumPrim; ++n) qo[n] = q[n];
    return;
  }
  const Real inv = 1.0 / rho;
  const Real u = U[UMX] * inv, v = U[UMY] * inv, w = U[UMZ] * inv, Q = U[URHOQ] * inv;
  const Real rhoe = U[UENER] - 0.5 * rho * (u * u + v * v + w * w) - U[URHOQ];
  // Eqs. (61)–(62): P' = P + P_𝓔 (𝓔' − 𝓔) + P_ρ𝓔 ((ρ𝓔)' − ρ𝓔), derivatives of the cell at tⁿ.
  const Real e0 = q[QREINT] / q[QRHO], e1 = rhoe * inv;
  const Real p = q[QPRES] + a[APE] * (e1 - e0) + a[APRE] * (rhoe - q[QREINT]);
  if (!(p > 0) || !(rhoe > 0)) {
    for (int n = 0; n < kNumPrim; ++n) qo[n] = q[n];
    return;
  }
  qo[QRHO] = rho;
  qo[QU] = u;
  qo[QV] = v;
  qo[QW] = w;
  qo[QREINT] = rhoe;
  qo[QPRES] = p;
  qo[QQ] = Q;
}

void FluidPhysics::flux(int d, const Real* qL, const Real* aL, const Real* qR, const Real* aR, Real* F) const {
  // Step 1. The two states in the face frame: normal d, tangential d+1, d+2 (cyclic).
  const int t1 = (d + 1) % 3, t2 = (d + 2) % 3;
  auto faceState = [&](const Real* q, const Real* a) {
    FaceState s;
    s.rho = q[QRHO];
    s.un = q[QU + d];
    s.ut1 = q[QU + t1];
    s.ut2 = q[QU + t2];
    s.rhoe = q[QREINT];
    s.p = q[QPRES];
    s.Q = q[QQ];
    s.ks = a[AG1] * q[QPRES];  // ρc² ≈ Γ₁ P at the traced pressure
    return s;
  };
  const FaceState L = faceState(qL, aL), R = faceState(qR, aR);
  // Step 2. The Riemann solve and the flux back in the global frame.
  const FaceFlux f = solveFace(opt_.riemann, L, R);
  F[URHO] = f.f[0];
  F[UMX + d] = f.f[1];
  F[UMX + t1] = f.f[2];
  F[UMX + t2] = f.f[3];
  F[UENER] = f.f[4];
  F[URHOQ] = f.f[5];
}

}  // namespace cesf::fluid
