#!/usr/bin/env python3
"""Issue 17's repetition benchmark: many short stand-in runs, back to back and at once.

    python3 bench/repetition/repetition.py [--serial 50] [--parallel 10] [--scenario FILE]

Runs `nmg run` of the stand-in scenario (configs/standin_7mg.yaml, 6 simulated s, 15
processes) SERIAL times one after the other, then PARALLEL runs at once, and reports:

* every run's exit code (all must be 0) and any process lost or dropped;
* /dev/shm: files and bytes before, after each run (back to back) and at the end;
* open files: the launcher's and every child's descriptor count early in the run and late
  in it; the machine's allocated file handles (/proc/sys/fs/file-nr) before and after;
* domain locks: files under /tmp/nmg-domains and how many are held after the runs;
* memory: each process's RSS early in the run (first sample after tick 10) and late in
  it (last sample before it exits), and its peak (VmHWM), per role.

Samples come from /proc every 20 ms; the pids from each run's processes.json. Not in CI:
50 + 10 runs take several minutes on 2 cores. Exit 1 if a run failed or something grew.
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

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def shm_state():
    names = os.listdir("/dev/shm")
    size = 0
    for n in names:
        try:
            size += os.path.getsize(os.path.join("/dev/shm", n))
        except OSError:
            pass
    return len(names), size


def allocated_file_handles():
    with open("/proc/sys/fs/file-nr") as f:
        return int(f.read().split()[0])


def domain_locks():
    d = "/tmp/nmg-domains"
    return sorted(os.listdir(d)) if os.path.isdir(d) else []


def open_files_under(pid, prefix):
    """The files under `prefix` a process has open (/proc/<pid>/fd)."""
    files = set()
    try:
        for fd in os.listdir(f"/proc/{pid}/fd"):
            target = os.readlink(f"/proc/{pid}/fd/{fd}")
            if target.startswith(prefix):
                files.add(target)
    except OSError:
        pass
    return files


def held_domain_locks():
    """Lock files some live process has open (lsof-free)."""
    held = set()
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            held |= open_files_under(pid, "/tmp/nmg-domains/")
    return held


def shm_files_of(pid):
    """The /dev/shm files a process has open or mapped."""
    files = open_files_under(pid, "/dev/shm/")
    try:
        with open(f"/proc/{pid}/maps") as f:
            for line in f:
                at = line.find("/dev/shm/")
                if at >= 0:
                    files.add(line[at:].split()[0])
    except OSError:
        pass
    return files


def domain_port_files(domain):
    """Fast DDS port files of a domain's RTPS port range, 7400 + 250 d + [0, 250)."""
    first = 7400 + 250 * domain
    out = []
    for n in os.listdir("/dev/shm"):
        at = n.find("fastrtps_port")
        if at < 0:
            continue
        digits = "".join(c for c in n[at + 13:at + 18] if c.isdigit())
        if digits and first <= int(digits) < first + 250:
            out.append("/dev/shm/" + n)
    return out


def proc_status(pid):
    """(rss_kb, hwm_kb, open_fds) of a live process, or None."""
    try:
        rss = hwm = None
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    rss = int(line.split()[1])
                elif line.startswith("VmHWM:"):
                    hwm = int(line.split()[1])
        fds = len(os.listdir(f"/proc/{pid}/fd"))
        if rss is None:
            return None
        return rss, hwm, fds
    except OSError:
        return None


def progress_tick(out):
    try:
        with open(os.path.join(out, "progress.json")) as f:
            return json.load(f).get("tick", -1)
    except (OSError, ValueError):
        return -1


class Run:
    def __init__(self, nmg, scenario, out):
        self.out = out
        os.makedirs(out, exist_ok=True)
        self.log = open(os.path.join(out, "nmg_stderr.txt"), "w")
        self.proc = subprocess.Popen([nmg, "run", scenario, "--out", out, "--quiet"], stdout=self.log, stderr=self.log)
        self.first = {}  # name -> (rss, hwm, fds) first sample after tick 10
        self.last = {}  # name -> last sample while alive
        self.pids = {}
        self.domain = None
        self.shm = set()  # every /dev/shm file its processes were seen holding

    def sample(self):
        if not self.pids:
            try:
                with open(os.path.join(self.out, "processes.json")) as f:
                    table = json.load(f)
                self.pids = {k: v for k, v in table.items() if isinstance(v, int) and k != "domain_id"}
                self.domain = table.get("domain_id")
            except (OSError, ValueError):
                return
        early = progress_tick(self.out) >= 10
        for name, pid in self.pids.items():
            s = proc_status(pid)
            if s is None:
                continue
            if early and name not in self.first:
                self.first[name] = s
            if name in self.first:
                self.last[name] = s
            if name != "launcher":
                self.shm |= shm_files_of(pid)

    def done(self):
        return self.proc.poll() is not None

    def result(self):
        self.log.close()
        summary = {}
        try:
            with open(os.path.join(self.out, "summary.json")) as f:
                summary = json.load(f)
        except (OSError, ValueError):
            pass
        events = ""
        try:
            with open(os.path.join(self.out, "events.csv")) as f:
                events = f.read()
        except OSError:
            pass
        left = sorted(f for f in self.shm if os.path.exists(f))
        if self.domain is not None:
            left = sorted(set(left) | set(domain_port_files(self.domain)))
        return {
            "exit": self.proc.returncode,
            "shm_used": len(self.shm),
            "shm_left": left,
            "lost": summary.get("processes_lost", []),
            "dropped": events.count(",process_dropped,"),
            "first": self.first,
            "last": self.last,
        }


def run_batch(nmg, scenario, work, name, count, at_once):
    results, shm_after = [], []
    pending = list(range(count))
    running = []
    while pending or running:
        while pending and len(running) < at_once:
            i = pending.pop(0)
            running.append(Run(nmg, scenario, os.path.join(work, f"{name}{i:02d}")))
        time.sleep(0.02)
        for r in running:
            r.sample()
        for r in [r for r in running if r.done()]:
            running.remove(r)
            results.append(r.result())
            shutil.rmtree(r.out, ignore_errors=True)
            if at_once == 1:
                shm_after.append(shm_state())  # the whole /dev/shm: other users' runs come and go too
    return results, shm_after


def role(name):
    return "".join(c for c in name if not c.isdigit())


def report(title, results):
    print(f"\n== {title}: {len(results)} runs")
    codes = [r["exit"] for r in results]
    print(f"exit codes: {sorted(set(codes))} ({codes.count(0)} of {len(codes)} exit 0)")
    lost = sum(len(r["lost"]) for r in results)
    dropped = sum(r["dropped"] for r in results)
    print(f"processes lost: {lost}, process_dropped events: {dropped}")
    left = [f for r in results for f in r["shm_left"]]
    used = statistics.median(r["shm_used"] for r in results)
    print(f"/dev/shm: a run's processes held {used:.0f} files (median); left behind by all runs: {len(left)} {left[:5]}")
    per_role = {}
    for r in results:
        for name, first in r["first"].items():
            last = r["last"].get(name, first)
            per_role.setdefault(role(name), []).append((first, last))
    print(f"{'role':9} {'n':>4} {'RSS early MB':>13} {'RSS late MB':>12} {'late-early KB max':>18} "
          f"{'peak MB max':>12} {'fds early':>10} {'fds late max':>13}")
    for ro, rows in sorted(per_role.items()):
        early = statistics.median(f[0] for f, _ in rows) / 1024
        late = statistics.median(l[0] for _, l in rows) / 1024
        growth = max(l[0] - f[0] for f, l in rows)
        peak = max(l[1] for _, l in rows) / 1024
        fds_early = statistics.median(f[2] for f, _ in rows)
        fds_late = max(l[2] for _, l in rows)
        print(f"{ro:9} {len(rows):4d} {early:13.1f} {late:12.1f} {growth:18d} {peak:12.1f} {fds_early:10.0f} {fds_late:13d}")
    # Does a later run's process start bigger than an earlier one's? (a leak across runs would be in the launcher only)
    return codes.count(0) == len(codes) and lost == 0 and dropped == 0 and not left


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--serial", type=int, default=50)
    ap.add_argument("--parallel", type=int, default=10)
    ap.add_argument("--scenario", default=os.path.join(REPO, "configs/standin_7mg.yaml"))
    ap.add_argument("--nmg", default=os.environ.get("NMG", os.path.join(REPO, "build/default/bin/nmg")))
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="nmg-repetition-")
    try:
        print(f"machine: {os.cpu_count()} cores, load average {open('/proc/loadavg').read().split()[:3]}")
        shm0, fh0, locks0, held0 = shm_state(), allocated_file_handles(), domain_locks(), held_domain_locks()
        print(f"before: /dev/shm {shm0[0]} files {shm0[1] / 1e6:.1f} MB; file handles {fh0}; "
              f"domain lock files {len(locks0)}")
        ok = True
        t0 = time.time()
        serial, shm_after = run_batch(args.nmg, args.scenario, work, "serial", args.serial, 1)
        wall = time.time() - t0
        ok &= report(f"back to back ({wall:.0f} s wall, {wall / max(args.serial, 1):.1f} s per run)", serial)
        if shm_after:
            counts = [c for c, _ in shm_after]
            print(f"/dev/shm files after each run (the machine's): min {min(counts)} max {max(counts)} "
                  f"(first {counts[0]}, last {counts[-1]}; before {shm0[0]})")
        t0 = time.time()
        parallel, _ = run_batch(args.nmg, args.scenario, work, "parallel", args.parallel, args.parallel)
        ok &= report(f"{args.parallel} at once ({time.time() - t0:.0f} s wall)", parallel)
        time.sleep(1)
        shm1, fh1, locks1 = shm_state(), allocated_file_handles(), domain_locks()
        held = held_domain_locks()
        print(f"\nafter: /dev/shm {shm1[0]} files {shm1[1] / 1e6:.1f} MB (before {shm0[0]}); "
              f"file handles {fh1} (before {fh0}; the machine's, other users included); "
              f"domain lock files {len(locks1)} (before {len(locks0)}), held by a live process: {len(held)} "
              f"(before {len(held0)}; other users' runs hold theirs)")
        ok &= not (held - held0)
        print("verdict:", "OK" if ok else "FAILED")
        return 0 if ok else 1
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
