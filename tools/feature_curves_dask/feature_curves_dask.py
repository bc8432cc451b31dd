#!/usr/bin/python3
"""The tiled run of the feature_curves tool on a Dask.distributed cluster.

    feature_curves_dask.py INPUT -o OUTPUT.polylines.txt --tile-dir SHARED_DIR
        (--scheduler ADDRESS | --local-workers N) [--tile-points N] [--tool PATH]
        [--keep-tiles] [-- DETECTION OPTIONS...]

This machine runs the steps that run once (plan, resolve, orient, grow,
chain) and the workers run the per-tile steps (sort, scale, fit, filter,
crest), each a `feature_curves --tile-step STEP --tile T` process on the
tile folder, which must be on a file system the workers share.  A step
writes its files under temporary names renamed into place, so a tile whose
worker dies is run again by Dask on another worker, with the same result.
The options after `--` (e.g. `--neighbors 30 --heuristic incremental`) go
to every step that reads them.  The outputs are written by the last step
only, atomically: a failed run leaves none, and removes the tile files
unless --keep-tiles; a failure prints the tool's error line and exits with
its status.
"""

import argparse
import os
import shutil
import subprocess
import sys

PER_TILE_STEPS = ("sort", "scale", "fit", "filter", "crest")
ONCE_STEPS = ("resolve", "orient", "grow")


class StepFailed(RuntimeError):
    """A step that failed: the tool's error line and exit status."""

    def __init__(self, message, status):
        super().__init__(message)
        self.status = status


def run_tool(tool, arguments):
    """Runs the tool; its stdout, or StepFailed with its error line."""
    done = subprocess.run([tool] + arguments, capture_output=True, text=True)
    if done.returncode != 0:
        raise StepFailed(done.stderr.strip() or "%s exited with status %d" % (tool, done.returncode), done.returncode)
    return done.stdout


def tile_step(tool, folder, step, tile, detection):
    """A per-tile step, as a worker runs it.  FEATURE_CURVES_DASK_KILL=STEP:TILE:MARKER
    (a fault injected by the tests) ends the worker process the first time it
    runs that step on that tile, as a machine that dies would."""
    kill = os.environ.get("FEATURE_CURVES_DASK_KILL", "")
    if kill:
        kill_step, kill_tile, marker = kill.split(":", 2)
        if kill_step == step and int(kill_tile) == tile and not os.path.exists(marker):
            open(marker, "w").close()
            os._exit(1)
    run_tool(tool, ["--tile-dir", folder, "--quiet", "--tile-step", step, "--tile", str(tile)] + detection)
    return tile


def parse_arguments(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("input")
    p.add_argument("-o", "--output", required=True, help="the polylines of the curves")
    p.add_argument("--tile-dir", required=True, help="the tile files, on a file system the workers share")
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", help="the address of a running scheduler (tcp://host:8786)")
    where.add_argument("--local-workers", type=int, help="start a local cluster of N worker processes")
    p.add_argument("--tile-points", type=int, default=0, help="tiles of about N points (default: the tool's)")
    p.add_argument("--tool", default=shutil.which("feature_curves") or "feature_curves",
                   help="the feature_curves executable, at the same path on every worker")
    p.add_argument("--keep-tiles", action="store_true")
    p.add_argument("detection", nargs="*", help="after --: detection options of the tool")
    return p.parse_args(argv)


def run(a, client):
    folder = os.path.abspath(a.tile_dir)
    plan = ["--tile-step", "plan", "--tile-dir", folder, "--quiet", a.input] + a.detection
    if a.tile_points > 0:
        plan += ["--tile-points", str(a.tile_points)]
    tiles = int(run_tool(a.tool, plan).split()[1])
    for step in PER_TILE_STEPS:
        futures = client.map(tile_step, [a.tool] * tiles, [folder] * tiles, [step] * tiles, range(tiles),
                             [a.detection] * tiles, pure=False, retries=2)
        client.gather(futures)
        print("feature_curves_dask: %s on %d tiles" % (step, tiles), file=sys.stderr)
        if step in ("scale", "fit", "filter"):
            once = ONCE_STEPS[("scale", "fit", "filter").index(step)]
            run_tool(a.tool, ["--tile-dir", folder, "--quiet", "--tile-step", once] + a.detection)
    run_tool(a.tool, ["--tile-dir", folder, "--quiet", "--tile-step", "chain", "-o", a.output] + a.detection)
    return tiles


def main(argv):
    a = parse_arguments(argv)
    from dask.distributed import Client, LocalCluster

    created = not os.path.exists(a.tile_dir)
    try:
        if a.local_workers:
            # No dashboard: its fixed port would be contended by two local runs at once.
            with LocalCluster(n_workers=a.local_workers, threads_per_worker=1, processes=True,
                              dashboard_address=None) as cluster, \
                 Client(cluster) as client:
                tiles = run(a, client)
        else:
            with Client(a.scheduler) as client:
                tiles = run(a, client)
    except StepFailed as e:
        # The tool's own line (one line, as the tool prints it) and status.
        message = str(e) if str(e).startswith("feature_curves: error: ") else "feature_curves: error: %s" % e
        print(message, file=sys.stderr)
        return e.status if e.status > 0 else 5
    finally:
        if not a.keep_tiles and created:
            shutil.rmtree(a.tile_dir, ignore_errors=True)
    print("feature_curves_dask: %d tiles, wrote %s" % (tiles, a.output))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
