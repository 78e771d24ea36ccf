#include "drag/DrawRope.h"

#include "check/SceneCheck.h"

namespace ou::drag {

DrawnRopeSettle settleDrawnRope(Scene& laid, const Scene& before,
                                std::chrono::steady_clock::time_point deadline) {
    DrawnRopeSettle result;
    // The rest shape, and what stretch is measured against: what was there as it was before (a rope or a
    // cloth passed under is lifted over the new rope, its segments up the ramps drawn out, which it must
    // take back from its sides), the new rope as laid.
    Scene rest = laid.clone();
    if (rest.objects.size() == before.objects.size() + 1) {
        for (std::size_t k = 0; k < before.objects.size(); ++k) {
            rest.objects[k] = before.objects[k];
        }
    }
    physics::SettleOptions options;
    options.deadline = deadline;
    result.settle = physics::settle(laid, options, &rest);
    if (result.settle.timedOut) {
        return result;
    }
    if (check::checkScene(before).whole()) {
        const check::CheckReport report = check::checkScene(laid, {}, &rest);
        if (!report.whole()) {
            result.problems = report.problems(laid);
            result.problemsInWords = report.problems(laid, check::Wording::Plain);
        }
    }
    return result;
}

} // namespace ou::drag
