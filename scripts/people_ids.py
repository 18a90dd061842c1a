#!/usr/bin/env python3
"""Who `vnect run --max-people N --json` followed, from its pose lines (docs/run.md, "Several
people"): how many frames had how many people, and each id's runs of frames."""
import argparse
import collections
import json


def runs(frames):
    """[(first, last), ...] of consecutive frame numbers."""
    out = []
    for f in sorted(frames):
        if out and f == out[-1][1] + 1:
            out[-1][1] = f
        else:
            out.append([f, f])
    return [tuple(r) for r in out]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("poses", help="pose lines of a run with --max-people > 1")
    args = parser.parse_args()
    per_frame = collections.Counter()
    frames_of = collections.defaultdict(list)
    total = 0
    with open(args.poses) as f:
        for line in f:
            if not line.strip():
                continue
            frame = json.loads(line)
            total += 1
            tracked = [p for p in frame["people"] if p["state"] != "untracked"]
            per_frame[len(tracked)] += 1
            for person in tracked:
                frames_of[person["id"]].append(frame["frame"])
    print(f"frames {total}; people per frame: " +
          ", ".join(f"{n} in {per_frame[n]}" for n in sorted(per_frame)))
    for person_id in sorted(frames_of):
        spans = ", ".join(f"{a}-{b}" for a, b in runs(frames_of[person_id]))
        print(f"  id {person_id}: {len(frames_of[person_id])} frames ({spans})")


if __name__ == "__main__":
    main()
