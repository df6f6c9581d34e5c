#!/usr/bin/env python3
"""Independent check of `squama fabricate` outputs, with tools that share no
code with squama: admesh (Debian `admesh`) reads every STL, and Python's
zipfile and XML parser read every 3MF.

For every project under projects/ (and a few seeded random designs of one):
  - every STL is closed (no disconnected facets), every edge is walked once
    each way (no backwards edges), and admesh fixes no facet normal: the
    stored normals agree with the winding;
  - every 3MF is a package whose model is in millimetres, each object has a
    unique non-empty name, each build item points at an object, and the
    plates' parts lie inside the bed the BOM states.
Exit 0 when everything holds, 1 with a list of problems otherwise.
"""
import argparse
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

NS = {"m": "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"}


def admesh_problems(stl):
    out = subprocess.run(["admesh", stl], capture_output=True, check=True).stdout.decode("utf-8", "replace")
    def stat(label):
        m = re.search(re.escape(label) + r"\s*:\s*(\d+)", out)
        return int(m.group(1)) if m else None
    problems = []
    for label in ["Total disconnected facets", "Backwards edges", "Normals fixed", "Degenerate facets"]:
        v = stat(label)
        if v is None:
            problems.append(f"{stl}: admesh printed no '{label}'")
        elif v != 0:
            problems.append(f"{stl}: admesh {label} = {v}")
    return problems


def three_mf_problems(path, bed=None):
    problems = []
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        for need in ["[Content_Types].xml", "_rels/.rels", "3D/3dmodel.model"]:
            if need not in names:
                problems.append(f"{path}: no {need}")
        if problems:
            return problems, 0
        model = ET.fromstring(z.read("3D/3dmodel.model"))
    if model.get("unit") != "millimeter":
        problems.append(f"{path}: unit is {model.get('unit')!r}, not millimeter")
    objects = {}
    for o in model.iterfind("m:resources/m:object", NS):
        name = o.get("name") or ""
        if not name:
            problems.append(f"{path}: object {o.get('id')} has no name")
        if name in [v[0] for v in objects.values()]:
            problems.append(f"{path}: two objects named {name!r}")
        verts = [(float(v.get("x")), float(v.get("y")), float(v.get("z")))
                 for v in o.iterfind("m:mesh/m:vertices/m:vertex", NS)]
        tris = len(list(o.iterfind("m:mesh/m:triangles/m:triangle", NS)))
        if not verts or not tris:
            problems.append(f"{path}: object {name!r} has no mesh")
        objects[o.get("id")] = (name, verts)
    items = list(model.iterfind("m:build/m:item", NS))
    if len(items) != len(objects):
        problems.append(f"{path}: {len(items)} build items for {len(objects)} objects")
    for it in items:
        oid = it.get("objectid")
        if oid not in objects:
            problems.append(f"{path}: build item points at no object ({oid})")
            continue
        if bed is None:
            continue
        t = [float(x) for x in it.get("transform", "1 0 0 0 1 0 0 0 1 0 0 0").split()]
        name, verts = objects[oid]
        xs = [t[0] * x + t[3] * y + t[6] * z + t[9] for x, y, z in verts]
        ys = [t[1] * x + t[4] * y + t[7] * z + t[10] for x, y, z in verts]
        zs = [t[2] * x + t[5] * y + t[8] * z + t[11] for x, y, z in verts]
        if min(xs) < -1e-3 or min(ys) < -1e-3 or max(xs) > bed[0] + 1e-3 or max(ys) > bed[1] + 1e-3:
            problems.append(f"{path}: {name!r} lies outside the {bed[0]} x {bed[1]} mm bed")
        if abs(min(zs)) > 1e-3:
            problems.append(f"{path}: {name!r} does not sit on the bed (min z {min(zs):.3f} mm)")
    return problems, len(objects)


def check_output(out):
    problems = []
    stls = sorted(os.path.join(out, "stl", f) for f in os.listdir(os.path.join(out, "stl")))
    for s in stls:
        problems += admesh_problems(s)
    bom = json.load(open(os.path.join(out, "bom.json")))
    p, n = three_mf_problems(os.path.join(out, "assembly.3mf"))
    problems += p
    printed = sum(part["count"] for part in bom["parts"] if part["file"])
    on_plates = 0
    for plate in bom["plates"]:
        p, n = three_mf_problems(os.path.join(out, plate["file"]), bed=bom["bed_mm"])
        problems += p
        on_plates += n
    if on_plates != printed:
        problems.append(f"{out}: {on_plates} parts on the plates for {printed} printed parts in the BOM")
    return problems, len(stls)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--squama", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--random-designs", type=int, default=3)
    args = ap.parse_args()
    if shutil.which("admesh") is None:
        print("admesh is not installed (scripts/setup installs it)")
        return 1
    projects = sorted(f for f in os.listdir(os.path.join(args.source, "projects")) if f.endswith(".toml"))
    work = tempfile.mkdtemp(prefix="squama-fabcheck-")
    runs = [(p, None) for p in projects]
    rng = random.Random(1)
    for k in range(args.random_designs):
        design = os.path.join(work, f"design{k}.json")
        with open(design, "w") as f:
            json.dump({"orientation_deg": [rng.uniform(0, 360) for _ in range(5)]}, f)
        runs.append(("five_link_fab.toml", design))
    problems, files = [], 0
    for i, (project, design) in enumerate(runs):
        out = os.path.join(work, f"out{i}")
        cmd = [args.squama, "fabricate", os.path.join(args.source, "projects", project), "--out", out]
        if design:
            cmd += ["--design", design]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            problems.append(f"{project}: fabricate exited {r.returncode}: {r.stderr.strip()[-300:]}")
            continue
        p, n = check_output(out)
        problems += p
        files += n
    shutil.rmtree(work, ignore_errors=True)
    for p in problems:
        print(p)
    print(f"checked {len(runs)} fabrications, {files} STL files: {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
