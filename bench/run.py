#!/usr/bin/env python3
"""The benchmark suite of issue 7 (`make bench`, `make bench-callgrind`).

make bench: every scene of bench/scenes/ (S1..S4, and S5 = S1 at 320x240 rgb565 fixed point on one
thread) through

  lux float and lux fixed, 1 and 2 threads     build/bin/lux-render SCENE --bench N ...
  Mesa llvmpipe, LP_NUM_THREADS=1 and 2        build/bin/lux-mesa-render SCENE --bench N
  Mesa softpipe                                (GALLIUM_DRIVER=softpipe)

back to back in the same run: the configurations take turns in every repetition (so a burst of load
on the machine hits all of them alike), and the median frames/s over the repetitions is reported.
N is chosen per scene from a short calibration run so that one run lasts about --seconds; both
thread counts of a pipeline use the same N, so their checksums (of the last frame) must be equal:
a mismatch fails the run (exit status 1, after the results are written). Peak memory is the
maximum resident set size of the process (getrusage of the child, from wait4).

Then build/bin/lux-bench-micro (ns per lit vertex, per shaded pixel). Writes bench/results.md,
bench/results.json, bench/results.png (build/bin/lux-bench-plot) and appends one line to
bench/history.jsonl, whose last runs make the before/after table of results.md.

make bench-callgrind: instructions per frame of S1 and S2, float and fixed, one thread, counted by
valgrind --tool=callgrind (deterministic): runs of 1 and 3 benchmark frames, the difference divided
by 2, so parsing, mesh building and the warm-up frame do not count. Writes bench/callgrind.md.

Only the Python standard library is used.
"""
import argparse
import datetime
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.environ.get("BUILD", "build")
if not os.path.isabs(BUILD):
    BUILD = os.path.join(ROOT, BUILD)
BIN = os.path.join(BUILD, "bin")
LUX_RENDER = os.path.join(BIN, "lux-render")
MESA_RENDER = os.path.join(BIN, "lux-mesa-render")
MICRO = os.path.join(BIN, "lux-bench-micro")
PLOT = os.path.join(BIN, "lux-bench-plot")
HANDOVER = os.path.join(BIN, "lux-bench-handover")
SCENES_DIR = os.path.join(HERE, "scenes")

# id, file, title, width, height, extra lux options, lux only (the plot's short names: PLOT_NAMES)
SCENES = [
    ("S1", "s1_bunny.scene", "S1 bunny (3674 triangles)", 640, 480, [], False),
    ("S2", "s2_torus.scene", "S2 torus (65,536 triangles)", 640, 480, [], False),
    ("S3", "s3_fill.scene", "S3 fill (32 full-screen quads, overdraw 32)", 640, 480, [], False),
    ("S4", "s4_lights.scene", "S4 lights (S2 with 8 lights)", 640, 480, [], False),
    ("S5", "s1_bunny.scene", "S5 embedded (S1 at 320x240 rgb565, fixed, 1 thread)", 320, 240,
     ["--size", "320x240", "--format", "rgb565"], True),
]
PLOT_NAMES = {"S1": "S1 bunny", "S2": "S2 torus", "S3": "S3 fill (overdraw 32)",
              "S4": "S4 torus, 8 lights", "S5": "S5 embedded 320x240 rgb565"}
# Fragments shaded per frame, where the scene fixes it (S3: every quad covers every pixel and
# passes the depth test, drawn back to front).
FRAGMENTS_PER_FRAME = {"S3": 32 * 640 * 480}

# name, kind, numeric ("float"/"fixed"/None), threads, options or environment, plot colour
LUX_CONFIGS = [
    ("lux float 1t", "lux", "float", 1, ["--threads", "1"], 0),
    ("lux float 2t", "lux", "float", 2, ["--threads", "2"], 1),
    ("lux fixed 1t", "lux", "fixed", 1, ["--fixed", "--threads", "1"], 2),
    ("lux fixed 2t", "lux", "fixed", 2, ["--fixed", "--threads", "2"], 3),
]
S5_CONFIGS = [
    ("lux fixed 1t", "lux", "fixed", 1, ["--fixed", "--threads", "1"], 2),
]
MESA_CONFIGS = [
    ("llvmpipe 1t", "mesa", None, 1, {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "1"}, 4),
    ("llvmpipe 2t", "mesa", None, 2, {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "2"}, 5),
    ("softpipe", "mesa", None, 1, {"GALLIUM_DRIVER": "softpipe"}, 6),
]

TARGET_FLOAT = 2.0   # lux float 2t / llvmpipe 2t, S1..S4
TARGET_FIXED = 1.5   # lux fixed 2t / llvmpipe 2t, S1..S4
TARGET_SPEEDUP = 1.8  # 2 threads / 1 thread, S2..S4


def log(msg):
    print("bench: " + msg, flush=True)


CPU_SECONDS = [0.0]
LAST_CPU = [0.0]
LAST_THREADS = [[]]  # CPU seconds of each thread of the last child (polled from /proc)


def thread_ticks(pid, into):
    """Add the CPU ticks (utime + stime) of every thread of pid to the dict tid -> ticks."""
    base = "/proc/%d/task" % pid
    try:
        tids = os.listdir(base)
    except OSError:
        return
    for tid in tids:
        try:
            with open("%s/%s/stat" % (base, tid)) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            into[tid] = int(fields[11]) + int(fields[12])  # utime, stime (fields 14, 15)
        except (OSError, IndexError, ValueError):
            pass  # CPU time of every child run so far (for the machine-load estimate)


def proc_stat():
    """(busy, total) CPU seconds of the whole machine since boot, from /proc/stat."""
    try:
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    hz = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
    idle = v[3] + (v[4] if len(v) > 4 else 0)
    return (sum(v[:8]) - idle) / hz, sum(v[:8]) / hz


def run_measured(argv, env=None, timeout=300):
    """Run argv; return (exit status, stdout, stderr, peak RSS in KiB, seconds); the child's CPU
    time is added to CPU_SECONDS and kept in LAST_CPU."""
    full_env = dict(os.environ)
    for k in ("GALLIUM_DRIVER", "LP_NUM_THREADS"):
        full_env.pop(k, None)
    if env:
        full_env.update(env)
    t0 = time.monotonic()
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        p = subprocess.Popen(argv, stdout=out, stderr=err, env=full_env, cwd=ROOT)
        deadline = t0 + timeout
        ticks, polled = {}, 0.0
        while True:
            pid, status, ru = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            now = time.monotonic()
            if now - polled >= 0.02:
                thread_ticks(p.pid, ticks)
                polled = now
            if time.monotonic() > deadline:
                p.kill()
                pid, status, ru = os.wait4(p.pid, 0)
                break
            time.sleep(0.005)
        p.returncode = os.waitstatus_to_exitcode(status)
        LAST_CPU[0] = ru.ru_utime + ru.ru_stime
        hz = os.sysconf("SC_CLK_TCK")
        LAST_THREADS[0] = sorted((v / hz for v in ticks.values()), reverse=True)
        CPU_SECONDS[0] += LAST_CPU[0]
        out.seek(0)
        err.seek(0)
        return (p.returncode, out.read().decode("utf-8", "replace"),
                err.read().decode("utf-8", "replace"), ru.ru_maxrss, time.monotonic() - t0)


def parse_bench(text):
    r = {}
    for key in ("frames/s", "triangles/s", "checksum"):
        m = re.search(r"^" + re.escape(key) + r":\s*(\S+)", text, re.M)
        if m:
            r[key] = m.group(1) if key == "checksum" else float(m.group(1))
    return r


def cpu_balance(frames=150):
    """Two copies of lux-render (S3, 1 thread) at once: frames/s of each, slower first. On a VM
    the two vCPUs may run at different speeds (another tenant on one host core); a 2-thread
    speed-up can be no better than twice the slower one's share, whatever the code does."""
    argv = [LUX_RENDER, os.path.join(SCENES_DIR, "s3_fill.scene"), "--bench", str(frames), "--threads", "1"]
    try:
        procs = [subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
                 for _ in range(2)]
        fps = [parse_bench(p.communicate(timeout=120)[0]).get("frames/s") for p in procs]
    except (OSError, subprocess.SubprocessError):
        return None
    if any(f is None for f in fps):
        return None
    return sorted(fps)


def handover_ns():
    """Round trip of a cache line between the first two CPUs (lux-bench-handover), in ns, or None.
    On this VM it is about 400 ns in one placement of the vCPUs and the 2-thread figures of
    every renderer move with the placement, so it is taken before each repetition."""
    try:
        out = subprocess.run([HANDOVER], capture_output=True, text=True, timeout=60).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    m = re.search(r"^handover round trip ns: (\d+)$", out, re.M)
    return int(m.group(1)) if m else None


def command(scene, cfg, frames):
    name, kind, numeric, threads, opts, colour = cfg
    path = os.path.join(SCENES_DIR, scene[1])
    if kind == "lux":
        return [LUX_RENDER, path, "--bench", str(frames)] + opts + scene[5], None
    return [MESA_RENDER, path, "--bench", str(frames)], opts


def git_info():
    def git(*a):
        try:
            return subprocess.run(["git"] + list(a), cwd=ROOT, capture_output=True, text=True,
                                  timeout=20).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            return ""
    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = bool(git("status", "--porcelain", "--untracked-files=no", "--", "lib", "include"))
    return commit + ("+dirty" if dirty else "")


def machine_info():
    cpu = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"cpu": cpu, "cpus": os.cpu_count(), "load": list(os.getloadavg())}


def mesa_info():
    if not os.access(MESA_RENDER, os.X_OK):
        return None, "build/bin/lux-mesa-render is missing"
    info = {}
    for drv in ("llvmpipe", "softpipe"):
        rc, out, err, _, _ = run_measured([MESA_RENDER, "--info"], {"GALLIUM_DRIVER": drv}, 60)
        if rc != 0:
            return None, "lux-mesa-render --info failed for %s: %s" % (drv, err.strip()[:200])
        info[drv] = out.strip()
    return info, None


# ---- make bench ---------------------------------------------------------------------------------

def bench(args):
    for exe in (LUX_RENDER, MICRO, PLOT):
        if not os.access(exe, os.X_OK):
            sys.exit("bench: %s is missing (make bench builds it)" % exe)
    if args.wait_quiet > 0:
        wait_quiet(args.wait_quiet)
    started = time.monotonic()
    meta = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "commit": git_info(), "machine": machine_info(), "note": args.note,
            "reps": args.reps, "seconds": args.seconds}
    mesa, mesa_why = (None, "--no-mesa") if args.no_mesa else mesa_info()
    meta["mesa"] = mesa
    meta["mesa_missing"] = mesa_why
    if mesa is None:
        log("Mesa left out: %s" % mesa_why)

    scenes = [s for s in SCENES if not args.scenes or s[0] in args.scenes.split(",")]
    plan = []  # (scene, cfg)
    for s in scenes:
        cfgs = S5_CONFIGS if s[6] else LUX_CONFIGS + (MESA_CONFIGS if mesa else [])
        for c in cfgs:
            plan.append((s, c))

    failures = []
    res = {}
    for s, c in plan:
        res[(s[0], c[0])] = {"scene": s[0], "config": c[0], "kind": c[1], "numeric": c[2],
                             "threads": c[3], "fps": [], "rss_kib": [], "checksums": [], "cpus_used": [],
                             "triangles_per_frame": None, "frames": None, "error": None}

    # calibration: a short run of each, which also checks that it works at all
    log("calibrating %d configurations" % len(plan))
    for s, c in plan:
        r = res[(s[0], c[0])]
        argv, env = command(s, c, 2)
        rc, out, err, rss, secs = run_measured(argv, env)
        b = parse_bench(out)
        if rc != 0 or "frames/s" not in b:
            r["error"] = "exit %d: %s" % (rc, (err.strip() or out.strip())[:300])
            failures.append("%s %s: %s" % (s[0], c[0], r["error"]))
            log("%s %s FAILED: %s" % (s[0], c[0], r["error"]))
            continue
        r["calibration_fps"] = b["frames/s"]
        if "triangles/s" in b and b["frames/s"] > 0:
            r["triangles_per_frame"] = b["triangles/s"] / b["frames/s"]
    # frames per run: lux from its 1-thread run (both thread counts use the same N)
    for s, c in plan:
        r = res[(s[0], c[0])]
        if r["error"]:
            continue
        base = r
        if c[1] == "lux":
            one = res.get((s[0], "lux %s 1t" % c[2]))
            if one and not one["error"]:
                base = one
        fps = base.get("calibration_fps") or 1.0
        lo = 2 if c[0] == "softpipe" else 3
        r["frames"] = int(max(lo, min(args.max_frames, round(fps * args.seconds))))
    # lux's triangles per frame stand for Mesa's (the same script)
    for s in scenes:
        tpf = [res[(s[0], c[0])]["triangles_per_frame"] for c in LUX_CONFIGS
               if (s[0], c[0]) in res and res[(s[0], c[0])]["triangles_per_frame"]]
        for (sid, _), r in res.items():
            if sid == s[0] and r["kind"] == "mesa" and tpf:
                r["triangles_per_frame"] = tpf[0]

    # timed runs, configurations in turn
    meta["machine"]["balance_before"] = cpu_balance()
    stat0, cpu0, wall0 = proc_stat(), CPU_SECONDS[0], time.monotonic()
    meta["machine"]["handover_ns"] = []
    for rep in range(args.reps):
        log("repetition %d of %d" % (rep + 1, args.reps))
        meta["machine"]["handover_ns"].append(handover_ns())
        for s, c in plan:
            r = res[(s[0], c[0])]
            if r["error"] or (c[0] == "softpipe" and rep >= args.softpipe_reps):
                continue
            argv, env = command(s, c, r["frames"])
            rc, out, err, rss, secs = run_measured(argv, env)
            b = parse_bench(out)
            if rc != 0 or "frames/s" not in b:
                r["error"] = "exit %d: %s" % (rc, (err.strip() or out.strip())[:300])
                failures.append("%s %s: %s" % (s[0], c[0], r["error"]))
                continue
            r["fps"].append(b["frames/s"])
            r["rss_kib"].append(rss)
            r["cpus_used"].append(LAST_CPU[0] / secs if secs > 0 else 0)
            th = [x for x in LAST_THREADS[0] if x > 0]
            if th:
                r.setdefault("split", []).append(sum(th) / th[0])
            if "checksum" in b:
                r["checksums"].append(b["checksum"])

    stat1, cpu1, wall1 = proc_stat(), CPU_SECONDS[0], time.monotonic()
    meta["machine"]["handover_ns"].append(handover_ns())
    meta["machine"]["balance_after"] = cpu_balance()
    if stat0 and stat1 and wall1 > wall0:
        cap = (os.cpu_count() or 1) * (wall1 - wall0)
        others = max(0.0, (stat1[0] - stat0[0]) - (cpu1 - cpu0))
        meta["machine"]["others_share"] = min(1.0, others / cap)
        meta["machine"]["ours_share"] = min(1.0, (cpu1 - cpu0) / cap)
    # derived numbers
    for (sid, name), r in res.items():
        scene = next(s for s in SCENES if s[0] == sid)
        if r["fps"]:
            r["median_fps"] = statistics.median(r["fps"])
            r["min_fps"], r["max_fps"] = min(r["fps"]), max(r["fps"])
            r["peak_rss_mib"] = max(r["rss_kib"]) / 1024.0
            r["median_cpus_used"] = statistics.median(r["cpus_used"])
            if r.get("split"):
                r["median_split"] = statistics.median(r["split"])
            if r["triangles_per_frame"]:
                r["mtri_s"] = r["median_fps"] * r["triangles_per_frame"] / 1e6
            r["mpix_s"] = r["median_fps"] * scene[3] * scene[4] / 1e6
            if sid in FRAGMENTS_PER_FRAME:
                r["mfrag_s"] = r["median_fps"] * FRAGMENTS_PER_FRAME[sid] / 1e6
    checks = []
    for s in scenes:
        for numeric in ("float", "fixed"):
            one, two = res.get((s[0], "lux %s 1t" % numeric)), res.get((s[0], "lux %s 2t" % numeric))
            sums = set()
            for r in (one, two):
                if r and r["checksums"]:
                    sums.update(r["checksums"])
            if not one or not one["checksums"]:
                continue
            ok = len(sums) == 1
            ref = one["checksums"][0]
            checks.append({"scene": s[0], "numeric": numeric, "ok": ok, "checksum": ref,
                           "seen": sorted(sums)})
            if not ok:
                failures.append("%s lux %s: checksums differ between runs or thread counts: %s"
                                % (s[0], numeric, ", ".join(sorted(sums))))
            if one.get("median_fps") and two and two.get("median_fps"):
                two["speedup"] = two["median_fps"] / one["median_fps"]
        l1, l2 = res.get((s[0], "llvmpipe 1t")), res.get((s[0], "llvmpipe 2t"))
        if l1 and l2 and l1.get("median_fps") and l2.get("median_fps"):
            l2["speedup"] = l2["median_fps"] / l1["median_fps"]
        for t in (1, 2):
            ll = res.get((s[0], "llvmpipe %dt" % t))
            for numeric in ("float", "fixed"):
                r = res.get((s[0], "lux %s %dt" % (numeric, t)))
                if r and r.get("median_fps") and ll and ll.get("median_fps"):
                    r["vs_llvmpipe"] = r["median_fps"] / ll["median_fps"]

    # micro-benchmarks
    log("micro-benchmarks")
    micro_argv = [MICRO] + (["--quick"] if args.quick else [])
    rc, out, err, _, _ = run_measured(micro_argv, None, 600)
    micro = {"exit": rc, "text": out.rstrip(), "stderr": err.rstrip(), "results": []}
    for line in out.splitlines():
        m = re.match(r"^(vertex|pixel)\s+(float|fixed)\s+(.*?)\s+([0-9.]+) ns/(vertex|pixel)", line)
        if m:
            micro["results"].append({"kind": m.group(1), "numeric": m.group(2), "case": m.group(3),
                                     "ns": float(m.group(4))})
    if rc != 0:
        failures.append("lux-bench-micro: exit %d: %s" % (rc, err.strip()[:300]))

    meta["machine"]["load_after"] = list(os.getloadavg())
    meta["seconds_total"] = round(time.monotonic() - started, 1)
    targets = evaluate_targets(res, scenes, checks, micro, mesa)

    history_path = os.path.join(HERE, "history.jsonl")
    history = read_history(history_path)
    entry = history_entry(meta, res)
    if not args.no_history:
        history.append(entry)
        with open(history_path, "a") as f:
            f.write(json.dumps(entry, sort_keys=True) + "\n")

    out_json = {"meta": meta, "scenes": [{"id": s[0], "file": s[1], "title": s[2], "size": [s[3], s[4]],
                                          "lux_options": s[5]} for s in scenes],
                "results": list(res.values()), "checksums": checks, "micro": micro,
                "targets": targets, "failures": failures}
    write_atomic(os.path.join(args.out_dir, "results.json"), json.dumps(out_json, indent=1, sort_keys=True) + "\n")
    write_atomic(os.path.join(args.out_dir, "results.md"),
                 results_markdown(meta, scenes, res, checks, micro, targets, failures, history))
    plot(os.path.join(args.out_dir, "results.png"), meta, scenes, res)
    log("done in %.0f s: %s/results.md, results.json, results.png" % (time.monotonic() - started,
                                                                     os.path.relpath(args.out_dir, ROOT)))
    if failures:
        for f in failures:
            print("bench: FAILED: " + f, file=sys.stderr)
        return 1
    return 0


def wait_quiet(limit):
    """Wait up to limit seconds for the 1-minute load average to fall under 0.3 per CPU."""
    goal = 0.3 * (os.cpu_count() or 1)
    t0 = time.monotonic()
    while os.getloadavg()[0] > goal and time.monotonic() - t0 < limit:
        log("waiting for a quiet machine: load average %.2f (want < %.2f)" % (os.getloadavg()[0], goal))
        time.sleep(10)


def evaluate_targets(res, scenes, checks, micro, mesa):
    t = []

    def fps(sid, name):
        r = res.get((sid, name))
        return r.get("median_fps") if r else None

    for numeric, goal in (("float", TARGET_FLOAT), ("fixed", TARGET_FIXED)):
        for sid in ("S1", "S2", "S3", "S4"):
            if not any(s[0] == sid for s in scenes):
                continue
            a, b = fps(sid, "lux %s 2t" % numeric), fps(sid, "llvmpipe 2t")
            t.append({"target": "lux %s 2t >= %.1f x llvmpipe 2t" % (numeric, goal), "scene": sid,
                      "measured": (a / b) if a and b else None, "goal": goal,
                      "met": (a / b >= goal) if a and b else None,
                      "detail": "%s / %s frames/s" % (fmt(a), fmt(b)) if a and b else
                      ("Mesa not available" if not mesa else "not measured")})
    for numeric in ("float", "fixed"):
        for sid in ("S2", "S3", "S4"):
            if not any(s[0] == sid for s in scenes):
                continue
            a, b = fps(sid, "lux %s 2t" % numeric), fps(sid, "lux %s 1t" % numeric)
            two = res.get((sid, "lux %s 2t" % numeric)) or {}
            split = ("; the work split allows %.2f x" % two["median_split"]) if two.get("median_split") else ""
            t.append({"target": "lux %s: 2 threads >= %.1f x 1 thread" % (numeric, TARGET_SPEEDUP),
                      "scene": sid, "measured": (a / b) if a and b else None, "goal": TARGET_SPEEDUP,
                      "met": (a / b >= TARGET_SPEEDUP) if a and b else None,
                      "detail": "%s / %s frames/s%s" % (fmt(a), fmt(b), split) if a and b else "not measured"})
    ok = all(c["ok"] for c in checks) and bool(checks)
    t.append({"target": "2-thread checksum = 1-thread checksum (every scene, float and fixed)",
              "scene": "all", "measured": None, "goal": None, "met": ok,
              "detail": "%d of %d pairs equal" % (sum(c["ok"] for c in checks), len(checks))})
    have = {(m["kind"], m["numeric"]) for m in micro["results"]}
    ok = micro["exit"] == 0 and {("vertex", "float"), ("vertex", "fixed"), ("pixel", "float"),
                                 ("pixel", "fixed")} <= have
    t.append({"target": "ns per lit vertex (1 and 8 lights) and per shaded pixel reported",
              "scene": "micro", "measured": None, "goal": None, "met": ok,
              "detail": "lux-bench-micro, below" if ok else "lux-bench-micro failed"})
    return t


def fmt(v, digits=None):
    if v is None:
        return "-"
    if digits is not None:
        return "%.*f" % (digits, v)
    if v >= 100:
        return "%.0f" % v
    return "%.1f" % v if v >= 10 else "%.2f" % v if v >= 1 else "%.3g" % v


def history_entry(meta, res):
    fps = {}
    for (sid, name), r in res.items():
        if r.get("median_fps"):
            fps["%s %s" % (sid, name)] = round(r["median_fps"], 2)
    return {"date": meta["date"], "commit": meta["commit"], "note": meta["note"] or "", "fps": fps,
            "load": round(max(meta["machine"]["load"][0], meta["machine"].get("load_after", [0])[0]), 2),
            "others_share": round(meta["machine"].get("others_share", -1), 3),
            "balance": [round(b[0] / b[1], 3) for b in (meta["machine"].get("balance_before"),
                                                         meta["machine"].get("balance_after")) if b],
            "handover_ns": meta["machine"].get("handover_ns", [])}


def read_history(path):
    h = []
    try:
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    try:
                        h.append(json.loads(line))
                    except ValueError:
                        pass
    except OSError:
        pass
    return h


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def results_markdown(meta, scenes, res, checks, micro, targets, failures, history):
    m = meta["machine"]
    L = []
    L.append("# lux benchmark results")
    L.append("")
    L.append("Written by `make bench` (bench/run.py); do not edit by hand. Scenes: `bench/scenes/` "
             "(issue 7); lux through `build/bin/lux-render --bench N`, Mesa through "
             "`build/bin/lux-mesa-render --bench N` in the same run, configurations taking turns in "
             "each of %d repetitions (softpipe: fewer); median frames/s, each run about %.1f s after "
             "a warm-up frame." % (meta["reps"], meta["seconds"]))
    L.append("")
    L.append("- date: %s; lux commit %s%s" % (meta["date"], meta["commit"],
                                              ("; note: " + meta["note"]) if meta["note"] else ""))
    L.append("- machine: %s, %s CPUs; load average %.2f before, %.2f after" % (
        m["cpu"], m["cpus"], m["load"][0], m.get("load_after", [0])[0]))
    others = m.get("others_share")
    if others is not None:
        L.append("- during the timed runs, other processes used %.0f%% of the machine's CPU time and "
                 "the benchmarks %.0f%% (/proc/stat)" % (100 * others, 100 * m.get("ours_share", 0)))
    bal = [b for b in (m.get("balance_before"), m.get("balance_after")) if b]
    if bal:
        L.append("- the two CPUs, each running one copy of S3 on 1 thread at the same time, before and after "
                 "the timed runs: %s frames/s (slower / faster: %s); below about 0.9 one CPU is slowed from "
                 "outside and every 2-thread number with it" % (
                     "; ".join("%.0f and %.0f" % (b[0], b[1]) for b in bal),
                     ", ".join("%.2f" % (b[0] / b[1]) for b in bal)))
    ho = [h for h in m.get("handover_ns", []) if h]
    if ho:
        L.append("- the first two CPUs handing a cache line back and forth (lux-bench-handover), round trip "
                 "before each repetition and after the last: %s ns; on this VM the placement of the vCPUs "
                 "behind it changes, and every 2-thread figure (lux's and llvmpipe's, whose "
                 "LP_NUM_THREADS=1 runs two threads too) with it" % ", ".join("%d" % h for h in ho))
    busy = max(m["load"][0], m.get("load_after", [0])[0])
    if (others if others is not None else busy / (m["cpus"] or 1)) > 0.15:
        L.append("- **warning**: other processes competed for the CPUs during this run (load average "
                 "up to %.2f on %s CPUs), so frames/s, above all the 2-thread numbers and speed-ups, "
                 "are unreliable; rerun on a quiet machine (`make bench BENCH_ARGS=--wait-quiet=300`)."
                 % (busy, m["cpus"]))
    if meta["mesa"]:
        L.append("- Mesa: %s; %s" % (meta["mesa"]["llvmpipe"], meta["mesa"]["softpipe"]))
    else:
        L.append("- Mesa: not measured (%s)" % meta["mesa_missing"])
    L.append("- Mtri/s: triangles submitted per second (before culling); Mpix/s: frame pixels "
             "(width x height) per second%s; speed-up: 2 threads / 1 thread; vs llvmpipe: lux / "
             "llvmpipe with the same thread count; CPUs used: the process's CPU time / its wall time, "
             "start-up included (about 1 for one thread; up to 2 when two threads overlap); split (2 "
             "threads): the process's CPU time / that of its busiest thread (from /proc, start-up "
             "included), the speed-up the division of the work allows on an idle machine, whatever the "
             "load." % ("; Mfrag/s (S3): shaded fragments per second"
                                                       if any(s[0] == "S3" for s in scenes) else ""))
    L.append("")
    if failures:
        L.append("**FAILED**:")
        L.append("")
        for f in failures:
            L.append("- " + f.replace("|", "\\|"))
        L.append("")
    for s in scenes:
        L.append("## %s" % s[2])
        L.append("")
        opts = " ".join(s[5])
        L.append("`bench/scenes/%s`%s, %dx%d." % (s[1], (" with `" + opts + "`") if opts else "", s[3], s[4]))
        L.append("")
        frag = s[0] in FRAGMENTS_PER_FRAME
        head = "| configuration | frames/s | min-max | runs x frames | Mtri/s | Mpix/s |"
        head += " Mfrag/s |" if frag else ""
        head += " speed-up | vs llvmpipe | CPUs used | split | checksum | peak RSS MiB |"
        L.append(head)
        L.append("|" + "---|" * (head.count("|") - 1))
        for (sid, name), r in res.items():
            if sid != s[0]:
                continue
            if not r.get("median_fps"):
                L.append("| %s | failed: %s |" % (name, (r["error"] or "no result").replace("|", "\\|")))
                continue
            row = "| %s | **%s** | %s-%s | %d x %d | %s | %s |" % (
                name, fmt(r["median_fps"]), fmt(r["min_fps"]), fmt(r["max_fps"]), len(r["fps"]),
                r["frames"], fmt(r.get("mtri_s")), fmt(r.get("mpix_s")))
            if frag:
                row += " %s |" % fmt(r.get("mfrag_s"))
            row += " %s | %s | %.2f | %s | %s | %.1f |" % (
                fmt(r.get("speedup"), 2) if r.get("speedup") else "",
                fmt(r.get("vs_llvmpipe"), 2) if r.get("vs_llvmpipe") else "", r["median_cpus_used"],
                ("%.2f" % r["median_split"]) if r.get("median_split") and r["threads"] > 1 else "",
                ("`%s`" % r["checksums"][0]) if r["checksums"] else "", r["peak_rss_mib"])
            L.append(row)
        L.append("")
    L.append("## Targets of issue 7")
    L.append("")
    L.append("| target | scene | measured | result |")
    L.append("|---|---|---|---|")
    for t in targets:
        meas = ("%.2f x (%s)" % (t["measured"], t["detail"])) if t["measured"] is not None else t["detail"]
        met = "met" if t["met"] else ("not measured" if t["met"] is None else "**not met**")
        L.append("| %s | %s | %s | %s |" % (t["target"], t["scene"], meas, met))
    L.append("")
    L.append("Checksums (64-bit FNV-1a of the last frame, `lux-render --bench`): " +
             "; ".join("%s %s %s%s" % (c["scene"], c["numeric"], c["checksum"],
                                       "" if c["ok"] else " MISMATCH " + ",".join(c["seen"]))
                       for c in checks) + ".")
    L.append("")
    L.append("## Micro-benchmarks (build/bin/lux-bench-micro)")
    L.append("")
    L.append("ns per lit vertex: lux_draw_arrays of triangles whose vertices all lie behind the eye "
             "(transformed and lit, then rejected by their outcodes, so no raster work counts); ns "
             "per shaded pixel: 32 screen-covering quads back to front minus a clear-only frame.")
    L.append("")
    L.append("```")
    L.append(micro["text"])
    if micro["stderr"]:
        L.append(micro["stderr"])
    L.append("```")
    L.append("")
    L.append("## Before / after (bench/history.jsonl, the last runs)")
    L.append("")
    L.append("Each `make bench` appends one line to bench/history.jsonl (`make bench BENCH_NOTE=\"what "
             "changed\"` labels it); a run before and a run after an optimisation give its before/after "
             "line here. Median frames/s.")
    L.append("")
    cols = ["S1 lux float 2t", "S2 lux float 2t", "S3 lux float 2t", "S4 lux float 2t",
            "S1 lux fixed 2t", "S2 lux fixed 2t", "S3 lux fixed 2t", "S4 lux fixed 2t",
            "S5 lux fixed 1t", "S1 llvmpipe 2t", "S2 llvmpipe 2t", "S3 llvmpipe 2t", "S4 llvmpipe 2t"]
    L.append("| date | commit | note | load | " + " | ".join(cols) + " |")
    L.append("|" + "---|" * (len(cols) + 4))
    for h in history[-12:]:
        L.append("| %s | %s | %s | %s | " % (h.get("date", ""), h.get("commit", ""),
                                             h.get("note", "").replace("|", "/"), h.get("load", "")) +
                 " | ".join(fmt(h.get("fps", {}).get(c)) for c in cols) + " |")
    L.append("")
    for name in ("optimisations.md", "wallclock.md"):
        extra = os.path.join(HERE, name)
        if os.path.exists(extra):
            with open(extra) as f:
                L.append(f.read().rstrip())
            L.append("")
    return "\n".join(L) + "\n"


def plot(path, meta, scenes, res):
    data = os.path.join(BUILD, "bench", "plot.txt")
    os.makedirs(os.path.dirname(data), exist_ok=True)
    lines = ["title\tlux benchmark: frames/s (median), higher is better",
             "note\t%s, lux %s, %s CPUs: %s" % (meta["date"], meta["commit"], meta["machine"]["cpus"],
                                               meta["machine"]["cpu"])]
    names = {}
    for s in scenes:
        lines.append("panel\t%s\tframes/s" % PLOT_NAMES.get(s[0], s[0]))
        for (sid, name), r in res.items():
            if sid != s[0]:
                continue
            cfg = next(c for c in LUX_CONFIGS + S5_CONFIGS + MESA_CONFIGS if c[0] == name)
            names[cfg[5]] = name
            lines.append("bar\t%s\t%.3f\t%d" % (name, r.get("median_fps") or -1, cfg[5]))
    for colour, name in sorted(names.items()):
        lines.append("legend\t%d\t%s" % (colour, name))
    with open(data, "w") as f:
        f.write("\n".join(lines) + "\n")
    rc, out, err, _, _ = run_measured([PLOT, path, data])
    if rc != 0:
        print("bench: plot failed: " + err.strip(), file=sys.stderr)


# ---- make bench-callgrind -----------------------------------------------------------------------

def callgrind(args):
    if not os.access(LUX_RENDER, os.X_OK):
        sys.exit("bench: %s is missing" % LUX_RENDER)
    try:
        subprocess.run(["valgrind", "--version"], capture_output=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        sys.exit("bench: valgrind is not installed (apt-get install valgrind)")
    tmp = os.path.join(BUILD, "bench", "callgrind")
    os.makedirs(tmp, exist_ok=True)
    started = time.monotonic()
    rows = []
    tops = []

    def run_cg(sid, file, numeric, frames, extra, tag):
        out = os.path.join(tmp, "%s-%s-%d%s.out" % (sid, numeric, frames, tag))
        argv = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + extra + [
            LUX_RENDER, os.path.join(SCENES_DIR, file), "--bench", str(frames), "--threads", "1"] + (
            ["--fixed"] if numeric == "fixed" else [])
        log("callgrind %s %s, %d frame(s)%s" % (sid, numeric, frames, " " + " ".join(extra) if extra else ""))
        rc, so, se, _, _ = run_measured(argv, None, 1800)
        if rc != 0:
            sys.exit("bench: callgrind failed: %s" % se.strip()[-500:])
        return out, callgrind_total(out), parse_bench(so).get("checksum", "")

    for sid, file in (("S1", "s1_bunny.scene"), ("S2", "s2_torus.scene")):
        for numeric in ("float", "fixed"):
            _, c1, _ = run_cg(sid, file, numeric, 1, [], "")
            _, c3, checksum = run_cg(sid, file, numeric, 3, [], "")
            rows.append((sid, numeric, (c3 - c1) / 2.0, c1, checksum))
            # where it goes: only inside lux-render's render_frame (4 frames: warm-up + 3)
            out, ct, _ = run_cg(sid, file, numeric, 3, ["--toggle-collect=render_frame"], "-frames")
            frames_only = ct > 0
            if not frames_only:
                out = os.path.join(tmp, "%s-%s-3.out" % (sid, numeric))
                ct = c3
            tops.append((sid, numeric, frames_only, ct, callgrind_top(out, ct), callgrind_groups(out, ct)))
    L = ["# lux instruction counts per frame (callgrind)", "",
         "Written by `make bench-callgrind` (bench/run.py --callgrind); do not edit by hand. "
         "`valgrind --tool=callgrind build/bin/lux-render SCENE --bench F --threads 1 [--fixed]` for "
         "F = 1 and 3; instructions per frame = (Ir(3) - Ir(1)) / 2, so start-up (parsing, the mesh, "
         "the warm-up frame) does not count. Deterministic: compare commits with it.", "",
         "- date: %s; lux commit %s" % (datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
                                        git_info()), "",
         "| scene | pipeline | instructions per frame | per triangle submitted | Ir, whole 1-frame run | checksum (3 frames) |",
         "|---|---|---|---|---|---|"]
    tris = {"S1": 3674, "S2": 65536}
    for sid, numeric, pf, c1, cs in rows:
        L.append("| %s | %s | %s | %.0f | %s | `%s` |" % (sid, numeric, "{:,.0f}".format(pf), pf / tris[sid],
                                                           "{:,}".format(c1), cs))
    L.append("")
    L.append("## Where the instructions go (self cost, top functions)")
    L.append("")
    L.append("From a third run, `--bench 3 --toggle-collect=render_frame`: only the 4 rendered frames "
             "(warm-up and 3) are counted; per frame = Ir / 4.")
    for sid, numeric, frames_only, ct, top, groups in tops:
        L.append("")
        L.append("### %s %s (%s Ir per frame%s)" % (sid, numeric, "{:,.0f}".format(ct / 4.0),
                                                   "" if frames_only else ", whole run: render_frame not found"))
        L.append("")
        L.append("By part (self cost by the folder of the source the code is written in, inlined code "
                 "included; lib/math: fixed-point and scalar helpers; lib/pipeline: transform, lighting, "
                 "clipping; lib/raster: setup and spans; lib/frame: recording, binning, tiles): " +
                 "; ".join("%s %.1f%%" % (g, share) for ir, share, g in groups if share >= 0.5) + ".")
        L.append("")
        L.append("| Ir per frame | share | function |")
        L.append("|---|---|---|")
        for ir, share, fn in top:
            L.append("| %s | %.1f%% | `%s` |" % ("{:,.0f}".format(ir / 4.0), share, fn))
    write_atomic(os.path.join(args.out_dir, "callgrind.md"), "\n".join(L) + "\n")
    log("done in %.0f s: bench/callgrind.md" % (time.monotonic() - started))
    return 0


def callgrind_total(path):
    with open(path) as f:
        for line in f:
            if line.startswith("summary:") or line.startswith("totals:"):
                return int(line.split()[1])
    raise SystemExit("bench: no total in " + path)


def callgrind_functions(path):
    """[(Ir, 'file:function')] of every function, self cost, from callgrind_annotate."""
    try:
        out = subprocess.run(["callgrind_annotate", "--threshold=100", "--auto=no", path], capture_output=True,
                             text=True, timeout=120).stdout
    except (OSError, subprocess.SubprocessError):
        return []
    fns = []
    seen_header = False
    for line in out.splitlines():
        if "file:function" in line:
            seen_header = True
            continue
        if seen_header and fns and line.startswith("--"):
            break
        m = re.match(r"^\s*([0-9,]+)\s+(?:\([^)]*\)\s+)?(\S.*)$", line)
        if not seen_header or not m or ":" not in m.group(2):
            continue
        fns.append((int(m.group(1).replace(",", "")), re.sub(r"\s+\[.*\]$", "", m.group(2).strip())))
    return fns


def callgrind_top(path, total, n=15):
    top = []
    for ir, fn in callgrind_functions(path)[:n]:
        top.append((ir, 100.0 * ir / total if total else 0, fn if len(fn) <= 90 else fn[:87] + "..."))
    return top


def callgrind_groups(path, total):
    """Self cost summed by part: lux's lib/ subdirectories, the tool (extra/, tools/), libm, libc."""
    groups = {}
    for ir, fn in callgrind_functions(path):
        f = fn.split(":", 1)[0]
        if f.startswith("lib/"):
            parts = f.split("/")
            g = "lib/" + parts[1] if len(parts) > 2 else f
        elif f.startswith("extra/") or f.startswith("tools/"):
            g = "the tool (extra/, tools/: scene replay, shapes)"
        elif "ieee754" in f or "libm" in f:
            g = "libm (powf, sincos, ...)"
        else:
            g = "libc and other"
        groups[g] = groups.get(g, 0) + ir
    return sorted(((ir, 100.0 * ir / total if total else 0, g) for g, ir in groups.items()), reverse=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--callgrind", action="store_true", help="instruction counts (make bench-callgrind)")
    ap.add_argument("--reps", type=int, default=5, help="timed repetitions of each configuration (5)")
    ap.add_argument("--softpipe-reps", type=int, default=3, help="repetitions for softpipe (3)")
    ap.add_argument("--seconds", type=float, default=0.5, help="length of one timed run (0.5 s)")
    ap.add_argument("--max-frames", type=int, default=5000, help="most frames in one run")
    ap.add_argument("--scenes", default="", help="comma-separated subset, e.g. S1,S3")
    ap.add_argument("--no-mesa", action="store_true", help="leave out Mesa")
    ap.add_argument("--quick", action="store_true", help="2 repetitions of 0.2 s, quick micro (a smoke run)")
    ap.add_argument("--wait-quiet", type=float, default=0, metavar="SECONDS",
                    help="first wait up to SECONDS for the load average to drop (0: do not wait)")
    ap.add_argument("--no-history", action="store_true", help="do not append to bench/history.jsonl")
    ap.add_argument("--note", default="", help="label of this run in the history")
    ap.add_argument("--out-dir", default=HERE, help="where results.* go (bench/)")
    args = ap.parse_args()
    if args.quick:
        args.reps, args.softpipe_reps, args.seconds = 2, 1, 0.2
    if args.reps < 1 or args.seconds <= 0:
        ap.error("--reps >= 1 and --seconds > 0")
    args.softpipe_reps = max(1, min(args.softpipe_reps, args.reps))
    os.makedirs(args.out_dir, exist_ok=True)
    return callgrind(args) if args.callgrind else bench(args)


if __name__ == "__main__":
    sys.exit(main())
