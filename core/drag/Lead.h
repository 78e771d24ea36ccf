#pragma once

// Leading a rope's end (the app's Lead tool, overunder-cli lead): the end goes where the hand takes it and
// the rope lies where the end has been, as a person lays rope on a table. The rope already laid stays where
// it lies; the rope the end needs comes in from the standing part, which slides along its own line. Where
// the end meets rope (or cloth) already lying there it passes over it, or under it (lifting it), as a drag
// does. Then the scene settles.
//
// The rope is kept as one line: the standing part as it lay when the lead began, then the trail of the end.
// Its spheres sit on that line at their own distances along the rope, moved on by the length the trail has
// taken; nothing else of the rope moves while it is led, so loops keep their size and a tuck stays tucked.

#include "drag/LayerDrag.h"
#include "model/Scene.h"
#include "physics/Simulator.h"

#include <chrono>
#include <set>
#include <string>
#include <vector>

namespace ou::drag {

enum class RopeEnd { First, Last };

/// One crossing the led end made with something already lying there.
struct LeadCrossing {
    /// Counted along the lead from 1.
    int number = 0;
    /// What it crossed: the object's id (the led rope's own for its own rope) and, for a rope, the sphere.
    std::string object;
    int sphere = -1;
    bool under = false;
    /// Where, in the top view.
    Vec2 at = Vec2::Zero();
};

/// One lead of one rope end, move by move. Keeps the scene by reference; the scene must outlive it.
class Lead {
public:
    /// Starts leading the `end` of the open rope `object`. Throws std::invalid_argument when there is no
    /// such open rope (a closed rope has no end; a rope needs at least three spheres).
    Lead(Scene& scene, int object, RopeEnd end);

    /// Crossings made from now on pass over (the default) or under what they meet.
    void setMode(DragMode mode) { mode_ = mode; }
    DragMode mode() const { return mode_; }
    /// The numbers (from 1) of the crossings to make under, whatever the mode (overunder-cli lead --under).
    void setUnder(std::set<int> numbers) { under_ = std::move(numbers); }

    /// Lead the end towards `target` (x, y): the end goes there along the gentlest path a rope of its radius
    /// can lie in (it turns no tighter than the rope bends), laying rope behind it. Returns false when it
    /// stopped short: the rope is used up (ranOut()), or the target lies inside the circle the end cannot
    /// turn into yet (it goes on when the target moves out). A target that is not finite is ignored.
    bool moveTo(const Vec2& target);
    /// Lead the end along the waypoints in turn (any spacing), as moveTo does. Returns false when the rope
    /// ran out on the way.
    bool follow(const std::vector<Vec2>& path);

    /// The rope is used up: the standing part has come in so far that more trail would move the rope
    /// already laid.
    bool ranOut() const { return ranOut_; }
    /// The end, in the top view.
    Vec2 endPoint() const;
    /// How much rope the end has laid, and how much the standing part still has to give.
    double laidLength() const;
    double spareLength() const;
    const std::vector<LeadCrossing>& crossings() const { return crossings_; }

    /// Put the scene back as it was when the lead began (Escape).
    void cancel();
    /// Settle the scene (stopping when the clock passes `deadline`) and check it: problems() says what
    /// would not be physically whole, against the scene the lead began with (when that was whole).
    physics::SettleReport
    finish(std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());
    const std::vector<std::string>& problems() const { return problems_; }
    /// The same, in a user's words (check::Wording::Plain), for the app's status bar.
    const std::vector<std::string>& problemsInWords() const { return problemsInWords_; }

private:
    /// One step of the end's trail, at most a rope spacing long, towards `target`; false when it cannot.
    bool stepTowards(const Vec2& target);
    /// The height for a new trail point at `p`, and the crossings it makes there.
    double heightAt(const Vec2& p);
    struct UnderItem;
    /// What lies under a trail point at `p`, with the height it would rest at on each; `fixtures` is set to
    /// the height at which it rests on the fixtures alone (nothing lifts them).
    std::vector<UnderItem> itemsUnder(const Vec2& p, double& fixtures) const;
    /// The crossing (index into crossings_) each item belongs to: one the end is in already, or met within
    /// the last few radii of trail, or a new one, counted along the lead; active_ becomes those crossings.
    std::vector<int> crossingsOf(const std::vector<UnderItem>& items, const Vec2& p);
    /// Lift what the crossings `lifted` (indices into crossings_) pass under over a rope point at `p`, height
    /// `z`: the led rope's own line and the other ropes and cloths.
    void liftOver(const Vec2& p, double z, const std::vector<int>& lifted);
    /// Arc lengths of the line after `from` again, then the spheres put back on the line.
    void updateArcs(std::size_t from);
    void placeSpheres();
    /// Whether point `i` of the line lies across rope, cloth or a fixture (beyond the end's neighbourhood).
    bool heldAt(std::size_t i) const;
    /// Where along the line the rope's far end (its first sphere) lies now.
    double tailArc() const;
    /// The sphere (scene index) nearest to the point `arc` along the line.
    int sphereAt(double arc) const;

    Scene& scene_;
    Scene start_;
    int object_;
    RopeEnd end_;
    DragMode mode_ = DragMode::Over;
    std::set<int> under_;
    double radius_ = 0, spacing_ = 0;
    /// The rope's line, the led end last: the standing part's points as they lay, then the trail.
    std::vector<Vec3> line_;
    std::vector<double> arc_;
    std::size_t standing_ = 0; ///< points of line_ that are the standing part
    /// How far along the line the far end may come in: the standing part's first held place.
    double limit_ = 0;
    /// Trail points that pass under something (the smoothing that ramps the trail never lifts them).
    std::vector<bool> low_;
    /// Each sphere's distance along the rope from its first sphere (the led end last).
    std::vector<double> along_;
    Vec2 heading_ = Vec2::UnitX();
    bool ranOut_ = false;
    /// The strand each crossing met: its object, the range of it the end passed (points of the led rope's own
    /// line, spheres of another rope; -1 for a cloth or a fixture), and how far along the trail the end last
    /// touched it.
    struct Active {
        int object, lo, hi;
        double lastArc;
    };
    std::vector<LeadCrossing> crossings_;
    std::vector<Active> activeRanges_; ///< one per crossing
    /// The crossings the end is in now (indices into crossings_), and whether it passes under one.
    std::vector<int> active_;
    bool underNow_ = false;
    std::vector<std::string> problems_, problemsInWords_;
};

/// What `leadAlong` did.
struct LeadReport {
    std::vector<LeadCrossing> crossings;
    physics::SettleReport settle;
    /// The rope ran out before the end of the path (nothing is changed).
    bool ranOut = false;
    double laidLength = 0, spareLength = 0;
    /// What makes the result not physically whole (nothing is changed).
    std::vector<std::string> problems;
};

/// Lead the `end` of rope `object` along `path` (top view), making the crossings numbered in `under` under
/// and the rest as `mode` says (over, or all under), then settle and check. The scene is changed only when
/// the result is whole and the rope reached the end of the path. Throws std::invalid_argument as Lead does.
LeadReport
leadAlong(Scene& scene, int object, RopeEnd end, const std::vector<Vec2>& path,
          const std::set<int>& under = {},
          std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max(),
          DragMode mode = DragMode::Over);

} // namespace ou::drag
