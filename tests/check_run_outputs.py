#!/usr/bin/env python3
"""Checks the outputs of one `vnect run` after it ended (normally, on an error, or on a signal):
every pose line parses and the lines' frames increase; the BVH's "Frames:" equals its MOTION lines;
the overlay decodes with ffprobe. All hold the same number of frames, printed on stdout.

Usage: check_run_outputs.py [--json P] [--bvh P] [--overlay P] [--frames N]
(--frames: the count they must hold; without it they must agree with each other.)
"""
import argparse
import json
import subprocess
import sys


def fail(message):
    print(f"FAILED: {message}")
    sys.exit(1)


def json_frames(path):
    frames = []
    with open(path) as lines:
        for number, line in enumerate(lines, 1):
            try:
                frames.append(json.loads(line)["frame"])
            except (ValueError, KeyError) as e:
                fail(f"{path}:{number} is not a pose line: {e}")
    if any(b <= a for a, b in zip(frames, frames[1:])):
        fail(f"{path}: frames do not increase")
    return len(frames)


def bvh_frames(path):
    with open(path) as f:
        text = f.read()
    if "MOTION" not in text:
        fail(f"{path} has no MOTION section")
    motion = text.split("MOTION", 1)[1].strip().splitlines()
    if len(motion) < 2 or not motion[0].startswith("Frames:") or not motion[1].startswith("Frame Time:"):
        fail(f"{path}: MOTION does not start with Frames: and Frame Time:")
    stated = int(motion[0].split()[1])
    rows = [row for row in motion[2:] if row.strip()]
    channels = {len(row.split()) for row in rows}
    if len(channels) > 1:
        fail(f"{path}: motion lines have different lengths {sorted(channels)} (cut short?)")
    if stated != len(rows):
        fail(f"{path}: 'Frames: {stated}' but {len(rows)} motion lines")
    return stated


def overlay_frames(path):
    probe = subprocess.run(
        ["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
         "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", path],
        capture_output=True, text=True)
    if probe.returncode != 0 or probe.stderr.strip():
        fail(f"ffprobe cannot decode {path} cleanly: {probe.stderr.strip()}")
    return int(probe.stdout.strip().split(",")[0])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--json")
    parser.add_argument("--bvh")
    parser.add_argument("--overlay")
    parser.add_argument("--frames", type=int)
    args = parser.parse_args()
    counts = {}
    if args.json:
        counts["pose lines"] = json_frames(args.json)
    if args.bvh:
        counts["BVH frames"] = bvh_frames(args.bvh)
    if args.overlay:
        counts["overlay frames"] = overlay_frames(args.overlay)
    if not counts:
        fail("no output to check")
    expected = args.frames if args.frames is not None else next(iter(counts.values()))
    for what, count in counts.items():
        if count != expected:
            fail(f"{what}: {count}, expected {expected} ({counts})")
    if expected == 0:
        fail(f"the outputs hold no frame ({counts})")
    print(expected)


if __name__ == "__main__":
    main()
