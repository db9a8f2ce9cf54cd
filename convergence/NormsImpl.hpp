#pragma once
/// \file NormsImpl.hpp
/// \brief Template definitions of Norms.hpp and the exact accumulator behind the
/// norms. Included only by convergence/instantiate{1,2,3}.cpp and Norms.cpp.

#include <cmath>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "convergence/Norms.hpp"
#include "core/Error.hpp"
#include "parallel/Mpi.hpp"

namespace cesf::convergence::detail {

/// An exact sum of doubles: a fixed-point number with 32-bit limbs (held in 64-bit
/// signed words to absorb carries) spanning the whole double range, from the least
/// subnormal 2^-1074 to beyond 2^1024. Every finite addend is added without
/// rounding, so the sum does not depend on the order of the additions; `value()`
/// rounds it once (correctly, outside the subnormal range). Non-finite addends are
/// kept apart and returned as they are (inf, or NaN). Cheap to add, 576 bytes.
class ExactSum {
 public:
  static constexpr int kLimbs = 72;
  /// Bit 0 of limb 0 weighs 2^-kBias; frexp exponents reach down to -1073.
  static constexpr int kBias = 1126;

  /// The empty sum (0).
  ExactSum() { for (auto& l : limb_) l = 0; }

  /// Adds x exactly (a non-finite x is kept apart).
  void add(double x) {
    if (x == 0.0) return;
    if (!std::isfinite(x)) { special_ += x; return; }
    // Step 1. x = m 2^(e-53) with m an integer, |m| < 2^53 (exact).
    int e = 0;
    const double f = std::frexp(x, &e);
    const std::int64_t m = static_cast<std::int64_t>(std::ldexp(f, 53));
    // Step 2. Shift |m| to its bit position and add its three 32-bit pieces.
    const int s = e - 53 + kBias;
    const int i = s / 32, sh = s % 32;
    const unsigned __int128 v = static_cast<unsigned __int128>(m < 0 ? -m : m) << sh;
    const std::int64_t c[3] = {static_cast<std::int64_t>(v & 0xffffffffu),
                               static_cast<std::int64_t>((v >> 32) & 0xffffffffu),
                               static_cast<std::int64_t>(v >> 64)};
    for (int k = 0; k < 3; ++k) limb_[i + k] += m < 0 ? -c[k] : c[k];
    // Step 3. Each addition moves a limb by < 2^32: normalize well before 2^63.
    if (++pending_ == (1 << 28)) normalize();
  }
  /// x * y added exactly: the rounded product and its fma remainder.
  void addProduct(double x, double y) {
    const double p = x * y;
    if (!std::isfinite(p)) { add(p); return; }
    add(p);
    add(std::fma(x, y, -p));
  }

  /// Adds the sums of every rank of the communicator (exact integer sums, so the
  /// result is independent of the number of ranks). Collective.
  void allReduce() {
    normalize();
    MPI_Allreduce(MPI_IN_PLACE, limb_, kLimbs, MPI_INT64_T, MPI_SUM, mpi::comm());
    MPI_Allreduce(MPI_IN_PLACE, &special_, 1, MPI_DOUBLE, MPI_SUM, mpi::comm());
    normalize();
  }

  /// The sum rounded to the nearest double (inf or NaN when a non-finite value was
  /// added).
  double value() const {
    if (special_ != 0.0 || std::isnan(special_)) return special_;
    ExactSum t(*this);
    t.normalize();
    // Step 1. Work with the magnitude (after normalization the sign is the top limb's).
    const bool neg = t.limb_[kLimbs - 1] < 0;
    if (neg) {
      for (auto& l : t.limb_) l = -l;
      t.normalize();
    }
    int h = kLimbs - 1;
    while (h >= 0 && t.limb_[h] == 0) --h;
    if (h < 0) return 0.0;
    // Step 2. The top three limbs (>= 65 significant bits) plus a sticky bit for
    // anything below them round correctly in one integer-to-double conversion.
    auto at = [&](int j) { return j >= 0 ? static_cast<unsigned __int128>(t.limb_[j]) : 0; };
    unsigned __int128 top = (at(h) << 64) | (at(h - 1) << 32) | at(h - 2);
    for (int j = h - 3; j >= 0; --j)
      if (t.limb_[j] != 0) { top |= 1; break; }
    const double d = std::ldexp(static_cast<double>(top), 32 * (h - 2) - kBias);
    return neg ? -d : d;
  }

 private:
  /// Brings limbs 0..kLimbs-2 into [0, 2^32) (floor carries), the rest into the top.
  void normalize() {
    std::int64_t carry = 0;
    for (int i = 0; i < kLimbs - 1; ++i) {
      const std::int64_t t = limb_[i] + carry;
      carry = t >> 32;  // arithmetic shift: floor division by 2^32
      limb_[i] = t - carry * (std::int64_t(1) << 32);
    }
    limb_[kLimbs - 1] += carry;
    pending_ = 0;
  }

  std::int64_t limb_[kLimbs];
  double special_ = 0.0;
  int pending_ = 0;
};

/// The running sums of the norms: Σ a, Σ a |e|, Σ a e² (a = w V, all exact) and
/// max |e|, with a count of non-finite errors.
struct NormSums {
  ExactSum sumA, sumAbs, sumSq;
  double linf = 0.0;
  long nanCount = 0;
  long occupied = 0;

  /// One occupied cell: weight times volume `a` > 0, error `e`.
  void add(double a, double e) {
    ++occupied;
    if (std::isnan(e)) { ++nanCount; return; }
    const double ae = std::fabs(e);
    sumA.add(a);
    sumAbs.addProduct(a, ae);
    // e² = p + r exactly (fma), then a p and a r are each added exactly.
    const double p = e * e;
    const double r = std::isfinite(p) ? std::fma(e, e, -p) : 0.0;
    sumSq.addProduct(a, p);
    if (r != 0.0) sumSq.addProduct(a, r);
    if (ae > linf) linf = ae;
  }

  /// The norms from the (already reduced) sums.
  ErrorNorms finish() const {
    ErrorNorms n;
    n.volume = sumA.value();
    const double nan = std::nan("");
    if (occupied == 0 || !(n.volume > 0.0)) {
      n.L1 = n.L2 = n.Linf = nan;
      return n;
    }
    if (nanCount > 0) {
      n.L1 = n.L2 = n.Linf = nan;
      return n;
    }
    n.L1 = sumAbs.value() / n.volume;
    n.L2 = std::sqrt(sumSq.value() / n.volume);
    n.Linf = linf;
    return n;
  }
};

/// InputError unless `b` has the layout of `a` (same domain box, boxes and owners).
template <int D>
void requireSameLayout(const LevelData<D>& a, const LevelData<D>& b, const char* what) {
  const auto& la = a.layout();
  const auto& lb = b.layout();
  bool same = la.domain().box() == lb.domain().box() && la.size() == lb.size();
  for (int i = 0; same && i < la.size(); ++i) same = la.box(i) == lb.box(i) && la.owner(i) == lb.owner(i);
  if (!same)
    throw InputError(fmt::format("errorNorms: the {} field has a different box layout from the solution "
                                 "({} boxes vs {}); norms need one layout",
                                 what, lb.size(), la.size()));
}

/// InputError unless 0 <= comp < ncomp.
inline void requireComp(int comp, int ncomp, const char* what) {
  if (comp < 0 || comp >= ncomp)
    throw InputError(fmt::format("errorNorms: {} component {} out of range [0, {})", what, comp, ncomp));
}

}  // namespace cesf::convergence::detail

namespace cesf::convergence {

template <int D>
ErrorNorms errorNorms(const LevelData<D>& u, int comp, const LevelData<D>& ref, int refComp,
                      const LevelData<D>* weight, int weightComp) {
  // Step 1. The fields must share one layout and name existing components.
  detail::requireSameLayout(u, ref, "reference");
  detail::requireComp(comp, u.nComp(), "solution");
  detail::requireComp(refComp, ref.nComp(), "reference");
  if (weight) {
    detail::requireSameLayout(u, *weight, "weight");
    detail::requireComp(weightComp, weight->nComp(), "weight");
  }
  // Step 2. Local exact sums over the valid cells with w > 0.
  const double vol = u.domain().cellVolume();
  detail::NormSums s;
  long badWeights = 0;
  std::string firstBad;
  for (int l = 0; l < u.numLocal(); ++l) {
    const ConstView uv = u[l].view();
    const ConstView rv = ref[l].view();
    const ConstView wv = weight ? (*weight)[l].view() : ConstView{};
    forEachCell(u.validBox(l), [&](int i, int j, int k) {
      const double w = weight ? wv(i, j, k, weightComp) : 1.0;
      if (!(w >= 0.0) || !std::isfinite(w)) {
        if (badWeights++ == 0)
          firstBad = fmt::format("weight {} in cell ({}, {}, {}) of box {}", w, i, j, k, u.globalIndex(l));
        return;
      }
      if (w == 0.0) return;
      s.add(w * vol, uv(i, j, k, comp) - rv(i, j, k, refComp));
    });
  }
  // Step 3. Bad weights are reported on every rank (so no rank waits alone).
  if (mpi::allSumInt(badWeights) > 0)
    throw InputError(fmt::format("errorNorms: weights (volume fractions) must be finite and >= 0{}{}",
                                 firstBad.empty() ? "" : "; found ", firstBad));
  // Step 4. Exact global reductions: independent of boxes and ranks.
  s.sumA.allReduce();
  s.sumAbs.allReduce();
  s.sumSq.allReduce();
  s.occupied = mpi::allSumInt(s.occupied);
  s.nanCount = mpi::allSumInt(s.nanCount);
  s.linf = mpi::allMax(s.linf);
  return s.finish();
}

template <int D>
void averageDown(const LevelData<D>& fine, LevelData<D>& coarse, int ratio) {
  // Step 1. Check that the fine level is the coarse domain refined by `ratio`.
  if (ratio < 1) throw InputError(fmt::format("averageDown: refinement ratio {} must be >= 1", ratio));
  const Box<D> cdom = coarse.domain().box();
  const Box<D> fdom = fine.domain().box();
  if (!(refine(cdom, ratio) == fdom))
    throw InputError(fmt::format("averageDown: the fine domain is not the coarse domain refined by {}", ratio));
  if (fine.nComp() != coarse.nComp())
    throw InputError(fmt::format("averageDown: fine level has {} components, coarse level {}", fine.nComp(),
                                 coarse.nComp()));
  if (fine.layout().numCells() != fdom.numPts())
    throw InputError("averageDown: the fine layout does not cover its domain");
  // Step 2. The whole fine level on every rank (gather, then broadcast).
  FArray<D> all = gatherToRoot(fine, 0);
  if (mpi::size() > 1) {
    if (!mpi::isRoot()) all.define(fdom, fine.nComp());
    MPI_Bcast(all.data(), static_cast<int>(all.size()), MPI_DOUBLE, 0, mpi::comm());
  }
  // Step 3. Each coarse cell: the mean of its ratio^D fine cells, summed as a
  // double-double (Neumaier) and divided with a one-step correction, so the mean is
  // accurate to about an ulp and a constant is reproduced exactly.
  int n = 1;
  for (int d = 0; d < D; ++d) n *= ratio;
  const double dn = n;
  const ConstView fv = all.view();
  IntVect<D> rhi = IntVect<D>::uniform(ratio - 1);
  const Box<D> sub(IntVect<D>::zero(), rhi);
  for (int l = 0; l < coarse.numLocal(); ++l) {
    View cv = coarse[l].view();
    for (int c = 0; c < coarse.nComp(); ++c)
      forEachCell(coarse.validBox(l), [&](int i, int j, int k) {
        double sum = 0.0, comp = 0.0;
        forEachCell(sub, [&](int a, int b, int g) {
          const double x = fv(i * ratio + a, D > 1 ? j * ratio + b : 0, D > 2 ? k * ratio + g : 0, c);
          const double t = sum + x;
          comp += std::fabs(sum) >= std::fabs(x) ? (sum - t) + x : (x - t) + sum;
          sum = t;
        });
        const double q = sum / dn;
        const double res = std::fma(-q, dn, sum) + comp;
        cv(i, j, k, c) = q + res / dn;
      });
  }
}

}  // namespace cesf::convergence
