# overunder_ui: the main window, the OpenGL view, tools, undo commands and docks.
file(GLOB OVERUNDER_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
if(OVERUNDER_UI_SOURCES)
    # Shaders and icons: resources/resources.qrc, compiled in (registered by Q_INIT_RESOURCE in the renderer).
    add_library(overunder_ui STATIC ${OVERUNDER_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/resources.qrc)
    add_library(overunder::ui ALIAS overunder_ui)
    set_target_properties(overunder_ui PROPERTIES AUTOMOC ON AUTORCC ON)
    target_include_directories(overunder_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(overunder_ui PUBLIC overunder::core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
    target_compile_definitions(overunder_ui PRIVATE OVERUNDER_VERSION="${PROJECT_VERSION}")
    overunder_target_defaults(overunder_ui)
endif()
