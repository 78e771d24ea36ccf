#include "export/SaveFile.h"

namespace ou::exporters::detail {

bool openSave(QSaveFile& out, const std::filesystem::path& file, std::string& error) {
    out.setFileName(QString::fromStdString(file.string()));
    if (!out.open(QIODevice::WriteOnly)) {
        error = file.string() + ": cannot write: " + out.errorString().toStdString();
        return false;
    }
    return true;
}

bool commitSave(QSaveFile& out, const std::filesystem::path& file, std::string& error) {
    if (!out.commit()) {
        error = file.string() + ": cannot save: " + out.errorString().toStdString();
        return false;
    }
    return true;
}

} // namespace ou::exporters::detail
