#include "ObjectCommands.h"

#include <QCoreApplication>
#include <algorithm>

namespace ou::ui {

EditObject::EditObject(Document* document, const std::string& id, SceneObject after, CommandId kind,
                       const QString& text, bool mergeable)
    : QUndoCommand(text), document_(document), objectId_(id), before_(*document->scene().find(id)),
      after_(std::move(after)), kind_(kind), mergeable_(mergeable) {}

void EditObject::apply(const SceneObject& state) {
    const auto index = document_->scene().indexOf(objectId_);
    if (!index) {
        return;
    }
    const bool geometry = state.shape != document_->scene().objects[*index].shape ||
                          state.visible != document_->scene().objects[*index].visible;
    document_->objectForCommand(*index) = state;
    document_->objectChangedByCommand(*index, geometry);
}

bool EditObject::mergeWith(const QUndoCommand* other) {
    const auto* edit = dynamic_cast<const EditObject*>(other);
    if (edit == nullptr || edit->kind_ != kind_ || edit->objectId_ != objectId_ || !edit->mergeable_) {
        return false;
    }
    after_ = edit->after_;
    setObsolete(after_ == before_);
    return true;
}

namespace {

template <typename Change>
QUndoCommand* edit(Document* document, std::size_t index, CommandId kind, const QString& text, bool mergeable,
                   Change change) {
    if (index >= document->scene().objects.size()) {
        return nullptr;
    }
    const SceneObject& current = document->scene().objects[index];
    SceneObject after = current;
    change(after);
    if (after == current) {
        return nullptr;
    }
    return new EditObject(document, current.id, std::move(after), kind, text, mergeable);
}

QString label(const Document* document, std::size_t index) {
    return QString::fromStdString(document->scene().objects[index].name);
}

} // namespace

QUndoCommand* renameCommand(Document* document, std::size_t index, const std::string& name) {
    if (name.empty() || index >= document->scene().objects.size()) {
        return nullptr;
    }
    return edit(document, index, SetObjectNameId,
                QCoreApplication::translate("ou", "Rename %1 to %2")
                    .arg(label(document, index), QString::fromStdString(name)),
                false, [&](SceneObject& o) { o.name = name; });
}

QUndoCommand* visibilityCommand(Document* document, std::size_t index, bool visible) {
    if (index >= document->scene().objects.size()) {
        return nullptr;
    }
    return edit(document, index, SetObjectVisibleId,
                (visible ? QCoreApplication::translate("ou", "Show %1")
                         : QCoreApplication::translate("ou", "Hide %1"))
                    .arg(label(document, index)),
                false, [&](SceneObject& o) { o.visible = visible; });
}

QUndoCommand* activityCommand(Document* document, std::size_t index, bool active) {
    if (index >= document->scene().objects.size()) {
        return nullptr;
    }
    return edit(document, index, SetObjectActiveId,
                (active ? QCoreApplication::translate("ou", "Activate %1")
                        : QCoreApplication::translate("ou", "Deactivate %1"))
                    .arg(label(document, index)),
                false, [&](SceneObject& o) { o.active = active; });
}

QUndoCommand* colorCommand(Document* document, std::size_t index, const std::string& color) {
    if (index >= document->scene().objects.size()) {
        return nullptr;
    }
    return edit(document, index, SetObjectColorId,
                QCoreApplication::translate("ou", "Colour %1").arg(label(document, index)), false,
                [&](SceneObject& o) { o.color = color; });
}

QUndoCommand* radiusCommand(Document* document, std::size_t index, double radius) {
    if (index >= document->scene().objects.size() || !document->scene().objects[index].isRope() ||
        !(radius > 0.0)) {
        return nullptr;
    }
    return edit(document, index, SetRopeRadiusId,
                QCoreApplication::translate("ou", "Radius of %1").arg(label(document, index)), true,
                [&](SceneObject& o) { o.rope().radius = radius; });
}

QUndoCommand* thicknessCommand(Document* document, std::size_t index, double thickness) {
    if (index >= document->scene().objects.size() || !document->scene().objects[index].isCloth() ||
        !(thickness > 0.0)) {
        return nullptr;
    }
    return edit(document, index, SetClothThicknessId,
                QCoreApplication::translate("ou", "Thickness of %1").arg(label(document, index)), true,
                [&](SceneObject& o) { o.cloth().thickness = thickness; });
}

QUndoCommand* fixtureRadiusCommand(Document* document, std::size_t index, double radius) {
    if (index >= document->scene().objects.size() || !document->scene().objects[index].isFixed() ||
        !(radius > 0.0)) {
        return nullptr;
    }
    const Fixture& f = document->scene().objects[index].fixture();
    if (f.kind == FixtureKind::Ring && !(f.tube < radius)) {
        return nullptr;
    }
    return edit(document, index, SetFixtureRadiusId,
                QCoreApplication::translate("ou", "Radius of %1").arg(label(document, index)), true,
                [&](SceneObject& o) { o.fixture().radius = radius; });
}

QUndoCommand* fixtureExtentCommand(Document* document, std::size_t index, double extent) {
    if (index >= document->scene().objects.size() || !document->scene().objects[index].isFixed() ||
        !(extent > 0.0)) {
        return nullptr;
    }
    const Fixture& f = document->scene().objects[index].fixture();
    if (f.kind == FixtureKind::Rod || (f.kind == FixtureKind::Ring && !(extent < f.radius))) {
        return nullptr;
    }
    const bool post = f.kind == FixtureKind::Post;
    return edit(document, index, SetFixtureExtentId,
                (post ? QCoreApplication::translate("ou", "Height of %1")
                      : QCoreApplication::translate("ou", "Tube of %1"))
                    .arg(label(document, index)),
                true, [&](SceneObject& o) { (post ? o.fixture().height : o.fixture().tube) = extent; });
}

RemoveObjects::RemoveObjects(Document* document, std::vector<std::size_t> indices)
    : document_(document), indices_(std::move(indices)) {
    std::sort(indices_.begin(), indices_.end());
    indices_.erase(std::unique(indices_.begin(), indices_.end()), indices_.end());
    setText(indices_.size() == 1
                ? QCoreApplication::translate("ou", "Delete %1").arg(label(document, indices_[0]))
                : QCoreApplication::translate("ou", "Delete %n objects", nullptr, int(indices_.size())));
}

void RemoveObjects::redo() {
    objects_.clear();
    for (auto it = indices_.rbegin(); it != indices_.rend(); ++it) {
        objects_.push_back(std::make_unique<SceneObject>(document_->takeObjectForCommand(*it)));
    }
    std::reverse(objects_.begin(), objects_.end());
}

void RemoveObjects::undo() {
    for (std::size_t k = 0; k < indices_.size(); ++k) {
        document_->insertObjectForCommand(indices_[k], std::move(*objects_[k]));
    }
    objects_.clear();
}

} // namespace ou::ui
