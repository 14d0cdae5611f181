// Scene-format JSON fragments (docs/scene-format.md), for the code that reads or writes them
// outside a whole scene file: glTF export keeps what glTF cannot say in a lightpack `extras`
// object in the scene format, and glTF import reads it back with the same rules.
#pragma once

#include "json_fields.hpp"
#include "lightpack/scene.hpp"

namespace lightpack::scene_json {

/// A number as the shortest decimal that reads back as the same float ("0.1", and "5", not "5.0").
Json tidy(float value);
/// [x, y, z] with tidy numbers.
Json array(glm::vec3 v);

/// Every field a light of its type has.
Json light(const Light& light);
/// A light's `shadow`: true with the default settings, else an object of those that differ.
Json shadow(const ShadowSettings& settings);
/// Every field a material of its model has; textures only where set.
Json material(const SceneMaterial& material);
/// lightFalloff, exposure and toneMap where they are not the defaults.
Json rendering(const Scene& scene);

/// Reads a material object at `where` (its keys and rules as in a scene file) into `m`.
void readMaterial(JsonFields& r, const Json& j, const std::string& where, SceneMaterial& m);
/// Reads object["shadow"] (true, false, or an object of resolution, normalOffset and bias) into
/// `shadow`, when the key is present.
void readShadow(JsonFields& r, const Json& object, const std::string& where, std::optional<ShadowSettings>& shadow);
/// Reads lightFalloff, exposure and toneMap from `object` (a scene, or an extras object).
void readRendering(JsonFields& r, const Json& object, const std::string& where, Scene& scene);
/// `object`'s "environment" (where.environment in messages), its file relative to scene.baseDir.
void readEnvironment(JsonFields& r, const Json& object, const std::string& where, Scene& scene);

/// A JSON parser's exception as lightpack says it: "FILE:LINE:COLUMN: what" for a syntax error
/// (the scene reader's and the glTF reader's form), "FILE: what" for anything else.
std::string jsonErrorMessage(std::string_view text, std::string_view fileName, const nlohmann::json::exception& e);

}  // namespace lightpack::scene_json
