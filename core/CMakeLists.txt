# The core: the model, the format, physics, layers, swap, drag and knots. No widgets, no OpenGL. One static
# library a module, each linked to the modules below it only, in the order of the module graph (docs/DESIGN.md),
# and scripts/check_modules.py (run by every build) fails the build on an include the wrong way through it.
# overunder::core is all of them. Every source is named here, so that a missing file fails the
# configure step; a new file must be added.

# overunder_module(NAME DEPENDS module...): the library overunder_NAME of core/NAME/, with the warnings and
# the precompiled headers of the core, linked to the modules it depends on.
function(overunder_module name)
    cmake_parse_arguments(M "" "" "SOURCES;DEPENDS" ${ARGN})
    add_library(overunder_${name} STATIC ${M_SOURCES})
    target_include_directories(overunder_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(overunder_${name}
        PUBLIC Qt6::Core Qt6::Gui Qt6::Svg Eigen3::Eigen nlohmann_json::nlohmann_json)
    foreach(dependency ${M_DEPENDS})
        target_link_libraries(overunder_${name} PUBLIC overunder_${dependency})
    endforeach()
    target_compile_definitions(overunder_${name} PUBLIC QT_NO_KEYWORDS)
    # The headers most core files read, parsed once (Precompiled.h), for every module alike.
    if(name STREQUAL "model")
        target_precompile_headers(overunder_model PRIVATE Precompiled.h)
    else()
        target_precompile_headers(overunder_${name} REUSE_FROM overunder_model)
    endif()
    overunder_target_defaults(overunder_${name})
endfunction()

overunder_module(model
    SOURCES
        model/Fixture.cpp model/Fixture.h
        model/Picking.cpp model/Picking.h
        model/Polyline.cpp model/Polyline.h
        model/RopeSketch.cpp model/RopeSketch.h
        model/Scene.cpp model/Scene.h
        model/UnionFind.h
)
overunder_module(geometry
    SOURCES
        geometry/BroadPhase.cpp geometry/BroadPhase.h
        geometry/Closest.h
        geometry/RopeChain.h
    DEPENDS model)
overunder_module(physics
    SOURCES
        physics/Contacts.cpp
        physics/Simulator.cpp physics/Simulator.h
        physics/SimulatorParts.h
        physics/SimulatorState.cpp
        physics/Solvers.cpp
        physics/Tighten.cpp physics/Tighten.h physics/PullTight.cpp physics/TightenParts.h
    DEPENDS geometry model)
overunder_module(check
    SOURCES
        check/SceneCheck.cpp check/SceneCheck.h
    DEPENDS geometry model)
overunder_module(steps
    SOURCES
        steps/TyingSteps.cpp steps/TyingSteps.h
    DEPENDS model)
overunder_module(layers
    SOURCES
        layers/ApparentLayers.cpp layers/ApparentLayers.h
        layers/LayerCoverage.cpp
        layers/LayersImpl.h
        layers/ListGraph.cpp
        layers/PlanarMap.h
    DEPENDS geometry model)
overunder_module(io
    SOURCES
        io/Curves.cpp io/Curves.h
        io/MeshImport.cpp io/MeshImport.h
        io/PLink.cpp io/PLink.h
        io/OutputFile.cpp io/OutputFile.h
        io/PlaceFixture.cpp io/PlaceFixture.h
        io/RopeImport.cpp io/RopeImport.h
        io/FileFormat.h
        io/SceneFormat.cpp io/SceneFormat.h
        io/SceneWrite.cpp
        io/Text.cpp io/Text.h
    DEPENDS check model physics)
overunder_module(swap
    SOURCES
        swap/LayerOrder.cpp swap/LayerOrder.h
        swap/LayerProblem.cpp swap/LayerProblem.h
        swap/LayerSwap.cpp swap/LayerSwap.h
        swap/Search.cpp swap/Search.h
    DEPENDS check geometry layers model physics)
overunder_module(drag
    SOURCES
        drag/DrawRope.cpp drag/DrawRope.h
        drag/DragAlong.cpp
        drag/LayerDrag.cpp drag/LayerDrag.h
        drag/Lead.cpp drag/Lead.h
    DEPENDS check layers model physics swap)
overunder_module(knot
    SOURCES
        knot/Codes.cpp knot/Codes.h
        knot/Diagram.cpp knot/Diagram.h
        knot/Drawing.cpp knot/Drawing.h
        knot/Census.cpp knot/Census.h
        knot/Conventions.cpp
        knot/CirclePacking.cpp knot/CirclePacking.h
        knot/CodeReaders.cpp knot/CodeReaders.h
        knot/Identify.cpp knot/Identify.h
        knot/LinkTable.cpp knot/LinkTable.h
        knot/Invariants.cpp knot/Invariants.h
        knot/KnotLayout.cpp knot/KnotLayout.h
        knot/KnotTableData.cpp knot/KnotTableData.h
        knot/Tidy.cpp knot/Tidy.h
        knot/TightenKnot.cpp knot/TightenKnot.h
        knot/PlaneGraph.cpp knot/PlaneGraph.h
        knot/OrthogonalDrawing.cpp knot/OrthogonalDrawing.h
        knot/ReginaLink.h
    DEPENDS check io model physics)
overunder_module(export
    SOURCES
        export/Bands.cpp export/Bands.h
        export/DiagramExporters.cpp export/Exporter.h
        export/GifWriter.cpp export/GifWriter.h
        export/Picture.cpp export/Picture.h
        export/StepAnimation.cpp
        export/StepPainting.cpp export/StepPainting.h
        export/StepSheet.cpp
        export/StepsPage.cpp
        export/TextFormats.cpp export/TextFormats.h
        export/Tubes.cpp export/Tubes.h
    DEPENDS io knot model steps)
overunder_module(report
    SOURCES
        report/JsonReports.cpp report/JsonReports.h
    DEPENDS check drag knot layers model physics swap)

add_library(overunder_core INTERFACE)
target_link_libraries(overunder_core INTERFACE
    overunder_model overunder_geometry overunder_physics overunder_check overunder_steps overunder_layers
    overunder_io overunder_swap overunder_drag overunder_knot overunder_export overunder_report)
add_library(overunder::core ALIAS overunder_core)
# three.js and its OrbitControls (found by the top CMakeLists.txt) as the Qt resource "three", read by
# export/StepsPage.cpp: the .qrc is generated here, naming the files where Debian installs them.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/export/three.qrc.in ${CMAKE_CURRENT_BINARY_DIR}/three.qrc @ONLY)
qt_add_resources(overunder_three_resource ${CMAKE_CURRENT_BINARY_DIR}/three.qrc)
target_sources(overunder_export PRIVATE ${overunder_three_resource})
# three.js as data needs none of the precompiled headers.
set_source_files_properties(${overunder_three_resource} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
# Regina is the knot module's own.
target_link_libraries(overunder_knot PRIVATE regina::engine)

# The one CGAL translation unit is built apart: CGAL's flags (-frounding-math) must not leak into the rest.
add_library(overunder_cgal OBJECT layers/PlanarMapCgal.cpp)
target_include_directories(overunder_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(overunder_cgal PRIVATE CGAL::CGAL Eigen3::Eigen)
set_target_properties(overunder_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
overunder_target_defaults(overunder_cgal)
# CGAL's arrangement iterators cast a base halfedge to the derived type it is not (Arrangement_2_iterators.h),
# which UBSan's vptr check reports on every traversal; the other checks stay on for this unit.
if(OVERUNDER_SANITIZERS OR OVERUNDER_FUZZ)
    target_compile_options(overunder_cgal PRIVATE -fno-sanitize=vptr)
endif()
target_link_libraries(overunder_layers PRIVATE overunder_cgal)

# Every build checks the module graph: an include the wrong way through it fails the build.
add_custom_target(overunder-module-graph ALL
    COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_modules.py ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Checking the core's module graph" VERBATIM)
