// overunder [SCENE]: the desktop app.

#include "MainWindow.h"
#include "Viewport.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>

int main(int argc, char* argv[]) {
    QSurfaceFormat::setDefaultFormat(ou::ui::Viewport::windowFormat());
    QApplication app(argc, argv);
    QApplication::setApplicationName("Overunder");
    QApplication::setOrganizationName("Overunder");

    QCommandLineParser parser;
    parser.setApplicationDescription("Design knots, ropes and cloth in 3D from one top-down view.");
    parser.addHelpOption();
    parser.addPositionalArgument("scene", "A scene file (.ovu) to open.", "[SCENE]");
    parser.process(app);

    ou::ui::MainWindow window;
    window.show();
    // What a crash or a kill left unsaved comes first.
    if (!window.offerRecovery() && !parser.positionalArguments().isEmpty()) {
        window.openFile(parser.positionalArguments().first());
    }
    return QApplication::exec();
}
