// Must NOT compile: a Physics without its face-flux row kernel is rejected by the
// driver's constraint, and the compiler's message names hydro::GodunovPhysics (the
// ctest `hydro_concept_compile_fail` checks both).
#include "hydro/UnsplitGodunovImpl.hpp"
#include "../unit/hydro_mock_physics.hpp"

struct MissingFluxRow : hydrotest::PassiveAdvection {
  void fluxRow() = delete;
};

template class cesf::hydro::UnsplitGodunov<2, MissingFluxRow>;
