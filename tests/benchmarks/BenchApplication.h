#pragma once

// The one application object of overunder-bench for the benchmarks that need a display (the render
// benchmarks' offscreen context, the app benchmarks' main window): a QApplication, so that widgets can be
// made too. nullptr when there is no display to talk to (run under xvfb-run).

#include <QApplication>
#include <cstdlib>

namespace ou::bench {

inline QApplication* application() {
    // Never destroyed: Qt's own statics may be gone by the time a static destructor would run.
    static QApplication* app = nullptr;
    static bool tried = false;
    if (!tried) {
        tried = true;
        const bool display = std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr ||
                             std::getenv("QT_QPA_PLATFORM") != nullptr;
        if (display) {
            static int argc = 1;
            static char name[] = "overunder-bench";
            static char* argv[] = {name, nullptr};
            app = new QApplication(argc, argv);
        }
    }
    return app;
}

} // namespace ou::bench
