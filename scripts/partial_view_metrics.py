#!/usr/bin/env python3
"""Partial-view measures of `vnect run --json` pose lines (docs/fitting.md, "Partial views").

  partial_view_metrics.py RUN.jsonl --image-size WxH [--fov-deg 54] [--reference FULL.jsonl]

Prints, for RUN: frames tracked; per joint the network's mean keypoint confidence and the mean
"joint_confidence" (when present); the median distance of the fitted joints' projection to the
network's confident keypoints (confidence >= 0.5), px; the fitted 2D motion's mean |second
difference| against the raw keypoints' on the same confident joints (ratio > 1: the fit is
steadier), over all of them and per joint; the smallest joint depth, mm; per joint the mean
|second difference| of the root-relative fitted joints, mm/frame². With --reference (a run on the uncropped video, same
frames): per joint the median distance of the root-relative fitted joints to the reference's, mm.
Per-frame medians and the worst frames are given for the reprojection and that distance.
Standard library only.
"""
import argparse
import json
import math
import statistics
import sys

JOINTS = ["head_top", "neck", "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow",
          "l_wrist", "r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle", "pelvis",
          "spine", "head", "r_hand", "l_hand", "r_toe", "l_toe"]
UPPER = ["head_top", "neck", "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow",
         "l_wrist", "head"]
LEGS = ["r_knee", "r_ankle", "l_knee", "l_ankle"]
CONFIDENT = 0.5


def load(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def tracked(line):
    return line["state"] != "untracked"


def project(p, camera):
    f, cx, cy = camera
    return (f * p[0] / p[2] + cx, f * p[1] / p[2] + cy) if p[2] > 1.0 else None


def dist(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def second_difference(a, b, c):
    return math.sqrt(sum((x - 2 * y + z) ** 2 for x, y, z in zip(a, b, c)))


def median(values):
    return statistics.median(values) if values else float("nan")


def mean(values):
    return statistics.fmean(values) if values else float("nan")


def worst(value_of_frame, count=8):
    """The `count` frames with the largest values, [[frame, value], ...], largest first."""
    ranked = sorted(value_of_frame.items(), key=lambda item: -item[1])[:count]
    return [[frame, round(value, 1)] for frame, value in ranked]


def report(lines, camera, size, reference=None):
    out = {"frames": len(lines), "tracked": sum(1 for l in lines if tracked(l))}
    poses = [l for l in lines if tracked(l)]
    out["keypoint_confidence"] = {
        name: round(mean([p["keypoints_2d"][j][2] for p in poses]), 3)
        for j, name in enumerate(JOINTS)}
    if poses and "joint_confidence" in poses[0]:
        out["joint_confidence"] = {
            name: round(mean([p["joint_confidence"][j] for p in poses]), 3)
            for j, name in enumerate(JOINTS)}
    reprojection = []
    reprojection_of_frame = {}
    min_depth = math.inf
    for p in poses:
        first = len(reprojection)
        for j in range(len(JOINTS)):
            z = p["joints_3d_global"][j][2]
            min_depth = min(min_depth, z)
            k = p["keypoints_2d"][j]
            if k[2] >= CONFIDENT:
                uv = project(p["joints_3d_global"][j], camera)
                reprojection.append(dist(uv, k[:2]) if uv else 1e6)
        if len(reprojection) > first:
            reprojection_of_frame[p["frame"]] = median(reprojection[first:])
    out["reprojection_median_px"] = round(median(reprojection), 2)
    out["reprojection_per_frame_median_px"] = round(median(list(reprojection_of_frame.values())), 2)
    out["reprojection_worst_frames_px"] = worst(reprojection_of_frame)
    out["min_joint_depth_mm"] = round(min_depth, 1)
    # 2D steadiness on consecutive tracked frames where the joint is confidently seen in all three.
    fitted_2d, raw_2d = [], []
    fitted_2d_of = {name: [] for name in JOINTS}
    raw_2d_of = {name: [] for name in JOINTS}
    accel = {name: [] for name in JOINTS}
    by_frame = {l["frame"]: l for l in lines}
    for p in poses:
        a, c = by_frame.get(p["frame"] - 1), by_frame.get(p["frame"] + 1)
        if not (a and c and tracked(a) and tracked(c)):
            continue
        for j, name in enumerate(JOINTS):
            accel[name].append(second_difference(a["joints_3d"][j], p["joints_3d"][j],
                                                 c["joints_3d"][j]))
            if min(x["keypoints_2d"][j][2] for x in (a, p, c)) < CONFIDENT:
                continue
            uv = [project(x["joints_3d_global"][j], camera) for x in (a, p, c)]
            if None in uv:
                continue
            fitted_2d_of[name].append(second_difference(*uv))
            raw_2d_of[name].append(second_difference(*(x["keypoints_2d"][j][:2] for x in (a, p, c))))
            fitted_2d.append(fitted_2d_of[name][-1])
            raw_2d.append(raw_2d_of[name][-1])
    out["fitted_2d_second_difference_px"] = round(mean(fitted_2d), 3)
    out["raw_2d_second_difference_px"] = round(mean(raw_2d), 3)
    out["raw_over_fitted_2d"] = round(mean(raw_2d) / mean(fitted_2d), 2) if fitted_2d else None
    # Per joint, where it was confidently seen in enough frames to say (10 triples).
    out["raw_over_fitted_2d_per_joint"] = {
        name: round(mean(raw_2d_of[name]) / mean(fitted_2d_of[name]), 2)
        for name in JOINTS if len(fitted_2d_of[name]) >= 10}
    out["second_difference_mm"] = {name: round(mean(v), 2) for name, v in accel.items()}
    if reference is not None:
        ref = {l["frame"]: l for l in reference if tracked(l)}
        both = [p for p in poses if p["frame"] in ref]
        out["frames_in_both"] = len(both)
        out["distance_to_reference_mm"] = {
            name: round(median([dist(p["joints_3d"][j], ref[p["frame"]]["joints_3d"][j])
                                for p in both]), 1)
            for j, name in enumerate(JOINTS)}
        upper_of_frame = {
            p["frame"]: [dist(p["joints_3d"][JOINTS.index(n)],
                              ref[p["frame"]]["joints_3d"][JOINTS.index(n)]) for n in UPPER]
            for p in both}
        out["upper_body_distance_median_mm"] = round(median(
            [d for distances in upper_of_frame.values() for d in distances]), 1)
        upper_of_frame = {frame: median(d) for frame, d in upper_of_frame.items()}
        out["upper_body_distance_per_frame_median_mm"] = round(median(
            list(upper_of_frame.values())), 1)
        out["upper_body_distance_worst_frames_mm"] = worst(upper_of_frame)
    out["states"] = "".join("." if not tracked(l) else "T" for l in lines)
    if poses and "joint_confidence" in poses[0]:
        # Where the joints marked unseen are put: inside the image or outside it.
        unseen = [project(p["joints_3d_global"][j], camera)
                  for p in poses for j in range(len(JOINTS)) if p["joint_confidence"][j] < 0.5]
        width, height = size
        out["unseen_joints_projected_inside_image"] = round(mean(
            [1.0 if uv and 0 <= uv[0] < width and 0 <= uv[1] < height else 0.0 for uv in unseen]),
            3) if unseen else None
    out["legs_second_difference_mean_mm"] = round(mean([out["second_difference_mm"][n]
                                                        for n in LEGS]), 2)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run")
    parser.add_argument("--image-size", required=True, help="WxH of the video the run read")
    parser.add_argument("--fov-deg", type=float, default=54.0)
    parser.add_argument("--focal-px", type=float, help="instead of --fov-deg (a --camera run)")
    parser.add_argument("--principal-point", help="cx,cy instead of the image centre")
    parser.add_argument("--reference")
    args = parser.parse_args()
    width, height = (int(v) for v in args.image_size.split("x"))
    f = args.focal_px or 0.5 * height / math.tan(math.radians(0.5 * args.fov_deg))
    cx, cy = (float(v) for v in args.principal_point.split(",")) if args.principal_point else (
        0.5 * width, 0.5 * height)
    reference = load(args.reference) if args.reference else None
    json.dump(report(load(args.run), (f, cx, cy), (width, height), reference), sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
