#!/usr/bin/python3
"""Turns a Google Benchmark JSON (run with repetitions and aggregates) into the Markdown tables of
docs/PERFORMANCE.md: median and coefficient of variation per case, and each case's ratio to its
baseline measured in the same run. Usage: bench/perf_table.py bench.json"""

import json
import sys


def load(path):
    with open(path) as f:
        data = json.load(f)
    med, cv = {}, {}
    for b in data["benchmarks"]:
        name = b["run_name"]
        if b.get("aggregate_name") == "median":
            med[name] = b
        elif b.get("aggregate_name") == "cv":
            cv[name] = b
    return data["context"], med, cv


def ms(b):
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
    return b["real_time"] * scale


def spread(cv, name):
    return "%.1f%%" % (100.0 * cv[name]["real_time"]) if name in cv else "-"


def main():
    context, med, cv = load(sys.argv[1])
    print("Machine: %d x %s MHz (%s), %s" % (context["num_cpus"], context["mhz_per_cpu"],
                                           context.get("host_name", "?"), context["date"]))
    print()
    print("### (a) Scheme switch (live: into the weights already held)")
    print()
    print("| vertices x joints | nearest ms | two-bone ms | seed nearest ms | seed two-bone ms | speed-up nearest | speed-up two-bone |")
    print("|---|---|---|---|---|---|---|")
    for v in (10000, 50000, 200000, 1000000):
        for j in (16, 65, 256):
            key = "%d/%d/real_time" % (v, j)
            n, t = med.get("BM_Nearest/" + key), med.get("BM_TwoBone/" + key)
            sn, st = med.get("BM_SeedNearest/" + key), med.get("BM_SeedTwoBone/" + key)
            if not (n and t and sn and st):
                continue
            print("| %d x %d | %.3f (%s) | %.3f (%s) | %.2f | %.2f | %.1fx | %.1fx |" % (
                v, j, ms(n), spread(cv, "BM_Nearest/" + key), ms(t), spread(cv, "BM_TwoBone/" + key), ms(sn), ms(st),
                ms(sn) / ms(n), ms(st) / ms(t)))
    print()
    print("### (b) Pose evaluation per frame (sampling + local-to-model + skinning matrices)")
    print()
    print("| joints | forward ns/joint | scrub ns/joint | scrub / forward | tutorial forward ns/joint | tutorial scrub ns/joint | speed-up forward | speed-up scrub | finite check ns/joint (share of forward) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for j in (20, 65, 256, 1024):
        f, s = med.get("BM_PoseForward/%d" % j), med.get("BM_PoseScrub/%d" % j)
        tf, ts = med.get("BM_TutorialForward/%d" % j), med.get("BM_TutorialScrub/%d" % j)
        if not (f and s and tf and ts):
            continue
        pj = lambda b: b["per_joint"] * 1e9
        fc = med.get("BM_PoseFiniteCheck/%d" % j)
        check = "%.2f (%.0f%%)" % (pj(fc), 100.0 * pj(fc) / pj(f)) if fc else "-"
        print("| %d | %.1f (%s) | %.1f (%s) | %.2f | %.1f | %.1f | %.1fx | %.1fx | %s |" % (
            j, pj(f), spread(cv, "BM_PoseForward/%d" % j), pj(s), spread(cv, "BM_PoseScrub/%d" % j), pj(s) / pj(f),
            pj(tf), pj(ts), pj(tf) / pj(f), pj(ts) / pj(s), check))
    print()
    print("### (c) CPU skinning of positions and normals, 50k vertices, one core")
    print()
    print("| path | influences | M vertices/s |")
    print("|---|---|---|")
    for name, label in (("BM_SkinPositionsNormals", "general (any influence count)"),
                        ("BM_SkinPackedPositionsNormals/%d/1", "packed top-4, SSE kernel"),
                        ("BM_SkinPackedPositionsNormals/%d/2", "packed top-4, AVX2 + FMA kernel")):
        for k in (1, 4):
            key = name % k if "%" in name else "%s/%d" % (name, k)
            b = med.get(key)
            if b:
                print("| %s | %d | %.1f (%s) |" % (label, k, b["items_per_second"] / 1e6, spread(cv, key)))
    print()
    print("### (d) Loading: rigscope's whole load against Assimp's ReadFile alone, same settings")
    print()
    print("| model | Assimp ms | rigscope ms | ratio | isolated ms | isolated ratio |")
    print("|---|---|---|---|---|---|")
    for name in sorted(k for k in med if k.startswith("BM_LoadAssimp/")):
        model = name.split("/", 1)[1]
        a, r = med[name], med.get("BM_LoadRigscope/" + model)
        iso_name = "BM_LoadIsolated/%s/real_time" % model
        i = med.get(iso_name)
        if r:
            iso = "%.3f (%s) | %.2f" % (ms(i), spread(cv, iso_name), ms(i) / ms(a)) if i else "- | -"
            print("| %s | %.3f (%s) | %.3f (%s) | %.2f | %s |" % (model, ms(a), spread(cv, name), ms(r),
                                                               spread(cv, "BM_LoadRigscope/" + model), ms(r) / ms(a),
                                                               iso))

main()
