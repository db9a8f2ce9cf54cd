#include "advection/ScalarAdvection.hpp"

#include "core/Error.hpp"

namespace cesf::advection {

Scheme parseScheme(const std::string& s) {
  if (s == "upwind" || s == "donor-cell") return Scheme::Upwind;
  if (s == "ctu") return Scheme::CTU;
  throw InputError("unknown advection scheme \"" + s + "\": allowed upwind (donor-cell), ctu");
}

Limiter parseLimiter(const std::string& s) {
  if (s == "van-leer" || s == "vanleer") return Limiter::VanLeer;
  if (s == "none") return Limiter::None;
  throw InputError("unknown slope limiter \"" + s + "\": allowed van-leer, none");
}

const char* toString(Scheme s) { return s == Scheme::CTU ? "ctu" : "upwind"; }
const char* toString(Limiter l) { return l == Limiter::VanLeer ? "van-leer" : "none"; }

Real stabilityLimit(Scheme, int) { return 1; }

}  // namespace cesf::advection
