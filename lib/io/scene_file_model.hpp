#pragma once
// The model part of a scene file (lib/io/scene_file.hpp, docs/scene-format.md):
// "sections" and "structures" (nodes, the elements of every registered kind --
// elements/element_registry.hpp: frames, springs, masses, ... --, slabs, per-
// structure damping) into Scene::domain, and the damping models. Used by
// lib/io/scene_file.cpp; not a public entry point.
#include <map>
#include <set>
#include <string>

#include "lib/io/scene_file_reader.hpp"
#include "lib/model/damping.hpp"
#include "lib/scene/scene.hpp"

namespace abut::inline io::scene_file {

// Names of the model's parts, for the references of interfaces and outputs.
struct ModelNames {
  std::map<std::string, NodeId> nodes;
  std::map<std::string, SlabId> slabs;
  std::map<std::string, StructureId> structures;
  // Every node, slab and element id and pair name: ids are unique across kinds
  // (docs/scene-format.md), so "A1" cannot name both a node and a frame.
  std::map<std::string, std::string> ids;  // id -> the JSON pointer that defined it

  // Records `id` defined at `pointer`; InputError(source, pointer, id) when it is taken.
  void Claim(const std::string& id, const std::string& source, const std::string& pointer);
};

// InputError(source, pointer, id): `id` is defined already, at `taken_at`.
[[noreturn]] void FailIdTaken(const std::string& id, const std::string& source, const std::string& pointer,
                              const std::string& taken_at);

// Reads root["sections"] and root["structures"] into scene.domain (and
// scene.structure_damping).
ModelNames ReadModel(ObjectReader& root, Scene& scene);

// {"type": "modal", "ratios": ...} | {"type": "rayleigh", ...} | {"type": "none"}.
DampingModel ReadDamping(ObjectReader& damping);

// A node name of `names` at `pointer` (the value there must be a string).
NodeId nodeAt(const nlohmann::json& value, const ModelNames& names, const std::string& source,
              const std::string& pointer);

}  // namespace abut::io::scene_file
