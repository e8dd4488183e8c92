#!/usr/bin/env python3
"""Hill climb of controller settings: rounds of search_gains.py around the best so far.

Each round runs tools/tune/search_gains.py with --center at the current best (its candidate 0
is the centre itself, so a round never loses ground), then moves the centre to the round's best
candidate. With --require-no-fall a candidate that fell in stepping in place, the 1 m/s walk or
case A to 1.5 m/s on any seed ranks 0.5 lower, so the climb keeps to candidates that pass the
closed-loop tests' walking cases (docs/controller.md "Tuning", session 4). With
--require-tracking SHARE a candidate that tracked a "walk" scenario's command (search_gains.py's
max tracked speed over the final command, `*_tracked`) to less than SHARE on any seed ranks 0.5
lower: the turn and the friction-0.45 walk scored more than case A's speed, and a climb on
suite locomotion_robust traded case A's 2.5 m/s for them (tracked to 1.4 m/s; session 17).

  tools/tune/hill_climb.py --build build --out /tmp/climb --center tools/tune/default_center.json \\
      --rounds 20 --candidates 12 --require-no-fall -- --suite paper --seeds 1,2,3,4,5 \\
      --fix plan_next_while_swinging=1

Arguments after "--" go to every search_gains.py round (not --out, --center, --candidates,
--rng-seed). Writes OUT/rN/ per round (search_gains.py's output), OUT/center.json (the best so
far, in the search's parameters) and OUT/progress.log (one line per round).
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
WALKING_CASES = ("stand_s", "walk_1mps_s", "paper_case_a_short_s")


def fell_in_walking_case(detail):
    """True if any seed's survival share of a walking case is below 1 (keys like 'stand_s3')."""
    return any(v < 1 for k, v in detail.items() if k.startswith(WALKING_CASES) and k.rsplit("_s", 1)[-1].isdigit())


def untracked_walk(detail, share):
    """True if any seed of a walk scenario tracked less than share of its final command."""
    return any(v < share for k, v in detail.items() if k.endswith("_tracked"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", required=True, help="build directory with bin/strider-scenario")
    ap.add_argument("--out", required=True, help="output directory")
    ap.add_argument("--center", required=True, help="JSON file with the starting candidate's parameters")
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--candidates", type=int, default=12, help="candidates per round, the centre included")
    ap.add_argument("--rng-seed", type=int, default=100, help="round r draws with seed rng_seed + r")
    ap.add_argument("--require-no-fall", action="store_true",
                    help="rank a candidate that fell in a walking case (any seed) 0.5 lower")
    ap.add_argument("--require-tracking", type=float, metavar="SHARE",
                    help="rank a candidate that tracked a walk scenario's command to less than SHARE of it (any seed) 0.5 lower")
    ap.add_argument("--min-score", type=float, help="exit 1 if the final best's rank is below this (smoke test)")
    ap.add_argument("search_args", nargs=argparse.REMAINDER, help="-- then search_gains.py arguments")
    args = ap.parse_args()
    extra = args.search_args[1:] if args.search_args[:1] == ["--"] else args.search_args
    if args.rounds < 1 or args.candidates < 1:
        sys.exit("--rounds and --candidates: expected >= 1")
    os.makedirs(args.out, exist_ok=True)
    centre_path = os.path.join(args.out, "center.json")
    with open(args.center) as f:
        centre = json.load(f)

    def rank(row):
        penalty = 0.5 if args.require_no_fall and fell_in_walking_case(row["detail"]) else 0.0
        if args.require_tracking is not None and untracked_walk(row["detail"], args.require_tracking):
            penalty += 0.5
        return row["score"] - penalty

    best_rank = None
    for r in range(1, args.rounds + 1):
        with open(centre_path, "w") as f:
            json.dump(centre, f, indent=1)
        out = os.path.join(args.out, f"r{r}")
        cmd = [sys.executable, os.path.join(HERE, "search_gains.py"), "--build", args.build, "--out", out,
               "--candidates", str(args.candidates), "--center", centre_path,
               "--rng-seed", str(args.rng_seed + r)] + extra
        done = subprocess.run(cmd, capture_output=True, text=True, check=False)
        try:
            with open(os.path.join(out, "results.jsonl")) as f:
                rows = [json.loads(line) for line in f]
        except OSError:
            rows = []
        if not rows:
            sys.exit(f"round {r}: search_gains.py wrote no results (exit {done.returncode}):\n{done.stderr}")
        best = max(rows, key=rank)
        centre, best_rank = best["p"], rank(best)
        line = f"round {r}: candidate {best['i']} score {best['score']:.3f} rank {rank(best):.3f} {best['detail']}"
        with open(os.path.join(args.out, "progress.log"), "a") as f:
            f.write(line + "\n")
        print(line, flush=True)
    with open(centre_path, "w") as f:
        json.dump(centre, f, indent=1)
    if args.min_score is not None and best_rank < args.min_score:
        print(f"best rank {best_rank:.3f} below --min-score {args.min_score}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
