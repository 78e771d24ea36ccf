# overunder_core: the model, the format, physics, layers, swap, drag and knots. No widgets, no OpenGL.

file(GLOB_RECURSE OVERUNDER_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# The one CGAL translation unit is built apart: CGAL's flags (-frounding-math) must not leak into the rest.
list(FILTER OVERUNDER_CORE_SOURCES EXCLUDE REGEX "Cgal\\.cpp$")
file(GLOB OVERUNDER_CGAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*Cgal.cpp)

add_library(overunder_core STATIC ${OVERUNDER_CORE_SOURCES})
add_library(overunder::core ALIAS overunder_core)
target_include_directories(overunder_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(overunder_core
    PUBLIC Qt6::Core Qt6::Gui Qt6::Svg Eigen3::Eigen nlohmann_json::nlohmann_json
    PRIVATE regina::engine)
target_compile_definitions(overunder_core PUBLIC QT_NO_KEYWORDS
    PRIVATE OVERUNDER_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources")
overunder_target_defaults(overunder_core)

if(OVERUNDER_CGAL_SOURCES)
    add_library(overunder_cgal OBJECT ${OVERUNDER_CGAL_SOURCES})
    target_include_directories(overunder_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(overunder_cgal PRIVATE CGAL::CGAL Eigen3::Eigen)
    set_target_properties(overunder_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON)
    overunder_target_defaults(overunder_cgal)
    # CGAL's arrangement iterators cast a base halfedge to the derived type it is not (Arrangement_2_iterators.h),
    # which UBSan's vptr check reports on every traversal; the other checks stay on for this unit.
    if(OVERUNDER_SANITIZERS OR OVERUNDER_FUZZ)
        target_compile_options(overunder_cgal PRIVATE -fno-sanitize=vptr)
    endif()
    target_link_libraries(overunder_core PRIVATE overunder_cgal)
endif()
