#!/usr/bin/env python3
"""Reads an exported training set the way menpo 0.11 documents its importers, with nothing
of Candide's own code, and checks what a menpo/menpofit user relies on:

  - menpo.io.import_images(folder) pairs each image with the landmark files of the same stem
    in the same folder (its default landmark resolver); every image has its landmarks, every
    landmark file its image, and index.csv lists exactly those frames;
  - .pts (menpo's pts_importer): the lines between '{' and '}' are "x y", 1-based; menpo hands
    back 0-based (y, x);
  - .ljson (menpo's ljson_importer): version 3, "groups" → NAME → "landmarks" {"points" [[y, x]],
    "connectivity"} and "labels" [{"label", "mask"}], 0-based; every point in a label's mask;
  - the point count is the set's (points.csv, one row a point), 68 for --points ibug68 (what
    menpo's face_ibug_68_to_face_ibug_68 labeller insists on);
  - triangles.txt (when present) is a (t, 3) integer array numpy.loadtxt reads, each row three
    distinct in-range point indices, every point on a triangle (TriMesh(points, trilist)), and
    no triangle is flat on the first frame;
  - every point lies inside its image (PNG or JPEG size read from the file's header).

With --dlib FILE (68 "x y" lines: dlib's points on the first frame, 0-based pixels as dlib's
full_object_detection gives them), the first frame's 68 points are compared with dlib's: the
mean offset must be within --offset px in x and y (an axis swap or a one-pixel shift fails
it), and the per-point RMS within 10 % of dlib's outer-eye-corner distance (a point order other
than iBUG's fails it).

  python3 menpo_reading.py SET_DIR --points 104|113|68 [--dlib F] [--offset 0.1]
Prints what it read; exits 1 with the first failure.
"""
import argparse
import csv
import json
import math
import os
import struct
import sys

# menpo.io.input.extensions.image_types (the extensions import_images takes as images).
IMAGE_TYPES = {'.bmp', '.dib', '.dcx', '.eps', '.ps', '.gif', '.im', '.jpg', '.jpg2', '.jpx', '.jpe', '.jpeg', '.pcd',
               '.pcx', '.png', '.pbm', '.pgm', '.ppm', '.psd', '.tif', '.tiff', '.xbm', '.xpm', '.abs', '.flo'}
LANDMARK_TYPES = {'.asf', '.lm2', '.pts', '.ptsx', '.ljson'}


def fail(why):
    print('FAIL: ' + why)
    sys.exit(1)


def read_pts(path):
    """(y, x) 0-based, as menpo's pts_importer returns them."""
    with open(path) as f:
        lines = f.read().splitlines()
    k = next(i for i, l in enumerate(lines) if l.split() and l.split()[0] == '{')
    points = []
    for l in lines[k + 1:]:
        if l.split()[0] == '}':
            break
        x, y = (float(v) for v in l.split()[:2])
        points.append((y - 1, x - 1))
    return points


def read_ljson(path):
    """(y, x) 0-based per group, as menpo's ljson_importer (version 3) returns them."""
    with open(path) as f:
        d = json.load(f)
    if d.get('version') != 3:
        fail(f'{path}: version {d.get("version")}; menpo writes 3 and warns on older files')
    groups = {}
    for name, g in d['groups'].items():
        points = [tuple(p) for p in g['landmarks']['points']]
        n = len(points)
        for e in g['landmarks'].get('connectivity') or []:
            if len(e) != 2 or not all(0 <= i < n for i in e):
                fail(f'{path}: connectivity entry {e} is not a pair of point indices')
        labelled = set()
        for label in g['labels']:
            labelled.update(label['mask'])
        if labelled != set(range(n)):
            fail(f'{path}: {n - len(labelled)} points carry no label')
        groups[name] = points
    return groups


def image_size(path):
    """(width, height) from a PNG's IHDR or a JPEG's SOF marker."""
    with open(path, 'rb') as f:
        data = f.read()
    if data[:8] == b'\x89PNG\r\n\x1a\n':
        return struct.unpack('>II', data[16:24])
    if data[:2] == b'\xff\xd8':
        i = 2
        while i < len(data):
            marker, length = data[i + 1], struct.unpack('>H', data[i + 2:i + 4])[0]
            if 0xc0 <= marker <= 0xcf and marker not in (0xc4, 0xc8, 0xcc):
                h, w = struct.unpack('>HH', data[i + 5:i + 9])
                return w, h
            i += 2 + length
    fail(f'{path}: neither a PNG nor a JPEG')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('folder')
    ap.add_argument('--points', type=int, required=True)
    ap.add_argument('--dlib')
    ap.add_argument('--offset', type=float, default=0.1)
    a = ap.parse_args()

    names = sorted(os.listdir(a.folder))
    stems = {}
    for n in names:
        stem, ext = os.path.splitext(n)
        stems.setdefault(stem, set()).add(ext.lower())
    images = {s: e & IMAGE_TYPES for s, e in stems.items() if e & IMAGE_TYPES}
    marked = {s: e & LANDMARK_TYPES for s, e in stems.items() if e & LANDMARK_TYPES}
    if set(images) != set(marked):
        fail(f'images without landmarks {sorted(set(images) - set(marked))[:5]}, '
             f'landmarks without images {sorted(set(marked) - set(images))[:5]}')
    with open(os.path.join(a.folder, 'index.csv')) as f:
        rows = list(csv.DictReader(f))
    listed = {os.path.splitext(r['file'])[0] for r in rows}
    if listed != set(marked):
        fail(f'index.csv lists {len(listed)} frames, the folder pairs {len(marked)}')
    for r in rows:
        if os.path.splitext(r['file'])[0] != 'frame_%06d' % int(r['frame']):
            fail(f'index.csv row {r} names another frame than its own')
    with open(os.path.join(a.folder, 'points.csv')) as f:
        set_rows = list(csv.DictReader(f))
    if len(set_rows) != a.points:
        fail(f'points.csv lists {len(set_rows)} points, expected {a.points}')

    trilist = None
    tri_path = os.path.join(a.folder, 'triangles.txt')
    if os.path.exists(tri_path):
        with open(tri_path) as f:
            trilist = [tuple(int(v) for v in l.split()) for l in f if l.strip()]
        for t in trilist:
            if len(t) != 3 or len(set(t)) != 3 or not all(0 <= i < a.points for i in t):
                fail(f'triangles.txt: {t} is not three distinct point indices below {a.points}')
        unused = set(range(a.points)) - {i for t in trilist for i in t}
        if unused and a.points != 113:  # the 113-vertex set keeps Candide's nine vertices on no triangle
            fail(f'points on no triangle: {sorted(unused)}')

    first = None
    for stem in sorted(marked):
        w, h = image_size(os.path.join(a.folder, stem + sorted(images[stem])[0]))
        for ext in sorted(marked[stem]):
            path = os.path.join(a.folder, stem + ext)
            groups = {'PTS': read_pts(path)} if ext == '.pts' else read_ljson(path)
            for name, points in groups.items():
                if len(points) != a.points:
                    fail(f'{path} group {name}: {len(points)} points, expected {a.points}')
                for y, x in points:
                    if not (0 <= x <= w - 1 and 0 <= y <= h - 1):
                        fail(f'{path}: point (y {y:.2f}, x {x:.2f}) outside its {w}x{h} image')
                if first is None:
                    first = (stem, points)
    if trilist is not None:
        pts = first[1]
        flat = [t for t in trilist if abs((pts[t[1]][0] - pts[t[0]][0]) * (pts[t[2]][1] - pts[t[0]][1]) -
                                          (pts[t[2]][0] - pts[t[0]][0]) * (pts[t[1]][1] - pts[t[0]][1])) < 1e-9]
        if flat:
            fail(f'{len(flat)} triangles are flat on {first[0]}: {flat[:3]}')
    print(f'{len(marked)} images paired with their landmarks by stem; {a.points} points each, inside the images'
          + (f'; {len(trilist)} triangles' if trilist is not None else ''))

    if a.dlib:
        with open(a.dlib) as f:
            dlib = [tuple(float(v) for v in l.split()) for l in f if l.strip()]
        if len(dlib) != 68 or a.points != 68:
            fail('the dlib comparison needs 68 points on both sides')
        if first[0] != 'frame_000000':
            fail(f'the first frame exported is {first[0]}, not frame_000000')
        ours = [(x, y) for y, x in first[1]]
        dx = sum(o[0] - d[0] for o, d in zip(ours, dlib)) / 68
        dy = sum(o[1] - d[1] for o, d in zip(ours, dlib)) / 68
        rms = math.sqrt(sum((o[0] - d[0]) ** 2 + (o[1] - d[1]) ** 2 for o, d in zip(ours, dlib)) / 68)
        eyes = math.dist(dlib[36], dlib[45])
        print(f'frame 0 against dlib: mean offset x {dx:+.4f} px, y {dy:+.4f} px; per-point RMS {rms:.2f} px '
              f'({rms / eyes:.3f} of the {eyes:.1f} px outer-eye-corner distance)')
        if abs(dx) > a.offset or abs(dy) > a.offset:
            fail(f'the points are offset from dlib\'s by more than {a.offset} px')
        if rms > 0.1 * eyes:
            fail('the points are not in dlib\'s (iBUG) order')
    print('OK')


if __name__ == '__main__':
    main()
