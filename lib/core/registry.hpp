#pragma once
// Registry<Product>: the one place an extension point's implementations are named.
// Each entry is a name, a one-line description (for help texts and choice lists)
// and a factory that reads its options from Parameters (lib/core/parameters.hpp):
//
//   registry.Add("newmark", "Newmark average acceleration", [](Parameters& p) { ... });
//   auto x = registry.Create("newmark", parameters);
//
// Scene files, the command line, benchmarks and tests read the names from the
// registry, so a new implementation is usable everywhere once registered.
// Names keep their registration order.
//
// Registry<Product, Context...>: factories that need more than their parameters
// (an element resolves the node ids it names) take the Context objects as well,
// passed through Create() (elements/element_registry.hpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/core/parameter_set.hpp"

namespace abut {

template <class Product, class... Context>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Product>(Parameters&, Context&...)>;
  struct Entry {
    std::string name, description;
    Factory factory;
  };

  // `kind` names the products in messages ("law", "integrator", "LCP solver").
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  // Registers `factory` under `name` (non-empty, not yet registered; else InputError).
  void Add(const std::string& name, const std::string& description, Factory factory) {
    if (name.empty()) throw InputError("<api>", kind_ + " name", "\"\"", "a non-empty name");
    if (!factory) throw InputError("<api>", kind_ + " factory", name, "a callable factory");
    if (contains(name)) throw InputError("<api>", kind_ + " name", name, "a name not registered yet");
    entries_.push_back({name, description, std::move(factory)});
  }
  void Add(const std::string& name, Factory factory) { Add(name, "", std::move(factory)); }

  [[nodiscard]] bool contains(const std::string& name) const { return find(name) != nullptr; }
  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : entries_) n.push_back(e.name);
    return n;
  }
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] const std::string& kind() const { return kind_; }
  // "a, b, c": the names for messages and help texts.
  [[nodiscard]] std::string list() const {
    std::string s;
    for (const auto& e : entries_) s += (s.empty() ? "" : ", ") + e.name;
    return s;
  }

  // Creates `name` from `params`: an unknown name is InputError on field `name_field`
  // (default params.prefix() + "type"); parameters the factory did not read are
  // InputError on their field.
  [[nodiscard]] std::unique_ptr<Product> Create(const std::string& name, Parameters& params,
                                                const std::string& name_field = "") const
    requires(sizeof...(Context) == 0)
  {
    return make(name, params, name_field);
  }
  // The same from stored parameters (read through a copy, which names the product).
  [[nodiscard]] std::unique_ptr<Product> Create(const std::string& name, const ParameterSet& params = ParameterSet(),
                                                const std::string& name_field = "") const
    requires(sizeof...(Context) == 0)
  {
    ParameterSet p = params.forOwner(kind_ + " '" + name + "'");
    return make(name, p, name_field);
  }
  // With the factories' context.
  [[nodiscard]] std::unique_ptr<Product> Create(const std::string& name, Parameters& params,
                                                Context&... context) const
    requires(sizeof...(Context) > 0)
  {
    return make(name, params, "", context...);
  }

 private:
  std::unique_ptr<Product> make(const std::string& name, Parameters& params, const std::string& name_field,
                                Context&... context) const {
    const Entry* e = find(name);
    if (e == nullptr)
      throw InputError(params.source(), name_field.empty() ? params.prefix() + "type" : name_field, name,
                       "a registered " + kind_ + ": " + list());
    std::unique_ptr<Product> product = e->factory(params, context...);
    ABUT_ASSERT(product != nullptr, "the factory of {} '{}' returned null", kind_, name);
    params.RejectUnread();
    return product;
  }
  const Entry* find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace abut
