#!/usr/bin/env python3
"""The start's sigma from several frames chosen by view, measured (issue 23, remedy 3).

For each independent-truth sequence of independent_truth_starts.py's short plan (made with the
same commands, kept in --work) and for the first frames of the three sample videos: dlib's 68
points on frames 0..99 (`candide_start_terms detect`), then `candide_start_terms views` on
them: frame 0 as the one-frame start reads it, and as the joint fit over K frames (sigma shared,
a pose and AUs per frame, track/video_shape_start's fit) reads it, the frames chosen within
LOOKAHEAD frames evenly (what --shape-frames K does) or by view (each next frame the one whose
one-frame pitch and yaw lie farthest from those chosen), each frame under the start's prior, its
AU prior alone, or none. Then the 2D figure: starts every 10th frame of franck.mp4 0:400, the
68 mapped points' mean distance to dlib's (`candide_start_terms views2d`). With --ideal NOISE the
sequences' points are not dlib's but the mapping's blend of the true vertices with NOISE px of
Gaussian noise: a control, points exactly where the mapping puts them (the videos stay dlib's).

    python3 tests/bench/view_choice_starts.py BUILD_DIR [--work DIR] [--k K] [--lookahead L] [--ideal NOISE]
"""
import argparse, collections, os, re, statistics, subprocess, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from independent_truth_starts import MEDIA, SHORT, sequence  # noqa: E402

VIDEOS = ["cap12_edit", "cap13_edit2", "franck"]


def points(terms, out, source):
    if not os.path.exists(out):
        subprocess.run([terms, "detect", out, source], check=True, stderr=subprocess.DEVNULL)
    return out


def views(terms, pts, truth, env):
    """{variant: (pitch, yaw, jaw, [drx, dry, drz, vertex error] or None)} for frame 0."""
    out = subprocess.run([terms, "views", pts] + ([truth] if truth else []), capture_output=True, text=True, env=env,
                         check=True).stdout
    rows, group = collections.OrderedDict(), ""
    for line in out.splitlines():
        m = re.match(r"\s+(even|spread) frames", line)
        if m:
            group = {"even": "even", "spread": "by view"}[m.group(1)]
            continue
        m = re.match(r"\s+(.+?)\s+pitch\s+(\S+) yaw\s+(\S+) jaw\s+(\S+)(?:\s+Δrx\s+(\S+) Δry\s+(\S+) Δrz\s+(\S+)\s+vert (\S+))?", line)
        if m:
            name = m.group(1) if "start)" in m.group(1) else group + ", " + m.group(1)
            rows[name] = tuple(float(m.group(i)) for i in (2, 3, 4)) + (
                [float(m.group(i)) for i in (5, 6, 7, 8)] if m.group(5) else None,)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build")
    ap.add_argument("--work", default="/tmp/independent_truth")
    ap.add_argument("--k", type=int, default=5)
    ap.add_argument("--lookahead", type=int, default=50)
    ap.add_argument("--ideal", type=float)
    a = ap.parse_args()
    candide, terms = os.path.abspath(os.path.join(a.build, "candide")), os.path.abspath(os.path.join(a.build, "tests", "candide_start_terms"))
    os.makedirs(a.work, exist_ok=True)
    env = dict(os.environ, K=str(a.k), LOOKAHEAD=str(a.lookahead))
    if a.ideal is not None:
        env["IDEAL"] = str(a.ideal)
    truth, video = collections.defaultdict(list), collections.defaultdict(list)
    for face in SHORT["faces"]:
        for pose in SHORT["poses"]:
            seq, why = sequence(candide, a.work, face, pose, 1, SHORT["frames"])
            if seq is None:
                sys.exit(why)
            pts = points(terms, seq + ".pts", os.path.join(seq, "frames") + "@0:100")
            for name, r in views(terms, pts, os.path.join(seq, "truth.csv"), env).items():
                truth[name].append(r[3])
    for v in VIDEOS:
        pts = points(terms, os.path.join(a.work, v + "_0_100.pts"), os.path.join(MEDIA, v + ".mp4") + "@0:100")
        for name, r in views(terms, pts, None, env).items():
            video[name].append(r)
    print("K %d frames within %d frames of frame 0. Independent truth (%d sequences): frame 0's worst rotation error, "
          "median / max; its pitch error, median; its mean vertex error (d), median / max / above 0.04. Videos %s: "
          "frame 0 pitch, jaw drop." % (a.k, a.lookahead, len(truth[next(iter(truth))]), " / ".join(VIDEOS)))
    print("| frame 0 from | worst Δrot ° | Δrx ° | vertices (d) | videos: pitch ° | jaw drop |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, rs in truth.items():
        rot = [max(abs(x) for x in r[:3]) for r in rs]
        vert = [r[3] for r in rs]
        print("| %s | %.1f / %.1f | %.1f | %.3f / %.3f / %d | %s | %s |" % (
            name, statistics.median(rot), max(rot), statistics.median(r[0] for r in rs), statistics.median(vert), max(vert),
            sum(v > 0.04 for v in vert), " / ".join("%.1f" % r[0] for r in video[name]),
            " / ".join("%.2f" % r[2] for r in video[name])))
    pts = points(terms, os.path.join(a.work, "franck_0_450.pts"), os.path.join(MEDIA, "franck.mp4") + "@0:450")
    sys.stdout.write(subprocess.run([terms, "views2d", pts, "10", "40"], capture_output=True, text=True, env=env,
                                    check=True).stdout)


if __name__ == "__main__":
    main()
