#pragma once

// Writing an export: the old file stays until the new one is whole (QSaveFile commits it in one rename), and
// a failure says which file and why.

#include <QtCore/QSaveFile>
#include <filesystem>
#include <string>

namespace ou::exporters::detail {

/// Opens `out` to write `file`, or says why it cannot in `error`.
bool openSave(QSaveFile& out, const std::filesystem::path& file, std::string& error);

/// Puts what was written to `out` in place of `file`, or says why it cannot in `error` (the old file stays).
bool commitSave(QSaveFile& out, const std::filesystem::path& file, std::string& error);

} // namespace ou::exporters::detail
