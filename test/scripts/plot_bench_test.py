#!/usr/bin/python3
"""scripts/plot-bench on small hand-written table1.json and table2.json (the
format `regrip bench table1|table2 --out` writes, docs/benchmarks.md): the PNG
and SVG files must exist and be what their names say -- a PNG signature and an
IHDR chunk of a positive size, an SVG that parses as XML with an <svg> root.
Run by CTest (test/CMakeLists.txt, `plot_bench`) with Debian's python3, which
scripts/install-deps gives python3-matplotlib; a missing matplotlib fails it.

  plot_bench_test.py <path to scripts/plot-bench> <scratch dir>
"""
import json
import os
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET

PROVENANCE = {
    "date": "2026-12-16T13:00:00Z",
    "machine": {"cores": 2, "cpu": "Test CPU", "memory_gib": 1.0, "os": "Test OS"},
    "regrip": "0.1.0",
}


def ms(mean, sd=0.0):
    return {"mean": mean, "sd": sd}


TABLE1 = dict(PROVENANCE, table="table1", runs=2, seeds=[1, 2], cells=[
    {"problem": "change", "m": "all", "runs": 2, "solved": 2, "puzzle_plan_s": ms(0.0001), "grasp_selection_s":
     ms(0.36, 0.01), "plan_extraction_s": ms(0.009), "grasp_switches": ms(1), "grasps_tested": ms(48),
     "paper": {"puzzle_plan_s": ms(0.4, 0.04), "grasp_selection_s": ms(6.5, 0.16),
               "plan_extraction_s": ms(5.24, 0.59), "grasp_switches": 2}},
    {"problem": "change", "m": "8", "runs": 2, "solved": 2, "puzzle_plan_s": ms(0.0001), "grasp_selection_s":
     ms(0.044, 0.005), "plan_extraction_s": ms(0.008), "grasp_switches": ms(1), "grasps_tested": ms(8),
     "paper": {"puzzle_plan_s": ms(0.37, 0.02), "grasp_selection_s": ms(3.25, 0.07),
               "plan_extraction_s": ms(5.5, 0.42), "grasp_switches": 2}},
], ratio_all_over_8={"change": {"ours": 8.2, "paper": 2.0}}, claims=[])

TABLE2 = dict(PROVENANCE, table="table2", problem="change", m="8", seed=1,
              schedule=[{"run": r, "obstacle": 3 <= r <= 6} for r in range(1, 10)],
              runs=[{"run": r, "puzzle_plan_s": 0.001 * r, "grasp_selection_s": 0.05 + 0.1 * (3 <= r <= 6),
                     "plan_extraction_s": 0.01, "grasp_switches": 1 + (3 <= r <= 6), "object_paths_tried": 1,
                     "path_label": "A" if r < 3 else "B"} for r in range(1, 10)],
              paper=[{"run": 1, "puzzle_plan_s": [0.33], "grasp_selection_s": 2.62, "plan_extraction_s": 5.04,
                      "grasp_switches": 2},
                     {"run": 3, "puzzle_plan_s": [0.37, 0.35], "grasp_selection_s": 79.51,
                      "plan_extraction_s": 13.46, "grasp_switches": 7}],
              claims=[])


def check_png(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path + ": no PNG signature"
    assert head[12:16] == b"IHDR", path + ": no IHDR chunk first"
    width, height = struct.unpack(">II", head[16:24])
    assert width > 100 and height > 100, "{}: {}x{}".format(path, width, height)


def check_svg(path):
    root = ET.parse(path).getroot()
    assert root.tag.endswith("svg"), path + ": root is " + root.tag
    assert len(list(root.iter())) > 50, path + ": nearly empty"


def main():
    script, scratch = sys.argv[1], sys.argv[2]
    os.makedirs(scratch, exist_ok=True)
    for name, data in (("table1", TABLE1), ("table2", TABLE2)):
        for ext in ("png", "svg"):
            out = os.path.join(scratch, name + "." + ext)
            if os.path.exists(out):
                os.remove(out)
        jpath = os.path.join(scratch, name + ".json")
        with open(jpath, "w", encoding="utf-8") as f:
            json.dump(data, f)
        subprocess.run([sys.executable, script, jpath], check=True)
        check_png(os.path.join(scratch, name + ".png"))
        check_svg(os.path.join(scratch, name + ".svg"))
    # Not a table: refused with a message, not a traceback or an empty plot.
    bad = os.path.join(scratch, "other.json")
    with open(bad, "w", encoding="utf-8") as f:
        json.dump({"table": "other"}, f)
    r = subprocess.run([sys.executable, script, bad], capture_output=True, text=True)
    assert r.returncode != 0 and "not a table1 or table2" in r.stderr, r.stderr
    print("plot_bench_test: ok")


if __name__ == "__main__":
    main()
