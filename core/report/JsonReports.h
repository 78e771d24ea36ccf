#pragma once

// The reports of the operations as JSON: what `overunder-cli ... --json` prints and what the Python module
// returns as dicts, from one place. The CLI adds the file names it was given.

#include "check/SceneCheck.h"
#include "drag/LayerDrag.h"
#include "drag/Lead.h"
#include "knot/Identify.h"
#include "layers/ApparentLayers.h"
#include "model/Scene.h"
#include "physics/Simulator.h"
#include "swap/LayerSwap.h"

#include <nlohmann/json.hpp>

namespace ou::report {

/// The regions (id, area, sample point, layers top first), the list graph's edges and the timings.
nlohmann::json layersJson(const layers::ApparentLayers& apparent);

/// A swap's score, flipped pairs, regions, layers, timings and settle; `valid_combinations` when counted.
nlohmann::json swapJson(const swap::SwapResult& result, bool counted);

/// A settle: converged, steps, final motion, milliseconds.
nlohmann::json settleJson(const physics::SettleReport& report);

/// A drag: mode, intact, drag steps, the last bounds (object id and fraction) and the settle.
nlohmann::json dragJson(const Scene& scene, const drag::DragReport& report, drag::DragMode mode, bool intact);

/// A lead: the length laid, each crossing made (number, with what, over or under, where) and the settle.
nlohmann::json leadJson(const drag::LeadReport& report);

/// The whole-scene check: whole, the problems in words, per-object figures, each kind of intersection, the
/// limits used.
nlohmann::json checkJson(const Scene& scene, const check::CheckReport& report);

/// What identify found: components, crossings, invariants, the name and how sure it is.
nlohmann::json identifyJson(const knot::KnotIdentification& id);

/// What a scene holds: each object's id, name, kind, colour, flags, bounds and size; the scene's bounds.
nlohmann::json infoJson(const Scene& scene);

} // namespace ou::report
