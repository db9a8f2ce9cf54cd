#pragma once
/// \file ModuleSchemas.hpp
/// \brief Registers the deck sections of the physics modules with the global schema.

namespace cesf::app {

/// Adds every module's deck sections ([[material]], [riemann], …) to io::globalSchema().
/// Called once by each executable before it reads a deck; calling it again does nothing.
/// (Explicit rather than static registrars: cesf_lib is a static library, and the linker
/// would drop a registrar that nothing references.)
void registerModuleSchemas();

}  // namespace cesf::app
