#pragma once

// File ▸ Open Example…: the example scenes, the tying library first, each with its name and a thumbnail of
// the finished knot, drawn as the step sheets draw it.

#include <QDialog>
#include <QString>
#include <QStringList>

class QListWidget;
class QTimer;

namespace ou::ui {

/// The folder of the example scenes: $OVERUNDER_EXAMPLES_DIR when set, else share/overunder/examples beside
/// the program, else the source tree's examples/ the program was built from.
QString examplesFolder();

/// A learner's name for an example: for a tying sequence, what its last caption names ("…: the clove
/// hitch" gives "Clove hitch"), else the file's name in words ("hopf-link.ovu" gives "Hopf link").
QString exampleName(const QString& file, const QString& lastCaption);

class ExampleDialog : public QDialog {
    Q_OBJECT
public:
    explicit ExampleDialog(const QString& folder, QWidget* parent = nullptr);

    QListWidget* list() { return list_; }
    /// The file of the selected example (empty when none).
    QString chosenPath() const;
    /// Whether every example has been read and drawn (the thumbnails are made one at a time, after the
    /// dialog shows, so that it opens at once).
    bool thumbnailsDone() const { return next_ >= files_.size(); }

private:
    /// Read the next example, name it and draw its thumbnail.
    void loadNext();

    QListWidget* list_ = nullptr;
    QTimer* timer_ = nullptr;
    QStringList files_;
    qsizetype next_ = 0;
};

} // namespace ou::ui
