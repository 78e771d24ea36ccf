#include "Document.h"

#include "io/SceneFormat.h"

namespace ou::ui {

Document::Document(QObject* parent) : QObject(parent) {}

void Document::restore(Scene scene, const QString& filePath) {
    reset(std::move(scene), filePath);
    recovered_ = true;
}

void Document::reset(Scene scene, const QString& filePath) {
    recovered_ = false;
    undoStack_.clear();
    scene_ = std::move(scene);
    filePath_ = filePath;
    undoStack_.setClean();
    Q_EMIT sceneReset();
    Q_EMIT structureChanged();
    Q_EMIT stepsChanged();
    Q_EMIT filePathChanged(filePath_);
}

QString Document::saveAs(const QString& filePath) {
    SceneFileFormat format;
    if (!format.write(scene_, filePath.toStdString())) {
        return QString::fromStdString(format.errorString());
    }
    filePath_ = filePath;
    recovered_ = false;
    undoStack_.setClean();
    Q_EMIT filePathChanged(filePath_);
    return {};
}

bool sameObjects(const std::vector<SceneObject>& a, const std::vector<SceneObject>& b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].id != b[i].id || a[i].kind() != b[i].kind()) {
            return false;
        }
    }
    return true;
}

void Document::replaceSceneForCommand(Scene scene) {
    const bool stepsDiffer = !(scene.steps == scene_.steps);
    if (sameObjects(scene.objects, scene_.objects)) {
        // The same objects: only those that differ change, each said as it is (the outliner keeps its
        // selection, the view rebuilds what moved).
        std::vector<std::size_t> indices;
        std::vector<SceneObject> changed;
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            if (!(scene.objects[i] == scene_.objects[i])) {
                indices.push_back(i);
                changed.push_back(std::move(scene.objects[i]));
            }
        }
        if (stepsDiffer) {
            setStepsForCommand(std::move(scene.steps));
        }
        setObjectsForCommand(indices, std::move(changed));
        return;
    }
    scene_ = std::move(scene);
    Q_EMIT structureChanged();
    if (stepsDiffer) {
        Q_EMIT stepsChanged();
    }
}

void Document::setObjectsForCommand(const std::vector<std::size_t>& indices,
                                    std::vector<SceneObject> objects) {
    for (std::size_t k = 0; k < indices.size() && k < objects.size(); ++k) {
        SceneObject& old = scene_.objects[indices[k]];
        const bool geometry = !(old.shape == objects[k].shape) || old.pinned != objects[k].pinned;
        old = std::move(objects[k]);
        Q_EMIT objectChanged(int(indices[k]), geometry);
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
