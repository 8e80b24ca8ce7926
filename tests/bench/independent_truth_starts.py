#!/usr/bin/env python3
"""The start paths measured on sequences whose truth no start made (issue 23).

For each portrait: `candide fit --detect` on the photo (its fit only textures the mesh), then
`candide synth --truth-pose P --truth-shape SEED` (the truth upright or at a set pitch and yaw,
mouth closed, sigma drawn from the start's prior, the smooth motion about the upright pose),
then `candide eval --methods exhaustive --start S` for each start, and one table row per
(sequence, start) from the report's summary.json:

  - as made: frame 0's start as its path made it (what `track --detect` gives a user without
    a trained model): its rotation errors, its worst AU error, its mean vertex error in
    eye-centre distances d;
  - tracked from: frame 0 after eval's refinement (detect, haar: the exhaustive search against
    the texture model trained at the true fits of frames 0-19);
  - the track: the mean vertex error over frames 1..n-1, its worst frame, lost frames.

    python3 tests/bench/independent_truth_starts.py build/candide [--full] [--frames N] [--work DIR] [--starts detect,truth]
        [--poses="upright;-20,0"]

The default is short (4 portraits, 3 poses, one sigma seed, 100 frames: a few minutes on 2
cores); --full takes every portrait, 6 poses, 3 seeds on the upright pose and 250 frames.
Sequences are kept in --work (default /tmp/independent_truth) and reused when present.
"""
import argparse, json, os, subprocess, sys

MEDIA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets", "media")
SHORT = dict(faces=["franck_02045", "audrey", "cage", "SeanConnery"], poses=["upright", "15,0", "0,20"],
             seeds={"upright": [1]}, frames=100)
FULL = dict(faces=sorted(f[:-4] for f in os.listdir(MEDIA) if f.endswith(".jpg")) if os.path.isdir(MEDIA) else [],
            poses=["upright", "-20,0", "20,0", "0,-25", "0,25", "15,15"],
            seeds={"upright": [1, 2, 3]}, frames=250)
STARTS = ["detect", "truth", "landmarks", "haar"]


def run(cmd, log):
    with open(log, "w") as f:
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        with open(log) as f:
            tail = f.read().strip().splitlines()[-1:]
        return tail[0] if tail else "exit %d" % r.returncode
    return None


def sequence(candide, work, face, pose, seed, frames):
    """The sequence folder (made if missing), or (None, why)."""
    fit = os.path.join(work, face + "_fit.json")
    if not os.path.exists(fit):
        why = run([candide, "fit", os.path.join(MEDIA, face + ".jpg"), "--detect", "-o", fit], fit + ".log")
        if why:
            return None, "fit: " + why
    name = "%s_%s_s%d_%d" % (face, pose.replace(",", "_"), seed, frames)
    seq = os.path.join(work, name)
    if not os.path.exists(os.path.join(seq, "synth.json")):
        why = run([candide, "synth", "--image", os.path.join(MEDIA, face + ".jpg"), "--fit", fit, "--truth-pose", pose,
                   "--truth-shape", str(seed), "--frames", str(frames), "-o", seq], seq + ".log")
        if why:
            return None, "synth: " + why
    return seq, None


def evaluate(candide, seq, start):
    out = "%s_eval_%s" % (seq, start)
    if not os.path.exists(os.path.join(out, "summary.json")):
        why = run([candide, "eval", seq, "--methods", "exhaustive", "--start", start, "-o", out], out + ".log")
        if why:
            return None, why
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f), None


def start_cells(s, names):
    e = s["errors"]
    aus = names[6:]
    worst = max(aus, key=lambda n: e[n]) if aus else None
    return ["%.1f" % e["rx"], "%.1f" % e["ry"], "%.1f" % e["rz"], "%.2f" % e["AUV11"] if "AUV11" in e else "",
            ("%.2f %s" % (e[worst], worst)) if worst else "", "%.3f" % s["vertex_fraction_of_eye_distance"]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("candide")
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--work", default="/tmp/independent_truth")
    ap.add_argument("--starts", default=",".join(STARTS))
    ap.add_argument("--frames", type=int, help="frames per sequence (default: 100, or 250 with --full)")
    ap.add_argument("--poses", help="truth poses, ';'-separated (default: the plan's); write --poses=... for one that starts with '-'")
    a = ap.parse_args()
    plan = dict(FULL if a.full else SHORT)
    if a.frames:
        plan["frames"] = a.frames
    if a.poses:
        plan["poses"] = a.poses.split(";")
    candide = os.path.abspath(a.candide)
    os.makedirs(a.work, exist_ok=True)
    print("| portrait | truth pose | σ seed | start | as made: Δrx ° | Δry ° | Δrz ° | Δjaw | worst AU | vertices (d) "
          "| tracked from: vertices (d) | worst Δrot ° | track: mean (d) | max (d) | worst frame | lost |")
    print("| --- |" * 1 + " --- |" * 15)
    for face in plan["faces"]:
        for pose in plan["poses"]:
            for seed in plan["seeds"].get(pose, [1]):
                seq, why = sequence(candide, a.work, face, pose, seed, plan["frames"])
                for start in a.starts.split(","):
                    head = "| %s | %s | %d | %s |" % (face, pose, seed, start)
                    if seq is None:
                        print(head + " %s |" % why + " |" * 14)
                        break
                    j, why = evaluate(candide, seq, start)
                    if j is None:
                        print(head + " %s |" % why + " |" * 14)
                        continue
                    names = j["parameters"]
                    made = start_cells(j["start_errors"]["as_made"], names)
                    tf = j["start_errors"]["tracked_from"]
                    m = j["methods"]["exhaustive"]
                    v = m["vertex_fraction_of_eye_distance"]
                    cells = made + ["%.3f" % tf["vertex_fraction_of_eye_distance"],
                                    "%.1f" % max(tf["errors"][k] for k in ("rx", "ry", "rz")),
                                    "%.3f" % v["mean"], "%.3f" % v["max"], str(v["worst_frame"]), str(m["lost_count"])]
                    print(head + "".join(" %s |" % c for c in cells))
                    sys.stdout.flush()


if __name__ == "__main__":
    main()
