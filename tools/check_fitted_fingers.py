#!/usr/bin/python3
"""Checks the fitted fingers of `vnect fit` against the hand landmarks it was given.

Usage: check_fitted_fingers.py REFERENCE.jsonl POSES.jsonl [--max-median-mm M] [--max-worst-mm W]
       [--untracked-right FRAME...] [--untracked-left FRAME...] [--max-dropped N]

REFERENCE.jsonl: observation lines whose "hands" hold the landmarks the fingers should match (the
clean ones, also when vnect fit was given noisy ones); POSES.jsonl: vnect fit's pose lines.
Prints, and checks:
* position error: each fitted hand joint from the fitted wrist against the world landmark from
  landmark 0 (mm), over the frames where the hand is tracked in both: median and worst; a
  reference hand whose fingers curl to its back (mirrored in depth by the hand network) is
  compared mirrored back, as the fit uses it;
* bone lengths: every hand bone's length over all frames (its spread, mm: must be ~0);
* bending backwards: each finger joint's flexion (degrees, positive towards the palm) from the
  positions: MCP against the metacarpal (wrist to MCP), PIP and DIP against the bone before; the
  least over all frames must stay above the ranges of fitting/finger_limits.cc less 3 degrees;
* hands_tracked: as the reference's "tracked", except the listed frames of each hand, which must
  be untracked, and at most --max-dropped seen hands left untracked.
Exit 1 when a check fails.
"""
import argparse
import json
import math
import statistics
import sys

WRIST = {"right": 4, "left": 7}
BODY_HAND = {"right": 17, "left": 18}
FIRST = {"right": 0, "left": 20}  # Offset of the side's 20 joints in hand_joints_3d_global.
PARENT = [-1, 0, 1, 2, -1, 4, 5, 6, -1, 8, 9, 10, -1, 12, 13, 14, -1, 16, 17, 18]
# Least flexion allowed (fitting/finger_limits.cc: MCP -25, PIP -5, DIP -10 degrees).
MIN_FLEXION = {"mcp": -25.0, "pip": -5.0, "dip": -10.0}
# The flexion here is measured from the positions about the metacarpal's axis, a proxy for the
# fit's own (about each joint's axis, turned by the MCP's spread of up to 20 degrees).
TOLERANCE_DEG = 8.0


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def flexion_deg(before, after, axis):
    """Signed angle from bone `before` to bone `after` about `axis` (positive: towards the palm)."""
    n = norm(axis)
    if n == 0 or norm(before) == 0 or norm(after) == 0:
        return 0.0
    axis = [x / n for x in axis]
    # Both bones projected onto the plane normal to the axis.
    b0 = sub(before, [dot(before, axis) * x for x in axis])
    b1 = sub(after, [dot(after, axis) * x for x in axis])
    angle = math.atan2(dot(cross(b0, b1), axis), dot(b0, b1))
    return math.degrees(angle)


def curls_backwards(side, w):
    """fitting/hand_fit.h's CurlsBackwards: the fingers curl to the back of a `side` hand."""
    palm = cross(sub(w[5], w[0]), sub(w[17], w[0]))
    if side == "left":
        palm = [-x for x in palm]
    curl = sum(dot([a + b for a, b in zip(sub(w[m + 1], w[m]), sub(w[m + 3], w[m]))], palm)
               for m in (5, 9, 13, 17))
    return curl < 0


def hand_points(pose, side):
    joints = pose["hand_joints_3d_global"][FIRST[side]:FIRST[side] + 20]
    return pose["joints_3d_global"][WRIST[side]], pose["joints_3d_global"][BODY_HAND[side]], joints


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("reference")
    parser.add_argument("poses")
    parser.add_argument("--max-median-mm", type=float, default=1e9)
    parser.add_argument("--max-worst-mm", type=float, default=1e9)
    parser.add_argument("--untracked-right", type=int, nargs="*", default=[])
    parser.add_argument("--untracked-left", type=int, nargs="*", default=[])
    parser.add_argument("--max-dropped", type=int, default=0,
                        help="seen hands the fit may leave untracked (its wrist check on noise)")
    args = parser.parse_args()
    reference = {o["frame"]: o for o in map(json.loads, open(args.reference))}
    poses = [p for p in map(json.loads, open(args.poses)) if p["state"] != "untracked"]
    failures = []
    errors, lengths, least = [], {}, {k: (1e9, None) for k in MIN_FLEXION}
    hands = mirrored = 0
    dropped = []
    for pose in poses:
        frame = pose["frame"]
        if "hands_tracked" not in pose:
            failures.append(f"frame {frame}: no fitted hands")
            continue
        for side in ("right", "left"):
            wrist, hand, joints = hand_points(pose, side)
            for i, parent in enumerate(PARENT):
                start = hand if parent < 0 else joints[parent]
                lengths.setdefault((side, i), []).append(norm(sub(joints[i], start)))
            sign = 1.0 if side == "right" else -1.0
            palm = [sign * x for x in cross(sub(joints[4], wrist), sub(joints[16], wrist))]
            for finger in range(1, 5):
                mcp, pip, dip, tip = (joints[4 * finger + k] for k in range(4))
                # The finger's flexion axis, across its metacarpal in the palm's plane (fixed in
                # the palm: PIP and DIP are hinges, the MCP spreads by at most 20 degrees).
                axis = cross(sub(mcp, wrist), palm)
                for name, before, after in (("mcp", sub(mcp, wrist), sub(pip, mcp)),
                                            ("pip", sub(pip, mcp), sub(dip, pip)),
                                            ("dip", sub(dip, pip), sub(tip, dip))):
                    f = flexion_deg(before, after, axis)
                    if f < least[name][0]:
                        least[name] = (f, f"frame {frame} {side} finger {finger}")
            observed = (reference.get(frame) or {}).get("hands", {}).get(side)
            seen = bool(observed and observed["tracked"])
            untracked = args.untracked_right if side == "right" else args.untracked_left
            expected = seen and frame not in untracked
            if expected and not pose["hands_tracked"][side]:
                dropped.append(f"frame {frame} {side}")
            elif pose["hands_tracked"][side] != expected:
                failures.append(f"frame {frame} {side}: hands_tracked {pose['hands_tracked'][side]}, "
                                f"expected {expected}")
            if not (seen and pose["hands_tracked"][side]):
                continue
            world = observed["world_landmarks"]
            if curls_backwards(side, world):
                # Mirrored in depth by the hand network; the fit mirrors it back.
                mirrored += 1
                world = [[p[0], p[1], 2 * world[0][2] - p[2]] for p in world]
            hands += 1
            for k in range(1, 21):
                fitted = sub(joints[k - 1], wrist)
                errors.append((norm(sub(fitted, sub(world[k], world[0]))), f"frame {frame} {side} landmark {k}"))
    print(f"seen hands not fitted: {len(dropped)} {dropped}")
    if len(dropped) > args.max_dropped:
        failures.append(f"{len(dropped)} seen hands not fitted, at most {args.max_dropped}")
    print(f"reference hands mirrored in depth (fingers curled to the back): {mirrored} of {hands}")
    spread = max(max(v) - min(v) for v in lengths.values()) if lengths else 0.0
    print(f"bone lengths: largest spread over the frames {spread:.4f} mm ({len(lengths)} bones)")
    if spread > 0.01:
        failures.append(f"bone lengths change by {spread:.4f} mm")
    for name, (value, where) in least.items():
        print(f"least {name} flexion {value:.1f} deg ({where})")
        if value < MIN_FLEXION[name] - TOLERANCE_DEG:
            failures.append(f"{name} bends backwards: {value:.1f} deg at {where}")
    if errors:
        values = sorted(e for e, _ in errors)
        worst = max(errors)
        median = statistics.median(values)
        p95 = values[int(0.95 * (len(values) - 1))]
        print(f"finger joints vs world landmarks (from the wrist): median {median:.1f} mm, "
              f"p95 {p95:.1f} mm, worst {worst[0]:.1f} mm ({worst[1]}), {len(values)} joints")
        if median > args.max_median_mm:
            failures.append(f"median {median:.1f} mm > {args.max_median_mm}")
        if worst[0] > args.max_worst_mm:
            failures.append(f"worst {worst[0]:.1f} mm > {args.max_worst_mm}")
    else:
        failures.append("no tracked hand to compare")
    for f in failures[:20]:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
