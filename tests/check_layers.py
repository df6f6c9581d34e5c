#!/usr/bin/env python3
"""Include-graph check: layers only point down.

    python3 tests/check_layers.py ROOT

Scans every .h/.cpp under ROOT/engine, ROOT/fabrication and ROOT/app for
#include lines and fails (exit 1, one line per violation) when a file
includes something its layer must not see. Before the real tree it checks
itself on a synthetic tree with one violation per rule, so a rule that can
no longer fail fails the test.
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]', re.M)
GUI_GL = ("imgui", "GL/", "GLFW/", "CGAL/", "assimp/")
SIMBODY = ("Simbody.h", "SimTKcommon", "SimTKmath", "simbody/", "SimTKsimbody")

# The headers of engine/sim/ outside the kernel that it may include: none
# of them includes Simbody.
KERNEL_MAY_INCLUDE = ("engine/sim/sim_model.h", "engine/sim/servo_model.h")

# engine/<dir>: the engine directories it must not include.
FORBIDDEN = {
    "util": "contact io model scale parsing friction report sim task learn problem design study deploy scene bench edit",
    "model": "contact io scale parsing friction report sim task learn problem design study deploy scene bench edit",
    "friction": "contact io scale parsing report sim task learn problem design study deploy scene bench edit",
    "io": "contact scale parsing report sim task learn problem design study deploy scene bench edit",
    "scale": "contact parsing report sim task learn problem design study deploy scene bench edit",
    "contact": "io scale parsing report sim task learn problem design study deploy scene bench edit",
    "parsing": "report sim task learn problem design study deploy scene bench edit",
    "sim": "task learn problem design study deploy scene bench edit",
    "task": "learn problem design study deploy scene bench edit",
    "learn": "problem design study deploy scene bench edit",
    "problem": "design study deploy scene bench edit",
    "design": "study deploy scene bench edit",
    "study": "deploy scene bench edit",
}


def violations(files):
    """files: {relative path: text}. Yields 'path: includes X (why)'."""
    for path, text in files.items():
        parts = path.split("/")
        for kind, target in INCLUDE.findall(text):
            where = f"{path}: includes {target}"
            if parts[0] == "engine":
                if target.startswith(("app/", "fabrication/")):
                    yield f"{where} (engine never includes app/ or fabrication/)"
                if kind == "<" and target.startswith(GUI_GL):
                    yield f"{where} (engine never includes GUI, GL, CGAL or assimp headers)"
                if target.startswith(SIMBODY) and parts[1] != "sim":
                    yield f"{where} (Simbody headers stay in engine/sim/)"
                below = FORBIDDEN.get(parts[1], "").split()
                if target.startswith("engine/") and target.split("/")[1] in below:
                    yield f"{where} (engine/{parts[1]}/ sits below engine/{target.split('/')[1]}/)"
            if parts[:3] == ["engine", "sim", "kernel"]:
                # The planar kernel is built with NDEBUG: no Simbody header,
                # directly or through engine/sim/'s Simbody side.
                if target.startswith(SIMBODY):
                    yield f"{where} (the planar kernel includes no Simbody header)"
                if target.startswith("engine/sim/") and not target.startswith("engine/sim/kernel/") \
                        and target not in KERNEL_MAY_INCLUDE:
                    yield f"{where} (the planar kernel sees only {', '.join(KERNEL_MAY_INCLUDE)} of engine/sim/)"
            if parts[0] == "fabrication" and target.startswith("app/"):
                yield f"{where} (fabrication never includes app/)"


def self_test():
    bad = {
        "engine/util/a.h": '#include "engine/learn/x.h"\n',
        "engine/task/b.cpp": '#include "engine/deploy/bundle_manifest.h"\n',
        "engine/io/g.h": '#include "engine/scale/scale_library.h"\n',
        "engine/task/h.h": '#include "engine/learn/evaluate.h"\n',
        "engine/learn/c.cpp": '#include "engine/design/codesign.h"\n',
        "engine/design/d.cpp": '#include <imgui.h>\n#include "app/commands.h"\n',
        "engine/learn/e.cpp": "#include <Simbody.h>\n",
        "fabrication/f.cpp": '#include "app/gui/image.h"\n',
        "engine/sim/ok.cpp": '#include <Simbody.h>\n#include "engine/model/project.h"\n',
        "engine/contact/i.cpp": '#include "engine/parsing/project_reader.h"\n',
        "engine/parsing/ok.cpp": '#include "engine/contact/collide.h"\n',
        "engine/sim/kernel/j.cpp": '#include <Simbody.h>\n',
        "engine/sim/kernel/k.cpp": '#include "engine/sim/sim_state.h"\n',
        "engine/sim/kernel/ok.cpp": '#include "engine/sim/sim_model.h"\n#include "engine/sim/kernel/x.h"\n',
    }
    found = list(violations(bad))
    expected = 12  # every file but the three ok.cpp, d.cpp twice
    if len(found) != expected:
        print(f"check_layers self-test: expected {expected} violations, found {len(found)}:", *found, sep="\n  ")
        return False
    return True


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    if not self_test():
        return 1
    files = {}
    for top in ("engine", "fabrication", "app"):
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for n in names:
                if n.endswith((".h", ".cpp")):
                    full = os.path.join(dirpath, n)
                    with open(full, encoding="utf-8") as f:
                        files[os.path.relpath(full, root)] = f.read()
    bad = sorted(violations(files))
    for line in bad:
        print(line)
    print(f"check_layers: {len(files)} files, {len(bad)} violations")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
