#pragma once

// Inside core/export: the formats that are text, as strings.

#include "export/Exporter.h"

#include <optional>
#include <string>

namespace ou::exporters::detail {

/// The text with &, < and > written as XML (and HTML) entities, for element content.
std::string xmlEscaped(const std::string& text);

std::string svgText(const Scene& scene, const ExportOptions& options);
std::string tikzText(const Scene& scene, const ExportOptions& options);
std::string pdFileText(const Scene& scene, const ExportOptions& options);
std::string gaussFileText(const Scene& scene, const ExportOptions& options);
/// nullopt with `error` set for a link.
std::optional<std::string> dtFileText(const Scene& scene, const ExportOptions& options, std::string& error);
std::string objText(const Scene& scene, const ExportOptions& options);

} // namespace ou::exporters::detail
