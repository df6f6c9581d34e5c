#!/usr/bin/env python3
"""Seeded mutation fuzzer over squama's inputs (issue: hardening).

Every user-facing input kind is mutated from a valid seed and fed to the
command that reads it:

  project      shipped and test projects      squama check; squama simulate --seconds 0.05
  design       a best_design.json             squama simulate --design
  policy       a trained policy.json          squama eval --policy --episodes 1; squama deploy --policy
  design_ckpt  a design checkpoint.json       squama design --resume
  train_ckpt   a training checkpoint.json     squama train --resume
  codesign_ckpt a co-design checkpoint.json   squama codesign --resume
  scale_csv    pull-test measurements         squama scales import

A case passes when every command exits 0 or 2 (never 1, an internal error;
never a signal; never a time-out), and every exit 2 names the mutated file
and shows no library exception text.
Mutations: text (delete, duplicate or swap lines, flip or insert bytes,
truncate, extreme numbers: 0, -1, 1e308, 5e-324, nan, inf, 1e999, 2^63) and,
for JSON, structure (a value of another type, a deleted key, an array
shortened, lengthened or emptied, a nested value replaced).

    python3 tests/fuzz_inputs.py --squama build/squama --cases 300 --seed 1
    python3 tests/fuzz_inputs.py --squama build/squama --cases 10000 --jobs 2 --report fuzz.json

Prints one JSON object: cases, exits {0, 1, 2}, signals, timeouts, failures
(each with the kind, the mutation and the command's output), per kind.
Exit status 1 when any case failed.
"""
import argparse
import concurrent.futures
import copy
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile

EXTREMES = ["0", "-1", "1e308", "-1e308", "5e-324", "nan", "inf", "-inf", "1e999", "9223372036854775808",
            "-9223372036854775809", "1.5", "\"x\"", "true", "[]", "{}", "null", "\"\"", "1e-9", "100000000"]
JSON_VALUES = [0, -1, 1e308, -1e308, 5e-324, 1e-9, 2 ** 63, -(2 ** 63) - 1, 2 ** 31, "x", "", True, False, None, [], {},
               [1.0], [[]], {"a": 1}, 0.5, 1e6]


def run(cmd, timeout, cwd):
    try:
        p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, errors="replace", timeout=timeout)
        return p.returncode, (p.stdout + p.stderr)[-4000:], False
    except subprocess.TimeoutExpired as e:
        out = (e.stdout or b"") + (e.stderr or b"")
        return None, out.decode("utf-8", "replace")[-4000:] if isinstance(out, bytes) else str(out)[-4000:], True


def check_ok(cmd, timeout, cwd):
    code, out, _ = run(cmd, timeout, cwd)
    if code != 0:
        sys.exit(f"fuzz setup failed: {' '.join(cmd)} exited {code}:\n{out}")


# ---- mutations -------------------------------------------------------------

def mutate_text(text, rng):
    lines = text.split("\n")
    op = rng.choice(["delete_line", "duplicate_line", "swap_lines", "flip_byte", "insert_bytes", "truncate",
                     "number", "number", "number", "number"])
    if op == "delete_line" and len(lines) > 1:
        del lines[rng.randrange(len(lines))]
        return "\n".join(lines), op
    if op == "duplicate_line":
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i])
        return "\n".join(lines), op
    if op == "swap_lines" and len(lines) > 1:
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        lines[i], lines[j] = lines[j], lines[i]
        return "\n".join(lines), op
    if op == "flip_byte" and text:
        i = rng.randrange(len(text))
        return text[:i] + chr(rng.choice([0x22, 0x5B, 0x5D, 0x7B, 0x7D, 0x3D, 0x2C, 0x23, 0x0A, 0x5C, 0x00, 0xE9,
                                          rng.randrange(32, 127)])) + text[i + 1:], op
    if op == "insert_bytes":
        i = rng.randrange(len(text) + 1)
        junk = "".join(chr(rng.randrange(1, 256)) for _ in range(rng.randrange(1, 12)))
        return text[:i] + junk + text[i:], op
    if op == "truncate" and text:
        return text[:rng.randrange(len(text))], op
    # Replace one number with an extreme value.
    spans, i = [], 0
    while i < len(text):
        if text[i].isdigit() or (text[i] == "-" and i + 1 < len(text) and text[i + 1].isdigit()):
            j = i + 1
            while j < len(text) and (text[j].isdigit() or text[j] in ".eE+-"):
                j += 1
            spans.append((i, j))
            i = j
        else:
            i += 1
    if not spans:
        return text + "\n" + rng.choice(EXTREMES), "append"
    a, b = rng.choice(spans)
    value = rng.choice(EXTREMES)
    return text[:a] + value + text[b:], f"number->{value}"


def json_paths(node, path=()):
    yield path
    if isinstance(node, dict):
        for k, v in node.items():
            yield from json_paths(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node[:8]):  # big arrays (weights): the first entries stand for the rest
            yield from json_paths(v, path + (i,))


def mutate_json(doc, rng):
    doc = copy.deepcopy(doc)
    paths = [p for p in json_paths(doc) if p]
    if not paths:
        return json.dumps(rng.choice(JSON_VALUES)), "root"
    path = rng.choice(paths)
    parent = doc
    for k in path[:-1]:
        parent = parent[k]
    key = path[-1]
    op = rng.choice(["value", "value", "delete", "shorten", "lengthen", "empty", "nested"])
    target = parent[key]
    if op == "delete":
        del parent[key]
    elif op == "shorten" and isinstance(target, list) and target:
        parent[key] = target[:rng.randrange(len(target))]
    elif op == "lengthen" and isinstance(target, list):
        parent[key] = target + [copy.deepcopy(target[-1]) if target else 0.0]
    elif op == "empty" and isinstance(target, (list, dict, str)):
        parent[key] = type(target)()
    elif op == "nested" and isinstance(target, (list, dict)):
        parent[key] = [target]
    else:
        value = rng.choice(JSON_VALUES)
        parent[key] = value
        op = f"value->{json.dumps(value)}"
    return json.dumps(doc), f"{op} at {'/'.join(str(p) for p in path)}"


def mutate(text, is_json, rng):
    if is_json and rng.random() < 0.6:
        try:
            return mutate_json(json.loads(text), rng)
        except ValueError:
            pass
    out, op = mutate_text(text, rng)
    # A second text mutation now and then.
    if rng.random() < 0.2:
        out, op2 = mutate_text(out, rng)
        op += " + " + op2
    return out, op


# ---- seeds and commands ----------------------------------------------------

class Seeds:
    def __init__(self, squama, source, work, timeout):
        self.squama, self.source, self.work = squama, source, work
        p = lambda *a: os.path.join(source, *a)
        self.spin = p("projects", "three_link_spin.toml")
        self.tiny = p("tests", "data", "projects", "tiny_nav.toml")
        self.projects = sorted(
            [p("projects", f) for f in os.listdir(p("projects")) if f.endswith(".toml")] +
            [p("tests", "data", "projects", f) for f in os.listdir(p("tests", "data", "projects")) if f.endswith(".toml")])
        self.csvs = [p("tests", "data", "measurements", "sawtooth_pull.csv")]
        d = lambda name: os.path.join(work, name)
        check_ok([squama, "design", self.spin, "--evaluations", "3", "--workers", "1", "--out", d("design")], timeout * 4, work)
        check_ok([squama, "train", self.tiny, "--steps", "2048", "--workers", "1", "--eval-episodes", "1",
                  "--out", d("train")], timeout * 4, work)
        check_ok([squama, "codesign", self.tiny, "--designs", "2", "--ppo-iterations", "1", "--eval-episodes", "1",
                  "--workers", "1", "--out", d("codesign")], timeout * 4, work)
        self.files = {
            "design": os.path.join(d("design"), "best_design.json"),
            "policy": os.path.join(d("train"), "policy.json"),
            "design_ckpt": os.path.join(d("design"), "checkpoint.json"),
            "train_ckpt": os.path.join(d("train"), "checkpoint.json"),
            "codesign_ckpt": os.path.join(d("codesign"), "checkpoint.json"),
        }
        self.runs = {"design_ckpt": d("design"), "train_ckpt": d("train"), "codesign_ckpt": d("codesign")}


# kind: (weight, is_json)
KINDS = {"project": (40, False), "design": (12, True), "policy": (12, True), "design_ckpt": (10, True),
         "train_ckpt": (8, True), "codesign_ckpt": (6, True), "scale_csv": (12, False)}


def case(seeds, index, seed, timeout, kind=None, control=False):
    """One fuzz case; with control, the unmutated seed file (every command must exit 0)."""
    rng = random.Random(seed * 1_000_003 + index)
    kinds = list(KINDS)
    drawn = rng.choices(kinds, weights=[KINDS[k][0] for k in kinds])[0]
    kind = kind or drawn
    is_json = KINDS[kind][1]
    case_dir = os.path.join(seeds.work, f"{'control_' if control else ''}case{index}")
    os.makedirs(case_dir)
    sq = seeds.squama
    out = os.path.join(case_dir, "out")
    if kind == "project":
        source = rng.choice(seeds.projects)
        name = "mutated.toml"
    elif kind == "scale_csv":
        source = rng.choice(seeds.csvs)
        name = "mutated.csv"
    else:
        source = seeds.files[kind]
        name = "checkpoint.json" if kind.endswith("_ckpt") else f"mutated_{kind}.json"
    with open(source, encoding="utf-8", errors="replace") as f:
        text, op = (f.read(), "none") if control else mutate(f.read(), is_json, rng)
    if kind.endswith("_ckpt"):
        shutil.copytree(seeds.runs[kind], out)
        target = os.path.join(out, "checkpoint.json")
    else:
        target = os.path.join(case_dir, name)
    with open(target, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(text)
    if kind == "project":
        cmds = [[sq, "check", target], [sq, "simulate", target, "--seconds", "0.05", "--out", out]]
    elif kind == "design":
        cmds = [[sq, "simulate", seeds.spin, "--design", target, "--seconds", "0.05", "--out", out]]
    elif kind == "policy":
        cmds = [[sq, "eval", seeds.tiny, "--policy", target, "--episodes", "1", "--out", out],
                [sq, "deploy", seeds.tiny, "--policy", target, "--out", os.path.join(case_dir, "bundle")]]
    elif kind == "design_ckpt":
        cmds = [[sq, "design", seeds.spin, "--evaluations", "4", "--workers", "1", "--resume", "--out", out]]
    elif kind == "train_ckpt":
        cmds = [[sq, "train", seeds.tiny, "--steps", "2048", "--workers", "1", "--eval-episodes", "1", "--resume",
                 "--out", out]]
    elif kind == "codesign_ckpt":
        cmds = [[sq, "codesign", seeds.tiny, "--designs", "2", "--ppo-iterations", "1", "--eval-episodes", "1",
                 "--workers", "1", "--resume", "--out", out]]
    else:
        cmds = [[sq, "scales", "import", target, "--id", "fuzzed", "--out-dir", os.path.join(case_dir, "lib")]]
    results = []
    for cmd in cmds:
        code, output, timed_out = run(cmd, timeout, case_dir)
        problem = None
        if timed_out:
            problem = "time-out"
        elif code is not None and code < 0:
            problem = f"signal {-code}"
        elif code not in (0, 2):
            problem = f"exit {code}"
        elif code == 2 and os.path.basename(target) not in output:
            problem = "exit 2 without naming the file"
        elif code == 2 and "json.exception" in output:
            problem = "exit 2 with a library message"
        results.append({"command": cmd[1], "exit": code, "timed_out": timed_out, "problem": problem,
                        "output": output if problem else ""})
    shutil.rmtree(case_dir, ignore_errors=True)
    return {"index": index, "kind": kind, "source": os.path.basename(source), "mutation": op, "results": results}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--squama", required=True)
    ap.add_argument("--source", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--cases", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per command")
    ap.add_argument("--report", help="also write the JSON report here")
    a = ap.parse_args()
    squama = os.path.abspath(a.squama)
    work = tempfile.mkdtemp(prefix="squama_fuzz_")
    try:
        seeds = Seeds(squama, os.path.abspath(a.source), work, a.timeout)
        # The commands accept the unmutated inputs, so an exit 2 below is the mutation's doing.
        for i, kind in enumerate(KINDS):
            c = case(seeds, i, a.seed, a.timeout, kind=kind, control=True)
            for r in c["results"]:
                if r["exit"] != 0:
                    sys.exit(f"fuzz control failed: {kind} ({c['source']}) unmutated: {r['command']} exited "
                             f"{r['exit']}:\n{r['output']}")
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
            cases = list(pool.map(lambda i: case(seeds, i, a.seed, a.timeout), range(a.cases)))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    report = {"cases": len(cases), "commands": 0, "exits": {"0": 0, "1": 0, "2": 0, "other": 0}, "signals": 0,
              "timeouts": 0, "unlocated": 0, "per_kind": {}, "failures": []}
    for c in cases:
        k = report["per_kind"].setdefault(c["kind"], {"cases": 0, "exit_0": 0, "exit_2": 0, "failed": 0})
        k["cases"] += 1
        failed = False
        for r in c["results"]:
            report["commands"] += 1
            if r["timed_out"]:
                report["timeouts"] += 1
            elif r["exit"] < 0:
                report["signals"] += 1
            else:
                key = str(r["exit"]) if r["exit"] in (0, 1, 2) else "other"
                report["exits"][key] += 1
                if r["exit"] in (0, 2):
                    k[f"exit_{r['exit']}"] += 1
            if r["problem"] == "exit 2 without naming the file":
                report["unlocated"] += 1
            failed = failed or r["problem"] is not None
        if failed:
            k["failed"] += 1
            report["failures"].append(c)
    text = json.dumps(report, indent=1)
    if a.report:
        with open(a.report + ".tmp", "w") as f:
            f.write(text + "\n")
        os.replace(a.report + ".tmp", a.report)
    print(text)
    return 1 if report["failures"] else 0


if __name__ == "__main__":
    sys.exit(main())
