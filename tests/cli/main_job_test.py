#!/usr/bin/env python3
"""The README's main job as a newcomer runs it: the command of scripts/run.sh (its last `exec
build/release/softgrasp ...` line, the one run without arguments) with the built executable, from
a fresh empty working directory (no out/ there), must exit 0 and write the report and figures.

Usage: main_job_test.py SOURCE_DIR SOFTGRASP_EXECUTABLE
"""
import json
import os
import shlex
import subprocess
import sys
import tempfile


def main_job_arguments(run_sh):
    """The arguments after the executable in run.sh's last exec line."""
    lines = [l.strip() for l in open(run_sh, encoding="utf-8") if l.strip().startswith("exec ")]
    if not lines:
        sys.exit(f"main_job_test: {run_sh}: no 'exec' line")
    words = shlex.split(lines[-1])[1:]
    if not words or not words[0].endswith("/softgrasp") or "$" in lines[-1]:
        sys.exit(f"main_job_test: {run_sh}: the last exec line is not a plain softgrasp command: "
                 f"{lines[-1]}")
    return words[1:]


def main(source_dir, executable):
    args = main_job_arguments(os.path.join(source_dir, "scripts", "run.sh"))
    print("main job: softgrasp " + " ".join(args))
    with tempfile.TemporaryDirectory(prefix="softgrasp_main_job_") as cwd:
        p = subprocess.run([executable] + args, cwd=cwd, capture_output=True, text=True)
        if p.returncode != 0:
            print(p.stderr)
            sys.exit(f"main_job_test: exit {p.returncode} from a fresh directory")
        out = os.path.join(cwd, args[args.index("--out") + 1])
        missing = [n for n in ("report.md", "report.json", "fig3.svg", "fig5.svg", "table1.csv")
                   if not os.path.isfile(os.path.join(out, n))]
        if missing:
            sys.exit(f"main_job_test: {out} lacks {missing}")
        report = json.load(open(os.path.join(out, "report.json"), encoding="utf-8"))
        if len(report.get("table1", [])) != 3:
            sys.exit("main_job_test: report.json has no 3-row table1")
        md = open(os.path.join(out, "report.md"), encoding="utf-8").read()
        for section in ("## Table I", "## Sensitivity grid"):
            if section not in md:
                sys.exit(f"main_job_test: report.md has no {section} section")
        if not report.get("sensitivity_grid", {}).get("rows"):
            sys.exit("main_job_test: report.json has no sensitivity grid")
        if [n for n in os.listdir(os.path.dirname(out)) if ".tmp-" in n]:
            sys.exit("main_job_test: a staging directory was left behind")
    print("main job: report written from a fresh directory")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: main_job_test.py SOURCE_DIR SOFTGRASP_EXECUTABLE")
    main(sys.argv[1], sys.argv[2])
