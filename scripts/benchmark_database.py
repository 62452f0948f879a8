#!/usr/bin/python3
"""Turns ompl::tools::Benchmark logs into a Planner Arena database, with plots and a summary table.

    scripts/benchmark_database.py LOG_OR_FOLDER... -d results.db [--plots DIR] [--summary]

1. Debian's ompl_benchmark_statistics (package ompl-demos) reads the logs (a folder stands for the *.log
   files in it) into a new database, written next to -d and renamed over it only when complete.
2. Fix-ups that keep Planner Arena's schema (no table or column of ours is renamed or dropped):
   - the OMPL version: Debian builds OMPL with an empty version string (OMPL_VERSION ""), so the
     experiments' version column says "OMPL version" or "OMPL 0.0.0"; it becomes "OMPL <pkg-config
     --modversion ompl>";
   - OMPL 1.5.2 labels ABORT "Unknown status" (a second time) in the status enum: it becomes "Abort";
   - our planners' unsolved searches: OMPL 1.5.2 has no "infeasible" status, so CLCBS and Prioritized end
     a search that ran out of options with ABORT and the run property infeasible = 1. Such runs get the
     status "Infeasible" (a value added to the status enum), so that Planner Arena's status chart tells
     them apart from aborts and timeouts (--keep-statuses leaves them as ABORT). The infeasible column
     stays.
3. --plots DIR writes time.png / time.svg (box plot of the run time per planner, solved runs) and
   success.png / success.svg (share of runs with an exact solution the plan checker accepts, and of exact
   solutions, per planner), one panel per experiment phase when the logs carry a phase.
4. --summary prints a Markdown table per planner (and phase): runs, exact solutions, checker-accepted,
   timeouts, infeasible, median time of the solved runs, median makespan where reported.

Exit codes: 0 done, 1 a tool failed, 2 usage error (bad arguments, no logs)."""
import argparse
import os
import shutil
import sqlite3
import statistics
import subprocess
import sys
import tempfile

STATISTICS = "ompl_benchmark_statistics"


def fail(message, code=1):
    print("benchmark_database: " + message, file=sys.stderr)
    sys.exit(code)


def collect_logs(paths):
    logs = []
    for path in paths:
        if os.path.isdir(path):
            logs += sorted(os.path.join(path, f) for f in os.listdir(path) if f.endswith(".log"))
        elif os.path.isfile(path):
            logs.append(path)
        else:
            fail("%s: no such log file or folder" % path, 2)
    if not logs:
        fail("no *.log files in " + " ".join(paths), 2)
    return logs


def ompl_version():
    try:
        return subprocess.run(["pkg-config", "--modversion", "ompl"], check=True, capture_output=True,
                              text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def columns(cursor, table):
    return [row[1] for row in cursor.execute("PRAGMA table_info(%s)" % table)]


def fix_up(database, version, relabel):
    connection = sqlite3.connect(database)
    cursor = connection.cursor()
    if version:
        cursor.execute("UPDATE experiments SET version = ? WHERE version IN ('OMPL version', 'OMPL 0.0.0', 'OMPL ', "
                       "'OMPL')", ("OMPL " + version,))
    # OMPL 1.5.2's PlannerStatus::asString() has no text for ABORT (value 8) and writes "Unknown status" a second
    # time into the logs' status enum; the value after CRASH is ABORT.
    cursor.execute("UPDATE enums SET description = 'Abort' WHERE name = 'status' AND description = 'Unknown status' "
                   "AND value > 0")
    if relabel and "infeasible" in columns(cursor, "runs"):
        abort = cursor.execute("SELECT value FROM enums WHERE name = 'status' AND description = 'Abort'").fetchone()
        if abort is not None:
            label = cursor.execute("SELECT value FROM enums WHERE name = 'status' AND description = 'Infeasible'"
                                   ).fetchone()
            if label is None:
                value = cursor.execute("SELECT MAX(value) + 1 FROM enums WHERE name = 'status'").fetchone()[0]
                cursor.execute("INSERT INTO enums VALUES ('status', ?, 'Infeasible')", (value,))
                label = (value,)
            cursor.execute("UPDATE runs SET status = ? WHERE infeasible = 1 AND status = ?", (label[0], abort[0]))
    connection.commit()
    connection.close()


def run_rows(database):
    """One dict per run: planner, experiment, phase, status text, and the columns the summary uses."""
    connection = sqlite3.connect(database)
    cursor = connection.cursor()
    run_columns = columns(cursor, "runs")
    phase = "experiments.phase" if "phase" in columns(cursor, "experiments") else "''"
    optional = [c for c in ("checker_verdict", "infeasible", "makespan") if c in run_columns]
    query = ("SELECT plannerConfigs.name, experiments.name, %s, enums.description, runs.time, runs.solved, "
             "runs.approximate_solution%s FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
             "JOIN experiments ON runs.experimentid = experiments.id LEFT JOIN enums ON enums.name = 'status' "
             "AND enums.value = runs.status" % (phase, "".join(", runs." + c for c in optional)))
    rows = []
    for values in cursor.execute(query):
        row = dict(zip(["planner", "experiment", "phase", "status", "time", "solved", "approximate"] + optional,
                       values))
        row["planner"] = row["planner"].replace("geometric_", "", 1)
        row["exact"] = bool(row["solved"]) and not row["approximate"]
        rows.append(row)
    connection.close()
    return rows


def grouped(rows):
    groups = {}
    for row in rows:
        groups.setdefault((row["phase"] or "", row["planner"]), []).append(row)
    return dict(sorted(groups.items()))


def fmt(value, digits=3):
    return "-" if value is None else ("%." + str(digits) + "f") % value


def summary(rows):
    print("| phase | planner | runs | exact | checker ok | timeout | infeasible | median time of exact [s] "
          "| median makespan [s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (phase, planner), group in grouped(rows).items():
        exact = [r for r in group if r["exact"]]
        accepted = [r for r in exact if r.get("checker_verdict") == 1]
        timeouts = sum(1 for r in group if r["status"] == "Timeout")
        infeasible = sum(1 for r in group if r.get("infeasible") == 1)
        times = [r["time"] for r in exact]
        makespans = [r["makespan"] for r in exact if r.get("makespan") is not None]
        print("| %s | %s | %d | %d | %d | %d | %d | %s | %s |" % (
            phase or "-", planner, len(group), len(exact), len(accepted), timeouts, infeasible,
            fmt(statistics.median(times) if times else None),
            fmt(statistics.median(makespans) if makespans else None, 1)))


def plots(rows, folder):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        fail("--plots needs matplotlib for /usr/bin/python3 (Debian package python3-matplotlib)")
    os.makedirs(folder, exist_ok=True)
    groups = grouped(rows)
    phases = sorted({phase for phase, _ in groups})
    planners = sorted({planner for _, planner in groups})

    def figure(name, draw, ylabel):
        fig, axes = plt.subplots(1, len(phases), figsize=(max(6, 1.1 * len(planners)) * len(phases) ** 0.5 + 2, 4.5),
                                 squeeze=False, sharey=True)
        for axis, phase in zip(axes[0], phases):
            names = [p for p in planners if (phase, p) in groups]
            draw(axis, names, [groups[(phase, p)] for p in names])
            axis.set_title(phase or "all problems")
            axis.tick_params(axis="x", labelrotation=60)
            axis.grid(axis="y", alpha=0.3)
        axes[0][0].set_ylabel(ylabel)
        fig.tight_layout()
        for extension in ("png", "svg"):
            fig.savefig(os.path.join(folder, name + "." + extension), dpi=120)
        plt.close(fig)

    def time_boxes(axis, names, groups_):
        data = [[r["time"] for r in g if r["exact"]] or [float("nan")] for g in groups_]
        axis.boxplot(data, labels=names, showfliers=True)
        axis.set_yscale("log")

    def success_bars(axis, names, groups_):
        positions = range(len(names))
        exact = [100.0 * sum(r["exact"] for r in g) / len(g) for g in groups_]
        checked = [100.0 * sum(1 for r in g if r["exact"] and r.get("checker_verdict") == 1) / len(g) for g in groups_]
        axis.bar([p - 0.2 for p in positions], exact, width=0.4, label="exact solution")
        axis.bar([p + 0.2 for p in positions], checked, width=0.4, label="accepted by the plan checker")
        axis.set_xticks(list(positions))
        axis.set_xticklabels(names)
        axis.set_ylim(0, 125)
        axis.set_yticks(range(0, 101, 20))
        axis.legend(loc="upper center", ncol=2, fontsize="small")

    figure("time", time_boxes, "time of exact solutions [s]")
    figure("success", success_bars, "runs [%]")
    print("benchmark_database: plots in %s (time, success; png and svg)" % folder, file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("logs", nargs="+", help="ompl::tools::Benchmark log files or folders of them")
    parser.add_argument("-d", "--database", required=True, help="the SQLite database to write (replaced)")
    parser.add_argument("--plots", metavar="DIR", help="write time and success plots (png, svg) into DIR")
    parser.add_argument("--summary", action="store_true", help="print a Markdown summary table")
    parser.add_argument("--keep-statuses", action="store_true", help="leave infeasible runs as ABORT")
    arguments = parser.parse_args()
    if shutil.which(STATISTICS) is None:
        fail(STATISTICS + " not found: install Debian's ompl-demos (scripts/setup.sh does)")
    logs = collect_logs(arguments.logs)
    folder = os.path.dirname(os.path.abspath(arguments.database))
    os.makedirs(folder, exist_ok=True)
    handle, temporary = tempfile.mkstemp(suffix=".db", dir=folder)
    os.close(handle)
    os.remove(temporary)  # ompl_benchmark_statistics appends to an existing database
    try:
        result = subprocess.run([STATISTICS] + logs + ["-d", temporary], capture_output=True, text=True)
        if result.returncode != 0 or not os.path.exists(temporary):
            fail("%s failed on %d logs:\n%s" % (STATISTICS, len(logs), result.stderr.strip()[-2000:]))
        fix_up(temporary, ompl_version(), not arguments.keep_statuses)
        os.replace(temporary, arguments.database)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
    print("benchmark_database: %d logs -> %s" % (len(logs), arguments.database), file=sys.stderr)
    rows = run_rows(arguments.database)
    if arguments.summary:
        summary(rows)
    if arguments.plots:
        plots(rows, arguments.plots)


if __name__ == "__main__":
    main()
