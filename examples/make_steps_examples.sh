#!/usr/bin/env bash
# Generates the tying-step examples from a straight rope, with the app's own operations only
# (overunder-cli drag, settle, steps --add):
#   examples/overhand-steps.ovu      a straight rope tied into an overhand knot (identifies as the trefoil)
#   examples/square-knot-steps.ovu   two straight ropes tied into a square knot (3_1#3_1*)
#   examples/bowline-steps.ovu       a straight rope tied into a bowline (6_3, joined over the eye)
#
# Run from the repository root after a build:
#   bash examples/make_steps_examples.sh [path/to/overunder-cli]
# (default: build/bin/overunder-cli). The result is deterministic: the same build gives the same files.
# Each generator checks the final step with `identify` and writes nothing unless it is the named knot.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
CLI=${1:-build/bin/overunder-cli}
OUT=${OUT:-examples} # where the examples are written
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

# A straight rope of N spheres of radius 0.5 along the x axis from x = X0 to X1, resting on the ground.
straight_rope() { # id name color N X0 X1 Y
    local id=$1 name=$2 color=$3 n=$4 x0=$5 x1=$6 y=$7
    printf '    {\n      "kind": "rope", "id": "%s", "name": "%s", "color": "%s",\n' "$id" "$name" "$color"
    printf '      "visible": true, "active": true, "radius": 0.5, "closed": false,\n      "points": [\n'
    awk -v n="$n" -v x0="$x0" -v x1="$x1" -v y="$y" 'BEGIN {
        for (i = 0; i < n; ++i) {
            printf "        [%.6f, %.6f, 0.5]%s\n", x0 + (x1 - x0) * i / (n - 1), y, (i + 1 < n ? "," : "")
        }
    }'
    printf '      ]\n    }'
}

# A fixed object's JSON: post ID X Y RADIUS HEIGHT, rod ID X0,Y0,Z0 X1,Y1,Z1 RADIUS, ring ID X,Y,Z NX,NY,NZ R TUBE.
post() { printf '    { "kind": "post", "id": "%s", "name": "Post", "center": [%s, %s], "radius": %s, "height": %s }' "$@"; }
rod() { printf '    { "kind": "rod", "id": "%s", "name": "Rail", "from": [%s], "to": [%s], "radius": %s }' "$@"; }
ring() {
    printf '    { "kind": "ring", "id": "%s", "name": "Ring", "center": [%s], "normal": [%s], "radius": %s, "tube": %s }' "$@"
}

# straight_scene FILE "ID NAME COLOR N X0 X1 Y" ... ["post|rod|ring ARGS..."]: a scene of straight ropes (one
# quoted spec each) and fixed objects (version 2 when there is one).
straight_scene() {
    local file=$1 spec first=1 version=1
    shift
    for spec in "$@"; do
        [[ $spec == post* || $spec == rod* || $spec == ring* ]] && version=2
    done
    {
        printf '{\n  "format": "overunder-scene",\n  "version": %d,\n  "objects": [\n' "$version"
        for spec in "$@"; do
            ((first)) || printf ',\n'
            first=0
            if [[ $spec == post* || $spec == rod* || $spec == ring* ]]; then
                eval "$spec"
            else
                eval "straight_rope $spec"
            fi
        done
        printf '\n  ]\n}\n'
    } >"$file"
}

# drag SCENE OBJECT SPHERE X,Y [--under]: one drag of the CLI, in place.
drag() {
    local scene=$1 object=$2 sphere=$3 to=$4
    shift 4
    "$CLI" drag "$scene" --object "$object" --fraction "$sphere" --to "$to" "$@" -o "$WORK/next.ovu" >/dev/null
    mv "$WORK/next.ovu" "$scene"
}

# step SCENE CAPTION: record the scene as the next tying step, in place, once `check` finds it whole.
step() {
    if ! "$CLI" check "$1" >"$WORK/check.txt"; then
        echo "make_steps_examples.sh: the step \"$2\" is not whole:" >&2
        cat "$WORK/check.txt" >&2
        return 1
    fi
    "$CLI" steps "$1" --add "$2" -o "$WORK/next.ovu" >/dev/null
    mv "$WORK/next.ovu" "$1"
}

# --- Overhand knot ---------------------------------------------------------------------------------------
# The working end is sphere 0 at x = -20; the rope runs to x = 36, long because it follows its end: each drag
# draws the standing part in along its length (the same sequence as TestDrag::tyingAnOverhandKnot).
overhand() {
    local scene=$WORK/overhand.ovu
    straight_scene "$scene" 'rope-1 "Rope" "#2980b9" 225 -20 36 0'
    step "$scene" "A straight rope; the working end is on the left"
    drag "$scene" rope-1 0 -20,7
    step "$scene" "Lift the working end"
    drag "$scene" rope-1 0 -11.6,7
    step "$scene" "Bring it round to the right"
    drag "$scene" rope-1 0 -11.6,-4.2
    step "$scene" "Down over the standing part: a loop"
    drag "$scene" rope-1 0 -15.8,-4.2
    step "$scene" "Left, below the standing part"
    drag "$scene" rope-1 0 -15.8,2.8 --under
    step "$scene" "Up under the standing part, into the loop"
    drag "$scene" rope-1 0 -15.8,9.8
    "$CLI" settle "$scene" -o "$scene" >/dev/null # let go, and the knot comes to rest
    step "$scene" "Out over the top of the loop: the overhand knot"
    check "$scene" overhand-steps "3_1 3_1*"
}

# --- Square knot -----------------------------------------------------------------------------------------
# Two ropes: the blue one's working end is its last sphere (224) at x = 6, y = 3; it is folded into a bight
# turning at x = 9. The red one's working end is sphere 0 at x = 16, y = 1.5: it comes in over the bight's
# turn, up under the bight's upper leg, round the left over both legs, back in under the lower leg and out
# over the turn beside itself. The two bights interlock: the square (reef) knot, 3_1#3_1*.
square_knot() {
    local scene=$WORK/square-knot.ovu
    straight_scene "$scene" 'rope-1 "Blue rope" "#2980b9" 225 -50 6 3' 'rope-2 "Red rope" "#c0392b" 305 16 92 1.5'
    step "$scene" "Two straight ropes; the working ends are in the middle"
    drag "$scene" rope-1 224 8.1,2.1
    drag "$scene" rope-1 224 9,0
    drag "$scene" rope-1 224 8.1,-2.1
    drag "$scene" rope-1 224 6,-3
    drag "$scene" rope-1 224 -16,-3
    step "$scene" "Fold the blue end back into a bight"
    drag "$scene" rope-2 0 0,1.5
    step "$scene" "Lay the red end over the turn of the bight, into it"
    drag "$scene" rope-2 0 0,6 --under
    drag "$scene" rope-2 0 -6,6
    step "$scene" "Up under the upper blue leg"
    local deg
    for deg in 120 150 180 210 240 270; do
        drag "$scene" rope-2 0 "$(awk -v d="$deg" 'BEGIN { t = d * atan2(0, -1) / 180;
            printf "%.6f,%.6f", -6 + 6 * cos(t), 6 * sin(t) }')"
    done
    step "$scene" "Round the left, over both blue legs"
    drag "$scene" rope-2 0 0,-6
    drag "$scene" rope-2 0 0,-1.5 --under
    step "$scene" "Back in under the lower blue leg"
    drag "$scene" rope-2 0 16,-1.5
    step "$scene" "Out over the turn beside itself: the square knot"
    check "$scene" square-knot-steps "3_1#3_1*"
}

# --- Bowline ---------------------------------------------------------------------------------------------
# The working end is sphere 0 at x = -7.5; the standing part runs to x = 140 (it is drawn in a long way: all
# the rope behind the end slides through the small loop and the eye as the end is threaded). The small loop
# is a circle of radius 7.5 laid with the working side over the standing part; the end leads round a large
# eye, comes up through the small loop (under its near side, over its far side), goes round behind the
# standing part, back over the eye's leg and down through the small loop beside itself, ending inside the
# eye. Joined outside the picture (the closing arc over everything, so over the eye), the bowline is 6_3.
bowline() {
    local scene=$WORK/bowline.ovu
    straight_scene "$scene" 'rope-1 "Rope" "#2980b9" 591 -7.5 140 0'
    step "$scene" "A straight rope; the working end is on the left"
    drags "$scene" -11.25,1.005 -13.995,3.75 -15,7.5 -13.995,11.25 -11.25,13.995 -7.5,15 -3.75,13.995 \
        -1.005,11.25 0,7.5 0,-3.75
    step "$scene" "A small loop, the working side laid over the standing part"
    drags "$scene" -2.25,-6.75 -6.75,-8.7 -12.75,-8.7 -17.25,-6.3 -18.75,-1.5 -18,3.75 -15.75,6.75
    step "$scene" "Lead the end round into a large eye"
    drag "$scene" rope-1 0 -6.75,7.2 --under
    drag "$scene" rope-1 0 4.5,7.2
    step "$scene" "Up through the small loop: under its near side, over its far side"
    drag "$scene" rope-1 0 4.5,-3.75 --under
    step "$scene" "Round behind the standing part"
    drags "$scene" -6,-3.75 -6,4.2
    step "$scene" "Over the leg of the eye and down into the small loop"
    drag "$scene" rope-1 0 -12.6,4.2 --under
    step "$scene" "Out under the loop beside itself, into the eye: the bowline"
    check "$scene" bowline-steps "6_3"
}

# drags SCENE X,Y...: drags of the working end (sphere 0 of rope-1) through the points in turn, over.
drags() {
    local scene=$1 to
    shift
    for to in "$@"; do
        drag "$scene" rope-1 0 "$to"
    done
}

# check SCENE NAME "KNOTS" [FIXTURE LINKING]: the last step must identify as one of KNOTS (and the rope's linking
# number with FIXTURE be ±LINKING: its number of turns round it); then it becomes examples/NAME.ovu.
check() {
    local scene=$1 name=$2 knot linking
    "$CLI" identify "$scene" --json >"$WORK/identify.json"
    knot=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["knot"])' "$WORK/identify.json")
    if [[ " $3 " != *" $knot "* ]]; then
        echo "make_steps_examples.sh: $name gives $knot, not one of $3; nothing written" >&2
        return 1
    fi
    if (($# > 3)); then
        linking=$(python3 -c 'import json, sys
report = json.load(open(sys.argv[1]))
print(",".join(str(abs(f["linking_number"])) for f in report.get("fixtures", []) if f["fixture"] == sys.argv[2]))' \
            "$WORK/identify.json" "$4")
        if [[ $linking != "$5" ]]; then
            echo "make_steps_examples.sh: $name lies ${linking:-0} times round $4, not $5; nothing written" >&2
            return 1
        fi
        knot="$knot, $linking round $4"
    fi
    cp "$scene" "$OUT/$name.ovu"
    echo "$OUT/$name.ovu: $knot"
}

# Sourced (to try one generator: OUT=/tmp/x; source examples/make_steps_examples.sh; overhand), it stops here.
[[ ${BASH_SOURCE[0]} == "$0" ]] || return 0

overhand
square_knot
bowline
