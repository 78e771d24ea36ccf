# The Python module `overunder` (pybind11), built into <build>/python/: PYTHONPATH=<build>/python python3.

pybind11_add_module(overunder_python MODULE NO_EXTRAS Module.cpp SceneClass.cpp ObjectClasses.cpp SceneHandle.cpp
                    Bindings.h SceneHandle.h)
target_link_libraries(overunder_python PRIVATE overunder::core)
target_compile_definitions(overunder_python PRIVATE OVERUNDER_VERSION="${PROJECT_VERSION}")
set_target_properties(overunder_python PROPERTIES OUTPUT_NAME overunder
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
overunder_target_defaults(overunder_python)

# Installed beside Debian's own modules for this Python (lib/python3/dist-packages under the prefix).
set(OVERUNDER_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS overunder_python LIBRARY DESTINATION ${OVERUNDER_PYTHON_INSTALL_DIR})
