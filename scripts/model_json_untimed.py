#!/usr/bin/env python3
"""model.json without its wall-clock fields ("times", "seconds"), keys sorted: two runs of the
same input compare as text (tests/cli/determinism_test.sh, bench/fit_identity.sh).
Usage: model_json_untimed.py [--finished] MODEL_JSON   (--finished: fail unless it says finished)"""
import json
import sys


def untimed(o):
    if isinstance(o, dict):
        return {k: untimed(v) for k, v in o.items() if k not in ("times", "seconds")}
    if isinstance(o, list):
        return [untimed(v) for v in o]
    return o


if __name__ == "__main__":
    args = sys.argv[1:]
    finished = "--finished" in args
    paths = [a for a in args if a != "--finished"]
    if len(paths) != 1:
        sys.exit(__doc__)
    model = json.load(open(paths[0]))
    if finished and model.get("finished") is not True:
        sys.exit(f"{paths[0]}: model.json not finished")
    print(json.dumps(untimed(model), sort_keys=True, indent=1))
