// Turns the runtime slot names of a ContactModelSpec into a compile-time ContactModel and calls
// make(Model{}) with it. Each slot's alternatives are listed once here; the combinations are
// instantiated by the compiler, not written by hand.
#pragma once

#include <variant>

#include "dem/contact_model_spec.h"
#include "dem/contact_models.h"

namespace tillage::dem::detail {

using NormalChoice = std::variant<HertzNormal>;
using CohesionChoice = std::variant<NoCohesion, JkrCohesion>;
using DampingChoice = std::variant<NoDamping, HertzMindlinDamping>;
using TangentialChoice = std::variant<NoTangential, MindlinTangential>;
using RollingChoice = std::variant<NoRolling, ConstantTorqueRolling, EpsdRolling>;

template <class Variant, size_t I = 0>
Variant choose(const std::string& name) {
  if constexpr (I < std::variant_size_v<Variant>) {
    using Alt = std::variant_alternative_t<I, Variant>;
    if (name == Alt::kName) return Variant(std::in_place_index<I>);
    return choose<Variant, I + 1>(name);
  } else {
    throw ConfigError("unknown contact model '" + name + "'");
  }
}

template <class Variant, size_t I = 0>
void names_of(std::vector<std::string>& out) {
  if constexpr (I < std::variant_size_v<Variant>) {
    out.push_back(std::variant_alternative_t<I, Variant>::kName);
    names_of<Variant, I + 1>(out);
  }
}

template <class Make>
auto dispatch_model(const ContactModelSpec& spec, Make&& make) {
  spec.validate();
  return std::visit(
      [&](auto n, auto c, auto d, auto t, auto r) {
        return make(ContactModel<decltype(n), decltype(c), decltype(d), decltype(t), decltype(r)>{});
      },
      choose<NormalChoice>(spec.normal), choose<CohesionChoice>(spec.cohesion), choose<DampingChoice>(spec.damping),
      choose<TangentialChoice>(spec.tangential), choose<RollingChoice>(spec.rolling));
}

}  // namespace tillage::dem::detail
