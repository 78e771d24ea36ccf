#include "Document.h"

#include "io/SceneFormat.h"

namespace ou::ui {

Document::Document(QObject* parent) : QObject(parent) {}

void Document::reset(Scene scene, const QString& filePath) {
    undoStack_.clear();
    scene_ = std::move(scene);
    filePath_ = filePath;
    undoStack_.setClean();
    Q_EMIT structureChanged();
    Q_EMIT stepsChanged();
    Q_EMIT filePathChanged(filePath_);
}

QString Document::saveAs(const QString& filePath) {
    const std::string error = saveScene(scene_, filePath.toStdString());
    if (!error.empty()) {
        return QString::fromStdString(error);
    }
    filePath_ = filePath;
    undoStack_.setClean();
    Q_EMIT filePathChanged(filePath_);
    return {};
}

void Document::replaceSceneForCommand(Scene scene) {
    const bool stepsDiffer = !(scene.steps == scene_.steps);
    scene_ = std::move(scene);
    Q_EMIT structureChanged();
    if (stepsDiffer) {
        Q_EMIT stepsChanged();
    }
}

void Document::setStepsForCommand(std::vector<TyingStep> steps) {
    scene_.steps = std::move(steps);
    Q_EMIT stepsChanged();
}

void Document::objectChangedByCommand(std::size_t index, bool geometry) {
    Q_EMIT objectChanged(int(index), geometry);
}

void Document::insertObjectForCommand(std::size_t index, SceneObject object) {
    scene_.objects.insert(scene_.objects.begin() + std::ptrdiff_t(index), std::move(object));
    Q_EMIT structureChanged();
}

SceneObject Document::takeObjectForCommand(std::size_t index) {
    SceneObject object = std::move(scene_.objects[index]);
    scene_.objects.erase(scene_.objects.begin() + std::ptrdiff_t(index));
    Q_EMIT structureChanged();
    return object;
}

} // namespace ou::ui
