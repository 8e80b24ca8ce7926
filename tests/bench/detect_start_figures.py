#!/usr/bin/env python3
"""The detect start's figures on synthetic sequences (tests/bench/RESULTS.md, "Every start path on the sequences made again"): for each
sequence folder made by `candide synth`, track its frames from --detect and compare with
truth.csv. Errors are the mean distance of the 113 vertices over the eye-centre distance
(the centres of the two eye rings, the vertices iBUG 36-41 and 42-47 stand on).

    python3 tests/bench/detect_start_figures.py build/candide SEQ_DIR... [-- TRACK_ARGS...]
    python3 tests/bench/detect_start_figures.py --starts build/candide SEQ_DIR... [-- TRACK_ARGS...]

--starts: the detect start alone (no tracking) on frames 0, 50, 100, 150 and 200, whose true
poses differ (yaw up to 30 degrees): its vertex error and rotation errors at each.
"""
import csv, math, os, subprocess, sys, tempfile

RIGHT_EYE = [53, 98, 106, 56, 108, 100]
LEFT_EYE = [23, 105, 97, 20, 99, 107]


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def vertices(r):
    return [(float(r["x%d" % i]), float(r["y%d" % i])) for i in range(113)] if r["x0"] else None


def centre(v, idx):
    return (sum(v[i][0] for i in idx) / len(idx), sum(v[i][1] for i in idx) / len(idx))


def error(fit, truth):
    a, b = centre(truth, RIGHT_EYE), centre(truth, LEFT_EYE)
    unit = math.dist(a, b)
    return sum(math.dist(p, q) for p, q in zip(fit, truth)) / len(truth) / unit


def starts(candide, seqs, extra):
    print("| sequence | frame | true rx, ry, rz ° | start error | Δrx ° | Δry ° | Δrz ° |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for seq in seqs:
        truth = rows(os.path.join(seq, "truth.csv"))
        for k in (0, 50, 100, 150, 200):
            out = os.path.join(tempfile.mkdtemp(), "fits.csv")
            subprocess.run([candide, "track", os.path.join(seq, "frames"), "--detect", "--frames", "%d:%d" % (k, k + 1),
                            "-o", out] + extra, check=True, stdout=subprocess.DEVNULL)
            f, t = rows(out)[0], truth[k]
            d = [abs(float(f[c]) - float(t[c])) for c in ("rx", "ry", "rz")]
            print("| %s | %d | %.0f, %.0f, %.0f | %.3f | %.2f | %.2f | %.2f |" % (
                os.path.basename(seq.rstrip("/")), k, float(t["rx"]), float(t["ry"]), float(t["rz"]),
                error(vertices(f), vertices(t)), d[0], d[1], d[2]))


def main():
    args = sys.argv[1:]
    if args and args[0] == "--starts":
        extra = args[args.index("--") + 1:] if "--" in args else []
        args = args[1:args.index("--")] if "--" in args else args[1:]
        return starts(args[0], args[1:], extra)
    extra = []
    if "--" in args:
        extra = args[args.index("--") + 1:]
        args = args[:args.index("--")]
    candide, seqs = args[0], args[1:]
    print("| sequence | frame 0 error | Δrx ° | Δry ° | Δrz ° | mean error, 250 frames | max | frames > 0.1 | lost |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for seq in seqs:
        out = os.path.join(tempfile.mkdtemp(), "fits.csv")
        subprocess.run([candide, "track", os.path.join(seq, "frames"), "--detect", "-o", out] + extra,
                       check=True, stdout=subprocess.DEVNULL)
        fits, truth = rows(out), rows(os.path.join(seq, "truth.csv"))
        errs, lost = [], 0
        for f, t in zip(fits, truth):
            v = vertices(f)
            if v is None or f["status"] == "lost":
                lost += 1
                continue
            errs.append(error(v, vertices(t)))
        d = [abs(float(fits[0][k]) - float(truth[0][k])) for k in ("rx", "ry", "rz")]
        print("| %s | %.3f | %.2f | %.2f | %.2f | %.3f | %.3f | %d | %d |" % (
            os.path.basename(seq.rstrip("/")), errs[0], d[0], d[1], d[2], sum(errs) / len(errs), max(errs),
            sum(e > 0.1 for e in errs), lost))


if __name__ == "__main__":
    main()
