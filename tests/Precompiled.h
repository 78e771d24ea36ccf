// The headers nearly every test reads, parsed once per build into a precompiled header shared by the core
// tests (and another by the view's tests): parsing them took about 9 of the 19 s a test file took to compile.
// Nothing here is a test's own; each test still includes what it uses.
#pragma once

#include "io/SceneFormat.h"
#include "model/Scene.h"
#include "physics/Simulator.h"

#include <Eigen/Dense>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>
