"""What keeps correct answers from being reported determined (docs/confidence.md, "Why 90 %"), from the per-run and
per-column CSVs of bench_robustness:

    bench_robustness --quick --csv runs.csv --columns columns.csv [...]
    /usr/bin/python3 bench/confidence_blockers.py runs.csv columns.csv [runs2.csv columns2.csv ...]

Per pair: the wrong answers (and how many were reported determined), the correct answers below the breaking point
(largest level at which every seed is correct and every milder level too, as bench_robustness counts it) and how
many were determined, and for the others the first rule that stops a column: resampling disagreement, near tie
(the runner-up differs in the column and evidence < 3), another ambiguity (modulus-weight dependence, orientation),
an uninformative column (its class rounds to 0), the fit alone (fit > 0.28).

Then two counterfactual rules: (a) "forced completion", a run whose only undetermined columns are uninformative
ones called determined; (c) the evidence of the runs stopped only by the near-tie rule, wrong and right.
"""
import collections
import csv
import sys

MAX_FIT, NEAR_TIE = 0.28, 3.0  # kMaxColumnFit, kNearTieEvidence (include/homap/infer.h)
RULES = ["agreement", "near tie", "other ambiguity", "uninformative", "fit"]


def column_rule(c):
    """The first rule that stops column c, or None if it is determined."""
    if float(c["agreement"]) < 1:
        return "agreement"
    if c["runner_up_differs"] == "1" and float(c["evidence"]) < NEAR_TIE:
        return "near tie"
    if c["support"] == "ambiguous":
        return "other ambiguity"
    if c["uninformative"] == "1":
        return "uninformative"
    if float(c["fit"]) > MAX_FIT:
        return "fit"
    return None


def main(files):
    if len(files) < 2 or len(files) % 2:
        sys.exit("usage: confidence_blockers.py runs.csv columns.csv [runs.csv columns.csv ...]")
    runs, columns = [], collections.defaultdict(list)
    for i in range(0, len(files), 2):
        # Several files may hold the same pair (split sweeps); a run is keyed by its file pair too.
        for r in csv.DictReader(open(files[i])):
            r["file"] = i
            runs.append(r)
        for c in csv.DictReader(open(files[i + 1])):
            columns[(i, c["pair"], c["kind"], c["level"], c["seed"])].append(c)
    key = lambda r: (r["file"], r["pair"], r["kind"], r["level"], r["seed"])
    sweep = lambda r: (r["file"], r["pair"], r["kind"])
    levels = collections.defaultdict(list)  # per sweep, mild to severe as the bench writes them
    for r in runs:
        if r["level"] not in levels[sweep(r)]:
            levels[sweep(r)].append(r["level"])
    broken = {}
    for k, ls in levels.items():
        bad = {r["level"] for r in runs if sweep(r) == k and r["correct"] == "0"}
        broken[k] = next((i for i, x in enumerate(ls) if x in bad), len(ls))
    below = lambda r: levels[sweep(r)].index(r["level"]) < broken[sweep(r)]

    def run_rule(r):
        stopped = [column_rule(c) for c in columns[key(r)]]
        stopped = [s for s in stopped if s]
        return min(stopped, key=RULES.index) if stopped else "other ambiguity"  # orientation: no column

    def forced(r):  # every undetermined column is only uninformative
        stopped = [column_rule(c) for c in columns[key(r)]]
        return r["determined"] == "0" and "uninformative" in stopped and all(s in (None, "uninformative") for s in stopped)

    pairs = list(dict.fromkeys(r["pair"] for r in runs))
    print("| pair | runs | wrong (determined) | correct below breaking | determined | " + " | ".join(RULES) + " |")
    print("|---" * (5 + len(RULES)) + "|")
    for p in pairs + ["all"]:
        rs = [r for r in runs if p in ("all", r["pair"])]
        wrong = [r for r in rs if r["correct"] == "0"]
        right = [r for r in rs if r["correct"] == "1" and below(r)]
        stop = collections.Counter(run_rule(r) for r in right if r["determined"] == "0")
        det = sum(r["determined"] == "1" for r in right)
        print(f"| {p} | {len(rs)} | {len(wrong)} ({sum(r['determined'] == '1' for r in wrong)}) | {len(right)} | "
              f"{det} ({100 * det / max(1, len(right)):.0f} %) | " + " | ".join(str(stop[x]) for x in RULES) + " |")
    wrong = [r for r in runs if r["correct"] == "0"]
    right = [r for r in runs if r["correct"] == "1" and below(r)]
    fw, fr = [r for r in wrong if forced(r)], [r for r in right if forced(r)]
    lost = sum(any(column_rule(c) == "uninformative" and c["column_correct"] == "0" for c in columns[key(r)]) for r in fw)
    print(f"\n(a) forced completion: would determine {len(fr)} more correct answers and {len(fw)} wrong ones "
          f"({lost} of them wrong in the completed column)")
    for r in fw:
        print(f"    wrong: {r['pair']} {r['kind']} {r['level']} seed {r['seed']} evidence {float(r['evidence']):.3g}")
    only_tie = lambda r: r["determined"] == "0" and {column_rule(c) for c in columns[key(r)]} - {None} == {"near tie"}
    print("(c) stopped only by the near tie: evidence of wrong answers",
          sorted(round(float(r["evidence"]), 2) for r in wrong if only_tie(r)), "of correct ones",
          sorted(round(float(r["evidence"]), 2) for r in right if only_tie(r)))
    only_agree = lambda r: {column_rule(c) for c in columns[key(r)]} - {None} == {"agreement"}
    print(f"    stopped only by resampling disagreement: {sum(map(only_agree, wrong))} wrong, "
          f"{sum(map(only_agree, right))} correct below the breaking points")


if __name__ == "__main__":
    main(sys.argv[1:])
