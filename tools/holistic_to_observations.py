#!/usr/bin/python3
"""Observation lines (docs/data_formats.md) from MediaPipe Holistic's reference outputs.

Reads data/mediapipe_reference/holistic/.../*.json (its README has the fields) in file-name order
and writes one observation line per file with a person: the 21 joints from the 33 pose landmarks
(the mapping of src/vnect/regressor/blazepose/joint_mapping.cc) and the "hands" field
(src/vnect/io/hands_json.h) from the hand landmarks. The test input of the finger fit before the
project's own hand path runs.

Usage: holistic_to_observations.py OUT.jsonl REFERENCE.json...
Frames are numbered by their order; timestamps are the files' timestamp_ms (photos: 1 s apart).
"""
import json
import sys

# Pose landmark ids (BlazePose's 33).
NOSE, L_EAR, R_EAR = 0, 7, 8
L_SHOULDER, R_SHOULDER, L_ELBOW, R_ELBOW, L_WRIST, R_WRIST = 11, 12, 13, 14, 15, 16
L_PINKY, R_PINKY, L_INDEX, R_INDEX = 17, 18, 19, 20
L_HIP, R_HIP, L_KNEE, R_KNEE, L_ANKLE, R_ANKLE = 23, 24, 25, 26, 27, 28
L_FOOT, R_FOOT = 31, 32

# Joint (core/joints.h order) = mean of two landmarks; head_top and spine derived below.
SOURCES = [
    (L_EAR, R_EAR), (L_SHOULDER, R_SHOULDER), (R_SHOULDER, R_SHOULDER), (R_ELBOW, R_ELBOW),
    (R_WRIST, R_WRIST), (L_SHOULDER, L_SHOULDER), (L_ELBOW, L_ELBOW), (L_WRIST, L_WRIST),
    (R_HIP, R_HIP), (R_KNEE, R_KNEE), (R_ANKLE, R_ANKLE), (L_HIP, L_HIP), (L_KNEE, L_KNEE),
    (L_ANKLE, L_ANKLE), (L_HIP, R_HIP), (L_HIP, R_HIP), (L_EAR, R_EAR), (R_PINKY, R_INDEX),
    (L_PINKY, L_INDEX), (R_FOOT, R_FOOT), (L_FOOT, L_FOOT)]
HEAD_TOP, NECK, PELVIS, SPINE, HEAD = 0, 1, 14, 15, 16
HEAD_TOP_EXTENSION = 0.6  # joint_mapping.h's kHeadTopExtension.


def joints(points):
    out = [[0.5 * (points[a][i] + points[b][i]) for i in range(3)] for a, b in SOURCES]
    out[HEAD_TOP] = [out[HEAD][i] + HEAD_TOP_EXTENSION * (out[HEAD][i] - out[NECK][i]) for i in range(3)]
    out[SPINE] = [0.5 * (out[PELVIS][i] + out[NECK][i]) for i in range(3)]
    return out


def hand(reference, side):
    steps = reference.get(side + "_hand")
    if steps is None or steps.get("roi_from_pose") is None:
        return None  # Not looked for: the pose wrist is not visible.
    image = reference.get(side + "_hand_landmarks")
    world = reference.get(side + "_hand_world_landmarks")
    score = round(float(steps.get("presence_score") or 0.0), 4)
    if image is None or world is None:
        zero = [[0.0, 0.0, 0.0]] * 21
        return {"landmarks": zero, "world_landmarks": zero, "tracked": False, "score": score}
    width = reference["width"]
    return {"landmarks": [[p["x"], p["y"], p["z"] * width] for p in image],
            "world_landmarks": [[1000.0 * p["x"], 1000.0 * p["y"], 1000.0 * p["z"]] for p in world],
            "tracked": True, "score": score}


def observation(reference, frame, timestamp_us):
    image = [(p["x"], p["y"], 0.0) for p in reference["pose_landmarks"]]
    world = [(1000.0 * p["x"], 1000.0 * p["y"], 1000.0 * p["z"]) for p in reference["pose_world_landmarks"]]
    confidence = [min(p["visibility"], p["presence"]) for p in reference["pose_landmarks"]]
    keypoints = joints(image)
    joints_mm = joints(world)
    pelvis = joints_mm[PELVIS]
    lines = []
    for j, (a, b) in enumerate(SOURCES):
        c = min(confidence[a], confidence[b])
        if j in (HEAD_TOP, SPINE):
            c = min(c, confidence[L_SHOULDER], confidence[R_SHOULDER])
        lines.append([keypoints[j][0], keypoints[j][1], c])
    return {"frame": frame, "timestamp_us": timestamp_us,
            "image_size": [reference["width"], reference["height"]], "keypoints_2d": lines,
            "joints_3d": [[p[i] - pelvis[i] for i in range(3)] for p in joints_mm],
            "hands": {"left": hand(reference, "left"), "right": hand(reference, "right")}}


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    with open(argv[1], "w") as out:
        for frame, path in enumerate(sorted(argv[2:])):
            with open(path) as f:
                reference = json.load(f)
            if not reference.get("detected"):
                continue
            timestamp_us = int(reference.get("timestamp_ms", frame * 1000)) * 1000
            if reference.get("mode") != "video":
                timestamp_us = frame * 1_000_000
            out.write(json.dumps(observation(reference, frame, timestamp_us)) + "\n")


if __name__ == "__main__":
    main(sys.argv)
