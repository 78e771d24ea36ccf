// The headers most of the core reads (the scene's model with Eigen, the standard containers, Qt's strings and
// painting), parsed once per build into the core's precompiled header: they took 4 to 6 of the 8 to 14 s a
// core file took to compile. Each file still includes what it uses.
#pragma once

#include "model/Scene.h"

#include <Eigen/Dense>
#include <QtCore/QString>
#include <QtGui/QImage>
#include <QtGui/QPainter>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>
