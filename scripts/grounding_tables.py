#!/usr/bin/env python3
"""Tables of scripts/grounding_table.sh from its per-(clip, noise setting) JSON results.

Each result: {"clip", "noise", "info" (vnect synth --info), "raw", "fit", "fit_height"
(vnect eval --json of the raw baseline, the fit without a height, the fit at the true stature;
fit_height null when not run)}. The thresholds are issue 13's "must show" (README explains them).
"""
import argparse
import glob
import json
import os

DASH = "—"

# Issue 13's thresholds.
MPJPE_RATIO_MAX = 0.8       # global MPJPE fit / raw
DEPTH_RATIO_MAX = 0.8       # root-depth error fit / raw
ACCEL_RATIO_MIN = 3.0       # accel error raw / fit
BONE_STD_MAX_MM = 0.1
FS_MEAN_MAX = 15.0          # mm/frame, mean over clips (per setting)
FS_CLIP_MAX = 25.0          # mm/frame, every clip
TOE_FRAMES_MAX = 0.01       # fraction of frames with a toe > 30 mm below the floor
SIZE_ERROR_MAX = 0.02       # |size ratio − 1| with the true height


# Short codes of the thresholds for the per-clip table's "fails" column.
CODES = {
    "MPJPE ≤ 0.8× raw": "M",
    "root depth ≤ 0.8× raw": "D",
    "accel. ≤ raw / 3": "A",
    "PCK ≥ raw": "P",
    "bone std ≤ 0.1 mm": "B",
    "FS ≤ 25": "FS",
    "toes in floor ≤ 1 %": "T",
    "no contact in the air": "C",
    "size within 2 %": "S",
}


def checks(raw, fit, with_height):
    """Per-pair threshold results: name -> True / False / None (cannot be measured)."""
    c = {
        "MPJPE ≤ 0.8× raw": fit["mpjpe_mm"] <= MPJPE_RATIO_MAX * raw["mpjpe_mm"],
        "root depth ≤ 0.8× raw": fit["root_depth_error_mm"] <= DEPTH_RATIO_MAX * raw["root_depth_error_mm"],
        "accel. ≤ raw / 3": fit["accel_error_mm_per_frame2"] * ACCEL_RATIO_MIN <= raw["accel_error_mm_per_frame2"],
        "PCK ≥ raw": fit["pck"] >= raw["pck"],
        "bone std ≤ 0.1 mm": fit["bone_length_std_max_mm"] <= BONE_STD_MAX_MM,
        "FS ≤ 25": None if fit["foot_skating_mm_per_frame"] is None else fit["foot_skating_mm_per_frame"] <= FS_CLIP_MAX,
        "toes in floor ≤ 1 %": fit["toe_penetration_frame_fraction"] <= TOE_FRAMES_MAX,
        "no contact in the air": None if fit["airborne_contact_flags"] is None else fit["airborne_contact_flags"] == 0,
    }
    if with_height:
        c["size within 2 %"] = abs(fit["size_ratio"] - 1) <= SIZE_ERROR_MAX
    return c


def ratio(a, b):
    return a / b if b > 0 else float("inf")


def fmt(v, spec):
    return DASH if v is None else format(v, spec)


def load(results_dir):
    rows = [json.load(open(p)) for p in glob.glob(os.path.join(results_dir, "*.json"))]
    rows.sort(key=lambda r: (r["clip"], r["noise"]))
    return rows


def backend_table(rows, data):
    """Issue 2's table: default noise, no height (as scripts/backend_table.sh always made it)."""
    out = ["| clip | frames | MPJPE raw / fit (mm) | accel. error raw / fit (mm/frame²) | ratio | PCK@150 raw / fit | root depth err. raw / fit (mm) | bone std max fit (mm) | holds |",
           "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    holds = total = 0
    for r in rows:
        if r["noise"] != "default":
            continue
        raw, fit = r["raw"], r["fit"]
        accel = ratio(raw["accel_error_mm_per_frame2"], fit["accel_error_mm_per_frame2"])
        ok = (accel >= 3 and fit["mpjpe_mm"] < raw["mpjpe_mm"] and fit["pck"] > raw["pck"]
              and fit["bone_length_std_max_mm"] <= 0.1)
        holds += ok
        total += 1
        out.append(f'| {clip_name(r, data)} | {fit["matched_frames"]} | {raw["mpjpe_mm"]:.1f} / {fit["mpjpe_mm"]:.1f} | '
                   f'{raw["accel_error_mm_per_frame2"]:.1f} / {fit["accel_error_mm_per_frame2"]:.1f} | {accel:.1f}× | '
                   f'{raw["pck"]:.3f} / {fit["pck"]:.3f} | {raw["root_depth_error_mm"]:.0f} / {fit["root_depth_error_mm"]:.0f} | '
                   f'{fit["bone_length_std_max_mm"]:.4f} | {"yes" if ok else "**no**"} |')
    out.append("")
    out.append(f"All criteria (accel. ≥ 3× better, MPJPE and PCK better, bone std ≤ 0.1 mm) hold on {holds} of {total} clips.")
    return "\n".join(out) + "\n", holds, total


def clip_name(r, data):
    prefix = os.path.join(data, "bvh") + "/"
    return r["clip"][len(prefix):] if r["clip"].startswith(prefix) else r["clip"]


def measures(raw, fit):
    """The per-pair numbers the tables show."""
    return {
        "mpjpe": ratio(fit["mpjpe_mm"], raw["mpjpe_mm"]),
        "depth": ratio(fit["root_depth_error_mm"], raw["root_depth_error_mm"]),
        "accel": ratio(raw["accel_error_mm_per_frame2"], fit["accel_error_mm_per_frame2"]),
        "pck": fit["pck"] - raw["pck"],
        "bone": fit["bone_length_std_max_mm"],
        "fs": fit["foot_skating_mm_per_frame"],
        "fs_raw": raw["foot_skating_mm_per_frame"],
        "fs_truth": fit["truth_foot_skating_mm_per_frame"],
        "toe": fit["toe_penetration_frame_fraction"],
        "air": fit["airborne_contact_flags"],
        "size": fit["size_ratio"],
        "height_err": fit["planted_height_error_mm"],
    }


def worst(values, key):
    vals = [v for v in values if v is not None]
    return None if not vals else key(vals)


def summary_rows(rows, settings, variant):
    """One row per noise setting: mean and worst over clips."""
    out = []
    for s in settings:
        ms = [(r, measures(r["raw"], r[variant])) for r in rows if r["noise"] == s and r[variant]]
        if not ms:
            continue
        n = len(ms)
        def mean(k):
            vals = [m[k] for _, m in ms if m[k] is not None]
            return None if not vals else sum(vals) / len(vals)
        def col(k, spec, pick):
            return f'{fmt(mean(k), spec)} / {fmt(worst([m[k] for _, m in ms], pick), spec)}'
        passed = sum(all(v is not False for v in checks(r["raw"], r[variant], variant == "fit_height").values())
                     for r, _ in ms)
        fs_mean = mean("fs")
        size_worst = worst([m["size"] for _, m in ms], lambda v: max(v, key=lambda x: abs(x - 1)))
        out.append(f'| {s} | {col("mpjpe", ".2f", max)} | {col("depth", ".2f", max)} | {col("accel", ".1f", min)} | '
                   f'{col("pck", "+.3f", min)} | {fmt(worst([m["bone"] for _, m in ms], max), ".4f")} | '
                   f'{col("fs", ".1f", max)}{" ✗" if fs_mean is not None and fs_mean > FS_MEAN_MAX else ""} | '
                   f'{fmt(mean("fs_raw"), ".1f")} / {fmt(mean("fs_truth"), ".1f")} | '
                   f'{col("height_err", ".0f", max)} | {fmt(worst([m["toe"] for _, m in ms], max), ".3f")} | '
                   f'{fmt(worst([m["air"] for _, m in ms], max), "d")} | {fmt(mean("size"), ".3f")} / {fmt(size_worst, ".3f")} | '
                   f'{passed} of {n} |')
    return out


SUMMARY_HEADER = [
    "| noise | MPJPE fit/raw mean / worst | root depth fit/raw | accel. raw/fit | PCK fit − raw | bone std max (mm) | FS fit (mm/frame) | FS raw / truth (mean) | planted height err. (mm) | toes in floor, worst (frames) | contacts in the air, worst | size mean / worst | pairs meeting all |",
    "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
]


def per_clip_rows(rows, settings, data):
    """One row per clip: the worst over noise settings, without / with the true height."""
    clips = sorted({r["clip"] for r in rows})
    out = []
    for clip in clips:
        rs = [r for r in rows if r["clip"] == clip]
        cells = []
        for variant in ("fit", "fit_height"):
            ms = [(r["noise"], measures(r["raw"], r[variant])) for r in rs if r[variant]]
            if not ms:
                cells.append([DASH] * 5)
                continue
            def w(k, pick, spec):
                vals = [(m[k], s) for s, m in ms if m[k] is not None]
                if not vals:
                    return DASH
                v, s = pick(vals, key=lambda x: x[0])
                return f"{v:{spec}} ({s})"
            size = max(((m["size"], s) for s, m in ms), key=lambda x: abs(x[0] - 1))
            cells.append([w("mpjpe", max, ".2f"), w("depth", max, ".2f"), w("accel", min, ".1f"),
                          w("fs", max, ".0f"), f"{size[0]:.3f} ({size[1]})"])
        info = rs[0]["info"]
        fails = []
        for variant in ("fit", "fit_height"):
            failed = [code for name, code in CODES.items()
                      if any(r[variant] and checks(r["raw"], r[variant], variant == "fit_height").get(name) is False
                             for r in rs)]
            fails.append(" ".join(failed) if failed else "none")
        out.append(f'| {clip_name(rs[0], data)} | {info["frames"]} | {info["stature_mm"]:.0f} | {info["floor"]["world_y_mm"]:.0f} | '
                   + " | ".join(" / ".join(pair) for pair in zip(cells[0], cells[1]))
                   + f' | {" / ".join(fails)} |')
    return out


PER_CLIP_HEADER = [
    "| clip | frames | stature (mm) | floor y (mm) | worst MPJPE fit/raw | worst root depth fit/raw | worst accel. raw/fit | worst FS (mm/frame) | worst size | fails (any setting) |",
    "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |",
]


def counts_line(rows, variant):
    """How many (clip, setting) pairs meet each threshold."""
    pairs = [r for r in rows if r[variant]]
    if not pairs:
        return ""
    names = list(checks(pairs[0]["raw"], pairs[0][variant], variant == "fit_height").keys())
    parts = []
    for name in names:
        results = [checks(r["raw"], r[variant], variant == "fit_height")[name] for r in pairs]
        if all(v is None for v in results):
            parts.append(f"{name}: {DASH}")
        else:
            parts.append(f"{name}: {sum(v is True for v in results)}")
    label = "with the true height" if variant == "fit_height" else "without a height"
    return f"Of the {len(pairs)} (clip, setting) pairs {label}, meeting each threshold: " + "; ".join(parts) + "."


def grounding_tables(rows, data, elapsed_s, jobs, reused, commit):
    settings = []
    for r in rows:
        if r["noise"] not in settings:
            settings.append(r["noise"])
    order = ["default", "half", "double", "correlated", "outliers", "scale-0.9", "scale-1.1", "missing"]
    settings.sort(key=lambda s: order.index(s) if s in order else len(order))
    clips = len({r["clip"] for r in rows})
    made = f"made in {elapsed_s // 60} min {elapsed_s % 60} s with {jobs} parallel jobs"
    if reused:
        made += f" ({reused} of the {len(rows)} results kept from an interrupted run)"
    at = f" at commit {commit}" if commit else ""
    out = [f"{clips} clips × {len(settings)} noise settings ({', '.join(settings)}){at}; {made}.", ""]
    for variant, title in (("fit", "Without a height (bones calibrated from P^L, `vnect fit`)"),
                           ("fit_height", "With the true stature (`vnect fit --person-height-mm <stature>`)")):
        lines = summary_rows(rows, settings, variant)
        if not lines:
            continue
        out += [f"**{title}**, per noise setting, mean / worst over clips:", ""] + SUMMARY_HEADER + lines + [""]
        out += [counts_line(rows, variant), ""]
    out += ["**Per clip**, the worst over the noise settings (which one in brackets), without / with the true height. "
            "Fails: the thresholds missed under some setting — M MPJPE, D root depth, A acceleration, P PCK, "
            "B bone std, FS foot skating, T toes in the floor, C contacts in the air, S size.", ""]
    out += PER_CLIP_HEADER + per_clip_rows(rows, settings, data)
    return "\n".join(out) + "\n"


def replace_section(doc, marker, table):
    text = open(doc).read()
    begin, end = f"<!-- {marker}:begin -->", f"<!-- {marker}:end -->"
    i, j = text.index(begin) + len(begin), text.index(end)
    open(doc, "w").write(text[:i] + "\n" + table + text[j:])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--elapsed-s", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--reused", type=int, default=0, help="results found in KEEP, not made by this run")
    ap.add_argument("--commit", default="", help="the commit whose back end was measured")
    ap.add_argument("--only-default", action="store_true")
    ap.add_argument("--print", action="store_true")
    ap.add_argument("--doc")
    a = ap.parse_args()
    rows = load(a.results)
    backend, holds, total = backend_table(rows, a.data)
    grounding = None if a.only_default else grounding_tables(rows, a.data, a.elapsed_s, a.jobs, a.reused, a.commit)
    if a.print:
        print(backend)
        if grounding:
            print(grounding)
        return
    if total:
        replace_section(a.doc, "backend-table", backend)
    if grounding:
        replace_section(a.doc, "grounding-table", grounding)
    print(f"grounding_table.sh: issue 2 holds on {holds} of {total} clips; "
          f"{len(rows)} (clip, setting) results; tables written to {a.doc}")


if __name__ == "__main__":
    main()
