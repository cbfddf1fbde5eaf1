#!/usr/bin/env python3
"""Issue 17's soak: one long DDS run of the averaged paper case, memory and exchange over time.

    python3 bench/repetition/soak.py [--duration-s 3600] [--window-s 600] [--scenario FILE]

Runs `nmg run` (15 processes over DDS) of the averaged paper case for DURATION simulated
seconds, samples every process's RSS from /proc every 5 s of wall time with the simulated
time the plant has reached (progress.json), and reports per process the mean RSS over the
first WINDOW simulated seconds after start-up and over the last WINDOW (the launcher's
while the plant runs: its results stage after the run reads the whole time series and
is reported apart), and the plant's
per-tick exchange median over the same two windows (plant_timing.json's
exchange_median_us_per_minute). Not in CI: an hour of simulated time takes about half an
hour on 2 cores. Exit 1 if the run failed, a process grew by more than --max-growth-mb,
or the exchange median of the last window is more than --max-exchange-ratio of the first.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from repetition import REPO, domain_port_files, proc_status, shm_files_of  # noqa: E402


def progress_sim_s(out):
    try:
        with open(os.path.join(out, "progress.json")) as f:
            return json.load(f).get("sim_time_s", -1.0)
    except (OSError, ValueError):
        return -1.0


def process_table(out):
    try:
        with open(os.path.join(out, "processes.json")) as f:
            table = json.load(f)
        return {k: v for k, v in table.items() if isinstance(v, int) and k != "domain_id"}
    except (OSError, ValueError):
        return {}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duration-s", type=float, default=3600.0)
    ap.add_argument("--window-s", type=float, default=600.0)
    ap.add_argument("--warmup-s", type=float, default=30.0, help="start-up left out of the first window")
    ap.add_argument("--max-growth-mb", type=float, default=8.0)
    ap.add_argument("--max-exchange-ratio", type=float, default=1.25)
    ap.add_argument("--scenario", default=os.path.join(REPO, "configs/ieee123_nmg7_averaged.yaml"))
    ap.add_argument("--nmg", default=os.environ.get("NMG", os.path.join(REPO, "build/default/bin/nmg")))
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="nmg-soak-")
    try:
        scenario = os.path.join(work, "soak.yaml")
        with open(scenario, "w") as f:
            # The feeder path is given absolute: a relative one resolves against this file's folder.
            f.write(f"extends: {os.path.abspath(args.scenario)}\n"
                    f"plant: {{emt: {{feeder: {os.path.join(REPO, 'configs/ieee123/IEEE123Master.dss')}}}}}\n"
                    f"time: {{duration_s: {args.duration_s}}}\n")
        out = os.path.join(work, "out")
        print(f"machine: {os.cpu_count()} cores, load average {open('/proc/loadavg').read().split()[:3]}")
        t0 = time.time()
        with open(os.path.join(work, "stderr.txt"), "w") as log:
            proc = subprocess.Popen([args.nmg, "run", scenario, "--out", out, "--quiet", "--no-plots"],
                                    stdout=log, stderr=log)
            samples = {}  # name -> [(sim_s, rss_kb)]
            pids = {}
            shm = set()  # every /dev/shm file the run's processes were seen holding
            results_peak_kb = 0  # the launcher's RSS once the plant is gone: the results stage
            while proc.poll() is None:
                time.sleep(5)
                pids = pids or process_table(out)
                sim = progress_sim_s(out)
                plant_alive = "plant" in pids and proc_status(pids["plant"]) is not None
                for name, pid in pids.items():
                    s = proc_status(pid)
                    if s is None or sim < 0:
                        continue
                    if name == "launcher" and not plant_alive:
                        results_peak_kb = max(results_peak_kb, s[0])
                        continue
                    samples.setdefault(name, []).append((sim, s[0]))
                    if name != "launcher":
                        shm |= shm_files_of(pid)
        wall = time.time() - t0
        summary = json.load(open(os.path.join(out, "summary.json")))
        timing = json.load(open(os.path.join(out, "plant_timing.json")))
        print(f"run: exit {proc.returncode}, completed {summary.get('completed')}, {args.duration_s:.0f} s simulated "
              f"in {wall:.0f} s wall, processes lost {len(summary.get('processes_lost', []))}")
        ok = proc.returncode == 0 and summary.get("completed") is True

        first_lo, first_hi = args.warmup_s, args.warmup_s + args.window_s
        last_lo = args.duration_s - args.window_s
        print(f"\nRSS (MB), mean over simulated {first_lo:.0f}-{first_hi:.0f} s and {last_lo:.0f}-{args.duration_s:.0f} s")
        print(f"{'process':10} {'first':>8} {'last':>8} {'growth':>8} {'samples':>8}")
        for name, rows in sorted(samples.items()):
            early = [r for s, r in rows if first_lo <= s < first_hi]
            late = [r for s, r in rows if s >= last_lo]
            if not early or not late:
                print(f"{name:10} (too few samples)")
                continue
            a, b = statistics.mean(early) / 1024, statistics.mean(late) / 1024
            print(f"{name:10} {a:8.1f} {b:8.1f} {b - a:8.2f} {len(rows):8d}")
            ok &= (b - a) <= args.max_growth_mb

        print(f"(the launcher's RSS during the run; afterwards its results stage, which reads the whole "
              f"time series, peaked at {results_peak_kb / 1024:.1f} MB)")

        per_minute = timing.get("exchange_median_us_per_minute", [])
        n = max(1, int(args.window_s // 60))
        if len(per_minute) >= 2 * n:
            skip = int(args.warmup_s // 60)
            first = statistics.median(per_minute[skip:skip + n])
            last = statistics.median(per_minute[-n:])
            print(f"\nexchange median (us): first window {first:.0f}, last window {last:.0f}, ratio {last / first:.3f}; "
                  f"whole run {timing['exchange_median_us']:.0f} (p99 {timing['exchange_p99_us']:.0f})")
            ok &= last / first <= args.max_exchange_ratio
        else:
            print("\nexchange: run too short for two windows")
        time.sleep(1)
        domain = json.load(open(os.path.join(out, "processes.json"))).get("domain_id")
        left = sorted(set(f for f in shm if os.path.exists(f)) | set(domain_port_files(domain) if domain is not None else []))
        print(f"/dev/shm: the run's processes held {len(shm)} files; left behind: {len(left)} {left[:5]}")
        ok &= not left
        print("verdict:", "OK" if ok else "FAILED")
        return 0 if ok else 1
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
