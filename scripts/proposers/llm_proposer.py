#!/usr/bin/env python3
"""A design proposer that asks a large language model (the paper's LLM
baselines, Sec. 7) for `squama codesign --method command`.

It fills scripts/proposers/llm_prompt.txt (or --prompt FILE) with the
problem squama writes to stdin, sends it to an OpenAI-compatible chat
completions endpoint and prints the design it answers. Nothing is hard-wired:

    SQUAMA_LLM_ENDPOINT   e.g. http://127.0.0.1:8000/v1/chat/completions (required)
    SQUAMA_LLM_MODEL      model name sent with the request (required)
    SQUAMA_LLM_API_KEY    bearer token, if the endpoint needs one

    [optimizer]
    method = "command"
    external_command = "python3 scripts/proposers/llm_proposer.py"
    external_timeout_s = 300

squama validates the answer (count, finite, range), retries a bad one and
stops with a clear error after three; every exchange is kept in
RUN/proposer/round_<r>.json. With --dry-run the filled prompt is printed to
stderr and no request is sent (for checking the template).
"""
import argparse
import json
import os
import re
import sys
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))


def fill(template, request):
    problem = request["problem"]
    history = "\n".join(
        "  {}  score {:.4f}".format([round(d, 1) for d in h["orientation_deg"]], h["score"])
        for h in request["history"]) or "  (none yet)"
    return template.format(friction=problem["friction"], robot=json.dumps(problem["robot"]),
                           task=json.dumps(problem["task"]), objective=problem["objective"],
                           free_links=", ".join(request["free_links"]), history=history,
                           n=len(request["free_links"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--prompt", default=os.path.join(HERE, "llm_prompt.txt"))
    ap.add_argument("--dry-run", action="store_true", help="print the prompt to stderr, send nothing")
    args = ap.parse_args()
    request = json.load(sys.stdin)
    with open(args.prompt, encoding="utf-8") as f:
        prompt = fill(f.read(), request)
    if args.dry_run:
        print(prompt, file=sys.stderr)
        return 0
    endpoint, model = os.environ.get("SQUAMA_LLM_ENDPOINT"), os.environ.get("SQUAMA_LLM_MODEL")
    if not endpoint or not model:
        print("llm_proposer: set SQUAMA_LLM_ENDPOINT and SQUAMA_LLM_MODEL", file=sys.stderr)
        return 2
    body = json.dumps({"model": model, "messages": [{"role": "user", "content": prompt}]}).encode()
    headers = {"Content-Type": "application/json"}
    if os.environ.get("SQUAMA_LLM_API_KEY"):
        headers["Authorization"] = "Bearer " + os.environ["SQUAMA_LLM_API_KEY"]
    with urllib.request.urlopen(urllib.request.Request(endpoint, body, headers), timeout=240) as r:
        reply = json.load(r)["choices"][0]["message"]["content"]
    match = re.search(r"\{[^{}]*\"orientation_deg\"[^{}]*\}", reply)
    if not match:
        print("llm_proposer: no {\"orientation_deg\": [...]} in the reply: " + reply[:500], file=sys.stderr)
        return 3
    print(match.group(0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
