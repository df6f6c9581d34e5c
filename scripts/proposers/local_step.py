#!/usr/bin/env python3
"""A transparent design proposer for `squama codesign --method command`.

squama writes the problem to stdin as JSON (format "squama-proposer-1": the
robot, friction profiles, task, the free links and the history of designs and
scores) and reads one design from stdout: {"orientation_deg": [...]}, one
angle per free link. This one needs no network and no model: it takes the
best design so far (the start design in round 1) and turns every free link
by a random step of at most +-STEP degrees, seeded by the round, so the same
history always gives the same answer. An LLM client plugs in the same way
(scripts/proposers/llm_proposer.py).

    [optimizer]
    method = "command"
    external_command = "python3 scripts/proposers/local_step.py --step 20"
"""
import argparse
import json
import random
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--step", type=float, default=20.0, help="largest turn per link [deg]")
    args = ap.parse_args()
    request = json.load(sys.stdin)
    free = request["free_links"]
    links = {l["name"]: l for l in request["problem"]["robot"]["links"]}
    if request.get("best"):
        centre = request["best"]["orientation_deg"]
    else:
        centre = [links[name]["start_orientation_deg"] for name in free]
    rng = random.Random(int(request["round"]))
    design = [(c + rng.uniform(-args.step, args.step)) % 360.0 for c in centre]
    print(json.dumps({"orientation_deg": design}))


if __name__ == "__main__":
    main()
