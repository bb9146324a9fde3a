#!/usr/bin/env python3
"""The state of a `satsim bench paper` output folder, run by run, as a Markdown table.

    python3 tools/bench_status.py BENCH_DIR

A bench at the paper's scale runs for hours and can be stopped and continued (its runs'
checkpoints). This lists each run of the folder's sweeps in the bench's run order (the
number `--shard I/N` selects by): its section, configuration and algorithm; whether it is
finished, has a checkpoint (stopped part way) or has not started; and for a finished run its
steady path length and collisions (mean over learners ± the half-width of the 95 %
t-interval, as summary.json gives them), its capped learning epochs and test trials, its
environment steps and wall seconds. A last line sums the finished runs' steps and seconds.
It reads the folder only.
"""
import json
import os
import sys
import tomllib

SWEEPS = [("sweep-4.2", "4.2/4.4"), ("sweep-4.3", "4.3"), ("sweep-maps", "maps")]


class BenchFileError(Exception):
    """A file of the folder that cannot be read, named."""


def load(path, loader, mode):
    try:
        with open(path, mode) as f:
            return loader(f)
    except (OSError, ValueError) as e:  # tomllib and json errors are ValueErrors
        raise BenchFileError(f"{path}: cannot be read: {type(e).__name__}: {e}") from e


def number(x):
    return "%.4g" % x


def rows(bench_dir):
    index = 0
    for folder, section in SWEEPS:
        plan_path = os.path.join(bench_dir, folder, "sweep_plan.toml")
        if not os.path.exists(plan_path):
            continue
        plan = load(plan_path, tomllib.load, "rb")
        try:
            axes = plan["axes"]
            runs = [(run["id"], run["values"], json.loads(run["values"][axes.index("learner.algorithms")]))
                    for run in plan["run"]]
        except (KeyError, IndexError, TypeError, ValueError) as e:
            raise BenchFileError(f"{plan_path}: not a sweep plan ({type(e).__name__}: {e})") from e
        for run_id, values, algorithms in runs:
            shown = [f"{axis} {value}" for axis, value in zip(axes, values) if axis not in ("seed", "learner.algorithms")]
            algorithm = ", ".join(algorithms)
            run_dir = os.path.join(bench_dir, folder, "runs", run_id)
            row = {"index": index, "section": section, "configuration": "; ".join(shown),
                   "algorithm": algorithm, "state": "not started"}
            if os.path.exists(os.path.join(run_dir, "done")):
                summary_path = os.path.join(run_dir, "summary.json")
                summary = load(summary_path, json.load, "r")
                try:
                    a = summary["algorithms"][0]
                    row.update(state="finished",
                               path=f"{number(a['steady_path_length'])} ± {number(a['steady_path_length_ci95'])}",
                               collisions=f"{number(a['steady_collisions'])} ± {number(a['steady_collisions_ci95'])}",
                               capped=f"{a['capped_learning_epochs']} / {a['capped_test_trials']}",
                               steps=a["env_steps"], wall_s=a["wall_seconds"])
                except (KeyError, IndexError, TypeError) as e:
                    raise BenchFileError(f"{summary_path}: not a run's summary ({type(e).__name__}: {e})") from e
            elif os.path.isdir(os.path.join(run_dir, "checkpoint")):
                row["state"] = "checkpoint"
            yield row
            index += 1


def table(bench_dir):
    out = ["| run | section | configuration | algorithm | state | steady path (steps) | steady collisions "
           "| capped epochs / trials | environment steps | wall s |", "|---|---|---|---|---|---|---|---|---|---|"]
    steps = wall = finished = total = 0
    for r in rows(bench_dir):
        total += 1
        cells = [str(r["index"]), r["section"], r["configuration"], r["algorithm"], r["state"]]
        if r["state"] == "finished":
            finished += 1
            steps += r["steps"]
            wall += r["wall_s"]
            cells += [r["path"], r["collisions"], r["capped"], "%.3g" % r["steps"], "%.0f" % r["wall_s"]]
        else:
            cells += [""] * 5
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append(f"{finished} of {total} runs finished: {steps:.3g} environment steps, {wall:.0f} s of run wall time.")
    return "\n".join(out) + "\n"


def main(argv):
    if len(argv) != 2:
        print("usage: python3 tools/bench_status.py BENCH_DIR", file=sys.stderr)
        return 2
    bench_dir = argv[1]
    if not any(os.path.exists(os.path.join(bench_dir, folder, "sweep_plan.toml")) for folder, _ in SWEEPS):
        print(f"{bench_dir}: not a bench paper output folder (no sweep-*/sweep_plan.toml)", file=sys.stderr)
        return 2
    try:
        text = table(bench_dir)
    except BenchFileError as e:
        print(e, file=sys.stderr)
        return 2
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
