#!/usr/bin/python3
"""Smoke test of an ompl::tools::Benchmark program: runs it with tiny settings, turns its logs into a
database with scripts/benchmark_database.py and checks the database with sqlite3 (independently of that
script): every expected planner has its runs, the expected run columns exist, the version is filled in,
the checker verdict is present exactly for the exact solutions, and the plots are written.

    benchmark_smoke_test.py --program BIN --database-script PY --planners A,B --columns x,y
                            [--experiments N] -- PROGRAM_ARGUMENTS..."""
import argparse
import os
import sqlite3
import subprocess
import sys
import tempfile


def check(condition, message):
    if not condition:
        print("FAIL: " + message, file=sys.stderr)
        sys.exit(1)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--program", required=True)
    parser.add_argument("--database-script", required=True)
    parser.add_argument("--planners", required=True, help="comma-separated planner names in the database")
    parser.add_argument("--columns", required=True, help="comma-separated run columns the database must have")
    parser.add_argument("--experiments", type=int, required=True, help="how many logs the program must write")
    parser.add_argument("arguments", nargs=argparse.REMAINDER)
    options = parser.parse_args()
    arguments = [a for a in options.arguments if a != "--"]
    with tempfile.TemporaryDirectory() as scratch:
        logs = os.path.join(scratch, "logs")
        run = subprocess.run([options.program, "--output", logs] + arguments, capture_output=True, text=True)
        sys.stderr.write(run.stderr[-3000:])
        check(run.returncode == 0, "%s exited %d" % (options.program, run.returncode))
        check("[1/" in run.stderr, "no progress on stderr")
        written = sorted(f for f in os.listdir(logs) if f.endswith(".log"))
        check(len(written) == options.experiments, "%d logs, expected %d: %s" % (len(written), options.experiments,
                                                                              written))
        database = os.path.join(scratch, "results.db")
        plots = os.path.join(scratch, "plots")
        made = subprocess.run([options.database_script, logs, "-d", database, "--summary", "--plots", plots],
                              capture_output=True, text=True)
        sys.stdout.write(made.stdout)
        check(made.returncode == 0, "benchmark_database.py exited %d: %s" % (made.returncode, made.stderr[-2000:]))

        connection = sqlite3.connect(database)
        cursor = connection.cursor()
        tables = {row[0] for row in cursor.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        check({"experiments", "plannerConfigs", "runs", "enums", "progress"} <= tables,
              "Planner Arena's tables missing: %s" % sorted(tables))
        experiments = cursor.execute("SELECT COUNT(*) FROM experiments").fetchone()[0]
        check(experiments == options.experiments, "%d experiments in the database" % experiments)
        versions = {row[0] for row in cursor.execute("SELECT DISTINCT version FROM experiments")}
        check(all(v.startswith("OMPL 1.") for v in versions), "version not filled in: %s" % versions)
        runs_per_planner = dict(cursor.execute(
            "SELECT plannerConfigs.name, COUNT(*) FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
            "GROUP BY plannerConfigs.name"))
        for planner in options.planners.split(","):
            check(runs_per_planner.get("geometric_" + planner, 0) > 0,
                  "no runs of %s; planners: %s" % (planner, sorted(runs_per_planner)))
        columns = {row[1] for row in cursor.execute("PRAGMA table_info(runs)")}
        for column in options.columns.split(","):
            check(column in columns, "no column %s in runs: %s" % (column, sorted(columns)))
        exact_without_verdict = cursor.execute(
            "SELECT COUNT(*) FROM runs WHERE solved = 1 AND approximate_solution = 0 AND checker_verdict IS NULL"
        ).fetchone()[0]
        check(exact_without_verdict == 0, "%d exact solutions without a checker verdict" % exact_without_verdict)
        verdict_without_exact = cursor.execute(
            "SELECT COUNT(*) FROM runs WHERE checker_verdict IS NOT NULL AND NOT (solved = 1 AND "
            "approximate_solution = 0)").fetchone()[0]
        check(verdict_without_exact == 0, "%d verdicts on runs without an exact solution" % verdict_without_exact)
        labels = [row[0] for row in cursor.execute("SELECT description FROM enums WHERE name = 'status'")]
        check(labels.count("Unknown status") == 1 and "Abort" in labels, "status enum not relabelled: %s" % labels)
        if "infeasible" in columns:
            mislabelled = cursor.execute(
                "SELECT COUNT(*) FROM runs JOIN enums ON enums.name = 'status' AND enums.value = runs.status "
                "WHERE runs.infeasible = 1 AND enums.description != 'Infeasible'").fetchone()[0]
            check(mislabelled == 0, "%d infeasible runs without the Infeasible status" % mislabelled)
        for name in ("time.png", "time.svg", "success.png", "success.svg"):
            check(os.path.getsize(os.path.join(plots, name)) > 0, "plot %s missing" % name)
    print("ok: %d experiments, runs per planner %s" % (experiments, runs_per_planner))


if __name__ == "__main__":
    main()
