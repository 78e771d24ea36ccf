#pragma once

// File > Export Diagram and File > Export Steps: a format, its options and a file name (from the scene's
// name, its suffix following the format) in one dialog, so that everything `overunder-cli export` and
// `overunder-cli steps` can write, the app can too.

#include "export/Exporter.h"

#include <QDialog>
#include <string>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;

namespace ou::ui {

/// A file name field with a Browse… button whose suffix follows the chosen format.
class FileField : public QWidget {
    Q_OBJECT
public:
    FileField(const QString& path, QWidget* parent = nullptr);
    QString path() const;
    void setPath(const QString& path);
    /// Give the file name this suffix (without the dot), and offer `filter` when browsing.
    void setSuffix(const QString& suffix, const QString& filter);

private:
    QLineEdit* edit_;
    QString filter_;
};

/// What File > Export Diagram writes.
struct DiagramExport {
    QString path;
    std::string format = "svg"; ///< an exporters::diagramExporterNames() name
    exporters::ExportOptions options;
};

class ExportDiagramDialog : public QDialog {
    Q_OBJECT
public:
    /// `defaultPath`: the file name offered first, its suffix replaced by the format's.
    ExportDiagramDialog(const QString& defaultPath, QWidget* parent = nullptr);
    DiagramExport choice() const;
    /// The formats offered: the knot diagram's pictures and codes (exporters::diagramExporterNames() without
    /// obj).
    static std::vector<std::string> formats();

    QComboBox* formatBox() const { return format_; }
    QComboBox* styleBox() const { return style_; }
    FileField* fileField() const { return file_; }

private:
    void formatChanged();

    QComboBox* format_;
    QComboBox* style_;
    QComboBox* layout_;
    QComboBox* convention_;
    QCheckBox* numbers_;
    QCheckBox* arrows_;
    QSpinBox* width_;
    FileField* file_;
};

/// What File > Export Steps writes.
struct StepsExport {
    QString path;
    std::string format = "pdf"; ///< an exporters::stepsExporterNames() name
    exporters::StepSheetOptions options;
};

class ExportStepsDialog : public QDialog {
    Q_OBJECT
public:
    ExportStepsDialog(const QString& defaultPath, QWidget* parent = nullptr);
    StepsExport choice() const;

    QComboBox* formatBox() const { return format_; }
    QComboBox* styleBox() const { return style_; }
    FileField* fileField() const { return file_; }

private:
    void formatChanged();

    QComboBox* format_;
    QComboBox* style_;
    QCheckBox* grid_;
    QSpinBox* columns_;
    QSpinBox* rows_;
    QCheckBox* arrows_;
    QSpinBox* frames_;
    QSpinBox* width_;
    FileField* file_;
};

} // namespace ou::ui
