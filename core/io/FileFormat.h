#pragma once

// What every file format Overunder writes has, its own scenes (io/SceneFormat) and the exports
// (export/Exporter) alike: a name, a file filter, a suffix, and why the last write failed.

#include <string>

namespace ou::io {

class FileFormat {
public:
    virtual ~FileFormat() = default;
    /// The format's short name, as `overunder-cli export --format` and `steps --format` take it ("svg").
    virtual std::string name() const = 0;
    /// For a file dialog: "SVG knot diagram (*.svg)".
    virtual std::string fileFilter() const = 0;
    /// The file suffix, without the dot ("svg").
    virtual std::string suffix() const = 0;
    /// Why the last write failed (empty after a success).
    std::string errorString() const { return error_; }

protected:
    std::string error_;
};

} // namespace ou::io
