#!/usr/bin/env python3
"""Grounding measures of `vnect run --json` pose lines on real video (docs/fitting.md, "Grounding").

  grounding_video_metrics.py RUN.jsonl --image-size WxH [--fov-deg 54] [--json]

Prints: frames, tracked frames, the first frame whose floor is known ("estimated" or "given");
over the tracked frames from then on, the fraction whose lowest foot point (ankles and toes of
"joints_3d_world", mm) is within 30 mm of the floor (y = 0), the lowest point's median and 5/95th
percentiles, and the same fraction after the first 3 s of a known floor; how far the floor normal
moves from the first known one (max and 95th percentile, degrees); the global jitter: the mean
|second difference| of the root and of all joints in camera space ("root_mm",
"joints_3d_global"), mm/frame²; and the median distance of the fitted joints' projection
(a pinhole camera of --fov-deg) to the network's confident keypoints (confidence >= 0.5) over
the 14 evaluation joints, px. Standard library only.
"""
import argparse
import json
import math
import statistics

FEET = [10, 19, 13, 20]  # r_ankle, r_toe, l_ankle, l_toe (core/joints.h).
EVAL = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]  # core/joints.h kEvalJoints.
CONFIDENT = 0.5
ON_FLOOR_MM = 30.0


def percentile(values, q):
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * (len(ordered) - 1) + 0.5))]


def second_difference(a, b, c):
    return math.sqrt(sum((x - 2 * y + z) ** 2 for x, y, z in zip(a, b, c)))


def angle_deg(n, m):
    dot = max(-1.0, min(1.0, sum(x * y for x, y in zip(n, m))))
    return math.degrees(math.acos(dot))


def measure(lines, width, height, fov_deg):
    f = 0.5 * height / math.tan(math.radians(fov_deg) / 2)
    cx, cy = 0.5 * width, 0.5 * height
    tracked = [l for l in lines if l["state"] != "untracked"]
    known = [l for l in tracked if l.get("ground", {}).get("state") in ("estimated", "given")
             and "joints_3d_world" in l]
    out = {"frames": len(lines), "tracked": len(tracked),
           "floor_known_frame": known[0]["frame"] if known else None}
    lowest = [min(l["joints_3d_world"][j][1] for j in FEET) for l in known]
    out["on_floor_fraction"] = (sum(abs(y) <= ON_FLOOR_MM for y in lowest) / len(lowest)
                                if lowest else float("nan"))
    out["lowest_median_mm"] = percentile(lowest, 0.5)
    out["lowest_p05_mm"] = percentile(lowest, 0.05)
    out["lowest_p95_mm"] = percentile(lowest, 0.95)
    if known:
        settled_us = known[0]["timestamp_us"] + 3_000_000
        late = [min(l["joints_3d_world"][j][1] for j in FEET) for l in known
                if l["timestamp_us"] >= settled_us]
        out["on_floor_fraction_after_3s"] = (sum(abs(y) <= ON_FLOOR_MM for y in late) / len(late)
                                             if late else float("nan"))
        first = known[0]["ground"]["normal"]
        moves = [angle_deg(first, l["ground"]["normal"]) for l in known]
        out["normal_moves_max_deg"] = max(moves)
        out["normal_moves_p95_deg"] = percentile(moves, 0.95)
    # Jitter over runs of consecutive tracked frames.
    root_dd, joint_dd = [], []
    for a, b, c in zip(lines, lines[1:], lines[2:]):
        if any(l["state"] == "untracked" for l in (a, b, c)):
            continue
        root_dd.append(second_difference(a["root_mm"], b["root_mm"], c["root_mm"]))
        joint_dd.extend(second_difference(p, q, r) for p, q, r in
                        zip(a["joints_3d_global"], b["joints_3d_global"], c["joints_3d_global"]))
    out["root_jitter_mm"] = statistics.fmean(root_dd) if root_dd else float("nan")
    out["joint_jitter_mm"] = statistics.fmean(joint_dd) if joint_dd else float("nan")
    distances = []
    for l in tracked:
        keypoints = l.get("keypoints_2d")
        if not keypoints:
            continue
        for j in EVAL:
            u, v, confidence = keypoints[j]
            p = l["joints_3d_global"][j]
            if confidence >= CONFIDENT and p[2] > 1.0:
                distances.append(math.hypot(f * p[0] / p[2] + cx - u, f * p[1] / p[2] + cy - v))
    out["reprojection_median_px"] = percentile(distances, 0.5)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run")
    parser.add_argument("--image-size", required=True, help="WxH")
    parser.add_argument("--fov-deg", type=float, default=54.0)
    parser.add_argument("--json", action="store_true", help="one JSON object instead of lines")
    args = parser.parse_args()
    width, height = (int(v) for v in args.image_size.split("x"))
    with open(args.run) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    result = measure(lines, width, height, args.fov_deg)
    if args.json:
        print(json.dumps(result))
        return
    for key, value in result.items():
        print(f"{key:28s} {value:.4g}" if isinstance(value, float) else f"{key:28s} {value}")


if __name__ == "__main__":
    main()
