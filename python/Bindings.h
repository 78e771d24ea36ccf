#pragma once

// The pieces of the Python module `overunder` (Module.cpp puts them together).

#include "SceneHandle.h"

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>
#include <stdexcept>
#include <string>

namespace ou::python {

namespace py = pybind11;

/// Bad input: a file, JSON text, code or value that does not describe what it should. Python sees
/// overunder.FormatError (a ValueError) with the same message the CLI prints.
struct FormatError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// An operation that cannot be done on this scene (a swap where fewer than two layers lie, a drag whose
/// result would not be physically whole). Python sees overunder.OperationError (a RuntimeError); the scene
/// is unchanged.
struct OperationError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// A JSON value as plain Python data (dicts, lists, str, int, float, bool, None).
py::object toPython(const nlohmann::json& value);

/// Issue a Python UserWarning for each of the messages.
void warnAll(const std::vector<std::string>& messages);

/// A scene's object by id, or OperationError when it is no longer in the scene.
SceneObject& objectOf(SceneHandle& handle, const std::string& id);

/// A Python Rope or Cloth for an object of the scene.
py::object objectHandle(const SceneRef& scene, const SceneObject& object);

/// A copy of the object a Python Rope or Cloth stands for (TypeError for anything else).
SceneObject copyOfObject(const py::handle& object);

/// A new Python Scene around a handle.
py::object wrapScene(SceneRef handle);

void bindObjects(py::module_& m);
void bindScene(py::module_& m);
void bindKnots(py::module_& m);

} // namespace ou::python
