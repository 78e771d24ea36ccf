// The headers every command of overunder-cli reads, parsed once per build into its precompiled header (as the
// core's, core/Precompiled.h, with the command line's own).
#pragma once

#include "Cli.h"
#include "export/Exporter.h"
#include "knot/Identify.h"
#include "report/JsonReports.h"

#include <Eigen/Dense>
#include <QtGui/QGuiApplication>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
