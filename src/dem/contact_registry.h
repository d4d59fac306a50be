// The registry of contact sub-models: the alternatives of each slot, by name, listed once here.
// Everything that depends on which sub-models exist comes from these lists: the names a scene may
// give per slot, the interaction parameters a scene may give per material pair, the history
// layout and its swap signs, the cohesive reach, and the compile-time ContactModel a force engine
// is instantiated for (dispatch_model turns the runtime names of a ContactModelSpec into it).
#pragma once

#include <variant>

#include "dem/contact_model_spec.h"
#include "dem/cohesion_sjkr.h"
#include "dem/contact_models.h"

namespace tillage::dem::detail {

using NormalChoice = std::variant<HertzNormal>;
using CohesionChoice = std::variant<NoCohesion, JkrCohesion, SjkrCohesion>;
using DampingChoice = std::variant<NoDamping, HertzMindlinDamping>;
using TangentialChoice = std::variant<NoTangential, MindlinTangential>;
using RollingChoice = std::variant<NoRolling, ConstantTorqueRolling, EpsdRolling>;

// Calls f(slot name, Choice{}) for every slot, in evaluation order.
template <class F>
void for_each_slot(F&& f) {
  f("normal", NormalChoice{});
  f("cohesion", CohesionChoice{});
  f("damping", DampingChoice{});
  f("tangential", TangentialChoice{});
  f("rolling", RollingChoice{});
}

// Calls f(Alternative{}) for every alternative of one slot's Choice.
template <class Variant, size_t I = 0, class F>
void for_each_alternative(F& f) {
  if constexpr (I < std::variant_size_v<Variant>) {
    f(std::variant_alternative_t<I, Variant>{});
    for_each_alternative<Variant, I + 1>(f);
  }
}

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
