#!/usr/bin/env python3
"""Checks a --max-people run on a video of two people side by side against single-person runs on
each half alone (tests/multi_person_halves_test.sh): every frame has both people, tracked; each
keeps one id throughout (the person on the left is always the same id); and each person's 2D
keypoints are within a median MAX_MEDIAN_PX of the single-person run on their half.
Usage: check_people_halves.py PEOPLE.jsonl LEFT.jsonl RIGHT.jsonl HALF_WIDTH MAX_MEDIAN_PX"""
import json
import sys

import numpy as np


def read_lines(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def main():
    people_path, left_path, right_path = sys.argv[1:4]
    half_width, max_median_px = float(sys.argv[4]), float(sys.argv[5])
    people, left, right = read_lines(people_path), read_lines(left_path), read_lines(right_path)
    if not (len(people) == len(left) == len(right)) or not people:
        sys.exit(f"frame counts differ or are 0: {len(people)}, {len(left)}, {len(right)}")
    ids_by_side = {"left": set(), "right": set()}
    errors = {"left": [], "right": []}
    for line, single_left, single_right in zip(people, left, right):
        frame = line["frame"]
        found = line["people"]
        if len(found) != 2:
            sys.exit(f"frame {frame}: {len(found)} people, expected 2")
        for person in found:
            if person["state"] == "untracked":
                sys.exit(f"frame {frame}: person {person['id']} untracked")
        by_x = sorted(found, key=lambda p: np.mean([k[0] for k in p["keypoints_2d"]]))
        for side, person, single, offset in (("left", by_x[0], single_left, 0.0),
                                             ("right", by_x[1], single_right, half_width)):
            ids_by_side[side].add(person["id"])
            if single["state"] == "untracked":
                sys.exit(f"frame {frame}: the single-person run on the {side} half lost the person")
            ours = np.array(person["keypoints_2d"])[:, :2]
            theirs = np.array(single["keypoints_2d"])[:, :2] + [offset, 0.0]
            errors[side].extend(np.linalg.norm(ours - theirs, axis=1))
    for side in ("left", "right"):
        if len(ids_by_side[side]) != 1:
            sys.exit(f"the {side} person had ids {sorted(ids_by_side[side])}, expected one")
    if ids_by_side["left"] == ids_by_side["right"]:
        sys.exit("both people had the same id")
    for side in ("left", "right"):
        e = np.array(errors[side])
        print(f"{side}: id {ids_by_side[side].pop()}, keypoints vs the half alone: median "
              f"{np.median(e):.3f} px, p95 {np.percentile(e, 95):.3f} px, worst {e.max():.3f} px")
        if np.median(e) > max_median_px:
            sys.exit(f"{side}: median {np.median(e):.3f} px > {max_median_px} px")
    print(f"{len(people)} frames: both people tracked in every frame, one id each")


if __name__ == "__main__":
    main()
