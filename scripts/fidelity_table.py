#!/usr/bin/env python3
"""What the fidelity changes in a sweep: per environment and planner, the
loop closures (candidates, accepted, rejected, of them by the prior gate,
false ones accepted), the true and the detected divergences, and the
re-localization's fits at a wrong place (all, rejected by the thresholds,
kept as edges), from each run's summary.json and reloc/reloc.json.

usage: scripts/fidelity_table.py SWEEP_DIR
Prints markdown and, last, the grid's totals."""
import json
import os
import sys


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except FileNotFoundError:
        return None


def main(sweep):
    manifest = load(os.path.join(sweep, "manifest.json"))
    print(f"Fidelity `{manifest.get('fidelity', 'ideal')}`.\n")
    print("| env | planner | runs | loop-closure candidates | accepted | rejected (by the gate) "
          "| false accepted | diverged / detected | reloc fits | wrong-place candidates "
          "(rejected, kept as edges) |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    total = dict(acc=0, false=0, cand=0, rej=0, gate=0, fits=0, wrong=0, wrong_rej=0)
    groups = {}
    for run in manifest["runs"]:
        groups.setdefault((run["env"], run["planner"]), []).append(run["dir"])
    for (env, planner), dirs in groups.items():
        n = cand = acc = rej = gate = false = div = det = fits = wrong = wrong_rej = 0
        for d in dirs:
            s = load(os.path.join(sweep, d, "summary.json"))
            if not s:
                continue
            n += 1
            cand += s.get("loop_closure_candidates", 0)
            acc += s.get("loop_closures_accepted", 0)
            rej += s.get("loop_closures_rejected", 0)
            gate += s.get("loop_closures_rejected_by_gate", 0)
            false += s.get("false_loop_closures_accepted", 0)
            div += bool(s.get("diverged"))
            det += bool(s.get("divergence_detected"))
            r = load(os.path.join(sweep, d, "reloc", "reloc.json")) or {}
            fits += r.get("fits", 0)
            wrong += r.get("wrong_place_candidates", 0)
            wrong_rej += r.get("wrong_place_rejected", 0)
        for k, v in dict(acc=acc, false=false, cand=cand, rej=rej, gate=gate, fits=fits,
                         wrong=wrong, wrong_rej=wrong_rej).items():
            total[k] += v
        print(f"| {env} | {planner} | {n} | {cand} | {acc} | {rej} ({gate}) | {false} | "
              f"{div} / {det} | {fits} | {wrong} ({wrong_rej}, {wrong - wrong_rej}) |")
    share = 100.0 * total["false"] / total["acc"] if total["acc"] else 0.0
    print(f"\nTotals: {total['cand']} candidates, {total['acc']} closures accepted, "
          f"{total['false']} of them false ({share:.2f} %), {total['rej']} rejected "
          f"({total['gate']} by the prior gate); re-localization: {total['fits']} fits, "
          f"{total['wrong']} map keyframes retrieved at a wrong place, {total['wrong_rej']} of "
          f"them rejected by the thresholds.")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
