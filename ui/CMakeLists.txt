# overunder_ui: the main window, the OpenGL view, tools, undo commands and docks. Every source is named here
# (a missing file fails the configure step; a new file must be added). Shaders and icons:
# resources/resources.qrc, compiled in (registered by Q_INIT_RESOURCE in the renderer).
add_library(overunder_ui STATIC
    Autosave.cpp Autosave.h
    BackgroundTask.cpp BackgroundTask.h
    Camera.cpp Camera.h
    CommandIds.h
    Document.cpp Document.h
    DocumentFiles.cpp DocumentFiles.h
    ExampleDialog.cpp ExampleDialog.h
    ExportDialogs.cpp ExportDialogs.h
    HelpDialogs.cpp HelpDialogs.h
    KnotStatus.cpp KnotStatus.h
    LatestWorker.cpp LatestWorker.h
    LayerMap.cpp LayerMap.h
    LayerOperations.cpp LayerOperations.h
    MainWindow.cpp MainWindow.h
    MainWindowMenus.cpp
    NewKnotDialog.cpp NewKnotDialog.h
    ObjectCommands.cpp ObjectCommands.h
    OffscreenRenderer.cpp OffscreenRenderer.h
    OutlinerModel.cpp OutlinerModel.h
    PropertiesPanel.cpp PropertiesPanel.h
    SceneCommands.cpp SceneCommands.h
    SceneMesh.cpp SceneMesh.h
    SceneRenderer.cpp SceneRenderer.h
    StepCommands.cpp StepCommands.h
    StepsDock.cpp StepsDock.h
    Tools.cpp Tools.h
    Viewport.cpp Viewport.h
    ${PROJECT_SOURCE_DIR}/resources/resources.qrc
)
add_library(overunder::ui ALIAS overunder_ui)
set_target_properties(overunder_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(overunder_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(overunder_ui PUBLIC overunder::core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
target_compile_definitions(overunder_ui PRIVATE OVERUNDER_VERSION="${PROJECT_VERSION}"
    OVERUNDER_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
overunder_target_defaults(overunder_ui)
target_precompile_headers(overunder_ui PRIVATE Precompiled.h)
