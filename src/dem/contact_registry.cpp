// What the registry's slot lists say about a scene's contact model, at run time.
#include "dem/contact_registry.h"

#include <algorithm>
#include <sstream>

namespace tillage::dem {

const std::vector<ParameterSpec>& registered_parameters() {
  static const std::vector<ParameterSpec> all = [] {
    std::vector<ParameterSpec> out;
    auto add = [&out](const ParameterSpec& s) {
      for (const ParameterSpec& known : out) {
        if (std::string(known.key) != s.key) continue;
        // Two sub-models reading one key must mean the same thing by it.
        if (known.default_value != s.default_value || known.min != s.min || known.max != s.max || known.required != s.required)
          throw std::logic_error(std::string("contact sub-models disagree on parameter '") + s.key + "'");
        return;
      }
      out.push_back(s);
    };
    detail::for_each_slot([&](const char*, auto choice) {
      auto each = [&](auto model) {
        for (const ParameterSpec& s : decltype(model)::kParameters) add(s);
      };
      detail::for_each_alternative<decltype(choice)>(each);
    });
    return out;
  }();
  return all;
}

std::vector<std::string> allowed_models(const std::string& slot) {
  std::vector<std::string> out, slots;
  bool found = false;
  detail::for_each_slot([&](const char* name, auto choice) {
    slots.push_back(name);
    if (slot != name) return;
    found = true;
    auto each = [&](auto model) { out.push_back(decltype(model)::kName); };
    detail::for_each_alternative<decltype(choice)>(each);
  });
  if (!found) {
    std::string list;
    for (const auto& s : slots) list += (list.empty() ? "" : ", ") + s;
    throw ConfigError("unknown contact model slot '" + slot + "'; slots: " + list);
  }
  return out;
}

void ContactModelSpec::validate() const {
  auto check = [](const std::string& slot, const std::string& value) {
    const auto allowed = allowed_models(slot);
    for (const auto& a : allowed)
      if (a == value) return;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw ConfigError("contact_model." + slot + " = '" + value + "' is not a known model; allowed: " + list);
  };
  check("normal", normal);
  check("cohesion", cohesion);
  check("damping", damping);
  check("tangential", tangential);
  check("rolling", rolling);
}

int ContactModelSpec::history_stride() const {
  return detail::dispatch_model(*this, [](auto model) { return decltype(model)::kHistory; });
}

std::vector<double> ContactModelSpec::history_swap_sign() const {
  return detail::dispatch_model(*this, [](auto model) {
    const auto s = decltype(model)::history_swap_sign();
    return std::vector<double>(s.begin(), s.end());
  });
}

bool ContactModelSpec::reaches_beyond_contact() const {
  return detail::dispatch_model(*this, [](auto model) { return decltype(model)::kReachesBeyondContact; });
}

std::string ContactModelSpec::describe() const {
  std::ostringstream s;
  s << "normal=" << normal << " cohesion=" << cohesion << " damping=" << damping << " tangential=" << tangential
    << " rolling=" << rolling;
  return s.str();
}

double pair_reach(const ContactModelSpec& spec, const MaterialTable& materials, int a, int b, double r_eff) {
  return detail::dispatch_model(spec, [&](auto model) {
    using Model = decltype(model);
    return Model::reach(materials.coefficients<Model>(a, b), r_eff);
  });
}

double interaction_range(const ContactModelSpec& spec, const MaterialTable& materials, double r_max) {
  return detail::dispatch_model(spec, [&](auto model) {
    using Model = decltype(model);
    double range = 0.0;
    if constexpr (Model::kReachesBeyondContact)
      for (const auto& c : materials.coefficient_table<Model>()) range = std::max(range, Model::reach(c, r_max));
    return range;
  });
}

}  // namespace tillage::dem
