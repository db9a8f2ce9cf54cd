#pragma once
/// \file DeckSchema.hpp
/// \brief Reusable pieces of the cesf deck schema, for modules that register their
/// own sections (see Schema.hpp).

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "io/Schema.hpp"

namespace cesf::io {

/// The spec of a shape table (`type` = half-space, box, sphere, cylinder, union,
/// intersection, difference). Use it for any key that holds a region of space, e.g.
/// `KeySpec::table("shape", shapeSpec(), "where the material is")`.
std::shared_ptr<TableSpec> shapeSpec();

/// A ValueCheck function: the string is an identifier ([A-Za-z_][A-Za-z0-9_]*).
std::string checkIdentifier(const toml::node& n);

/// A ValueCheck function: the numeric array is not all zeros.
std::string checkNonZeroVector(const toml::node& n);

/// The "regions" variant of a phase's init table: a background state and an array
/// `region` of shapes, each with its own state, applied in order over the background
/// (conserved variables mixed by volume fraction in cut cells). `addState(table)` adds
/// the keys of one state to a Variant or a TableSpec.
template <class AddState>
void addRegionsVariant(TableSpec& init, AddState&& addState) {
  Variant& r = init.addVariant("regions", "A background state, overwritten inside each region's shape "
                                          "(conserved variables mixed by volume fraction in cut cells).");
  addState(r);
  auto reg = TableSpec::make("A region of the initial state.");
  reg->add(KeySpec::table("shape", shapeSpec(), "where the state applies").required());
  addState(*reg);
  r.add(KeySpec::tables("region", reg, "regions applied in order over the background"));
}

/// The `model` of the [[material]] named `name`; nullopt when no material has that name.
std::optional<std::string> materialModel(RuleContext& c, const std::string& name);

/// The rule body of a single-phase section `phase` ("fluid", "solid") whose material
/// `<phase>.material` must exist and be accepted by `modelOk(model)` (else the error
/// `<phase>.material = "name" <wrongKind>`), and whose riemann init needs [riemann] with
/// that material on both sides (`hint` is appended to a side's error).
void checkSinglePhaseMaterial(RuleContext& c, const std::string& phase,
                              const std::function<bool(const std::string&)>& modelOk,
                              const std::function<std::string(const std::string& model)>& wrongKind,
                              const std::string& hint = "");

/// Allows run.physics = `physics` and adds the rule that such a deck has a [`physics`]
/// section.
void addPhysicsSection(Schema& s, const std::string& physics);

/// Rule helper: the vector key `key` (at most 3 components, e.g. a normal or a
/// wavevector), if given, is not zero and has no component beyond run.dim.
void checkVectorInGrid(RuleContext& c, const std::string& key);

}  // namespace cesf::io
